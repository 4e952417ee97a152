"""Words for a structure's size and spacing, and for its members, on a table of our own (issue 13):
a long skewed row and a short touching one, a tall off-centre tower and a short one."""

import math

import pytest

from grounders import GROUNDERS
from grounders.adcg import structure_words
from grounders.adcg.symbols import Container, Geometry
from world.scene import scene_from_dict


def _block(i, x, y, z=0.025, color="red"):
    return {"id": i, "kind": "block", "color": color, "size": "medium", "position": [x, y, z]}


def _table():
    """For a person in front (x toward them, their left at -y): five orange blocks in a row 1.5..3 cm
    apart and skewed 10 degrees (1 at their left), three purple blocks touching in a row nearer them
    (6 at their left), a white tower of four stacked by hand and a black tower of two."""
    objs, skew = [], math.radians(10)
    y = -0.26
    for k, gap in enumerate([0.0, 0.065, 0.08, 0.07, 0.075]):
        y += gap
        objs.append(_block(k + 1, round(0.40 + (y + 0.26) * math.sin(skew), 4), round(y, 4), color="orange"))
    objs += [_block(6 + k, 0.62, round(-0.18 + 0.051 * k, 4), color="purple") for k in range(3)]
    shifts = [(0.0, 0.0), (0.01, 0.006), (0.003, -0.012), (0.012, 0.0)]
    objs += [_block(9 + k, 0.45 + dx, 0.24 + dy, 0.025 + 0.05 * k, color="white") for k, (dx, dy) in enumerate(shifts)]
    objs += [_block(13, 0.66, 0.2, color="black"), _block(14, 0.663, 0.202, 0.075, color="black")]
    return scene_from_dict({"version": 1, "user": "front", "objects": objs})


@pytest.fixture(scope="module")
def table():
    return _table()


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


def test_spacing_and_size_pick_the_extreme_structure(table):
    geo = Geometry(table)
    long_row, touching_row = Container("row", (1, 2, 3, 4, 5)), Container("row", (6, 7, 8))
    assert geo.extreme("long", long_row) and not geo.extreme("long", touching_row)
    assert geo.extreme("short", touching_row) and geo.extreme("tight", touching_row)
    assert geo.extreme("loose", long_row) and not geo.extreme("tight", long_row)


@pytest.mark.parametrize("said,plain", [
    ("the longer of the two rows", "the longer row"),
    ("the shortest one of the stacks", "the shortest stack"),
    ("the far end of the column", "the farthest one of the column"),
    ("the very top of the tall tower", "the top one of the tall tower"),
    ("the row of blocks that are touching", "the touching row of blocks"),
    ("the row of touching cubes", "the touching row of cubes"),
    ("short row left end", "the leftmost one in the short row"),
    ("short towers top block", "the top block in the short tower"),
    ("rightmost in shorter row", "the rightmost one in the shorter row"),
    ("right end in longer white row", "the rightmost one in the longer white row"),
    ("the middle one of the three purple ones", "the middle purple one"),
    ("the two red blocks that touch", "the two touching red blocks"),
    ("the blue ones squished together", "the touching blue ones"),
    ("touch the red block", "touch the red block"),
    ("the green block on top of the short tower", "the top green block of the short tower"),
    # destinations and places stay as they are: the move reader owns them
    ("put it at the far end of the row", "put it at the far end of the row"),
    ("put the green block on top of the short tower", "put the green block on top of the short tower"),
    ("the top of the table", "the top of the table"),
])
def test_plain_forms(said, plain):
    assert structure_words.plain(said) == plain


@pytest.mark.parametrize("said,plain", [
    ("the red stack is all wonky, 2nd block from bottom", "the red stack , 2nd block from bottom"),
    ("the long line's a bit crooked; get the one in the middle of it", "get the one in the middle of the long line"),
    ("of the two towers, go to the short one and take its top block", "take the top block of the short tower"),
    ("there are two rows here. from the longer one, take the left block", "from the longer row , take the left block"),
    ("pick up the red block, then put it on the tower", "pick up the red block, then put it on the tower"),
    ("out of the short stack grab the top one", "out of the short stack , grab the top one"),
    ("go over to the taller stack and grab its bottom block", "grab the bottom block of the taller stack"),
    ("the green stack, grab the top 1", "the green stack, grab the top one"),
    ("take block 1", "take block 1"),
    ("from the tall stack the bottom one", "from the tall stack , the bottom one"),
    ("out of the blue line the block at its near end", "the block at the near end of the blue line"),
    ("look at the mug and take the red block", "look at the mug and take the red block"),
    # the structures introduced first with no 'there are' (what reframe leaves of it)
    ("the two stacks over by the mug, from the shorter of the two, take the top block",
     "from the shorter stack , take the top block"),
    ("the middle cube of the line more long", "the middle cube of the longer line"),
    ("the one most near to me", "the one nearest to me"),
    ("the mug more far from the bowl", "the mug farther from the bowl"),  # "from" follows: it stays after
    # a few things named first, then which of them to take
    ("the three greens in a bunch -- grab the middle one", "the three greens in a bunch -- grab the middle one"),
    ("those two yellows that are touching; take the left one", "take the left one of those two touching yellow ones"),
    ("the 2 blocks that touch, i want the far one of them", "i want the far one of the 2 touching blocks"),
    ("the two purple blocks, then put it on the tower", "the two purple blocks, then put it on the tower"),
])
def test_a_sentence_about_a_structure_then_its_member(said, plain):
    assert structure_words.statement(said) == plain


CASES = [
    ("pick up the longer of the two rows", (1, 2, 3, 4, 5)),
    ("point at the shorter row", (6, 7, 8)),
    ("the row of blocks that are touching", (6, 7, 8)),
    ("the touching row", (6, 7, 8)),
    ("the loose row", (1, 2, 3, 4, 5)),
    ("the taller of the two towers", (9, 10, 11, 12)),
    ("the smaller stack", (13, 14)),
    ("grab the top of the short tower", (14,)),
    ("grab the top block of the higher stack", (12,)),
    ("the bottom block of the 4-block tower", (9,)),
    ("take the top block off the shorter stack, the one with only two blocks in it", (14,)),
    ("the left end of the long line", (1,)),
    ("the right end of the long row", (5,)),
    ("short row middle one", (7,)),
    ("shorter row, rightmost", (8,)),
    ("the purple row, left end", (6,)),
    ("the orange line", (1, 2, 3, 4, 5)),
    ("the row of purple blocks", (6, 7, 8)),
    ("the middle one of the blocks pushed together", (7,)),
    ("the rightmost one of the blocks that touch each other", (8,)),
    ("the middle of the touching row", (7,)),
    ("the tall tower leans a bit, take its top block", (12,)),
    ("the long line is kinda crooked, get the one in the middle of it", (3,)),
    ("the leaning tower of four, the second block", (10,)),
    ("from the longer of the two rows, take the middle block", (3,)),
    ("in the shorter row, the one with only three blocks, take the block on the far right", (8,)),
]


@pytest.mark.parametrize("text,gold", CASES)
def test_structure_words_ground(adcg, table, text, gold):
    g = adcg.ground(text, table)
    assert tuple(sorted(g.referents)) == gold and not g.ambiguous, (text, g.referents, g.reason, g.notes)


def test_two_strays_a_hand_apart_are_no_short_row(adcg):
    """Three touching blocks in a row, five in a longer one, and two strays 13 cm apart that line up:
    the strays are no row of two, so "the short row" is the three."""
    objs = [_block(1 + k, 0.45, -0.2 + 0.051 * k, color="blue") for k in range(3)]
    objs += [_block(4 + k, 0.62, -0.2 + 0.065 * k, color="green") for k in range(5)]
    objs += [_block(9, 0.42, 0.15, color="red"), _block(10, 0.44, 0.28, color="yellow")]
    scene = scene_from_dict({"version": 1, "user": "front", "objects": objs})
    geo = Geometry(scene)
    assert not geo.well_formed_one(Container("row", (9, 10)))
    assert geo.extreme("short", Container("row", (1, 2, 3)))
    assert tuple(sorted(adcg.ground("the short row", scene).referents)) == (1, 2, 3)


def test_a_stated_colour_inside_a_sized_structure_is_never_overridden(adcg, table):
    g = adcg.ground("the purple block in the middle of the long row", table)  # the long row is orange
    assert g.ambiguous and "purple" in (g.reason or "")  # it asks, naming the colour it could not honour
