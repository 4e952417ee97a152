"""Picking: refuse what cannot be picked (without moving), else grasp, lift and verify.

The grasp comes from world/grasp.py (closing axis and height chosen to clear the neighbours).
After the lift the object must have risen with the hand, still sit where the fingers took it,
and touch both fingers (friction setting); nobody else may have been pushed more than
`disturb_tolerance` or off the table. Both functions work through `Handles` only; the Sim
restores the world on failure and, on success, records that the hand holds the object.
"""

from __future__ import annotations

import math

from world import checks
from world.arm import WRIST_MARGIN, wrap_yaw
from world.arm_cast import arm_blockers
from world.arm_clearance import LOWEST
from world.grasp import FINGER_REACH, UNSURVEYED_HAND, Grasp, NoGrasp, plan_grasp
from world.handles import Handles, disturbance, neighbours, rise, travel_z
from world.outcome import ActionResult, Reason, fail, name
from world.scene import REACH_RADIUS, SceneObject
from world.shapes import footprint_radius

TIGHT_AIR = 0.012  # m: an opening this little wider than the object leaves the fingers no room for the arm's lag
# kinds whose top is as wide as where the fingers close (a duck's head, a bottle's neck, a ball's crown are narrower)
RIM_KINDS = ("can", "block", "lego", "mug", "bowl")
TOP_AIR = 0.01  # m between the fingertips and the object's top where a tight grasp stops to settle
# While the lifted object still stands beside a neighbour, a few mm of sideways drift shoves that
# neighbour and drags its face up, tipping it: the lift starts exact (the plain IK's first waypoint
# jumps 3-5 mm, see Arm.ik) and this slow (faster, the arm's dynamics carry the hand 2-3 mm off).
CLEAR_SPEED = 0.12  # m/s
NEAR = 0.01  # m of air between footprint circles within which a neighbour counts as beside the object


def refusal(h: Handles, obj: SceneObject) -> ActionResult | None:
    """Why `obj` cannot be picked now without trying (hand full, reach, on top, tilt, no grasp); None if it can."""
    if h.held == obj.id:
        return fail("pick", obj.id, Reason.HAND_FULL, f"I am already holding {name(obj)}")
    if h.held is not None:
        return fail("pick", obj.id, Reason.HAND_FULL, f"I am holding {name(h.objects[h.held])}; "
                    f"place it before picking {name(obj)}")
    pos, yaw, tilt = h.pose(obj.id)
    where = checks.reach_problem(pos)
    if where is not None:
        reason, text = where
        return fail("pick", obj.id, reason, f"cannot pick {name(obj)} at {pos[0]:.2f}, {pos[1]:.2f}: {text}")
    above = checks.contents(h.scene_now(), obj.id)
    if above:
        return fail("pick", obj.id, Reason.NOT_GRASPABLE, f"{name(obj)} has {name(h.objects[above[0]])} "
                    "on top of it; move that first")
    if checks.upright_tilt(obj.kind, tilt) > h.config.tilt_tolerance:
        return fail("pick", obj.id, Reason.NOT_GRASPABLE, f"{name(obj)} is lying tilted by "
                    f"{math.degrees(tilt):.0f} degrees; I can only grasp upright objects")
    plan = grasp_for(h, obj, pos, yaw)
    if isinstance(plan, NoGrasp):
        if plan.why == "too_wide":
            return fail("pick", obj.id, Reason.NOT_GRASPABLE, f"{name(obj)} is {plan.width * 100:.1f} cm "
                        "across at its narrowest, too wide for my 8 cm gripper")
        who = ", ".join(name(h.objects[i]) for i in plan.by)
        return fail("pick", obj.id, Reason.TOO_CLOSE, f"no room for my hand beside {name(obj)}: "
                    f"{who} {'is' if len(plan.by) == 1 else 'are'} too close on every side")
    return None


def grasp_for(h: Handles, obj: SceneObject, pos, yaw: float) -> Grasp | NoGrasp:
    """The grasp of `obj` (at `pos`, turned `yaw`; the hand empty): world/grasp.py's, or, where only the
    surveyed arm (links 2-6, the least over every yaw) is in the way, the best grasp whose posed arm
    misses every neighbour (world/arm_cast.py). The refusal is the surveyed one when none does."""
    near = neighbours(h, obj.id, h.held)
    plan = plan_grasp(obj, pos, yaw, near)
    if not isinstance(plan, NoGrasp) or plan.why != "blocked" or h.held is not None:
        return plan

    def arm_misses(g: Grasp) -> bool:
        return arm_blockers(h.arm, g, near, LOWEST) == []

    other = plan_grasp(obj, pos, yaw, near, UNSURVEYED_HAND, accept=arm_misses)
    return other if isinstance(other, Grasp) else plan


def descent_speed(speed: float, point) -> float:
    """Slower straight descents toward the edge of reach, where the stretched arm lags its targets."""
    return speed * min(1.0, max(0.35, (REACH_RADIUS + 0.02 - math.hypot(*point)) / 0.1))


def clear_height(obj: SceneObject, pos, others) -> float | None:
    """Hand rise after which `obj` (resting at `pos`) has cleared the tops of the neighbours beside it;
    None when nothing stands beside it."""
    bottom, reach = pos[2] - obj.height / 2, footprint_radius(obj) + NEAR
    tops = [p[2] + o.height / 2 for o, p in others
            if math.dist(p[:2], pos[:2]) < reach + footprint_radius(o) and p[2] + o.height / 2 > bottom]
    return max(tops) - bottom + 0.005 if tops else None


def _twin(yaw: float) -> float:
    """The same closing axis with the wrist half a turn round."""
    return yaw + math.pi if yaw <= 0 else yaw - math.pi


def do_pick(h: Handles, obj: SceneObject, pos) -> ActionResult:
    """Grasp `obj` (resting at `pos`, the hand empty) and lift it; verify it is off the table and
    moves with the hand. On success the hand holds `obj` (the caller records it); on failure the
    world is as physics left it and the caller restores it."""
    cfg, arm = h.config, h.arm
    plan = grasp_for(h, obj, pos, h.pose(obj.id)[1])
    before = h.positions()
    travel = travel_z(h, FINGER_REACH, h.held)
    rise(arm, travel)
    arm.grip(plan.opening, 0)  # opens on the way over
    above, grasp = (*plan.point, max(travel, plan.z + 0.05)), (*plan.point, plan.z)
    yaw = wrap_yaw(plan.yaw)
    if min(arm.wrist_room(above, yaw), arm.wrist_room(grasp, yaw)) < WRIST_MARGIN:
        yaw = _twin(yaw)  # folded near the base the wrist runs out of turn: the same grasp half a turn round
    arm.move_to(above, yaw)
    speed = descent_speed(cfg.approach_speed, plan.point)
    top = pos[2] + obj.height / 2 + FINGER_REACH + TOP_AIR  # the hand here: fingertips just over the top
    tight = obj.kind in RIM_KINDS and plan.opening - plan.width < TIGHT_AIR
    if tight and grasp[2] < top < above[2]:
        arm.move_to((*plan.point, top), yaw, speed=speed)  # settle the lag out before the fingers pass the rim
    missed = arm.move_to(grasp, yaw, speed=speed) > 0.01
    if missed and tight and h.touching(obj.id) and math.dist(h.pose(obj.id)[0], pos) < cfg.disturb_tolerance / 2:
        arm.move_to(above, yaw)  # a finger met the rim and the object stood firm: back off, once more slower
        arm.move_to((*plan.point, top), yaw, speed=speed * 0.6)
        missed = arm.move_to(grasp, yaw, speed=speed * 0.6) > 0.01
    if missed and not h.touching(obj.id):  # could not get down: back up, other wrist turn
        arm.move_to(above, yaw)
        yaw = _twin(yaw)
        arm.move_to(above, yaw)
        arm.move_to(grasp, yaw, speed=speed)
    arm.grip(0.0, cfg.grip_steps)
    h.attach(obj.id)
    grip_offset = checks.offset(arm.ee_position(), h.pose(obj.id)[0])
    hang = arm.ee_position()[2] - (h.pose(obj.id)[0][2] - obj.height / 2)
    lift_to = max(travel_z(h, hang, obj.id), plan.z + cfg.lift)
    beside = clear_height(obj, pos, neighbours(h, obj.id, h.held))
    if beside is not None:
        arm.move_to((*plan.point, min(lift_to, arm.ee_position()[2] + beside)), yaw, speed=CLEAR_SPEED, exact=True)
    arm.move_to((*plan.point, lift_to), yaw, speed=cfg.approach_speed * 1.5)
    now = h.pose(obj.id)[0]
    slipped = math.dist(checks.offset(arm.ee_position(), now), grip_offset) > 0.01
    if now[2] - pos[2] < 0.5 * (lift_to - plan.z) or slipped or not h.gripping(obj.id):
        return fail("pick", obj.id, Reason.GRASP_SLIPPED, f"{name(obj)} slipped out of my fingers while "
                    "lifting; it is back where it was")
    moved = checks.displaced(before, h.positions(), exclude={obj.id})
    problem = disturbance(h, "pick", obj, moved, before, obj.id)
    if problem is not None:
        return problem
    return ActionResult(ok=True, action="pick", object_id=obj.id, moved=moved,
                        final_position=tuple(now),
                        summary=f"picked {name(obj)} from {pos[0]:.2f}, {pos[1]:.2f}")


__all__ = ["refusal", "do_pick", "descent_speed", "grasp_for"]
