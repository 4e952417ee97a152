"""Two balls that half fill a bowl go in side by side (world/placing.py `_bowl_spots`): the first to
one side, as far out as the wall's flat inner faces let it lie (out to the segments' corners it
pressed the face and rolled back toward the middle), the second across from it. Scenes written here."""

from __future__ import annotations

import pytest

from world import checks
from world.scene import scene_from_dict
from world.sim import Sim


def _scene(bowl_xy, a_xy, b_xy, ball_size="medium"):
    r = {"medium": 0.03, "small": 0.024}[ball_size]
    return scene_from_dict({"version": 1, "objects": [
        {"id": 1, "kind": "ball", "color": "red", "size": ball_size, "position": [*a_xy, r]},
        {"id": 2, "kind": "ball", "color": "blue", "size": ball_size, "position": [*b_xy, r]},
        {"id": 3, "kind": "bowl", "color": "white", "position": [*bowl_xy, 0.03]},
        {"id": 4, "kind": "mug", "color": "green", "position": [0.4, 0.22, 0.045]},
    ]})


@pytest.mark.parametrize("bowl_xy, a_xy, b_xy", [
    ((0.6, 0.08), (0.45, -0.2), (0.5, 0.0)),
    ((0.5, -0.15), (0.65, 0.1), (0.4, 0.1)),
    ((0.45, 0.05), (0.62, -0.15), (0.66, 0.12)),
])
def test_two_medium_balls_go_into_a_medium_bowl_side_by_side(bowl_xy, a_xy, b_xy):
    with Sim(_scene(bowl_xy, a_xy, b_xy)) as sim:
        for ball in (1, 2):
            got = sim.place_on(ball, 3)
            assert got.ok, got.message
        assert set(checks.contents(sim.handles().scene_now(), 3)) == {1, 2}
        assert sim.positions()[4] == pytest.approx((0.4, 0.22, 0.045), abs=0.005)  # the mug stayed
