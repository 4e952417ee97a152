"""Blocks said to stand a certain way, then one of them picked (issue 13: groups and rows of touching
blocks): "the blue ones are all squished together, get the middle one", "legos are lined up in a
row - the left one", on a small table of our own seen from every side.

The scene (the person's view): at the front, three orange blocks 1..3 touching, left to right; at
the back left, three small yellow blocks 4..6 spaced 2 cm apart in a row, left to right; at the
back right, three green blocks 7..9 standing close in a column, near to far; a red mug 10 alone.
"""

import pytest

from grounders import GROUNDERS
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")


def thing(i: int, kind: str, color: str, user: str, left: float, near: float, size: str = "medium",
          z: float = 0.025) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, kind, color, (0.5 + dx, dy, z), size=size)


def table(user: str) -> Scene:
    objs = [thing(k + 1, "block", "orange", user, 0.05 - 0.05 * k, 0.2) for k in range(3)]
    objs += [thing(4 + k, "block", "yellow", user, 0.25 - 0.06 * k, -0.15, "small", 0.02) for k in range(3)]
    objs += [thing(7 + k, "block", "green", user, -0.25, 0.02 - 0.065 * k) for k in range(3)]
    objs += [thing(10, "mug", "red", user, 0.28, 0.15, z=0.045)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("the orange ones are all pushed together, take the middle one", 2),
    ("orange blocks are squashed in a line - grab the left one", 1),
    ("those three orange cubes are jammed up against each other; the one squeezed in the middle please", 2),
    ("the orange cubes are touching each other, give me the rightmost one", 3),
    ("so the yellow blocks are lined up in a row, pick the middle one", 5),
    ("green ones sit close together - the farthest one", 9),
    ("the orange blocks were pushed right up against each other. lift the one on the left", 1),
    ("the little yellow cubes are kind of lined up, take the left one", 4),
    ("the green blocks are standing in a line, get me the nearest block", 7),
])
def test_a_member_of_blocks_said_to_stand_together(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,), (text, user, g.referents, g.reason, g.notes)
    assert not g.ambiguous
