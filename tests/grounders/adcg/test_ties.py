"""A superlative breaks a tie the factors left (grounders/adcg/ties.py), over scenes written here;
the user stands in front (their left is -y, toward them is +x; the robot's left is +y)."""

import pytest

from grounders.adcg.ties import break_tie, direction_of, landmark_of, landmark_tie
from world.scene import Scene, SceneObject

# three bowls in a line across the table; a fourth nearer the person than the middle one; a mug on the middle one
ROW = Scene(objects=(SceneObject(1, "bowl", "white", (0.5, -0.15, 0.03)), SceneObject(2, "bowl", "white", (0.5, 0.0, 0.03)),
                     SceneObject(3, "bowl", "white", (0.5, 0.15, 0.03)), SceneObject(4, "bowl", "white", (0.65, 0.0, 0.03)),
                     SceneObject(5, "mug", "red", (0.5, 0.0, 0.1))), user="front")


@pytest.mark.parametrize("words, want", [
    ("the bowl furthest to my left", ("left", "user")), ("the bowl farthest to your left", ("left", "robot")),
    ("the rightmost bowl", ("right", "user")), ("the bowl closest to me", ("front", "user")),
    ("the bowl nearest to you robot", ("front", "robot")), ("the bowl furthest away", ("back", "user")),
    ("the bowl left of the nearest mug", None), ("the white bowl", None),
])
def test_the_superlative_and_its_direction(words, want):
    assert direction_of(words.split()) == want


@pytest.mark.parametrize("words, tied, want", [
    ("the bowl furthest to my left", [1, 2, 3], 1), ("the bowl farthest to your left", [1, 2, 3], 3),
    ("the bowl closest to me", [2, 4], 4), ("the bowl furthest away", [2, 4], 2),
    ("the one on top", [2, 5], 5), ("the bottom one", [2, 5], 2),
])
def test_a_clear_lead_breaks_the_tie(words, tied, want):
    picked = break_tie(words.split(), tied, ROW)
    assert picked is not None and picked[0] == want and str(want) in picked[1]


@pytest.mark.parametrize("words, tied", [
    ("the bowl closest to me", [1, 2]),  # side by side: neither is nearer
    ("the top bowl", [1, 3]),  # both flat on the table: 'top' is for the direction words
    ("the white bowl", [1, 2]),  # no superlative
])
def test_no_lead_no_break(words, tied):
    assert break_tie(words.split(), tied, ROW) is None


@pytest.mark.parametrize("words, want", [
    ("the bowl closest to the red mug", ("near", ["the", "red", "mug"])),
    ("bowl farthest from the mug", ("far", ["the", "mug"])),
    ("the bowl nearest the tall tower", ("near", ["the", "tall", "tower"])),
    ("the nearest bowl", None), ("the bowl closest to me", None),
])
def test_the_landmark_of_a_superlative(words, want):
    assert landmark_of(words.split()) == want


def test_a_landmark_superlative_ranks_by_distance():
    # the mug stands on bowl 2; bowls 1, 3 and 4 are each 15 cm from it, so none of them leads
    assert landmark_tie("the bowl closest to the red mug".split(), [1, 3, 4], (5,), ROW) is None
    picked = landmark_tie("the bowl closest to the red mug".split(), [1, 2, 4], (5,), ROW)
    assert picked is not None and picked[0] == 2
    assert landmark_tie("the bowl farthest from the red mug".split(), [2, 4], (5,), ROW)[0] == 4
