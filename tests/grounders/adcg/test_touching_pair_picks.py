"""A touching pair said first, then which of it to take (issue 13), in words of our own: with or
without a number ("the blue cubes that are touching each other"), with or without the structure it
sits in, said without a break as dictated ("... that touch grab the left one"), and the ways people say
touching ("butted flush together", "in contact", "sit snug against each other", "jammed together").

The table, seen from every side: a back row of six blue blocks laid by hand (uneven gaps of 1-2 cm, a
12-degree skew, the fifth a centimetre off the line) in which only 3 and 4 touch, left to right 1..6;
at the front, two red blocks touching (7 on the person's left, 8 on their right) and a third red one,
9, standing 6 cm off on the right.
"""

import math

import pytest

from grounders import GROUNDERS
from grounders.adcg import pair_words
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
SIDE = 0.05  # a medium block


def block(i: int, color: str, user: str, left: float, near: float) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, "block", color, (0.52 + dx, dy, 0.025))


def table(user: str) -> Scene:
    gaps = (0.012, 0.02, 0.0008, 0.018, 0.01)
    skew = math.radians(12)
    left, near, objs = 0.15, -0.12, []
    for k in range(6):
        off = 0.01 if k == 4 else 0.0
        objs.append(block(k + 1, "blue", user, left, near + off))
        if k < 5:
            step = SIDE + gaps[k]
            left, near = left - step * math.cos(skew), near + step * math.sin(skew)
    objs += [block(7, "red", user, 0.02, 0.16), block(8, "red", user, 0.02 - SIDE - 0.001, 0.163),
             block(9, "red", user, -0.14, 0.15)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


PHRASES = (
    ("the two blocks in the back row that touch, take the right one", 4),
    ("in the back row two blue ones are butted flush together - hand me the left-hand one", 3),
    ("back row: the pair pushed up against each other; grab whichever is on the right", 4),
    ("the blue cubes that are touching each other grab the left one", 3),
    ("the red blocks that are in contact pick up the one on my right", 8),
    ("two reds sit snug against each other at the front, I want the left one", 7),
    ("those touching red ones - the right one please", 8),
    ("the pair of reds jammed together give me the right one", 8),
    ("grab the two red blocks that are touching each other take the leftmost", 7),
)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text,gold", PHRASES)
def test_a_stated_touching_pair_then_its_member(adcg, user, text, gold):
    g = adcg.ground(text, table(user))
    assert list(g.referents) == [gold] and not g.ambiguous, (user, text, g.referents, g.reason)


def test_the_pick_said_without_a_break_starts_at_its_verb():
    said = pair_words.restate("the two blocks in the back row that are touching pick the left one")
    assert said == "pick the leftmost touching block in the back row"
    assert pair_words.restate("the green blocks that are touching each other grab the one closer to me") \
        == "grab the nearest touching green block"


def test_no_pair_stated_leaves_the_line_alone():
    assert pair_words.restate("grab the left block in the back row") == "grab the left block in the back row"
    assert pair_words.restate("the blue blocks in the row take the left one") == "the blue blocks in the row take the left one"
