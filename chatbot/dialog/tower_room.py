"""Keeping a tower's later members pickable while it grows: pure geometry over the scene.

A tower built on a block in a tight row grows tall beside the members still waiting in the row,
and the hand, which needs room for its wrist at a tall neighbour's height, may no longer fit beside
one of them by its turn ("put 1, 3 and 5 on 6" with 5 standing between 4 and 6). `boxed_in` finds
those members before anything moves; each then goes aside first, to a spot near where it stood
where the grown tower leaves the hand room (`clear_spots`), and joins the tower from there.
"""

from __future__ import annotations

import math
from dataclasses import replace

from world import room, space
from world.grasp import HAND, Grasp, can_grasp, plan_grasp
from world.scene import Scene, SceneObject

CLEAR_SEARCH = 80  # free spots round the member's own spot looked at (the nearest that stay clear are kept)
CLEAR_RADIUS = 0.25  # metres round it
# metres: a member set aside lands this far off its spot (world/placing.py allows up to 1.5 cm, most land
# within 5 mm); beside a tall tower the room for the hand can end within a few millimetres, so a spot
# counts only when the hand still has room wherever round it the member lands
LANDING_JITTER = 0.008
# The hand these look-aheads judge by: centred grasps only. A pad slid along the face (HandModel.offset_grips)
# is the pick's last resort beside a tall neighbour, with millimetres to spare; a member left with only
# that by its turn is boxed in, as clear_spots (can_grasp, centred) already judges where it goes aside.
CENTRED_HAND = replace(HAND, offset_grips=False)


def _grasp(scene: Scene, obj: SceneObject) -> Grasp | None:
    """The centred grasp a pick of `obj` where it stands in `scene` would use, or None when it has none."""
    got = plan_grasp(obj, obj.position, obj.yaw, [(o, o.position) for o in scene.objects if o.id != obj.id],
                     CENTRED_HAND)
    return got if isinstance(got, Grasp) else None


def _stacked(scene: Scene, base: int, members: list[int]) -> Scene:
    """`scene` with `members` stacked on `base` in order, each centred over it."""
    b = scene.by_id(base)
    x, y = b.position[0], b.position[1]
    top = b.position[2] + b.height / 2
    moved = {}
    for k in members:
        o = scene.by_id(k)
        moved[k] = o.moved((x, y, top + o.height / 2))
        top += o.height
    return scene.with_objects(tuple(moved.get(o.id, o) for o in scene.objects))


def _steady(scene: Scene, obj_id: int) -> bool:
    """Whether `obj_id` can be picked where it stands and wherever within LANDING_JITTER of it it lands."""
    obj = scene.by_id(obj_id)
    others = [(o, o.position) for o in scene.objects if o.id != obj_id]
    x, y, z = obj.position
    shifts = [(0.0, 0.0)] + [(LANDING_JITTER * math.cos(k * math.pi / 4), LANDING_JITTER * math.sin(k * math.pi / 4))
                             for k in range(8)]
    return all(can_grasp(obj, (x + dx, y + dy, z), obj.yaw, others) for dx, dy in shifts)


def boxed_in(scene: Scene, base: int, order: list[int]) -> list[int]:
    """The members of `order` (stacked in turn on `base`) that can be picked where they stand now but
    not once the members before them stand on the tower."""
    out = []
    for j, k in enumerate(order):
        if j == 0 or _grasp(scene, scene.by_id(k)) is None:
            continue
        grown = _stacked(scene, base, order[:j])
        if _grasp(grown, grown.by_id(k)) is None:
            out.append(k)
    return out


def clear_spots(scene: Scene, obj_id: int, base: int, before: list[int], max_tries: int) -> list[tuple[float, float]]:
    """Spots near `obj_id` where it has the hand's room now and still has it once `before` stand on
    `base` (nearest first), wherever round the spot it lands (`LANDING_JITTER`)."""
    obj = scene.by_id(obj_id)
    ring = space.spots_near(scene, obj, tuple(obj.position[:2]), CLEAR_SEARCH, max_radius=CLEAR_RADIUS,
                            fits=room.fits_tiers(scene, obj), tight=True)
    grown = _stacked(scene, base, [k for k in before if k != obj_id])
    out = []
    for xy in ring:
        there = grown.with_objects(tuple(o.moved((xy[0], xy[1], o.height / 2)) if o.id == obj_id else o
                                         for o in grown.objects))
        if _steady(there, obj_id):
            out.append(xy)
            if len(out) >= max_tries:
                break
    return out


__all__ = ["boxed_in", "clear_spots"]
