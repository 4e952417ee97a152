"""Crowded tables people set: the hand's footprint turns with it, so a grasp whose long palm runs
past a close neighbour is found, and tables of touching blocks are picked for real."""

import math

import pytest

from world.grasp import plan_grasp
from world.picking import clear_height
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


def touching_x_line(size: str, x: float, y: float):
    """Three touching blocks in a line along x (toward the base), the middle one (2) at (x, y)."""
    side = {"medium": 0.05, "large": 0.06}[size]
    return scene_from_dict({"version": 1, "objects": [
        {"id": i, "kind": "block", "color": "red", "size": size, "position": [x + side * (i - 2), y]}
        for i in (1, 2, 3)]}, "line")


# places where the lift shoved the neighbour on the base's side 1-4 cm before the lift went exact and slow
@pytest.mark.parametrize("size, x, y", [("medium", 0.35, 0.25), ("medium", 0.5, 0.0), ("medium", 0.65, -0.1),
                                        ("large", 0.42, 0.1), ("large", 0.58, 0.25), ("large", 0.65, 0.0)])
def test_the_middle_of_a_touching_line_toward_the_base_is_picked_without_a_shove(size, x, y):
    scene = touching_x_line(size, x, y)
    sim = Sim(scene)
    try:
        picked = sim.pick(2)
        assert picked.ok, picked.message
        assert sim.pose(2)[0][2] > 0.1
        for i in (1, 3):
            assert math.dist(sim.pose(i)[0][:2], scene.by_id(i).position[:2]) < 0.005, i
    finally:
        sim.close()


def test_clear_height_is_the_rise_past_the_neighbours_beside_only():
    scene = touching_x_line("large", 0.5, 0.0)
    objs = {o.id: o for o in scene.objects}
    at = {i: (*o.position[:2], o.height / 2) for i, o in objs.items()}
    beside = [(objs[i], at[i]) for i in (1, 3)]
    assert clear_height(objs[2], at[2], beside) == pytest.approx(objs[1].height + 0.005)
    far = [(objs[1].moved((0.3, 0.2, at[1][2])), (0.3, 0.2, at[1][2]))]
    assert clear_height(objs[2], at[2], far) is None


def test_an_exact_ik_solution_puts_the_hand_on_its_target():
    sim = Sim(scene_from_dict({"version": 1, "objects": [
        {"id": 1, "kind": "block", "color": "red", "position": [0.3, 0.3]}]}, "ik"))
    try:
        arm = sim.arm
        for target, yaw in (((0.5, 0.05, 0.03), math.pi / 2), ((0.38, -0.2, 0.1), 0.3), ((0.62, 0.2, 0.06), 0.0)):
            arm.move_to(target, yaw)
            q = arm.ik(target, yaw, exact=True)
            arm.reset_joints([*q, 0.04, 0.04])
            assert math.dist(arm.ee_position(), target) < 0.0005, target
    finally:
        sim.close()


def test_the_bench_counts_what_the_fixed_disc_hand_refused():
    from world.grasp import DISC_HAND, HAND

    scene = mug_beside_teddy(0.0, 0.0)
    mug, teddy = scene.by_id(3), scene.by_id(5)
    others = [(teddy, teddy.position)]
    assert type(plan_grasp(mug, mug.position, mug.yaw, others, DISC_HAND)).__name__ == "NoGrasp"
    assert type(plan_grasp(mug, mug.position, mug.yaw, others, HAND)).__name__ == "Grasp"
