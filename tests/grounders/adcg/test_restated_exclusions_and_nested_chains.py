"""Chains and negation as people say them (issue 13), each class in several phrasings of this test's own,
on scenes written here:

- a member word ("top", "bottom", "highest") with a relation after its structure: the relation says which
  structure ("the top block of the tower behind the blue block"), grounders/adcg/phrases.py;
- "the block the blue one is sitting on" is the block under it, and a landmark of "under" is read whole,
  so chains of "under" nest (grounders/adcg/beneath.py);
- what is meant said again after the excluded part, with a place or a clause: "not the red one, the other
  block at the front" (grounders/adcg/negation.py);
- a negation goes to ADCG, the grounder that removes what is excluded, even beside an open word
  (grounders/router.py); a command on "it" said straight after its object, no comma: "the mug that's not
  white put it in the bowl" (grounders/antecedents.py);
- a side said of a structure is no corner: "the green one in the far right stack" (grounders/adcg/board.py).

Frames (world/frames.py): a user in front has their left at -y and "near" at +x; a user at the robot's
left (+y) has their left at +x and "near" at +y.
"""

import pytest

from grounders.router import rule_for
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z))


def tower(first, colors, x, y, skew=0.0):
    """A hand-stacked tower, bottom first, each block a little off the one below."""
    return [block(first + k, c, x + skew * (k % 2), y - skew * (k % 2), 0.025 + 0.05 * k) for k, c in enumerate(colors)]


@pytest.fixture(scope="module")
def towers_front() -> Scene:
    """User in front. A tower of three (red, green, yellow from the bottom) with a blue block in front of
    it (toward the user); a tower of two (white, black) with a red mug in front of it."""
    objs = (*tower(1, ("red", "green", "yellow"), 0.42, -0.15, 0.004), *tower(4, ("white", "black"), 0.43, 0.15),
            block(6, "blue", 0.6, -0.14), SceneObject(7, "mug", "red", (0.6, 0.16, 0.045)))
    return Scene(objects=objs, user="front")


@pytest.fixture(scope="module")
def towers_left() -> Scene:
    """User at the robot's left (+y: near them is +y, their left is +x). A tower of three (orange, purple,
    yellow) with a blue block nearer the user than it; a tower of two (green, white) with nothing near it."""
    objs = (*tower(1, ("orange", "purple", "yellow"), 0.5, -0.1, 0.005), *tower(4, ("green", "white"), 0.35, -0.1),
            block(6, "blue", 0.5, 0.06))
    return Scene(objects=objs, user="left")


@pytest.mark.parametrize("text, gold", [
    ("the top block of the tower behind the blue block", 3),
    ("grab the top of the stack behind the blue cube", 3),
    ("top one of the tower that is behind the blue block", 3),
    ("pick up the bottom block of the tower behind the blue one", 1),
    ("the highest block in the pile behind the blue block", 3),
    ("take the top block of the tower behind the mug", 5),
    ("lowest cube of the stack behind the red mug please", 4),
    ("could you get me the bottom one in the tower that's behind the mug", 4),
])
def test_a_member_word_lets_the_relation_pick_the_structure(grounder, towers_front, text, gold):
    g = grounder.ground(text, towers_front)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, gold", [
    ("the top block of the tower behind the blue block", 3),
    ("bottom block of the stack behind the blue one", 1),
    ("the highest one of the tower behind the blue block", 3),
])
def test_the_structure_picked_by_its_relation_in_the_users_view(grounder, towers_left, text, gold):
    g = grounder.ground(text, towers_left)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.fixture(scope="module")
def stacks() -> Scene:
    """User in front. A tower of four (red, yellow, green, blue from the bottom) on the user's left and a
    tower of two (white, black) on their right, both leaning a little."""
    return Scene(objects=(*tower(1, ("red", "yellow", "green", "blue"), 0.5, -0.12, 0.004),
                          *tower(5, ("white", "black"), 0.5, 0.15, 0.006)), user="front")


@pytest.mark.parametrize("text, gold", [
    ("the block the blue one is sitting on", 3),
    ("the cube that the blue cube rests on", 3),
    ("which block is the green one on", 2),
    ("the block the black one's stacked on", 5),
    ("get the one under the block the blue one's sitting on", 2),
    ("grab the block below the one underneath the blue block", 2),
    ("the one under the one under the blue one", 2),
    ("pick up the cube beneath the one under the top block of the tall tower", 2),
    ("block right under the one the blue block is on", 2),
])
def test_what_a_block_sits_on_and_nested_unders(grounder, stacks, text, gold):
    g = grounder.ground(text, stacks)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, gold", [
    ("the block underneath the yellow one in the far left stack", 1),
    ("the top block of the far right tower", 6),
    ("the one under the black block in the far right pile", 5),
])
def test_a_side_of_a_structure_is_no_corner(grounder, stacks, text, gold):
    g = grounder.ground(text, stacks)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.fixture(scope="module")
def front_pair() -> Scene:
    """User in front. A red and a green block at the front (near the user), a green block in the middle, a
    blue one at the back; at the user's left a tower of four: blue, orange, blue, orange from the bottom."""
    objs = (block(1, "red", 0.66, -0.05), block(2, "green", 0.48, 0.02), block(3, "green", 0.66, 0.1),
            block(4, "blue", 0.32, 0.1), *tower(5, ("blue", "orange", "blue", "orange"), 0.45, -0.25, 0.004))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("text, gold", [
    ("not the red one, the other block at the front", 3),
    ("Not the red block - the other one down near me", 3),
    ("not the red one, the block in front", 3),
    ("not the red cube, the other cube closest to me", 3),
    ("in the tower, not the blue ones and not the bottom one, the orange one higher up", 8),
    ("the tower - not a blue one, and not the bottom either, the orange block further up", 8),
    ("the stack, not the blue ones, the orange one lower down", 6),
    ("not the top one, the orange block in the tower", 6),
])
def test_what_is_meant_said_again_after_the_exclusion(grounder, front_pair, text, gold):
    g = grounder.ground(text, front_pair)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.fixture(scope="module")
def kitchen() -> Scene:
    """User in front. Two white mugs and a black one, a blue bowl, a yellow duck."""
    objs = (SceneObject(1, "mug", "white", (0.45, -0.2, 0.045)), SceneObject(2, "mug", "black", (0.45, 0.0, 0.045)),
            SceneObject(3, "mug", "white", (0.62, 0.2, 0.045)), SceneObject(4, "bowl", "blue", (0.65, -0.1, 0.03)),
            SceneObject(5, "duck", "yellow", (0.35, 0.2, 0.035)))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("text", [
    "the mug that's not white, the regular one",
    "the mug thats not white put it in the bowl",
    "any cup except the white ones",
    "the shiny mug that isn't white",
    "grab the mug that is not white, the ceramic one",
    "not the white mugs, the glossy one",
    "the mug which isn't white and isn't chipped",
    "gimme the mug other than the white ones, the chunky one",
])
def test_a_negation_goes_to_adcg_beside_an_open_word(kitchen, text):
    assert rule_for(text, kitchen)[0] == "adcg", rule_for(text, kitchen)


@pytest.mark.parametrize("text, gold, dest", [
    ("the mug thats not white put it in the bowl", 2, 4),
    ("the black mug put it in the bowl", 2, 4),
    ("the mug that isn't white drop it into the bowl", 2, 4),
    ("that duck put it in the blue bowl", 5, 4),
    ("the white mug near the duck place it next to the bowl", 3, None),
    ("mug on the left set it down by the duck", 1, None),
    ("yellow duck move it beside the black mug", 5, None),
    ("the mug that's neither white nor small pop it in the bowl", 2, 4),
])
def test_a_command_on_it_after_its_object_without_a_comma(grounder, kitchen, text, gold, dest):
    g = grounder.ground(text, kitchen)
    assert g.referents == (gold,) and not g.ambiguous and g.action == "place", g
    if dest is not None:
        assert g.destination == {"object": dest}, g
    else:
        assert g.destination is not None, g


@pytest.fixture(scope="module")
def back_line() -> Scene:
    """User in front. Along the back, from the user's left: a red block, a blue tower of two, a red block,
    a green block; a red block alone at the front."""
    objs = (block(1, "red", 0.36, -0.2), *tower(2, ("blue", "blue"), 0.36, -0.08), block(4, "red", 0.36, 0.04),
            block(5, "green", 0.36, 0.16), block(6, "red", 0.64, 0.0))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("text, gold", [
    ("the rightmost block along the back, not counting the green one", 4),
    ("rightmost block at the back not counting the green block", 4),
    ("the block furthest right at the back, aside from the green one", 4),
    ("leaving out the green block, the rightmost one at the back", 4),
    ("the rightmost block at the back not including the green one", 4),
    ("grab the red block at the back, not counting the one on the left", 4),
    ("any red block aside from the ones at the back", 6),
    ("the rightmost red block, not counting the one at the front", 4),
])
def test_exclusions_said_as_not_counting_aside_from_leaving_out(grounder, back_line, text, gold):
    g = grounder.ground(text, back_line)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.fixture(scope="module")
def numbered() -> Scene:
    """User behind the robot (their view is the robot's: far is +x). Two rows of white numbered blocks,
    the far row 4 2 9 and the near row 6 1 3 from the user's left (+y)."""
    far = [SceneObject(i, "block", "white", (0.62, y, 0.025), label=lab) for i, y, lab in
           ((1, 0.15, "4"), (2, 0.07, "2"), (3, -0.01, "9"))]
    near = [SceneObject(i, "block", "white", (0.42, y, 0.025), label=lab) for i, y, lab in
            ((4, 0.15, "6"), (5, 0.07, "1"), (6, -0.01, "3"))]
    return Scene(objects=(*far, *near), user="behind")


@pytest.mark.parametrize("text, gold", [
    ("the block which is behind of the number 1", 2),
    ("block behind of the 1", 2),
    ("take the one that stands behind of block 3", 3),
    ("give me the block behind of the block number 6", 1),
    ("the cube right behind of the 1 please", 2),
    ("which block is behind of the 3", 3),
    ("the block in front of the one behind of the 1", 5),
    ("pick the block which is left of the block behind of the 1", 1),
])
def test_behind_of_is_behind(grounder, numbered, text, gold):
    g = grounder.ground(text, numbered)
    assert g.referents == (gold,) and not g.ambiguous, g
