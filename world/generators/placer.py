"""Packs footprints on the table inside the arm's reach without overlaps.

A *unit* is a rigid set of footprints (one object, or a whole row, column, tower or group)
given as offsets from an anchor. `Placer.place` scans every anchor on a 1 cm grid of the
reachable area, keeps those where each footprint stays in reach and clears everything placed
before by `gap` (surface to surface), and picks one of them with the seeded generator. The
scan is exhaustive, so a unit is refused only when no spot is left.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

import numpy as np

from world.scene import KIND_DIMENSIONS, REACH_RADIUS, REACH_X, REACH_Y, SIZE_SCALE

# Centres stay this far inside REACH_X / REACH_Y so a grasp never works at the edge of reach.
REACH_MARGIN = 0.02
# Centres also stay within the Panda's reach radius from its base: the box's far corners lie past it.
RADIAL_MAX = REACH_RADIUS
GRID_STEP = 0.01
# Boxy kinds may be turned by any yaw, so their clearance uses the circumscribed circle.
BOXY_KINDS = ("block", "lego")


def bounding_radius(kind: str, size: str) -> float:
    """Radius of a circle that holds the object's footprint at any yaw (metres)."""
    radius = KIND_DIMENSIONS[kind][0] * SIZE_SCALE[size]
    return radius * math.sqrt(2.0) if kind in BOXY_KINDS else radius


def object_height(kind: str, size: str) -> float:
    return KIND_DIMENSIONS[kind][1] * SIZE_SCALE[size]


@dataclass(frozen=True)
class Footprint:
    """One footprint of a unit: offset from the unit's anchor (robot frame) and bounding radius."""

    dx: float
    dy: float
    radius: float


def _anchor_grid() -> np.ndarray:
    xs = np.arange(REACH_X[0] + REACH_MARGIN, REACH_X[1] - REACH_MARGIN + 1e-9, GRID_STEP)
    ys = np.arange(REACH_Y[0] + REACH_MARGIN, REACH_Y[1] - REACH_MARGIN + 1e-9, GRID_STEP)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    return np.stack([gx.ravel(), gy.ravel()], axis=1)  # (K, 2)


_GRID = _anchor_grid()


def in_reach(x: float, y: float) -> bool:
    """True when a centre at (x, y) lies where generated objects may stand."""
    return (REACH_X[0] + REACH_MARGIN - 1e-9 <= x <= REACH_X[1] - REACH_MARGIN + 1e-9
            and REACH_Y[0] + REACH_MARGIN - 1e-9 <= y <= REACH_Y[1] - REACH_MARGIN + 1e-9
            and math.hypot(x, y) <= RADIAL_MAX + 1e-9)


class Placer:
    """Remembers what stands on the table and finds free, reachable anchors for new units."""

    def __init__(self, rng: random.Random) -> None:
        self.rng = rng
        self._placed = np.zeros((0, 3))  # (M, 3): x, y, bounding radius

    def place(self, footprints: list[Footprint], gap: float, tight: bool = False) -> tuple[float, float] | None:
        """Anchor for `footprints` clearing everything placed by `gap`, or None if none is left.

        Args:
            footprints: the unit's footprints as offsets from its anchor.
            gap: the least surface-to-surface distance to anything already placed (metres).
            tight: choose among the free anchors one that hugs what is placed (least slack,
                5 mm of random tie-breaking) instead of any free one: random placement jams
                near half the area, hugging packs crowded scenes much closer.

        Returns:
            The chosen anchor (x, y), already recorded as occupied, or None.
        """
        offsets = np.array([(f.dx, f.dy) for f in footprints])  # (L, 2)
        radii = np.array([f.radius for f in footprints])  # (L,)
        centres = _GRID[:, None, :] + offsets[None, :, :]  # (K, L, 2)
        valid = np.flatnonzero(self._reach_mask(centres))
        slack = np.full(len(valid), np.inf)
        # One placed footprint at a time, dropping the anchors it rules out: the survivors
        # shrink fast on a full table, so this beats one (K, L, M) array by far.
        for px, py, pr in self._placed:
            cand = centres[valid]  # (K', L, 2)
            dist = np.hypot(cand[..., 0] - px, cand[..., 1] - py)  # (K', L)
            s = (dist - radii[None, :] - pr - gap).min(axis=1)  # (K',)
            keep = s >= 0
            valid, slack = valid[keep], np.minimum(slack[keep], s[keep])
            if not len(valid):
                return None
        if not len(valid):
            return None
        if tight and len(self._placed):
            jitter = np.array([self.rng.random() for _ in range(len(valid))]) * 0.005
            choice = valid[int(np.argmin(slack + jitter))]
        else:
            choice = valid[self.rng.randrange(len(valid))]
        ax, ay = _GRID[choice]
        rows = np.column_stack([offsets[:, 0] + ax, offsets[:, 1] + ay, radii])
        self._placed = np.vstack([self._placed, rows])
        return float(ax), float(ay)

    def occupy(self, footprints: list[Footprint], anchor: tuple[float, float]) -> None:
        """Record a unit already standing at `anchor`."""
        rows = np.array([(anchor[0] + f.dx, anchor[1] + f.dy, f.radius) for f in footprints])
        self._placed = np.vstack([self._placed, rows])

    @staticmethod
    def _reach_mask(centres: np.ndarray) -> np.ndarray:
        x, y = centres[..., 0], centres[..., 1]  # (K, L)
        inside = ((x >= REACH_X[0] + REACH_MARGIN - 1e-9) & (x <= REACH_X[1] - REACH_MARGIN + 1e-9)
                  & (y >= REACH_Y[0] + REACH_MARGIN - 1e-9) & (y <= REACH_Y[1] - REACH_MARGIN + 1e-9)
                  & (np.hypot(x, y) <= RADIAL_MAX + 1e-9))
        return inside.all(axis=1)
