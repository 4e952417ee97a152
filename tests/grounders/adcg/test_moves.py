"""Moves as people give them (issue 13, item 7): distances in centimetres and block widths, diagonals,
table corners, "toward me", corrections in the same line, gap remarks, hurried noun phrases and
line ends. Every scene is written here; the user stands in front (their left is -y, toward them +x);
a medium block is 5 cm wide, a medium mug 9 cm."""

import pytest

from grounders.adcg import shorthand
from grounders.move_words import repair, tidy
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z))


@pytest.fixture(scope="module")
def table() -> Scene:
    """A red and a blue block at the back, a green block and a white mug nearer the user, a yellow tower
    of two at the back right."""
    objs = (block(1, "red", 0.45, -0.10), block(2, "blue", 0.45, 0.05), block(3, "green", 0.60, 0.15),
            SceneObject(4, "mug", "white", (0.60, -0.15, 0.045)), block(5, "yellow", 0.40, 0.22),
            block(6, "yellow", 0.40, 0.22, 0.075))
    return Scene(objects=objs, user="front")


def point(g):
    assert g.action == "place" and g.destination and "position" in g.destination, g
    return g.destination["position"][:2]


@pytest.mark.parametrize("text, moved, xy", [
    # from the mug's side: its 4.5 cm half-width plus the distance
    ("put the red block 5 cm left of the mug", 1, (0.60, -0.245)),
    ("put the red block 5cm to the left of the mug", 1, (0.60, -0.245)),
    # a distance from the object itself
    ("slide the green block three centimetres toward me", 3, (0.63, 0.15)),
    ("shift the green block 2 spaces to the left", 3, (0.60, 0.05)),  # two of its 5 cm widths
    ("nudge the green block left by one space", 3, (0.60, 0.10)),
    # the first slot beside a landmark is touching plus a centimetre; each further one a block's width
    ("move the red block one space right of the blue block", 1, (0.45, 0.11)),
    ("move the red block two spaces to the right of the blue block", 1, (0.45, 0.16)),
])
def test_distances(grounder, table, text, moved, xy):
    g = grounder.ground(text, table)
    assert g.referents == (moved,) and not g.ambiguous, g
    assert point(g) == pytest.approx(xy, abs=0.006)


def test_a_distance_with_no_side_is_on_the_side_the_object_is_now(grounder, table):
    g = grounder.ground("set the blue block a block's width away from the mug", table)
    x, y = point(g)
    assert (x - 0.60) < 0 and (y + 0.15) > 0  # toward where the blue block stands (behind and right of the mug)
    assert ((x - 0.60) ** 2 + (y + 0.15) ** 2) ** 0.5 == pytest.approx(0.045 + 0.05, abs=0.005)


def test_diagonally_behind_a_tower_corners_touching(grounder, table):
    g = grounder.ground("place the blue block diagonally behind the tower, corners touching", table)
    assert g.referents == (2,)
    # behind is away from the user (-x); the blue block stands to the tower's left (-y), so that corner
    assert point(g) == pytest.approx((0.35, 0.17), abs=0.006)


def test_diagonal_with_both_sides_named(grounder, table):
    g = grounder.ground("put the red block diagonally in front of and to the right of the mug", table)
    assert point(g) == pytest.approx((0.68, -0.07), abs=0.006)  # a gap of 1 cm at the corner


@pytest.mark.parametrize("text, xy", [
    ("put the red block in the back right corner", (0.35, 0.30)),
    ("put the red block in the upper-left hand corner of the table", (0.35, -0.30)),
    ("move the red block to the near left corner", (0.70, -0.30)),
    ("move the green block to the middle of the table", (0.525, 0.0)),
    ("put the green block on the left side of the table", (0.525, -0.25)),
])
def test_table_corners_and_regions(grounder, table, text, xy):
    assert point(grounder.ground(text, table)) == pytest.approx(xy, abs=0.006)


def test_toward_me_keeps_its_left_right_place(grounder, table):
    x, y = point(grounder.ground("slide the red block toward me", table))
    assert x > 0.60 and y == pytest.approx(-0.10, abs=0.005)


def test_under_is_said_not_done(grounder, table):
    g = grounder.ground("put the red block under the mug", table)
    assert g.ambiguous and g.destination is None and "under" in g.reason and g.referents == (1,)


@pytest.mark.parametrize("text, xy", [
    # beside a landmark: touching plus a centimetre on the named side, not ten centimetres off
    ("put the red block next to the blue block on its right", (0.45, 0.11)),
    ("put the green block in front of the mug, a block's width away from it", (0.695, -0.15)),
    ("put the green block in front of the mug with a little gap, about a centimetre", (0.68, -0.15)),
    ("put the red block behind the mug by behind i mean on the far side of it from me", (0.52, -0.15)),
    ("move the red block to the right of the blue block from my point of view leaving a small gap", (0.45, 0.11)),
])
def test_gap_remarks_and_named_sides(grounder, table, text, xy):
    g = grounder.ground(text, table)
    assert not g.ambiguous, g
    assert point(g) == pytest.approx(xy, abs=0.006)


def test_a_correction_replaces_the_destination(grounder, table):
    g = grounder.ground("move the red block two spaces right of the blue block, no wait, one space right of "
                        "the blue block", table)
    assert g.referents == (1,) and point(g) == pytest.approx((0.45, 0.11), abs=0.006)
    g = grounder.ground("put the blue block on the green block hmm no, put it in front of the mug instead", table)
    assert g.referents == (2,) and point(g) == pytest.approx((0.68, -0.15), abs=0.006)


def test_repair_leaves_an_object_correction_alone():
    assert repair("put the red block on the mug no the blue block") == "put the red block on the mug no the blue block"
    assert tidy("pick up the red block with a little gap") == ("pick up the red block with a little gap", ())


@pytest.fixture(scope="module")
def two_rows() -> Scene:
    """A red row and a blue row across the user's view (7 cm apart), a green block in front, a red tower."""
    objs = tuple(block(i + 1, "red", 0.40, -0.14 + 0.07 * i) for i in range(4))
    objs += tuple(block(i + 5, "blue", 0.55, -0.14 + 0.07 * i) for i in range(3))
    objs += (block(8, "green", 0.70, 0.20), block(9, "red", 0.68, -0.25), block(10, "red", 0.68, -0.25, 0.075),
             block(11, "white", 0.70, 0.05))
    return Scene(objects=objs, user="front")


def test_the_end_of_a_row_named_by_its_colour_at_its_own_spacing(grounder, two_rows):
    g = grounder.ground("put the green block at the left end of the blue row", two_rows)
    assert point(g) == pytest.approx((0.55, -0.21), abs=0.006)  # one 7 cm spacing past block 5
    g = grounder.ground("green one -> right end of the blue row", two_rows)
    assert g.action == "place" and point(g) == pytest.approx((0.55, 0.07), abs=0.006)


def test_on_a_stack_named_by_its_colour_is_on_its_top(grounder, two_rows):
    g = grounder.ground("put the white block on the red stack", two_rows)
    assert g.referents == (11,) and g.destination == {"object": 10}


@pytest.mark.parametrize("text, plain", [
    ("put the top white on the stack", "put the top white one on the stack"),
    ("grab black", "grab black one"),
    ("the red block that is not blue", "the red block that is not blue"),
    ("put the tall towers top on the mug", "put the top block of the tall tower on the mug"),
    ("move the right end row block 1 space right", "move the block at the right end of the row 1 space right"),
    ("move far-end blue 2 spaces left", "move the blue one at the far end 2 spaces left"),
    ("move right end of far row 1 space right", "move the block at the right end of the far row 1 space right"),
])
def test_hurried_noun_phrases(text, plain):
    assert shorthand.plain(text) == plain


def test_hurried_moves_ground(grounder, two_rows):
    g = grounder.ground("move the right end blue 1 space left", two_rows)
    assert g.referents == (7,) and point(g) == pytest.approx((0.55, -0.05), abs=0.006)  # block 7 stands at y 0


def test_a_touching_remark_after_a_distance_changes_nothing(grounder, table):
    g = grounder.ground("shift the green block one space to the left so that it ends up touching the blue one", table)
    assert g.referents == (3,) and not g.ambiguous and point(g) == pytest.approx((0.60, 0.10), abs=0.006)


def test_an_end_in_the_object_words_is_not_the_destination():
    from grounders.adcg.moves import split_end
    assert split_end("put the block at the left end of the row on top of the mug") is None
    assert split_end("put the mug at the far end of the row on the left").line == "the row on the left"
