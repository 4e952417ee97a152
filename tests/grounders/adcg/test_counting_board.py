"""Counting from a named end and board words through the ADCG grounder (issue 13), from every
place the person can stand. The scenes are laid out here in the person's own view (their
left-right and near-far, turned into the robot's frame by world.frames), a little uneven as a
hand lays them: a row numbered left to right, a column near to far, a 3 x 3 grid numbered row
by row from the far ("top") row."""

import pytest

from grounders.adcg import board, counting, framing
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
CENTRE = (0.5, 0.0)


def seen(user: str, left: float, near: float) -> tuple[float, float]:
    """A table point `left` m to the person's left of the centre and `near` m toward them."""
    dx, dy = user_to_robot(left, near, user)
    return CENTRE[0] + dx, CENTRE[1] + dy


def block(i: int, color: str, user: str, left: float, near: float, z: float = 0.025) -> SceneObject:
    x, y = seen(user, left, near)
    return SceneObject(i, "block", color, (x, y, z))


def row_scene(user: str) -> Scene:
    """Blocks 1..5 in a slightly wavy row across the view, left to right; a mug far off at the
    back; a green block alone near the person's left."""
    lefts = (0.17, 0.09, 0.015, -0.07, -0.15)
    objs = [block(i + 1, "red", user, lft, 0.01 * (-1) ** i) for i, lft in enumerate(lefts)]
    x, y = seen(user, -0.05, -0.2)
    objs += [SceneObject(6, "mug", "blue", (x, y, 0.045)), block(7, "green", user, 0.22, 0.19)]
    return Scene(objects=tuple(objs), user=user)


def column_scene(user: str) -> Scene:
    """Blocks 11..14 in a column running away from the person, nearest first; a yellow block off
    to the right."""
    objs = [block(11 + i, "blue", user, 0.05 + 0.006 * i, 0.14 - 0.085 * i) for i in range(4)]
    objs.append(block(15, "yellow", user, -0.2, 0.0))
    return Scene(objects=tuple(objs), user=user)


def grid_scene(user: str) -> Scene:
    """Blocks 21..29 in three rows of three: 21 22 23 the far (top) row left to right, 27 28 29 the near one."""
    objs = []
    for r in range(3):
        for c in range(3):
            objs.append(block(21 + 3 * r + c, ("red", "green", "blue")[c], user, 0.085 - 0.085 * c + 0.004 * r,
                              -0.085 + 0.085 * r + 0.003 * c))
    return Scene(objects=tuple(objs), user=user)


# --- the rewrites, read alone -----------------------------------------------------------------
@pytest.mark.parametrize("said, read", [
    ("the one before the last in the row", "the next to last one in the row"),
    ("the second from last block", "the next to last block"),
    ("the 3rd to last cube", "the third to last cube"),
    ("the last but two", "the third to last"),
    ("two in from the far end", "the second one from the far end"),
    ("the block three in from the left", "the third block from the left"),
    ("the cube second from the top", "the second cube from the top"),
    ("no. 2 from the left", "the second one from the left"),
    ("the 2nd counting from the end nearest me", "the 2nd one from the near end"),
    ("the second block from my end", "the second block from the near end"),
    ("the fourth from the end closest to you", "the fourth one from the robot's end"),
    ("3rd red from my right", "the 3rd red one from my right"),
    ("2nd from left in back row", "the 2nd one from the left in the back row"),
])
def test_counting_words_read_as_the_grammars_forms(said, read):
    assert counting.rewrite(said)[0] == read


def test_counting_leaves_plain_words_alone():
    for said in ("pick up the two last blocks", "the red block next to the mug", "the second block from the left"):
        text, notes = counting.rewrite(said)
        assert text == said and not notes


@pytest.mark.parametrize("said, read", [
    ("the block in the upper-left corner of the table", "the upper left block"),
    ("which cube is sitting in the bottom right corner", "the bottom right cube"),
    ("the top-right corner block", "the top right block"),
    ("top left corner", "the top left one"),
    ("whatever is in the lower left corner", "the lower left one"),
    ("the top block of the square grid of blocks", "the top block in the group"),
    ("the left block on the board", "the left block"),
    ("the second level of the tower", "the second one of the tower"),
])
def test_board_words_read_as_the_grammars_forms(said, read):
    assert board.rewrite(said)[0] == read


@pytest.mark.parametrize("said, read", [
    ("counting from my right, take the second block in the row.", "take the second block from my right in the row"),
    ("in the row, count from the left end and take the third one", "in the row, take the third one from the left end"),
    ("there's a row of mugs at the back. take the middle one", "a row of mugs at the back, take the middle one"),
    ("in the top row, the one farthest from me, take the first block", "in the top row, take the first block"),
    ("take the third block from my left - no, sorry, second from my left", "take the block second from my left"),
    ("in the top row - sorry, i mean the bottom row - take the left one", "in the bottom row, take the left one"),
    ("bottom row middle pls", "the bottom row, the middle one"),
    ("column, far end", "the column, the one at the far end"),
    ("cans at the back, 2nd from right", "the 2nd can from right at the back"),
    ("in the row nearest to me, take the last one", "in the front row, take the last one"),
    ("the row farthest from me, the middle block", "the back row, the middle block"),
    ("pick up the blue block and put it on the mug", "pick up the blue block and put it on the mug"),
])
def test_scene_setting_clauses_become_one_instruction(said, read):
    got = framing.reframe(said)
    if said.startswith("take the third"):
        assert "second from my left" in got and "third" not in got
    else:
        assert got == read


# --- grounded, from every side of the table -------------------------------------------------------
ROW_CASES = [
    ("the second block from the left in the row", 2),
    ("the one before the last in the row", 4),
    ("pick up the next-to-last block of the line", 4),
    ("the second from last block in the row", 4),
    ("grab the block two in from the right end of the row", 4),
    ("the block second from the right in the row", 4),
    ("the third block counting from the right in the row", 3),
    ("counting from the left, take the second block in the row", 2),
    ("in the row, count from the right-hand end and take the second one", 4),
    ("row, 2nd from my right", 4),
    ("the last but two in the row", 3),
    ("no. 2 from the left in the row", 2),
    ("the penultimate cube of the row", 4),
]


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", ROW_CASES)
def test_counting_along_a_row(grounder, user, text, gold):
    g = grounder.ground(text, row_scene(user))
    assert g.referents == (gold,) and not g.ambiguous, (g.referents, g.reason, g.notes)


COLUMN_CASES = [
    ("the second block from the end nearest me in the column", 12),
    ("the nearest-but-one block of the column", 12),
    ("the second block from my end of the column", 12),
    ("the second from the far end of the column", 13),
    ("counting from the end closest to me, take the third block of the column", 13),
    ("the block second from the top of the column", 13),
    ("the last block in the column", 14),
]


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", COLUMN_CASES)
def test_counting_along_a_column(grounder, user, text, gold):
    g = grounder.ground(text, column_scene(user))
    assert g.referents == (gold,) and not g.ambiguous, (g.referents, g.reason, g.notes)


GRID_CASES = [
    ("the block in the upper-left corner of the grid", (21,)),
    ("the top right block", (23,)),
    ("take the lower left corner block", (27,)),
    ("bottom-right one", (29,)),
    ("which block is in the top-right corner?", (23,)),
    ("the middle row", (24, 25, 26)),
    ("the blocks in the middle column", (22, 25, 28)),
    ("the centre block of the grid", (25,)),
    ("the top row, the middle one", (22,)),
    ("bottom row middle", (28,)),
    ("top row far left", (21,)),
    ("the third block of the back row", (23,)),
    ("the second block from the left in the bottom row", (28,)),
]


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", GRID_CASES)
def test_board_words_on_a_grid(grounder, user, text, gold):
    g = grounder.ground(text, grid_scene(user))
    assert tuple(sorted(g.referents)) == gold and not g.ambiguous, (g.referents, g.reason, g.notes)


def test_the_rewrites_are_noted(grounder):
    g = grounder.ground("the one before the last in the row", row_scene("front"))
    assert any("counting words" in n for n in g.notes)
    g = grounder.ground("the block in the upper-left corner of the grid", grid_scene("front"))
    assert any("board words" in n for n in g.notes)
