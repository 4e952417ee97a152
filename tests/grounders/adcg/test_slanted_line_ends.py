"""The ends of a slanted line (issue 13): a row laid by hand that runs away from the person as it goes
right, where "the far end" / "the one nearest me" is the line's end, although the member beside it
is nearly as far (less than the 1 cm ADCG ranks apart); on a small table of our own, every side.

The scene (the person's view): a row of five green blocks 1..5 left to right, 5.5 cm apart, each
1.8 cm further away than the one on its left but the last, only 0.8 cm past 4 (so 4 and 5 tie on
"far"; 5 is the end); at the front right a tower of two red blocks 6, 7 and a lone blue block 8.
"""

import pytest

from grounders import GROUNDERS
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")


def block(i: int, color: str, user: str, left: float, near: float, z: float = 0.025) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, "block", color, (0.5 + dx, dy, z))


def table(user: str) -> Scene:
    nears = (0.02, 0.002, -0.016, -0.034, -0.042)
    objs = [block(k + 1, "green", user, 0.12 - 0.055 * k, nr) for k, nr in enumerate(nears)]
    objs += [block(6, "red", user, -0.2, 0.2), block(7, "red", user, -0.2, 0.2, 0.075)]
    objs += [block(8, "blue", user, 0.25, 0.22)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("the far end of the slanted row", 5),
    ("get the block at the end of the row furthest from me", 5),
    ("take the row's far end", 5),
    ("pick up the farthest one in the green line", 5),
    ("grab the block at the back end of the crooked row", 5),
    ("green row, far end please", 5),
    ("the green line goes diagonal; the block furthest away from me", 5),
    ("lift the one nearest me in the skewed row", 1),
    ("the near end of the row of green blocks", 1),
    ("the closest block of the slanting green line", 1),
    ("green row, one closest to me", 1),
    ("take the green block farthest from me in the row", 5),
])
def test_the_end_of_a_slanted_row(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,), (text, user, g.referents, g.reason, g.notes)
    assert not g.ambiguous


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("in the slanted row, the third one from my left", 3),
    ("the slanting line, second block from the left", 2),
])
def test_the_slanted_row_is_no_diagonal(adcg, user, text, want):
    from grounders.adcg.diagonals import split

    said = split(text, table(user))  # the skewed row itself, never a diagonal the scene lacks
    assert said is None or said.members == (1, 2, 3, 4, 5), said
    g = adcg.ground(text, table(user))
    assert g.referents == (want,), (text, user, g.referents, g.reason, g.notes)
