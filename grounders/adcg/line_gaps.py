"""The gap in a hand-laid line: where a row or column's spacing is clearly wider once, and the runs
either side of it ("the two past the gap", "the one right by the gap", "the lone block beyond the break").

A line here is a row or column as the person sees it across its gap: the links symbols.py keeps, plus
the ones `_break_claimed` cut at a wide gap (`Geometry.breaks`: there the runs are two structures, but
"the gap in the back row" is still the room between them), plus one object standing alone past a run's
end, in line with it, a little too far to link (GAP_REACH). A line has a gap when its widest face gap
is at least GAP_MIN, GAP_FACTOR times the next widest and GAP_LEAD wider than it: one gap a person
points at, not a line spread unevenly all along.

    gapped_lines(geo) -> [GappedLine(type, members in the line's order, k)]   the gap lies after members[k]
"""

from __future__ import annotations

from dataclasses import dataclass

from grounders.adcg.symbols import Geometry, adcg_containers, line_fit, linked_components

GAP_MIN = 0.02  # metres between faces: narrower is blocks set a little apart, not a gap
GAP_FACTOR = 2.0  # the gap is this many times the next widest in the line
GAP_LEAD = 0.015  # metres: and this much wider than it
GAP_REACH = 0.14  # metres between faces: a lone block this far past a run's end, in line with it, is past its gap


@dataclass(frozen=True)
class GappedLine:
    """A row or column with one clear gap after `members[k]` (members in the type's order:
    a row left to right, a column near to far, in the person's view)."""

    type: str
    members: tuple[int, ...]
    k: int

    @property
    def before(self) -> tuple[int, ...]:
        """The run up to the gap (a row's left part, a column's near part)."""
        return self.members[:self.k + 1]

    @property
    def after(self) -> tuple[int, ...]:
        """The run past the gap (a row's right part, a column's far part)."""
        return self.members[self.k + 1:]

    @property
    def bordering(self) -> tuple[int, int]:
        """The two members either side of the gap."""
        return self.members[self.k], self.members[self.k + 1]


def gap_index(geo: Geometry, members: tuple[int, ...]) -> int | None:
    """Where the clear gap of the ordered line lies (after members[k]), or None."""
    if len(members) < 2:
        return None
    gaps = [geo.face_gap(a, b) for a, b in zip(members, members[1:])]
    k = max(range(len(gaps)), key=gaps.__getitem__)
    rest = max(gaps[:k] + gaps[k + 1:], default=0.0)
    if gaps[k] < GAP_MIN or gaps[k] < GAP_FACTOR * rest or gaps[k] - rest < GAP_LEAD:
        return None
    return k


def _joined(geo: Geometry, ctype: str, ground: list[int]) -> list[list[int]]:
    """The type's linked components with the links cut at wide gaps joined again."""
    parts = [set(c) for c in linked_components(geo, ctype, ground)]
    for t, a, b in geo.breaks:
        if t != ctype:
            continue
        pa = next((p for p in parts if a in p), {a})
        pb = next((p for p in parts if b in p), {b})
        parts = [p for p in parts if p is not pa and p is not pb] + [pa | pb]
    return [sorted(p) for p in parts]


def _across(geo: Geometry, ctype: str, members: tuple[int, ...], parts: dict[int, tuple[int, ...]],
            free: set[int]) -> list[tuple[int, ...]]:
    """The line joined past either end to what lines up with it a little too far to link (within
    GAP_REACH): a lone object, or the end of another line of the type."""
    out = []
    for end in (members[0], members[-1]):
        near = [j for j in set(parts) | free if j not in members and geo.face_gap(end, j) <= GAP_REACH]
        for j in sorted(near, key=lambda j: geo.face_gap(end, j)):
            other = parts.get(j, (j,))
            if j not in (other[0], other[-1]):
                continue
            line = geo.order(ctype, (*members, *other))
            if line.index(end) + (1 if end == members[-1] else -1) not in range(len(line)) or \
                    line[line.index(end) + (1 if line.index(end) < line.index(j) else -1)] != j:
                continue
            if line_fit(geo, ctype, line):
                out.append(line)
                break
    return out


def gapped_lines(geo: Geometry) -> list[GappedLine]:
    """Every row and column of the scene with one clear gap, whole across it; of lines sharing a gap,
    the shortest (a line and the same line with a stray past its end are one line's gap)."""
    ground = [i for i in geo.ids if geo.on_table[i]]
    in_structure = {i for t in ("row", "column", "tower") for c in linked_components(geo, t, ground) for i in c}
    free = {i for i in ground if i not in in_structure}
    found: dict[tuple[str, int, int], GappedLine] = {}
    for ctype in ("row", "column"):
        base = {tuple(c.members) for c in adcg_containers(ground, geo) if c.type == ctype}
        base |= {geo.order(ctype, c) for c in _joined(geo, ctype, ground)}
        base = {c for c in base if line_fit(geo, ctype, c)}
        parts = {i: c for c in sorted(base, key=len) for i in (c[0], c[-1])}
        for members in sorted(base, key=len):
            # a run of a longer line that has its gap: that line's gap, not one past this run's end
            inside = any(set(members) < set(other) and gap_index(geo, other) is not None for other in base)
            for line in [members] + ([] if inside else _across(geo, ctype, members, parts, free)):
                k = gap_index(geo, line) if len(line) >= 3 else None
                if k is None:
                    continue
                key = (ctype, line[k], line[k + 1])
                if key not in found or len(line) < len(found[key].members):
                    found[key] = GappedLine(ctype, line, k)
    return list(found.values())


__all__ = ["GappedLine", "gap_index", "gapped_lines", "GAP_MIN", "GAP_FACTOR", "GAP_LEAD", "GAP_REACH"]
