"""Towers as people name them, on scenes written for these tests: a stack whose levels follow a dash
or a comma reaches the plan reader whole (chatbot/dialog/handlers.py), a tower named by its side
("the left tower", "the stack on the right", what is left of one taken down to a block), and counts
over "that tower" / "the left tower" (chatbot/dialog/towers.py, scene_questions.py)."""

from __future__ import annotations

import pytest

from chatbot.dialog.events import Placed
from chatbot.dialog.intent import parse_command
from chatbot.dialog.scene_questions import _names_structure, answer
from chatbot.dialog.steps import parse_plan
from chatbot.transcripts.replay import resting_ids
from world.scene import Scene, SceneObject

# three small blocks in a loose cluster, an orange block apart, a duck to one side (person in front)
LOOSE = Scene((
    SceneObject(1, "block", "red", (0.42, -0.12, 0.02), size="small"),
    SceneObject(2, "block", "blue", (0.47, -0.06, 0.02), size="small"),
    SceneObject(3, "block", "green", (0.40, -0.02, 0.02), size="small"),
    SceneObject(4, "block", "orange", (0.60, 0.12, 0.025)),
    SceneObject(5, "duck", "yellow", (0.66, -0.2, 0.035)),
), user="front", name="loose-blocks")

ORDERS = [
    ("stack the small blocks on the orange block - red first, then blue, then green", (1, 2, 3)),
    ("pile the little blocks onto the orange one -- blue first, then red, then green", (2, 1, 3)),
    ("put the small blocks in a stack on the orange block - green at the bottom, then red, then blue", (3, 1, 2)),
    ("stack the small ones on top of the orange block - red first then green then blue", (1, 3, 2)),
    ("build a tower of the small blocks on the orange block - blue lowest, then green, then red", (2, 3, 1)),
    ("stack up the small blocks on the orange block - the green one first, then the blue one, then the red one",
     (3, 2, 1)),
    ("Stack the little blocks onto the orange block - red first, blue next, green last.", (1, 2, 3)),
    ("please stack the small blocks on the orange block, green first, then red, then blue", (3, 1, 2)),
]


@pytest.mark.parametrize("text,levels", ORDERS)
def test_a_said_order_after_a_dash_is_read_as_one_stack(text, levels):
    plan = parse_plan(text)
    assert plan is not None and [s.kind for s in plan] == ["stack"] and plan[0].other is not None
    colours = {1: "red", 2: "blue", 3: "green"}
    assert [next(c for c in colours.values() if c in level) for level in plan[0].order] == [colours[k] for k in levels]


@pytest.mark.parametrize("text,levels", ORDERS[::2])
def test_a_said_order_after_a_dash_builds_that_tower(shared_dm, text, levels):
    shared_dm.new_scene(LOOSE)
    r = shared_dm.handle(text)
    want = [(levels[0], 4), (levels[1], levels[0]), (levels[2], levels[1])]
    assert [(e.object, e.onto) for e in r.events if isinstance(e, Placed)] == want, r.text
    for above, below in want:
        assert above in resting_ids(shared_dm.scene, below)


# two towers side by side as the person in front sees them: left (robot's -y) 1-2-3, right 4-5; a small block apart
TWO_TOWERS = Scene((
    SceneObject(1, "block", "green", (0.50, -0.16, 0.025)),
    SceneObject(2, "block", "red", (0.50, -0.16, 0.075)),
    SceneObject(3, "block", "yellow", (0.50, -0.16, 0.125)),
    SceneObject(4, "block", "blue", (0.50, 0.16, 0.025)),
    SceneObject(5, "block", "white", (0.50, 0.16, 0.075)),
    SceneObject(6, "block", "purple", (0.66, 0.0, 0.02), size="small"),
), user="front", name="two-towers")




SIDE_COUNTS = [
    ("how many blocks are in the left tower?", "That's 3"),
    ("how many blocks are in the right tower?", "That's 2"),
    ("how many blocks are there in the tower on the left?", "That's 3"),
    ("how many blocks are in the stack on the right now?", "That's 2"),
    ("how many blocks are in the leftmost tower?", "That's 3"),
    ("how many blocks does the right tower have?", None),  # a form not read here: it never counts the wrong tower
    ("how many are in the left stack?", "That's 3"),
    ("how many blocks are on the right pile at the moment?", "That's 2"),
]


@pytest.mark.parametrize("text,says", SIDE_COUNTS)
def test_a_tower_named_by_its_side_is_counted(shared_dm, text, says):
    shared_dm.new_scene(TWO_TOWERS)
    got = shared_dm.handle(text).text
    if says is None:
        assert "That's 3" not in got and "That's 5" not in got, got
    else:
        assert says in got, got


def test_what_is_left_of_a_tower_taken_down_is_still_that_tower(shared_dm):
    shared_dm.new_scene(TWO_TOWERS)
    shared_dm.handle("put the yellow block on the white block")
    shared_dm.handle("then put the red block on the yellow block")
    assert 3 in resting_ids(shared_dm.scene, 5) and 2 in resting_ids(shared_dm.scene, 3)
    for text in ("how many blocks are left in the left tower?", "how many blocks are still in the tower on the left?"):
        assert "That's 1" in shared_dm.handle(text).text
    r = shared_dm.handle("put the purple block on the left tower")  # the base that is left, not the tall one
    assert [(e.object, e.onto) for e in r.events if isinstance(e, Placed)] == [(6, 1)], r.text


def test_a_built_tower_is_counted_as_that_tower(shared_dm):
    shared_dm.new_scene(LOOSE)
    shared_dm.handle("stack the small blocks on the orange block - red first, then blue, then green")
    for text in ("how many blocks are in that tower now, counting the orange one?", "how many blocks are in this stack?",
                 "how many blocks are in the tower now?"):
        assert "That's 4" in shared_dm.handle(text).text


@pytest.mark.parametrize("phrase,names", [
    ("the left tower", True), ("that tower", True), ("this stack", True), ("the right blue tower", True),
    ("the back row", True), ("the green block in the back row", False), ("the block left of the tower", False),
    ("the left red block", False), ("the blue block next to the left tower", False),
])
def test_a_side_or_a_demonstrative_before_the_structure_word_keeps_it_the_head(phrase, names):
    assert _names_structure(phrase) is names


def test_counting_the_left_tower_without_a_dialog():
    got = answer(parse_command("how many blocks are left in the left tower?"), TWO_TOWERS, None,
                 ground=lambda phrase: {"the left tower": [1, 2, 3]}[phrase])
    assert "That's 3" in got
