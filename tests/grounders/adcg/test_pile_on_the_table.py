""""Pile" said of blocks lying together on the table (issue 13): a tower's word, but where no tower of
the colour or count said stands, the heap is the group ("the blue pile of four", "in the pile, the one at
the back left"); where a tower stands, a pile is that tower ("the top block of the red pile").

The table, seen from every side: four blue blocks in a rough 2 x 2 square laid by hand (gaps of 0.8 and
1.6 cm, turned 10 degrees): 1 front left, 2 front right, 3 back left, 4 back right, for the person; a
tower of three red blocks (5 at the bottom, 6, 7 on top, each a centimetre off the one below) 20 cm to
the person's right.
"""

import math

import pytest

from grounders import GROUNDERS
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
SIDE = 0.05


def block(i: int, color: str, user: str, left: float, near: float, z: float = 0.025) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, "block", color, (0.52 + dx, dy, z))


def table(user: str) -> Scene:
    turn = math.radians(10)
    cells = {1: (0, 0), 2: (1, 0), 3: (0, 1), 4: (1, 1)}  # (steps right, steps back)
    objs = []
    for i, (r, b) in cells.items():
        right, back = r * (SIDE + 0.008), b * (SIDE + 0.016)
        left = 0.1 - (right * math.cos(turn) - back * math.sin(turn))
        near = 0.05 - (right * math.sin(turn) + back * math.cos(turn))
        objs.append(block(i, "blue", user, left, near))
    objs += [block(5, "red", user, -0.18, 0.0), block(6, "red", user, -0.19, 0.005, 0.075),
             block(7, "red", user, -0.18, 0.0, 0.125)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


PHRASES = (
    ("point at the blue pile", (1, 2, 3, 4)),
    ("the blue pile of four", (1, 2, 3, 4)),
    ("in the blue pile, the one at the back left", (3,)),
    ("the front right block of the blue pile", (2,)),
    ("take the back right one in the pile of four", (4,)),
    ("grab the front left one from the pile of blue blocks", (1,)),
    ("the top block of the red pile", (7,)),
    ("the bottom one of the pile of three", (5,)),
)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text,gold", PHRASES)
def test_a_pile_is_the_heap_where_no_tower_stands(adcg, user, text, gold):
    g = adcg.ground(text, table(user))
    assert tuple(sorted(g.referents)) == gold and not g.ambiguous, (user, text, g.referents, g.reason)


COUNTED_COLOUR = (  # the colour said of the members after the count: "the group of three purple ones"
    ("in the pile of four blue blocks, the back left one", (3,)),
    ("the group of 4 blue ones - take the front right", (2,)),
    ("from the heap of four blue, the one at the front on the left", (1,)),
    ("the top block of the pile of three red ones", (7,)),
    ("the bottom of the stack of 3 red cubes", (5,)),
    ("the cluster of four blues, back right one", (4,)),
    ("in the clump of four blue cubes the block at the front left", (1,)),
    ("the back left block in the group of four blue blocks", (3,)),
)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text,gold", COUNTED_COLOUR)
def test_a_structure_counted_then_coloured(adcg, user, text, gold):
    g = adcg.ground(text, table(user))
    assert tuple(sorted(g.referents)) == gold and not g.ambiguous, (user, text, g.referents, g.reason)
