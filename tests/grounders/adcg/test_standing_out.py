"""A member that stands out of its hand-laid line or group toward a side (issue 13), in words of our
own: "the one sticking out toward me", "the block that's set back further than the rest", "the one that
sits out in front of the other two", "poking out to my right"; read as the member furthest that way
(structure_words.py), so the structure's words scope it. Standing out said with no side ("sitting
proud of the row") is left out only where the side is said too.

The table, seen from every side: a row of five green blocks across the person's view (1..5 left to
right, uneven gaps, a slight skew), block 2 pushed 2.5 cm toward the person; a column of four yellow
blocks on their right (6..9 near to far), block 8 2.5 cm off to the person's right; a group of three
red blocks at the back left, 10 and 11 side by side and 12 set 4 cm behind them, between.
"""

import math

import pytest

from grounders import GROUNDERS
from grounders.adcg import structure_words
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
SIDE = 0.05


def block(i: int, color: str, user: str, left: float, near: float) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, "block", color, (0.52 + dx, dy, 0.025))


def table(user: str) -> Scene:
    objs, left, near = [], 0.2, 0.1
    for k, gap in enumerate((0.012, 0.018, 0.009, 0.015, 0.0)):
        objs.append(block(k + 1, "green", user, left, near + (0.025 if k == 1 else 0.0)))
        left, near = left - (SIDE + gap) * math.cos(math.radians(8)), near + (SIDE + gap) * math.sin(math.radians(8))
    for k, gap in enumerate((0.014, 0.01, 0.02, 0.0)):
        objs.append(block(6 + k, "yellow", user, -0.2 - (0.025 if k == 2 else 0.0), 0.12 - k * (SIDE + gap)))
    objs += [block(10, "red", user, 0.16, -0.14), block(11, "red", user, 0.16 - SIDE - 0.01, -0.14),
             block(12, "red", user, 0.16 - (SIDE + 0.01) / 2, -0.14 - SIDE - 0.04)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


PHRASES = (
    ("in the green row, take the one sticking out toward me", 2),
    ("green row: grab the block that juts forward a little", 2),
    ("the green block that's pushed out of line towards me", 2),
    ("from the green row the cube poking out a bit closer to me than the others", 2),
    ("in the yellow column pick up the one sticking out to my right", 8),
    ("the yellow block which pokes out of the line on the right", 8),
    ("of the red group, the one that sits out behind the other two", 12),
    ("red group - the block set back further than the rest", 12),
    ("in the red cluster the cube that is further back than the others", 12),
    ("take the one sitting proud of the green row, the one that sticks out toward me", 2),
    # said as a statement first, then picked
    ("one block in the yellow column sticks out a bit, to my right - take that one", 8),
    ("a cube in the green row pokes out toward me. grab it", 2),
    # the set said with its count, no structure word
    ("of the three red blocks, the one that sits behind the other two", 12),
    ("from those three reds grab the cube set back further than the rest", 12),
    ("the three red ones: pick the one poking out away from me", 12),
)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text,gold", PHRASES)
def test_a_member_standing_out_toward_a_side(adcg, user, text, gold):
    g = adcg.ground(text, table(user))
    assert list(g.referents) == [gold] and not g.ambiguous, (user, text, g.referents, g.reason)


@pytest.mark.parametrize("said", ["the block toward me", "the one behind the mug", "the one on the left",
                                  "the red block in front of them", "the block further from me"])
def test_a_side_said_without_standing_out_is_the_grammars(said):
    assert structure_words.plain(said) == said
