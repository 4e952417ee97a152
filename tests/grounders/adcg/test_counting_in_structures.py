"""Counting inside a named structure, lines of things set out apart, and exclusions combined with
structures (issue 13), on small tables of our own laid out in the person's view from every side.

The scenes: a row of five blocks with two short towers lined up past its right end; mugs set out
a hand apart along the back with a tight row of balls in front of them; a column of blue blocks
running away from the person beside a red row whose first two blocks touch; a 2 x 2 grid of
yellow blocks and one yellow block alone; a mixed line (mug, can, bottle, bowl) along the back."""

import pytest

from grounders import GROUNDERS
from grounders.adcg import board, counting, framing
from grounders.adcg.symbols import Geometry
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
CENTRE = (0.5, 0.0)
Z = {"block": 0.025, "mug": 0.045, "can": 0.055, "bottle": 0.1, "bowl": 0.03, "ball": 0.03}


def thing(i: int, kind: str, color: str, user: str, left: float, near: float, z: float | None = None) -> SceneObject:
    """Object `i` `left` m to the person's left of the table centre and `near` m toward them."""
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, kind, color, (CENTRE[0] + dx, CENTRE[1] + dy, Z[kind] if z is None else z))


def row_and_towers(user: str) -> Scene:
    """Green blocks 1..5 in a row, left to right, 5.5-6.5 cm apart; past 5 on the right, two towers
    whose bases (6, 8) line up with the row 13 cm apart: 6 under 7, 8 under 9."""
    lefts = (0.2, 0.14, 0.085, 0.02, -0.04)
    objs = [thing(i + 1, "block", "green", user, lft, -0.1 + 0.004 * i) for i, lft in enumerate(lefts)]
    objs += [thing(6, "block", "white", user, -0.17, -0.1), thing(7, "block", "white", user, -0.17, -0.1, 0.075),
             thing(8, "block", "black", user, -0.31, -0.1), thing(9, "block", "black", user, -0.31, -0.1, 0.075)]
    return Scene(objects=tuple(objs), user=user)


def mugs_and_balls(user: str) -> Scene:
    """Mugs 1..3 along the back, left to right, 12-14 cm apart; balls 4..6 in a tight row in front."""
    objs = [thing(1 + k, "mug", c, user, lft, -0.2) for k, (c, lft) in enumerate(
        (("red", 0.13), ("white", 0.0), ("blue", -0.14)))]
    objs += [thing(4 + k, "ball", "yellow", user, 0.06 - 0.06 * k, 0.1) for k in range(3)]
    return Scene(objects=tuple(objs), user=user)


def column_and_red_row(user: str) -> Scene:
    """Blue blocks 1..4 in a wavy column, nearest first; red blocks 5..8 in a row across the
    view, left to right: 5 and 6 touch, then 6 cm and 7 cm steps."""
    objs = [thing(1 + k, "block", "blue", user, 0.15 + (0.02 if k == 2 else 0.0), 0.12 - 0.06 * k) for k in range(4)]
    objs += [thing(5 + k, "block", "red", user, lft, -0.15) for k, lft in enumerate((0.0, -0.05, -0.11, -0.18))]
    return Scene(objects=tuple(objs), user=user)


def grid_and_one(user: str) -> Scene:
    """Yellow blocks 1..4 in a 2 x 2 grid at the person's left; yellow block 5 alone at their right."""
    objs = [thing(1 + 2 * r + c, "block", "yellow", user, 0.15 - 0.06 * c, -0.03 + 0.06 * r)
            for r in range(2) for c in range(2)]
    return Scene(objects=tuple(objs + [thing(5, "block", "yellow", user, -0.2, 0.0)]), user=user)


def mixed_back_line(user: str) -> Scene:
    """Along the back, left to right and a hand apart: mug 1, can 2, bottle 3, bowl 4; a duck-free
    front: block 5 at the front left, block 6 at the front right."""
    kinds = (("mug", "white"), ("can", "red"), ("bottle", "green"), ("bowl", "blue"))
    objs = [thing(1 + k, kind, c, user, 0.2 - 0.12 * k, -0.22) for k, (kind, c) in enumerate(kinds)]
    objs += [thing(5, "block", "red", user, 0.15, 0.15), thing(6, "block", "red", user, -0.15, 0.12)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


def _one(g):
    assert not g.ambiguous, (g.text, g.reason, g.notes)
    return g.referents


# --- the rewrites, read alone -----------------------------------------------------------------
@pytest.mark.parametrize("said, read", [
    ("the second block from my left-hand end of the long row", "the second block from my left in the long row"),
    ("the third cube from your right end", "the third cube from your right"),
    ("the 2nd one from the left in the back", "the 2nd one from the left in the back row"),
])
def test_counting_words_name_a_side_and_an_edge_row(said, read):
    assert counting.rewrite(said)[0] == read


def test_a_bare_ordinal_correction_keeps_the_noun_and_side():
    said = "in the front row, take the last cube on the left — no, wait, the next-to-last one."
    assert framing.reframe(said) == "in the front row, take the next-to-last cube on the left"


def test_a_place_in_the_grid_is_that_place_on_the_table():
    assert board.rewrite("the column in the middle of the grid")[0] == "the column in the middle"
    assert board.rewrite("the top left block of the grid")[0] == "the top left block"
    assert board.rewrite("any block except the ones in the grid")[0] == "any block except the ones in the group"


# --- counting inside a structure ----------------------------------------------------------------
@pytest.mark.parametrize("user", USERS)
def test_the_long_row_stops_before_tower_bases_lined_up_past_its_end(adcg, user):
    scene = row_and_towers(user)
    assert set(_one(adcg.ground("the long row", scene))) == {1, 2, 3, 4, 5}
    assert _one(adcg.ground("counting from the right-hand end of the long row, take the second block", scene)) == (4,)
    assert _one(adcg.ground("in the long row, the block that's second from my left", scene)) == (2,)


@pytest.mark.parametrize("user", USERS)
def test_a_line_of_things_set_a_hand_apart_is_a_line(adcg, user):
    scene = mugs_and_balls(user)
    assert set(_one(adcg.ground("the line of three mugs", scene))) == {1, 2, 3}
    said = "there's a line of three mugs at the back. counting from my right, take the second one"
    assert _one(adcg.ground(said, scene)) == (2,)


@pytest.mark.parametrize("user", USERS)
def test_counting_along_the_back_reads_the_things_there_as_a_row(adcg, user):
    scene = mixed_back_line(user)
    assert _one(adcg.ground("3rd from left in the back", scene)) == (3,)
    assert _one(adcg.ground("the back row, 2nd from right", scene)) == (3,)


def test_a_spread_band_never_takes_part_of_a_linked_row():
    geo = Geometry(row_and_towers("front"))
    assert geo.spread_bands("row") == []


@pytest.mark.parametrize("user", USERS)
def test_a_coloured_line_running_toward_the_person_is_their_column(adcg, user):
    scene = column_and_red_row(user)
    assert set(_one(adcg.ground("the blue line", scene))) == {1, 2, 3, 4}
    assert _one(adcg.ground("counting from the end of the blue line nearest to me, take the third block", scene)) == (3,)
    assert set(_one(adcg.ground("the red line", scene))) == {5, 6, 7, 8}


# --- exclusions with structures -----------------------------------------------------------------
@pytest.mark.parametrize("user", USERS)
def test_not_the_touching_pair_and_not_the_end(adcg, user):
    scene = column_and_red_row(user)
    said = "take a block from the red line, but not one of the touching pair, and not the one on the end"
    assert _one(adcg.ground(said, scene)) == (7,)


@pytest.mark.parametrize("user", USERS)
def test_except_the_ones_in_the_grid(adcg, user):
    scene = grid_and_one(user)
    assert _one(adcg.ground("any yellow block except the ones in the grid", scene)) == (5,)
    said = "i want a yellow block, but not either of the ones in the grid. the one on its own."
    assert _one(adcg.ground(said, scene)) == (5,)


# --- a colour every counted member shares -----------------------------------------------------
def red_back_row_blue_front(user: str) -> Scene:
    """Red blocks 1..5 in a row at the back, left to right; blue blocks 6..8 in a row at the front."""
    objs = [thing(1 + k, "block", "red", user, 0.16 - 0.07 * k, -0.15 + 0.003 * k) for k in range(5)]
    objs += [thing(6 + k, "block", "blue", user, 0.08 - 0.055 * k, 0.12) for k in range(3)]
    return Scene(objects=tuple(objs), user=user)


@pytest.mark.parametrize("user", USERS)
def test_a_colour_the_whole_row_shares_does_not_blur_the_count(adcg, user):
    scene = red_back_row_blue_front(user)
    assert _one(adcg.ground("grab the 2nd red one from the left in the back row", scene)) == (2,)
    assert _one(adcg.ground("the middle blue block in the front row", scene)) == (7,)
    g = adcg.ground("the second green block from the left in the back row", scene)
    assert g.ambiguous or not g.referents  # a colour nobody there has is never dropped to find one


# --- membership of structures, "the other one", a negated clause after a structure ----------------
def structures_and_strays(user: str) -> Scene:
    """White blocks 1..4 in a row at the back; white blocks 5..7 in a column at the person's right,
    nearest first; a tower of white 8 under red 9; white block 10 alone at the front left; a red
    block 11 alone at the front right, and a red block 12 at the row's right end."""
    objs = [thing(1 + k, "block", "white", user, 0.15 - 0.06 * k, -0.2) for k in range(4)]
    objs += [thing(5 + k, "block", "white", user, -0.22, 0.1 - 0.06 * k) for k in range(3)]
    objs += [thing(8, "block", "white", user, 0.0, 0.0), thing(9, "block", "red", user, 0.0, 0.0, 0.075),
             thing(10, "block", "white", user, 0.2, 0.15), thing(11, "block", "red", user, -0.05, 0.2),
             thing(12, "block", "red", user, -0.09, -0.2)]
    return Scene(objects=tuple(objs), user=user)


@pytest.mark.parametrize("user", USERS)
def test_not_in_any_structure_of_a_type(adcg, user):
    scene = structures_and_strays(user)
    assert _one(adcg.ground("a white block that isn't in a row, a column or a tower", scene)) == (10,)
    assert _one(adcg.ground("the red block which is not in the row and not in a tower", scene)) == (11,)
    assert _one(adcg.ground("the white block on its own", scene)) == (10,)
    assert _one(adcg.ground("a white cube, not one from the row, not from the column - so the odd one out", scene)) \
        in ((8,), (10,))  # the tower's base is in no row or column; the loner is in nothing at all


@pytest.mark.parametrize("user", USERS)
def test_the_other_one_after_an_exclusion_is_what_is_meant(adcg, user):
    scene = structures_and_strays(user)
    said = "from the column, pick a white block - though not the nearest one, and not the farthest, the other one"
    assert _one(adcg.ground(said, scene)) == (6,)
    assert _one(adcg.ground("the red block which is not in a tower and is at the back", scene)) == (12,)


# --- counting said aloud, "before-last", "when I count from", a line's wobble -----------------------
@pytest.mark.parametrize("said, read", [
    ("count from my left: one, two, three - the third one.", "the third one from my left"),
    ("in the row, from my right, one, two... that second cube", "in the row, that second cube from my right"),
    ("count up the stack from the table: one, two - that second one", "the stack, that second one from the bottom"),
])
def test_counting_aloud_goes_and_its_origin_stays(said, read):
    assert framing.reframe(said) == read


@pytest.mark.parametrize("said, read", [
    ("take the before-last cube of the long line", "take the next to last cube of the long line"),
    ("the third block when you count from the left", "the third block from the left"),
    ("in the column the second block from the far end", "the second block from the far end in the column"),
])
def test_before_last_and_when_you_count_from(said, read):
    assert counting.rewrite(said)[0] == read


@pytest.mark.parametrize("user", USERS)
def test_a_wobbly_line_is_still_the_line(adcg, user):
    scene = row_and_towers(user)
    assert _one(adcg.ground("the bendy row again: from my left, one, two, three. the third block", scene)) == (3,)
    assert _one(adcg.ground("i need in the long row the block before the last when i count from left", scene)) == (4,)


@pytest.mark.parametrize("said, read", [
    ("in the line near to me, the second cube counting from the left", "in the front line, the second cube from the left"),
    ("the last one of the short row, if you count from my right", "the last one from my right in the short row"),
])
def test_a_structure_near_me_and_an_if_you_count_clause(said, read):
    assert counting.rewrite(framing.reframe(said))[0] == read


@pytest.mark.parametrize("said, read", [
    ("the third from the right of the back line", "the third one from the right in the back line"),
    ("the fourth of the short column", "the fourth one of the short column"),
    ("the purple block in the middle of the long row", "the purple block in the middle of the long row"),
    ("the green cube which is last from my left", "the last green cube from my left"),
])
def test_an_ordinal_of_a_structure_without_its_noun(said, read):
    assert counting.rewrite(said)[0] == read


@pytest.mark.parametrize("said", ["put the 7 on the 12", "move block 1 2 spaces left", "take one of the two mugs"])
def test_numbers_that_are_not_counted_aloud_stay(said):
    assert framing.reframe(said) == said


def test_the_other_after_a_relation_is_the_landmark_not_a_restatement():
    from grounders.adcg import negation
    assert negation.split("the block that is not next to the other blocks").excluded == "the block next to the other blocks"
    assert negation.split("a white block not the left one the other white").excluded == "the left one"
