"""A side left open: "the block across from the 2", "the white one opposite the mug", "the cube level with
the blue one" (lexicon.EITHER_SIDES).

The phrase names no one side, so each side it may be is read in its place ("in front of the 2", "behind
the 2", ...), and a reading counts only where its referent stands straight out from its landmark on that
side (world.space.in_side_cone), the way "across" and "level" are said of the block facing it; "across"
is over a gap, so a reading along the landmark's own line (toward its nearest neighbour) counts only
where no reading across holds. One
referent among the readings that hold is the answer; several are ambiguous unless one stands clearly
straighter out; none leaves the plain reading, which asks about the word.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from grounders import lexicon as lx
from grounders.base import Grounding, PhraseGrounding
from world import space
from world.scene import Scene

_INTENSIFIER = r"(?:(?:directly|straight|right|just|exactly|immediately)\s+)?"
_NOT_A_LANDMARK = r"(?!(?:me|you|us|the\s+robot|away|toward|towards|each\s+other|one\s+another)\b)"
_PATTERNS = [(re.compile(rf"\b{_INTENSIFIER}(?:{said})\s+{_NOT_A_LANDMARK}(?=\S)"), sides) for said, sides in lx.EITHER_SIDES]
_SYMBOL = {"in front of": "front_of", "behind": "behind", "left of": "left_of", "right of": "right_of"}
_SPACE = {"in front of": space.IN_FRONT_OF, "behind": space.BEHIND, "left of": space.LEFT_OF, "right of": space.RIGHT_OF}
ALONG_ITS_LINE = 1.0  # added to a reading's straightness for "across" along the landmark's own line: across is over a gap
CLEARLY_STRAIGHTER = 0.5  # a reading wins among several when its sideways-over-lead is at most this share of the next


@dataclass(frozen=True)
class Reading:
    side: str  # "in front of", ...
    text: str  # the instruction with the side said
    nth: int  # how many times the side's words come before it in `text` (its PP among the parse's)
    across: bool  # said as across / opposite / facing: over the gap from the landmark's line


def readings(text: str) -> tuple[str, list[Reading]] | None:
    """(the phrase as said, one reading per side) for the first open side in `text`, else None."""
    for k, (pattern, sides) in enumerate(_PATTERNS):
        m = pattern.search(text)
        if m is None:
            continue
        before = text[:m.start()]
        out = [Reading(side, f"{before}{side} {text[m.end():]}", len(re.findall(rf"\b{side}\b", before)), k == 0)
               for side in sides]
        return m.group(0).strip(), out
    return None


def _pairs(node: PhraseGrounding, symbol: str, side: str, out: list[tuple[str, str]]) -> None:
    """(referent, landmark) groundings of each NP -> PP(side) -> NP in `node`, in reading order."""
    for child in node.children:
        if child.label == "PP" and child.grounding == f"rel:{symbol}" and child.text.startswith(side) and child.children:
            out.append((node.grounding, child.children[0].grounding))
    for child in node.children:
        _pairs(child, symbol, side, out)


def _object(grounding: str) -> int | None:
    m = re.fullmatch(r"object (\d+)", grounding)
    return int(m.group(1)) if m else None


def straightness(g: Grounding, reading: Reading, scene: Scene) -> float | None:
    """Sideways offset over lead of the reading's related object from its landmark, or None when it does not
    stand in that side's cone (or the parse holds no such relation between two objects)."""
    if g.phrases is None or len(g.referents) != 1 or g.ambiguous or g.reason:
        return None
    found: list[tuple[str, str]] = []
    _pairs(g.phrases, _SYMBOL[reading.side], reading.side, found)
    if len(found) <= reading.nth:
        return None
    a, b = (_object(x) for x in found[reading.nth])
    if a is None or b is None or a == b:
        return None
    obj, landmark = scene.by_id(a), scene.by_id(b)
    relation = _SPACE[reading.side]
    lead = space.side_lead(obj, landmark, relation, scene.user)
    (al, an), (bl, bn) = space.coords(obj, scene.user), space.coords(landmark, scene.user)
    sideways = an - bn if relation in (space.LEFT_OF, space.RIGHT_OF) else al - bl
    if not space.in_side_cone(lead, sideways):
        return None
    return abs(sideways) / lead + (ALONG_ITS_LINE if reading.across and _along_its_line(landmark, relation, scene) else 0.0)


def _along_its_line(landmark, relation: str, scene: Scene) -> bool:
    """Whether `relation`'s side runs along the landmark's own line: its nearest neighbour lies that way."""
    others = [o for o in scene.objects if o.id != landmark.id]
    if not others:
        return False
    nearest = min(others, key=lambda o: space.distance(o, landmark))
    (nl, nn), (ll, ln) = space.coords(nearest, scene.user), space.coords(landmark, scene.user)
    lateral = abs(nl - ll) > abs(nn - ln)
    return lateral == (relation in (space.LEFT_OF, space.RIGHT_OF))


def choose(said: str, read: list[tuple[Reading, Grounding]], scene: Scene) -> Grounding | None:
    """The answer among the side readings (module docstring); None when no reading holds."""
    held = [(s, r, g) for r, g in read if (s := straightness(g, r, scene)) is not None]
    if not held:
        return None
    held.sort(key=lambda t: t[0])
    best_s, best_r, best = held[0]
    rivals = [t for t in held[1:] if t[2].referents != best.referents]
    note = f"read {said!r} as {best_r.side!r}: object {best.referents[0]} stands straight out from its landmark there"
    if not rivals or best_s <= CLEARLY_STRAIGHTER * rivals[0][0]:
        return replace(best, notes=best.notes + (note,))
    sides = " or ".join(repr(t[1].side) for t in [held[0], rivals[0]])
    return replace(best, ambiguous=True, confidence=min(best.confidence, 0.3), reason=f"{said!r} could be {sides}; which side do you mean?",
                   notes=best.notes + (note,))


__all__ = ["Reading", "readings", "straightness", "choose", "ALONG_ITS_LINE", "CLEARLY_STRAIGHTER"]
