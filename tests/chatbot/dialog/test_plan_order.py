"""chatbot/dialog/plan_order.py: "put both back" runs the put-back whose grasp another one blocks last."""

from __future__ import annotations

from chatbot.dialog.plan_order import blockers_first
from chatbot.dialog.plan_state import Move
from world.grasp import NoGrasp, plan_grasp
from world.scene import scene_from_dict

# a tin with a tall bottle set down 2 mm beside it (the hand has no room round the tin: at 9 cm, 1.5 cm
# of air, the measured hand takes it across the gap, as pybullet does), a block far off
SCENE = scene_from_dict({"version": 1, "user": "front", "objects": [
    {"id": 1, "kind": "can", "color": "red", "size": "medium", "position": [0.5, 0.0, 0.055]},
    {"id": 2, "kind": "bottle", "color": "green", "size": "medium", "position": [0.5, 0.066, 0.1]},
    {"id": 3, "kind": "block", "color": "blue", "size": "medium", "position": [0.4, -0.2, 0.025]}]})


def test_the_boxed_in_object_goes_back_after_the_one_that_boxes_it():
    can = SCENE.by_id(1)
    assert isinstance(plan_grasp(can, can.position, can.yaw, [(o, o.position) for o in SCENE.objects if o.id != 1]),
                      NoGrasp)
    moves = [Move(1, ("back",)), Move(3, ("back",)), Move(2, ("back",))]
    assert [m.obj for m in blockers_first(SCENE, moves)] == [3, 2, 1]


def test_other_plans_keep_the_order_they_were_said_in():
    moves = [Move(1, ("on", 3)), Move(2, ("back",))]
    assert blockers_first(SCENE, moves) == moves
    free = [Move(3, ("back",)), Move(2, ("back",))]
    assert blockers_first(SCENE, free) == free
