"""A row meeting a column at a corner (issue 13): the block at the corner belongs to one of them as a
person sees it (the line whose colour it shares, else the one it lines up with, else the one whose
spacing it keeps), so the other no longer takes it in; a grid's corner stays in both lines. On small
tables of our own, seen from every side.

Each L (the person's view): a row of four 1..4 left to right, then at its right end a corner block 5
and a column 5..8 running away from the person.
- by colour: the row blue, the column (corner included) white, 6 cm steps everywhere;
- by line: all green, the corner 2 cm further away than the row's line, on the column's line;
- by spacing: all yellow, the row's blocks touching, the column's 3 cm apart, the corner 3 cm
  from both neighbours.
The grid: three rows of three, one colour a row, 6 cm steps.
"""

import pytest

from grounders import GROUNDERS
from grounders.adcg.symbols import Geometry
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
SIDE = 0.05


def block(i: int, color: str, user: str, left: float, near: float, z: float = 0.025) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, "block", color, (0.5 + dx, dy, z))


def ell(user: str, how: str) -> Scene:
    row_step = SIDE if how == "spacing" else 0.06
    col_step = SIDE + 0.03 if how == "spacing" else 0.06
    row_colour, col_colour = {"colour": ("blue", "white"), "line": ("green", "green"),
                              "spacing": ("yellow", "yellow")}[how]
    objs = [block(k + 1, row_colour, user, 0.2 - row_step * k, 0.1) for k in range(4)]
    corner_left = 0.2 - row_step * 3 - (0.06 if how != "spacing" else SIDE + 0.03)
    corner_near = 0.08 if how == "line" else 0.1
    objs += [block(5, col_colour, user, corner_left, corner_near)]
    objs += [block(6 + k, col_colour, user, corner_left, corner_near - col_step * (k + 1)) for k in range(3)]
    objs += [block(9, "red", user, -0.28, 0.25)]
    return Scene(objects=tuple(objs), user=user)


def grid(user: str) -> Scene:
    colours = ("red", "blue", "green")
    objs = [block(3 * r + c + 1, colours[r], user, 0.06 - 0.06 * c, 0.06 - 0.06 * r) for r in range(3) for c in range(3)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


def lines(scene: Scene, ctype: str) -> set[frozenset]:
    return {frozenset(c.members) for c in Geometry(scene).well_formed(ctype)}


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("how", ["colour", "line", "spacing"])
def test_the_corner_block_goes_to_one_line(user, how):
    scene = ell(user, how)
    assert frozenset((1, 2, 3, 4)) in lines(scene, "row")
    assert frozenset((1, 2, 3, 4, 5)) not in lines(scene, "row")
    assert frozenset((5, 6, 7, 8)) in lines(scene, "column")


@pytest.mark.parametrize("user", USERS)
def test_a_grid_corner_stays_in_both_lines(user):
    scene = grid(user)
    assert frozenset((1, 2, 3)) in lines(scene, "row")
    assert frozenset((1, 4, 7)) in lines(scene, "column")
    assert frozenset((3, 6, 9)) in lines(scene, "column")


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("how", ["colour", "line", "spacing"])
@pytest.mark.parametrize("text, want", [
    ("the rightmost block of the row", 4),
    ("take the block at the right end of the row", 4),
    ("grab the last one on the right in that row", 4),
    ("the row's right end please", 4),
    ("second block from the right in the row", 3),
    ("the nearest block of the column", 5),
    ("pick up the block at the near end of the column", 5),
    ("the column's far end", 8),
])
def test_a_corner_member_named_by_its_line(adcg, user, how, text, want):
    g = adcg.ground(text, ell(user, how))
    assert g.referents == (want,), (text, user, how, g.referents, g.reason, g.notes)
    assert not g.ambiguous


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("how", ["colour", "spacing"])
@pytest.mark.parametrize("text, want", [
    ("the corner block of the L", 5),
    ("pick up the block where the row and the column meet", 5),
    ("grab the L's corner", 5),
    ("the blocks make an L shape; take the one in the bend of the L", 5),
    ("the one at the elbow of the L please", 5),
    ("the long arm of the L, the leftmost block", 1),
    ("from the L's short leg, the end block", 8),
    ("the short side of the L, the end", 8),
    ("in the longer part of the L take the second block from the left", 2),
])
def test_the_l_shape_named(adcg, user, how, text, want):
    g = adcg.ground(text, ell(user, how))
    assert g.referents == (want,), (text, user, how, g.referents, g.reason, g.notes)
    assert not g.ambiguous
