"""world/room.py and the hand check in world/space.py's spot search: a spot between tall
neighbours is free by the footprint margin but refused by the hand model, an open spot passes,
the searches offer only spots that pass, and can_grasp agrees with plan_grasp."""

import math

from world import room, space
from world.generate import generate
from world.grasp import Grasp, can_grasp, plan_grasp
from world.scene import Scene, SceneObject


def _bottle(i, x, y):
    return SceneObject(i, "bottle", "red", (x, y, 0.12), size="large")


def test_open_spot_fits_and_a_gap_between_tall_bottles_does_not():
    block = SceneObject(1, "block", "blue", (0.4, -0.25, 0.025))
    scene = Scene((block, _bottle(2, 0.55, -0.04), _bottle(3, 0.55, 0.2)))
    gap = (0.55, 0.08)
    assert space.is_free(scene, block, gap)  # 12 cm to each bottle centre: clear of both footprints...
    assert not room.spot_fits(scene, block, gap)  # ...but the wrist meets a bottle either way the hand turns
    assert room.spot_fits(scene, block, (0.4, -0.2))
    spots = space.spots_near(scene, block, gap, 6, fits=room.fits_for(scene, block))
    assert spots and gap not in spots and all(room.spot_fits(scene, block, xy) for xy in spots)


def test_can_grasp_agrees_with_plan_grasp_on_generated_scenes():
    for seed in range(6):
        scene = generate(("tabletop", "row", "group")[seed % 3], seed=seed, n_objects=10)
        for obj in scene.objects:
            others = [(o, o.position) for o in scene.objects if o.id != obj.id]
            planned = isinstance(plan_grasp(obj, obj.position, obj.yaw, others), Grasp)
            assert can_grasp(obj, obj.position, obj.yaw, others) == planned, (seed, obj.id)


def test_spots_with_the_hand_check_all_pass_it_and_stay_in_reach():
    scene = generate("tabletop", seed=3, n_objects=12)
    obj = scene.objects[0]
    fits = room.fits_for(scene, obj)
    for landmark in scene.objects[1:5]:
        spots = space.spots_beside(scene, obj, landmark, space.NEXT_TO, scene.user, None, 6, fits)
        for xy in spots:
            assert fits(xy) and math.hypot(*xy) <= space.REACH_RADIUS
            assert space.distance(landmark.moved((*xy, 0.0)), landmark) < space.NEXT_TO_MAX


def test_is_free_refuses_the_reach_box_corner_past_the_reach_radius():
    obj = SceneObject(1, "block", "red", (0.4, 0.0, 0.025))
    scene = Scene((obj,))
    assert space.is_free(scene, obj, (0.5, 0.3))
    assert not space.is_free(scene, obj, (0.745, 0.345))  # inside the box, 0.82 m from the base
