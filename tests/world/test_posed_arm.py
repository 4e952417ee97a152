"""The posed arm's check (world/arm_cast.py): where the survey of links 2-6 (the least over every yaw
and both sides) refuses a pick beside a tall tower, the arm posed for the grasp itself may miss it."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from world.arm_cast import arm_blockers
from world.arm_clearance import LOWEST
from world.grasp import UNSURVEYED_HAND, NoGrasp, plan_grasp
from world.picking import grasp_for
from world.scene import scene_from_dict
from world.sim import Sim


def _tower_scene(block_xy, tower_xy, levels=4):
    objs = [{"id": 1, "kind": "block", "color": "green", "size": "small", "position": [*block_xy, 0.02]}]
    z, sizes = 0.0, ("large", "medium", "small", "small", "small")
    heights = {"large": 0.06, "medium": 0.05, "small": 0.04}
    for k in range(levels):
        h = heights[sizes[k]]
        objs.append({"id": 2 + k, "kind": "block", "color": "red", "size": sizes[k], "position": [*tower_xy, z + h / 2]})
        z += h
    return scene_from_dict({"version": 1, "objects": objs})


# a small block with a tower of four (19 cm) 10-13 cm to the side of the arm's line, a little toward the base
BESIDE = [((0.62, -0.06), (0.52, -0.18)), ((0.60, 0.05), (0.50, 0.17)), ((0.58, -0.10), (0.47, -0.21))]


@pytest.mark.parametrize("block_xy, tower_xy", BESIDE)
def test_a_tower_beside_the_arm_no_longer_refuses_the_pick(block_xy, tower_xy):
    scene = _tower_scene(block_xy, tower_xy)
    near = [(o, o.position) for o in scene.objects if o.id != 1]
    block = scene.by_id(1)
    assert isinstance(plan_grasp(block, block.position, 0.0, near), NoGrasp)  # the survey refuses
    with Sim(scene) as sim:
        before = sim.positions()
        got = sim.pick(1)
        assert got.ok, got.message
        after = sim.positions()
        assert all(math.dist(before[k], after[k]) < 0.01 for k in before if k != 1)


def test_a_tower_under_the_arm_still_blocks_it():
    # the tower stands on the arm's line, 12 cm back toward the base: the forearm passes over it lower than its top
    scene = _tower_scene((0.64, 0.0), (0.52, 0.0), levels=5)
    block = scene.by_id(1)
    near = [(o, o.position) for o in scene.objects if o.id != 1]
    with Sim(scene) as sim:
        g = plan_grasp(block, block.position, 0.0, near, UNSURVEYED_HAND)
        assert not isinstance(g, NoGrasp)
        assert arm_blockers(sim.arm, replace(g, yaw=0.0), near, LOWEST)  # the hand closing across the line
        joints = sim.arm.joints()
        assert isinstance(grasp_for(sim.handles(), block, block.position, 0.0), NoGrasp)
        assert max(abs(a - b) for a, b in zip(joints, sim.arm.joints())) < 1e-9  # the joints are put back
