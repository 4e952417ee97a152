"""Where a plan's step puts things when people name the place by what is, or was, there (issue 14):
several look-alikes as the landmark ("on the green ones": the top of the stack they make; "next to
the yellow ones": touching them), the spot another object has just left ("in the gap it leaves",
"into the space the blue block left", "in the duck's old spot", "where the mug used to be"), and
"the two balls back" after two balls and nothing else of that kind moved. Scenes and sentences
written for these tests, in several wordings each, on the real sim with the scripted grounder."""

from __future__ import annotations

import math

import pytest

from chatbot.dialog.wording import COMMAND_WORDS, tidy
from chatbot.transcripts.replay import resting_ids
from world import space
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025, size="medium"):
    return SceneObject(i, "block", color, (x, y, z), size=size)


# a person at the robot's left: two green blocks stacked, two yellow ones side by side, a red and a
# blue block loose, a white mug
LOOK_ALIKES = Scene((
    block(1, "red", 0.42, 0.12), block(2, "blue", 0.62, -0.04),
    block(3, "green", 0.5, -0.2), block(4, "green", 0.5, -0.2, 0.075),
    block(5, "yellow", 0.62, 0.2), block(6, "yellow", 0.71, 0.12),
    SceneObject(7, "mug", "white", (0.36, -0.06, 0.045)),
), user="left", name="look-alikes")

# a person behind the robot; a row of four across the table, a black block to the right, an
# orange one and a duck nearer the base
GAP_ROW = Scene((
    block(1, "red", 0.52, -0.18), block(2, "blue", 0.52, -0.06), block(3, "purple", 0.52, 0.06),
    block(4, "green", 0.52, 0.18), block(5, "black", 0.68, 0.22), block(6, "orange", 0.36, -0.2),
    SceneObject(7, "duck", "yellow", (0.68, -0.16, 0.035)),
), user="behind", name="gap-row")


@pytest.mark.parametrize("text,mover", [
    ("put the red block on the green ones", 1),
    ("stack the blue block on top of the green blocks", 2),
    ("place the red cube onto those green ones", 1),
    ("could you set the blue one on the green blocks please", 2),
    ("pick up the red block and put it on the green ones", 1),
    ("move the blue block onto the two green blocks", 2),
    ("put the red block on top of the green ones, then the blue block next to the mug", 1),
    ("first the blue block on the green blocks and then the red one next to the mug", 2),
])
def test_look_alikes_stacked_as_a_landmark_are_the_top_of_their_stack(shared_dm, text, mover):
    shared_dm.new_scene(LOOK_ALIKES)
    r = shared_dm.handle(text)
    assert mover in resting_ids(shared_dm.scene, 4), r.text
    assert "Which one" not in r.text


@pytest.mark.parametrize("text,mover", [
    ("put the red block next to the yellow ones", 1),
    ("move the blue cube beside the yellow blocks", 2),
    ("set the red one down next to the two yellow blocks", 1),
    ("place the blue block next to both yellow blocks", 2),
    ("pick up the red block and put it next to the yellow ones", 1),
    ("put the blue block beside those yellow ones please", 2),
    ("put the red block next to the yellow blocks, then the blue block next to the mug", 1),
    ("hey, now set the blue cube down beside the yellow ones", 2),
])
def test_look_alikes_side_by_side_as_a_landmark_are_next_to_them_all(shared_dm, text, mover):
    shared_dm.new_scene(LOOK_ALIKES)
    r = shared_dm.handle(text)
    moved = shared_dm.scene.by_id(mover)
    assert math.dist(moved.position, LOOK_ALIKES.by_id(mover).position) > 0.01, r.text
    for member in (5, 6):
        assert space.relation_holds("next to", moved, shared_dm.scene.by_id(member), "left"), r.text
    assert "Which one" not in r.text


@pytest.mark.parametrize("text", [
    "stack the blue cube on the orange one and then drop the black cube into the gap it leaves",
    "move the blue block next to the duck and put the black block into the space it left",
    "put the blue one on the orange block, then set the black block in the hole left by it",
    "set the blue block on the orange block and after that the black one where it was",
    "put the blue block by the duck; after that put the black block in the blue block's old spot",
    "place the blue cube on the orange cube, then the black cube into the gap the blue cube left",
    "put the blue block next to the duck, then move the black block to where the blue block used to be",
    "put the blue block on the orange one and put the black block in the empty spot it left",
])
def test_the_spot_a_step_leaves_is_where_that_object_stood(shared_dm, text):
    shared_dm.new_scene(GAP_ROW)
    r = shared_dm.handle(text)
    black, blue = shared_dm.scene.by_id(5), GAP_ROW.by_id(2)
    assert math.dist(black.position[:2], blue.position[:2]) < space.MOVED_TOLERANCE, r.text
    assert math.dist(shared_dm.scene.by_id(2).position, blue.position) > 0.05


def test_where_an_object_used_to_be_keeps_its_words():
    assert {"used", "stood", "started"} <= COMMAND_WORDS  # the plan reader matches them: never a typo of 'user'
    known = {"user", "stool", "start"}
    assert tidy("put the mug where the duck used to be", known) == "put the mug where the duck used to be"
    assert tidy("put the mug where the duck stood", known) == "put the mug where the duck stood"


# two balls that moved and one that did not: "the two balls back" is the two that moved
BALLS = Scene((
    SceneObject(1, "ball", "red", (0.45, -0.2, 0.03)), SceneObject(2, "ball", "blue", (0.5, 0.02, 0.03)),
    SceneObject(3, "ball", "green", (0.62, 0.22, 0.024), size="small"),
    SceneObject(4, "block", "white", (0.66, -0.1, 0.025)), SceneObject(5, "mug", "black", (0.38, 0.2, 0.045)),
), user="front", name="balls-back")


@pytest.mark.parametrize("back", [
    "put the two balls back", "put both balls back where they were", "return the balls to where they started",
    "put the balls back", "could you put the 2 balls back please", "both balls back, thanks",
    "put the two balls back in their places", "now put the balls back how they were",
])
def test_putting_several_back_takes_the_ones_that_moved(shared_dm, back):
    shared_dm.new_scene(BALLS)
    shared_dm.handle("put the red ball next to the white block, then the blue ball next to the black mug")
    r = shared_dm.handle(back)
    for k in (1, 2, 3):
        assert math.dist(shared_dm.scene.by_id(k).position, BALLS.by_id(k).position) < space.MOVED_TOLERANCE, r.text
