"""The object between two landmarks said as descriptions of their own: "the block between the red and the
yellow", "the one between the red block and the one left of the yellow block".

The grammar reads "between" over a conjunction of plain noun phrases; where a conjunct is a bare colour
or carries its own relation, the parse leaves the pair unfound and the grounding asks. Here each landmark
is grounded alone (relative.candidates splits the two), and the object meant is the one of the
description's candidates that projects inside the segment joining them (space.BETWEEN_INSIDE), nearest
to it; two about as near stay a question.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from grounders import lexicon as lx
from grounders.adcg import relative
from world import space
from world.scene import Scene

OFF_SEGMENT_MAX = 2 * space.BETWEEN_SCALE  # distance to the segment, over its length: farther is beside the pair, not between
NEAR_ALIKE = 0.05  # distance to the segment, over its length: two candidates this close to each other's are alike


@dataclass(frozen=True)
class Split:
    head: str  # the description of the object ("the block")
    first: str  # the landmarks, each a description
    second: str


_TAKING = re.compile(r"^(?:" + lx.alternation((w.replace("_", r"\s+") for w, a in lx.ACTION_WORDS.items() if a in ("pick", "point"))) + r")\s+(?:me\s+)?(?:up\s+)?")


def split(text: str) -> Split | None:
    """The head and the two landmarks of a 'between A and B' in `text` (a taking verb left out), else None."""
    for rel in relative.candidates(_TAKING.sub("", text)):
        if rel.relation == relative.BETWEEN and len(rel.landmarks) == 2 and rel.head.strip():
            noun = next((w for w in reversed(rel.head.split()) if w in lx.KIND_WORDS and w not in lx.PLURAL_NOUNS), "one")
            return Split(rel.head, *(_named(w, noun) for w in rel.landmarks))
    return None


def _named(words: str, noun: str) -> str:
    """'the red' -> 'the red block' (the head's noun, else 'one'): "the block between the red and the yellow"."""
    return f"{words} {noun}" if words.split()[-1] in lx.COLOR_WORDS else words


def _segment(scene: Scene, oid: int, a: int, b: int) -> tuple[float, float]:
    """(t, r): the projection of `oid` on the segment a-b (0 at a, 1 at b) and its distance over the length."""
    (ax, ay), (bx, by) = scene.by_id(a).position[:2], scene.by_id(b).position[:2]
    px, py = scene.by_id(oid).position[:2]
    dx, dy = bx - ax, by - ay
    length2 = max(dx * dx + dy * dy, 1e-9)
    t = ((px - ax) * dx + (py - ay) * dy) / length2
    tc = min(1.0, max(0.0, t))
    return t, math.hypot(px - ax - tc * dx, py - ay - tc * dy) / math.sqrt(length2)


def choose(pool: list[int], a: int, b: int, scene: Scene) -> tuple[int | None, list[int]]:
    """(the one candidate between a and b, or None; every candidate between them, nearest first)."""
    inside = []
    for oid in pool:
        if oid in (a, b):
            continue
        t, r = _segment(scene, oid, a, b)
        if space.BETWEEN_INSIDE[0] <= t <= space.BETWEEN_INSIDE[1] and r <= OFF_SEGMENT_MAX:
            inside.append((r, oid))
    inside.sort()
    ids = [oid for _, oid in inside]
    if not inside or (len(inside) > 1 and inside[1][0] - inside[0][0] < NEAR_ALIKE):
        return None, ids
    return inside[0][1], ids


__all__ = ["Split", "split", "choose", "NEAR_ALIKE", "OFF_SEGMENT_MAX"]
