"""DialogManager on the real pybullet sim, with a scripted grounder: commands, follow-ups, bad input."""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.reply import Reply
from chatbot.transcripts.format import load_transcript
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder, reply_changing_nothing


def kinds(reply: Reply) -> list[str]:
    return [e.TYPE for e in reply.events]


def test_pick_moves_the_object_and_shows_the_map(dm):
    before = dm.scene.by_id(2).position
    reply = dm.handle("pick up the blue block")
    assert "picked" in kinds(reply) and dm.state["held"] == 2
    assert dm.scene.by_id(2).position[2] > before[2] + 0.03
    assert reply.scene_ascii and reply.text.startswith("I picked up the medium blue block (2)")
    assert reply.state["mode"] == "idle" and reply.state["grounder"] in ("adcg", "neural")


def test_command_while_holding_is_refused_and_nothing_moves(dm):
    dm.handle("grab the blue block")
    digest = dm._sim.state_digest()
    reply = dm.handle("pick up the green mug")
    assert "refused" in kinds(reply) and "holding the medium blue block (2)" in reply.text
    assert dm._sim.state_digest() == digest


def test_place_on_next_to_and_put_back(dm):
    reply = dm.handle("put the blue block on the green block")
    assert [e for e in reply.events if e.TYPE == "placed"][0].onto == 6
    z_green = dm.scene.by_id(6).position[2]
    assert dm.scene.by_id(2).position[2] > z_green + 0.03
    dm.handle("undo")
    assert dm.state["held"] is None and abs(dm.scene.by_id(2).position[1] + 0.15) < 0.01
    reply = dm.handle("move the blue block next to the green mug")
    assert "placed" in kinds(reply), reply.text
    assert abs(dm.scene.by_id(2).position[0] - 0.38) < 0.15
    dm.handle("pick it up")
    reply = dm.handle("put it back")
    assert "placed" in kinds(reply), reply.text


def test_left_of_is_the_users_left(dm):
    dm.handle("pick up the blue block")
    reply = dm.handle("put it to the left of the green mug")
    assert "placed" in kinds(reply), reply.text
    # The user stands in front (facing -x): their left is the robot's -y.
    assert dm.scene.by_id(2).position[1] < dm.scene.by_id(4).position[1] - 0.05


def test_undo_takes_back_a_whole_instruction_and_reset_restores(dm):
    start = dm._sim.state_digest()
    dm.handle("put the blue block on the green block")
    reply = dm.handle("undo")
    assert "undone" in kinds(reply) and dm._sim.state_digest() == start
    assert "refused" in kinds(dm.handle("undo"))
    dm.handle("pick up the duck")
    dm.handle("reset")
    assert dm._sim.state_digest() == start and dm.state["held"] is None


def test_pronouns_follow_the_conversation(dm):
    dm.handle("point at the duck")
    reply = dm.handle("pick it up")
    assert dm.state["held"] == 5, reply.text
    assert "refused" in kinds(dm.handle("pick up them"))


def test_ambiguous_pick_asks_then_yes_picks(dm):
    reply = dm.handle("pick up the red block")
    assert "asked" in kinds(reply) and reply.state["mode"] == "clarifying"
    assert set(reply.state["belief"]) == {1, 3}
    asked = [e for e in reply.events if e.TYPE == "asked"][0].object
    reply = dm.handle("yes")
    assert dm.state["held"] == asked and reply.state["mode"] == "idle"


@pytest.mark.parametrize("policy", ["pomdp", "heuristic", "generic"])
def test_each_policy_reaches_the_right_object(dm, policy):
    dm.set_policy(policy)
    reply = dm.handle("pick up the red block")
    for _ in range(4):
        if "asked" not in kinds(reply):
            break
        asked = [e for e in reply.events if e.TYPE == "asked"][-1].object
        reply = dm.handle("yes" if asked == 3 else "no")
    assert dm.state["held"] == 3, reply.text


def test_the_other_one_after_a_pick_swaps(dm):
    dm.handle("pick up the red block")
    reply = dm.handle("yes")
    first = dm.state["held"]
    reply = dm.handle("no, the other one")
    assert dm.state["held"] == ({1, 3} - {first}).pop(), reply.text
    assert abs(dm.scene.by_id(first).position[2] - 0.025) < 0.01  # the wrong one went back down


def test_cancel_and_unfitting_answers_keep_the_question(dm):
    dm.handle("pick up the red block")
    digest = dm._sim.state_digest()
    reply = dm.handle("purple elephants")
    assert reply.state["mode"] == "clarifying" and "didn't get that" in reply.text
    reply = dm.handle("cancel")
    assert reply.state["mode"] == "idle" and dm._sim.state_digest() == digest


def test_new_command_replaces_an_open_question(dm):
    dm.handle("pick up the red block")
    reply = dm.handle("pick up the duck")
    assert dm.state["held"] == 5 and "forget my question" in reply.text


@pytest.mark.parametrize("text, says", [
    ("", "pick up the red block"),
    ("   \t ", "pick up the red block"),
    ("\x1b[31m\x07\x00", "control characters"),
    ("x" * 10_240, "10240 characters"),
    ("flurb wizzle", "didn't understand"),
    ("pick up the unicorn", "unicorn"),
    ("yes", "haven't asked"),
    ("put it back", "not holding"),
    ("pick up the table", "The table isn't an object"),
    ("pick up the", "Which object?"),
    ("point at the one on the table", "Which object?"),
    ("grab yourself", "That's me, the robot"),
    ("give me the arm", "That's me, the robot"),
])
def test_bad_input_gets_a_clear_reply_and_changes_nothing(dm, text, says):
    reply = reply_changing_nothing(dm, text)
    assert says in reply.text and reply.text.endswith((".", "?", "!")), reply.text


def test_grounder_failure_never_raises(dm):
    broken = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder(fail=True)}, grounder="adcg", transcript=False)
    try:
        reply = broken.handle("pick up the blue block")
        assert "went wrong" in reply.text and "intact" in reply.text
        assert broken.handle("what do you see").text.startswith("I can see")
    finally:
        broken.close()


def test_user_moves_and_left_follows(dm):
    reply = dm.handle("I'm standing behind you")
    assert dm.state["user"] == "behind" and "behind me" in reply.text
    reply = dm.handle("pick up the block on my left")
    # Behind the robot, the user's left is the robot's left (+y): the red block at y = 0.15.
    assert dm.state["held"] == 1, reply.text
    dm.handle("put it down")
    dm.set_user("front")
    dm.handle("pick up the block on your left")
    assert dm.state["held"] == 1


def test_look_and_help(dm):
    assert "the medium green mug (4)" in dm.handle("what do you see").text
    assert "pick up" in dm.handle("help").text


def test_autosave_writes_every_turn_and_never_overwrites(tmp_path):
    path = tmp_path / "t.yaml"
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder()}, grounder="adcg", transcript=path)
    try:
        dm.handle("pick up the blue block")
        text = path.read_text()
        assert "pick up the blue block" in text and "picks: 2" in text
        reply = dm.handle("x" * 10_240)
        # the transcript keeps what the dialog answered: the line cut at 10,000, marked, as the reply says
        recorded = load_transcript(path).turns[-1]
        assert recorded.user == "x" * 10_000 + " [line cut: 10240 characters in all]" and recorded.robot == reply.text
        assert "10240 characters" in reply.text
        with pytest.raises(FileExistsError, match="already exists"):
            dm.save_transcript(path)
        copy = dm.save_transcript(tmp_path / "copy.yaml")
        assert copy.read_text() == path.read_text()
    finally:
        dm.close()
    with pytest.raises(FileExistsError, match="already exists"):
        DialogManager(SCENE, transcript=path)


def test_default_transcript_lives_under_robochat_home(tmp_path, monkeypatch):
    monkeypatch.setenv("ROBOCHAT_HOME", str(tmp_path))
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder()}, grounder="adcg")
    try:
        assert dm.transcript_path.parent == tmp_path / "transcripts"
        dm.handle("help")
        assert dm.transcript_path.exists()
    finally:
        dm.close()


def test_no_with_a_description_after_a_pick_corrects_it(dm):
    dm.handle("pick up the medium red block")
    reply = dm.handle("no, the small one")
    assert dm.state["held"] == 3 and "back" in reply.text, reply.text
    assert abs(dm.scene.by_id(1).position[2] - 0.025) < 0.01


def test_place_in_a_table_region_in_the_users_frame(dm):
    dm.handle("pick up the green mug")
    reply = dm.handle("put it on the right")
    assert "placed" in kinds(reply), reply.text
    # A user in front: their right is the robot's +y.
    assert dm.scene.by_id(4).position[1] > 0.05


def test_a_failed_physical_action_says_why_and_changes_nothing(dm):
    digest = dm._sim.state_digest()
    dm.handle("pick up the blue block")
    reply = dm.handle("put it on the duck")
    assert "couldn't" in reply.text or "placed" in kinds(reply), reply.text
    if "couldn't" in reply.text:
        assert dm.state["held"] == 2  # still in the hand: the place was refused, nothing else moved
    dm.handle("reset")
    assert dm._sim.state_digest() == digest


@pytest.mark.parametrize("text, kind, target, relation, dest", [
    ("Could you please grab the blue mug?", "pick", "the blue mug", None, None),
    ("give me the teddy bear", "pick", "the teddy bear", None, None),
    ("pick it up", "pick", None, None, None),
    ("put the red block on the green block", "place", "the red block", "on", "the green block"),
    ("move the cup on the left next to the bear", "place", "the cup on the left", "next to", "the bear"),
    ("put the cup on the left side of the mug", "place", "the cup", "left of", "the mug"),
    ("stack it on top of the yellow block", "place", None, "on", "the yellow block"),
    ("move the red block to the middle", "place", "the red block", "region", None),
    ("put it on the table", "place", None, "table", None),
    ("pick up the mug on the table", "pick", "the mug", None, None),  # every object is on the table
    ("grab the cup that's on the table", "pick", "the cup", None, None),
    ("pick it up off the table", "pick", None, None, None),
    # a pronoun takes no modifiers: all after its relation is the destination
    ("put it on top of the rightmost block in the row", "place", None, "on", "the rightmost block in the row"),
    ("put it next to the mug on the left", "place", None, "next to", "the mug on the left"),
    ("move the red block to the blue block", "place", "the red block", "next to", "the blue block"),
    ("move the block closest to the bowl to the mug", "place", "the block closest to the bowl", "next to", "the mug"),
    ("put the red block down next to the mug", "place", "the red block", "next to", "the mug"),
    ("drop it next to the duck", "place", None, "next to", "the duck"),
    ("drop the red block", "put_down", "the red block", None, None),
    ("put the block at the back on the mug", "place", "the block at the back", "on", "the mug"),
    ("take the cup on the left of the table", "pick", "the cup on the left of the table", None, None),
    ("put it down", "put_down", None, None, None),
    ("put it back", "put_back", None, None, None),
    ("show me the duck", "point", "the duck", None, None),
    ("take the second block from the left in the row", "pick", "the second block from the left in the row", None, None),
    ("undo", "undo", None, None, None),
    ("what do you see", "look", None, None, None),
    ("the red one", "unknown", "the red one", None, None),
])
def test_command_parsing(text, kind, target, relation, dest):
    from chatbot.dialog.intent import parse_command

    cmd = parse_command(text)
    assert (cmd.kind, cmd.target, cmd.relation, cmd.destination) == (kind, target, relation, dest)


@pytest.mark.slow
def test_bench_smoke(capsys):
    """`python -m chatbot.bench --json` runs the real path and ends with one JSON line."""
    import json

    from chatbot.evaluation.bench import main

    assert main(["--json", "--instructions", "4"]) == 0
    record = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert record["instructions"] == 4 and record["median_seconds_to_pick"] > 0


def test_the_table_is_a_place_not_an_object(dm):
    reply = dm.handle("pick up the red block on the table")  # two red blocks: still ambiguous
    assert dm.state["mode"] == "clarifying", reply.text
    dm.handle("cancel")
    dm.handle("pick up the blue block")
    reply = dm.handle("put it on the table")
    assert "placed" in kinds(reply) and dm.state["held"] is None, reply.text
