"""What people say around a question or a command that asks nothing of the robot (chatbot/dialog/remarks.py,
steps.py, intent.py): a question behind an opening ("ok first q, how many ..."), an address word after it,
exclamations and urgings around the steps ("RECRUIT! ...", "... MOVE IT!"), a summary after them ("basically
a 3-high tower"), thanks, a remark before "undo that", and put verbs people slang. Our own phrasings."""

from __future__ import annotations

import pytest

from chatbot.dialog.events import Placed
from chatbot.dialog.intent import parse_command
from chatbot.dialog.remarks import is_remark, question_part
from chatbot.dialog.scene_questions import answer
from chatbot.dialog.steps import parse_plan
from chatbot.dialog.wording import tidy
from tests.chatbot.dialog_support import reply_changing_nothing
from world.scene import Scene, SceneObject


@pytest.mark.parametrize("text, question, kind", [
    ("ok first q, how many blocks are in the row", "how many blocks are in the row", "count"),
    ("Excuse me, could you tell me how many mugs are to the left of the can?",
     "how many mugs are to the left of the can?", "count"),
    ("Good. How many balls in the bowl now?", "How many balls in the bowl now?", "count"),
    ("quick question: what's under the red block", "what's under the red block", "what"),
    ("hmm, one more thing, which mug is closest to the duck", "which mug is closest to the duck", "what"),
    ("do you know how many cans there are", "how many cans there are", "count"),
    ("Thanks! Now, is there a green ball?", "is there a green ball?", "exists"),
    ("HOW MANY BLOCKS IN THAT TOWER, SOLDIER?", "HOW MANY BLOCKS IN THAT TOWER", "count"),
    ("right then, last question, what is on top of the tower, mate", "what is on top of the tower", "what"),
    ("I'd like to know what is behind the bottle", "what is behind the bottle", "what"),
])
def test_a_question_behind_an_opening_is_the_question(text, question, kind):
    assert question_part(text) == question
    assert parse_command(question).kind == kind


@pytest.mark.parametrize("text", [
    "how many blocks are there",  # nothing to cut
    "the red one, how many are there",  # a description before it is no opening
    "put the red block on the mug",
    "no, the blue one",  # an answer keeps its "no"
    "pick up the duck, what do you think",
    "how many blocks are left of the mug, not counting the red one",  # the aside is the question's
    "two blocks. how many are there",
    "move it, how many",
])
def test_what_is_more_than_an_opening_stays(text):
    got = question_part(text)
    assert got is None or got == "how many blocks are left of the mug, not counting the red one" and got == text


def test_a_question_behind_an_opening_moves_nothing(dm):
    got = reply_changing_nothing(dm, "ok quick q, how many blocks are there")
    assert "Four" in got.text, got.text
    got = reply_changing_nothing(dm, "Excuse me. Could you please tell me how many mugs you can see?")
    assert "One" in got.text, got.text


@pytest.mark.parametrize("text, steps", [
    ("put the red block on the blue one. then the white one on top of that. go!", 2),
    ("put the red block on the blue one, then the white one on it. MOVE IT!", 2),
    ("put the red block on the blue one and then the white one on it, chop chop", 2),
    ("put the red block on the blue one then the white one on it. basically a little tower", 2),
    ("put the red block on the blue one, then the white one on it. so it's like a 3-high stack", 2),
    ("put the red block on the blue one and the white one on it. Thank you ever so much.", 2),
    ("put the red block on the blue one and then the white one on it. Many thanks, robot!", 2),
    ("put the red block on the blue one and then the white one on it. hurry up!", 2),
    ("SOLDIER! put the red block on the blue one. then the white one on it.", 2),
    ("Right! put the red block on the blue one, and the white one on it", 2),
])
def test_urgings_thanks_and_summaries_around_the_steps_are_left_out(text, steps):
    got = parse_plan(text)
    assert got is not None and [s.kind for s in got] == ["move"] * steps, got
    assert got[0].target == "the red block" and got[0].command.destination == "the blue one"


@pytest.mark.parametrize("text", ["go", "GO GO GO", "move it", "do it now", "on the double", "thanks a lot",
                                  "basically a tower", "that makes a row", "quick smart"])
def test_remarks(text):
    assert is_remark(text)


@pytest.mark.parametrize("text", ["go to the mug", "move it to the left", "the red one", "put it on the tower",
                                  "a tower", "stack them", "do the same with the blue one", "thanks, now the duck"])
def test_not_remarks(text):
    assert not is_remark(text)


@pytest.mark.parametrize("text", [
    "Oh dear, no, I liked them how they were. Undo that.",
    "oh dear. undo",
    "drat, undo that",
    "hang on, that's not right. undo it",
    "hold on. undo that move",
    "Dear me, please undo that",
    "oh, undo the last move",
    "darn it. undo",
])
def test_a_remark_before_undo_is_still_undo(text):
    assert parse_command(text).kind == "undo"


@pytest.mark.parametrize("verb", ["slap", "plunk", "dump", "whack", "pop", "plonk", "chuck", "plop"])
def test_slang_put_verbs_place_after_a_pick(verb):
    steps = parse_plan(tidy(f"grab the pink one and {verb} it on top of the tower", frozenset(), {}))
    assert [s.kind for s in steps] == ["pick", "move"], steps
    assert steps[1].pronoun == "it" and steps[1].command.relation == "on"


def block(i, color, x, y, z=0.025, size="small"):
    return SceneObject(i, "block", color, (x, y, z), size=size)


# a tower of three (red, blue, green on top) on the person's right, a loose yellow block; person on the left
TOWER = Scene((block(1, "red", 0.5, -0.15), block(2, "blue", 0.5, -0.15, 0.075), block(3, "green", 0.5, -0.15, 0.125),
               block(4, "yellow", 0.6, 0.15), SceneObject(5, "mug", "white", (0.4, 0.1, 0.045))), user="left",
              name="one-tower")


@pytest.mark.parametrize("text", [
    "what's on top of the tower", "whats on top of the stack now", "what is on top of the pile",
    "what's on top of that tower", "what is sitting on top of the tower", "what's at the very top of the stack",
    "what block is on top of the tower", "which block is on top of the pile",
])
def test_on_top_of_a_tower_is_its_top_block(text):
    got = answer(parse_command(text), TOWER, None, ground=lambda phrase: [1, 2, 3])
    assert "green" in got and "red" not in got and "blue" not in got, got


@pytest.mark.parametrize("text, kind", [
    ("what block is on top of the red one", "what"), ("what mug is next to the duck", "what"),
    ("what block is directly under the green one", "what"), ("what colour block is behind the mug", "what"),
    ("what ball is closest to the bowl", "what"), ("which numbered block is closest to the mug", "what"),
    ("which small red block is left of the mug", "what"), ("what thing is beside the can", "what"),
])
def test_what_kind_is_asks_which(text, kind):
    assert parse_command(text).kind == kind


def test_which_numbered_block_counts_only_labelled_ones():
    scene = Scene((SceneObject(1, "block", "blue", (0.45, 0.1, 0.025), label="1"),
                   SceneObject(2, "block", "blue", (0.6, -0.1, 0.025), label="2"),
                   SceneObject(3, "block", "blue", (0.42, 0.2, 0.025)),
                   SceneObject(4, "mug", "brown", (0.4, 0.3, 0.045))), user="front", name="numbered")
    got = answer(parse_command("which numbered block is closest to the brown mug"), scene, None, ground=lambda p: [4])
    assert "labelled '1'" in got and "(3)" not in got, got


@pytest.mark.parametrize("text, rel", [
    ("Now set it down right next to the green bottle.", "next to"), ("put it down just behind the mug", "behind"),
    ("lay it down in front of the duck", "in front of"), ("put it over next to the can", "next to"),
    ("set it down right in the bowl", "in"), ("place it down right by the mug", "next to"),
    ("set it down directly on the red block", "on"), ("put it down immediately to the left of the can", "left of"),
])
def test_set_it_down_right_by_a_landmark_is_a_place(text, rel):
    got = parse_command(text)
    assert (got.kind, got.pronoun, got.relation) == ("place", "it", rel), got


def test_that_one_after_a_question_is_the_one_the_answer_named(dm):
    # test scene: 1 red block, 2 blue block, 3 small red block, 4 green mug, 5 duck, 6 green block
    dm.handle("which block is closest to the duck")
    assert dm.state.get("mode") == "idle"
    shown = dm._turn.st.last_shown
    r = dm.handle("lovely. now pop that one on the green block, and the blue block too")
    assert shown is not None and [e.object for e in r.events if isinstance(e, Placed)][:1] == [shown], r.text


@pytest.mark.parametrize("text", [
    "Lovely. Last thing, pop the blue ball and the yellow ball into the bowl.",
    "one more thing, put the blue ball and the yellow ball in the bowl",
    "final step: put the blue ball and the yellow ball in the bowl",
    "ok, last job - put the blue ball and the yellow ball in the bowl",
    "the final thing: put the blue ball and the yellow ball in the bowl please",
    "the last bit: pop the blue ball and the yellow ball in the bowl",
    "and one last thing, put the blue ball and the yellow ball into the bowl",
    "right, final thing, put the blue ball and the yellow ball in the bowl",
])
def test_a_last_thing_opening_is_no_object(text):
    got = parse_plan(text)
    assert got is not None and [(s.target, s.command.destination) for s in got] == [
        ("the blue ball", "the bowl"), ("the yellow ball", "the bowl")], got
