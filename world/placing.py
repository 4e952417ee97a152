"""Setting a held object down: on the table at (x, y), on top of another object, or into a bowl.

Each place checks the spot first (on the table, in reach, free, room for the fingers to let
go), then carries the object over everything, lowers it until it hangs `drop_gap` above its
support, opens the fingers, backs off and lets physics settle it. It then verifies the landing
(within `place_tolerance` of the target, upright, resting on the support, nobody else pushed).
`plan_place` / `plan_place_on` check without moving and return a `Put`; `put` runs it. All work
through `Handles` only; the Sim restores the world on failure and records the empty hand on success.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from world import checks, picking
from world.arm import WRIST_MARGIN, wrap_yaw
from world.arm_cast import arm_blockers
from world.arm_clearance import LOWEST
from world.bodies import BOWL_SEGMENTS
from world.body_sizes import BOWL_BASE, BOWL_WALL
from world.grasp import (
    FINGER_DEPTH,
    FINGER_REACH,
    MAX_OPENING,
    OPEN_MARGIN,
    PALM_ABOVE,
    UNSURVEYED_HAND,
    Grasp,
    NoGrasp,
    clearance,
    footprint_radius,
    plan_grasp,
)
from world.handles import Handles, disturbance, neighbours, rise, travel_z
from world.outcome import ActionResult, Reason, fail, name
from world.scene import MIN_GAP, SceneObject

STACK_ONTO = ("block", "lego", "can", "mug", "bowl")  # flat (or, for the bowl, hollow) tops
BOWL_GAP = 0.002  # air between two things side by side in a bowl (they may roll together)


def _parse_xy(position) -> tuple[float, float] | None:
    try:
        values = [float(v) for v in position]
    except (TypeError, ValueError):
        return None
    if len(values) not in (2, 3) or not all(math.isfinite(v) for v in values):
        return None
    return values[0], values[1]


@dataclass(frozen=True)
class Put:
    """A checked place: let go of the object over `xy` with its bottom at `surface` (on `support`, or
    the table when None). `label` names it in the undo history; `summary` is the success line."""

    action: str  # "place" or "place_on"
    xy: tuple[float, float]
    surface: float
    support: int | None
    label: str
    summary: str


def _hand_problem(h: Handles, action: str, obj: SceneObject) -> ActionResult | None:
    """None when the hand holds `obj`, or is empty and `obj` can be picked; else the refusal."""
    if h.held == obj.id:
        return None
    if h.held is not None:
        return fail(action, obj.id, Reason.NOT_HELD, f"I am holding {name(h.objects[h.held])}, "
                    f"not {name(obj)}; place it first")
    refusal = picking.refusal(h, obj)
    return None if refusal is None else replace(refusal, action=action)


def plan_place(h: Handles, obj: SceneObject, position) -> Put | ActionResult:
    """The checked place of `obj` on the table at `position` ((x, y) or (x, y, z), z ignored), or the
    refusal (bad or unreachable spot, taken or crowded spot, no room to let go, hand busy); nothing moves."""
    xy = _parse_xy(position)
    if xy is None:
        return fail("place", obj.id, Reason.BAD_TARGET, f"a place position must be (x, y) or (x, y, z) in "
                    f"metres, got {position!r}")
    where = checks.reach_problem((*xy, 0.0))
    if where is not None:
        return fail("place", obj.id, where[0], f"cannot place {name(obj)} at {xy[0]:.2f}, {xy[1]:.2f}: "
                    f"{where[1]}")
    problem = (_hand_problem(h, "place", obj) or _spot_problem(h, obj, xy)
               or _room_problem(h, "place", obj, xy, 0.0, None, h.held))
    if problem is not None:
        return problem
    return Put("place", xy, 0.0, None, f"place of {name(obj)}", f"placed {name(obj)} at {xy[0]:.2f}, {xy[1]:.2f}")


def _spot_problem(h: Handles, obj: SceneObject, xy) -> ActionResult | None:
    for other, pos in h.scene_now():
        if other.id == obj.id:
            continue
        d = math.dist(xy, pos[:2])
        if d < footprint_radius(other):
            return fail("place", obj.id, Reason.TARGET_OCCUPIED, f"cannot place {name(obj)} at {xy[0]:.2f}, "
                        f"{xy[1]:.2f}: {name(other)} is there")
        if d < obj.radius + other.radius + MIN_GAP:
            return fail("place", obj.id, Reason.TOO_CLOSE, f"cannot place {name(obj)} at {xy[0]:.2f}, {xy[1]:.2f}: "
                        f"too close to {name(other)} ({d * 100:.1f} cm between centres)")
    return None


def plan_place_on(h: Handles, obj: SceneObject, other: SceneObject) -> Put | ActionResult:
    """The checked stacking of `obj` on `other` (into it, for a bowl), or the refusal (itself, out of
    reach, no flat free top, crowded, no room to let go, hand busy); nothing moves."""
    if other.id == obj.id:
        return fail("place_on", obj.id, Reason.BAD_TARGET, f"cannot place {name(obj)} on itself")
    pos, _, tilt = h.pose(other.id)
    where = checks.reach_problem(pos)
    if where is not None:
        return fail("place_on", obj.id, where[0], f"cannot reach {name(other)} at {pos[0]:.2f}, "
                    f"{pos[1]:.2f}: {where[1]}")
    problem = _hand_problem(h, "place_on", obj) or _support_problem(h, obj, other, tilt)
    if problem is not None:
        return problem
    if other.kind == "bowl":
        surface, word = pos[2] - other.height / 2 + BOWL_BASE, "in"
    else:
        surface, word = pos[2] + other.height / 2, "on"
    xy, problem = (pos[0], pos[1]), None
    inside_now = [(o, p) for o, p in h.scene_now() if o.id in checks.contents(h.scene_now(), other.id)
                  and o.id != obj.id] if other.kind == "bowl" else []
    for spot in _bowl_spots(obj, other, pos, not inside_now, inside_now) if other.kind == "bowl" else [xy]:
        problem = (_beside_problem(h, obj, other, (*spot, pos[2]), surface)
                   or _room_problem(h, "place_on", obj, spot, surface, other.id, h.held))
        if problem is None:
            xy = spot
            break
    inside = [i for i in checks.contents(h.scene_now(), other.id) if i != obj.id]
    if problem is not None and inside:
        who = ", ".join(name(h.objects[i]) for i in inside)
        return fail("place_on", obj.id, Reason.TARGET_OCCUPIED, f"cannot put {name(obj)} in {name(other)}: "
                    f"no room left beside {who} in it")
    if problem is not None:
        return problem
    return Put("place_on", xy, surface, other.id, f"place of {name(obj)} {word} {name(other)}",
               f"placed {name(obj)} {word} {name(other)}")


def _bowl_spots(obj: SceneObject, bowl: SceneObject, pos, empty: bool = False, inside=()) -> list[tuple[float, float]]:
    """Where in a bowl `obj` may go: its centre, then round it as far as the floor leaves room
    (a second and third object beside the first), the side across from one already in it first.
    Into an empty bowl that would have room for two like it side by side but not for a second
    beside one in the middle (balls that half fill it), it goes to one side first, starting on the
    side toward the base, as far out as the wall's flat inner faces let it lie."""
    spots = [(pos[0], pos[1])]
    inner = bowl.radius - BOWL_WALL - 0.001
    room = inner - obj.radius
    face = bowl.radius * math.cos(math.pi / BOWL_SEGMENTS) - BOWL_WALL - 0.0005  # nearer than a segment's corners
    if empty and 2 * obj.radius + BOWL_GAP > room and 4 * obj.radius + BOWL_GAP <= 2 * face:
        side = min(obj.radius + BOWL_GAP, face - obj.radius)
        toward = math.atan2(-pos[1], -pos[0])
        spots = [(pos[0] + side * math.cos(toward + a), pos[1] + side * math.sin(toward + a))
                 for a in (k * math.pi / 4 for k in range(8))] + spots
    for _o, p in inside if len(inside) == 1 else ():  # across from the one in it, as far as the faces let it lie
        away = math.atan2(pos[1] - p[1], pos[0] - p[0])
        spots.insert(1, (pos[0] + (face - obj.radius) * math.cos(away), pos[1] + (face - obj.radius) * math.sin(away)))
    for r in (room, room * 0.75):
        if r <= 0.01:
            continue
        spots.extend((pos[0] + r * math.cos(a), pos[1] + r * math.sin(a))
                     for a in (k * math.pi / 4 for k in range(8)))
    # then the sixteenths between, out to the faces: a third beside two that lie across from each other
    for r in (face - obj.radius, room * 0.75):
        if r > 0.01:
            spots.extend((pos[0] + r * math.cos(a), pos[1] + r * math.sin(a))
                         for a in ((2 * k + 1) * math.pi / 8 for k in range(8)))
    return spots


def _beside_problem(h: Handles, obj: SceneObject, other: SceneObject, pos, surface: float) -> ActionResult | None:
    """A refusal when something beside the support rises above its top, too close for `obj` to sit there
    (in a bowl what is already in it may touch `obj`: it only must not be where `obj` goes)."""
    inside = set(checks.contents(h.scene_now(), other.id)) if other.kind == "bowl" else set()
    for o, p in h.scene_now():
        if o.id in (obj.id, other.id) or p[2] + o.height / 2 <= surface + 0.002:
            continue
        gap = BOWL_GAP if o.id in inside else MIN_GAP
        if math.dist(p[:2], pos[:2]) < obj.radius + o.radius + gap:
            return fail("place_on", obj.id, Reason.TOO_CLOSE, f"cannot put {name(obj)} on {name(other)}: "
                        f"{name(o)} stands too close beside it")
    return None


def _support_problem(h: Handles, obj: SceneObject, other: SceneObject, tilt: float) -> ActionResult | None:
    def refuse(reason: str, text: str) -> ActionResult:
        return fail("place_on", obj.id, reason, f"cannot put {name(obj)} on {name(other)}: {text}")

    if other.kind not in STACK_ONTO:
        return refuse(Reason.NOT_STACKABLE, f"a {other.kind} has no flat top; try a block, a can, a mug or a bowl")
    if checks.upright_tilt(other.kind, tilt) > h.config.tilt_tolerance:
        return refuse(Reason.NOT_STACKABLE, f"it is tilted by {math.degrees(tilt):.0f} degrees")
    if h.held == other.id:
        return refuse(Reason.BAD_TARGET, "I am holding it")
    on_top = [i for i in checks.contents(h.scene_now(), other.id) if i != obj.id]
    if on_top and other.kind != "bowl":  # a bowl takes several side by side (plan_place_on finds the room)
        return refuse(Reason.TARGET_OCCUPIED, f"{name(h.objects[on_top[0]])} is already on it")
    if other.kind == "bowl" and footprint_radius(obj) > other.radius - BOWL_WALL - 0.008:
        return refuse(Reason.NOT_STACKABLE, f"it is too big to go into the bowl ({obj.radius * 200:.0f} cm across)")
    if other.kind != "bowl" and obj.radius > 1.6 * footprint_radius(other):
        return refuse(Reason.NOT_STACKABLE, "it is much bigger than the top it would stand on")
    return None


def _hold(h: Handles, obj: SceneObject, carried: int | None):
    """(hand - object xy offset, hang below the hand, release opening, yaw) of the grasp on `obj`:
    the one in the hand now (`carried` is `obj`), or the one a pick would plan (to check the
    release before picking)."""
    if carried == obj.id:
        ee, bottom = h.arm.ee_position(), h.bottom_centre(obj.id)
        width, yaw = h.arm.finger_opening(), h.arm.yaw
        # Aim the bottom, not the middle: an object hanging a little tilted (a bottle by its neck)
        # stands up about the edge it lands on.
        return (ee[0] - bottom[0], ee[1] - bottom[1]), ee[2] - bottom[2], width, yaw
    pos, yaw, _ = h.pose(obj.id)
    plan = plan_grasp(obj, pos, yaw, neighbours(h, obj.id, carried))
    if isinstance(plan, NoGrasp):
        return None
    off = (plan.point[0] - pos[0], plan.point[1] - pos[1])
    return off, plan.z - (pos[2] - obj.height / 2), plan.width, wrap_yaw(plan.yaw)  # the yaw the wrist takes


def _release_pose(h: Handles, obj: SceneObject, xy, surface: float, support, carried: int | None):
    """(hand xy, yaw, hang, opening) to let go of `obj` over `xy`, turning the hand a quarter if the
    fingers need room; hand None and yaw the blocking ids when no turn has room."""
    hold = _hold(h, obj, carried)
    if hold is None:
        return None, (), 0.0, 0.0
    off, hang, width, yaw0 = hold
    opening = min(MAX_OPENING, width + 2 * OPEN_MARGIN)
    others = [(o, p) for o, p in h.scene_now() if o.id not in (obj.id, support)]
    best = None
    release_z = surface + h.config.drop_gap + hang
    for turn in release_turns(obj):
        yaw = _release_yaw(h, (*xy, release_z), yaw0 + turn)
        # The object turns with the hand by what the wrist really turns (the wrap may add half a turn).
        c, s = math.cos(yaw - yaw0), math.sin(yaw - yaw0)
        hand = (xy[0] + c * off[0] - s * off[1], xy[1] + s * off[0] + c * off[1])
        # over a bowl the hand lets go higher (put), where the arm clears more
        height = _release_height(h, support, hand, release_z, opening)
        gap, by = clearance(hand, height, yaw, opening, others)
        if not by or _posed_arm_clears(h, hand, height, yaw, opening, others):
            return hand, yaw, hang, opening
        best = best or by
    return None, best, hang, opening


def _posed_arm_clears(h: Handles, hand, height: float, yaw: float, opening: float, others) -> bool:
    """Where the surveyed arm table (links 2-6, the least over every yaw) refuses a release beside a
    tall neighbour, whether the hand's own parts have room and the arm posed for this release misses
    every neighbour (world/arm_cast.py, as world/picking.py asks for a pick): a block put back 14 cm
    from a four-block tower was set down elsewhere for the survey's sake."""
    if clearance(hand, height, yaw, opening, others, UNSURVEYED_HAND)[1]:
        return False
    release = Grasp((float(hand[0]), float(hand[1])), float(height), float(yaw), opening, opening, 0.0)
    return arm_blockers(h.arm, release, others, LOWEST) == []


def release_turns(obj: SceneObject) -> tuple[float, ...]:
    """The hand turns tried to let go of `obj`: a quarter either way, and for a round object (the same
    seen from any side) the eighths and sixteenths between, tried only when those have no room."""
    quarter = (0.0, math.pi / 2, -math.pi / 2)
    if obj.kind not in ("can", "ball", "bottle"):
        return quarter
    return quarter + tuple(sign * k * math.pi / 8 for k in (1, 2, 3) for sign in (1, -1))


def _release_yaw(h: Handles, pose, yaw: float) -> float:
    """`yaw` itself when the wrist has room for it at `pose` (no needless half turn with the object in
    hand), else its twin in (-pi/2, pi/2]."""
    if abs(yaw) <= math.pi and h.arm.wrist_room(pose, yaw) >= WRIST_MARGIN:
        return yaw
    return wrap_yaw(yaw)


def _room_problem(h: Handles, action: str, obj: SceneObject, xy, surface: float, support,
                  carried: int | None) -> ActionResult | None:
    """A refusal (before anything moves) when the hand has no room to let go of `obj` over `xy`."""
    hand, blockers, _, _ = _release_pose(h, obj, xy, surface, support, carried)
    if hand is not None:
        return None
    who = ", ".join(name(h.objects[i]) for i in blockers) or "its neighbours"
    return fail(action, obj.id, Reason.TOO_CLOSE, f"no room for my hand to let go of {name(obj)} there: "
                f"{who} too close")


def _release_height(h: Handles, support, hand, release_z: float, opening: float) -> float:
    """Over a bowl, let go higher when the palm would hit its rim or the opening fingers its wall."""
    if support is None or h.objects[support].kind != "bowl":
        return release_z
    bowl = h.objects[support]
    pos = h.pose(support)[0]
    rim = pos[2] + bowl.height / 2
    release_z = max(release_z, rim - PALM_ABOVE + 0.005)
    reach_out = math.dist(hand, pos[:2]) + opening / 2 + FINGER_DEPTH
    if reach_out > bowl.radius - BOWL_WALL - 0.003:
        release_z = max(release_z, rim + FINGER_REACH + 0.005)  # drop it in from above the rim
    return release_z


def put(h: Handles, obj: SceneObject, plan: Put) -> ActionResult:
    """Carry `obj` (picking it first when the hand is empty) and let go of it as `plan` says, then
    verify the landing. On success the hand is empty (the caller records it); on failure the
    caller restores the world."""
    cfg, arm = h.config, h.arm
    xy, surface, support = plan.xy, plan.surface, plan.support
    if h.held != obj.id:
        picked = picking.do_pick(h, obj, h.pose(obj.id)[0])
        if not picked.ok:
            return replace(picked, action=plan.action)
    before = h.positions()
    problem = _room_problem(h, plan.action, obj, xy, surface, support, obj.id)
    if problem is not None:
        return problem
    hand, yaw, hang, opening = _release_pose(h, obj, xy, surface, support, obj.id)
    travel = travel_z(h, hang, obj.id)
    rise(arm, travel)
    arm.move_to((*hand, travel), yaw)
    release_z = _release_height(h, support, hand, surface + cfg.drop_gap + hang, opening)
    speed = picking.descent_speed(cfg.approach_speed, hand)
    if travel > release_z + 0.03:
        arm.move_to((*hand, release_z + 0.02), yaw, speed=speed)
    # The last 2 cm slowly: a fast stop overshoots by millimetres and presses the object onto its support.
    arm.move_to((*hand, release_z), yaw, speed=min(speed, 0.2))
    h.detach()
    arm.grip(opening, cfg.release_steps)
    arm.move_to((*hand, release_z + 0.06), speed=cfg.approach_speed)
    h.settle([obj.id] + ([support] if support is not None else []))
    return _verify(h, obj, plan, before)


def _verify(h: Handles, obj: SceneObject, plan: Put, before) -> ActionResult:
    action, xy, surface, support, cfg = plan.action, plan.xy, plan.surface, plan.support, h.config
    pos, _, tilt = h.pose(obj.id)
    target = (float(xy[0]), float(xy[1]), surface + obj.height / 2)
    err = math.dist(pos[:2], target[:2])
    moved = checks.displaced(before, h.positions(), exclude={obj.id})
    extra = dict(target=target, final_position=tuple(pos), error_m=round(err, 4), moved=moved)
    reason = Reason.NOT_STACKABLE if support is not None else Reason.GRASP_SLIPPED
    if checks.reach_problem(pos, table_only=True) is not None:
        return fail(action, obj.id, Reason.OFF_TABLE, f"{name(obj)} fell off the table; I put it back "
                    "in my hand", **extra)
    tilt = checks.upright_tilt(obj.kind, tilt)
    if tilt > cfg.tilt_tolerance:
        return fail(action, obj.id, reason, f"{name(obj)} did not stay upright where I set it down "
                    f"(tilted {math.degrees(tilt):.0f} degrees); it is back in my hand", **extra)
    if abs(pos[2] - target[2]) > 0.015:
        where = "on" if support is None else ("in" if h.objects[support].kind == "bowl" else "on")
        what = "the table" if support is None else name(h.objects[support])
        return fail(action, obj.id, reason, f"{name(obj)} did not come to rest {where} {what} (it ended "
                    f"{(pos[2] - target[2]) * 100:+.1f} cm from there); it is back in my hand", **extra)
    # a ball let go in a bowl rolls on its floor to the wall or to what is already in it: in it is in it
    in_bowl = support is not None and h.objects[support].kind == "bowl" and obj.id in checks.contents(
        h.scene_now(), support)
    if err > cfg.place_tolerance and not in_bowl:
        return fail(action, obj.id, Reason.GRASP_SLIPPED, f"{name(obj)} landed {err * 100:.1f} cm from the "
                    "target; it is back in my hand", **extra)
    problem = disturbance(h, action, obj, moved, before, None)
    if problem is not None:
        return replace(problem, **extra)
    return ActionResult(ok=True, action=action, object_id=obj.id, summary=plan.summary, **extra)


__all__ = ["Put", "plan_place", "plan_place_on", "put", "release_turns", "STACK_ONTO", "BOWL_BASE"]
