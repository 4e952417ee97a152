"""Members named from the gap in a hand-laid line (issue 13): "the two past the gap", "the one right by
the gap", "the block after the space", "the lone one beyond the break", on tables of our own seen from
every side, square and skewed.

The table, in the person's view: a row across it, left to right 1 red, 2 blue, 3 red, 4 yellow, each
a few millimetres apart (unevenly), then a gap of about a block and a half, then 5 blue, 6 green,
7 purple; to its right and nearer the person a column, near to far 8 white, 9 black, 10 white set
close, then a gap, then 11 white alone; a tower of two black blocks at the back left. The whole table
is turned by `skew` degrees (a hand lays nothing square)."""

import math

import pytest

from grounders import GROUNDERS
from grounders.adcg.gap_words import split
from grounders.adcg.line_gaps import gapped_lines
from grounders.adcg.symbols import Geometry
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
SIDE = 0.05


def _place(left: float, near: float, skew: float) -> tuple[float, float]:
    a = math.radians(skew)
    return left * math.cos(a) - near * math.sin(a), left * math.sin(a) + near * math.cos(a)


def table(user: str, skew: float = 0.0) -> Scene:
    def block(i, colour, left, near, z=0.025):
        lft, nr = _place(left, near, skew)
        dx, dy = user_to_robot(lft, nr, user)
        return SceneObject(i, "block", colour, (0.5 + dx, dy, z))

    # leftness falls to the person's right
    row = [(1, "red", 0.20), (2, "blue", 0.20 - SIDE - 0.006), (3, "red", 0.20 - 2 * SIDE - 0.016),
           (4, "yellow", 0.20 - 3 * SIDE - 0.024)]
    after = 0.20 - 4 * SIDE - 0.024 - 0.075  # the gap: 7.5 cm between faces
    row += [(5, "blue", after), (6, "green", after - SIDE - 0.008), (7, "purple", after - 2 * SIDE - 0.012)]
    objs = [block(i, c, lft, -0.05 + 0.004 * k) for k, (i, c, lft) in enumerate(row)]
    column = [(8, "white", 0.10), (9, "black", 0.10 - SIDE - 0.005), (10, "white", 0.10 - 2 * SIDE - 0.012),
              (11, "white", 0.10 - 3 * SIDE - 0.012 - 0.07)]
    objs += [block(i, c, -0.34, nr + 0.02) for i, c, nr in column]
    objs += [block(12, "black", 0.22, -0.2), block(13, "black", 0.22, -0.2, 0.075)]
    return Scene(objects=tuple(objs), user=user)


CASES = [(u, s) for u in USERS for s in (0.0, 12.0)]


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


@pytest.mark.parametrize("user, skew", CASES)
def test_the_lines_know_their_gap(user, skew):
    lines = {(ln.type, ln.before, ln.after) for ln in gapped_lines(Geometry(table(user, skew)))}
    assert ("row", (1, 2, 3, 4), (5, 6, 7)) in lines
    assert ("column", (8, 9, 10), (11,)) in lines


def test_an_even_line_has_no_gap():
    objs = tuple(SceneObject(i, "block", "red", (0.5, -0.12 + 0.06 * i, 0.025)) for i in range(5))
    assert gapped_lines(Geometry(Scene(objects=objs, user="front"))) == []


# Each meaning in several wordings: verbs, word orders, fillers, no articles, synonyms for the gap.
PAST_ROW = [
    ("pick up the block just past the gap in the row", (5,)),
    ("grab the first cube after the space in the row of blocks", (5,)),
    ("the one right after the break in the line, please", (5,)),
    ("in the row, take the green one beyond the gap", (6,)),
    ("middle block of the three past the gap in the row", (6,)),
    ("give me the three past the gap in the row", (5, 6, 7)),
    ("blue block past gap in row", (5,)),
    ("could you lift the purple cube that's way over on the other side of the gap in the row", (7,)),
    ("row: the block on the far side of the gap", (5,)),
]
BEFORE_ROW = [
    ("row - the blue one before the gap", (2,)),
    ("hey can you get me the yellow block thats right before the gap in the row", (4,)),
    ("the block on the left side of the gap in the row", (4,)),
    ("take the red one on this side of the gap in the row, the one nearer the gap", (3,)),
    ("the four before the gap in the row", (1, 2, 3, 4)),
]
COLUMN = [
    ("the lone white one beyond the break", (11,)),
    ("in the column the block after the gap", (11,)),
    ("the white block just before the gap in the column", (10,)),
    ("column, the one on the near side of the gap", (10,)),
    ("the black one before the gap in the column", (9,)),
    ("pick the cube sitting alone past the gap in the column", (11,)),
    ("the block off on its own beyond the space in the column", (11,)),
    ("the white one right by the gap in the column, on the near side", (10,)),
]


@pytest.mark.parametrize("user, skew", CASES)
@pytest.mark.parametrize("text, want", PAST_ROW + BEFORE_ROW + COLUMN)
def test_a_member_named_from_the_gap(adcg, user, skew, text, want):
    g = adcg.ground(text, table(user, skew))
    assert tuple(sorted(g.referents)) == want and not g.ambiguous, (text, user, skew, g.referents, g.reason, g.notes)


@pytest.mark.parametrize("user, skew", CASES)
@pytest.mark.parametrize("text, either", [
    ("the one right by the gap in the row", {4, 5}),
    ("grab the block next to the gap in the row", {4, 5}),
    ("the white block beside the gap in the column", {10, 11}),
])
def test_by_the_gap_with_no_side_asks_between_its_two(adcg, user, skew, text, either):
    g = adcg.ground(text, table(user, skew))
    assert g.ambiguous and set(g.referents) == either, (text, user, g.referents, g.reason)


@pytest.mark.parametrize("text", [
    "move the red block two spaces right of the mug",
    "put the green block at the gap in the row",
    "the red block in the row",
])
def test_no_member_is_read_from_a_place_or_without_a_gap(text):
    assert split(text, table("front"), lambda phrase: ()) is None


def test_a_gap_said_where_no_line_has_one_is_not_read():
    objs = tuple(SceneObject(i, "block", "red", (0.5, -0.12 + 0.06 * i, 0.025)) for i in range(5))
    assert split("the block past the gap in the row", Scene(objects=objs, user="front"), lambda phrase: ()) is None


@pytest.mark.parametrize("user", ("front", "right"))
def test_a_member_moved_from_past_the_gap_keeps_its_destination(adcg, user):
    g = adcg.ground("move the green block past the gap in the row next to the tower", table(user))
    assert g.referents == (6,) and g.action == "place" and g.destination is not None, (g.referents, g.destination, g.notes)
