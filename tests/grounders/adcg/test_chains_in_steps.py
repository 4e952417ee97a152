"""Chains of relations and viewpoint words, each meaning said many ways, on scenes written here
(issue 13: "chains" and "perspective"; session 8, written before reading any test line).

A chain nests under its landmark however it is said: in one noun phrase ("the cube left of the one
behind the mug"), in steps with a back-reference ("behind the mug there's a block; take the one left
of it", grounders/antecedents.py), with what the landmark has beside it ("the bowl with the ball
beside it"), and with the antecedent as a destination ("there's a bowl near the duck; drop the ball
into it"). Viewpoint words: the person's and the robot's sides, nearness to either, and the robot's
view said once for the line ("the leftmost mug from your point of view", grounders/viewpoint.py).
A which-question is answered by pointing (grounders/asked.py). Chains and distances from the robot
go to ADCG in the auto mode (grounders/router.py).
"""

import math

import pytest

from grounders.antecedents import possessed, resolve
from grounders.asked import action
from grounders.router import rule_for
from world.scene import Scene, SceneObject


def _o(i, kind, color, x, y, z=None):
    return SceneObject(i, kind, color, (x, y, 0.025 if z is None else z))


@pytest.fixture(scope="module")
def yard() -> Scene:
    """The user in front (their left is -y, 'behind' is toward the robot, -x). A red mug near the
    user; behind it a blue block, with a green block to its left and a yellow one to its right; a
    white block behind the blue one; a teddy and a bowl on the right, a duck and a red block on the left."""
    return Scene(objects=(
        _o(1, "mug", "red", 0.62, 0.0, 0.045), _o(2, "block", "blue", 0.46, 0.0), _o(3, "block", "green", 0.46, -0.13),
        _o(4, "block", "yellow", 0.46, 0.13), _o(5, "teddy", "brown", 0.40, 0.30, 0.06), _o(6, "duck", "yellow", 0.40, -0.30, 0.035),
        _o(7, "block", "red", 0.56, -0.30), _o(8, "bowl", "white", 0.62, 0.28, 0.03), _o(9, "block", "white", 0.34, 0.0)),
        user="front")


@pytest.fixture(scope="module")
def kitchen() -> Scene:
    """The user in front. A teddy with a red can beside it and a green block in front of the can; a
    white bowl with an orange ball beside it and a green mug behind the bowl; a blue bowl with a
    yellow mug behind it; a duck at the back left."""
    return Scene(objects=(
        _o(1, "teddy", "brown", 0.40, 0.26, 0.06), _o(2, "can", "red", 0.40, 0.14, 0.055), _o(3, "block", "green", 0.56, 0.14),
        _o(4, "block", "blue", 0.56, -0.04), _o(5, "bowl", "white", 0.60, -0.24, 0.03), _o(6, "ball", "orange", 0.60, -0.38, 0.03),
        _o(7, "mug", "green", 0.46, -0.24, 0.045), _o(8, "bowl", "blue", 0.39, -0.02, 0.03), _o(9, "mug", "yellow", 0.27, -0.02, 0.045),
        _o(10, "duck", "yellow", 0.30, -0.26, 0.035)), user="front")


@pytest.fixture(scope="module")
def porch() -> Scene:
    """The user at the robot's left (+y; their left is +x). A duck with a blue bowl beside it, a
    white bowl across the table, a red ball at the user's edge, a green block and a white mug."""
    return Scene(objects=(
        _o(1, "duck", "yellow", 0.50, -0.26, 0.035), _o(2, "bowl", "blue", 0.50, -0.10, 0.03),
        _o(3, "bowl", "white", 0.72, 0.20, 0.03), _o(4, "ball", "red", 0.40, 0.22, 0.03), _o(5, "block", "green", 0.62, 0.04),
        _o(6, "mug", "white", 0.33, -0.06, 0.045)), user="left")


@pytest.fixture(scope="module")
def corner() -> Scene:
    """The user at the robot's right (-y; their left is -x, toward the robot). Four mugs, none in
    line: red near the base on the robot's left, blue far on the robot's left, green near the base on
    the robot's right (nearest the user), yellow far on the robot's right; a block and a duck between."""
    return Scene(objects=(
        _o(1, "mug", "red", 0.33, 0.20, 0.045), _o(2, "mug", "blue", 0.70, 0.24, 0.045), _o(3, "mug", "green", 0.40, -0.25, 0.045),
        _o(4, "mug", "yellow", 0.74, -0.20, 0.045), _o(5, "block", "red", 0.52, -0.02), _o(6, "duck", "yellow", 0.55, 0.10, 0.035)),
        user="right")


def _sure(g, gold):
    return g.referents == (gold,) and not g.ambiguous


@pytest.mark.parametrize("text", [
    "the cube left of the one behind the mug", "grab the block that's left of the one that is behind the mug",
    "take the block to the left of the thing behind the mug", "the block left of the block which is behind the mug",
    "block left of the one behind the mug pls", "pick up the cube on the left of whatever is behind the mug",
    "the one left of the one behind the mug", "i want the block that sits left of the block that sits behind the mug",
    "could you get me the block to the left of that one behind the mug",
])
def test_a_chain_in_one_phrase(grounder, yard, text):
    assert _sure(grounder.ground(text, yard), 3)


@pytest.mark.parametrize("text", [
    "behind the mug there's a block; take the one left of it",
    "There's a block behind the mug. Grab the one to the left of it.",
    "see the block behind the mug? the cube left of that one",
    "there is a blue block behind the mug, take the block on its left",
    "look behind the mug, there's a block - pick up the one just left of it",
    "find the block behind the mug, then take the one to its left",
    "a block sits behind the mug; i want the block left of it",
    "Behind the mug is a block. Left of that block is the one I want.",
    "the mug has a block behind it; get the block left of that",
    "first the block behind the mug, then the block left of it - that one",
    "whats behind the mug? take the one left of that",
])
def test_a_chain_said_in_steps(grounder, yard, text):
    assert _sure(grounder.ground(text, yard), 3)


@pytest.mark.parametrize("text, gold", [
    ("the block in front of the thing next to the teddy", 3), ("grab the block that's in front of the thing next to the teddy", 3),
    ("the cube in front of the one beside the teddy bear", 3), ("take the block which is in front of the object by the teddy", 3),
    ("block in front of whatever's next to the teddy", 3), ("get the block that's in front of the can that's beside the teddy", 3),
    ("pick up the cube sitting in front of the item next to the teddy", 3),
    ("the cup behind the one behind the blue cube", 9), ("the mug behind the thing that's behind the blue block", 9),
])
def test_a_chain_through_a_thing(grounder, kitchen, text, gold):
    assert _sure(grounder.ground(text, kitchen), gold)


@pytest.mark.parametrize("text", [
    "the mug by the bowl that has the ball next to it", "the mug by the bowl with the ball beside it",
    "the cup beside the bowl the ball is next to", "the mug near the bowl which has a ball by it",
    "grab the mug next to the bowl that's got the ball beside it", "the mug beside the bowl having the orange ball near it",
    "take the cup by the bowl with a ball next to it", "the mug next to the bowl the orange ball sits beside",
])
def test_a_landmark_named_by_what_it_has_beside_it(grounder, kitchen, text):
    assert _sure(grounder.ground(text, kitchen), 7)


@pytest.mark.parametrize("text", [
    "there's a bowl near the duck; drop the ball into it", "see the bowl by the duck? put the ball in it",
    "next to the duck is a bowl - put the red ball in that one", "there is a bowl beside the duck, place the ball inside it",
    "find the bowl near the duck and then drop the ball into it", "a bowl sits next to the duck. pop the ball in it please",
    "you will see a bowl next to the duck, put the ball into it", "there's a blue bowl close to the duck, put the ball in that bowl",
])
def test_a_destination_named_earlier_in_the_line(grounder, porch, text):
    g = grounder.ground(text, porch)
    d = g.destination or {}
    point = d.get("position") or (porch.by_id(d["object"]).position if "object" in d else None)
    assert _sure(g, 4) and g.action == "place" and point is not None, g
    assert math.dist(point[:2], porch.by_id(2).position[:2]) <= 0.05, g


@pytest.mark.parametrize("text", [
    "pick up the red block and put it on the blue one",  # a plan of two steps: the dialog's
    "there's a row at the back; take its middle block",  # a structure's member: framing.py's
    "take the red block", "put it next to the mug",
])
def test_what_is_no_chain_said_in_steps_is_left_alone(text):
    assert resolve(text) == (text, None) and possessed(text) == (text, None)


@pytest.mark.parametrize("text, gold", [
    *[(t, 2) for t in ("the mug furthest to your left, robot", "robot, the mug on your far left",
                       "grab the mug that's the most to the robot's left", "the leftmost mug from your point of view",
                       "take the mug at your extreme left", "the mug most to your left - your left, not mine",
                       "the mug farthest over on the robot's left-hand side", "your leftmost mug please")],
    *[(t, 1) for t in ("the mug closest to you", "the mug nearest the robot", "the mug nearest to your base",
                       "grab the mug closest to the robot", "the mug that is the closest to you, robot",
                       "of the mugs, the one most near you", "the mug nearest u", "robot, the mug on your side")],
    *[(t, 3) for t in ("the mug closest to me", "the mug on my side of the table", "the mug nearest to where i am standing",
                       "grab the mug that's nearest me", "the mug right in front of me", "take the mug on my side",
                       "the mug that's the closest to me from where i stand", "gimme the mug nearest to me",
                       "the mug furthest to the robot's right", "the mug most to your right")],
    *[(t, 4) for t in ("the mug furthest to my right", "the mug on my far right", "from where i stand, the rightmost mug",
                       "the mug the most to my right", "my rightmost mug", "the mug at my right end",
                       "the mug that's furthest right as i see it", "the rightmost mug as I see it, not as you do")],
])
def test_whose_side_and_whose_nearness(grounder, corner, text, gold):
    assert _sure(grounder.ground(text, corner), gold)


@pytest.mark.parametrize("text", [
    "which blue block is farthest to your left?", "robot, which pink block is most close to you?",
    "in the left col which blk is closest to you", "Which mug is nearest to you? Point it out to me.",
    "which one's left of the mug", "so, which of the cubes is the red one", "tell me which block sits behind the bowl",
    "the green one - show me which", "which ball would you say is nearest me",
])
def test_a_which_question_is_answered_by_pointing(text):
    assert action(text, None) == "point" and action(text, "pick") == "pick"


@pytest.mark.parametrize("text", [
    "the block which is behind the mug", "the cube which sits left of the bowl", "the mug which is more near to me",
    "the block of the row which is the most close to you", "a ball", "the one that is red",
    "the red block alone, which is not in the row", "the mug, which sits by the bowl",
])
def test_a_relative_which_asks_nothing(text):
    assert action(text, None) is None


@pytest.mark.parametrize("text", [
    "the cube left of the one behind the mug", "there's a block behind the mug; take the one left of it",
    "the mug closest to you", "the mug the farthest away from the robot", "the red one nearest me",
])
def test_chains_and_the_robots_distance_go_to_adcg(kitchen, text):
    assert rule_for(text, kitchen)[0] == "adcg"


@pytest.mark.parametrize("text", [
    "i'm standing on your right - so my left is near you - take the mug furthest to my left",
    "i'm on your right side: the mug furthest to my left",
    "i'm at your right, so my left is toward your base: take the mug farthest to my left",
    "i am standing to your right \u2014 grab the mug furthest to my left",
    "i'm over on your right; my left is by your base. the mug the most to my left",
    "i'm by your right arm - the mug on my far left please",
    "from where i stand, at your right, the mug furthest to my left",
    "i'm at the robot's right side, so the mugs run from my left to my right: the leftmost mug, please",
])
def test_a_stance_and_its_statement_said_with_a_dash_or_a_colon(grounder, corner, text):
    assert _sure(grounder.ground(text, corner), 1)


@pytest.fixture(scope="module")
def behind() -> Scene:
    """The user behind the robot (their view is the robot's: left +y, near -x). Red blocks near (1)
    and far (2) on the left, blue blocks near (3) and far (4) on the right, a mug and a teddy between."""
    return Scene(objects=(
        _o(1, "block", "red", 0.40, 0.22), _o(2, "block", "red", 0.68, 0.18), _o(3, "block", "blue", 0.45, -0.20),
        _o(4, "block", "blue", 0.72, -0.26), _o(5, "mug", "white", 0.55, 0.0, 0.045), _o(6, "teddy", "brown", 0.80, 0.02, 0.06)),
        user="behind")


@pytest.mark.parametrize("text, gold", [
    ("i'm behind you, so your left is my left too: the red block nearest me", 1),
    ("from where i stand, the red block on my left that's nearest you", 1), ("the red one on my side", 1),
    ("the red block farthest from me", 2), ("the red block beyond the mug", 2),
    ("the blue block on the right, far from you", 4), ("of the blue blocks, the one farther from you, robot", 4),
    ("i'm right behind you, so take the blue block furthest away on our right", 4),
    ("the blue block on your right that's closer to you", 3),
])
def test_the_person_behind_shares_the_robots_view(grounder, behind, text, gold):
    assert _sure(grounder.ground(text, behind), gold)
