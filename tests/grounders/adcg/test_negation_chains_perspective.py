"""Issue 13's negation, chains and perspective through the ADCG grounder, on scenes written here.

Frames (world/frames.py): a user in front has their left at -y and "near" at +x; a user at the
robot's left side (+y) has their left at +x and "near" at +y; the robot's own left is +y and
"closer to you" means nearer the base at the origin.
"""

import pytest

from grounders.adcg.negation import split
from grounders.base import Grounding
from grounders.router import Router, negation_word
from grounders.viewpoint import rephrase
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025, size="medium"):
    return SceneObject(i, "block", color, (x, y, z), size=size)


@pytest.fixture(scope="module")
def shelf() -> Scene:
    """Four blocks across the user's view (red, green, green, blue from their left); a white mug in
    front of them (toward the user); behind them (away from the user) a yellow duck on the right,
    a red mug behind the right green block and a blue can behind the red block."""
    objs = (block(1, "red", 0.5, -0.15), block(2, "green", 0.5, -0.05), block(3, "green", 0.5, 0.05),
            block(4, "blue", 0.5, 0.15), SceneObject(5, "mug", "white", (0.66, 0.0, 0.045)),
            SceneObject(6, "duck", "yellow", (0.34, 0.2, 0.03)), SceneObject(7, "mug", "red", (0.36, 0.09, 0.045)),
            SceneObject(8, "can", "blue", (0.36, -0.15, 0.06)))
    return Scene(objects=objs, user="front")


@pytest.fixture(scope="module")
def yard() -> Scene:
    """A tower of three (orange, white, black from the bottom) and, apart from it, a row of three
    purple blocks whose middle one touches its left neighbour; a lone brown block."""
    objs = (block(1, "orange", 0.45, 0.2), block(2, "white", 0.45, 0.2, 0.075), block(3, "black", 0.45, 0.2, 0.125),
            block(4, "purple", 0.6, -0.2), block(5, "purple", 0.6, -0.15), block(6, "purple", 0.6, -0.05),
            block(7, "brown", 0.35, -0.3))
    return Scene(objects=objs, user="front")


# --- negation -----------------------------------------------------------------------------------
@pytest.mark.parametrize("text, gold", [
    ("pick up a block that's not red or green", 4),
    ("the block that is neither red nor green", 4),
    ("grab the cube that isn't green, isn't red and isn't blue", None),  # no block is left
    ("any cube except the green and the red ones", 4),
    ("the mug that's not next to the duck", 5),
    ("the mug that isn't white", 7),
    ("the leftmost block that isn't red", 2),  # leftmost among the rest, not the leftmost overall
    ("the rightmost cube but not the blue one", 3),
    ("the thing that is not a block, not a mug and not a can", 6),
])
def test_negation_leaves_one_answer(grounder, shelf, text, gold):
    g = grounder.ground(text, shelf)
    if gold is None:
        assert not g.referents and g.ambiguous and g.reason, g
    else:
        assert g.referents == (gold,) and not g.ambiguous, g


def test_every_block_except_a_set(grounder, shelf):
    g = grounder.ground("every block except the two on the left", shelf)
    assert set(g.referents) == {3, 4} and not g.ambiguous, g


def test_not_the_one_asks_when_several_are_left(grounder, shelf):
    g = grounder.ground("not the blue one", shelf)
    assert g.ambiguous and 4 not in g.referents


@pytest.mark.parametrize("text, allowed", [
    ("a block that has nothing on top of it", {3, 4, 5, 6, 7}),
    ("any block that is not on another block and not under anything", {4, 5, 6, 7}),
    ("the purple block that isn't touching another", {6}),
    ("the purple one not at either end", {5}),
    ("the block that is not under anything in the tower", {3}),
])
def test_negated_facts_and_ends(grounder, yard, text, allowed):
    g = grounder.ground(text, yard)
    assert len(g.referents) == 1 and set(g.referents) <= allowed and not g.ambiguous, g


def test_negation_parts():
    neg = split("any block that is not blue not red n not yellow")
    assert [e.colors for e in neg.parts] == [("blue",), ("red",), ("yellow",)] and neg.any_
    neg = split("the one that is neither a bottle nor a can")
    assert [e.kinds for e in neg.parts] == [("bottle",), ("can",)]
    assert [e.kind for e in split("the purple one not at either end and not touching another").parts] == [
        "ends", "predicate"]
    assert split("the last but one block") is None


class _Fixed:
    """A grounder that answers every text with one grounding (the router's choice is under test)."""

    def __init__(self, name, referents, confidence, probabilities):
        self.name, self.grounding = name, Grounding("", name, referents=referents, confidence=confidence,
                                                    probabilities=probabilities)

    def ground(self, text, scene):
        return self.grounding


def test_router_keeps_adcg_when_neural_picks_what_the_negation_excludes(shelf):
    """Both asked: the neural grounder reads "the mug that isn't red" as the red mug (7); ADCG
    excluded 7, so its less confident answer stands. An answer ADCG did not exclude may still win."""
    adcg = _Fixed("adcg", (5,), 0.4, {5: 0.9, 8: 0.1})
    route = Router("auto", {"adcg": adcg, "neural": _Fixed("neural", (7,), 0.9, {7: 1.0})}).route(
        "the mug that isn't red", shelf)
    assert route.grounder == "adcg" and route.grounding.referents == (5,) and "negation" in route.reason
    route = Router("auto", {"adcg": adcg, "neural": _Fixed("neural", (8,), 0.9, {8: 1.0})}).route(
        "the thing that isn't red", shelf)
    assert route.grounder == "neural"
    assert negation_word(["the", "last", "but", "one"]) is None and negation_word(["any", "but", "it"]) == "but"


# --- chains -------------------------------------------------------------------------------------
@pytest.mark.parametrize("text, gold", [
    ("the block under the black one", 2),
    ("take the block that's directly beneath the white one", 1),
    ("the purple block closest to the tower", 6),
    ("purple nearest the brown block", 4),
    ("the block left of the one that's next to the tower", 5),
    ("find the white block, then take the purple block that's nearest to it", 6),
])
def test_chains_and_landmarks(grounder, yard, text, gold):
    g = grounder.ground(text, yard)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text", ["the mug that stands directly behind the green block on the right",
                                  "the mug sitting right behind the block which is left of the blue one",
                                  "the cup behind the cube beside the blue cube"])
def test_chains_with_clause_verbs(grounder, shelf, text):
    g = grounder.ground(text, shelf)
    assert g.referents == (7,) and not g.ambiguous, g


# --- perspective ------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def side() -> Scene:
    """The user stands at the robot's left side (+y): their left is +x (far from the robot), their
    near side +y. Blocks: 1 far from the robot, 2 near the base, 3 at the robot's left, 4 at its right;
    two mugs: 5 at x .40 toward the robot's right, 6 at x .65 (the user's left)."""
    objs = (block(1, "red", 0.72, 0.0), block(2, "blue", 0.33, 0.0), block(3, "green", 0.52, 0.22),
            block(4, "yellow", 0.52, -0.22), SceneObject(5, "mug", "white", (0.40, -0.18, 0.045)),
            SceneObject(6, "mug", "white", (0.65, -0.05, 0.045)))
    return Scene(objects=objs, user="left")


@pytest.mark.parametrize("text, gold", [
    ("the block on my left", 1), ("the block on my right", 2),
    ("the block on the robot's right", 4), ("the block on your left-hand side", 3),
    ("the block to your left as you look at me", 3),
    ("the block closest to your base", 2), ("the block nearest the robot's base", 2),
    ("the block on my side of the table", 3), ("the block far from me", 4),
    ("of the two mugs, take the one on my left", 6), ("the mug that is farthest to your right, robot", 5),
    ("I'm standing at your left side, so take the block on my right", 2),
    ("from where I stand, the cube farthest to my left", 1),
    ("take whichever block is nearer to you", 2),
])
def test_perspective_with_a_side_user(grounder, side, text, gold):
    g = grounder.ground(text, side)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, want", [
    ("i'm standing behind you, so take the red block", "take the red block"),
    ("the block on the robot's right-hand side", "the block on your right"),
    ("the one closest to the bowl", "the one next to the bowl"),
    ("the one closest to me", "the one closest to me"),
    ("of the two ducks, pick up the one on the left", "pick up the duck on the left"),
    ("grab the mug sitting just behind the can", "grab the mug behind the can"),
])
def test_phrasing(text, want):
    assert rephrase(text)[0] == want
