"""Transcript files the schema let through or answered badly (found by `python -m chatbot.stress`):

- YAML tags (`!!python/object/apply:os.system`, `!custom`): refused, but as "must be a mapping,
  got a list", or never reached when another key failed first; now refused by name, line first;
- a 5000-digit number where an id, seed or count belongs: a ValueError traceback;
- counts and seeds said to be "object ids are 0..999999";
- `set: {}`: loaded, then replaying it crashed (no reply to check);
- `scene: {generator: ..., user: north}`: the inline-scene keys were silently ignored.
"""

from __future__ import annotations

import pytest

from chatbot.transcripts.format import TranscriptError, load_transcript, parse_transcript

HEAD = "version: 1\nscene: {generator: tabletop, seed: 1, objects: 6}\n"


@pytest.mark.parametrize("tagged", [
    "scene: !!python/object/apply:os.system ['touch PWNED']",
    "policy: !!python/name:os.system",
    "turns:\n- !!python/object/new:builtins.exec ['open(\"PWNED\", \"w\")']",
    "description: !custom x",
    "description: !!binary aGVsbG8=",
])
def test_tags_are_refused_by_name_and_nothing_runs(tmp_path, monkeypatch, tagged):
    monkeypatch.chdir(tmp_path)
    key = tagged.split(":", 1)[0]
    rest = HEAD if key != "scene" else "version: 1\n"
    text = rest + tagged + ("\nturns: []\n" if key != "turns" else "\n")
    path = tmp_path / "tagged.yaml"
    path.write_text(text)
    with pytest.raises(TranscriptError) as err:
        load_transcript(path)
    message = str(err.value)
    assert "tagged.yaml" in message and "tag" in message and "line" in message
    assert not (tmp_path / "PWNED").exists()


def test_tag_is_found_before_other_errors():
    text = "version: 1\nbogus: 1\nscene: !!python/object/apply:os.system ['true']\nturns: []\n"
    with pytest.raises(TranscriptError, match=r"line 3: the YAML tag !!python/object/apply:os.system"):
        parse_transcript(text, "t.yaml")


@pytest.mark.parametrize("place,words", [
    ("scene: {generator: tabletop, seed: %s}", "seeds are"),
    ("scene: {generator: tabletop, objects: %s}", "object counts are"),
])
def test_long_numbers_are_refused_with_their_meaning(place, words):
    text = "version: 1\n" + place % ("9" * 5000) + "\nturns: []\n"
    with pytest.raises(TranscriptError, match=f"5000-character number; {words}"):
        parse_transcript(text, "t.yaml")


def test_long_number_in_a_turn_is_refused():
    text = HEAD + "turns:\n- user: hi\n  expect: {picks: %s}\n" % ("9" * 5000)
    with pytest.raises(TranscriptError, match="line 5.*object ids are 0..999999"):
        parse_transcript(text, "t.yaml")


def test_empty_set_is_refused():
    with pytest.raises(TranscriptError, match="line 4.*'set' is empty"):
        parse_transcript(HEAD + "turns:\n- set: {}\n", "t.yaml")


def test_generator_scene_refuses_inline_keys():
    text = "version: 1\nscene: {generator: tabletop, seed: 1, user: north}\nturns: []\n"
    with pytest.raises(TranscriptError, match="takes only 'seed' and 'objects', not 'user'"):
        parse_transcript(text, "t.yaml")
