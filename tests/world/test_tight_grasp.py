"""A large can is 7.2 cm across and the gripper opens 8 cm: 4 mm of air a side, less than the
few millimetres the stretched arm lags its targets on the way down near the edge of reach. The
pick in world/picking.py settles the hand just above the top before the fingers pass the rim,
so a lone large can far out is lifted (before, a finger landed on the rim and pushed it over)."""

from __future__ import annotations

import pytest

from world.scene import Scene, SceneObject
from world.sim import Sim


def _can(x, y, yaw):
    can = SceneObject(id=1, kind="can", color="white", size="large", position=(x, y, 0.0), yaw=yaw)
    return can.moved((x, y, can.height / 2))


@pytest.mark.parametrize("x, y, yaw", [(0.65, 0.27, 0.22), (0.63, 0.30, 0.14), (0.70, 0.05, 0.0)])
def test_a_large_can_at_the_edge_of_reach_is_lifted(x, y, yaw):
    scene = Scene((_can(x, y, yaw),))
    with Sim(scene) as sim:
        result = sim.pick(1)
        assert result.ok, result.message
        assert sim.pose(1)[0][2] > scene.by_id(1).position[2] + 0.05  # off the table, in the hand
        placed = sim.place(1, (0.5, 0.0))
        assert placed.ok, placed.message
