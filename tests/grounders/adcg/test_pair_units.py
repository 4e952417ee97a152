"""Pairs as units (issue 13): a line laid in twos, or two blocks standing together, named as one
thing and then picked from ("the right block of the left pair", "the pair on the right"), on a
small table of our own seen from every side.

The scene (the person's view): a row of six yellow blocks across the middle, left to right 1..6,
laid in three touching pairs (1, 2), (3, 4), (5, 6) with 3 cm between pairs and a slight skew; on
the right a column of four white blocks 7..10 (near to far), two pairs 1 cm apart inside, 4 cm
between; at the front left two red blocks 11, 12 touching, apart from everything; at the back left
a tower of two green blocks 13, 14. A seventh, evenly spaced jittery row makes no pairs.
"""

import pytest

from grounders import GROUNDERS
from grounders.adcg.pair_units import names_pair, scene_pairs
from grounders.adcg.symbols import Geometry, pair_units
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
SIDE = 0.05  # a medium block


def block(i: int, color: str, user: str, left: float, near: float, z: float = 0.025) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, "block", color, (0.5 + dx, dy, z))


def table(user: str) -> Scene:
    lefts, x = [], 0.2
    for k in range(6):
        lefts.append(x)
        x -= SIDE + (0.03 if k % 2 else 0.0)
    objs = [block(k + 1, "yellow", user, lft, -0.02 + 0.006 * k) for k, lft in enumerate(lefts)]
    nears = (0.17, 0.17 - SIDE - 0.01, 0.17 - 2 * SIDE - 0.05, 0.17 - 3 * SIDE - 0.06)
    objs += [block(7 + k, "white", user, -0.24, nr) for k, nr in enumerate(nears)]
    objs += [block(11, "red", user, 0.3, 0.2), block(12, "red", user, 0.3 - SIDE, 0.2)]
    objs += [block(13, "green", user, 0.3, -0.2), block(14, "green", user, 0.302, -0.2, 0.075)]
    return Scene(objects=tuple(objs), user=user)


def even_row(user: str) -> Scene:
    """Seven blocks 1-2 cm apart, jittered the way a hand lays them: no pairs."""
    gaps = (0.012, 0.02, 0.011, 0.018, 0.01, 0.02)
    lefts = [0.2]
    for g in gaps:
        lefts.append(lefts[-1] - SIDE - g)
    return Scene(objects=tuple(block(k + 1, "blue", user, lft, 0.004 * (k % 2)) for k, lft in enumerate(lefts)),
                 user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


@pytest.mark.parametrize("user", USERS)
def test_the_pairs_a_person_sees(user):
    scene = table(user)
    geo = Geometry(scene)
    assert pair_units(geo, (1, 2, 3, 4, 5, 6)) == [(1, 2), (3, 4), (5, 6)]
    assert pair_units(geo, (7, 8, 9, 10)) == [(7, 8), (9, 10)]
    assert {frozenset(p) for p in scene_pairs(scene)} >= {frozenset(p) for p in ((1, 2), (5, 6), (9, 10), (11, 12))}
    assert {frozenset(p) for p in scene_pairs(scene, "column")} == {frozenset((7, 8)), frozenset((9, 10))}


@pytest.mark.parametrize("user", USERS)
def test_an_evenly_spaced_hand_laid_row_has_no_pairs(user):
    scene = even_row(user)
    assert pair_units(Geometry(scene), tuple(range(1, 8))) == []


@pytest.mark.parametrize("text", ["the left pair", "the pair on my right", "the pair nearest me", "far pair's left one"])
def test_a_pair_named_by_a_side(text):
    assert names_pair(text)


@pytest.mark.parametrize("text", ["a pair of red blocks", "the two that touch", "the row is two pairs"])
def test_no_pair_named_by_a_side(text):
    assert not names_pair(text)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("in the yellow row, take the right block of the left pair", 2),
    ("yellow line is laid in pairs - grab the left one of the middle pair", 3),
    ("the left cube of the right-hand pair in the yellow row", 5),
    ("from the rightmost pair of the yellow row pick the left block", 5),
    ("the yellow blocks go in pairs; give me the left block of the pair on the right", 5),
    ("point at the left pair's left block in the yellow row", 1),
    ("yellow row, pair on the right, its right one please", 6),
    ("of the column's two pairs, take the nearer block of the far pair", 9),
    ("the far block of the pair closest to me in the white column", 8),
    ("white column: lift the nearest block of the back pair", 9),
])
def test_a_member_of_a_pair(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,), (text, user, g.referents, g.reason, g.notes)
    assert not g.ambiguous


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("pick up the pair on the right of the yellow row", (5, 6)),
    ("take the left pair in the yellow line", (1, 2)),
    ("grab the far pair of the white column", (9, 10)),
])
def test_the_pair_itself(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == want, (text, user, g.referents, g.reason, g.notes)
    assert g.action == "pick"
