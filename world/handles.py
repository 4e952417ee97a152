"""`Handles`: the narrow view of the world an operation (pick, place, point, home) works through,
and the small motions and checks built from it.

The model is ravens' `PickPlace(movej, movep, ee, pose0, pose1)`: a primitive gets the arm and a
few callables, never the Sim. The Sim builds a `Handles` for each call (`Sim.handles()`), runs
the operation inside its save/restore, and applies the result (what the hand holds, the undo
history). Operations never change `held`; where it matters mid-operation (after the grasp of a
place that picks first) they pass what they carry explicitly as `carried`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from world import checks
from world.arm import Arm
from world.config import SimConfig
from world.grasp import FINGER_REACH
from world.outcome import ActionResult, Reason, fail, name
from world.scene import SceneObject

Position = tuple[float, float, float]
Pose = tuple[Position, float, float]  # (position, yaw, tilt)


@dataclass(frozen=True)
class Handles:
    """What an operation may use of the world.

    Attributes:
        config: the physics and motion settings.
        arm: the Panda (moves step the physics, so what the hand touches is pushed for real).
        objects: the scene's objects by id (their attributes; poses come from `pose`).
        held: the id the hand holds as the operation starts, or None.
        pose: object id -> (position, yaw, tilt) now.
        positions: every object's position now, by id.
        scene_now: every (object, position) now.
        bottom_centre: object id -> the centre of its base now (follows its tilt).
        touching: object id -> whether the hand touches it.
        gripping: object id -> whether both fingers hold it (constraint setting: always).
        attach: object id -> weld it to the hand (constraint setting; a no-op otherwise).
        detach: undo `attach`.
        settle: step until the given ids are still (or the settle budget ran out).
    """

    config: SimConfig
    arm: Arm
    objects: Mapping[int, SceneObject]
    held: int | None
    pose: Callable[[int], Pose]
    positions: Callable[[], dict[int, Position]]
    scene_now: Callable[[], list[tuple[SceneObject, Position]]]
    bottom_centre: Callable[[int], Position]
    touching: Callable[[int], bool]
    gripping: Callable[[int], bool]
    attach: Callable[[int], None]
    detach: Callable[[], None]
    settle: Callable[[Iterable[int]], None]


def find(objects: Mapping[int, SceneObject], action: str, object_id) -> SceneObject | ActionResult:
    """The object with id `object_id`, or the NO_SUCH_OBJECT failure of `action` naming the ids there are."""
    obj = objects.get(object_id) if isinstance(object_id, int) and not isinstance(object_id, bool) else None
    if obj is not None:
        return obj
    ids = ", ".join(map(str, sorted(objects))) or "none"
    return fail(action, object_id, Reason.NO_SUCH_OBJECT, f"there is no object {object_id!r} on the table; "
                f"the ids are {ids}")


def neighbours(h: Handles, object_id: int, carried: int | None) -> list[tuple[SceneObject, Position]]:
    """Every (object, position) but `object_id` and what the hand carries."""
    return [(o, p) for o, p in h.scene_now() if o.id not in (object_id, carried)]


def hang(h: Handles, carried: int | None) -> float:
    """How far below the grasp point the carried object (or, empty, the fingertips) reaches."""
    if carried is None:
        return FINGER_REACH
    obj = h.objects[carried]
    return max(FINGER_REACH, h.arm.ee_position()[2] - (h.pose(obj.id)[0][2] - obj.height / 2))


def travel_z(h: Handles, hang: float, carried: int | None) -> float:
    """Hand height at which whatever hangs `hang` below it passes over every object on the table."""
    tops = [p[2] + o.height / 2 for o, p in h.scene_now() if o.id != carried]
    return min(0.6, max(tops + [0.0]) + h.config.travel_clearance + hang)


def rise(arm: Arm, z: float) -> None:
    """Straight up to height z (never down): leave the current spot without sweeping across it."""
    x, y, z0 = arm.ee_position()
    if z > z0 + 0.005:
        arm.move_to((x, y, z))


def carried_lost(h: Handles, carried: int | None) -> bool:
    """Whether the carried object has left the hand (fallen or slid out); False when nothing is carried."""
    if carried is None:
        return False
    pos = h.pose(carried)[0]
    return math.dist(pos, h.arm.ee_position()) > 0.6 * h.objects[carried].height + 0.03 or not h.gripping(carried)


def disturbance(h: Handles, action: str, obj: SceneObject | None, moved: dict[int, float], before: dict | None,
                carried: int | None) -> ActionResult | None:
    """A failure when another object was knocked off the table or pushed too far, else None.

    Objects already off the table in `before` (fallen earlier) are not blamed on this action;
    the failure is about `obj`, or, for a motion of the arm alone, about what it carries.
    """
    about = obj.id if obj else carried
    mover = f"moving {name(obj)}" if obj else "moving my arm"
    for oid in moved:
        was_on = before is None or checks.reach_problem(before[oid], table_only=True) is None
        if was_on and checks.reach_problem(h.pose(oid)[0], table_only=True) is not None:
            return fail(action, about, Reason.OFF_TABLE, f"{mover} knocked {name(h.objects[oid])} off the "
                        "table; I put everything back", moved=moved)
    far = {oid: d for oid, d in moved.items() if d > h.config.disturb_tolerance
           and (before is None or checks.reach_problem(before[oid], table_only=True) is None)}
    if far:
        oid = max(far, key=far.get)
        return fail(action, about, Reason.TOO_CLOSE, f"{mover} pushed {name(h.objects[oid])} "
                    f"{far[oid] * 100:.1f} cm; I put everything back", moved=moved)
    return None


__all__ = ["Handles", "Pose", "Position", "find", "neighbours", "hang", "travel_z", "rise", "carried_lost",
           "disturbance"]
