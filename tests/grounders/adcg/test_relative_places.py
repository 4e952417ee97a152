"""A move's place read as one relation to a landmark (grounders/adcg/relative.py): no verb, verbs the
lexicon lacks, sides said as nouns, loose "between", a place an object holds; and a line with no verb
that only describes where an object stands stays a description. Every scene and phrasing is written
here; the user stands in front (their left is -y, toward them +x); a block is 5 cm wide, a mug 9 cm."""

import math

import pytest

from grounders.adcg import relative
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z))


@pytest.fixture(scope="module")
def table() -> Scene:
    """Red and blue blocks at the back 15 cm apart, a green block and a white mug nearer the user, a
    yellow tower of two at the back right, a row of three orange blocks at the front."""
    objs = (block(1, "red", 0.45, -0.10), block(2, "blue", 0.45, 0.05), block(3, "green", 0.62, 0.15),
            SceneObject(4, "mug", "white", (0.60, -0.15, 0.045)), block(5, "yellow", 0.40, 0.22),
            block(6, "yellow", 0.40, 0.22, 0.075),
            block(7, "orange", 0.70, -0.08), block(8, "orange", 0.70, -0.02), block(9, "orange", 0.70, 0.04))
    return Scene(objects=objs, user="front")


def where(g, scene):
    assert g.action == "place" and g.destination, g
    if g.destination.get("object") is not None:
        return scene.by_id(g.destination["object"]).position[:2]
    return g.destination["position"][:2]


def check(grounder, scene, text, moved, xy, tol=0.012):
    g = grounder.ground(text, scene)
    assert g.referents == (moved,) and not g.ambiguous, g
    assert math.dist(where(g, scene), xy) <= tol, (text, g.destination)


# the free side of the red block nearest the blue one: its right, touching plus a centimetre
@pytest.mark.parametrize("text", [
    "blue block next to red block please",
    "the blue block beside the red block",
    "blue cube by the red cube",
    "the blue one goes next to the red one",
    "blue block should go right next to the red block",
    "tuck the blue block in beside the red block",
    "park the blue block next to the red one",
    "bring the blue block over to the red block",
    "carry the blue block to the red block",
])
def test_next_to_with_no_verb_or_a_verb_the_lexicon_lacks(grounder, table, text):
    check(grounder, table, text, 2, (0.45, -0.04))


@pytest.mark.parametrize("text", [
    "red block left of the mug",
    "red block to the left of the white mug pls",
    "move the red block so it sits on the mug's left",
    "put the red block on the mug's left hand side",
    "the red block goes to the left of the mug",
    "stick the red block on the left of the mug",
    "set the red cube at the left side of the white cup",
    "red one to the mug's left",
])
def test_left_of_said_every_way(grounder, table, text):
    check(grounder, table, text, 1, (0.60, -0.23))  # the mug's 4.5 cm, the block's 2.5 and a centimetre


@pytest.mark.parametrize("text", [
    "set the red block down on the near side of the blue block",
    "put the red block on my side of the blue block",
    "red block in front of blue block",
    "put the red block on the front side of the blue one",
    "place the red cube at the front of the blue cube",
    "the red block goes in front of the blue block",
    "put the red block on the blue block's near side",
    "tuck the red block in front of the blue one",
])
def test_in_front_said_as_a_side(grounder, table, text):
    check(grounder, table, text, 1, (0.51, 0.05))


@pytest.mark.parametrize("text", [
    "move the red block to the far side of the green block",
    "put the red block at the back of the green block",
    "red block behind green block pls",
    "tuck the red block in behind the green block",
    "put the red block on the other side of the green block",
    "place the red one on the green one's far side",
    "the red block goes behind the green block",
    "put the red block in back of the green block",
])
def test_behind_said_as_a_side(grounder, table, text):
    check(grounder, table, text, 1, (0.56, 0.15))


@pytest.mark.parametrize("text", [
    "the red block, put it behind the green one",
    "behind the green block, put the red block",
    "can the red block go behind the green one",
    "and the red block behind the green one",
    "then the red cube behind the green cube",
    "red block: behind the green block",
    "put red block on green block back side",
    "I want the red block behind the green one",
])
def test_behind_said_in_other_orders(grounder, table, text):
    check(grounder, table, text, 1, (0.56, 0.15))


@pytest.mark.parametrize("text, xy", [
    ("put red block in front green block", (0.68, 0.15)),
    ("put red block on green block right side", (0.62, 0.21)),
    ("red block on right side of green block", (0.62, 0.21)),
    ("put red block at right of green block", (0.62, 0.21)),
    ("place red block near of green block", (0.62, 0.09)),  # the free side nearest it
    ("put the red block so that it touches the green block", (0.62, 0.09)),
    ("red block up against the green block", (0.62, 0.09)),
    ("could the red block go in front of the green block please", (0.68, 0.15)),
])
def test_learners_forms_and_touching(grounder, table, text, xy):
    check(grounder, table, text, 1, xy)


@pytest.mark.parametrize("text", [
    "place the green one in between the red and blue blocks",
    "green block between red and blue",
    "move the green block in the gap between the red block and the blue block",
    "set the green cube down between the red cube and the blue cube",
    "put the green block in the middle of the red block and the blue block",
    "move the green block so it sits between the red and the blue one",
    "put the green block midway between the red block and the blue block",
    "the green block goes halfway between the red block and the blue block",
    "put the green block in the space between the red and the blue block",
])
def test_between_said_loosely(grounder, table, text):
    check(grounder, table, text, 3, (0.45, -0.025))


@pytest.mark.parametrize("text", [
    "move the red block to where the green one was",
    "put the red block where the green block is",
    "put the red block in the green block's place",
    "red block where the green block stood",
    "put the red block in place of the green block",
    "move the red cube over to where the green cube used to be",
    "set the red block down at the spot where the green one was",
    "put the red one where the green one sits",
])
def test_where_an_object_stands(grounder, table, text):
    check(grounder, table, text, 1, (0.62, 0.15))


@pytest.mark.parametrize("text", [
    "red block onto the yellow tower",
    "the red block goes on top of the tower",
    "carry the red block to the tower",
    "add the red block to the tower",
    "add the red block to the top of the stack",
    "red block on top of the stack",
    "put the red block up onto the yellow stack",
    "stack the red cube on the tower",
])
def test_on_the_tower_is_its_top(grounder, table, text):
    g = grounder.ground(text, table)
    assert g.referents == (1,) and g.destination == {"object": 6}, g


@pytest.mark.parametrize("text, xy", [
    ("put the red block into the corner at the back on the left", (0.35, -0.30)),
    ("add the red block to the right end of the row", (0.70, 0.10)),
    ("tuck the red block in the front right corner", (0.70, 0.30)),
    ("red block one space toward me", (0.50, -0.10)),  # one of its own widths
    ("put the red block in front of the orange block on the right", (0.72, 0.04)),  # the front edge of the reach
])
def test_corners_ends_and_distances_with_any_verb(grounder, table, text, xy):
    check(grounder, table, text, 1, xy)


@pytest.mark.parametrize("text, got", [
    ("the yellow block on the yellow block", 6),  # the tower's top: it stands there
    ("the orange block right of the mug", None),  # three orange blocks: the words alone name none
    ("the leftmost orange block behind the mug", None),  # a head that ranks starts a description
    ("pick up the red block next to the mug", 1),
    ("take the blue block next to the red one", 2),
    ("green block, the one in front of the blue block", 3),  # an aside describes
    ("the mug, it's left of the red block i think", 4),
    ("the white mug in the front left corner", 4),  # it stands in that part of the table already
    ("red block in the top left corner", 1),
    ("the green block in the front right corner meaning near me", 3),
])
def test_a_line_that_describes_where_an_object_stands_moves_nothing(grounder, table, text, got):
    g = grounder.ground(text, table)
    assert g.action != "place", g
    if got is not None:
        assert g.referents == (got,), g


@pytest.mark.parametrize("text", ["green block in the top left corner", "the green block in the back left corner"])
def test_a_corner_with_no_verb_where_the_object_is_elsewhere(grounder, table, text):
    check(grounder, table, text, 3, (0.35, -0.30))


def test_a_measured_distance_with_no_verb_is_laid_from_the_landmarks_side(grounder, table):
    check(grounder, table, "green block two block widths left of the blue block", 3, (0.45, 0.05 - 0.025 - 0.10))


def test_a_big_mug_beside_a_small_block_keeps_its_own_footprint_clear(grounder, table):
    g = grounder.ground("white mug next to the blue block", table)
    assert g.referents == (4,)
    assert math.dist(where(g, table), (0.45, 0.05)) == pytest.approx(0.045 + 0.025 + 0.01, abs=0.003)


def test_next_to_it_names_no_landmark_of_this_line(grounder, table):
    assert relative.candidates("put the red block next to it")[0].landmarks == ("it",)
    g = grounder.ground("red block next to it", table)
    assert g.action != "place" or g.destination is None or g.referents == (1,)


@pytest.mark.parametrize("text, relation, landmarks", [
    ("put the block left of the mug next to the bowl", "next to", ("the bowl",)),
    ("the cup goes between the red and the blue blocks", "between", ("the red block", "the blue block")),
    ("put it on the mug's far side", "behind", ("the mug",)),
    ("bring me the red block", None, None),
    ("show me the block next to the mug", None, None),
    ("take the cube next to the mug", None, None),  # "take X next to Y" picks the X there
    ("take the red cube from the front row and pop it into the bowl", "in", ("the bowl",)),
])
def test_candidates(text, relation, landmarks):
    found = relative.candidates(text)
    if relation is None:
        assert not found
    else:
        assert (found[0].relation, found[0].landmarks) == (relation, landmarks)
