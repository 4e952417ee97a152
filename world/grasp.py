"""Grasp planning: where the fingers go, along which axis they close, and how wide they open.

Pure geometry over the current scene, no physics. For each object kind a few candidate grasps
(closing axis, centre, height, needed opening) are scored by how far the fingers and the hand
stay from the neighbours; the best one with room to spare wins. A block in a row 1 cm apart gets
the fingers closing across the row; a tower's top block is taken high enough that the fingertips
stay above the block below.

Panda hand geometry (measured from panda.urdf link AABBs and by ray casts under the posed arm):
the finger pads open to 8 cm; each finger is 2.4 cm wide across the closing axis and its outside
lies 2.7 cm beyond its pad; the fingertips reach 0.8 cm below the grasp point; the hand's
underside is 21 x 6 cm from 3.8 cm above it and 21 x 8 cm from 5.8 cm; the wrist flange (link 7)
spans 20 x 11 cm from 10 cm up; links 2-6 (world/arm_clearance.py's surveyed table) lie 16 cm
above the grasp point over it and back toward the base, then rise with the forearm. Each part
keeps clear of what a neighbour has at that part's height, judged toward the part (`reach_toward`:
a block's square, a mesh's convex parts, a bottle's neck high up); a grasp inside a bowl keeps the
fingers inside its wall. That is `HAND`; the older models (`SCENE_HAND`, `DISC_HAND`,
`PREVIOUS_HAND`: footprint circles, a wrist disc, a flat forearm box 13 cm up) stay for the scene
generators and the benchmark's counts.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from world.arm_clearance import arm_gap
from world.body_sizes import BOTTLE_PARTS, BOWL_WALL
from world.scene import REACH_RADIUS, REACH_SLACK, SceneObject
from world.shapes import footprint_radius, mesh_extent, reach_above, reach_toward

MAX_OPENING = 0.08
FINGER_DEPTH = 0.027  # finger outside beyond the pad face, along the closing axis
FINGER_HALF_WIDTH = 0.012
FINGER_REACH = 0.008  # fingertips below the grasp point
PALM_ABOVE = 0.038  # palm bottom above the grasp point
PALM_HALF = (0.106, 0.035)  # along, across the closing axis
WRIST_ABOVE = 0.10  # the wrist housing (link 6) starts this far above the grasp point


@dataclass(frozen=True)
class HandModel:
    """The parts of the hand model that decide crowded grasps.

    With `measured_arm` (the default) the hand's parts are the ray-cast ones of the module
    docstring, each checked against what a neighbour has at its height and toward it. Without it
    (the older models) the wrist housing is a disc of `wrist_radius` about a point `wrist_offset`
    out along the closing axis (it turns with the hand), the forearm a flat box, and every
    neighbour its footprint circle. Mesh kinds (mug, duck, teddy, lego) are tried along
    their two main axes first; only when both are blocked or too wide are `extra_yaws` more hand
    angles tried.
    """

    wrist_radius: float = 0.095  # measured: link 6's AABB at grasps all over the reach
    wrist_offset: float = 0.027
    extra_yaws: int = 12
    # The wrist keeps clear of what a neighbour has at its height (a teddy's head, a bottle's
    # neck), not of its whole footprint circle. (The forearm keeps clear of the whole footprint:
    # a lego set down 14 cm from a bottle, its neck clear of the forearm box, still had the arm
    # brush the bottle on the way down.)
    high_parts_exact: bool = True
    # The arm above the hand as ray-cast under it (`measured_arm`): the wrist flange (link 7) is a
    # box WRIST_HALF in the hand's frame, and links 2-6 follow world/arm_clearance.py's survey (16 cm
    # above the grasp point near the wrist, rising back toward the base), so a neighbour lower than
    # the arm where the arm passes is no obstacle. Off: the older models, a wrist disc 10 cm up
    # (`wrist_radius`, `wrist_offset`) and a flat forearm box 13 cm up.
    measured_arm: bool = True
    # When the fingers opened OPEN_MARGIN wider than the object have no room (a ball in a bowl beside
    # another, a block between close neighbours), try them opened only SNUG_MARGIN wider.
    snug_opening: bool = True
    # Links 2-6 judged by world/arm_clearance.py's survey, the least underside over every hand yaw and
    # both sides of the arm. Off (`UNSURVEYED_HAND`), they are left to a caller that poses the real arm
    # for the one grasp (world/arm_cast.py): the survey is that much lower than any one pose.
    surveyed_arm: bool = True
    # A block that no centred grasp has room for (the wrist flange over a tower 2 cm beside it) is
    # tried with the pads slid along its faces, away from the centre by OFFSET_GRIPS (the pads stay
    # on the face). Only `plan_grasp` tries them: spot searches (`can_grasp`) stay with centred grasps.
    offset_grips: bool = True


HAND = HandModel()
# The measured hand without the survey of links 2-6: world/picking.py checks those on the posed arm.
UNSURVEYED_HAND = HandModel(surveyed_arm=False)
# The model the scene generators were tuned with (world/generators/pickable.py): seeded scenes, which
# transcripts replay, stay the ones generated before the wrist measured neighbours at its height.
SCENE_HAND = HandModel(high_parts_exact=False, measured_arm=False, snug_opening=False, offset_grips=False)
# The model before hands turned with their yaw: a fixed 11 cm wrist disc and two axes only.
# Kept so that world.bench can count, in one run, the refusals the turning hand removed.
DISC_HAND = HandModel(wrist_radius=0.11, wrist_offset=0.0, extra_yaws=0, high_parts_exact=False, measured_arm=False,
                      snug_opening=False, offset_grips=False)
# The turning hand before the arm was measured (a wrist disc, a flat forearm box, footprint circles):
# world.bench counts the refusals the measured hand removed against it too.
PREVIOUS_HAND = HandModel(measured_arm=False, snug_opening=False, offset_grips=False)
FOREARM_ABOVE, FOREARM_HALF, FOREARM_LENGTH = 0.13, 0.08, 0.3  # links 4-5 run from the wrist toward the base
# The measured arm (HandModel.measured_arm): ray casts under the arm at 40 grasps over the reach
# found the wrist flange (link 7) no lower than 10.8 cm above the grasp point and within 9 x 5 cm of
# it (half lengths along, across the closing axis); links 2-6 are world/arm_clearance.py's survey.
WRIST_HALF = (0.10, 0.055)
# no part of the hand or flange lies farther than 0.114 m from the grasp point (a palm corner): a
# neighbour whose footprint keeps this far misses them by more than any margin a check asks for
HAND_REACH = 0.13
# a finger's collision shape spans 1.3 cm to one side of its middle and 1.6 cm to the other (AABB
# in the hand's frame): the measured hand takes the wider side both ways (a block 3 mm past the
# 1.2 cm half width was pushed)
FINGER_SIDE = 0.016
HAND_STEPS = (0.03, 0.04)  # half widths across the closing axis of the hand 4 cm and 6 cm above the grasp point
OPEN_MARGIN = 0.01  # per side: the fingers pass the object with this much air
SNUG_MARGIN = 0.005  # per side, where OPEN_MARGIN has no room (HandModel.snug_opening)
MIN_MARGIN = 0.003  # the least air per side that still counts as graspable
CLEARANCE = 0.002  # fingers and palm must miss neighbours by at least this
TOP_BELOW_PALM = 0.03  # grasp this far below the top so the palm never lands on the object
OFFSET_GRIPS = (0.008, 0.014)  # metres the pads slide along a block's faces (HandModel.offset_grips)
PAD_ON_FACE = 0.006  # ...and never so far that less than this much of the face lies past the pad's middle


@dataclass(frozen=True)
class Grasp:
    """A planned grasp in the robot frame: the fingers close along `yaw` around `point` at height `z`."""

    point: tuple[float, float]
    z: float
    yaw: float
    width: float  # object's extent between the pads
    opening: float  # how far the fingers open on the way down
    clearance: float  # least distance from fingers or palm to a neighbour (m)


@dataclass(frozen=True)
class NoGrasp:
    """Why no grasp fits: `too_wide` (the object) or `blocked` (by the neighbours in `by`)."""

    why: str
    width: float
    by: tuple[int, ...] = ()


def grasp_height(obj: SceneObject) -> float:
    """Grasp point above the object's bottom: mid-height, but high enough that the palm clears the top."""
    if obj.kind == "bowl":
        return obj.height - 0.015  # by the rim
    # ...and never so low that the fingertips scrape the surface the object stands on
    return max(0.5 * obj.height, obj.height - TOP_BELOW_PALM, FINGER_REACH + 0.006)


def candidates(obj: SceneObject, position, yaw: float,
               turns: tuple[float, ...] = (0.0, math.pi / 2)) -> list[tuple[tuple[float, float], float, float]]:
    """(centre xy, closing yaw, object width) for each grasp worth trying on `obj` at `position`, `yaw`.

    `turns` are the hand's angles to the object's own axes for a mesh kind (mug, duck, teddy, lego).
    """
    x, y = position[0], position[1]
    r = obj.radius
    if obj.kind == "block":
        return [((x, y), yaw + a, 2 * r) for a in (0.0, math.pi / 2)]
    if obj.kind in ("can", "ball", "bottle"):
        width = 2 * r * (BOTTLE_PARTS[-1][0] if obj.kind == "bottle" else 1.0)  # a bottle by its neck
        return [((x, y), yaw + k * math.pi / 8, width) for k in range(8)]
    if obj.kind == "bowl":
        rim = r * math.cos(math.pi / 12) - BOWL_WALL / 2
        return [((x + rim * math.cos(yaw + a), y + rim * math.sin(yaw + a)), yaw + a, BOWL_WALL + 0.004)
                for a in (k * math.pi / 4 for k in range(8))]
    out = []
    z_from = grasp_height(obj) - obj.height / 2 - FINGER_REACH
    for a in turns:
        lo, hi = mesh_extent(obj, a, z_from)
        c = (lo + hi) / 2
        out.append(((x + c * math.cos(yaw + a), y + c * math.sin(yaw + a)), yaw + a, hi - lo))
    return out


def _rect_gap(other: SceneObject, pos, level: float, cx: float, cy: float, yaw: float, x0: float, x1: float,
              half_w: float) -> float:
    """Least distance from `other`'s parts above `level` to the rectangle of `_rect_distance`, judged
    along the line from its centre to the rectangle's nearest point."""
    dx, dy = pos[0] - cx, pos[1] - cy
    c, s = math.cos(yaw), math.sin(yaw)
    u, v = dx * c + dy * s, -dx * s + dy * c
    nu, nv = min(max(u, x0), x1), min(max(v, -half_w), half_w)
    du, dv = nu - u, nv - v
    d = math.hypot(du, dv)
    if d < 1e-9:
        return -reach_above(other, pos[2], level)
    direction = math.atan2(du * s + dv * c, du * c - dv * s)
    return d - reach_toward(other, pos, other.yaw, level, direction)


def _rect_distance(px: float, py: float, cx: float, cy: float, yaw: float, x0: float, x1: float,
                   half_w: float) -> float:
    """Distance from point p to the rectangle [x0, x1] x [-half_w, half_w] in the frame at c turned by yaw."""
    dx, dy = px - cx, py - cy
    u = dx * math.cos(yaw) + dy * math.sin(yaw)
    v = -dx * math.sin(yaw) + dy * math.cos(yaw)
    du = max(x0 - u, 0.0, u - x1)
    dv = max(abs(v) - half_w, 0.0)
    return math.hypot(du, dv)


def _arm_gaps(point, z: float, yaw: float, other: SceneObject, pos, top: float, foot: float, surveyed: bool = True):
    """Gaps from the measured wrist flange and forearm (HandModel.measured_arm) to one neighbour."""
    if top > z + WRIST_ABOVE:  # the flange passes high: only what the neighbour has up there counts
        high = reach_above(other, pos[2], z + WRIST_ABOVE)
        yield _rect_distance(pos[0], pos[1], point[0], point[1], yaw, -WRIST_HALF[0], WRIST_HALF[0],
                             WRIST_HALF[1]) - high
    gap = arm_gap(point, z, pos, top, lambda level: reach_above(other, pos[2], level)) if surveyed else None
    if gap is not None:  # links 2-6 where lower
        yield gap


def _old_arm_gaps(point, z: float, yaw: float, other: SceneObject, pos, top: float, foot: float,
                  hand: HandModel):
    """Gaps from the older wrist disc and flat forearm box (the scene generators' and bench's models)."""
    if top > z + WRIST_ABOVE:
        wrist = (point[0] + hand.wrist_offset * math.cos(yaw), point[1] + hand.wrist_offset * math.sin(yaw))
        high = reach_above(other, pos[2], z + WRIST_ABOVE) if hand.high_parts_exact else foot
        yield math.dist(pos[:2], wrist) - hand.wrist_radius - high
    if top > z + FOREARM_ABOVE:
        to_base = math.atan2(-point[1], -point[0])
        yield _rect_distance(pos[0], pos[1], point[0], point[1], to_base, 0.0, FOREARM_LENGTH,
                             FOREARM_HALF) - foot


def _rect_corners(cx: float, cy: float, yaw: float, x0: float, x1: float, half_w: float):
    c, s = math.cos(yaw), math.sin(yaw)
    return [(cx + u * c - v * s, cy + u * s + v * c) for u in (x0, x1) for v in (-half_w, half_w)]


def _bowl_gaps(point, z: float, yaw: float, half: float, bowl: SceneObject, pos):
    """For a grasp inside `bowl` (an object lying in it): how far the fingers and the hand stay
    inside its wall wherever they pass below its rim (its floor is below the fingertips)."""
    rim, inner = pos[2] + bowl.height / 2, bowl.radius - BOWL_WALL
    parts = [(z - FINGER_REACH, x0, x1, FINGER_HALF_WIDTH)
             for x0, x1 in ((half, half + FINGER_DEPTH), (-half - FINGER_DEPTH, -half))]
    parts += [(z + PALM_ABOVE, -PALM_HALF[0], PALM_HALF[0], HAND_STEPS[0]),
              (z + PALM_ABOVE + 0.02, -PALM_HALF[0], PALM_HALF[0], HAND_STEPS[1])]
    for low, x0, x1, half_w in parts:
        if low < rim:
            yield inner - max(math.dist(c, pos[:2]) for c in _rect_corners(point[0], point[1], yaw, x0, x1, half_w))


def _gaps(point, z: float, yaw: float, opening: float, neighbours, hand: HandModel):
    """(neighbour id, least gap from fingers / palm / wrist / forearm to its footprint) for each
    neighbour tall enough to meet one of them on the way down."""
    half = opening / 2
    for other, pos in neighbours:
        top = pos[2] + other.height / 2
        foot = footprint_radius(other)
        if (hand.measured_arm and other.kind == "bowl" and z > pos[2] - other.height / 2
                and math.dist(point, pos[:2]) < other.radius - BOWL_WALL):
            gaps = list(_bowl_gaps(point, z, yaw, half, other, pos))  # in the bowl: only its wall counts
            if gaps:
                yield other.id, min(gaps)
            continue
        if hand.measured_arm and math.dist(point, pos[:2]) - foot > HAND_REACH:
            gap = arm_gap(point, z, pos, top, lambda level, o=other, p=pos: reach_above(o, p[2], level)) \
                if hand.surveyed_arm else None
            if gap is not None:  # too far for the hand's own parts: only the arm can meet it
                yield other.id, gap
            continue
        gaps = []
        if top > z - FINGER_REACH - 0.002:
            # what the neighbour has above the fingertips (a teddy's legs and body are narrower than
            # its footprint circle; a block's cross-section is its footprint)
            for x0, x1 in ((half, half + FINGER_DEPTH), (-half - FINGER_DEPTH, -half)):
                if hand.measured_arm:
                    gaps.append(_rect_gap(other, pos, z - FINGER_REACH - 0.002, point[0], point[1], yaw, x0, x1,
                                          FINGER_SIDE))
                else:
                    gaps.append(_rect_distance(pos[0], pos[1], point[0], point[1], yaw, x0, x1, FINGER_HALF_WIDTH)
                                - foot)
        if top > z + PALM_ABOVE - 0.002:
            # the palm passes over a teddy's head or a duck's: the measured hand keeps clear of what
            # the neighbour has at the palm's height, the older models of its whole footprint
            if hand.measured_arm:  # the hand's underside in two steps (ray-cast: 4 cm, then 6 cm up)
                for above, across in ((PALM_ABOVE, HAND_STEPS[0]), (PALM_ABOVE + 0.02, HAND_STEPS[1])):
                    if top > z + above - 0.002:
                        gaps.append(_rect_gap(other, pos, z + above, point[0], point[1], yaw, -PALM_HALF[0],
                                              PALM_HALF[0], across))
            else:
                gaps.append(_rect_distance(pos[0], pos[1], point[0], point[1], yaw, -PALM_HALF[0], PALM_HALF[0],
                                           PALM_HALF[1]) - foot)
        if hand.measured_arm:
            gaps.extend(_arm_gaps(point, z, yaw, other, pos, top, foot, hand.surveyed_arm))
        else:
            gaps.extend(_old_arm_gaps(point, z, yaw, other, pos, top, foot, hand))
        if gaps:
            yield other.id, min(gaps)


def clearance(point, z: float, yaw: float, opening: float, neighbours,
              hand: HandModel = HAND) -> tuple[float, tuple[int, ...]]:
    """Least gap between fingers/palm and the neighbours' footprints; and who is closer than CLEARANCE.

    `neighbours` are (SceneObject, position) pairs; only those tall enough to meet the fingers
    (or the palm) on their way down count.
    """
    least, blocking = math.inf, []
    for oid, gap in _gaps(point, z, yaw, opening, neighbours, hand):
        least = min(least, gap)
        if gap < CLEARANCE:
            blocking.append(oid)
    return least, tuple(blocking)


def is_clear(point, z: float, yaw: float, opening: float, neighbours, hand: HandModel = HAND,
             margin: float = 0.0) -> bool:
    """Whether no neighbour comes closer than CLEARANCE + `margin` (with no margin: `clearance` finds
    no blockers), stopping at the first that does."""
    return all(gap >= CLEARANCE + margin for _, gap in _gaps(point, z, yaw, opening, neighbours, hand))


def can_grasp(obj: SceneObject, position, yaw: float, neighbours, hand: HandModel = HAND,
              margin: float = 0.0) -> bool:
    """Whether `plan_grasp` would find a grasp (with `margin` more air than it asks for), stopping at
    the first candidate with room."""
    z = position[2] - obj.height / 2 + grasp_height(obj)
    options = candidates(obj, position, yaw)
    if hand.extra_yaws and obj.kind in ("mug", "duck", "teddy", "lego"):
        n = hand.extra_yaws
        options = options + candidates(obj, position, yaw, tuple(k * math.pi / n for k in range(n) if k * 2 % n))
    for point, cyaw, width in options:
        if width + 2 * MIN_MARGIN > MAX_OPENING or math.hypot(*point) > REACH_RADIUS + REACH_SLACK:
            continue
        for air in _airs(hand):
            if is_clear(point, z, cyaw, min(MAX_OPENING, width + 2 * air), neighbours, hand, margin):
                return True
    return False


def plan_grasp(obj: SceneObject, position, yaw: float, neighbours, hand: HandModel = HAND,
               accept: Callable[[Grasp], bool] | None = None) -> Grasp | NoGrasp:
    """The grasp of `obj` (now at `position`, turned `yaw`) that keeps farthest from `neighbours`.

    `accept`, when given, is asked about each grasp with room, best first (the posed arm's check of
    world/arm_cast.py); the first it accepts wins.

    Returns:
        A Grasp, or NoGrasp('too_wide') when the object is wider than the open gripper along every
        axis, or NoGrasp('blocked') when every axis that fits would hit a neighbour.
    """
    z = position[2] - obj.height / 2 + grasp_height(obj)
    found = _best_grasp(obj, candidates(obj, position, yaw), z, neighbours, hand, accept)
    if isinstance(found, NoGrasp) and hand.extra_yaws and obj.kind in ("mug", "duck", "teddy", "lego"):
        n = hand.extra_yaws
        turns = tuple(k * math.pi / n for k in range(n) if k * 2 % n)
        more = _best_grasp(obj, candidates(obj, position, yaw, turns), z, neighbours, hand, accept)
        if isinstance(more, Grasp):
            return more
    if isinstance(found, NoGrasp) and found.why == "blocked" and hand.offset_grips and obj.kind == "block":
        slid = _best_grasp(obj, offset_candidates(obj, position, yaw), z, neighbours, hand, accept)
        if isinstance(slid, Grasp):
            return slid
    return found


def offset_candidates(obj: SceneObject, position, yaw: float) -> list[tuple[tuple[float, float], float, float]]:
    """A block's grasps with the pads slid along its faces (across the closing axis), each way, by
    OFFSET_GRIPS: the hand and wrist move that much away from a neighbour on one side."""
    out = []
    for (x, y), cyaw, width in candidates(obj, position, yaw):
        for shift in OFFSET_GRIPS:
            if shift > obj.radius - PAD_ON_FACE:
                continue
            for sign in (1, -1):
                out.append(((x - sign * shift * math.sin(cyaw), y + sign * shift * math.cos(cyaw)), cyaw, width))
    return out


def _airs(hand: HandModel) -> tuple[float, ...]:
    return (OPEN_MARGIN, SNUG_MARGIN) if hand.snug_opening else (OPEN_MARGIN,)


def _best_grasp(obj: SceneObject, options, z: float, neighbours, hand: HandModel,
                accept: Callable[[Grasp], bool] | None = None) -> Grasp | NoGrasp:
    found, narrowest, blockers = [], math.inf, set()
    for point, cyaw, width in options:
        narrowest = min(narrowest, width)
        if width + 2 * MIN_MARGIN > MAX_OPENING or math.hypot(*point) > REACH_RADIUS + REACH_SLACK:
            continue
        for air in _airs(hand):
            opening = min(MAX_OPENING, width + 2 * air)
            gap, by = clearance(point, z, cyaw, opening, neighbours, hand)
            if not by:
                break
        blockers.update(by)
        if by:
            continue
        # The fingers wide open first; past 3 cm of air prefer the narrower axis, then the point
        # nearer the base (a bowl's rim).
        score = (air == OPEN_MARGIN, round(min(gap, 0.03), 3), -round(width, 3), -math.hypot(*point))
        found.append((score, len(found), Grasp((float(point[0]), float(point[1])), float(z), float(cyaw),
                                               float(width), float(opening), float(gap))))
    found.sort(key=lambda f: (f[0], -f[1]), reverse=True)  # best first; of equals, the first tried
    for _, _, g in found:
        if accept is None or accept(g):
            return g
    if narrowest + 2 * MIN_MARGIN > MAX_OPENING:
        return NoGrasp("too_wide", narrowest)
    return NoGrasp("blocked", narrowest, tuple(sorted(blockers)))


__all__ = ["HandModel", "HAND", "UNSURVEYED_HAND", "SCENE_HAND", "DISC_HAND", "PREVIOUS_HAND", "reach_toward", "reach_above", "Grasp", "NoGrasp", "plan_grasp", "can_grasp", "is_clear", "grasp_height", "footprint_radius", "clearance", "MAX_OPENING", "OFFSET_GRIPS", "offset_candidates"]
