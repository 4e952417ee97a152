"""The operations alone: pick, place, point and home primitives run on a Sim's `Handles` (or on
hand-made handles with no physics at all) without the Sim's save, restore or bookkeeping."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from world import motions, picking, placing
from world.config import SimConfig
from world.handles import Handles, disturbance, find, travel_z
from world.outcome import Reason
from world.placing import Put
from world.scene import Scene, SceneObject
from world.sim import Sim


def on_table(oid: int, kind: str, x: float, y: float, color: str = "red") -> SceneObject:
    obj = SceneObject(id=oid, kind=kind, color=color, size="medium", position=(x, y, 0.0))
    return obj.moved((x, y, obj.height / 2))


@pytest.fixture
def sim():
    world = Sim(Scene((on_table(1, "block", 0.5, 0.1), on_table(2, "block", 0.5, -0.1, color="blue"))))
    yield world
    world.close()


def fake_handles(objects: list[SceneObject], poses: dict | None = None, held: int | None = None) -> Handles:
    """Handles over fixed poses: no pybullet, no arm (the refusals never move it)."""
    poses = poses or {o.id: (o.position, 0.0, 0.0) for o in objects}
    by_id = {o.id: o for o in objects}

    def unused(*_):
        raise AssertionError("a refusal must not move anything")

    return Handles(config=SimConfig(), arm=None, objects=by_id, held=held, pose=poses.__getitem__,
                   positions=lambda: {i: p[0] for i, p in poses.items()},
                   scene_now=lambda: [(by_id[i], p[0]) for i, p in poses.items()],
                   bottom_centre=unused, touching=unused, gripping=unused, attach=unused, detach=unused,
                   settle=unused)


def test_pick_primitive_on_real_handles_lifts_but_leaves_held_to_the_sim(sim):
    h = sim.handles()
    obj = h.objects[1]
    result = picking.do_pick(h, obj, sim.pose(1)[0])
    assert result.ok and result.action == "pick" and result.object_id == 1, result.message
    assert sim.pose(1)[0][2] > obj.height / 2 + 0.05  # in the air, in the hand
    assert sim.held is None  # the primitive reports; only the Sim records what the hand holds


def test_place_primitive_after_a_pick_sets_the_object_down(sim):
    h = sim.handles()
    assert picking.do_pick(h, h.objects[1], sim.pose(1)[0]).ok
    h = replace(h, held=1)  # what the Sim would record after that pick
    plan = placing.plan_place(h, h.objects[1], (0.4, 0.15))
    assert isinstance(plan, Put) and plan.support is None and plan.summary == "placed 1 (red block) at 0.40, 0.15"
    result = placing.put(h, h.objects[1], plan)
    assert result.ok, result.message
    assert math.dist(sim.pose(1)[0][:2], (0.4, 0.15)) < SimConfig().place_tolerance


def test_plan_place_on_checks_without_moving(sim):
    steps, digest = sim.n_steps, sim.state_digest()
    h = sim.handles()
    plan = placing.plan_place_on(h, h.objects[1], h.objects[2])
    assert isinstance(plan, Put) and plan.action == "place_on" and plan.support == 2
    assert plan.surface == pytest.approx(sim.pose(2)[0][2] + h.objects[2].height / 2)
    onto_itself = placing.plan_place_on(h, h.objects[1], h.objects[1])
    assert onto_itself.reason == Reason.BAD_TARGET
    assert sim.n_steps == steps and sim.state_digest() == digest


def test_pick_refusals_on_handles_without_physics():
    a, b = on_table(1, "block", 0.5, 0.1), on_table(2, "block", 0.5, -0.1, color="blue")
    h = fake_handles([a, b], held=2)
    r = picking.refusal(h, a)
    assert r.reason == Reason.HAND_FULL and "2 (blue block)" in r.message and r.object_id == 1
    far = on_table(3, "can", 0.9, 0.0)
    assert picking.refusal(fake_handles([a, far]), far).reason == Reason.OUT_OF_REACH
    tilted = fake_handles([a], poses={1: (a.position, 0.0, 0.6)})
    r = picking.refusal(tilted, a)
    assert r.reason == Reason.NOT_GRASPABLE and "tilted by 34 degrees" in r.message
    assert picking.refusal(fake_handles([a, b]), a) is None


def test_place_refusals_on_handles_without_physics():
    a, b = on_table(1, "block", 0.5, 0.1), on_table(2, "block", 0.5, -0.1, color="blue")
    h = fake_handles([a, b], held=1)
    assert placing.plan_place(h, a, (0.5, -0.1)).reason == Reason.TARGET_OCCUPIED
    assert placing.plan_place(h, a, ("a", None)).reason == Reason.BAD_TARGET
    r = placing.plan_place(fake_handles([a, b], held=2), a, (0.4, 0.0))
    assert r.reason == Reason.NOT_HELD and r.action == "place"


def test_find_names_the_ids_there_are():
    h = fake_handles([on_table(4, "can", 0.5, 0.0), on_table(2, "block", 0.4, 0.1)])
    assert find(h.objects, "pick", 4).id == 4
    missing = find(h.objects, "point", 9)
    assert missing.reason == Reason.NO_SUCH_OBJECT and missing.action == "point" and "the ids are 2, 4" in missing.message
    assert find(h.objects, "pick", True).reason == Reason.NO_SUCH_OBJECT  # a bool is not an id


def test_disturbance_blames_the_biggest_push():
    a, b, c = on_table(1, "block", 0.5, 0.1), on_table(2, "block", 0.5, -0.1), on_table(3, "can", 0.4, 0.0)
    h = fake_handles([a, b, c])
    before = h.positions()
    r = disturbance(h, "place", a, {2: 0.005, 3: 0.03}, before, None)
    assert r.reason == Reason.TOO_CLOSE and "pushed 3 (red can) 3.0 cm" in r.message and r.object_id == 1
    assert disturbance(h, "place", a, {2: 0.005}, before, None) is None  # under disturb_tolerance
    r = disturbance(h, "home", None, {3: 0.03}, before, 2)
    assert r.object_id == 2 and r.message.startswith("moving my arm")


def test_travel_height_ignores_what_the_hand_carries():
    low, tall = on_table(1, "block", 0.5, 0.1), on_table(2, "bottle", 0.5, -0.1)
    h = fake_handles([low, tall])
    assert travel_z(h, 0.01, 2) < travel_z(h, 0.01, None)


def test_point_and_home_primitives_on_real_handles(sim):
    h = sim.handles()
    pos = sim.pose(2)[0]
    assert motions.point_refusal(h.objects[2], pos) is None
    assert motions.do_point(h, h.objects[2], pos).ok
    assert math.dist(sim.arm.ee_position()[:2], pos[:2]) < 0.01
    assert motions.do_home(h).summary == "moved home"
    assert motions.point_refusal(h.objects[2], (0.9, 0.0, 0.02)).reason == Reason.OUT_OF_REACH


def test_sim_applies_the_result_and_keeps_undo(sim):
    assert sim.pick(1).ok and sim.held == 1
    assert sim.place(1, (0.4, 0.15)).ok and sim.held is None
    assert sim.undo().ok and sim.held == 1
