"""Features of a pair of objects: a conjunction ("the red block and the blue block") and the
relation "between" that takes such a pair as its landmark.

A conjunction grounds to one abstract symbol, the group of its conjuncts' objects; its
concrete correspondences are those objects (eq. 4's seed). "between A and B" is geometry
on the table: the object's projection on the segment from A to B falls inside it
(`BETWEEN_INSIDE`), and its distance to the segment, in units of the pair's spacing, is
small. For a plural or a container landmark ("between the two mugs") the two members
farthest apart are the pair. Both functions fill the `{feature: value}` dicts of
`features.object_features`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from grounders.adcg.symbols import Geometry
from world.space import BETWEEN_INSIDE, BETWEEN_NEAR, BETWEEN_SCALE, BETWEEN_TIE


def conjunct_features(members: Sequence[int], geo: Geometry) -> dict[int, dict[str, float]]:
    """A conjunction's concrete correspondences: the objects its conjuncts grounded to (the
    seed of the pair it names), whatever their words were."""
    chosen = set(members)
    return {i: {"o:bias": 1.0, "o:conj": 1.0, ("o:conj_member" if i in chosen else "o:conj_other"): 1.0}
            for i in geo.ids}


def pair_ends(geo: Geometry, ids: Sequence[int]) -> tuple[int, int] | None:
    """The two members farthest apart: a pair's own two, a row's ends; None for fewer than two."""
    if len(ids) < 2:
        return None
    pairs = [(a, b) for k, a in enumerate(ids) for b in ids[k + 1:]]
    return max(pairs, key=lambda ab: math.dist(geo.obj[ab[0]].position[:2], geo.obj[ab[1]].position[:2]))


def between_geometry(geo: Geometry, oid: int, a: int, b: int) -> tuple[float, float]:
    """(t, r) of object `oid` against the segment from `a` to `b` on the table: t its
    projection (0 at a, 1 at b), r its distance to the segment over the segment's length."""
    (ax, ay), (bx, by) = geo.obj[a].position[:2], geo.obj[b].position[:2]
    px, py = geo.obj[oid].position[:2]
    dx, dy = bx - ax, by - ay
    length2 = max(dx * dx + dy * dy, 1e-9)
    t = ((px - ax) * dx + (py - ay) * dy) / length2
    tc = min(1.0, max(0.0, t))
    return t, math.hypot(px - ax - tc * dx, py - ay - tc * dy) / math.sqrt(length2)


def between_features(out: dict[int, dict[str, float]], pair: Sequence[int], pool: Sequence[int],
                     geo: Geometry) -> None:
    """'between A and B' for every object of `pool`: closeness to the segment, whether its
    projection falls inside, and which are the best (the nearest, to within a centimetre,
    so two equally good objects stay equally probable)."""
    ends = pair_ends(geo, pair)
    if ends is None:
        return
    length = math.dist(geo.obj[ends[0]].position[:2], geo.obj[ends[1]].position[:2])
    inside = []
    for i in pool:
        if i in pair or i not in out:
            continue
        t, r = between_geometry(geo, i, *ends)
        out[i]["o:btw_close"] = math.exp(-r / BETWEEN_SCALE)
        if BETWEEN_INSIDE[0] <= t <= BETWEEN_INSIDE[1]:
            out[i]["o:btw_inside"] = 1.0
            inside.append((r, i))
    inside.sort()
    for r, i in inside:
        if r < BETWEEN_NEAR:
            out[i]["o:lm_sat"] = 1.0  # shared with the other relations: "satisfies the relation"
        if r <= inside[0][0] + BETWEEN_TIE / max(length, 1e-6):
            out[i]["o:btw_best"] = 1.0


__all__ = ["BETWEEN_INSIDE", "BETWEEN_SCALE", "BETWEEN_TIE", "BETWEEN_NEAR", "conjunct_features", "pair_ends",
           "between_geometry", "between_features"]
