"""A structure named by the colours of its members, read as its count.

    the red and blue tower / the red-blue stack / the blue/white tower   -> the tower of 2
    the short red-blue tower (after the normalizer: "the short red one blue tower")
    the tower of blue and white blocks / the row of red and green ones    -> the tower of 3, the row of 4

The grammar reads one colour on a structure ("the blue row": its members are blue), not two, so
`rewrite(text, scene)` names the structure whose members come in exactly the colours said, by how
many members it has, when the scene makes that one structure: no other structure of the type has
those colours, and its count differs from every other of the type (else the text is left as said,
and the grounding asks or fails as before). A size word said with it ("the short red-blue tower")
stays out of the count's way: the count alone names it.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders.adcg.symbols import Geometry
from world.scene import Scene

_CONTAINER = lx.alternation(w for w in lx.CONTAINER_WORDS if w not in lx.PLURAL_NOUNS and not w.endswith("s"))
_COLOUR = lx.alternation(lx.COLOR_WORDS)
_SIZE = r"(?:short|shorter|shortest|tall|taller|tallest|small|smaller|smallest|little|big|bigger|biggest|long|longer|longest|low|high)"
_AND = r"(?:\s+one)?(?:\s*[-/&+]\s*|\s+(?:and|n|with)\s+)"
# "the (short) red and blue tower", "the red-blue stack"
_BEFORE = re.compile(rf"\bthe\s+(?:{_SIZE}\s+)?(?P<c1>{_COLOUR}){_AND}(?P<c2>{_COLOUR})(?:\s+one)?\s+(?P<noun>{_CONTAINER})\b")
# "the tower of blue and white blocks", "the row made of red and green ones"
_AFTER = re.compile(rf"\bthe\s+(?:{_SIZE}\s+)?(?P<noun>{_CONTAINER})\s+(?:made\s+)?(?:of|with)\s+(?P<c1>{_COLOUR}){_AND}(?P<c2>{_COLOUR})"
                    r"\s+(?:blocks|cubes|ones|bricks)\b")


def _named(noun: str, colours: set[str], scene: Scene) -> int | None:
    """The member count of the one structure of `noun`'s type whose members come in exactly `colours`,
    when that count is unique among the type's structures; else None."""
    kind = lx.CONTAINER_WORDS[noun]
    types = ("row", "column") if noun == "line" else (kind,)
    geo = Geometry(scene)
    structures = [c for t in types for c in geo.well_formed(t)]
    fits = [c for c in structures if {scene.by_id(i).color for i in c.members} == colours]
    if len(fits) != 1:
        return None
    n = len(fits[0].members)
    return n if sum(len(c.members) == n for c in structures) == 1 else None


def rewrite(text: str, scene: Scene) -> tuple[str, tuple[str, ...]]:
    """(text with each structure named by two colours named by its count, notes); `text` unchanged where
    the scene does not make it one structure."""
    notes: list[str] = []

    def one(m: re.Match[str]) -> str:
        colours = {lx.COLOR_WORDS[m["c1"]], lx.COLOR_WORDS[m["c2"]]}
        if len(colours) != 2:
            return m.group(0)
        n = _named(m["noun"], colours, scene)
        if n is None:
            return m.group(0)
        notes.append(f"read {m.group(0)!r} as the {m['noun']} of {n}: its members are {' and '.join(sorted(colours))}")
        return f"the {m['noun']} of {n}"

    text = _AFTER.sub(one, _BEFORE.sub(one, text))
    return text, tuple(notes)


__all__ = ["rewrite"]
