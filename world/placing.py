"""Setting a held object down: on the table at (x, y), on top of another object, or into a bowl.

Each place checks the spot first (on the table, in reach, free, room for the fingers to let
go), then carries the object over everything, lowers it until it hangs `drop_gap` above its
support, opens the fingers, backs off and lets physics settle it. It then verifies the landing
(within `place_tolerance` of the target, upright, resting on the support, nobody else pushed)
and, on failure, restores the world saved before the call.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from world import checks, picking
from world.arm import WRIST_MARGIN, wrap_yaw
from world.bodies import BOWL_WALL
from world.grasp import (
    FINGER_DEPTH,
    FINGER_REACH,
    MAX_OPENING,
    OPEN_MARGIN,
    PALM_ABOVE,
    NoGrasp,
    clearance,
    footprint_radius,
    plan_grasp,
)
from world.outcome import (
    BAD_TARGET,
    GRASP_SLIPPED,
    NOT_HELD,
    NOT_STACKABLE,
    OFF_TABLE,
    TARGET_OCCUPIED,
    TOO_CLOSE,
    ActionResult,
)
from world.scene import MIN_GAP, SceneObject

if TYPE_CHECKING:
    from world.sim import Sim

STACK_ONTO = ("block", "lego", "can", "mug", "bowl")  # flat (or, for the bowl, hollow) tops
BOWL_BASE = 0.006  # the bowl's floor thickness (world/bodies.py)


_name = picking.name


def _parse_xy(position) -> tuple[float, float] | None:
    try:
        values = [float(v) for v in position]
    except (TypeError, ValueError):
        return None
    if len(values) not in (2, 3) or not all(math.isfinite(v) for v in values):
        return None
    return values[0], values[1]


def _hand_problem(sim: Sim, action: str, obj: SceneObject) -> ActionResult | None:
    """None when the hand holds `obj`, or is empty and `obj` can be picked; else the refusal."""
    if sim.held == obj.id:
        return None
    if sim.held is not None:
        return sim._fail(action, obj.id, NOT_HELD, f"I am holding {_name(sim._objects[sim.held])}, "
                         f"not {_name(obj)}; place it first")
    refusal = picking.refusal(sim, obj)
    return None if refusal is None else ActionResult(**{**refusal.__dict__, "action": action})


def place(sim: Sim, object_id: int, position) -> ActionResult:
    """See Sim.place."""
    obj = sim._lookup("place", object_id)
    if isinstance(obj, ActionResult):
        return obj
    xy = _parse_xy(position)
    if xy is None:
        return sim._fail("place", obj.id, BAD_TARGET, f"a place position must be (x, y) or (x, y, z) in metres, "
                         f"got {position!r}")
    where = checks.reach_problem((*xy, 0.0))
    if where is not None:
        return sim._fail("place", obj.id, where[0], f"cannot place {_name(obj)} at {xy[0]:.2f}, {xy[1]:.2f}: "
                         f"{where[1]}")
    problem = (_hand_problem(sim, "place", obj) or _spot_problem(sim, obj, xy)
               or _room_problem(sim, "place", obj, xy, 0.0, None))
    if problem is not None:
        return problem
    summary = f"placed {_name(obj)} at {xy[0]:.2f}, {xy[1]:.2f}"
    return sim._run("place", obj, f"place of {_name(obj)}", _do_put, sim, xy, 0.0, None, summary)


def _spot_problem(sim: Sim, obj: SceneObject, xy) -> ActionResult | None:
    for other, pos in sim._scene_now():
        if other.id == obj.id:
            continue
        d = math.dist(xy, pos[:2])
        if d < footprint_radius(other):
            return sim._fail("place", obj.id, TARGET_OCCUPIED, f"cannot place {_name(obj)} at {xy[0]:.2f}, "
                             f"{xy[1]:.2f}: {_name(other)} is there")
        if d < obj.radius + other.radius + MIN_GAP:
            return sim._fail("place", obj.id, TOO_CLOSE, f"cannot place {_name(obj)} at {xy[0]:.2f}, {xy[1]:.2f}: "
                             f"too close to {_name(other)} ({d * 100:.1f} cm between centres)")
    return None


def place_on(sim: Sim, object_id: int, other_id: int) -> ActionResult:
    """See Sim.place_on."""
    obj = sim._lookup("place_on", object_id)
    if isinstance(obj, ActionResult):
        return obj
    other = sim._lookup("place_on", other_id)
    if isinstance(other, ActionResult):
        return other
    if other.id == obj.id:
        return sim._fail("place_on", obj.id, BAD_TARGET, f"cannot place {_name(obj)} on itself")
    pos, _, tilt = sim.pose(other.id)
    where = checks.reach_problem(pos)
    if where is not None:
        return sim._fail("place_on", obj.id, where[0], f"cannot reach {_name(other)} at {pos[0]:.2f}, "
                         f"{pos[1]:.2f}: {where[1]}")
    problem = _hand_problem(sim, "place_on", obj) or _support_problem(sim, obj, other, tilt)
    if problem is not None:
        return problem
    if other.kind == "bowl":
        surface, word = pos[2] - other.height / 2 + BOWL_BASE, "in"
    else:
        surface, word = pos[2] + other.height / 2, "on"
    problem = (_beside_problem(sim, obj, other, pos, surface)
               or _room_problem(sim, "place_on", obj, pos[:2], surface, other.id))
    if problem is not None:
        return problem
    summary = f"placed {_name(obj)} {word} {_name(other)}"
    return sim._run("place_on", obj, f"place of {_name(obj)} {word} {_name(other)}", _do_put, sim,
                    (pos[0], pos[1]), surface, other.id, summary)


def _beside_problem(sim: Sim, obj: SceneObject, other: SceneObject, pos, surface: float) -> ActionResult | None:
    """A refusal when something beside the support rises above its top, too close for `obj` to sit there."""
    for o, p in sim._scene_now():
        if o.id in (obj.id, other.id) or p[2] + o.height / 2 <= surface + 0.002:
            continue
        if math.dist(p[:2], pos[:2]) < obj.radius + o.radius + MIN_GAP:
            return sim._fail("place_on", obj.id, TOO_CLOSE, f"cannot put {_name(obj)} on {_name(other)}: "
                             f"{_name(o)} stands too close beside it")
    return None


def _support_problem(sim: Sim, obj: SceneObject, other: SceneObject, tilt: float) -> ActionResult | None:
    def refuse(reason: str, text: str) -> ActionResult:
        return sim._fail("place_on", obj.id, reason, f"cannot put {_name(obj)} on {_name(other)}: {text}")

    if other.kind not in STACK_ONTO:
        return refuse(NOT_STACKABLE, f"a {other.kind} has no flat top; try a block, a can, a mug or a bowl")
    if checks.upright_tilt(other.kind, tilt) > sim.config.tilt_tolerance:
        return refuse(NOT_STACKABLE, f"it is tilted by {math.degrees(tilt):.0f} degrees")
    if sim.held == other.id:
        return refuse(BAD_TARGET, "I am holding it")
    on_top = [i for i in checks.resting_on(sim._scene_now(), other.id) if i != obj.id]
    if on_top:
        return refuse(TARGET_OCCUPIED, f"{_name(sim._objects[on_top[0]])} is already on it")
    if other.kind == "bowl" and footprint_radius(obj) > other.radius - BOWL_WALL - 0.008:
        return refuse(NOT_STACKABLE, f"it is too big to go into the bowl ({obj.radius * 200:.0f} cm across)")
    if other.kind != "bowl" and obj.radius > 1.6 * footprint_radius(other):
        return refuse(NOT_STACKABLE, "it is much bigger than the top it would stand on")
    return None


def _hold(sim: Sim, obj: SceneObject):
    """(hand - object xy offset, hang below the hand, release opening, yaw) of the grasp on `obj`:
    the one in the hand now, or the one a pick would plan (to check the release before picking)."""
    if sim.held == obj.id:
        ee, bottom = sim._arm.ee_position(), checks.bottom_centre(sim._cid, sim._bodies[obj.id], obj.height)
        width, yaw = sim._arm.finger_opening(), sim._arm.yaw
        # Aim the bottom, not the middle: an object hanging a little tilted (a bottle by its neck)
        # stands up about the edge it lands on.
        return (ee[0] - bottom[0], ee[1] - bottom[1]), ee[2] - bottom[2], width, yaw
    pos, yaw, _ = sim.pose(obj.id)
    plan = plan_grasp(obj, pos, yaw, sim._neighbours(obj.id))
    if isinstance(plan, NoGrasp):
        return None
    off = (plan.point[0] - pos[0], plan.point[1] - pos[1])
    return off, plan.z - (pos[2] - obj.height / 2), plan.width, wrap_yaw(plan.yaw)  # the yaw the wrist takes


def _release_pose(sim: Sim, obj: SceneObject, xy, surface: float, support):
    """(hand xy, yaw, hang, opening) to let go of `obj` over `xy`, turning the hand a quarter if the
    fingers need room; hand None and yaw the blocking ids when no turn has room."""
    hold = _hold(sim, obj)
    if hold is None:
        return None, (), 0.0, 0.0
    off, hang, width, yaw0 = hold
    opening = min(MAX_OPENING, width + 2 * OPEN_MARGIN)
    others = [(o, p) for o, p in sim._scene_now() if o.id not in (obj.id, support)]
    best = None
    release_z = surface + sim.config.drop_gap + hang
    for turn in (0.0, math.pi / 2, -math.pi / 2):
        yaw = _release_yaw(sim, (*xy, release_z), yaw0 + turn)
        # The object turns with the hand by what the wrist really turns (the wrap may add half a turn).
        c, s = math.cos(yaw - yaw0), math.sin(yaw - yaw0)
        hand = (xy[0] + c * off[0] - s * off[1], xy[1] + s * off[0] + c * off[1])
        gap, by = clearance(hand, release_z, yaw, opening, others)
        if not by:
            return hand, yaw, hang, opening
        best = best or by
    return None, best, hang, opening


def _release_yaw(sim: Sim, pose, yaw: float) -> float:
    """`yaw` itself when the wrist has room for it at `pose` (no needless half turn with the object in
    hand), else its twin in (-pi/2, pi/2]."""
    if abs(yaw) <= math.pi and sim._arm.wrist_room(pose, yaw) >= WRIST_MARGIN:
        return yaw
    return wrap_yaw(yaw)


def _room_problem(sim: Sim, action: str, obj: SceneObject, xy, surface: float, support) -> ActionResult | None:
    """A refusal (before anything moves) when the hand has no room to let go of `obj` over `xy`."""
    hand, blockers, _, _ = _release_pose(sim, obj, xy, surface, support)
    if hand is not None:
        return None
    who = ", ".join(_name(sim._objects[i]) for i in blockers) or "its neighbours"
    return sim._fail(action, obj.id, TOO_CLOSE, f"no room for my hand to let go of {_name(obj)} there: "
                     f"{who} too close")


def _release_height(sim: Sim, support, hand, release_z: float, opening: float) -> float:
    """Over a bowl, let go higher when the palm would hit its rim or the opening fingers its wall."""
    if support is None or sim._objects[support].kind != "bowl":
        return release_z
    bowl = sim._objects[support]
    pos = sim.pose(support)[0]
    rim = pos[2] + bowl.height / 2
    release_z = max(release_z, rim - PALM_ABOVE + 0.005)
    reach_out = math.dist(hand, pos[:2]) + opening / 2 + FINGER_DEPTH
    if reach_out > bowl.radius - BOWL_WALL - 0.003:
        release_z = max(release_z, rim + FINGER_REACH + 0.005)  # drop it in from above the rim
    return release_z


def _do_put(obj: SceneObject, sim: Sim, xy, surface: float, support, summary: str) -> ActionResult:
    action = "place" if support is None else "place_on"
    cfg, arm = sim.config, sim._arm
    if sim.held != obj.id:
        picked = picking.do_pick(obj, sim, sim.pose(obj.id)[0])
        if not picked.ok:
            return ActionResult(**{**picked.__dict__, "action": action})
    before = sim.positions()
    problem = _room_problem(sim, action, obj, xy, surface, support)
    if problem is not None:
        return problem
    hand, yaw, hang, opening = _release_pose(sim, obj, xy, surface, support)
    travel = sim._travel_z(hang=hang)
    sim._rise(travel)
    arm.move_to((*hand, travel), yaw)
    release_z = _release_height(sim, support, hand, surface + cfg.drop_gap + hang, opening)
    speed = picking.descent_speed(cfg.approach_speed, hand)
    if travel > release_z + 0.03:
        arm.move_to((*hand, release_z + 0.02), yaw, speed=speed)
    # The last 2 cm slowly: a fast stop overshoots by millimetres and presses the object onto its support.
    arm.move_to((*hand, release_z), yaw, speed=min(speed, 0.2))
    sim._detach()
    arm.grip(opening, cfg.release_steps)
    sim.held = None
    arm.move_to((*hand, release_z + 0.06), speed=cfg.approach_speed)
    sim._settle([obj.id] + ([support] if support is not None else []))
    return _verify(sim, obj, xy, surface, support, before, summary)


def _verify(sim: Sim, obj: SceneObject, xy, surface: float, support, before, summary: str) -> ActionResult:
    action = "place" if support is None else "place_on"
    cfg = sim.config
    pos, _, tilt = sim.pose(obj.id)
    target = (float(xy[0]), float(xy[1]), surface + obj.height / 2)
    err = math.dist(pos[:2], target[:2])
    moved = checks.displaced(before, sim.positions(), exclude={obj.id})
    extra = dict(target=target, final_position=tuple(pos), error_m=round(err, 4), moved=moved)
    reason = NOT_STACKABLE if support is not None else GRASP_SLIPPED
    if checks.reach_problem(pos, table_only=True) is not None:
        return sim._fail(action, obj.id, OFF_TABLE, f"{_name(obj)} fell off the table; I put it back "
                         "in my hand", **extra)
    tilt = checks.upright_tilt(obj.kind, tilt)
    if tilt > cfg.tilt_tolerance:
        return sim._fail(action, obj.id, reason, f"{_name(obj)} did not stay upright where I set it down "
                         f"(tilted {math.degrees(tilt):.0f} degrees); it is back in my hand", **extra)
    if abs(pos[2] - target[2]) > 0.015:
        where = "on" if support is None else ("in" if sim._objects[support].kind == "bowl" else "on")
        what = "the table" if support is None else _name(sim._objects[support])
        return sim._fail(action, obj.id, reason, f"{_name(obj)} did not come to rest {where} {what} (it ended "
                         f"{(pos[2] - target[2]) * 100:+.1f} cm from there); it is back in my hand", **extra)
    if err > cfg.place_tolerance:
        return sim._fail(action, obj.id, GRASP_SLIPPED, f"{_name(obj)} landed {err * 100:.1f} cm from the "
                         "target; it is back in my hand", **extra)
    problem = sim._disturbance(action, obj, moved, before)
    if problem is not None:
        return ActionResult(**{**problem.__dict__, **extra, "moved": moved})
    return ActionResult(ok=True, action=action, object_id=obj.id, summary=summary, **extra)


__all__ = ["place", "place_on", "STACK_ONTO"]
