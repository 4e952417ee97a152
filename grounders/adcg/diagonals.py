"""Diagonal lines: blocks laid corner to corner, slanting across the person's view at about 45 degrees,
which are neither a row nor a column ("the far end of the diagonal", "the slanting line of blue ones,
its near end", "the red diagonal, all four").

`lines(scene)` finds every chain of three or more objects on the table, each step about the same
as the last (DIAG_STEP_TOLERANCE of it) and pointing DIAG_MIN_ANGLE..DIAG_MAX_ANGLE off across the
person's view, the angles a row or column never takes (space.LINE_MAX_SKEW). `split(text, scene)`
reads a phrase naming one ("diagonal", "slanted line", "corner to corner") and, where the scene has
one such line of the colour said (or just one), returns it with the words left to pick its member,
which ADCG grounds with every object outside the line excluded. None otherwise: the plain reading
goes on (a slanted row within LINE_MAX_SKEW stays a row).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from grounders import lexicon as lx
from grounders.adcg.pair_units import CLAUSE_BREAK, ITS, MEMBER_WORDS
from grounders.adcg.symbols import Geometry
from world.scene import Scene

DIAG_MIN_ANGLE = 30.0  # degrees off across the view: less is a skewed row (space.LINE_MAX_SKEW is 32)
DIAG_MAX_ANGLE = 60.0  # degrees: more is a skewed column
DIAG_MAX_STEP = 0.14  # metres between centres: blocks laid corner to corner, a hand's width at most
DIAG_STEP_TOLERANCE = 0.35  # the next block within this many steps of where the line's step puts it

_COLORS = lx.alternation(lx.COLOR_WORDS)
_NAMED = re.compile(
    rf"(?:\b(?:of|in|from|on|along|at)\s+)?(?:\b(?:the|that|this|a)\s+)?(?:(?P<colour>{_COLORS})\s+)?"
    r"(?:(?:diagonal|slanted|slanting|sloping|sloped|skewed|tilted|angled|slanty)\s+(?:line|row|column)|diagonal|staircase)"
    rf"(?:\s+(?:line|row))?(?:\s+of\s+(?:(?P<colour2>{_COLORS})\s+)?(?:ones|blocks|cubes))?\b")
_CORNER_TO_CORNER = re.compile(r"\bcorner\s+to\s+corner\b")
_OBJECT_WORDS = MEMBER_WORDS | {"end"}


@dataclass(frozen=True)
class DiagonalSaid:
    """The diagonal line a phrase names (left to right in the person's view) and the words left for its
    member (`rest`; None: the whole line)."""

    members: tuple[int, ...]
    rest: str | None
    note: str


def lines(scene: Scene) -> list[tuple[int, ...]]:
    """Every maximal diagonal chain of three or more objects on the table, left to right."""
    geo = Geometry(scene)
    ground = [i for i in geo.ids if geo.on_table[i] and not geo.links["tower"][i]]
    uv = {i: np.array(geo.user[i]) for i in ground}
    found: set[frozenset] = set()
    for a in ground:
        for b in ground:
            step = uv[b] - uv[a]
            dist = float(np.linalg.norm(step))
            if b == a or not (geo.half[a] + geo.half[b] <= dist * 1.05 and dist <= DIAG_MAX_STEP):
                continue
            angle = math.degrees(math.atan2(abs(step[1]), abs(step[0])))
            if not DIAG_MIN_ANGLE <= angle <= DIAG_MAX_ANGLE:
                continue
            chain = [a, b]
            while (nxt := _next(uv, chain[-1], step, dist, chain)) is not None:
                chain.append(nxt)
            while (prev := _next(uv, chain[0], -step, dist, chain)) is not None:
                chain.insert(0, prev)
            if len(chain) >= 3 and len({geo.obj[i].kind for i in chain}) == 1:  # a line laid of one kind of thing
                found.add(frozenset(chain))
    maximal = [s for s in found if not any(s < t for t in found)]
    return [geo.order("row", tuple(s)) for s in maximal]


def _next(uv: dict, last: int, step: np.ndarray, dist: float, chain: list[int]) -> int | None:
    want = uv[last] + step
    near = [(float(np.linalg.norm(uv[i] - want)), i) for i in uv if i not in chain]
    near = [(d, i) for d, i in near if d <= DIAG_STEP_TOLERANCE * dist]
    return min(near)[1] if near else None


_BARE_SUPERLATIVE = re.compile(r"(?:\bthe\s+|^)(farthest|furthest|nearest|closest|leftmost|rightmost)\s+(?=(?:from|to)\b)")


def _rest(text: str, span: tuple[int, int], whole_clause: bool) -> str | None:
    """The words that pick the member: the text without the line's phrase (or, for "they run corner to
    corner", without that clause), "its" and "of it"."""
    if whole_clause:
        cuts = [0] + [m.end() for m in CLAUSE_BREAK.finditer(text)] + [len(text)]
        start = max(c for c in cuts if c <= span[0])
        end = min((c for c in cuts if c > span[1]), default=len(text))
        span = (start, end) if (start, end) != (0, len(text)) else (0, span[1])  # one clause: what follows it
    left = ITS.sub(" ", text[:span[0]] + " " + text[span[1]:])
    clauses = [c for c in CLAUSE_BREAK.split(left) if c]
    words = " ".join(clauses).split()
    if not any(w in _OBJECT_WORDS for w in words):
        return None
    if words[0] not in lx.ACTION_WORDS and words[0] not in ("the", "that", "this", "which", "what"):
        words.insert(0, "the")  # "middle two of the diagonal": "the middle two"
    return _BARE_SUPERLATIVE.sub(r"the \1 one ", " ".join(words))


SKEWED_LINE = 8.0  # degrees off its axis: a row or column this slanted is what "the slanted row" names


def _skewed_lines(scene: Scene) -> list[tuple[int, ...]]:
    """The rows and columns of three or more a person would name (Geometry.well_formed) that run
    SKEWED_LINE or more off their axis: what "the slanted line" names."""
    geo = Geometry(scene)
    out = []
    for t in ("row", "column"):
        for c in geo.well_formed(t):
            if len(c.members) < 3:
                continue
            a, b = np.array(geo.user[c.members[0]]), np.array(geo.user[c.members[-1]])
            along, across = (abs(b - a)[0], abs(b - a)[1]) if t == "row" else (abs(b - a)[1], abs(b - a)[0])
            if math.degrees(math.atan2(across, along)) >= SKEWED_LINE:
                out.append(tuple(c.members))
    return out


def split(text: str, scene: Scene) -> DiagonalSaid | None:
    """The diagonal line `text` names and the words left for its member, or None (read it plainly)."""
    if any(lx.ACTION_WORDS.get(w) == "place" for w in text.split()):
        return None  # "put it diagonally behind the tower": a move's (moves.py)
    m = _NAMED.search(text)
    corner = _CORNER_TO_CORNER.search(text)
    if m is None and corner is None:
        return None
    skewed = _skewed_lines(scene) if m is not None and "diagonal" not in m[0] and "staircase" not in m[0] else []
    # "the slanted row" where a row stands skewed: that row (a row may slant up to 32 degrees), else a diagonal
    found = skewed or lines(scene)
    colour = (m["colour"] or m["colour2"]) if m else None
    if colour is None and corner is not None:
        said = [w for w in text[:corner.start()].split() if w in lx.COLOR_WORDS]
        colour = said[-1] if said else None
    if colour:
        found = [line for line in found if all(scene.by_id(i).color == lx.COLOR_WORDS[colour] for i in line)]
    if len(found) != 1:
        return None
    span = (m.start(), m.end()) if m else (corner.start(), corner.end())
    rest = _rest(text, span, whole_clause=m is None)
    line = found[0]
    return DiagonalSaid(members=line, rest=rest, note=f"read {text[span[0]:span[1]].strip()!r} as the {'slanted' if skewed else 'diagonal'} line "
                        f"{', '.join(map(str, line))}" + (f"; its member by {rest!r}" if rest else ""))


__all__ = ["DiagonalSaid", "lines", "split"]
