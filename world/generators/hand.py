"""Structures laid by hand (issue 13): where a person puts the blocks of a row, a column or a
tower, as offsets from the structure's anchor. Lines get uneven spacing (each face gap up to
twice the line's own, or touching), a skew and a gentle bend (at most HAND_MAX_TURN off the
axis in all), and blocks off the line by up to HAND_JITTER of the spacing; towers get each
block off the one below by up to HAND_TOWER_SHIFT of a block's width.
"""

from __future__ import annotations

import math
import random

from world.frames import user_to_robot

HAND_MAX_TURN = 25.0  # degrees: skew plus bend stay within this of across (row) or toward-away (column)
HAND_JITTER = 0.2  # a block's offset off the line, at most this many spacings (the grounder allows 0.25)
HAND_TOUCHING = 0.25  # the share of lines whose blocks touch (a 1 mm gap, so faces meet but never cut)
HAND_TOUCH_GAP = 0.001  # metres between touching faces
HAND_TOWER_SHIFT = 0.15  # each block's centre within this many widths of the base's (so <= 0.3 between neighbours)
HAND_TOWER_YAW = 0.2  # radians: a hand-stacked block is turned a little


def hand_line(rng: random.Random, structure: str, halves: list[float], gap: float,
              user: str) -> list[tuple[float, float, float]]:
    """Robot-frame (dx, dy, yaw) of each block of a hand-laid row (left to right as the user sees
    it) or column (near to far), from the blocks' half widths and the line's face gap."""
    touching = rng.random() < HAND_TOUCHING
    skew = math.radians(rng.uniform(-0.6, 0.6) * HAND_MAX_TURN)
    room = math.radians(HAND_MAX_TURN) - abs(skew)
    bend = 0.0 if touching else rng.uniform(-room, room) / max(1, len(halves) - 1)
    # The walk runs toward -leftness (a row) or -nearness (a column) in the user's frame.
    axis, perp = ((-1.0, 0.0), (0.0, 1.0)) if structure == "row" else ((0.0, -1.0), (1.0, 0.0))
    heading, left, near, out = skew, 0.0, 0.0, []
    for k, half in enumerate(halves):
        step = 0.0
        if k:
            face = HAND_TOUCH_GAP if touching else rng.uniform(gap, 2.0 * gap)
            step = halves[k - 1] + half + face
            heading += bend
        c, s = math.cos(heading), math.sin(heading)
        d = (axis[0] * c - axis[1] * s, axis[0] * s + axis[1] * c)  # the axis turned by the heading
        left, near = left + step * d[0], near + step * d[1]
        # Touching blocks stay on the line: faces meet square on, never corner into each other.
        jitter = 0.0 if touching else rng.uniform(-HAND_JITTER, HAND_JITTER) * (2 * half + gap)
        p = (perp[0] * c - perp[1] * s, perp[0] * s + perp[1] * c)
        dx, dy = user_to_robot(left + jitter * p[0], near + jitter * p[1], user)
        ax, ay = user_to_robot(d[0], d[1], user)
        out.append((dx, dy, round(math.atan2(ay, ax) % (math.pi / 2), 4)))
    return out


def hand_tower_offsets(rng: random.Random, halves: list[float]) -> list[tuple[float, float, float]]:
    """Robot-frame (dx, dy, yaw) of each block of a hand-stacked tower, bottom first."""
    base = 2 * min(halves)  # the narrowest block: its neighbours sit off it by <= 2 x HAND_TOWER_SHIFT of it
    out = [(0.0, 0.0, 0.0)]
    for _ in halves[1:]:
        r, a = rng.uniform(0.0, HAND_TOWER_SHIFT) * base, rng.uniform(0.0, 2 * math.pi)
        out.append((r * math.cos(a), r * math.sin(a), round(rng.uniform(-HAND_TOWER_YAW, HAND_TOWER_YAW), 4)))
    return out


__all__ = ["hand_line", "hand_tower_offsets", "HAND_MAX_TURN", "HAND_JITTER", "HAND_TOUCHING", "HAND_TOWER_SHIFT"]
