"""Loners and pairs inside hand-laid structures (issue 13): "the one sitting apart", "the block off
by itself", "the lone block of the row", on small tables of our own seen from every side.

The scene: a row of five pink blocks across the person's view, left to right 1..5, 8 mm apart
except 3 and 4, which touch, and 5, which stands 2.2 cm off on the right; on its right, well in
front of it, a column of three orange blocks 6..8 (near to far), 6 and 7 touching, 8 2.2 cm
beyond; a tower of two black blocks at the front left and, beside it, two green blocks touching."""

import pytest

from grounders import GROUNDERS
from grounders.adcg.features import loner
from grounders.adcg.symbols import Geometry
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
SIDE = 0.05  # a medium block


def block(i: int, color: str, user: str, left: float, near: float, z: float = 0.025) -> SceneObject:
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, "block", color, (0.5 + dx, dy, z))


def table(user: str) -> Scene:
    step = SIDE + 0.008
    lefts = (0.12, 0.12 - step, 0.12 - 2 * step, 0.12 - 2 * step - SIDE, 0.12 - 2 * step - 2 * SIDE - 0.022)
    objs = [block(k + 1, "pink", user, lft, -0.08 + 0.003 * k) for k, lft in enumerate(lefts)]
    nears = (0.16, 0.16 - SIDE, 0.16 - 2 * SIDE - 0.022)
    objs += [block(6 + k, "orange", user, -0.22, nr + 0.06) for k, nr in enumerate(nears)]
    objs += [block(9, "black", user, 0.24, 0.1), block(10, "black", user, 0.24, 0.1, 0.075)]
    objs += [block(11, "green", user, 0.3, 0.22), block(12, "green", user, 0.3 - SIDE, 0.22)]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


@pytest.mark.parametrize("user", USERS)
def test_the_loner_of_a_row_is_its_member_with_the_most_room(user):
    scene = table(user)
    geo = Geometry(scene)
    assert loner(geo, [1, 2, 3, 4, 5]) == [5]
    assert loner(geo, [1, 2, 3, 4]) == [1, 2, 3, 4]  # all about as close: nobody stands apart
    assert loner(geo, [6, 7, 8]) == [8]


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("in the pink row, take the one sitting apart", 5),
    ("the block off by itself in the row of pink blocks", 5),
    ("grab the lone block of the pink row", 5),
    ("from the orange column pick up the one that is by itself", 8),
    ("the orange block which is alone after the gap", 8),
])
def test_a_loner_named_in_words(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,), (text, user, g.referents, g.reason)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("in the pink row a couple of blocks are jammed together; of those two, give me the one on the left", 3),
    ("pink row - the 2 touching ones - pick the left one", 3),
    ("in the orange column there are two blocks touching, the one further away from me please", 7),
    ("in the orange column two blocks touch. take whichever of them is closer to me", 6),
    ("in the pink row two blocks touch and the last one sits a bit apart - take the one sitting apart", 5),
])
def test_a_pair_stated_then_picked_from(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,) and not g.ambiguous, (text, user, g.referents, g.reason, g.notes)


def test_a_statement_without_a_pick_or_a_structure_is_left_alone():
    from grounders.adcg.pair_words import restate
    for said in ("the two touching blocks", "in the row two blocks are touching, put the red one on them",
                 "in the row two blocks are touching, put the left one on the tower"):
        assert restate(said) == said
    # with no structure named the pick is read over the touching blocks anywhere (test_touching_pair_picks.py)
    assert restate("two blocks are touching, take the left one") == "take the leftmost touching block"


def shapes_table(user: str) -> Scene:
    """Blue blocks 21 (front left), 22 (front right) and 23 (behind them, between) make a triangle at
    the person's left; yellow blocks 24..27 a 2 x 2 square at their right (24 front left, 25 front
    right, 26 back left, 27 back right); a red block 28 alone at the back."""
    objs = [block(21, "blue", user, 0.2, 0.05), block(22, "blue", user, 0.2 - 0.058, 0.05),
            block(23, "blue", user, 0.2 - 0.029, 0.05 - 0.056)]
    objs += [block(24 + k, "yellow", user, -0.1 - 0.056 * (k % 2), 0.05 - 0.056 * (k // 2)) for k in range(4)]
    objs.append(block(28, "red", user, 0.0, -0.2))
    return Scene(objects=tuple(objs), user=user)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("the blue triangle, the point that is farthest from me", 23),
    ("the blue blocks form a triangle. take the one at the tip of the triangle farthest from me", 23),
    ("in the triangle-ish clump, the one on the left-hand side of that clump", 21),
    ("from the yellow square of four, take the front right one", 25),
    ("point at the block at the back of the square of four", None),
])
def test_a_clump_named_for_its_outline(adcg, user, text, want):
    g = adcg.ground(text, shapes_table(user))
    if want is None:  # the back of the square is two blocks: a tie to ask about, not the red one
        assert set(g.referents) <= {26, 27} and g.action == "point", (text, user, g.referents, g.action)
        return
    assert g.referents == (want,) and not g.ambiguous, (text, user, g.referents, g.reason, g.notes)


def test_an_outline_word_changes_nothing_without_a_shape():
    from grounders.adcg.structure_words import shapes
    for said in ("point at the red block", "pick up the square block", "the point of the row"):
        assert shapes(said) == said


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("there is a wide gap in the pink row, i want the block alone after the gap", 5),
    ("the pink row: take the one with the bigger gap next to it", 5),
    ("the orange block at the far end of the orange column, after the big gap", 8),
])
def test_a_gap_said_of_a_line(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,) and not g.ambiguous, (text, user, g.referents, g.reason, g.notes)
