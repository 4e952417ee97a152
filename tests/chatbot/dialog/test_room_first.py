"""A set put next to one landmark ("put both mugs next to the teddy", "every orange mug beside it"):
each spot leaves the objects still to come a spot of their own (chatbot/dialog/placement.py's
`beside_leaving_room`), and where the said order cannot fit them all, the larger footprint goes
first (chatbot/dialog/plan_order.py's `room_first`)."""

from __future__ import annotations

import pytest

from chatbot.dialog import placement
from chatbot.dialog.plan_order import _all_fit, room_first
from chatbot.dialog.plan_state import Move
from world.scene import scene_from_dict

# a small teddy at the near edge of the reach, hemmed in by a big teddy, a block and a bottle: one
# side has room for a large mug, the gaps elsewhere only for a medium one
OBJECTS = [(1, "teddy", "yellow", "small", (0.33, -0.16)), (2, "ball", "orange", "small", (0.58, 0.31)),
           (4, "mug", "orange", "medium", (0.65, -0.21)), (5, "teddy", "orange", "large", (0.49, -0.17)),
           (6, "bottle", "orange", "medium", (0.49, 0.02)), (7, "can", "orange", "large", (0.61, -0.07)),
           (8, "block", "orange", "small", (0.35, -0.32)), (9, "mug", "orange", "large", (0.54, 0.17)),
           (10, "block", "yellow", "small", (0.37, 0.18))]


def _scene(user: str, mirror: bool):
    objs = [{"id": i, "kind": k, "color": c, "size": s, "position": [x, -y if mirror else y, 0.0]}
            for i, k, c, s, (x, y) in OBJECTS]
    return scene_from_dict({"version": 1, "user": user, "objects": objs})


CASES = [(user, mirror) for user in ("front", "left", "right", "behind") for mirror in (False, True)]


@pytest.mark.parametrize("user, mirror", CASES)
def test_the_larger_goes_first_where_the_said_order_leaves_it_no_spot(user, mirror):
    scene = _scene(user, mirror)
    said = [Move(4, ("by", "next to", 1)), Move(9, ("by", "next to", 1))]  # the medium mug named first
    assert not _all_fit(scene, [4, 9], "next to", 1, None)
    got = room_first(scene, said, None)
    assert [m.obj for m in got] == [9, 4] and all(m.how == said[0].how for m in got)
    assert _all_fit(scene, [9, 4], "next to", 1, None)


@pytest.mark.parametrize("user, mirror", CASES[:4])
def test_a_spot_is_kept_for_the_one_still_to_come(user, mirror):
    scene = _scene(user, mirror)
    mug, teddy = scene.by_id(9), scene.by_id(1)
    plain = placement.beside(scene, mug, teddy, "next to", scene.user, None)
    ahead = placement.beside_leaving_room(scene, mug, teddy, "next to", scene.user, None, [scene.by_id(4)])
    assert sorted(plain) == sorted(ahead)  # the same spots, perhaps another first
    first = ahead[0]
    table = scene.with_objects(tuple(o.moved((*first, o.position[2])) if o.id == 9 else o
                                     for o in scene.objects if o.id != 4))
    assert placement.beside(table, scene.by_id(4), teddy, "next to", scene.user, None)


def test_sets_that_fit_as_said_and_other_plans_keep_their_order():
    scene = _scene("front", False)
    roomy = [Move(2, ("by", "next to", 6)), Move(10, ("by", "next to", 6))]  # room round the bottle for both
    assert room_first(scene, roomy, None) == roomy
    mixed = [Move(4, ("by", "next to", 1)), Move(9, ("on", 7))]
    assert room_first(scene, mixed, None) == mixed
    single = [Move(4, ("by", "next to", 1))]
    assert room_first(scene, single, None) == single
