"""Blocks named by what they touch on a hand-laid table (issue 13, grounders/adcg/contact_words.py):
"the orange cube jammed up against the purple one", "the block that touches its neighbour on the
right", "the two that touch each other", said in many ways, seen from every side, square and skewed.

The table, in the person's view, turned by `skew`: a back row left to right 1 orange, 2 orange,
3 purple, 4 orange, 5 white, with 2 and 3 touching, 4 and 5 touching, the other gaps 1.4 and 1.9 cm;
in front, a column near to far 6 green, 7 blue, 8 green, with 6 and 7 touching and 8 2 cm beyond;
a red block 9 alone at the front left."""

import math

import pytest

from grounders import GROUNDERS
from grounders.adcg.contact_words import split
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

SIDE = 0.05


def table(user: str, skew: float = 0.0) -> Scene:
    a = math.radians(skew)

    def block(i, colour, left, near):
        lft, nr = left * math.cos(a) - near * math.sin(a), left * math.sin(a) + near * math.cos(a)
        dx, dy = user_to_robot(lft, nr, user)
        return SceneObject(i, "block", colour, (0.5 + dx, dy, 0.025))

    lefts, x = [], 0.24
    for gap in (0.0, 0.014, 0.0, 0.019, 0.0):  # the face gap before each block
        x -= gap
        lefts.append(x)
        x -= SIDE
    colours = ("orange", "orange", "purple", "orange", "white")
    objs = [block(k + 1, c, lft, -0.14) for k, (c, lft) in enumerate(zip(colours, lefts))]
    near = (0.16, 0.16 - SIDE, 0.16 - 2 * SIDE - 0.02)
    objs += [block(6 + k, c, -0.05, nr) for k, (c, nr) in enumerate(zip(("green", "blue", "green"), near))]
    objs.append(block(9, "red", 0.3, 0.14))
    return Scene(objects=tuple(objs), user=user)


CASES = [(u, s) for u in ("front", "behind", "left", "right") for s in (0.0, 12.0)]


def test_the_table_touches_where_it_should():
    from grounders.adcg.contact_words import touches
    from grounders.adcg.symbols import Geometry
    geo = Geometry(table("front"))
    pairs = {(a, b) for a in geo.ids for b in geo.ids if a < b and touches(geo, a, b)}
    assert pairs == {(2, 3), (4, 5), (6, 7)}, pairs


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


CONTACT = [
    ("take the orange cube that's jammed right up against the purple one", (2,)),
    ("pick up the orange block touching the white one", (4,)),
    ("which orange block is pushed up against the white block?", (4,)),
    ("the orange one pressed against the purple", (2,)),
    ("grab the green block that touches the blue one", (6,)),
    ("in the column, the green one kind of touching the blue", (6,)),
    ("orange block up against a white one pls", (4,)),
    ("the block in the back row that's butted up against the purple block, the orange one", (2,)),
    ("give me the white block touching an orange one", (5,)),
    ("the one in the column which is in contact with the blue block, the green one", (6,)),
]
NEIGHBOUR = [
    ("the block in the back row which touches its neighbour on the right", (2, 4)),
    ("the orange block in the back row that is touching its neighbour on its right side", (2, 4)),
    ("the purple block touching its neighbour on the left", (3,)),
    ("in the back row, the white one which is touching the neighbour on the left side", (5,)),
]
MUTUAL = [
    ("the two blocks in the column that are touching each other", (6, 7)),
    ("the two in the column touching one another", (6, 7)),
]


@pytest.mark.parametrize("user, skew", CASES)
@pytest.mark.parametrize("text, want", CONTACT + NEIGHBOUR + MUTUAL)
def test_a_block_named_by_what_it_touches(adcg, user, skew, text, want):
    g = adcg.ground(text, table(user, skew))
    got = tuple(sorted(g.referents))
    if len(want) > 1 and "two" not in text:  # two fit alike: a question between them
        assert g.ambiguous and set(got) <= set(want) and got, (text, user, skew, got, g.notes)
    else:
        assert got == want and not g.ambiguous, (text, user, skew, got, g.reason, g.notes)


@pytest.mark.parametrize("text", [
    "push the red block up against the purple one",
    "put the green block against the white one",
    "the orange block that is not touching anything",
    "the orange block",
])
def test_a_destination_or_a_negation_is_not_a_contact(text):
    assert split(text) is None


@pytest.mark.parametrize("user, skew", CASES[::2])
@pytest.mark.parametrize("text, want", [
    ("two blocks in the column are pushed up against each other - of that pair, take the one further from me", 7),
    ("in the column two blocks are touching each other; grab the one closer to me", 6),
])
def test_a_touching_pair_stated_then_picked_from(adcg, user, skew, text, want):
    g = adcg.ground(text, table(user, skew))
    assert g.referents == (want,) and not g.ambiguous, (text, user, g.referents, g.notes)


@pytest.mark.parametrize("user, skew", CASES[::2])
@pytest.mark.parametrize("text, want", [
    ("of the two blocks in the column butted flush together, I want the nearer one", 6),
    ("the two in the column pushed up tight together: grab the far one of the pair", 7),
    ("the two blocks in the column that are touching pick the one closer to me", 6),
    ("in the back row, the two squeezed together - take the purple one", 3),
])
def test_a_pair_said_to_be_together_then_picked_from(adcg, user, skew, text, want):
    g = adcg.ground(text, table(user, skew))
    assert g.referents == (want,) and not g.ambiguous, (text, user, g.referents, g.notes)


@pytest.mark.parametrize("text", ["the orange block that isn't touching another", "the block not touching the purple one",
                                  "the orange block which is not up against anything"])
def test_a_negated_contact_is_the_negation_readers(text):
    assert split(text) is None
