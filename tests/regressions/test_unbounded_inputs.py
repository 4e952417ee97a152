"""Hangs and unbounded resources (issue 17, class 4): a file swapped for a FIFO between
`read_limited`'s `is_file()` and `open()` blocked forever; alias-bomb transcripts (an anchor of
2,000 ids reused 5,000 times in an inline scene's `structures`, a 19 kB anchor reused as turns)
took 9 to 173 s; `structures` with 440k rows were accepted (875 MB). Now the type is checked on
the opened descriptor (opened O_NONBLOCK), alias expansion is counted while composing, and the
structures' total members are bounded.
"""

from __future__ import annotations

import json
import os

import pytest

from chatbot.transcripts.format import TranscriptError, parse_transcript
from world import files
from world.scene import MAX_STRUCTURE_MEMBERS, SceneError, load_scene, scene_from_dict

SCENE = {"version": 1, "objects": [{"id": 1, "kind": "block", "color": "red", "position": [0.5, 0.0, 0.02]},
                                   {"id": 2, "kind": "block", "color": "blue", "position": [0.5, 0.1, 0.02]}]}


def test_file_swapped_for_a_fifo_after_any_check_does_not_block(tmp_path, monkeypatch):
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(SCENE))
    real_open = os.open

    def swap_then_open(p, flags, *args):  # the race: the path changes just before the open
        if str(p) == str(path):
            path.unlink()
            os.mkfifo(path)
        return real_open(p, flags, *args)

    monkeypatch.setattr(files.os, "open", swap_then_open)
    with pytest.raises(SceneError, match="named pipe"):
        load_scene(path)


def test_link_is_refused_where_links_are_not_followed(tmp_path):
    target = tmp_path / "victim.txt"
    target.write_text("secret")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    assert files.read_limited(link, 100, "file") == "secret"
    with pytest.raises(ValueError, match="symbolic link"):
        files.read_limited(link, 100, "file", follow_links=False)


def test_a_file_that_grows_past_the_bound_is_cut_at_the_bound(tmp_path):
    path = tmp_path / "big.yaml"
    path.write_bytes(b"x" * 101)
    with pytest.raises(ValueError, match="over 100"):
        files.read_bytes_limited(path, 100, "file")


def _inline(structures: str) -> str:
    objects = json.dumps(SCENE["objects"])
    return f"version: 1\nscene: {{objects: {objects}, structures: {{row: {structures}}}}}\nturns: []\n"


def test_alias_bomb_in_scene_structures_stops_while_composing():
    ids = ", ".join(["1, 2"] * 1000)  # 2,000 ids
    bomb = _inline("[&a [" + ids + "]" + ", *a" * 5000 + "]")
    assert len(bomb) < 40_000
    with pytest.raises(TranscriptError, match="line 2: .*expands to over"):
        parse_transcript(bomb, "bomb.yaml")


def test_alias_bomb_of_turn_text_stops_while_composing():
    text = "version: 1\nscene: {generator: tabletop}\nturns:\n  - user: &u " + "x" * 19_000 + "\n" + "  - user: *u\n" * 2000
    with pytest.raises(TranscriptError, match="expands to over .* characters"):
        parse_transcript(text, "turns.yaml")


def test_nested_alias_bomb_stops_while_composing():
    lines = ["a0: &a0 [1, 2, 1, 2, 1, 2, 1, 2, 1, 2]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 9)]
    with pytest.raises(TranscriptError, match="expands to over"):
        parse_transcript("\n".join(lines) + "\n", "laughs.yaml")


def test_structures_past_the_member_bound_are_refused():
    rows = [[1, 2]] * (MAX_STRUCTURE_MEMBERS // 2 + 1)
    with pytest.raises(SceneError, match=f"over {MAX_STRUCTURE_MEMBERS} members"):
        scene_from_dict({**SCENE, "structures": {"row": rows}}, "rows.json")
    ok = scene_from_dict({**SCENE, "structures": {"row": [[1, 2]]}}, "one.json")
    assert ok.structures == {"row": [[1, 2]]}


def test_a_scene_file_of_440k_rows_is_refused(tmp_path):
    path = tmp_path / "rows.json"
    path.write_text(json.dumps({**SCENE, "structures": {"row": [[1, 2]] * 440_000}}))
    with pytest.raises(SceneError, match="members"):
        load_scene(path)
