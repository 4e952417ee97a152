"""A structure named where another of its kind fits the words alike (issue 13): "the row" over two rows,
"that stack" over two stacks, is a question, not the first one found at 0.99 (grounders/adcg/rivals.py);
words that tell them apart leave it sure, and a member phrase keeps its plain referent.

Our table, in the person's view, turned by `skew`: a back row of four blue blocks (1..4, unevenly set,
one pair touching), a front row of three blue blocks (5..7) a little shorter, offset to the right; two
towers on the right, green three high (8..10) at the back and yellow two high (11, 12) at the front."""

import math

import pytest

from grounders import GROUNDERS
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

SIDE = 0.05


def table(user: str, skew: float = 0.0) -> Scene:
    a = math.radians(skew)

    def block(i, colour, left, near, z=0.025):
        lft, nr = left * math.cos(a) - near * math.sin(a), left * math.sin(a) + near * math.cos(a)
        dx, dy = user_to_robot(lft, nr, user)
        return SceneObject(i, "block", colour, (0.5 + dx, dy, z))

    back = (0.24, 0.24 - SIDE - 0.012, 0.24 - 2 * SIDE - 0.012, 0.24 - 3 * SIDE - 0.03)
    objs = [block(k + 1, "blue", lft, -0.12 + 0.006 * k) for k, lft in enumerate(back)]
    front = (0.14, 0.14 - SIDE - 0.02, 0.14 - 2 * SIDE - 0.03)
    objs += [block(k + 5, "blue", lft, 0.06 - 0.004 * k) for k, lft in enumerate(front)]
    objs += [block(8 + k, "green", -0.2, -0.14, 0.025 + 0.05 * k) for k in range(3)]
    objs += [block(11 + k, "yellow", -0.22, 0.08, 0.025 + 0.05 * k) for k in range(2)]
    return Scene(objects=tuple(objs), user=user)


CASES = [(u, s) for u in ("front", "behind", "left", "right") for s in (0.0, 10.0)]


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


ASK = [
    "point at the row",
    "show me the line of blue blocks",
    "which is the row?",
    "the row please",
    "point to that row",
    "indicate the row of blue cubes",
    "point at the stack",
    "the tower",
    "show me the pile of blocks",
]


@pytest.mark.parametrize("user, skew", CASES)
@pytest.mark.parametrize("text", ASK)
def test_a_structure_two_of_its_kind_fit_alike_is_asked_about(adcg, user, skew, text):
    g = adcg.ground(text, table(user, skew))
    assert g.ambiguous, (text, user, skew, g.referents, g.notes)


SURE = [
    ("point at the back row", {1, 2, 3, 4}),
    ("the row nearest me", {5, 6, 7}),
    ("show me the row of four", {1, 2, 3, 4}),
    ("point at the front line", {5, 6, 7}),
    ("the longer row", {1, 2, 3, 4}),
    ("point at the green tower", {8, 9, 10}),
    ("the yellow stack", {11, 12}),
    ("the tower of three", {8, 9, 10}),
    ("the row of three", {5, 6, 7}),
]


@pytest.mark.parametrize("user, skew", CASES)
@pytest.mark.parametrize("text, gold", SURE)
def test_words_that_pick_one_leave_it_sure(adcg, user, skew, text, gold):
    g = adcg.ground(text, table(user, skew))
    assert set(g.referents) == gold and not g.ambiguous, (text, user, skew, g.referents, g.notes)


MEMBERS = [
    ("the top block of the green tower", (10,)),
    ("the bottom one of the yellow stack", (11,)),
    ("in the back row, the leftmost block", (1,)),
    ("the middle block of the row nearest me", (6,)),
    ("take the rightmost block of the front row", (7,)),
    ("the second block from the left in the back row", (2,)),
    ("the block at the right end of the row of four", (4,)),
    ("the middle one of the front row", (6,)),
]


@pytest.mark.parametrize("user, skew", CASES)
@pytest.mark.parametrize("text, gold", MEMBERS)
def test_a_member_of_a_named_structure_keeps_its_plain_referent(adcg, user, skew, text, gold):
    g = adcg.ground(text, table(user, skew))
    assert g.referents == gold and not g.ambiguous, (text, user, skew, g.referents, g.notes)


def test_one_row_alone_is_no_question(adcg):
    scene = table("front")
    alone = Scene(objects=tuple(o for o in scene.objects if o.id <= 4), user="front")
    g = adcg.ground("point at the row", alone)
    assert set(g.referents) == {1, 2, 3, 4} and not g.ambiguous, g.notes


def twins(user: str) -> Scene:
    """Two blue rows of three, one behind the other, as alike as a hand sets them."""
    objs = []
    for r, near in enumerate((-0.1, 0.07)):
        for k in range(3):
            dx, dy = user_to_robot(0.1 - k * (SIDE + 0.01 + 0.004 * r), near + 0.005 * k, user)
            objs.append(SceneObject(1 + 3 * r + k, "block", "blue", (0.5 + dx, dy, 0.025)))
    return Scene(objects=tuple(objs), user=user)


@pytest.mark.parametrize("user", ("front", "left"))
@pytest.mark.parametrize("text", ["the row of three", "the long row", "point at the blue line", "the line of three cubes",
                                  "the row of blocks"])
def test_a_count_size_or_colour_both_share_picks_neither(adcg, user, text):
    g = adcg.ground(text, twins(user))
    assert g.ambiguous, (text, user, g.referents, g.notes)
