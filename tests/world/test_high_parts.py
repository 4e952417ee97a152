"""world/grasp.py's wrist and forearm against what a neighbour has at their height: a bottle's neck
and a teddy's head are narrower than their footprints, so a mug 11 cm from a tall bottle can be
taken (the old footprint-circle model refused it), and the real pybullet pick then lifts it
without pushing the bottle; the generators keep the old model so seeded scenes stay the same."""

from __future__ import annotations

import math

from world.grasp import HAND, SCENE_HAND, Grasp, NoGrasp, footprint_radius, plan_grasp, reach_above
from world.scene import Scene, SceneObject
from world.sim import Sim


def _on_table(oid, kind, x, y, size="medium", color="red", yaw=0.0):
    obj = SceneObject(id=oid, kind=kind, color=color, size=size, position=(x, y, 0.0), yaw=yaw)
    return obj.moved((x, y, obj.height / 2))


def test_high_parts_are_narrower_than_the_footprint_and_never_wider():
    for kind in ("teddy", "duck", "mug", "bottle", "lego", "block", "can"):
        obj = _on_table(1, kind, 0.5, 0.0, size="large")
        foot = footprint_radius(obj)
        low = reach_above(obj, obj.position[2], 0.0)
        high = reach_above(obj, obj.position[2], obj.height * 0.9)
        assert 0.0 < high <= low <= foot + 1e-9, kind
    bottle = _on_table(1, "bottle", 0.5, 0.0, size="large")
    assert reach_above(bottle, bottle.position[2], bottle.height * 0.8) < 0.5 * footprint_radius(bottle)  # the neck
    teddy = _on_table(1, "teddy", 0.5, 0.0, size="large")
    assert reach_above(teddy, teddy.position[2], teddy.height * 0.9) < 0.6 * footprint_radius(teddy)  # the head
    assert reach_above(bottle, bottle.position[2], bottle.height + 0.01) == 0.0  # nothing up there


def _mug_by_a_bottle():
    mug = _on_table(1, "mug", 0.62, -0.10, color="blue")
    bottle = _on_table(2, "bottle", 0.70, -0.02, color="green")
    return Scene((mug, bottle))


def test_a_mug_beside_a_tall_bottle_has_a_grasp_only_when_the_wrist_sees_the_neck():
    scene = _mug_by_a_bottle()
    mug, bottle = scene.by_id(1), scene.by_id(2)
    assert math.dist(mug.position[:2], bottle.position[:2]) < 0.12
    assert isinstance(plan_grasp(mug, mug.position, mug.yaw, [(bottle, bottle.position)], SCENE_HAND), NoGrasp)
    assert isinstance(plan_grasp(mug, mug.position, mug.yaw, [(bottle, bottle.position)], HAND), Grasp)


def test_the_real_pick_beside_the_bottle_lifts_the_mug_and_leaves_the_bottle():
    scene = _mug_by_a_bottle()
    with Sim(scene) as sim:
        before = sim.pose(2)[0]
        result = sim.pick(1)
        assert result.ok, result.message
        assert sim.pose(1)[0][2] > scene.by_id(1).position[2] + 0.03  # off the table, in the hand
        assert math.dist(sim.pose(2)[0], before) < 0.005  # the bottle was not pushed
        placed = sim.place(1, (0.45, -0.2))
        assert placed.ok, placed.message


def test_the_forearm_still_keeps_clear_of_a_bottles_whole_footprint():
    # A lego 14 cm from a tall bottle, the bottle beside the forearm's way toward the base: its neck
    # alone would leave room, but the real arm brushed the bottle coming down there.
    lego = _on_table(1, "lego", 0.458, -0.302, yaw=1.23)
    bottle = _on_table(2, "bottle", 0.454, -0.166, color="green")
    got = plan_grasp(lego, lego.position, lego.yaw, [(bottle, bottle.position)])
    assert isinstance(got, NoGrasp) and got.by == (2,)
