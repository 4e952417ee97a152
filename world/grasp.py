"""Grasp planning: where the fingers go, along which axis they close, and how wide they open.

Pure geometry over the current scene, no physics. For each object kind a few candidate grasps
(closing axis, centre, height, needed opening) are scored by how far the fingers and the hand
stay from the neighbours; the best one with room to spare wins. A block in a row 1 cm apart gets
the fingers closing across the row; a tower's top block is taken high enough that the fingertips
stay above the block below.

Panda hand geometry (measured from panda.urdf link AABBs): the finger pads open to 8 cm; each
finger is 2.4 cm wide across the closing axis and its outside lies 2.7 cm beyond its pad; the
fingertips reach 0.8 cm below the grasp point and the hand's palm starts 3.8 cm above it,
spanning 21 x 7 cm; from 10 cm up the wrist housing is a 9.5 cm disc 2.7 cm out along the closing
axis (`HandModel`), and the forearm runs back
toward the base from 13 cm up. Tall neighbours (bottles, towers) meet those parts first; the wrist
is kept clear of what a neighbour has at its height (`reach_above`: a bottle's neck, a teddy's
head), the fingers, palm and forearm of its whole footprint.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from world.bodies import BOTTLE_PARTS, BOWL_WALL, DATA, MESHES, mesh_fit
from world.scene import REACH_RADIUS, REACH_SLACK, SceneObject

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

    The wrist housing is a disc of `wrist_radius` about a point `wrist_offset` out along the
    closing axis (it turns with the hand). Mesh kinds (mug, duck, teddy, lego) are tried along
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
    # The forearm rises toward the elbow: measured by casting rays up at the arm over top-down grasps
    # all over the reach, its underside stands 0.145 m over the grasp point 0.12 m back toward the
    # base, 0.2 m at 0.18 m, 0.26 m at 0.26 m. Beyond FOREARM_FLAT it is taken this many metres higher
    # per metre back (below every measurement); 0 keeps it flat at FOREARM_ABOVE all along.
    forearm_rise: float = 0.6


HAND = HandModel()
# The model the scene generators were tuned with (world/generators/pickable.py): seeded scenes, which
# transcripts replay, stay the ones generated before the wrist measured neighbours at its height.
SCENE_HAND = HandModel(high_parts_exact=False, forearm_rise=0.0)
# The model before hands turned with their yaw: a fixed 11 cm wrist disc and two axes only.
# Kept so that world.bench can count, in one run, the refusals the turning hand removed.
DISC_HAND = HandModel(wrist_radius=0.11, wrist_offset=0.0, extra_yaws=0, high_parts_exact=False, forearm_rise=0.0)
FOREARM_ABOVE, FOREARM_HALF, FOREARM_LENGTH = 0.13, 0.08, 0.3  # links 4-5 run from the wrist toward the base
FOREARM_FLAT = 0.12  # metres back from the grasp point before the forearm's underside starts to rise
OPEN_MARGIN = 0.01  # per side: the fingers pass the object with this much air
MIN_MARGIN = 0.003  # the least air per side that still counts as graspable
CLEARANCE = 0.002  # fingers and palm must miss neighbours by at least this
TOP_BELOW_PALM = 0.03  # grasp this far below the top so the palm never lands on the object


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


def footprint_radius(obj: SceneObject) -> float:
    """Radius of a circle around the centre that holds the whole footprint (a block's corners too)."""
    return footprint_radius_of(obj.kind, obj.radius)


def grasp_height(obj: SceneObject) -> float:
    """Grasp point above the object's bottom: mid-height, but high enough that the palm clears the top."""
    if obj.kind == "bowl":
        return obj.height - 0.015  # by the rim
    # ...and never so low that the fingertips scrape the surface the object stands on
    return max(0.5 * obj.height, obj.height - TOP_BELOW_PALM, FINGER_REACH + 0.006)


@functools.cache
def _mesh_parts(kind: str, radius: float, height: float) -> tuple[np.ndarray, ...]:
    """Convex parts of `kind`'s collision mesh as vertex arrays in the object frame (metres)."""
    spec = MESHES[kind]
    scale, frame_pos, quat, half = mesh_fit(kind, radius, height)
    if spec.collision is None:  # a box
        hx, hy, hz = half
        return (np.array([[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]),)
    parts, current = [], []
    with open(DATA / spec.collision) as f:
        for line in f:
            if line.startswith("o ") and current:
                parts.append(current)
                current = []
            elif line.startswith("v "):
                current.append([float(v) for v in line.split()[1:4]])
    parts.append(current)
    rot = np.array(_matrix(quat))
    return tuple((np.array(p) * scale) @ rot.T + np.array(frame_pos) for p in parts if p)


def _matrix(quat) -> list[list[float]]:
    x, y, z, w = quat
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def mesh_extent(obj: SceneObject, axis: float, z_from: float) -> tuple[float, float]:
    """(lo, hi) of a mesh object along object-frame direction `axis`, over the parts reaching above `z_from`
    (object frame, centre at 0): what must pass between the fingers as they come down."""
    return _extent(obj.kind, obj.radius, obj.height, axis, z_from)


@functools.lru_cache(maxsize=4096)  # a spot search asks the same few axes of the same objects many times
def _extent(kind: str, radius: float, height: float, axis: float, z_from: float) -> tuple[float, float]:
    d = np.array([math.cos(axis), math.sin(axis), 0.0])
    lo, hi = math.inf, -math.inf
    for part in _mesh_parts(kind, radius, height):
        if part[:, 2].max() > z_from:
            proj = part @ d
            lo, hi = min(lo, float(proj.min())), max(hi, float(proj.max()))
    return lo, hi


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


@functools.lru_cache(maxsize=8192)
def _radius_above(kind: str, radius: float, height: float, level_mm: int) -> float:
    """How far from its axis an object reaches at or above `level_mm` millimetres over its centre:
    the exact cross-section of its collision parts there (each part's hull cut by that plane), or a
    bottle's neck and shoulder. A teddy's head or a duck's is much narrower than its footprint,
    so a wrist that passes high over it need not keep clear of the whole footprint circle."""
    level = level_mm / 1000.0
    if kind == "bottle":
        return max((f * radius for f, _, z1 in BOTTLE_PARTS if (z1 - 0.5) * height > level), default=0.0)
    if kind not in MESHES:
        return radius * math.sqrt(2) if kind == "block" else radius
    best = 0.0
    for part in _mesh_parts(kind, radius, height):
        z = part[:, 2]
        above, below = part[z >= level], part[z < level]
        if not len(above):
            continue
        points = [above[:, :2]]
        if len(below):  # where the hull's edges between the two sides cross the plane
            t = ((level - below[:, 2])[:, None] / (above[:, 2][None, :] - below[:, 2][:, None]))[..., None]
            points.append((below[:, None, :2] + t * (above[None, :, :2] - below[:, None, :2])).reshape(-1, 2))
        best = max(best, float(max(np.hypot(p[:, 0], p[:, 1]).max() for p in points)))
    return min(best, footprint_radius_of(kind, radius))


def footprint_radius_of(kind: str, radius: float) -> float:
    return radius * math.sqrt(2) if kind == "block" else radius


def reach_above(obj: SceneObject, centre_z: float, level: float) -> float:
    """`_radius_above` for `obj` standing with its centre at `centre_z`, at world height `level`."""
    return _radius_above(obj.kind, obj.radius, obj.height, int(math.floor((level - centre_z) * 1000)))


def _rect_distance(px: float, py: float, cx: float, cy: float, yaw: float, x0: float, x1: float,
                   half_w: float) -> float:
    """Distance from point p to the rectangle [x0, x1] x [-half_w, half_w] in the frame at c turned by yaw."""
    dx, dy = px - cx, py - cy
    u = dx * math.cos(yaw) + dy * math.sin(yaw)
    v = -dx * math.sin(yaw) + dy * math.cos(yaw)
    du = max(x0 - u, 0.0, u - x1)
    dv = max(abs(v) - half_w, 0.0)
    return math.hypot(du, dv)


def _gaps(point, z: float, yaw: float, opening: float, neighbours, hand: HandModel):
    """(neighbour id, least gap from fingers / palm / wrist / forearm to its footprint) for each
    neighbour tall enough to meet one of them on the way down."""
    half = opening / 2
    for other, pos in neighbours:
        top = pos[2] + other.height / 2
        foot = footprint_radius(other)
        gaps = []
        if top > z - FINGER_REACH - 0.002:
            for x0, x1 in ((half, half + FINGER_DEPTH), (-half - FINGER_DEPTH, -half)):
                gaps.append(_rect_distance(pos[0], pos[1], point[0], point[1], yaw, x0, x1, FINGER_HALF_WIDTH) - foot)
        if top > z + PALM_ABOVE - 0.002:
            gaps.append(_rect_distance(pos[0], pos[1], point[0], point[1], yaw, -PALM_HALF[0], PALM_HALF[0],
                                       PALM_HALF[1]) - foot)
        # The wrist passes high: only what the neighbour has up there counts.
        if top > z + WRIST_ABOVE:
            wrist = (point[0] + hand.wrist_offset * math.cos(yaw), point[1] + hand.wrist_offset * math.sin(yaw))
            high = reach_above(other, pos[2], z + WRIST_ABOVE) if hand.high_parts_exact else foot
            gaps.append(math.dist(pos[:2], wrist) - hand.wrist_radius - high)
        to_base = math.atan2(-point[1], -point[0])
        back = (pos[0] - point[0]) * math.cos(to_base) + (pos[1] - point[1]) * math.sin(to_base) - foot
        if top > z + FOREARM_ABOVE + hand.forearm_rise * max(0.0, back - FOREARM_FLAT):
            # the forearm slopes down toward the wrist: its whole footprint counts, at the height it has there
            gaps.append(_rect_distance(pos[0], pos[1], point[0], point[1], to_base, 0.0, FOREARM_LENGTH,
                                       FOREARM_HALF) - foot)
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
        if is_clear(point, z, cyaw, min(MAX_OPENING, width + 2 * OPEN_MARGIN), neighbours, hand, margin):
            return True
    return False


def plan_grasp(obj: SceneObject, position, yaw: float, neighbours, hand: HandModel = HAND) -> Grasp | NoGrasp:
    """The grasp of `obj` (now at `position`, turned `yaw`) that keeps farthest from `neighbours`.

    Returns:
        A Grasp, or NoGrasp('too_wide') when the object is wider than the open gripper along every
        axis, or NoGrasp('blocked') when every axis that fits would hit a neighbour.
    """
    z = position[2] - obj.height / 2 + grasp_height(obj)
    found = _best_grasp(obj, candidates(obj, position, yaw), z, neighbours, hand)
    if isinstance(found, NoGrasp) and hand.extra_yaws and obj.kind in ("mug", "duck", "teddy", "lego"):
        n = hand.extra_yaws
        turns = tuple(k * math.pi / n for k in range(n) if k * 2 % n)
        more = _best_grasp(obj, candidates(obj, position, yaw, turns), z, neighbours, hand)
        if isinstance(more, Grasp):
            return more
    return found


def _best_grasp(obj: SceneObject, options, z: float, neighbours, hand: HandModel) -> Grasp | NoGrasp:
    best, narrowest, blockers = None, math.inf, set()
    for point, cyaw, width in options:
        narrowest = min(narrowest, width)
        if width + 2 * MIN_MARGIN > MAX_OPENING or math.hypot(*point) > REACH_RADIUS + REACH_SLACK:
            continue
        opening = min(MAX_OPENING, width + 2 * OPEN_MARGIN)
        gap, by = clearance(point, z, cyaw, opening, neighbours, hand)
        blockers.update(by)
        if by:
            continue
        # Past 3 cm of air prefer the narrower axis, then the point nearer the base (a bowl's rim).
        score = (round(min(gap, 0.03), 3), -round(width, 3), -math.hypot(*point))
        if best is None or score > best[0]:
            best = (score, Grasp((float(point[0]), float(point[1])), float(z), float(cyaw), float(width),
                                 float(opening), float(gap)))
    if best is not None:
        return best[1]
    if narrowest + 2 * MIN_MARGIN > MAX_OPENING:
        return NoGrasp("too_wide", narrowest)
    return NoGrasp("blocked", narrowest, tuple(sorted(blockers)))


__all__ = ["HandModel", "HAND", "SCENE_HAND", "DISC_HAND", "reach_above", "Grasp", "NoGrasp", "plan_grasp", "can_grasp", "is_clear", "grasp_height", "footprint_radius", "clearance", "MAX_OPENING"]
