"""A structure named by its size rank among the scene's structures of its type, read as its count.

    the medium tower / the middle-sized stack / the tower of medium height   -> the tower of 3
    the second tallest tower / the 2nd-longest row / the third biggest group  -> the tower of 3, ...
    the second shortest stack / the next-to-smallest group                    -> counted from the small end
    the tower that's neither the tallest nor the shortest                     -> the one in between
    the medium tower's top block                                              -> the top block in the tower of 3

The grammar reads a structure's extremes ("the tallest tower", "the short row") and its count ("the
tower of three"), not a rank in between, so `rewrite(text, scene)` names the ranked structure by how
many members it has, when the scene makes that one structure: its count differs from every other
structure of the type (a tie of sizes is left as said, and the grounding asks or fails as before).
Size is the number of members (a tower's height, a row's length, a group's size). "line" ranks rows
and columns together, as people say "line" of either.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders.adcg.symbols import Geometry
from world.scene import Scene

_CONTAINER = lx.alternation(w for w in lx.CONTAINER_WORDS if w not in lx.PLURAL_NOUNS and not w.endswith("s"))
_NOUN = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_BIG = {w for w, e in lx.EXTENT_WORDS.items() if e == "long" and w.endswith("est")}
_SMALL = {w for w, e in lx.EXTENT_WORDS.items() if e == "short" and w.endswith("est")} | {"littlest"}
_SUPERLATIVE = lx.alternation(_BIG | _SMALL)
_RANK = {"second": 2, "2nd": 2, "next": 2, "third": 3, "3rd": 3, "fourth": 4, "4th": 4}
_RANK_WORD = lx.alternation(_RANK)
_S = r"[\s-]+"
_MID = r"(?:medium|middle|mid|middling|average|intermediate|in[\s-]between)"
_MEASURE = r"(?:sized?|height|high|tall|length|long)"
# "the medium tower", "the middle-sized stack", "the medium-height tower", "the mid-size group" ("the middle
# row" is a place, so "middle" and "mid" say a size only with a measure after them)
_MIDDLE_BEFORE = re.compile(rf"\b(?:(?:medium|middling|intermediate|in[\s-]between)(?:{_S}{_MEASURE})?|"
                            rf"(?:middle|mid|average){_S}{_MEASURE})\s+({_CONTAINER})\b")
# "the tower of medium height", "the stack of middling size", "the row of medium length"
_MIDDLE_AFTER = re.compile(rf"\b({_CONTAINER})\s+(?:of|with)\s+(?:a\s+)?{_MID}\s+(?:height|size|length)\b")
# "the second tallest tower", "the 2nd-longest row", "the next-to-smallest group", "the next biggest pile"
_NTH = re.compile(rf"\b({_RANK_WORD})(?:{_S}to)?{_S}({_SUPERLATIVE})\s+({_CONTAINER})\b")
# "the tower that is neither the tallest nor the shortest"
_NEITHER = re.compile(rf"\b({_CONTAINER})\s+(?:that\s+is|that's|thats|which\s+is|which's)\s+neither\s+(?:the\s+)?"
                      rf"({_SUPERLATIVE})\s+nor\s+(?:the\s+)?({_SUPERLATIVE})\b")
# the count said before a possessive: "the tower of 3's top block" -> "the top block in the tower of 3"
_POSSESSIVE = re.compile(rf"\bthe ((?:{_CONTAINER}) of \d+)(?:'s| s) ((?:[\w-]+ ){{0,3}}?(?:{_NOUN})\b|(?:top|bottom|end)\b)")


def _sizes(word: str, scene: Scene) -> list[int]:
    """The member counts of the scene's structures that `word` ("tower", "line") names."""
    kind = lx.CONTAINER_WORDS[word]
    types = ("row", "column") if word in ("line",) else (kind,)
    geo = Geometry(scene)
    return [len(c.members) for t in types for c in geo.well_formed(t)]


def _ranked(sizes: list[int], rank: int, big: bool) -> int | None:
    """The count of the structure at `rank` (1 = the biggest, or the smallest when not `big`), when no other
    structure shares its size or the size of its neighbours in the ranking."""
    order = sorted(sizes, reverse=big)
    if rank > len(order) or len(set(order[:rank + 1])) < min(rank + 1, len(order)):
        return None
    n = order[rank - 1]
    return n if sizes.count(n) == 1 else None


def _middle(sizes: list[int]) -> int | None:
    """The count of the one structure strictly between the biggest and the smallest, when there is one."""
    inner = [n for n in sizes if min(sizes) < n < max(sizes)]
    return inner[0] if len(sizes) >= 3 and len(inner) == 1 else None


def rewrite(text: str, scene: Scene) -> tuple[str, list[str]]:
    """(text with a ranked structure named by its count, a note when one was)."""
    said = text

    def by_count(word: str, n: int | None, whole: str) -> str:
        return whole if n is None else f"{word} of {n}"

    text = _MIDDLE_BEFORE.sub(lambda m: by_count(m[1], _middle(_sizes(m[1], scene)), m[0]), text)
    text = _MIDDLE_AFTER.sub(lambda m: by_count(m[1], _middle(_sizes(m[1], scene)), m[0]), text)
    text = _NTH.sub(lambda m: by_count(m[3], _ranked(_sizes(m[3], scene), _RANK[m[1]], m[2] in _BIG), m[0]), text)
    text = _NEITHER.sub(lambda m: by_count(m[1], _middle(_sizes(m[1], scene)), m[0])
                        if (m[2] in _BIG) != (m[3] in _BIG) else m[0], text)
    if text == said:
        return text, []
    text = _POSSESSIVE.sub(r"the \2 in the \1", text)
    return text, [f"read a structure's size rank by its count: {text!r}"]


__all__ = ["rewrite"]
