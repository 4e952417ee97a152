"""Arm motions that move no object on purpose: pointing at an object and folding home.

Each runs through `Handles` only and checks itself like a pick does: whatever the hand carries is
still held and nothing else was pushed. The Sim restores the world on failure.
"""

from __future__ import annotations

from world import checks
from world.arm import HOME
from world.handles import Handles, carried_lost, disturbance, hang, rise, travel_z
from world.outcome import ActionResult, Reason, fail, name
from world.scene import SceneObject


def point_refusal(obj: SceneObject, pos) -> ActionResult | None:
    """Why the hand cannot point at `obj` at `pos` (off the table, out of reach); None if it can."""
    where = checks.reach_problem(pos)
    if where is None:
        return None
    return fail("point", obj.id, where[0], f"cannot point at {name(obj)} at {pos[0]:.2f}, {pos[1]:.2f}: {where[1]}")


def do_point(h: Handles, obj: SceneObject, pos) -> ActionResult:
    """Hold the hand 10 cm above `obj` (at `pos`), passing over everything on the way."""
    below = hang(h, h.held)
    above = max(travel_z(h, below, h.held), pos[2] + obj.height / 2 + 0.1 + below)
    before = h.positions()
    rise(h.arm, above)
    h.arm.move_to((pos[0], pos[1], above))
    return motion_result(h, "point", obj, before, f"pointed at {name(obj)} at {pos[0]:.2f}, {pos[1]:.2f}")


def do_home(h: Handles) -> ActionResult:
    """Raise the hand clear of everything and fold the arm to its home pose (a carried object stays held)."""
    before = h.positions()
    rise(h.arm, travel_z(h, hang(h, h.held), h.held))
    h.arm.move_joints(HOME[:7])
    return motion_result(h, "home", None, before, "moved home")


def motion_result(h: Handles, action: str, obj: SceneObject | None, before, summary: str) -> ActionResult:
    """Check a motion that should touch nothing: the held object is still held, nothing was pushed."""
    if carried_lost(h, h.held):
        return fail(action, h.held, Reason.GRASP_SLIPPED, f"{name(h.objects[h.held])} slipped out "
                    "of my fingers on the way; it is back in my hand")
    moved = checks.displaced(before, h.positions(), exclude={h.held})
    problem = disturbance(h, action, obj, moved, before, h.held)
    if problem is not None:
        return problem
    return ActionResult(ok=True, action=action, object_id=obj.id if obj else h.held, moved=moved,
                        summary=summary)


__all__ = ["point_refusal", "do_point", "do_home", "motion_result"]
