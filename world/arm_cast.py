"""The arm posed for one grasp: do links 2-6 come down into a neighbour's column?

world/arm_clearance.py's survey keeps, per reach and height, the lowest the arm came over every
hand yaw and on both sides of it, so a tall neighbour 12 cm to one side of the arm's line counts as
hit although, for the yaw a grasp uses, the wrist and elbow pass on the other side. When that table
refuses, world/picking.py asks here about the grasp itself: the arm is set to its IK pose for the
grasp (as the survey set it), rays are cast down each tall neighbour's column from just above its
top, and a ray whose first hit is one of links 2-6 means the arm would meet it. The arm's joints are
put back as they were; nothing in the world moves (no physics step runs).
"""

from __future__ import annotations

import math

import pybullet

from world.arm import HOME, Arm, wrap_yaw
from world.grasp import CLEARANCE, Grasp
from world.scene import SceneObject
from world.shapes import footprint_radius

ARM_LINKS = (1, 2, 3, 4, 5)  # panda_link2 .. panda_link6 (the hand, flange and fingers are world/grasp.py's)
GRID = 0.01  # m between rays over a neighbour's footprint
MARGIN = 0.01  # m: the column is this much wider than the footprint, and the rays start this far above its top
POSE_TOLERANCE = 0.005  # m: an IK pose farther than this from the grasp is no answer (the check says no)


def _posed(arm: Arm, point, yaw: float) -> bool:
    arm.reset_joints(HOME)
    for _ in range(5):
        arm.reset_joints(list(arm.ik(point, yaw, iterations=200)) + [0.04, 0.04])
    return math.dist(arm.ee_position(), point) <= POSE_TOLERANCE


def _column_rays(obj: SceneObject, pos) -> tuple[list, list]:
    r = footprint_radius(obj) + MARGIN
    top = pos[2] + obj.height / 2 + CLEARANCE + MARGIN
    n = int(math.ceil(r / GRID))
    starts, ends = [], []
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            if math.hypot(i * GRID, j * GRID) <= r:
                starts.append((pos[0] + i * GRID, pos[1] + j * GRID, top))
                ends.append((pos[0] + i * GRID, pos[1] + j * GRID, 0.0005))
    return starts, ends


def _hits_arm(arm: Arm, neighbours) -> list[int]:
    hit_ids = []
    for obj, pos in neighbours:
        starts, ends = _column_rays(obj, pos)
        hits = pybullet.rayTestBatch(starts, ends, physicsClientId=arm.cid)
        if any(h[0] == arm.body and h[1] in ARM_LINKS for h in hits):
            hit_ids.append(obj.id)
    return hit_ids


def arm_blockers(arm: Arm, grasp: Grasp, neighbours, low: float) -> list[int] | None:
    """The neighbours (those whose top rises more than `low` above the grasp point) that links 2-6
    come down into with the arm posed for `grasp`, at its yaw and at the same axis half a turn round
    (world/picking.py may take either); None when IK cannot reach the grasp. The joints are put back."""
    tall = [(o, p) for o, p in neighbours if p[2] + o.height / 2 > grasp.z + low]
    saved, finger_target, hand_yaw = arm.joints(), arm.finger_target, arm.yaw
    wrapped = wrap_yaw(grasp.yaw)
    try:
        blockers: set[int] = set()
        for yaw in (wrapped, wrapped + math.pi if wrapped <= 0 else wrapped - math.pi):
            if not _posed(arm, (*grasp.point, grasp.z), yaw):
                return None
            blockers.update(_hits_arm(arm, tall))
        return sorted(blockers)
    finally:
        arm.reset_joints(saved)
        arm.finger_target, arm.yaw = finger_target, hand_yaw
        arm.hold()


__all__ = ["ARM_LINKS", "arm_blockers"]
