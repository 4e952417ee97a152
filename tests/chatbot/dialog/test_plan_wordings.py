"""Ways people word a plan's steps that the plan reader rewrites (chatbot/dialog/step_forms.py, steps.py):
the object said first with where it belongs ("the mug goes next to the duck"), "on the far / near side
of X" as behind / in front of it, a change of mind or a laugh before the command ("hmm no, ...",
"lol jk ..."), and "pile X on Y". Sentences written for these tests, several wordings each."""

from __future__ import annotations

import math

import pytest

from chatbot.dialog.steps import parse_plan
from chatbot.transcripts.replay import resting_ids
from world import space
from world.scene import Scene, SceneObject


def moves_of(text):
    steps = parse_plan(text)
    return None if steps is None else [(s.kind, s.target, s.command.relation, s.command.destination) for s in steps]


@pytest.mark.parametrize("text,want", [
    ("the mug goes next to the duck", [("move", "the mug", "next to", "the duck")]),
    ("The red block should go on the blue one.", [("move", "the red block", "on", "the blue one")]),
    ("and the little ball needs to go in the bowl", [("move", "the little ball", "in", "the bowl")]),
    ("the green cube has to be behind the can", [("move", "the green cube", "behind", "the can")]),
    ("ok so the teddy belongs beside the white mug", [("move", "the teddy", "next to", "the white mug")]),
    ("the yellow block goes at the right end of the row", [("move", "the yellow block", "end", "the row")]),
    ("the cup should be in front of the bottle, then the duck goes on the tray",
     [("move", "the cup", "in front of", "the bottle"), ("move", "the duck", "on", "the tray")]),
    ("first the ball must be in the bowl and the block goes left of the mug",
     [("move", "the ball", "in", "the bowl"), ("move", "the block", "left of", "the mug")]),
])
def test_the_object_said_first_with_where_it_belongs_is_a_move(text, want):
    assert moves_of(text) == want


def test_saying_where_something_is_stays_a_statement():
    assert parse_plan("the ball is in the bowl") is None
    assert parse_plan("the mug is behind the can") is None


@pytest.mark.parametrize("text,relation", [
    ("put the duck on the far side of the mug", "behind"),
    ("move the ball to the far side of the bowl", "behind"),
    ("set the can down on the back side of the bottle", "behind"),
    ("place the cube on the near side of the duck", "in front of"),
    ("put the red one to the front side of the teddy", "in front of"),
    ("move the mug over the far side of the can", "behind"),
    ("put the lego on the closer side of the bowl", "in front of"),
    ("the duck goes on the further side of the block", "behind"),
])
def test_the_far_or_near_side_of_a_landmark_is_behind_or_in_front_of_it(text, relation):
    (step,) = parse_plan(text)
    assert step.command.relation == relation and step.command.destination.split()[-1] in text.split()[-1]


@pytest.mark.parametrize("text,kind", [
    ("hmm, no, return the yellow cup to its spot", "put_back"),
    ("no, put it on the mug instead", "move"),
    ("nah put the duck next to the teddy", "move"),
    ("haha jk, put both of them back", "put_back"),
    ("I changed my mind, the pink block back where it was", "put_back"),
    ("scratch that, put the cup in the bowl", "move"),
    ("on second thought, put the block behind the can", "move"),
    ("haha ok, put the ball next to the duck", "move"),
])
def test_a_change_of_mind_before_the_command_is_not_read_as_an_answer(text, kind):
    steps = parse_plan(text)
    assert steps is not None and [s.kind for s in steps] == [kind], steps


def test_pile_onto_is_a_move_of_each_onto_the_last():
    (take, pile) = parse_plan("take the blue cubes and pile them onto the grey one")
    assert (pile.kind, pile.pronoun, pile.command.relation, pile.command.destination) == ("move", "them", "on",
                                                                                       "the grey one")
    assert parse_plan("pile up the blue blocks")[0].kind == "stack"


# a person in front (toward +x); a mug and a teddy with room round them, a duck, a ball, a red block
TABLE = Scene((
    SceneObject(1, "mug", "white", (0.5, -0.12, 0.045)), SceneObject(2, "teddy", "brown", (0.52, 0.2, 0.061)),
    SceneObject(3, "duck", "yellow", (0.66, 0.02, 0.035)), SceneObject(4, "ball", "red", (0.38, 0.08, 0.03)),
    SceneObject(5, "block", "blue", (0.66, -0.25, 0.025)), SceneObject(6, "block", "red", (0.4, -0.28, 0.025)),
), user="front", name="wordings")


@pytest.mark.parametrize("text,mover,relation,landmark", [
    ("the duck goes next to the teddy", 3, "next to", 2),
    ("hmm no, the ball should be next to the mug", 4, "next to", 1),
    ("the red block needs to go on the blue block", 6, "on", 5),
    ("put the ball on the near side of the teddy", 4, "in front of", 2),
])
def test_the_rewritten_forms_move_things_on_the_sim(shared_dm, text, mover, relation, landmark):
    shared_dm.new_scene(TABLE)
    r = shared_dm.handle(text)
    scene = shared_dm.scene
    if relation == "on":
        assert mover in resting_ids(scene, landmark), r.text
    else:
        assert math.dist(scene.by_id(mover).position, TABLE.by_id(mover).position) > 0.01, r.text
        assert space.relation_holds(relation, scene.by_id(mover), scene.by_id(landmark), "front"), r.text


@pytest.mark.parametrize("text,want", [
    ("could you be a dear and put the cup in the bowl", [("move", "the cup", "in", "the bowl")]),
    ("be a love and set the duck next to the mug, then the ball on the tray",
     [("move", "the duck", "next to", "the mug"), ("move", "the ball", "on", "the tray")]),
    ("put the red block on the blue one for me, dear", [("move", "the red block", "on", "the blue one")]),
    ("move the mug behind the can for me please", [("move", "the mug", "behind", "the can")]),
    ("do me a favour and put the teddy beside the bottle", [("move", "the teddy", "next to", "the bottle")]),
    ("place the ball in the bowl, mate, and the duck on the block",
     [("move", "the ball", "in", "the bowl"), ("move", "the duck", "on", "the block")]),
    ("would you be a star and move the can left of the mug", [("move", "the can", "left of", "the mug")]),
    ("set the cube in front of the duck for me, love", [("move", "the cube", "in front of", "the duck")]),
])
def test_words_said_to_the_robot_are_not_part_of_a_step(text, want):
    assert moves_of(text) == want


@pytest.mark.parametrize("text", [
    "pick it off again and set it back", "lift it off and put it next to the mug", "take that off and hand it to me",
    "get it off again, then put it on the tray", "pick it off and set it down behind the can",
    "now take it off and put it in the bowl", "lift that one off and put it back", "lift it off once more and put it by the duck",
])
def test_taking_it_off_is_the_object_just_named(text):
    take = parse_plan(text)[0]
    assert (take.kind, take.target) == ("pick", None) and take.pronoun in ("it", "that", "that one")
