"""Destinations where a person sees them (issue 13 item 7), on tables of our own laid in the user's
frame and grounded for all four places the user can stand:

- a line's end is past the whole line as the person sees it: a hand-laid row or column with one wider
  gap (up to about twice the rest) is one line, and the next slot is one of its usual spacings on;
  a diagonal and a slanting line are lines too;
- "between the two mugs", "between both mugs", "in between the pair of mugs": a plural naming the only
  two there are is the pair, with nothing to ask;
- a side said after "next to it" when the landmark was named first ("the bowl - put X next to it, on
  its left", "... on my side");
- a move whose object is clear and whose place is not asks about the place (`Grounding.asks`).

A block is 5 cm wide; the spots are checked within 2.5 cm in the user's frame."""

import math

import pytest

from grounders.adcg import moves
from grounders.base import ASKS_DESTINATION, ASKS_REFERENT
from tests.grounders.adcg.as_seen import at as _at
from tests.grounders.adcg.as_seen import obj as _obj
from world import landmark_points, space
from world.frames import user_coords
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
TOL = 0.025




def gap_table(user):
    """A blue row at the back, four blocks about 5.5 cm apart and a fifth past one 11 cm gap on the right;
    a green column on the left whose near block sits 10 cm on from the other two; a red block, a yellow
    block and a white mug in front."""
    objs = (_obj(1, "block", "blue", 0.14, -0.14, user), _obj(2, "block", "blue", 0.085, -0.142, user),
            _obj(3, "block", "blue", 0.03, -0.138, user), _obj(4, "block", "blue", -0.025, -0.14, user),
            _obj(5, "block", "blue", -0.135, -0.136, user),
            _obj(6, "block", "green", 0.2, -0.05, user), _obj(7, "block", "green", 0.2, 0.0, user),
            _obj(8, "block", "green", 0.198, 0.1, user),
            _obj(9, "block", "red", 0.0, 0.12, user), _obj(10, "mug", "white", -0.15, 0.12, user, 0.045),
            _obj(11, "block", "yellow", -0.05, 0.03, user))
    return Scene(objects=objs, user=user)


def diagonal_table(user):
    """Three red blocks corner to corner from the front left to the back right, a green block alone at the
    front right, a white bowl on the left and a yellow block at the back left."""
    objs = (_obj(1, "block", "red", 0.08, 0.08, user), _obj(2, "block", "red", 0.02, 0.02, user),
            _obj(3, "block", "red", -0.04, -0.04, user), _obj(4, "block", "green", -0.15, 0.13, user),
            _obj(5, "bowl", "white", 0.17, -0.02, user, 0.03), _obj(6, "block", "yellow", 0.15, -0.15, user))
    return Scene(objects=objs, user=user)


def pair_table(user):
    """Two white mugs 24 cm apart across the view, a green can and a red ball in front of them, two blue
    blocks on the right, one in front of the other, and a yellow block at the front left."""
    objs = (_obj(1, "mug", "white", 0.12, -0.08, user, 0.045), _obj(2, "mug", "white", -0.12, -0.08, user, 0.045),
            _obj(3, "can", "green", 0.05, 0.13, user, 0.06), _obj(4, "ball", "red", -0.08, 0.14, user, 0.03),
            _obj(5, "block", "blue", -0.2, 0.08, user), _obj(6, "block", "blue", -0.2, -0.06, user),
            _obj(7, "block", "yellow", 0.2, 0.1, user))
    return Scene(objects=objs, user=user)


def _spot(g, scene):
    assert g.action == "place" and g.destination, g
    d = g.destination
    xy = scene.by_id(d["object"]).position[:2] if d.get("object") is not None else d["position"][:2]
    (left, near), (cl, cn) = user_coords(xy, scene.user), user_coords(space.TABLE_CENTRE, scene.user)
    return left - cl, near - cn


def _check(grounder, table, text, moved, spot):
    for user in USERS:
        scene = table(user)
        g = grounder.ground(text, scene)
        assert g.referents == (moved,) and not g.ambiguous, (user, text, g.reason, g.notes)
        got = _spot(g, scene)
        assert math.dist(got, spot) <= TOL, (user, text, got, spot, g.notes)


# the blue row's right end is block 5, past the wide gap; the next slot is one usual spacing (5.5 cm) on
ROW_RIGHT_END = (-0.19, -0.136)
ROW_END_SAID = [
    "put the red block at the right end of the blue row",
    "move the red block to the right end of the row at the back",
    "set the red one on the end of the blue line on the right",
    "red block to the right end of the back row please",
    "could you put the red block at the far right end of the row of blue blocks",
    "place the red cube at the right-hand end of the blue row",
    "slide the red block over to the end of the blue row, the right end",
    "put the red block down at the rightmost end of the blue line",
    "the red block goes at the right end of the blue row",
]


@pytest.mark.parametrize("text", ROW_END_SAID)
def test_a_row_with_one_wide_gap_ends_past_it(grounder, text):
    _check(grounder, gap_table, text, 9, ROW_RIGHT_END)


@pytest.mark.parametrize("text, moved, spot", [
    ("put the red block at the near end of the green column", 9, (0.198, 0.15)),
    ("put the yellow block at the end of the green column nearest me", 11, (0.198, 0.15)),
    ("move the red block to the far end of the green column", 9, (0.2, -0.1)),
    ("put the red block at the very left end of the blue row", 9, (0.195, -0.14)),
])
def test_other_ends_of_hand_laid_lines(grounder, text, moved, spot):
    _check(grounder, gap_table, text, moved, spot)


# the diagonal's far end is block 3 (back right); one of its own spacings on, corner to corner
DIAGONAL_SAID = [
    ("put the green block at the far end of the diagonal", 4, (-0.1, -0.1)),
    ("move the green block to the far end of the red diagonal", 4, (-0.1, -0.1)),
    ("set the green one at the back end of the diagonal line", 4, (-0.1, -0.1)),
    ("put the green block on the far end of the slanting line of red blocks", 4, (-0.1, -0.1)),
    ("move the green block so it's at the far end of the diagonal, one step past the last red", 4, (-0.1, -0.1)),
    ("put the yellow block at the near end of the diagonal", 6, (0.14, 0.14)),
    ("the yellow block, put it at the near end of the diagonal, next slot", 6, (0.14, 0.14)),
    ("move the yellow block to the front end of the diagonal of red blocks", 6, (0.14, 0.14)),
]


@pytest.mark.parametrize("text, moved, spot", DIAGONAL_SAID)
def test_a_diagonal_is_a_line_to_extend(grounder, text, moved, spot):
    _check(grounder, diagonal_table, text, moved, spot)


# halfway between the two mugs
BETWEEN_SAID = [
    ("put the can between the two mugs", 3),
    ("set the green can down between both mugs", 3),
    ("could you place the can halfway between the two white mugs", 3),
    ("the ball goes between the mugs", 4),
    ("slide the red ball between those two mugs", 4),
    ("put the ball in between the pair of mugs", 4),
    ("move the can in between the two mugs", 3),
    ("drop the red ball between the 2 mugs", 4),
    ("put the can right between the mugs please", 3),
]


@pytest.mark.parametrize("text, moved", BETWEEN_SAID)
def test_between_the_only_two_asks_nothing(grounder, text, moved):
    _check(grounder, pair_table, text, moved, (0.0, -0.08))


def test_between_two_of_three_still_asks(grounder):
    """With three mugs, "the two mugs" does not say which two."""
    scene = pair_table("front")
    third = SceneObject(8, "mug", "white", (*_at(0.0, 0.05, "front"), 0.045))
    scene = Scene(objects=scene.objects + (third,), user="front")
    assert grounder.ground("put the can between the two mugs", scene).ambiguous


# the bowl named first, the side said after "next to it"; the bowl's centre is at (0.17, -0.02)
TOPIC_SIDE_SAID = [
    ("the bowl - put the green block next to it, on its left", (0.275, -0.02)),
    ("the bowl, set the green block beside it, on the right hand side of the bowl", (0.065, -0.02)),
    ("the bowl: place the green block by it on my side", (0.17, 0.085)),
    ("the white bowl, could you put the green block next to it, on the near side", (0.17, 0.085)),
    ("see the bowl? put the green block beside it, to the left of it", (0.275, -0.02)),
    ("the bowl. move the green block next to it - on the far side", (0.17, -0.125)),
    ("the bowl, um, slide the green block up against it, on its right", (0.065, -0.02)),
    ("the bowl - set the green block next to it on the left side", (0.275, -0.02)),
    ("put the green block beside the bowl on my side of it", (0.17, 0.085)),
]


@pytest.mark.parametrize("text, spot", TOPIC_SIDE_SAID)
def test_the_side_said_after_next_to_it(grounder, text, spot):
    for user in USERS:
        scene = diagonal_table(user)
        g = grounder.ground(text, scene)
        assert g.referents == (4,) and not g.ambiguous, (user, text, g.reason, g.notes)
        got = _spot(g, scene)
        want = space.clamp_to_reach(*_at(*spot, user))  # a spot past the reach comes back inside it
        assert math.dist(got, _spot_of(want, scene)) <= TOL, (user, text, got, spot)


def _spot_of(xy, scene):
    (left, near), (cl, cn) = user_coords(xy, scene.user), user_coords(space.TABLE_CENTRE, scene.user)
    return left - cl, near - cn


@pytest.mark.parametrize("text", [
    "put the red ball on the blue block",
    "put the ball on top of the blue one",
    "put the can next to the blue block",
    "set the can down beside the blue block",
    "put the can two spaces left of the blue block",
    "put the can diagonally behind the blue block",
    "move the can a hand's width from the blue block",
    "put the yellow block on the mug",
])
def test_a_clear_object_with_an_unclear_place_asks_about_the_place(grounder, text):
    g = grounder.ground(text, pair_table("left"))
    assert len(g.referents) == 1 and g.ambiguous and g.asks == ASKS_DESTINATION, (text, g)
    assert g.to_dict()["asks"] == ASKS_DESTINATION


@pytest.mark.parametrize("text", ["put the mug next to the ball", "put the mug on the yellow block",
                                  "put the block between the mugs"])
def test_an_unclear_object_is_asked_about_first(grounder, text):
    g = grounder.ground(text, pair_table("front"))
    assert g.ambiguous and g.asks == ASKS_REFERENT, (text, g)


def test_a_clear_move_asks_nothing(grounder):
    g = grounder.ground("put the can between the two mugs", pair_table("front"))
    assert not g.ambiguous and g.asks is None and "asks" not in g.to_dict()


def _line(*points, color="blue", z=0.025):
    return Scene(objects=tuple(SceneObject(i + 1, "block", color, (x, y, z)) for i, (x, y) in enumerate(points)), user="front")


def test_a_line_carries_on_past_one_wider_gap():
    scene = _line((0.5, -0.15), (0.5, -0.095), (0.5, -0.04), (0.502, 0.06), (0.5, 0.115))
    assert sorted(landmark_points.continued(scene, [1, 2, 3], [4, 5])) == [1, 2, 3, 4, 5]


def test_a_line_stops_at_a_break_wider_than_a_hand_makes():
    scene = _line((0.5, -0.15), (0.5, -0.095), (0.5, -0.04), (0.5, 0.1))  # 14 cm: 2.5 spacings
    assert landmark_points.continued(scene, [1, 2, 3], [4]) == [1, 2, 3]


def test_a_line_does_not_take_a_block_off_its_axis_or_stacked():
    off = _line((0.5, -0.15), (0.5, -0.095), (0.5, -0.04), (0.545, 0.03))
    assert landmark_points.continued(off, [1, 2, 3], [4]) == [1, 2, 3]
    stacked = Scene(objects=off.objects[:3] + (SceneObject(4, "block", "blue", (0.5, 0.03, 0.075)),), user="front")
    assert landmark_points.continued(stacked, [1, 2, 3], [4]) == [1, 2, 3]


@pytest.mark.parametrize("said, which", [("put it at the far right end of the row", "right"),
                                         ("put it at the very left end of the row", "left"),
                                         ("put it at the right-hand end of the row", "right"),
                                         ("put it at the far end of the row", "back"),
                                         ("put it at the left hand end of the row", "left")])
def test_a_degree_before_an_end_names_that_end(said, which):
    end = moves.split_end(said)
    assert end is not None and end.which == which and end.line == "the row"


# the blue row lengthened: the yellow block (nearer its right end) goes one usual spacing past block 5
EXTEND_SAID = [
    ("extend the blue row with the yellow block", 11),
    ("use the yellow block to extend the blue row", 11),
    ("put the yellow block so it extends the blue row", 11),
    ("add the yellow block to the end of the blue row", 11),
    ("put the yellow block in line with the blue ones", 11),
    ("carry the blue row on with the yellow block", 11),
    ("make the blue row one longer with the yellow block", 11),
    ("put the yellow block at the end of the blue row to continue it", 11),
    ("continue the blue row with the red block on the right", 9),
    ("line the red block up with the blue row, on the right end", 9),
    ("set the yellow block down, extending the blue row by one block", 11),
]


@pytest.mark.parametrize("text, moved", EXTEND_SAID)
def test_a_line_lengthened_by_the_move(grounder, text, moved):
    _check(grounder, gap_table, text, moved, ROW_RIGHT_END)


def duck_table(user):
    """An orange duck at the front left, a yellow duck in the middle and a yellow mug at the back right; a
    green can, a green block, a white bottle and a red mug about."""
    objs = (_obj(1, "duck", "orange", 0.15, 0.12, user, 0.03), _obj(2, "duck", "yellow", 0.0, -0.05, user, 0.035),
            _obj(3, "mug", "yellow", -0.15, -0.1, user, 0.045), _obj(4, "can", "green", -0.15, 0.1, user, 0.06),
            _obj(5, "block", "green", 0.15, -0.12, user), _obj(6, "bottle", "white", -0.02, 0.14, user, 0.1),
            _obj(7, "mug", "red", -0.2, -0.1 - 0.1, user, 0.045))
    return Scene(objects=objs, user=user)


# 'one' in the place is a duck: the yellow duck (0, -0.05), not the yellow mug
ONE_SAID = [
    ("set the orange duck down right in front of the yellow one", (0.0, 0.05)),
    ("put the orange duck behind the yellow one", (0.0, -0.15)),
    ("move the orange duck next to the yellow one, on its left", (0.1, -0.05)),
    ("put the orange duck to the right of the yellow one", (-0.1, -0.05)),
    ("could you put the orange duck in front of the yellow one", (0.0, 0.05)),
    ("the orange duck goes behind the yellow one", (0.0, -0.15)),
    ("slide the orange duck left of the yellow one", (0.1, -0.05)),
    ("pop the orange duck in front of the yellow one, between it and me", (0.0, 0.05)),
]


@pytest.mark.parametrize("text, spot", ONE_SAID)
def test_one_in_the_place_is_the_moved_objects_kind(grounder, text, spot):
    _check(grounder, duck_table, text, 1, spot)


def test_one_of_another_kind_still_asks(grounder):
    """A can on 'the yellow one': a yellow mug or the yellow duck; the can says nothing of which."""
    g = grounder.ground("put the green can on the yellow one", duck_table("right"))
    assert g.referents == (4,) and g.ambiguous and g.asks == ASKS_DESTINATION


# how to set it down, and why, said after the place: the place is the same
REMARKS_SAID = [
    ("put the orange duck behind the yellow mug, neatly", (-0.15, -0.195)),
    ("put the orange duck in front of the yellow mug good and straight", (-0.15, 0.0)),
    ("put the orange duck in front of the yellow mug, carefully, if you would", (-0.15, 0.0)),
    ("place the orange duck behind the yellow mug so they look like friends", (-0.15, -0.195)),
    ("set the orange duck in front of the yellow mug so it can keep it company", (-0.15, 0.0)),
    ("put the orange duck behind the yellow mug nice and square", (-0.15, -0.195)),
    ("move the orange duck in front of the yellow mug, nice and gently", (-0.15, 0.0)),
    ("put the orange duck behind the yellow mug squarely, if you please", (-0.15, -0.195)),
]


@pytest.mark.parametrize("text, spot", REMARKS_SAID)
def test_manner_and_reasons_after_the_place_change_nothing(grounder, text, spot):
    _check(grounder, duck_table, text, 1, spot)


@pytest.mark.parametrize("text", [
    "put the ball between the two mugs, halfway",
    "put the ball between the two mugs right in the middle",
    "put the ball between the mugs exactly halfway",
    "put the ball between the mugs, midway, so it's keeping them both company",
    "put the ball between both mugs, evenly spaced",
    "put the ball between the mugs in the middle of them",
    "set the ball between the two mugs, half way",
    "put the ball between the pair of mugs so it can watch them",
])
def test_halfway_between_is_between(grounder, text):
    _check(grounder, pair_table, text, 4, (0.0, -0.08))


def corner_table(user):
    """A blue row of four across the middle, a green block in the far right corner, a red block at the front
    and a yellow one at the back left: "the far right end of the row" is the row's right end (block 4), not
    the far right corner's block."""
    objs = (_obj(1, "block", "blue", 0.12, 0.0, user), _obj(2, "block", "blue", 0.06, 0.002, user),
            _obj(3, "block", "blue", 0.0, -0.001, user), _obj(4, "block", "blue", -0.06, 0.0, user),
            _obj(5, "block", "green", -0.17, -0.16, user), _obj(6, "block", "red", 0.0, 0.13, user),
            _obj(7, "block", "yellow", 0.1, -0.15, user))
    return Scene(objects=objs, user=user)


FAR_END_SAID = [
    ("move the block at the far right end of the blue row one space to the right", (-0.11, 0.0)),
    ("slide the block on the very right end of the row two spaces toward me", (-0.06, 0.1)),
    ("could you move the block on the far right end of the row a block's width to the right", (-0.11, 0.0)),
    ("put the block at the far right end of the line next to the red one", (0.0, 0.07)),
    ("take the block at the far right-hand end of the row and put it one space right", (-0.11, 0.0)),
    ("the block at the far right end of the blue row, move it behind the yellow one", (0.1, -0.195)),
    ("shift the blue block on the extreme right end of the row 5 cm toward me", (-0.06, 0.05)),
    ("move the block at the far right end of the row diagonally in front of the red block", (-0.06, 0.19)),
]


@pytest.mark.parametrize("text, spot", FAR_END_SAID)
def test_the_far_right_end_of_a_row_is_its_right_end(grounder, text, spot):
    _check(grounder, corner_table, text, 4, spot)


def tower_table(user):
    """A red-and-blue tower of two on the left, a blue-white-blue tower of three on the right, a green tower
    of four at the back, and a yellow block at the front."""
    left, right, back = (0.12, 0.02), (-0.12, 0.02), (0.0, -0.14)
    objs = (_obj(1, "block", "red", *left, user), _obj(2, "block", "blue", *left, user, 0.075),
            _obj(3, "block", "blue", *right, user), _obj(4, "block", "white", *right, user, 0.075),
            _obj(5, "block", "blue", *right, user, 0.125),
            _obj(6, "block", "green", *back, user), _obj(7, "block", "green", *back, user, 0.075),
            _obj(8, "block", "green", *back, user, 0.125), _obj(9, "block", "green", *back, user, 0.175),
            _obj(10, "block", "yellow", 0.0, 0.14, user))
    return Scene(objects=objs, user=user)


COLOURED_TOWER_SAID = [
    ("put the yellow block on the red and blue tower", 2),
    ("put the yellow block onto the red-blue tower", 2),
    ("stack the yellow block on top of the blue and red stack", 2),
    ("could you put the yellow block on the short red/blue tower", 2),
    ("place the yellow block on top of the tower of red and blue blocks", 2),
    ("put the yellow block on the blue and white tower", 5),
    ("set the yellow block onto the blue-white stack", 5),
    ("move the yellow block to the top of the tower made of blue and white blocks", 5),
    ("put the yellow one on the white and blue tower please", 5),
]


@pytest.mark.parametrize("text, top", COLOURED_TOWER_SAID)
def test_a_tower_named_by_its_colours(grounder, text, top):
    for user in USERS:
        g = grounder.ground(text, tower_table(user))
        assert g.referents == (10,) and not g.ambiguous and g.destination == {"object": top}, (user, text, g.reason, g.notes)


def test_colours_no_structure_has_are_left_as_said(grounder):
    from grounders.adcg import colour_structures

    scene = tower_table("front")
    assert colour_structures.rewrite("put it on the red and green tower", scene)[0] == "put it on the red and green tower"
    assert colour_structures.rewrite("the green and blue towers", scene)[0] == "the green and blue towers"


def skew_table(user):
    """A straight white row of three at the back and a white row of five in front skewed about 17 degrees
    (its left end nearer the person), and a red block on the left."""
    objs = (_obj(1, "block", "white", 0.06, -0.16, user), _obj(2, "block", "white", 0.0, -0.16, user),
            _obj(3, "block", "white", -0.06, -0.16, user),
            _obj(4, "block", "white", 0.12, 0.10, user), _obj(5, "block", "white", 0.06, 0.082, user),
            _obj(6, "block", "white", 0.0, 0.064, user), _obj(7, "block", "white", -0.06, 0.046, user),
            _obj(8, "block", "white", -0.12, 0.028, user), _obj(9, "block", "red", 0.18, -0.05, user))
    return Scene(objects=objs, user=user)


@pytest.mark.parametrize("text, spot", [
    ("put the red block at the right end of the slanted row", (-0.18, 0.01)),
    ("move the red block to the left end of the slanting line", (0.18, 0.118)),
    ("red block -> right end of the skewed row", (-0.18, 0.01)),
    ("could you set the red block at the far right end of the tilted row", (-0.18, 0.01)),
    ("put the red block at the end of the angled line on the right", (-0.18, 0.01)),
    ("extend the slanted row with the red block on the right", (-0.18, 0.01)),
])
def test_the_slanted_row_is_the_skewed_one(grounder, text, spot):
    _check(grounder, skew_table, text, 9, spot)


@pytest.mark.parametrize("text, member", [("take the left block of the slanted row", 4),
                                          ("pick up the middle block in the sloping row", 6),
                                          ("grab the rightmost one of the skewed line", 8)])
def test_a_member_of_the_slanted_row(grounder, text, member):
    for user in USERS:
        g = grounder.ground(text, skew_table(user))
        assert g.referents == (member,) and not g.ambiguous, (user, text, g.reason, g.notes)


def row_table(user):
    """A blue row of four at the back, a red block in front and a white mug at the front left."""
    objs = (_obj(1, "block", "blue", 0.12, -0.14, user), _obj(2, "block", "blue", 0.06, -0.138, user),
            _obj(3, "block", "blue", 0.0, -0.141, user), _obj(4, "block", "blue", -0.06, -0.14, user),
            _obj(5, "block", "red", 0.0, 0.1, user), _obj(6, "mug", "white", 0.15, 0.1, user, 0.045))
    return Scene(objects=objs, user=user)


# a distance corrected in the same line: the correction's distance, softened or not ("no, just one space")
REPAIRED_SAID = [
    ("move the block at the right end of the row two spaces to the right, no, just one space to the right", 4, (-0.11, -0.14)),
    ("slide the red block two spaces left - no, only one space left", 5, (0.05, 0.1)),
    ("move the red block three spaces toward me, no sorry, just two spaces toward me", 5, (0.0, 0.195)),
    ("put the red block two spaces right of the mug no, make it one space right of the mug", 5, (0.07, 0.1)),
    ("shift the red block 10 cm left, no, actually 5 cm left", 5, (0.05, 0.1)),
    ("move the red block one space back, no, just two spaces back", 5, (0.0, 0.0)),
    ("slide the block at the left end of the row one space left \u2014 no, just two spaces left", 1, (0.22, -0.14)),
    ("move the red block a hand's width right, no, just a block's width right", 5, (-0.05, 0.1)),
]


@pytest.mark.parametrize("text, moved, spot", REPAIRED_SAID)
def test_a_distance_corrected_in_the_line(grounder, text, moved, spot):
    for user in USERS:
        scene = row_table(user)
        g = grounder.ground(text, scene)
        assert g.referents == (moved,) and not g.ambiguous, (user, text, g.reason, g.notes)
        want = _spot_of(space.clamp_to_reach(*_at(*spot, user)), scene)
        assert math.dist(_spot(g, scene), want) <= TOL, (user, text, _spot(g, scene), want)


# "two blocks" said of a mug is two block lengths (10 cm), not two of the mug's own widths
@pytest.mark.parametrize("text", [
    "slide the mug two block lengths to my right",
    "move the mug two blocks to the right",
    "shift the white mug 2 block lengths right",
    "push the mug over two cubes to my right",
    "could you move the mug a couple of blocks to the right",
    "move the mug two blocks further right",
    "the mug, slide it two block lengths right",
    "slide the mug to the right by two blocks",
])
def test_blocks_measure_a_move_in_block_lengths(grounder, text):
    _check(grounder, row_table, text, 6, (0.05, 0.1))


@pytest.mark.parametrize("text, moved, spot", [
    ("move the red block so it sits square in front of the mug, touching it", 5, (0.15, 0.18)),
    ("set the red block down just behind the mug, on the side away from me, a couple of centimetres off it", 5, (0.15, 0.02)),
    ("put the red block behind the mug, on the side farthest from me", 5, (0.15, 0.02)),
    ("place the red block squarely behind the mug", 5, (0.15, 0.02)),
    ("put the red block in front of the mug on the side nearest me", 5, (0.15, 0.18)),
    ("move the block at the left end of the row so it sits flush against the right end of that same row", 1, (-0.12, -0.14)),
    ("put the red block up against the left end of the row", 5, (0.18, -0.14)),
    ("slide the left block of the row over so it sits against the right end of the same row", 1, (-0.12, -0.14)),
    ("move the block on the right end of the row to the left end of the same row", 4, (0.18, -0.14)),
])
def test_sides_said_again_and_ends_touched(grounder, text, moved, spot):
    _check(grounder, row_table, text, moved, spot)
