"""Physical checks the sim runs after each operation: poses, stillness, displacement, reach, support."""

from __future__ import annotations

import math

import pybullet

from world.grasp import footprint_radius
from world.outcome import Reason
from world.scene import REACH_RADIUS, REACH_SLACK, REACH_X, REACH_Y, TABLE_X, TABLE_Y, SceneObject

STILL_LINEAR = 0.01  # m/s: slower than this counts as at rest
STILL_ANGULAR = 0.1  # rad/s
MOVED = 0.001  # displacements below a millimetre are not reported


def upright_tilt(kind: str, tilt: float) -> float:
    """How far an object of `kind` is from resting upright: a sphere always is, a cube upside down
    is as good as upright (its faces are alike and its sides stay vertical), anything else by `tilt`."""
    if kind == "ball":
        return 0.0
    if kind == "block":
        return min(tilt, math.pi - tilt)
    return tilt


def pose(cid: int, body: int) -> tuple[tuple[float, float, float], float, float]:
    """(position, yaw, tilt) of a body; tilt is the angle between its up axis and the vertical."""
    pos, orn = pybullet.getBasePositionAndOrientation(body, physicsClientId=cid)
    m = pybullet.getMatrixFromQuaternion(orn)
    yaw = math.atan2(m[3], m[0])  # heading of the body's x axis in the table plane
    tilt = math.acos(max(-1.0, min(1.0, m[8])))
    return tuple(float(v) for v in pos), yaw, tilt


def bottom_centre(cid: int, body: int, height: float) -> tuple[float, float, float]:
    """The centre of an object's base: its centre moved half its height down its own up axis."""
    pos, orn = pybullet.getBasePositionAndOrientation(body, physicsClientId=cid)
    m = pybullet.getMatrixFromQuaternion(orn)
    return pos[0] - m[2] * height / 2, pos[1] - m[5] * height / 2, pos[2] - m[8] * height / 2


def is_still(cid: int, body: int) -> bool:
    """Whether the body moves slower than STILL_LINEAR and turns slower than STILL_ANGULAR."""
    lin, ang = pybullet.getBaseVelocity(body, physicsClientId=cid)
    return math.hypot(*lin) < STILL_LINEAR and math.hypot(*ang) < STILL_ANGULAR


def offset(a, b) -> tuple[float, float, float]:
    """b - a."""
    return tuple(y - x for x, y in zip(a, b))


def displaced(before: dict, after: dict, exclude=()) -> dict[int, float]:
    """Objects that moved more than a millimetre between two position maps, with the distance (m)."""
    out = {}
    for oid, p in before.items():
        if oid in exclude:
            continue
        d = math.dist(p, after[oid])
        if d > MOVED:
            out[oid] = round(d, 4)
    return out


def reach_problem(position, table_only: bool = False) -> tuple[str, str] | None:
    """(Reason, text) when `position` is off the table, fallen, or (unless table_only) out of reach."""
    x, y, z = position[0], position[1], position[2] if len(position) > 2 else 0.0
    if z < -0.02:
        return Reason.OFF_TABLE, "it has fallen off the table"
    if not (TABLE_X[0] <= x <= TABLE_X[1] and TABLE_Y[0] <= y <= TABLE_Y[1]):
        return Reason.OFF_TABLE, f"that is off the table (x {TABLE_X[0]}..{TABLE_X[1]}, y {TABLE_Y[0]}..{TABLE_Y[1]})"
    e = REACH_SLACK
    in_box = REACH_X[0] - e <= x <= REACH_X[1] + e and REACH_Y[0] - e <= y <= REACH_Y[1] + e
    if not table_only and not (in_box and math.hypot(x, y) <= REACH_RADIUS + e):
        return Reason.OUT_OF_REACH, (f"out of reach (I reach x {REACH_X[0]}..{REACH_X[1]}, y {REACH_Y[0]}..{REACH_Y[1]}, "
                              f"at most {REACH_RADIUS} m from my base)")
    return None


def resting_on(objects: list[tuple[SceneObject, tuple]], support_id: int) -> list[int]:
    """Ids of objects standing on (or in) `support_id`: above it, within its footprint, touching its top."""
    support = next((o, p) for o, p in objects if o.id == support_id)
    s_obj, s_pos = support
    top = s_pos[2] + s_obj.height / 2
    out = []
    for obj, pos in objects:
        if obj.id == support_id:
            continue
        bottom = pos[2] - obj.height / 2
        inside = math.dist(pos[:2], s_pos[:2]) < footprint_radius(s_obj)
        # its bottom above the support's middle: a bowl does not rest on the ball inside it
        if inside and s_pos[2] < pos[2] and s_pos[2] < bottom < top + 0.01:
            out.append(obj.id)
    return sorted(out)


def standing_on(scene, support_id: int) -> list[int]:
    """`resting_on` over a Scene snapshot: the ids of the objects standing directly on (or in) `support_id`.

    In a bowl an object's centre may sit below the bowl's: inside its rim, its bottom between the
    bowl's floor and rim, counts as in it."""
    return contents([(o, o.position) for o in scene.objects], support_id)


def contents(objects: list[tuple[SceneObject, tuple]], support_id: int) -> list[int]:
    """`standing_on` over (object, position) pairs: `resting_on`, and for a bowl every object whose
    bottom lies between its floor and rim inside it (a small ball's centre sits below the bowl's)."""
    support, s_pos = next((o, p) for o, p in objects if o.id == support_id)
    if support.kind != "bowl":
        return resting_on(objects, support_id)
    floor, rim = s_pos[2] - support.height / 2, s_pos[2] + support.height / 2
    return sorted(o.id for o, p in objects if o.id != support_id
                  and math.dist(p[:2], s_pos[:2]) < support.radius
                  and floor - 0.005 < p[2] - o.height / 2 < rim)


def weld(cid: int, arm_body: int, body: int, link: int = 11) -> int:
    """A fixed constraint holding `body` where it is now relative to the arm's link (the grasp point)."""
    ls = pybullet.getLinkState(arm_body, link, computeForwardKinematics=True, physicsClientId=cid)
    pos, orn = pybullet.getBasePositionAndOrientation(body, physicsClientId=cid)
    inv_pos, inv_orn = pybullet.invertTransform(ls[0], ls[1])  # the link's inertial frame, as createConstraint wants
    rel_pos, rel_orn = pybullet.multiplyTransforms(inv_pos, inv_orn, pos, orn)
    c = pybullet.createConstraint(arm_body, link, body, -1, pybullet.JOINT_FIXED, [0, 0, 0], rel_pos, [0, 0, 0],
                                  parentFrameOrientation=rel_orn, physicsClientId=cid)
    pybullet.changeConstraint(c, maxForce=200, physicsClientId=cid)
    return c


__all__ = ["pose", "bottom_centre", "is_still", "offset", "displaced", "reach_problem", "resting_on", "standing_on", "contents", "weld"]
