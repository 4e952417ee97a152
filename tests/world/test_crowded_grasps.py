"""Crowded tables people set: the hand's footprint turns with it, so a grasp whose long palm runs
past a close neighbour is found, and tables of touching blocks are picked for real."""

import math

import pytest

from world.grasp import plan_grasp
from world.scene import scene_from_dict
from world.sim import Sim


def mug_beside_teddy(yaw: float, bearing: float):
    """A medium mug and a teddy whose surfaces are 2.5 cm apart (centres 13 cm), free room elsewhere."""
    return scene_from_dict({"version": 1, "objects": [
        {"id": 3, "kind": "mug", "color": "green", "position": [0.5, 0.0], "yaw": yaw},
        {"id": 5, "kind": "teddy", "color": "brown",
         "position": [0.5 + 0.13 * math.cos(bearing), 0.13 * math.sin(bearing)]}]}, "crowded")


@pytest.mark.parametrize("yaw", [0.0, 0.4, 0.785, 1.2, 1.57, 2.4])
@pytest.mark.parametrize("bearing", [0.0, 0.785, 1.57, 3.14])
def test_a_mug_beside_a_teddy_has_a_grasp(yaw, bearing):
    scene = mug_beside_teddy(yaw, bearing)
    mug, teddy = scene.by_id(3), scene.by_id(5)
    grasp = plan_grasp(mug, mug.position, mug.yaw, [(teddy, teddy.position)])
    assert type(grasp).__name__ == "Grasp", grasp


@pytest.mark.parametrize("yaw, bearing", [(0.0, 0.0), (0.785, 1.57)])  # both main axes were blocked before
def test_the_mug_beside_the_teddy_is_really_picked_and_placed(yaw, bearing):
    sim = Sim(mug_beside_teddy(yaw, bearing))
    try:
        picked = sim.pick(3)
        assert picked.ok, picked.message
        placed = sim.place(3, (0.45, 0.25, 0.0))
        assert placed.ok, placed.message
        assert math.dist(sim.scene().by_id(5).position[:2], mug_beside_teddy(yaw, bearing).by_id(5).position[:2]) < 0.01
    finally:
        sim.close()


def test_the_middle_of_a_row_of_touching_cubes_and_a_tower_without_z():
    row = [{"id": i, "kind": "block", "color": "red", "size": "small", "position": [0.5, -0.1 + 0.04 * i]}
           for i in range(1, 6)]
    tower = [{"id": 10 + i, "kind": "block", "color": "blue", "position": [0.62, 0.15]} for i in range(3)]
    sim = Sim(scene_from_dict({"version": 1, "objects": row + tower}, "hand"))
    try:
        picked = sim.pick(3)
        assert picked.ok, picked.message
        assert sim.scene().by_id(3).position[2] > 0.1  # it left the table
        assert sim.place(3, (0.4, -0.25, 0.0)).ok
        assert sim.pick(12).ok  # the top of the tower
        assert sim.place(12, (0.4, 0.25, 0.0)).ok
    finally:
        sim.close()


def test_the_bench_counts_what_the_fixed_disc_hand_refused():
    from world.grasp import DISC_HAND, HAND

    scene = mug_beside_teddy(0.0, 0.0)
    mug, teddy = scene.by_id(3), scene.by_id(5)
    others = [(teddy, teddy.position)]
    assert type(plan_grasp(mug, mug.position, mug.yaw, others, DISC_HAND)).__name__ == "NoGrasp"
    assert type(plan_grasp(mug, mug.position, mug.yaw, others, HAND)).__name__ == "Grasp"
