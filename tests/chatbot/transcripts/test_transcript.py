"""Transcript YAML v1: schema errors that name the line, autosave round trips, replay and compare."""

import json

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.events import Grounded, Picked, Refused, Undone
from chatbot.dialog.reply import Reply
from chatbot.transcripts.format import Expect, TranscriptError, load_transcript, parse_transcript
from chatbot.transcripts.replay import check_turn, replay, replay_files
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder

SCENE_LINE = "scene: " + json.dumps(SCENE.to_dict())


def doc(*turns: str, head: str = "") -> str:
    return f"version: 1\n{SCENE_LINE}\n{head}turns:\n" + "".join(f"  {t}\n" for t in turns)


def test_a_valid_transcript_loads():
    t = parse_transcript(doc("- user: pick up the cup", "  expect: {asks: true, says: [cup, blue]}",
                             "- set: {policy: generic}", "- user: 'no'", "  expect: {places: {object: 3, onto: 5}}",
                             head="grounder: adcg\npolicy: heuristic\nuser_position: left\n"))
    assert (t.grounder, t.policy, t.user_position) == ("adcg", "heuristic", "left")
    assert t.turns[0].expect == Expect(asks=True, says=("cup", "blue"))
    assert t.turns[1].settings == {"policy": "generic"} and t.turns[2].user == "no"
    assert t.turns[2].line == 10 and t.turns[2].expect.places == {"object": 3, "onto": 5}


@pytest.mark.parametrize("text, line, words", [
    (doc("- user: no"), 4, "YAML reads bare"),
    (doc("- user: hi", "  expect: {asks: maybe}"), 5, "'asks' must be true or false"),
    (doc("- user: hi", "  bogus: 1"), 5, "unknown key 'bogus'"),
    (doc("- user: hi", "  expect: {picks: red}"), 5, "'picks' must be a whole number"),
    (doc("- user: hi", "  expect: {places: {object: 1}}"), 5, "exactly one of 'onto' or 'near'"),
    (doc("- user: hi", "  expect: {grounder: magic}"), 5, "choose one of adcg, neural"),
    (doc("- {user: hi, set: {policy: pomdp}}"), 4, "exactly one of 'user'"),
    (doc("- set: {policy: best}"), 4, "choose one of pomdp, heuristic, generic"),
    (doc("- user: [unclosed"), 5, "bad YAML"),
    (f"version: 2\n{SCENE_LINE}\nturns: []\n", 1, "'version' must be 1"),
    ("version: 1\nturns: []\n", 1, "missing key 'scene'"),
    ("version: 1\nscene: {generator: nowhere, seed: 1}\nturns: []\n", 2, "cannot be used"),
    ("version: 1\nscene: {objects: [{id: 1, kind: unicorn, color: red, position: [0.5, 0, 0]}]}\nturns: []\n",
     2, "unknown kind 'unicorn'"),
    (doc("- &a {user: hi}", "- *a"), 4, "anchor"),
    (doc(head="grounder: yes\n"), 3, "must be text"),
])
def test_schema_errors_name_the_line(text, line, words):
    with pytest.raises(TranscriptError) as err:
        parse_transcript(text, "t.yaml")
    assert f"t.yaml: line {line}:" in str(err.value) and words in str(err.value)


def test_missing_and_empty_files(tmp_path):
    with pytest.raises(TranscriptError, match="no such transcript"):
        load_transcript(tmp_path / "none.yaml")
    (tmp_path / "empty.yaml").write_text("")
    with pytest.raises(TranscriptError, match="empty"):
        load_transcript(tmp_path / "empty.yaml")


def test_scene_file_is_relative_to_the_transcript(tmp_path):
    SCENE.save(tmp_path / "s.json")
    (tmp_path / "t.yaml").write_text("version: 1\nscene: {file: s.json}\nturns: []\n")
    assert load_transcript(tmp_path / "t.yaml").scene.ids == SCENE.ids


GROUNDED_BY_ADCG = Grounded("target", "adcg", "a scene of blocks only", (1,), False)


def test_check_turn_reports_expected_and_got():
    reply = Reply("I picked up the red block (1).", events=(GROUNDED_BY_ADCG, Picked(1)))
    assert check_turn(Expect(picks=1, grounder="adcg", says=("red block",)), reply) == []
    problems = check_turn(Expect(picks=2, asks=True, grounder="neural", refuses=True), reply)
    assert "expected a pick of object 2, got picked 1" in problems
    assert "expected a question, got no question" in problems
    assert "expected grounder neural, got adcg" in problems
    assert "expected a refusal, got no refusal" in problems


def test_a_place_that_failed_after_its_pick_records_and_replays_as_a_refusal():
    """"move the lego behind the duck" with no room: the turn picked, put back and refused (found by
    `python -m chatbot.stress`: the recording expected the pick, and its replay then saw a move)."""
    from chatbot.transcripts.recorder import expect_from

    reply = Reply("There's no free spot behind the duck.", events=(
        GROUNDED_BY_ADCG, Picked(4), Undone(1), Refused("no room")))
    assert expect_from(reply) == {"grounder": "adcg", "refuses": True}
    assert check_turn(Expect(grounder="adcg", refuses=True), reply) == []


@pytest.fixture
def grounders():
    return {"adcg": ScriptedGrounder("adcg"), "neural": ScriptedGrounder("neural", 0.5)}


def test_a_recorded_conversation_replays_identically(tmp_path, grounders):
    path = tmp_path / "rec.yaml"
    dm = DialogManager(SCENE, grounders=grounders, transcript=path, policy="heuristic")
    try:
        for text in ["pick up the red block", "no", "put it on the blue block", "undo", "hello\x07 there",
                     "I'm standing behind you", "point at the block on my left"]:
            dm.handle(text)
        dm.set_policy("generic")
        dm.handle("pick up the red block")
    finally:
        dm.close()
    transcript = load_transcript(path)
    assert len(transcript.turns) == 9 and transcript.turns[-1].robot
    first = replay(transcript, grounders)
    assert first.ok, [t.problems for t in first.turns]
    second = replay(transcript, grounders)
    assert [t.reply for t in first.turns] == [t.reply for t in second.turns]
    assert first.digest == second.digest == transcript.turns[-1].digest


def test_autosave_survives_a_crash_mid_conversation(tmp_path, grounders):
    path = tmp_path / "crash.yaml"
    dm = DialogManager(SCENE, grounders=grounders, transcript=path)
    dm.handle("pick up the blue block")
    dm.handle("put it on the green block")
    # No close(): the process "dies" here. Every turn is already on disk and loads.
    assert [t.user for t in load_transcript(path).turns] == ["pick up the blue block", "put it on the green block"]
    dm.close()


def test_replay_main_exits_1_on_mismatch(tmp_path, grounders, capsys):
    good = tmp_path / "good.yaml"
    good.write_text(doc("- user: pick up the blue block", "  expect: {picks: 2}"))
    bad = tmp_path / "bad.yaml"
    bad.write_text(doc("- user: pick up the blue block", "  expect: {picks: 1, says: teapot}"))
    assert replay_files([str(good)], grounders=grounders) == 0
    assert replay_files([str(good), str(bad)], grounders=grounders) == 1
    out = capsys.readouterr().out
    assert "PASS" in out and "FAIL" in out and "expected a pick of object 1, got picked 2" in out
    assert "expected the reply to say 'teapot'" in out and "turn 1 (line 4)" in out
    assert replay_files([str(tmp_path / "missing.yaml")], grounders=grounders) == 1
