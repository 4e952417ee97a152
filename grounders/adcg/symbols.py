"""The grounding symbols (paper sec. 3.1): concrete (objects, directions, relations, actions)
and abstract containers (row, column, group, tower) with their members in order.

Geometry is read in the user's frame (`world.frames`): `leftness` grows to the user's
left, `nearness` toward the user. A row's members run left to right as the user sees
it, a column's near to far, a tower's bottom to top, a group's left to right.

The two abstract spaces:
    dcg_subsets(ids) x types        every subset of >= 2 objects x every container type
                                    (the DCG baseline; O(4 * 2^N))
    adcg_containers(seed, geo)      only containers built from the objects the concrete
                                    factors expressed (paper eq. 4-5): for each type, the
                                    linked runs among the seed objects (split at a gap
                                    much wider than the rest), plus, when the phrase
                                    states a number n, every run of n inside them, and
                                    for a conjunction the group of its conjuncts' objects
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from world.frames import frame_coords
from world.scene import Scene
from world.space import (
    LINE_BREAK_FACTOR,
    LINE_BREAK_GAP,
    LINE_EXTEND_ANGLE,
    LINE_LINK_ANGLE,
    LINE_LINK_GAP,
    LINE_MAX_SKEW,
    LINE_PAIR_GAP,
    LINE_RESIDUAL,
    LINE_SKEW_JITTER,
    LINE_TOLERANCE,
    LINK_GAP,
    ON_TABLE_Z,
    PAIR_UNIT_MARGIN,
    PAIR_UNIT_SPREAD,
    SPACING_TIE,
    STACK_XY,
    TOUCH_GAP,
    TOWER_OFFSET,
    WIDE_GAP_FACTOR,
    WIDE_GAP_SLACK,
    in_side_cone,
)

CONTAINER_TYPES = ("row", "column", "tower", "group")
DIRECTIONS = ("left", "right", "front", "back", "middle", "top", "bottom")
FRAMES = ("user", "robot")
ACTIONS = ("pick", "place", "point")
# Linking distances for building containers (world/space.py, metres). Rows, columns and
# groups of the generators keep 1..3 cm between faces; separate units at least 2.5 cm
# between bounding circles, so a 3.2 cm bounding gap links members but rarely strangers.
# Rows and columns link chain neighbours in the person's view (see `_line_links`); towers
# link centres within TOWER_OFFSET footprint widths (a hand-stacked block sits off by a third).
STACK_TOLERANCE = STACK_XY
HAND_SKEW = 26.0  # degrees: the skew or bend a hand gives a line (25), and a little
STANDS_ON_DZ = 0.01  # metres: a centre this much higher than a stacked neighbour's stands on it


@dataclass(frozen=True)
class Container:
    """An abstract symbol: a container type and its member ids in the type's order."""

    type: str
    members: tuple[int, ...]

    def key(self) -> str:
        return f"{self.type}:{','.join(map(str, sorted(self.members)))}"

    def __str__(self) -> str:
        return f"{self.type}({','.join(map(str, self.members))})"


_SIDE_DIRECTION = {"left_of": "left", "right_of": "right", "front_of": "front", "behind": "back"}


class Geometry:
    """Per-scene coordinates every feature and proposal reads, computed once per scene."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.ids = [o.id for o in scene.objects]
        self.obj = {o.id: o for o in scene.objects}
        self.user = {o.id: frame_coords(o.position, "user", scene.user) for o in scene.objects}
        self.robot = {o.id: frame_coords(o.position, "robot", scene.user) for o in scene.objects}
        self.z = {o.id: o.position[2] for o in scene.objects}
        self.radius = {o.id: o.radius * (math.sqrt(2.0) if o.kind in ("block", "lego") else 1.0)
                       for o in scene.objects}
        self.half = {o.id: o.radius for o in scene.objects}  # half the footprint's width (a block's half side)
        self.bit = {oid: 1 << k for k, oid in enumerate(self.ids)}
        # on the table: a low centre, or nothing under it (a mug's or a bottle's centre stands high)
        self.on_table = {i: self.z[i] < ON_TABLE_Z or not any(
            j != i and self.z[j] < self.z[i] - STANDS_ON_DZ and self.stacked(i, j) for j in self.ids) for i in self.ids}
        self.ground_mask = sum(self.bit[i] for i in self.ids if self.on_table[i])
        # Neighbour bitmasks per container type: who could stand next to whom in one container.
        self.links = _link_masks(self)
        self.breaks: list[tuple[str, int, int]] = []  # (type, a, b): a line's link cut at a wide gap (line_gaps.py)
        _break_claimed(self)
        self.corners: list[tuple[int, tuple[int, ...], tuple[int, ...]]] = []  # (corner, row, column) of each L
        _cut_corners(self)
        self._sizes: dict[str, list[int]] | None = None
        self._bands: dict[str, list[tuple[int, ...]]] = {}

    def spread_bands(self, ctype: str) -> list[tuple[int, ...]]:
        """Lines of things set out apart on the table (a row of mugs and cans along the back, a hand
        between each): three or more that share one band across the person's view (a row) or
        toward them (a column) and pass `_spread_line`; computed once per type."""
        if ctype not in self._bands:
            axis = 1 if ctype == "row" else 0  # a row's members share their nearness
            # things standing alone: a tower's blocks and a linked line's members are those structures' own
            # (a band across three structures is no line)
            alone = [i for i in self.ids if not (self.links["tower"][i] | self.links["row"][i] | self.links["column"][i])]
            found: dict[frozenset, tuple[int, ...]] = {}
            for a in alone:
                band = [i for i in alone if abs(self.user[i][axis] - self.user[a][axis]) <= SPREAD_BAND]
                line = _spread_line(self, ctype, band) if len(band) >= SPREAD_LINE_MIN else None
                if line is not None and not any(self.links[ctype][p] & self.bit[q] for p, q in zip(line, line[1:])):
                    found.setdefault(frozenset(line), line)
            self._bands[ctype] = list(found.values())
        return self._bands[ctype]

    def well_formed(self, ctype: str) -> list[Container]:
        """Every container of the type that the scene's objects form and a person would call one
        (a row or column that lines up with no wide gap; computed once): what "the long row",
        "the short tower" and "the touching row" compare against."""
        if self._sizes is None:
            self._sizes = {}
            for c in adcg_containers(self.ids, self):
                if self.well_formed_one(c):
                    self._sizes.setdefault(c.type, []).append(c)
        return self._sizes.get(ctype, [])

    def well_formed_one(self, c: Container) -> bool:
        """A structure a person would name: a line that lines up with no wide gap; two blocks farther
        apart than LINE_PAIR_GAP, or two corners of a clump, are no "short row"."""
        if c.type in ("row", "column") and len(c.members) == 2 and (
                self.face_gap(*c.members) > LINE_PAIR_GAP or self._in_cluster(c.members)):
            return False
        return c.type not in ("row", "column") or (line_fit(self, c.type, c.members) and regular(self, c.members))

    def _in_cluster(self, pair: Sequence[int]) -> bool:
        """Whether a third object on the table stands as close to the pair as a group member would: two
        blocks of a triangle of three are a corner of that clump, no "short row"."""
        near = (self.links["group"][pair[0]] | self.links["group"][pair[1]]) & self.ground_mask & ~self.mask(pair)
        return bool(near)

    def spacing(self, c: Container) -> float:
        """A container's typical room between members (metres): the median face gap between line
        neighbours, each group member's to its nearest, a tower's centre offsets (0 when touching)."""
        m = c.members
        if len(m) < 2:
            return 0.0
        if c.type == "group":
            gaps = sorted(min(self.face_gap(a, b) for b in m if b != a) for a in m)
        elif c.type == "tower":
            gaps = sorted(math.dist(self.obj[a].position[:2], self.obj[b].position[:2]) for a, b in zip(m, m[1:]))
        else:
            gaps = sorted(self.face_gap(a, b) for a, b in zip(m, m[1:]))
        return max(0.0, gaps[len(gaps) // 2])

    def extreme(self, scale: str, c: Container, types: Sequence[str] = ()) -> bool:
        """Whether `c` is the extreme among the containers of `types` (default: its own type) on a
        size word's scale: long / short (most / fewest members) or tight / loose (least / most room
        between members, within SPACING_TIE). "The long line" compares rows and columns alike."""
        if not self.well_formed_one(c):
            return False
        others = [x for t in (types or (c.type,)) for x in self.well_formed(t)] + [c]
        if scale in ("long", "short"):
            sizes = [len(x.members) for x in others]
            return len(c.members) == (max(sizes) if scale == "long" else min(sizes))
        room = [self.spacing(x) for x in others]
        mine = self.spacing(c)
        return mine <= min(room) + SPACING_TIE if scale == "tight" else mine >= max(room) - SPACING_TIE

    def mask(self, ids) -> int:
        return sum(self.bit[i] for i in ids)

    def connected(self, ctype: str, ids: Sequence[int]) -> bool:
        """True when the members form one chain under the type's linking (no holes), or a line of
        things set out apart (`_spread_line`: "the line of three mugs along the back")."""
        if ctype in ("row", "column") and len(ids) >= SPREAD_LINE_MIN and _spread_line(self, ctype, ids) is not None:
            return True
        members = self.mask(ids)
        seen = frontier = self.bit[ids[0]]
        while frontier:
            grow = 0
            for i in ids:
                if frontier & self.bit[i]:
                    grow |= self.links[ctype][i]
            frontier = grow & members & ~seen
            seen |= frontier
        return seen == members

    def extendable(self, ctype: str, ids: Sequence[int]) -> bool:
        """True when an object outside the container would link to it (it is not maximal)."""
        members = self.mask(ids)
        reach = 0
        for i in ids:
            reach |= self.links[ctype][i]
        pool = reach & ~members
        outside = pool & self.ground_mask if ctype != "tower" else pool
        if not outside or ctype not in ("row", "column") or len(ids) < 2:
            return bool(outside)
        # A row's neighbour across a gap much wider than the row's own spacing starts another row:
        # two rows of five end to end are two rows, each complete.
        ordered = self.order(ctype, ids)
        typical = _median_gap(self, ordered)
        return any(not _wide(min(self.face_gap(j, i) for i in ids), typical) for j in _members(self, outside))

    def coord(self, oid: int, direction: str, frame: str = "user") -> float:
        """How far object `oid` lies toward `direction` (larger = more so)."""
        left, near = (self.robot if frame == "robot" else self.user)[oid]
        if direction == "left":
            return left
        if direction == "right":
            return -left
        if direction == "front":
            return near
        if direction == "back":
            return -near
        if direction == "top":
            return self.z[oid]
        if direction == "bottom":
            return -self.z[oid]
        return 0.0

    def in_cone(self, oid: int, landmark: int, direction: str) -> bool:
        """Whether `oid` stands in the cone toward `direction` (left / right / front / back) of `landmark`
        in the person's view: straight behind it, not behind and off to one side (space.in_side_cone)."""
        across = {"left": "front", "right": "front", "front": "left", "back": "left"}[direction]
        return in_side_cone(self.coord(oid, direction) - self.coord(landmark, direction),
                                  self.coord(oid, across) - self.coord(landmark, across))

    def side_rank(self, oid: int, landmark_ids, relation: str) -> tuple[bool, float]:
        """How plainly `oid` is `relation` ('behind', 'left_of', ...) of a landmark, smaller first: objects
        outside that side's cone of every member after those inside it (space.SIDE_CONE), then by the gap
        plus the sideways offset ("the one behind the mug" is the one straight behind it, not the nearest
        one a little behind and well to the left). Any other relation ranks by the gap alone."""
        d = _SIDE_DIRECTION.get(relation)
        if d is None:
            return False, min(self.gap(oid, L) for L in landmark_ids)
        across = "front" if d in ("left", "right") else "left"
        return (not any(self.in_cone(oid, L, d) for L in landmark_ids),
                min(self.gap(oid, L) + abs(self.coord(oid, across) - self.coord(L, across)) for L in landmark_ids))

    def gap(self, a: int, b: int) -> float:
        """Distance between the two bounding circles on the table (negative when stacked)."""
        pa, pb = self.obj[a].position, self.obj[b].position
        return math.hypot(pa[0] - pb[0], pa[1] - pb[1]) - self.radius[a] - self.radius[b]

    def face_gap(self, a: int, b: int) -> float:
        """Distance between the two footprints' faces along the line joining them (0 when touching)."""
        pa, pb = self.obj[a].position, self.obj[b].position
        return math.hypot(pa[0] - pb[0], pa[1] - pb[1]) - self.half[a] - self.half[b]

    def stacked(self, a: int, b: int) -> bool:
        """One on the other: centres within TOWER_OFFSET of the narrower footprint's width (or STACK_XY)."""
        pa, pb = self.obj[a].position, self.obj[b].position
        return math.hypot(pa[0] - pb[0], pa[1] - pb[1]) < _stack_limit(self.half[a], self.half[b])

    def order(self, ctype: str, ids: Sequence[int]) -> tuple[int, ...]:
        """Members in the container type's own order."""
        if ctype == "column":
            return tuple(sorted(ids, key=lambda i: -self.user[i][1]))
        if ctype == "tower":
            return tuple(sorted(ids, key=lambda i: self.z[i]))
        return tuple(sorted(ids, key=lambda i: -self.user[i][0]))


def _stack_limit(half_a: float, half_b: float) -> float:
    return max(STACK_TOLERANCE, TOWER_OFFSET * 2.0 * min(half_a, half_b))


def _line_links(uv: np.ndarray, dist: np.ndarray, candidate: np.ndarray, axis: int) -> np.ndarray:
    """Chain neighbours along `axis` (0: across the person's view, a row; 1: toward them, a column).

    Each object's candidate neighbours lie within LINE_LINK_ANGLE of the axis; of those, its
    nearest on either side. Two objects link when each is the other's nearest on its side, so a
    line is a chain (a wavy line stays one line, and a stray beside it joins no member).
    """
    n = len(uv)
    d = uv[None, :, :] - uv[:, None, :]  # (N, N, 2) from a to b
    along, across = d[..., axis], np.abs(d[..., 1 - axis])
    cone = candidate & (across < np.abs(along) * math.tan(math.radians(LINE_LINK_ANGLE)))
    links = np.zeros((n, n), dtype=bool)
    for sign in (1.0, -1.0):
        side = cone & (sign * along > 0)
        masked = np.where(side, dist, np.inf)  # (N, N)
        nearest = masked.argmin(axis=1)
        has = np.isfinite(masked.min(axis=1))
        rows = np.flatnonzero(has)
        links[rows, nearest[rows]] = True
    return links & links.T


def _chains(links: np.ndarray) -> list[list[int]]:
    """The connected components of a symmetric link matrix, as index lists."""
    n, seen, out = len(links), set(), []
    for a in range(n):
        if a in seen:
            continue
        comp, todo = [], [a]
        seen.add(a)
        while todo:
            b = todo.pop()
            comp.append(b)
            for c in np.flatnonzero(links[b]):
                if int(c) not in seen:
                    seen.add(int(c))
                    todo.append(int(c))
        out.append(comp)
    return out


def _extend_chains(uv: np.ndarray, dist: np.ndarray, candidate: np.ndarray, links: np.ndarray,
                   axis: int) -> np.ndarray:
    """Join a line's end to the next object (or line) that continues it past LINE_LINK_ANGLE.

    A hand-laid line skewed 25 degrees with its blocks a quarter spacing off it either way has steps
    up to about 50 degrees off the axis, which `_line_links` leaves unlinked. Here an end of a chain
    of two or more links to the nearest object beyond it within LINE_EXTEND_ANGLE when that object is
    alone or the end of a chain that runs on the same way, and the joined members still fit one line
    of the type (`_fits_line`); mutual, nearest pairs first, until nothing joins.
    """
    links = links.copy()
    tan = math.tan(math.radians(LINE_EXTEND_ANGLE))
    while True:
        comp_of = {}
        chains = _chains(links)
        for k, comp in enumerate(chains):
            for i in comp:
                comp_of[i] = k
        degree = links.sum(axis=1)
        best: dict[int, tuple[float, int]] = {}
        for comp in chains:
            if len(comp) < 2:
                continue
            pts = uv[comp]
            centre = pts.mean(axis=0)
            for e in comp:
                if degree[e] != 1:
                    continue
                out = uv[e] - centre  # from the chain toward its end e
                for f in np.flatnonzero(candidate[e]):
                    f = int(f)
                    if comp_of[f] == comp_of[e] or degree[f] > 1:
                        continue
                    step = uv[f] - uv[e]
                    if step @ out <= 0 or abs(step[1 - axis]) > abs(step[axis]) * tan:
                        continue
                    other = chains[comp_of[f]]
                    if len(other) > 1 and (uv[other].mean(axis=0) - uv[f]) @ step <= 0:
                        continue  # f's own chain runs back over this one
                    if not _fits_line(uv[comp + other], axis):
                        continue
                    for a, b in ((e, f), (f, e)):
                        if a not in best or dist[a, b] < best[a][0]:
                            best[a] = (float(dist[a, b]), b)
        # an end takes its nearest joiner; a lone object asked by two ends goes to the nearer
        pairs = sorted({(d, min(a, b), max(a, b)) for a, (d, b) in best.items() if best.get(b, (0, -1))[1] == a})
        if not pairs:
            return links
        _, a, b = pairs[0]
        links[a, b] = links[b, a] = True


def _link_masks(geo: Geometry) -> dict[str, dict[int, int]]:
    """Every pair's link at once (numpy), as one neighbour bitmask per object and type."""
    n = len(geo.ids)
    if n == 0:
        return {t: {} for t in CONTAINER_TYPES}
    xy = np.array([geo.obj[i].position[:2] for i in geo.ids])  # (N, 2)
    uv = np.array([geo.user[i] for i in geo.ids])  # (N, 2) leftness, nearness
    r = np.array([geo.radius[i] for i in geo.ids])  # (N,)
    half = np.array([geo.half[i] for i in geo.ids])  # (N,)
    on_table = np.array([geo.on_table[i] for i in geo.ids])  # (N,)
    dist = np.linalg.norm(xy[:, None, :] - xy[None, :, :], axis=-1)  # (N, N)
    gap = dist - r[:, None] - r[None, :]
    limit = np.maximum(STACK_TOLERANCE, TOWER_OFFSET * 2.0 * np.minimum(half[:, None], half[None, :]))
    stacked = dist < limit
    off_diag = ~np.eye(n, dtype=bool)
    line_pool = ~stacked & off_diag & (gap <= LINE_LINK_GAP) & on_table[:, None] & on_table[None, :]
    table = {
        "tower": stacked & off_diag,
        "row": _extend_chains(uv, dist, line_pool, _line_links(uv, dist, line_pool, 0), 0),
        "column": _extend_chains(uv, dist, line_pool, _line_links(uv, dist, line_pool, 1), 1),
        "group": ~stacked & (gap <= LINK_GAP),
    }
    # Row a of a boolean matrix as an int whose bit b is set when a links to b (geo.bit order).
    return {t: {geo.ids[a]: int.from_bytes(np.packbits(m[a], bitorder="little").tobytes(), "little")
                for a in range(n)} for t, m in table.items()}


def _break_claimed(geo: Geometry) -> None:
    """A line's link across a gap that parts two structures: at least LINE_BREAK_GAP between faces and
    LINE_BREAK_FACTOR times every narrower gap in the line, with a structure on either side of it (a
    run of two or more set closer, a tower's base, a member of a line of three or more the other way).
    Structures set a hand apart stay apart; a lone block past one wide gap stays the line's ("the one
    alone after the gap"), a line with one wider gap is one line, and so is a line spread evenly wide
    (no narrower gaps). Cuts `geo.links`."""
    ground = [i for i in geo.ids if geo.on_table[i]]
    other = {"row": "column", "column": "row"}
    across = {t: {i: len(c) for c in _components(geo, t, ground) for i in c} for t in other}
    for ctype in ("row", "column"):
        for comp in _components(geo, ctype, ground):
            if len(comp) < 3:
                continue
            members = geo.order(ctype, comp)
            gaps = [geo.face_gap(a, b) for a, b in zip(members, members[1:])]
            inner = [g for g in gaps if g < LINE_BREAK_GAP]
            if not inner:
                continue
            wide = [k for k, g in enumerate(gaps) if g >= LINE_BREAK_GAP and g >= LINE_BREAK_FACTOR * max(inner)]
            bounds = [0] + [k + 1 for k in wide] + [len(members)]
            runs = [members[a:b] for a, b in zip(bounds, bounds[1:])]  # the runs between wide gaps

            claims = across[other[ctype]]
            for j, k in enumerate(wide):
                a, b = members[k], members[k + 1]
                if _stands(geo, runs[j], a, claims) and _stands(geo, runs[j + 1], b, claims):
                    geo.breaks.append((ctype, a, b))
                    geo.links[ctype][a] &= ~geo.bit[b]
                    geo.links[ctype][b] &= ~geo.bit[a]


def _stands(geo: Geometry, run: Sequence[int], end: int, claims: dict[int, int]) -> bool:
    """Whether a run beside a wide gap is a structure of its own: two or more, or its one block is a
    tower's base or in a line of three or more the other way (`claims`: each object's line size)."""
    return len(run) >= 2 or bool(geo.links["tower"][end]) or claims.get(end, 0) >= 3


CORNER_SPACING_LEAD = 0.008  # metres: a corner block's gap fits one line's own spacing this much better
CORNER_OFF_LEAD = 0.01  # metres: a corner block lies this much closer to one line's run than to the other's


def _cut_corners(geo: Geometry) -> None:
    """A row meeting a column at a corner (an L, not a grid's corner): the block at the corner is an end
    of both chains, and goes to the one it belongs to as a person sees it, so the other no longer takes
    in its neighbour's end block. It belongs to the line whose colour it shares (each line one colour),
    else the one it lines up with better (CORNER_OFF_LEAD), else the one whose spacing its gap keeps
    (CORNER_SPACING_LEAD); otherwise to both. Cuts that one link in `geo.links`."""
    geo.corners = []
    ground = [i for i in geo.ids if geo.on_table[i] and not geo.links["tower"][i]]
    if len(ground) < 5:
        return
    rows = [geo.order("row", c) for c in _components(geo, "row", ground) if len(c) >= 3]
    cols = [geo.order("column", c) for c in _components(geo, "column", ground) if len(c) >= 3]
    for row in rows:
        for col in cols:
            for corner in {row[0], row[-1]} & {col[0], col[-1]}:
                r_run = row[1:] if row[0] == corner else row[-2::-1]  # from the corner's neighbour outward
                c_run = col[1:] if col[0] == corner else col[-2::-1]
                if _grid_corner(geo, corner, r_run[0], c_run[0], {*row, *col}):
                    continue
                geo.corners.append((corner, row, col))
                owner = _corner_owner(geo, corner, r_run, c_run)
                if owner is None:
                    continue
                ctype, lost = ("column", c_run[0]) if owner == "row" else ("row", r_run[0])
                geo.links[ctype][corner] &= ~geo.bit[lost]
                geo.links[ctype][lost] &= ~geo.bit[corner]


def _grid_corner(geo: Geometry, corner: int, r_next: int, c_next: int, lines: set[int]) -> bool:
    """Whether something outside both lines stands where a grid would have its next block (the row's
    and the column's neighbours' fourth corner): then the corner block is the grid's, in both lines.
    (A member of either line standing there is the line's own, unevenly spaced by hand.)"""
    p = np.array(geo.obj[r_next].position[:2]) + np.array(geo.obj[c_next].position[:2]) - np.array(
        geo.obj[corner].position[:2])
    reach = 2.0 * geo.half[corner]
    return any(math.dist(geo.obj[i].position[:2], p) < reach for i in geo.ids if i not in lines)


def _off_run(geo: Geometry, corner: int, run: Sequence[int]) -> float:
    """How far the corner's centre lies off the line through its run's first two members (metres)."""
    a, b, c = (np.array(geo.user[i]) for i in (run[0], run[1], corner))
    d = (b - a) / max(1e-9, float(np.linalg.norm(b - a)))
    return float(abs(d[0] * (c - a)[1] - d[1] * (c - a)[0]))


def _corner_owner(geo: Geometry, corner: int, r_run: Sequence[int], c_run: Sequence[int]) -> str | None:
    """'row', 'column' or None (both): which line the corner block belongs to (see `_cut_corners`)."""
    colour = {t: {geo.obj[i].color for i in run} for t, run in (("row", r_run), ("column", c_run))}
    mine = geo.obj[corner].color
    if all(len(c) == 1 for c in colour.values()) and colour["row"] != colour["column"]:
        return next((t for t, c in colour.items() if mine in c), None)
    off = {"row": _off_run(geo, corner, r_run), "column": _off_run(geo, corner, c_run)}
    if abs(off["row"] - off["column"]) >= CORNER_OFF_LEAD:
        return min(off, key=off.get)
    fit = {}
    for t, run in (("row", r_run), ("column", c_run)):
        gaps = sorted(geo.face_gap(a, b) for a, b in zip(run, run[1:]))
        fit[t] = abs(geo.face_gap(corner, run[0]) - gaps[len(gaps) // 2])
    if abs(fit["row"] - fit["column"]) >= CORNER_SPACING_LEAD:
        return min(fit, key=fit.get)
    return None


def _members(geo: Geometry, mask: int) -> list[int]:
    return [i for i in geo.ids if geo.bit[i] & mask] if mask else []


def _components(geo: Geometry, ctype: str, ids: Sequence[int]) -> list[list[int]]:
    """Connected components of `ids` under the type's linking (bitmask flood fill)."""
    pool = geo.mask(ids)
    links = geo.links[ctype]
    by_bit = {geo.bit[i]: i for i in ids}
    out, left = [], pool
    while left:
        start = left & -left
        seen = frontier = start
        while frontier:
            grow = 0
            f = frontier
            while f:
                low = f & -f
                grow |= links[by_bit[low]]
                f ^= low
            frontier = grow & pool & ~seen
            seen |= frontier
        left &= ~seen
        members = [i for i in ids if geo.bit[i] & seen]
        if len(members) >= 2:
            out.append(members)
    return out


def linked_components(geo: Geometry, ctype: str, ids: Sequence[int]) -> list[list[int]]:
    """The chains of two or more of `ids` that the type's links join (what a container is built from)."""
    return _components(geo, ctype, ids)


def adcg_containers(seed: Sequence[int], geo: Geometry, number: int | None = None,
                    whole: bool = False) -> list[Container]:
    """The reduced abstract space of eq. 5: containers built only from the seed objects.

    `whole` adds the group of exactly the seed objects, linked or not: what a conjunction
    ("the red block and the blue block") names.
    """
    out: dict[tuple, Container] = {}
    if whole and len(seed) >= 2:
        out[("group", frozenset(seed))] = Container("group", geo.order("group", seed))
    seed_mask = geo.mask(seed)
    ground_level = [i for i in seed if not any(geo.z[j] < geo.z[i] for j in _members(geo, geo.links["tower"][i] & seed_mask))]
    for ctype in CONTAINER_TYPES:
        pool = list(seed) if ctype == "tower" else ground_level
        for comp in _components(geo, ctype, pool):
            members = geo.order(ctype, comp)
            runs = [members] + (_split_at_wide_gap(geo, members) if ctype in ("row", "column") else [])
            if number and 2 <= number < len(members) and ctype != "group":
                runs += [members[i:i + number] for i in range(len(members) - number + 1)]
            for run in runs:
                c = Container(ctype, run)
                out.setdefault((ctype, frozenset(run)), c)
    for c in spread_lines(ground_level, geo):
        out.setdefault((c.type, frozenset(c.members)), c)
    ground = set(ground_level)
    for ctype in ("row", "column"):
        for members in geo.spread_bands(ctype):
            if ground.issuperset(members):
                out.setdefault((ctype, frozenset(members)), Container(ctype, members))
    return list(out.values())


def pair_units(geo: Geometry, members: Sequence[int]) -> list[tuple[int, int]]:
    """The pairs a line is laid in, as a person sees them: two neighbours closer to each other than
    to the members either side of them ("the purple row is two pairs", "the right block of the left
    pair"): touching, with both gaps beside them PAIR_UNIT_MARGIN wider, or PAIR_UNIT_SPREAD closer
    than both (a hand's 1-2 cm jitter in an evenly spaced row makes no pairs). `members` in line order."""
    gaps = [geo.face_gap(a, b) for a, b in zip(members, members[1:])]
    out = []
    for k, inner in enumerate(gaps):
        beside = gaps[max(0, k - 1):k] + gaps[k + 1:k + 2]
        wider = PAIR_UNIT_MARGIN if inner <= TOUCH_GAP else PAIR_UNIT_SPREAD
        if beside and inner <= LINE_PAIR_GAP and all(g >= inner + wider for g in beside):
            out.append((members[k], members[k + 1]))
    return out


def spread_lines(ids: Sequence[int], geo: Geometry) -> list[Container]:
    """The row or column `ids` form when they line up but stand too far apart to link (none or one):
    none where two of them are linked neighbours (that line is built from its links) or stand in a tower."""
    if any(geo.links["tower"][i] for i in ids):
        return []
    found = ((t, _spread_line(geo, t, ids)) for t in ("row", "column"))
    return [Container(t, m) for t, m in found if m is not None
            and not any(geo.links[t][p] & geo.bit[q] for p, q in zip(m, m[1:]))]


SPREAD_LINE_STEP = 0.2  # metres between centres: a line of mugs set out along an edge, each a hand's width apart
SPREAD_LINE_MIN = 3  # two far-apart things are two things, not a line
SPREAD_BAND = 0.03  # metres: things set out along one edge by hand stay this close to one line across it


def _spread_line(geo: Geometry, ctype: str, seed: Sequence[int]) -> tuple[int, ...] | None:
    """The seed objects as one line of the type when they line up but stand too far apart to link
    ("a line of three mugs along the far edge", the mugs a hand's width apart), else None."""
    if len(seed) < SPREAD_LINE_MIN or len(seed) > 8:
        return None
    members = geo.order(ctype, seed)
    steps = [math.dist(geo.obj[a].position[:2], geo.obj[b].position[:2]) for a, b in zip(members, members[1:])]
    if max(steps) > SPREAD_LINE_STEP or not line_fit(geo, ctype, members) or not regular(geo, members):
        return None
    return members


def _wide(gap: float, typical: float) -> bool:
    """Whether face gap `gap` is much wider than a line's `typical` one: a break between two lines."""
    return gap >= WIDE_GAP_SLACK + WIDE_GAP_FACTOR * max(0.0, typical)


def _median_gap(geo: Geometry, members: Sequence[int]) -> float:
    """The lower median of the face gaps between consecutive members."""
    gaps = sorted(geo.face_gap(a, b) for a, b in zip(members, members[1:]))
    return gaps[len(gaps) // 2 - (len(gaps) % 2 == 0)]


def _split_at_wide_gap(geo: Geometry, members: tuple[int, ...]) -> list[tuple[int, ...]]:
    """The runs either side of a gap much wider than the rest (a stray that lined up), split again
    while one is left: a row of five with two tower bases lined up past its end is the row of five."""
    if len(members) < 3:
        return []
    gaps = [geo.face_gap(a, b) for a, b in zip(members, members[1:])]
    k = max(range(len(gaps)), key=gaps.__getitem__)
    rest = sorted(gaps[:k] + gaps[k + 1:])
    if not _wide(gaps[k], rest[len(rest) // 2]):
        return []
    runs = [run for run in (members[:k + 1], members[k + 1:]) if len(run) >= 2]
    return runs + [part for run in runs for part in _split_at_wide_gap(geo, run)]


def regular(geo: Geometry, members: tuple[int, ...]) -> bool:
    """No gap along the line much wider than the typical one."""
    gaps = sorted(geo.face_gap(a, b) for a, b in zip(members, members[1:]))
    return len(gaps) < 2 or not _wide(gaps[-1], _median_gap(geo, members))


def line_fit(geo: Geometry, ctype: str, members: Sequence[int]) -> bool:
    """Whether the members lie along one line of the type's direction in the person's view.

    Fits a line through the (leftness, nearness) centres (PCA: the principal axis of their
    scatter) and asks that it run within the skew a hand leaves (`_max_skew`) of across the
    view (a row) or of toward-and-away (a column), with every centre within LINE_TOLERANCE plus
    LINE_RESIDUAL typical spacings of it: a skewed, bent or wavy hand-laid line passes, a blob does not.
    """
    return _fits_line(np.array([geo.user[i] for i in members]), 0 if ctype == "row" else 1)


def _max_skew(n: int) -> float:
    """Degrees a fitted line of `n` members may run off its axis: LINE_MAX_SKEW, or for a short line
    the hand's 25 degrees plus the turn two neighbours a quarter spacing off either way give its fit."""
    if n < 3:
        return LINE_MAX_SKEW
    return max(LINE_MAX_SKEW, HAND_SKEW + math.degrees(math.atan(LINE_SKEW_JITTER / (n - 1))))


def _fits_line(pts: np.ndarray, axis: int) -> bool:
    """`line_fit` on (M, 2) user-frame centres along `axis` (0: a row, 1: a column)."""
    centred = pts - pts.mean(axis=0)
    _, _, vt = np.linalg.svd(centred, full_matrices=False)
    direction = vt[0]  # (2,) unit principal axis
    if abs(float(direction[axis])) < math.cos(math.radians(_max_skew(len(pts)))):
        return False
    if len(pts) < 3:
        return True
    ordered = pts[np.argsort(centred @ direction)]
    spacing = float(np.median(np.linalg.norm(np.diff(ordered, axis=0), axis=1)))
    residual = np.abs(centred @ np.array([-direction[1], direction[0]]))  # (M,)
    return float(residual.max()) <= LINE_TOLERANCE + LINE_RESIDUAL * spacing


def dcg_subsets(ids: Sequence[int]) -> Iterator[tuple[int, ...]]:
    """Every subset of two or more ids, smallest first (the DCG baseline's space)."""
    for size in range(2, len(ids) + 1):
        yield from itertools.combinations(ids, size)


def dcg_space_size(n_objects: int) -> int:
    """|containers| in the DCG space: 4 types x (2^N - N - 1) subsets."""
    return len(CONTAINER_TYPES) * (2 ** n_objects - n_objects - 1)


def recorded_containers(scene: Scene) -> list[Container]:
    """The generator's true structures as containers (for the corpus and tests)."""
    geo = Geometry(scene)
    return [Container(t, geo.order(t, ids)) for t, groups in scene.structures.items() for ids in groups
            if len(ids) >= 2]


__all__ = ["regular", "line_fit", "pair_units", "linked_components", "CONTAINER_TYPES", "DIRECTIONS", "FRAMES", "ACTIONS", "Container", "Geometry", "adcg_containers", "spread_lines",
           "dcg_subsets", "dcg_space_size", "recorded_containers"]
