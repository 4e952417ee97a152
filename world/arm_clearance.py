"""Where the arm above the hand passes over a neighbour: the surveyed underside of links 2-6.

world/arm_table.py (written by `python -m world.arm_survey`) holds, per reach distance and grasp
height, the least height of the arm above the grasp point in 2 cm steps back toward the base, in
lateral bands 4 cm wide out to 20 cm either side. A neighbour is in the arm's way where
its top rises above that underside; `arm_gap` is then the distance from its footprint to those
cells (negative: it stands under the arm). Between surveyed radii and heights the lower of the
bracketing rows counts, so the model never sees more room than the survey found.
"""

from __future__ import annotations

import bisect
import functools
import math
from collections.abc import Callable

from world.arm_table import BANDS, HEIGHTS, RADII, U_BINS, UNDERSIDE

CELL = 0.02  # each bin holds the rays up to this far either side of its centre
LOWEST = min(h for rows in UNDERSIDE.values() for row in rows for h in row)


def _bracket(values: tuple[float, ...], x: float) -> tuple[float, ...]:
    i = bisect.bisect_left(values, x)
    if i <= 0:
        return (values[0],)
    if i >= len(values):
        return (values[-1],)
    return (values[i - 1], values[i])


@functools.lru_cache(maxsize=4096)
def underside(reach_mm: int, z_mm: int) -> tuple[tuple[float, ...], ...]:
    """Per lateral band, the least arm height above the grasp point per U_BIN, for a grasp `reach_mm`
    from the base axis at height `z_mm` (the lower of the bracketing surveyed rows)."""
    r, z = reach_mm / 1000, z_mm / 1000
    rows = [UNDERSIDE[(a, b)] for a in _bracket(RADII, r) for b in _bracket(HEIGHTS, z)]
    return tuple(tuple(min(row[band][i] for row in rows) for i in range(len(U_BINS))) for band in range(len(BANDS)))


@functools.lru_cache(maxsize=16384)
def _cells(reach_mm: int, z_mm: int, rise_mm: int) -> tuple[tuple[float, float, float, float, float], ...]:
    """(u0, u1, |v| from, |v| to, lowest height) of the runs of cells lower than `rise_mm`, merged along u."""
    rows, rise = underside(reach_mm, z_mm), rise_mm / 1000
    out = []
    for k, row in enumerate(rows):
        inner = BANDS[k - 1] if k else 0.0
        start = None
        for i, h in enumerate(row + (math.inf,)):
            if h < rise and start is None:
                start = i
            elif h >= rise and start is not None:
                out.append((U_BINS[start] - CELL, U_BINS[i - 1] + CELL, inner, BANDS[k], min(row[start:i])))
                start = None
    return tuple(out)


def arm_gap(point, z: float, centre, top: float, reach_at: Callable[[float], float]) -> float | None:
    """Least distance from a neighbour (centre `centre`, up to `top`; `reach_at(level)`: how far it
    reaches from its axis above world height `level`, a bottle's neck high up) to the arm cells
    below its top, for a grasp at `point`, height `z`; None when the arm passes over it everywhere."""
    rise = top - z
    if rise <= LOWEST:
        return None
    reach = math.hypot(point[0], point[1])
    cells = _cells(int(reach * 1000), int(max(z, 0.0) * 1000), math.ceil(rise * 1000))
    if not cells:
        return None
    to_base = math.atan2(-point[1], -point[0])
    dx, dy = centre[0] - point[0], centre[1] - point[1]
    u = dx * math.cos(to_base) + dy * math.sin(to_base)
    v = abs(-dx * math.sin(to_base) + dy * math.cos(to_base))
    best = math.inf
    for u0, u1, v0, v1, low in cells:
        du = max(u0 - u, 0.0, u - u1)
        dv = max(v - v1, 0.0, v0 - v)
        best = min(best, math.hypot(du, dv) - reach_at(z + low))
    return best


__all__ = ["arm_gap", "underside"]
