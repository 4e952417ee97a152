"""The forearm's underside rises toward the elbow (world/grasp.py `HandModel.measured_arm`): a tall
object standing well back toward the base no longer blocks a pick the sim can do, one close behind
still does. Scenes written for these tests; each pick runs on the real sim."""

from __future__ import annotations

import math

import pytest

from world import grasp
from world.scene import Scene, SceneObject
from world.sim import Sim


def _pair(kind, size, at, back, tall="bottle"):
    """`kind` at `at` (robot frame) with a `tall` object `back` metres from it toward the robot's base."""
    r = math.hypot(*at)
    behind = (at[0] - at[0] / r * back, at[1] - at[1] / r * back)
    z = {"mug": 0.045, "teddy": 0.06, "ball": 0.024, "block": 0.025, "can": 0.055}[kind]
    return Scene((SceneObject(1, kind, "red", (*at, z), size=size),
                  SceneObject(2, tall, "blue", (*behind, 0.1 if tall == "bottle" else 0.055))), user="front")


def _graspable(scene, obj_id, hand):
    obj = scene.by_id(obj_id)
    others = [(o, o.position) for o in scene.objects if o.id != obj_id]
    return isinstance(grasp.plan_grasp(obj, obj.position, obj.yaw, others, hand), grasp.Grasp)


FAR_BEHIND = [
    ("mug", "medium", (0.62, -0.05), 0.24),
    ("mug", "medium", (0.66, 0.12), 0.22),
    ("mug", "medium", (0.7, 0.0), 0.26),
    ("mug", "large", (0.55, -0.25), 0.24),
    ("ball", "small", (0.64, 0.2), 0.24),
    ("ball", "small", (0.7, -0.15), 0.24),
    ("block", "medium", (0.7, 0.0), 0.24),
    ("block", "medium", (0.55, -0.25), 0.24),
]


@pytest.mark.parametrize("kind,size,at,back", FAR_BEHIND)
def test_a_bottle_far_back_toward_the_base_leaves_room_for_the_forearm(kind, size, at, back):
    scene = _pair(kind, size, at, back)
    assert _graspable(scene, 1, grasp.HAND)
    flat = grasp.PREVIOUS_HAND  # the forearm taken as a flat box all the way back, as before
    assert not _graspable(scene, 1, flat)


@pytest.mark.parametrize("kind,size,at,back", FAR_BEHIND[::3])
def test_the_sim_picks_it_without_touching_the_bottle(kind, size, at, back):
    scene = _pair(kind, size, at, back)
    sim = Sim(scene)
    try:
        assert sim.pick(1).ok
        bottle = sim.scene().by_id(2)
        assert math.dist(bottle.position, scene.by_id(2).position) < 0.005
    finally:
        sim.close()


def test_a_bottle_close_behind_still_blocks_the_forearm():
    assert not _graspable(_pair("ball", "small", (0.65, 0.0), 0.13), 1, grasp.HAND)
