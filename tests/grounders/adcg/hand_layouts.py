"""A test-side generator of tables laid by hand, harsher than `world.generators.hand` (issue 13):
rows, columns and towers as a person sets them out, several on one table about 6 cm apart, for
every place the person stands, each scene with the structures the person sees recorded.

Lines: 3..7 blocks; face gaps each between the line's own gap and twice it (or touching), in some
lines one gap wider still (2.5..3.5 times the line's own, at most WIDE_MAX: still one line to a
person, the structures standing farther apart); a skew plus a
bend that keeps every step within HAND_TURN of across (row) or toward-away (column); each block off
the line by up to a quarter of the spacing. Towers: 2..5 blocks, each off the one below by up to a
third of a block. Written apart from the project's generators so that the grounder is measured on
layouts it was not built around.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from world.frames import user_coords, user_to_robot
from world.scene import REACH_RADIUS, REACH_X, REACH_Y, scene_from_dict

HALF = 0.025  # a medium block's half side (metres)
HAND_TURN = 25.0  # degrees off the line's axis any step may run
JITTER = 0.25  # off the line, in centre spacings
TOWER_SHIFT = 1.0 / 3.0  # of a block's width, between a block and the one below it
WIDE_MAX = 0.04  # metres: a wide gap inside one line stays narrower than the room between structures
APART = (0.055, 0.075)  # metres between the nearest faces of two structures
USERS = ("front", "behind", "left", "right")
COLOURS = ("red", "blue", "green", "yellow", "purple", "orange")


@dataclass(frozen=True)
class Laid:
    """One structure as the person sees it: its type and member ids in the type's order
    (a row left to right for the person, a column near to far, a tower bottom to top)."""

    type: str
    members: tuple[int, ...]
    wide_gap: bool = False
    touching: bool = False


def _line(rng: random.Random, n: int) -> tuple[list[tuple[float, float, float]], bool, bool]:
    """(along, across, heading) of each block of a line laid along +along, and its flags."""
    touching = rng.random() < 0.25
    own = rng.uniform(0.006, 0.016)
    gaps = [rng.uniform(0.0005, 0.002) if touching else rng.uniform(own, 2.0 * own) for _ in range(n - 1)]
    wide = not touching and n >= 4 and rng.random() < 0.4
    if wide:
        gaps[rng.randrange(1, n - 2)] = min(WIDE_MAX, rng.uniform(2.5, 3.5) * own)  # wider than any other gap
    limit = math.radians(HAND_TURN)
    skew = rng.uniform(-limit, limit)
    bend = rng.uniform(-1.0, 1.0) * (limit - abs(skew)) * 2 / max(1, n - 1)
    heading = skew - bend * (n - 1) / 2  # the bend swings the heading through skew, within the limit
    heading = max(-limit, min(limit, heading))
    a = c = 0.0
    out = [(0.0, 0.0, heading)]
    for g in gaps:
        heading = max(-limit, min(limit, heading + bend))
        step = 2 * HALF + g
        a, c = a + step * math.cos(heading), c + step * math.sin(heading)
        out.append((a, c, heading))
    if not touching:
        spacing = 2 * HALF + sum(gaps) / len(gaps)
        out = [(a, c + rng.uniform(-JITTER, JITTER) * spacing, h) for a, c, h in out]
    return out, wide, touching


def _tower(rng: random.Random, n: int) -> list[tuple[float, float, float]]:
    """(dx, dy, z) of each block of a hand-stacked tower, bottom first, the top within a block's
    half width of the base (taller drifts fall over)."""
    while True:
        out, x, y = [(0.0, 0.0, HALF)], 0.0, 0.0
        for k in range(1, n):
            r, t = rng.uniform(0.0, TOWER_SHIFT) * 2 * HALF, rng.uniform(0.0, 2 * math.pi)
            x, y = x + r * math.cos(t), y + r * math.sin(t)
            out.append((x, y, HALF + 2 * HALF * k))
        if math.hypot(x, y) <= HALF:
            return out


def _face_gap(p, q) -> float:
    return math.dist(p[:2], q[:2]) - 2 * HALF


def _in_reach(x: float, y: float) -> bool:
    m = HALF + 0.01
    return (REACH_X[0] + m <= x <= REACH_X[1] - m and REACH_Y[0] + m <= y <= REACH_Y[1] - m
            and math.hypot(x, y) <= REACH_RADIUS - m)


def hand_table(seed: int, user: str | None = None, colours: bool = True):
    """(scene, [Laid, ...]) for one seeded table: two or three structures laid by hand."""
    rng = random.Random(seed)
    user = user or rng.choice(USERS)
    for _ in range(200):
        placed: list[tuple[float, float, float, float]] = []  # robot (x, y, z, yaw)
        laid: list[Laid] = []
        kinds = [rng.choice(("row", "row", "column", "column", "tower")) for _ in range(rng.choice((2, 3, 3)))]
        ok = True
        for kind in kinds:
            piece = _try_place(rng, kind, user, placed)
            if piece is None:
                ok = False
                break
            blocks, wide, touching = piece
            ids = tuple(range(len(placed) + 1, len(placed) + 1 + len(blocks)))
            placed += blocks
            laid.append(Laid(kind, ids, wide, touching))
        if ok:
            break
    else:
        raise RuntimeError(f"no hand table for seed {seed}")
    palette = rng.sample(COLOURS, len(laid)) if colours else [rng.choice(COLOURS)] * len(laid)
    objs = []
    for s, colour in zip(laid, palette):
        for i in s.members:
            x, y, z, yaw = placed[i - 1]
            objs.append({"id": i, "kind": "block", "color": colour, "size": "medium",
                         "position": [round(x, 4), round(y, 4), round(z, 4)], "yaw": round(yaw, 4)})
    scene = scene_from_dict({"version": 1, "user": user, "objects": objs})
    pos = {o.id: o.position for o in scene.objects}
    ordered = []
    for s in laid:
        if s.type == "row":
            key = lambda i: -user_coords(pos[i], user)[0]  # noqa: E731  left first
        elif s.type == "column":
            key = lambda i: -user_coords(pos[i], user)[1]  # noqa: E731  near first
        else:
            key = lambda i: pos[i][2]  # noqa: E731
        ordered.append(Laid(s.type, tuple(sorted(s.members, key=key)), s.wide_gap, s.touching))
    return scene, ordered


def _try_place(rng, kind, user, placed):
    """Blocks (robot x, y, z, yaw) of one structure set down about APART from those placed, or None."""
    if kind == "tower":
        shape = [(dx, dy, z, rng.uniform(-0.3, 0.3)) for dx, dy, z in _tower(rng, rng.randint(2, 5))]
        wide = touching = False
    else:
        pts, wide, touching = _line(rng, rng.randint(3, 7))
        # a row runs across the person's view toward their right (leftness falls); a column away from them
        axis = (-1.0, 0.0) if kind == "row" else (0.0, -1.0)
        shape = []
        for a, c, h in pts:
            left = a * axis[0] - c * axis[1]
            near = a * axis[1] + c * axis[0]
            dx, dy = user_to_robot(left, near, user)
            ax, ay = user_to_robot(axis[0] * math.cos(h) - axis[1] * math.sin(h),
                                   axis[0] * math.sin(h) + axis[1] * math.cos(h), user)
            yaw = math.atan2(ay, ax) + (0.0 if touching else rng.uniform(-0.15, 0.15))
            shape.append((dx, dy, HALF, yaw))
    for _ in range(300):
        ox, oy = rng.uniform(*REACH_X), rng.uniform(*REACH_Y)
        blocks = [(ox + dx, oy + dy, z, yaw) for dx, dy, z, yaw in shape]
        if not all(_in_reach(x, y) for x, y, _, _ in blocks):
            continue
        if not placed:
            return blocks, wide, touching
        nearest = min(_face_gap(b, p) for b in blocks for p in placed)
        if APART[0] <= nearest <= APART[1]:
            return blocks, wide, touching
    return None


__all__ = ["Laid", "hand_table", "USERS"]
