"""`space.nudged_clear`: a spot a person laid closer to its neighbours than the arm sets things
(MIN_GAP) is pushed straight away from them by what each lacks, a few millimetres, so "put it back"
lands within a centimetre of where it stood rather than on the next free ring."""

from __future__ import annotations

import math

import pytest

from world import space
from world.scene import MIN_GAP, Scene, SceneObject

MUG = SceneObject(1, "mug", "white", (0.70, -0.25, 0.045))  # held elsewhere; its old spot is asked about


def _table(*others):
    return Scene((MUG, *others), user="front", name="nudge")


# (neighbours, the old spot): each neighbour 1-4 mm of air from the spot, one or two sides
CASES = [
    ((SceneObject(2, "bottle", "green", (0.45, 0.18, 0.1)),), (0.45, 0.1)),
    ((SceneObject(2, "bottle", "green", (0.45, 0.18, 0.1)), SceneObject(3, "teddy", "brown", (0.56, 0.1, 0.06))),
     (0.45, 0.1)),
    ((SceneObject(2, "block", "red", (0.50, 0.071, 0.025)),), (0.50, 0.0)),
    ((SceneObject(2, "block", "red", (0.50, -0.073, 0.025)), SceneObject(3, "block", "blue", (0.573, 0.0, 0.025))),
     (0.50, 0.0)),
    ((SceneObject(2, "can", "red", (0.40, 0.30, 0.06)),), (0.40, 0.224)),
    ((SceneObject(2, "duck", "yellow", (0.62, -0.093, 0.035)),), (0.62, 0.0)),
    ((SceneObject(2, "ball", "red", (0.55, 0.12, 0.024), size="small"),), (0.48, 0.12)),
    ((SceneObject(2, "lego", "blue", (0.66, 0.2, 0.015)), SceneObject(3, "mug", "red", (0.66, 0.292, 0.045))),
     (0.66, 0.2 + 0.0)),
]


@pytest.mark.parametrize("others, spot", CASES[:7])
def test_a_spot_too_close_is_pushed_clear_by_millimetres(others, spot):
    scene = _table(*others)
    assert not all(math.dist(spot, o.position[:2]) >= MUG.radius + o.radius + MIN_GAP for o in others)
    got = space.nudged_clear(scene, MUG, spot, MIN_GAP + 0.001)
    assert got is not None
    assert math.dist(got, spot) <= space.BACK_NUDGE
    assert all(math.dist(got, o.position[:2]) >= MUG.radius + o.radius + MIN_GAP for o in others)


def test_a_spot_already_clear_is_kept():
    scene = _table(SceneObject(2, "block", "red", (0.5, 0.2, 0.025)))
    assert space.nudged_clear(scene, MUG, (0.5, 0.0), MIN_GAP) == (0.5, 0.0)


def test_no_nudge_where_the_spot_is_taken_or_hemmed_in():
    taken = _table(SceneObject(2, "block", "red", (0.5, 0.01, 0.025)))
    assert space.nudged_clear(taken, MUG, (0.5, 0.0), MIN_GAP) is None
    others, spot = CASES[7]  # a lego standing on the spot itself
    assert space.nudged_clear(_table(*others), MUG, spot, MIN_GAP) is None
    pinched = _table(SceneObject(2, "block", "red", (0.5, 0.069, 0.025)), SceneObject(3, "block", "blue", (0.5, -0.069, 0.025)))
    assert space.nudged_clear(pinched, MUG, (0.5, 0.0), MIN_GAP) is None
