"""Diagonal lines (issue 13): blocks laid corner to corner at about 45 degrees across the person's
view, neither a row nor a column ("the far end of the diagonal", "the slanted line of blue ones"),
on a small table of our own seen from every side.

The scene (the person's view): four blue blocks 1..4 from the front left to the back right, 7 cm
apart corner to corner (1 nearest the person and leftmost); a white row of three 5..7 at the back
left, left to right; a red tower 8 under 9 at the front right; a green mug 10.
"""

import pytest

from grounders import GROUNDERS
from grounders.adcg.diagonals import lines
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")


def thing(i: int, kind: str, color: str, user: str, left: float, near: float, z: float = 0.025) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, kind, color, (0.5 + dx, dy, z))


def table(user: str) -> Scene:
    objs = [thing(k + 1, "block", "blue", user, 0.1 - 0.05 * k, 0.12 - 0.05 * k) for k in range(4)]
    objs += [thing(5 + k, "block", "white", user, 0.3 - 0.06 * k, -0.2) for k in range(3)]
    objs += [thing(8, "block", "red", user, -0.25, 0.2), thing(9, "block", "red", user, -0.25, 0.2, 0.075)]
    objs += [thing(10, "mug", "green", user, -0.28, -0.15, 0.045)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


@pytest.mark.parametrize("user", USERS)
def test_the_diagonal_is_found(user):
    assert lines(table(user)) == [(1, 2, 3, 4)]


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("the far end of the diagonal", 4),
    ("the block at the near end of the blue diagonal", 1),
    ("in the slanted line of blue ones, take the one nearest me", 1),
    ("the blue blocks run corner to corner; grab the one farthest from me", 4),
    ("from the slanting line, the leftmost block", 1),
    ("the diagonal line, its right end", 4),
    ("pick up the second block from the left in the diagonal", 2),
    ("the diagonal of blue cubes, the one furthest away", 4),
    ("the white row, the left one", 5),
])
def test_a_member_of_a_diagonal(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,), (text, user, g.referents, g.reason, g.notes)
    assert not g.ambiguous


@pytest.mark.parametrize("user", USERS)
def test_the_whole_diagonal(adcg, user):
    g = adcg.ground("take the whole diagonal", table(user))
    assert g.referents == (1, 2, 3, 4) and g.action == "pick"
