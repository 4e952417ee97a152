"""Crowded household tables with the measured hand (world/grasp.py, world/arm_clearance.py): the
arm passes over neighbours lower than it where it passes, the hand clears what a neighbour has at
its own height, a bowl takes several things side by side. Each newly allowed pick is run for real
(it leaves the table and lands where put); tables with no room at all stay refused."""

import math

import pytest

from world.arm_clearance import underside
from world.arm_survey import ARM_LINKS, cast
from world.arm_table import BANDS, U_BINS
from world.checks import standing_on
from world.grasp import HAND, PREVIOUS_HAND, NoGrasp, plan_grasp
from world.scene import scene_from_dict
from world.sim import Sim


def _scene(items):
    objects = []
    for i, (kind, color, pos, *size) in enumerate(items, 1):
        objects.append({"id": i, "kind": kind, "color": color, "position": list(pos), **({"size": size[0]} if size else {})})
    return scene_from_dict({"version": 1, "objects": objects}, "crowded")


# Object 1 is the one to pick; the old turning hand (PREVIOUS_HAND) refused every one of these.
ROOM_NOW = {
    "mug_beside_bottle": [("mug", "white", (0.45, 0.10)), ("bottle", "green", (0.45, 0.185)),
                          ("teddy", "brown", (0.565, 0.10))],
    "ball_before_bottle": [("ball", "yellow", (0.66, 0.20), "small"), ("bottle", "green", (0.46, 0.18)),
                           ("teddy", "brown", (0.57, 0.10))],
    "mug_between_bottle_and_teddy": [("mug", "red", (0.60, -0.05)), ("bottle", "blue", (0.40, -0.05)),
                                     ("teddy", "brown", (0.56, 0.09))],
    "teddy_behind_bottle": [("teddy", "pink", (0.64, -0.18), "small"), ("bottle", "blue", (0.40, -0.06)),
                            ("bowl", "blue", (0.50, -0.15))],
    "can_by_two_bottles": [("can", "red", (0.55, 0.0)), ("bottle", "green", (0.45, 0.03)),
                           ("bottle", "blue", (0.47, -0.09))],
    "mug_near_teddy_head": [("mug", "green", (0.40, 0.20)), ("teddy", "brown", (0.40, 0.325)),
                            ("bottle", "red", (0.30, 0.10))],
    "bowl_among_mug_teddy_bottle": [("bowl", "white", (0.50, -0.15)), ("mug", "red", (0.62, -0.05)),
                                    ("teddy", "pink", (0.63, -0.18), "small"), ("bottle", "blue", (0.38, -0.05))],
    "small_mug_by_bottle_pair": [("mug", "blue", (0.62, 0.12), "small"), ("bottle", "green", (0.50, 0.12)),
                                 ("bottle", "white", (0.52, 0.22))],
}
# No grasp has room on these: tried one closing axis after another in pybullet, every one slipped,
# pushed a neighbour or knocked one off the table.
NO_ROOM = {
    "block_in_touching_grid": [("block", "red", (0.55, 0.0))] + [
        ("block", "blue", (0.55 + dx, dy)) for dx in (-0.05, 0.0, 0.05) for dy in (-0.05, 0.0, 0.05) if dx or dy],
    "mug_ringed_by_bottles": [("mug", "white", (0.55, 0.0))] + [
        ("bottle", "green", (0.55 + dx, dy)) for dx, dy in ((0.085, 0.0), (-0.085, 0.0), (0.0, 0.085), (0.0, -0.085),
                                                             (0.06, 0.06), (-0.06, 0.06), (0.06, -0.06), (-0.06, -0.06))],
    "ball_between_cans": [("ball", "red", (0.5, 0.1))] + [
        ("can", "blue", (0.5 + dx, 0.1 + dy)) for dx, dy in ((0.066, 0.0), (-0.066, 0.0), (0.0, 0.066), (0.0, -0.066),
                                                             (0.047, 0.047), (-0.047, 0.047), (0.047, -0.047),
                                                             (-0.047, -0.047))],
}


def _plan(scene, hand):
    target = scene.by_id(1)
    others = [(o, o.position) for o in scene.objects if o.id != 1]
    return plan_grasp(target, target.position, target.yaw, others, hand)


@pytest.mark.parametrize("layout", sorted(ROOM_NOW))
def test_the_measured_hand_finds_room_the_old_one_did_not(layout):
    scene = _scene(ROOM_NOW[layout])
    assert isinstance(_plan(scene, PREVIOUS_HAND), NoGrasp)
    assert not isinstance(_plan(scene, HAND), NoGrasp)


@pytest.mark.parametrize("layout", sorted(ROOM_NOW))
def test_the_newly_allowed_pick_really_lifts_and_lands(layout):
    scene = _scene(ROOM_NOW[layout])
    with Sim(scene) as sim:
        start = sim.pose(1)[0]
        picked = sim.pick(1)
        assert picked.ok, picked.message
        assert sim.pose(1)[0][2] > start[2] + 0.05  # it left the table
        spot = (0.55, -0.28)
        placed = sim.place(1, spot)
        assert placed.ok, placed.message
        assert math.dist(sim.pose(1)[0][:2], spot) < 0.015
        for other in scene.objects[1:]:  # nobody else was moved
            assert math.dist(sim.pose(other.id)[0], other.position) < 0.01 or other.kind == "bowl"


@pytest.mark.parametrize("layout", sorted(NO_ROOM))
def test_tables_with_no_room_stay_refused(layout):
    scene = _scene(NO_ROOM[layout])
    plan = _plan(scene, HAND)
    assert isinstance(plan, NoGrasp) and plan.why == "blocked"
    with Sim(scene) as sim:
        result = sim.pick(1)
        assert not result.ok and "no room for my hand" in result.message


def test_the_table_of_the_arm_underside_is_never_above_a_fresh_ray_cast():
    """Re-cast the arm at grasps between the surveyed ones: no ray finds it lower than the table says."""
    from world.arm_survey import _sim

    sim = _sim()
    try:
        for point, yaw in (((0.52, 0.12, 0.05), 0.3), ((0.66, -0.2, 0.1), -0.9), ((0.41, 0.27, 0.02), 1.3)):
            rows = underside(int(math.hypot(point[0], point[1]) * 1000), int(point[2] * 1000))
            hits = cast(sim, point, yaw)
            assert hits, "IK could not reach a pose well inside the reach"
            for u, v, h in hits:
                band = next((k for k, w in enumerate(BANDS) if abs(v) <= w + 1e-9), None)
                if band is None or not U_BINS[0] <= u <= U_BINS[-1]:
                    continue
                i = min(range(len(U_BINS)), key=lambda k: abs(U_BINS[k] - u))
                assert h >= rows[band][i] - 0.01, (point, yaw, u, v, h, rows[band][i])
    finally:
        sim.close()
    assert ARM_LINKS == (1, 2, 3, 4, 5)


KITCHEN = [("bowl", "blue", (0.5, -0.15)), ("ball", "yellow", (0.65, 0.2), "small"),
           ("ball", "orange", (0.7, 0.1), "small"), ("block", "red", (0.62, -0.05), "small"),
           ("mug", "white", (0.4, 0.1)), ("teddy", "pink", (0.63, -0.3), "large")]


def test_a_bowl_takes_two_balls_side_by_side_and_says_what_is_in_it():
    scene = _scene(KITCHEN)
    with Sim(scene) as sim:
        for ball in (2, 3):
            result = sim.place_on(ball, 1)
            assert result.ok, result.message
        assert standing_on(sim.scene(), 1) == [2, 3]
        for ball in (2, 3):
            assert math.dist(sim.pose(ball)[0][:2], sim.pose(1)[0][:2]) < 0.064 - 0.024 + 0.003


def test_a_full_bowl_refuses_with_what_is_in_it():
    scene = _scene(KITCHEN)
    with Sim(scene) as sim:
        assert sim.place_on(2, 1).ok and sim.place_on(3, 1).ok
        result = sim.place_on(5, 1)  # a mug: too big beside two balls
        assert not result.ok
        assert "in it" in result.message or "too big" in result.message


def test_a_bowl_is_not_taken_for_something_resting_on_the_ball_inside_it():
    scene = _scene(KITCHEN)
    with Sim(scene) as sim:
        assert sim.place_on(2, 1).ok
        picked = sim.pick(2)
        assert "on top of it" not in picked.message
