"""Loose clusters of blocks ("the group of blocks"): each block 1..3 cm from one already there,
at any yaw, and, while the scene is not crowded, every block still takeable by the gripper.
"""

from __future__ import annotations

import math
import random

from world.generators.pickable import blocked
from world.generators.placer import bounding_radius
from world.generators.units import Member, Unit
from world.scene import KIND_DIMENSIONS, SIZE_SCALE, SceneObject

MISSES_BEFORE_RESTART = 30
RESTARTS = 5


def _member(dx: float, dy: float, yaw: float, size: str, color: str) -> Member:
    half = KIND_DIMENSIONS["block"][0] * SIZE_SCALE[size]
    return Member(dx, dy, half, "block", size, color, yaw)


def _as_objects(members: list[Member]) -> list[SceneObject]:
    return [SceneObject(i, m.kind, m.color, (m.dx, m.dy, m.z), m.size, m.yaw) for i, m in enumerate(members)]


def _spot(rng: random.Random, members: list[Member], size: str, color: str, widest_gap: float,
          tries: int, graspable: bool) -> Member | None:
    """The candidate nearest the cluster's centre (round clusters, not chains that read as rows)."""
    radius = bounding_radius("block", size)
    cx = sum(m.dx for m in members) / len(members)
    cy = sum(m.dy for m in members) / len(members)
    best, best_d = None, math.inf
    for _ in range(tries):
        near = rng.choice(members)
        angle = rng.uniform(0.0, 2 * math.pi)
        dist = bounding_radius("block", near.size) + radius + rng.uniform(0.01, widest_gap)
        cand = _member(near.dx + dist * math.cos(angle), near.dy + dist * math.sin(angle),
                       round(rng.uniform(0.0, math.pi / 2), 3), size, color)
        d = math.hypot(cand.dx - cx, cand.dy - cy)
        if d >= best_d or not all(math.hypot(cand.dx - m.dx, cand.dy - m.dy)
                                  >= bounding_radius("block", m.size) + radius + 0.01 for m in members):
            continue
        if graspable and blocked(_as_objects(members + [cand])):
            continue
        best, best_d = cand, d
    return best


def _grow(rng, sizes, colors, widest_gap: float, tries: int, graspable: bool) -> list[Member] | None:
    members = [_member(0.0, 0.0, round(rng.uniform(0.0, math.pi / 2), 3), sizes[0], colors[0])]
    misses = 0
    while len(members) < len(sizes):
        k = len(members)
        cand = _spot(rng, members, sizes[k], colors[k], widest_gap, tries, graspable)
        if cand is not None:
            members.append(cand)
        elif graspable and (misses := misses + 1) > MISSES_BEFORE_RESTART:
            return None
    return members


def group_unit(rng: random.Random, sizes: list[str], colors: list[str], level: int) -> Unit:
    """A cluster of len(sizes) blocks; crowded scenes (level >= 2) pack it closer and drop the
    gripper check, which a tight pack cannot meet."""
    widest_gap = max(0.01, 0.03 - 0.01 * level)
    tries = 8 + 12 * level
    for restart in range(RESTARTS + 1):
        graspable = level < 2 and restart < RESTARTS
        members = _grow(rng, sizes, colors, widest_gap, tries, graspable)
        if members is not None:
            return Unit("group", tuple(members))
    raise AssertionError("unreachable: the last try has no gripper check and always completes")
