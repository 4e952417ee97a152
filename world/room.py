"""Whether the hand can use a free spot: pure geometry over a Scene, no physics.

A spot that world/space.py calls free (clear of every footprint by a margin) may still be
useless in a crowded scene: the fingers or the wrist (world/grasp.py's `HandModel`, turned
with the hand's yaw) would meet a tall neighbour, so the sim refuses to let go there, or the
object could not be picked up again afterwards, or it would leave a neighbour that can be
picked now with no room for the hand. `spot_fits` asks the grasp planner all three before a
spot is offered (the first only when the grasp the object will be carried by is known:
`release_fits` turns that grasp as world/placing.py does); the sim still checks and verifies
the place itself.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection

from world.arm import wrap_yaw
from world.config import SimConfig
from world.grasp import MAX_OPENING, OPEN_MARGIN, Grasp, can_grasp, is_clear
from world.placing import release_turns
from world.scene import Scene, SceneObject

_DROP_GAP = SimConfig().drop_gap
# metres of air beyond what the grasp planner asks for, for a grasp that only comes after a place: a
# placed object lands a few millimetres off its spot (the sim allows up to 1.5 cm).
LANDING_MARGIN = 0.006
ROUND_KINDS = ("can", "ball", "bottle")  # world/grasp.py tries these every pi/8 from whatever yaw they have
ROUND_TURNS = (0.0, math.pi / 16)
NEIGHBOUR_REACH = 0.15  # metres of air beyond both footprints within which a new object may crowd a neighbour's grasp


def _on_table(obj: SceneObject, xy: tuple[float, float]) -> tuple[float, float, float]:
    return (float(xy[0]), float(xy[1]), obj.height / 2)


def _graspable(obj: SceneObject, position, others: list[tuple[SceneObject, tuple]], margin: float = 0.0) -> bool:
    """Whether `obj` at `position` can be grasped; with a `margin` (a grasp after a place) a round
    object must also be graspable turned half a candidate step, since it lands at any yaw."""
    turns = ROUND_TURNS if margin and obj.kind in ROUND_KINDS else (0.0,)
    return all(can_grasp(obj, position, obj.yaw + t, others, margin=margin) for t in turns)


def release_fits(obj: SceneObject, xy: tuple[float, float], grasp: Grasp, grasped_at,
                 others: list[tuple[SceneObject, tuple]]) -> bool:
    """Whether the hand, holding `obj` by `grasp` (planned with `obj` at `grasped_at`), has room to let
    go of it on the table over `xy`, turned a quarter either way if need be (world/placing.py). The
    wrist may carry it half a turn round (its housing then on the other side), so a turn counts
    only when both wrist turns have room."""
    off = (grasp.point[0] - grasped_at[0], grasp.point[1] - grasped_at[1])
    hang = grasp.z - (grasped_at[2] - obj.height / 2)
    release_z = _DROP_GAP + hang
    opening = min(MAX_OPENING, grasp.width + 2 * OPEN_MARGIN)
    yaw0 = wrap_yaw(grasp.yaw)
    for turn in release_turns(obj):
        c, s = math.cos(turn), math.sin(turn)
        hand = (xy[0] + c * off[0] - s * off[1], xy[1] + s * off[0] + c * off[1])
        if all(is_clear(hand, release_z, yaw0 + turn + half, opening, others) for half in (0.0, math.pi)):
            return True
    return False


def spot_fits(scene: Scene, obj: SceneObject, xy: tuple[float, float], carried: int | None = None,
              grasp: Grasp | None = None, spare: Collection[int] = ()) -> bool:
    """Whether the hand could set `obj` down on the table at `xy` and pick it up again there, without
    taking the room the hand needs from a neighbour that can be picked now; with `grasp` (how it
    will be held, planned where it stands in `scene`), also whether it has room to let go there.

    `carried` (besides `obj`) is left out of the neighbours: it is in the hand, not on the table.
    `spare`: neighbours whose room for the hand the spot may take (see `fits_for`).
    """
    return fits_for(scene, obj, carried, grasp, spare=spare)(xy)


def fits_for(scene: Scene, obj: SceneObject, carried: int | None = None, grasp: Grasp | None = None,
             neighbours: bool = True, spare: Collection[int] = ()) -> Callable[[tuple[float, float]], bool]:
    """`spot_fits` for one object on one scene, as the spot searches of world/space.py take it (what
    does not depend on the spot, which neighbours can be picked now, is worked out once).
    `neighbours=False` leaves out the neighbours' grasps (the object's own release and grasp only);
    `spare` leaves out only those neighbours' grasps (a row's own members, which the person asked
    to stand close together: boxing one another in is what a tight row of tall objects does)."""
    away = {obj.id, carried}
    others = [(o, o.position) for o in scene.objects if o.id not in away]
    rests = {other.id: [(o, p) for o, p in others if o.id != other.id] for other, _ in others}
    pickable_now: dict[int, bool] = {}

    def fits(xy: tuple[float, float]) -> bool:
        here = _on_table(obj, xy)
        if grasp is not None and not release_fits(obj, xy, grasp, obj.position, others):
            return False
        if not _graspable(obj, here, others, LANDING_MARGIN):
            return False
        for other, pos in others if neighbours else ():
            if other.id in spare or math.dist(pos[:2], xy) > obj.radius + other.radius + NEIGHBOUR_REACH:
                continue
            rest = rests[other.id]
            if other.id not in pickable_now:
                pickable_now[other.id] = _graspable(other, pos, rest)
            if pickable_now[other.id] and not _graspable(other, pos, rest + [(obj, here)], LANDING_MARGIN):
                return False
        return True

    return fits


def fits_tiers(scene: Scene, obj: SceneObject) -> tuple[Callable[[tuple[float, float]], bool], ...]:
    """The hand checks a spot search tries in turn: spots that leave every neighbour pickable first,
    then (a crowded table) spots where only the object itself has the hand's room."""
    return fits_for(scene, obj), fits_for(scene, obj, neighbours=False)


__all__ = ["LANDING_MARGIN", "NEIGHBOUR_REACH", "release_fits", "spot_fits", "fits_for", "fits_tiers"]
