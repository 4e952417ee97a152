"""Moves with the remarks people add around the destination (issue 13, item 7): commas, "touching it",
"close to it", what the move makes ("so the row is four long"), a stacking place said twice, a
second place that replaces the first, learners' prepositions ("between of", "at right of"), and
distances after a label or an adverb ("one space more to the left"). Every scene is written here;
the user stands in front (their left is -y, toward them +x); a medium block is 5 cm wide."""

import pytest

from grounders.move_words import tidy
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025, label=None):
    return SceneObject(i, "block", color, (x, y, z), label=label)


@pytest.fixture(scope="module")
def desk() -> Scene:
    """A purple block and a white bowl at the front, an orange block at the back left, a short tower of
    a grey block under a pink one at the back right, and a black block labelled 1 in the middle."""
    objs = (block(1, "purple", 0.62, -0.12), SceneObject(2, "bowl", "white", (0.62, 0.12, 0.03)),
            block(3, "orange", 0.40, -0.20), block(4, "gray", 0.40, 0.20), block(5, "pink", 0.40, 0.20, 0.075),
            block(6, "black", 0.50, 0.0, label="1"))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("said, plain", [
    ("put the cube next to the vase, on its left, touching it.", "put the cube left of the vase"),
    ("place the cup in front of the jug, near to it", "place the cup in front of the jug"),
    ("set the cup behind the jug, just about touching", "set the cup behind the jug"),
    ("set the cup behind the jug, a hair apart, not touching", "set the cup behind the jug"),
    ("put it at the left end of the line, so the line is four long.", "put it at the left end of the line"),
    ("put the cube on top of the low stack, so both stacks end up two high", "put the cube on top of the low stack"),
    ("put the cube at the end of the grey line, the far end", "put the cube at the far end of the grey line"),
    ("slide the cube until it touches the vase", "slide the cube next to the vase"),
    ("put the cube into the tin", "put the cube in the tin"),
    ("put the cube inside of the tin", "put the cube in the tin"),
    ("put the cube between of the two tins", "put the cube between the two tins"),
    ("put the cube at right of the tin", "put the cube right of the tin"),
    ("put the cube to top of the stack", "put the cube on top of the stack"),
    ("shift the cube one space backward, away from me", "shift the cube one space away from me"),
    ("put the cube on the low stack, on top of the grey one there", "put the cube on the low stack"),
    ("put the cube on top of the two grey ones, the low stack", "put the cube on top of the low stack"),
    ("move the cube over to the group and set it on top of the cube nearest me",
     "set the cube on top of the cube nearest me"),
    ("take the cube and put it left of the vase, touching it", "take the cube and put it left of the vase"),
    ("move the cube out of the group and set it right behind the vase", "set the cube from the group behind the vase"),
    ("move the cube so it's right beside the vase", "move the cube beside the vase"),
    ("put the cube at the near end of the line, touching the grey one there, so the line has four",
     "put the cube at the near end of the line"),
    ("push the cube three spaces' worth to the left, out past the end of its line", "push the cube three spaces to the left"),
    ("scoot the cube one space toward me, just a nudge, it mustn't knock the vase", "scoot the cube one space toward me"),
    ("move the cube to the left end of the line, like the next one of the line", "move the cube to the left end of the line"),
    ("put the low stack's top on the tall one", "put the low stack's top onto the tall stack"),
    ("put the cube beside the low stack's top next to the tall one", "put the cube beside the low stack's top next to the tall stack"),
    ("move the cube to the right of the vase - right as i see it, from over here", "move the cube to the right of the vase"),
    ("move the cube so it sits just left of the vase - my left - with a little gap", "move the cube left of the vase"),
    ("move the cube from the near end of the grey line over to the other end, just past the vase",
     "move the cube from the near end of the grey line over to the other end of the grey line"),
])
def test_remarks_become_the_plain_place(said, plain):
    assert tidy(said)[0] == plain


@pytest.mark.parametrize("said", [
    "put it near to it",  # the only place named: it stays
    "set it on the tall stack on the left",  # a place said once, then which stack
    "move the cube to the left and put it down",  # the second part names no place
    "place it diagonally behind the vase, corners touching",  # the corner is the place
    "pick up the cube touching the vase",  # no move at all
    "put the cube from the stack on the small one",  # 'small' is a block's size: the one is a block
    "put the cube past the end of the line",  # no distance: the end is the place
])
def test_remarks_that_are_the_place_stay(said):
    assert tidy(said)[0] == " ".join(said.replace(",", " ").split())


def point(g):
    assert g.action == "place" and g.destination and "position" in g.destination, g
    return g.destination["position"][:2]


@pytest.mark.parametrize("text, moved, xy", [
    # touching plus a centimetre on the named side: the remark after the comma says no more
    ("put the orange block in front of the purple block, touching it", 3, (0.68, -0.12)),
    ("put the orange block next to the purple block, on its left, near to it", 3, (0.62, -0.18)),
    ("put the orange block at right of the purple block", 3, (0.62, -0.06)),
    # a distance after an adverb the normalizer rewrites, and a learner's "at right"
    ("move the orange block one space more to the left", 3, (0.40, -0.25)),
    ("move the orange block so it is two blocks more at right", 3, (0.40, -0.10)),
    ("slide the orange block one block more close to me", 3, (0.45, -0.20)),
    # "one" before a distance unit is a count, though a block is labelled 1
    ("move the purple block one block to my right", 1, (0.62, -0.07)),
    ("move block 1 one space toward me", 6, (0.55, 0.0)),
    # a colour before a label stays in the label's noun phrase
    ("slide the black 1 block two blocks' worth to the left", 6, (0.50, -0.10)),
])
def test_distances_and_sides_with_remarks(grounder, desk, text, moved, xy):
    g = grounder.ground(text, desk)
    assert g.referents == (moved,) and not g.ambiguous, g
    assert point(g) == pytest.approx(xy, abs=0.006)


def test_a_colour_that_the_labelled_block_lacks_asks(grounder, desk):
    g = grounder.ground("move the white 1 block one space to the left", desk)
    assert g.ambiguous and "white" in g.reason, g


@pytest.mark.parametrize("text", [
    "put the orange block on the short tower, on top of the pink block there",
    "put the orange block on top of the tower - right on the pink one, carefully",
    "put the orange block on top of the short tower, so it's three high",
])
def test_a_stacking_place_said_twice_is_the_stacks_top(grounder, desk, text):
    g = grounder.ground(text, desk)
    assert g.referents == (3,) and g.destination == {"object": 5}, g


def test_into_the_bowl_is_in_it(grounder, desk):
    g = grounder.ground("drop the orange block into the white bowl", desk)
    assert g.referents == (3,) and g.destination == {"object": 2} and not g.ambiguous, g


@pytest.mark.parametrize("text", [
    "put the block left of the purple block on top of the pink block",
    "put the block at the far left on top of the short tower",
    "stack the block on the left onto the pink one",
])
def test_an_object_described_by_its_own_place_then_on_top_of(grounder, desk, text):
    g = grounder.ground(text, desk)
    assert g.referents == (3,) and g.action == "place" and g.destination == {"object": 5}, g


def test_the_other_end_of_the_row_it_came_from(grounder):
    row = Scene(objects=(block(1, "red", 0.5, -0.1), block(2, "green", 0.5, 0.0), block(3, "blue", 0.5, 0.1),
                         block(4, "yellow", 0.35, 0.25)), user="front")
    g = grounder.ground("move the red block from the left end of the row over to the other end, past the blue one", row)
    assert g.referents == (1,) and point(g) == pytest.approx((0.5, 0.2), abs=0.006), g


def test_an_object_found_with_no_landmark_to_put_it_on_asks_where(grounder, desk):
    g = grounder.ground("put the block left of the purple block on top of the green one", desk)
    assert g.referents == (3,) and g.ambiguous and g.destination is None and "green" in g.reason, g
