"""Structures laid by hand (issue 13) and the words people use for them, on the real ADCG grounder:
a skewed wavy row of seven, a touching bent column, an off-centre tower of four and a short tower."""

import math

import pytest

from grounders import GROUNDERS
from grounders.adcg.symbols import Geometry, adcg_containers
from world.scene import scene_from_dict


def _block(i, x, y, z=0.025, color="red", yaw=0.0):
    return {"id": i, "kind": "block", "color": color, "size": "medium", "position": [x, y, z], "yaw": yaw}


def _scene():
    objs = []
    # Row of 7 for a user in front (across their view = along robot y), skewed 15 degrees, face gaps
    # 1.5..3 cm (2x), blocks 0..1.2 cm off the line.
    jitter = [0.0, 0.012, -0.01, 0.008, -0.012, 0.01, 0.0]
    gaps = [0.065, 0.08, 0.07, 0.075, 0.065, 0.08]
    skew = math.radians(15)
    x, y = 0.40, 0.27
    for k in range(7):
        objs.append(_block(k + 1, round(x + jitter[k], 4), round(y, 4), color="yellow" if k != 3 else "purple",
                           yaw=skew))
        if k < 6:
            x, y = x + gaps[k] * math.sin(skew), y - gaps[k] * math.cos(skew)
    # Column of 4 touching blocks (toward the user = +x), bending by 10 degrees, at the robot's right.
    cx, cy, heading = 0.42, -0.30, 0.0
    for k in range(4):
        objs.append(_block(8 + k, round(cx, 4), round(cy, 4), color="blue", yaw=heading))
        heading += math.radians(4)
        cx, cy = cx + 0.0505 * math.cos(heading), cy + 0.0505 * math.sin(heading)
    # A tower of four, each block off the one below by up to a third of a block; a tower of two.
    offsets = [(0.0, 0.0), (0.012, 0.004), (0.004, -0.01), (0.014, -0.002)]
    for k, (dx, dy) in enumerate(offsets):
        objs.append(_block(12 + k, 0.66 + dx, 0.2 + dy, 0.025 + 0.05 * k, color="green"))
    objs += [_block(16, 0.66, -0.02, 0.025, color="green"), _block(17, 0.667, -0.02, 0.075, color="green")]
    return scene_from_dict({"version": 1, "user": "front", "objects": objs})


@pytest.fixture(scope="module")
def hand_scene():
    return _scene()


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


def test_hand_laid_structures_are_recognised_whole(hand_scene):
    geo = Geometry(hand_scene)
    found = {str(c) for c in adcg_containers(geo.ids, geo)}
    assert "row(7,6,5,4,3,2,1)" in found  # one row of seven (7 is at the user's left), not four plus strays
    assert "column(11,10,9,8)" in found  # near to far: 11 stands nearest the user
    assert "tower(12,13,14,15)" in found and "tower(16,17)" in found


CASES = [
    # counting from a named end
    ("pick up the next-to-last cube of that line", 2),
    ("pick up the next to last block in the row", 2),
    ("grab the second block from the right end of the row", 2),
    ("grab the second block from the left end of the row", 6),
    ("take the penultimate block of the row", 2),
    # superlatives inside a structure
    ("pick up the nearest-but-one block of the column", 10),
    ("pick up the farthest but one block of the column", 9),
    ("grab the leftmost but one block in the row", 6),
    # board words and orientation
    ("pick up the middle block in the horizontal line", 4),
    ("pick up the nearest block of the vertical line", 11),
    ("grab the farthest block in the vertical line", 8),
    # structure size words
    ("pick up the top block of the short tower", 17),
    ("pick up the top block of the tall tower", 15),
    ("grab the top block of the tallest stack", 15),
    ("pick up the bottom block of the short tower", 16),
    ("pick up the purple block in the middle of the long line", 4),
    ("the middle block in the row of blocks", 4),
    # a comparison said with more / most, before or after its noun
    ("take the top of the stack more short", 17),
    ("the bottom block of the most tall tower", 12),
]


@pytest.mark.parametrize("text,gold", CASES)
def test_structure_words_on_a_hand_laid_table(adcg, hand_scene, text, gold):
    g = adcg.ground(text, hand_scene)
    assert g.referents == (gold,), (text, g.referents, g.reason)


def test_top_row_is_the_far_row_for_a_person_facing_the_table(adcg):
    objs = [_block(i + 1, 0.42, 0.1 - 0.065 * i) for i in range(3)] + \
           [_block(i + 4, 0.62, 0.1 - 0.065 * i, color="blue") for i in range(3)]
    scene = scene_from_dict({"version": 1, "user": "front", "objects": objs})
    far = set(adcg.ground("point at the top row", scene).referents)
    near = set(adcg.ground("point at the bottom row", scene).referents)
    assert far == {1, 2, 3} and near == {4, 5, 6}  # x grows toward a user in front
    assert adcg.ground("pick up the upper left block", scene).referents == (3,)


def _line_and_pair_scene():
    """A person at the robot's left: to them a wobbly green line running toward them is a column, a
    red line across their view a row; two yellow blocks touch and a third stands apart."""
    objs = [_block(k + 1, x, y, color="green")
            for k, (x, y) in enumerate([(0.45, -0.12), (0.458, -0.06), (0.452, 0.005), (0.466, 0.06), (0.475, 0.125)])]
    objs += [_block(6 + k, 0.38 + 0.062 * k, -0.30, color="red") for k in range(3)]
    objs += [_block(9, 0.66, -0.05, color="yellow"), _block(10, 0.7115, -0.05, color="yellow"),
             _block(11, 0.64, 0.10, color="yellow")]
    return scene_from_dict({"version": 1, "user": "left", "objects": objs})


@pytest.mark.parametrize("text,gold", [
    # "line" names a column as well as a row: the colour says which line
    ("take the middle block of the green line", 3),
    ("pick up the nearest block in the green line", 5),
    ("the red line, the block on its left end", 8),
    ("from the green line take the nearest block", 5),  # the structure, then the command, no comma
    ("the red line of three blocks, the middle one", 7),  # a line "of three blocks" is no set of blocks
    # a few things named first, then which of them to take
    ("the two yellows that are touching - grab the right one", 9),
    ("those 2 yellow blocks that touch; take the left one of them", 10),
    ("point at the two blocks of the yellow row that touch each other", None),  # the clause after the row
    ("show me the two blocks in the yellow row who are touching each others", None),
])
def test_a_line_either_way_and_one_of_a_touching_pair(adcg, text, gold):
    g = adcg.ground(text, _line_and_pair_scene())
    want = (9, 10) if gold is None else (gold,)
    assert tuple(sorted(g.referents)) == want and not g.ambiguous, (text, g.referents, g.reason, g.notes)


def test_a_row_with_two_tower_bases_lined_up_past_its_end_is_the_row_alone():
    """Four touching-ish blocks in a row, then 7 cm on a two-block tower and 8 cm on another: the
    wide gaps split the line twice, so the row of four is proposed and well formed."""
    objs = [_block(k + 1, 0.45, 0.20 - 0.057 * k, color="blue") for k in range(4)]
    objs += [_block(5, 0.452, 0.20 - 0.057 * 3 - 0.12), _block(6, 0.452, 0.20 - 0.057 * 3 - 0.12, 0.075),
             _block(7, 0.448, 0.20 - 0.057 * 3 - 0.25), _block(8, 0.448, 0.20 - 0.057 * 3 - 0.25, 0.075)]
    geo = Geometry(scene_from_dict({"version": 1, "user": "front", "objects": objs}))
    assert [str(c) for c in geo.well_formed("row")] == ["row(4,3,2,1)"]  # left to right as the person sees it


def test_two_corners_of_a_clump_of_three_are_no_short_row():
    """Three blocks in a little triangle: any two of them line up, but a person sees one clump."""
    objs = [_block(1, 0.50, 0.10), _block(2, 0.50, 0.04), _block(3, 0.555, 0.07)]
    objs += [_block(4 + k, 0.35, -0.05 - 0.056 * k, color="blue") for k in range(3)]
    geo = Geometry(scene_from_dict({"version": 1, "user": "front", "objects": objs}))
    assert [str(c) for c in geo.well_formed("row")] == ["row(6,5,4)"]
    assert {frozenset(c.members) for c in geo.well_formed("group")} == {frozenset({1, 2, 3}), frozenset({4, 5, 6})}
