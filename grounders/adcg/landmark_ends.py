"""Counting from an end named by what stands at it: "the second block from the teddy end of the row",
"counting from the end by the mug, the third one", "from the bottle's end", "starting at the duck".

The grammar counts from a side ("from the left", "from the near end"), not from an object, so
`split(text)` finds the landmark and writes the instruction once for each end the grammar names
(`Split.variants`); `choose(split, read, landmark)` reads every variant, and keeps the one whose
first member (the same words counted from 1) stands nearest the landmark: that end is the one
the landmark names. The landmark is grounded by the caller, like any other noun phrase.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace

from grounders import lexicon as lx
from grounders.base import Grounding
from world.scene import Scene

# what stands at an end: a kind ("the teddy", "the red mug", "the bottle's"), never a side or a structure
_KIND = lx.alternation(lx.KIND_WORDS)
_ATTR = lx.alternation(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS))


def _landmark(name: str) -> str:
    return rf"(?:the |that |this )?(?P<{name}>(?:(?:{_ATTR}) ){{0,2}}(?:{_KIND}))(?:'s| s)?"


_NEAR = r"(?:nearest|closest|nearer|closer|near|next to|by|beside|toward|towards|at|with|facing)(?: to)?"
_END_SAID = re.compile(
    r"\b(?P<prep>(?:counting |counted |starting |beginning |going |count )?(?:from|at)) "
    rf"(?:(?:the )?end (?:(?:that is|that's|which is) )?{_NEAR} {_landmark('a')}"  # the end by the teddy
    rf"|(?:the )?end where {_landmark('b')} (?:is|sits|stands)"  # the end where the teddy is
    rf"|{_landmark('c')} end)"  # the teddy end, the mug's end
    r"(?: of\b)?")
# "counting from the teddy", "starting at the mug": the object itself is where the count starts
_COUNT_FROM = re.compile(rf"\b(?:counting|counted|starting|beginning|going) (?:from|at) {_landmark('d')}\b(?! end)"
                         r"(?: of\b)?")
# the ends the grammar counts from, in the words counting.py leaves for them; "at the teddy end" is the end member
ENDS = ("from the left", "from the right", "from the near end", "from the far end")
_AT_ENDS = ("at the left end", "at the right end", "at the near end", "at the far end")
_ORDINAL = re.compile(r"\b(?:" + lx.alternation((w.replace("_", " ") for w, k in lx.ORDINAL_WORDS.items() if k > 1)) + r"|next to last|second to last)\b")


@dataclass(frozen=True)
class Split:
    """An instruction counted from an end its landmark names."""

    landmark: str  # the noun phrase of what stands at the end ("the teddy")
    variants: tuple[str, ...]  # the instruction counted from each of ENDS, in that order
    said: str  # the words that named the end ("from the teddy end of")


def split(text: str) -> Split | None:
    """The instruction's end named by a landmark as a `Split`, or None when it names none."""
    m = _END_SAID.search(text) or _COUNT_FROM.search(text)
    if m is None:
        return None
    at = m.groupdict().get("prep") == "at"
    of = m[0].endswith(" of")
    variants = tuple(" ".join((text[:m.start()] + f"{end}{(' of' if at else ' in') if of else ''}" + text[m.end():])
                              .split()) for end in (_AT_ENDS if at else ENDS))
    landmark = next(v for k, v in m.groupdict().items() if v and k != "prep")
    return Split(f"the {landmark}", variants, m[0])


def _first(text: str) -> str:
    """The same words counted from 1: the end member itself ("the second block" -> "the first block")."""
    return _ORDINAL.sub("first", text, count=1)


def choose(s: Split, read: Callable[[str], Grounding], landmark: int, scene: Scene) -> Grounding | None:
    """The reading from the end nearest the `landmark` object, or None when no end gives one answer.

    Args:
        s: the split instruction.
        read: grounds one instruction (the grounder's own reading, rewrites and all).
        landmark: the id of the object the end is named by.
        scene: the scene both are in.
    """
    lm = scene.by_id(landmark)
    best: tuple[float, Grounding, str] | None = None
    for end, text in zip(ENDS, s.variants):
        g = read(text)
        first = read(_first(text)) if _first(text) != text else g
        if len(g.referents) != 1 or g.ambiguous or len(first.referents) != 1 or landmark in g.referents:
            continue
        far = math.dist(scene.by_id(first.referents[0]).position[:2], lm.position[:2])
        if best is None or far < best[0] - 0.01:
            best = (far, g, end)
    if best is None:
        return None
    far, g, end = best
    return replace(g, notes=g.notes + (f"counted from the end by {s.landmark} (object {landmark}): read {s.said!r} "
                                       f"as {end!r}",))


__all__ = ["ENDS", "Split", "split", "choose"]
