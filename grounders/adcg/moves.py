"""Moves by a distance: "move X two spaces right of the one in the corner", "slide it one block
toward me", "shift the red cube 3 blocks to the left"; and to a line's end: "put it at the far end of the row".

`split(text)` finds a trailing distance phrase (a count, a unit from lexicon.DISTANCE_UNITS,
a direction from lexicon.DISTANCE_DIRECTIONS, optionally "of"/"from" a landmark) and
returns a `Stepped`: the instruction before it, the steps, the direction (user frame) and
the landmark's words, or None for the object itself. The grounder grounds the instruction
and the landmark with the same search and puts the destination `steps` MOVE_STEPs from the
landmark (world/space.py). Input is normalized text (grounders/normalize.py).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grounders import lexicon as lx

_COUNT = {**{w: float(n) for w, n in lx.NUMBER_WORDS.items() if w not in ("both", "pair")}, **lx.DISTANCE_COUNTS}
_COUNTS = "|".join(sorted((c.replace(" ", r"\s+") for c in _COUNT), key=len, reverse=True))
_UNITS = "|".join(sorted((re.escape(u) for u in lx.DISTANCE_UNITS), key=len, reverse=True))
_DIRS = "|".join(sorted((re.escape(d) for d in lx.DISTANCE_DIRECTIONS), key=len, reverse=True))
_PATTERN = re.compile(
    rf"^(?P<head>.+?)\s+(?:so\s+(?:that\s+)?(?:it|they)\s+(?:sits|is|lies|ends\s+up|stands|goes)\s+)?"
    rf"(?P<n>\d+(?:\.\d+)?|{_COUNTS})\s+(?P<unit>{_UNITS})\s+"
    rf"(?P<dir>{_DIRS})(?:\s+(?:of|from)?\s*(?P<landmark>(?:the|a|an|that|this|it|my|your)\b.*))?$")


_END = re.compile(r"^(?P<head>.+?)\s+(?:at|on|to|onto|by)\s+(?:the\s+)?(?P<which>(?:far|near|other|left|right|front|back|"
                  r"top|bottom|leftmost|rightmost)\s+)?end\s+of\s+(?P<line>.+)$")
@dataclass(frozen=True)
class AtEnd:
    head: str  # the instruction without the destination ("put the green block")
    which: str | None  # left / right / front / back / other, or None for an end not named
    line: str  # the structure's words ("the row")


def split_end(text: str) -> AtEnd | None:
    """'put X at the far end of the row' as an `AtEnd`, or None."""
    words = text.split()
    if not words or lx.ACTION_WORDS.get(words[0]) != "place":
        return None
    m = _END.match(text)
    if not m:
        return None
    which = m["which"].strip() if m["which"] else None
    return AtEnd(m["head"], lx.LINE_END_WORDS.get(which) if which else None, m["line"])


@dataclass(frozen=True)
class Stepped:
    head: str  # the instruction without the distance ("move the block at the far left")
    steps: float
    direction: str  # left / right / front / back, in the user's frame
    landmark: str | None  # the landmark's words, or None: from the moved object itself
    phrase: str  # the distance phrase as said, for notes


def split(text: str) -> Stepped | None:
    """The trailing distance phrase of a place instruction as a `Stepped`, or None."""
    words = text.split()
    if not words or lx.ACTION_WORDS.get(words[0]) != "place":
        return None
    m = _PATTERN.match(text)
    if not m:
        return None
    n = m["n"]
    steps = float(n) if n[0].isdigit() else _COUNT.get(n, _COUNT.get(" ".join(n.split()), 1.0))
    direction = lx.DISTANCE_DIRECTIONS[m["dir"]]
    landmark = m["landmark"]
    if landmark in ("it", None):
        landmark = None
    phrase = text[m.start("n"):]
    return Stepped(m["head"], steps * lx.DISTANCE_UNITS[m["unit"]], direction, landmark, phrase)


__all__ = ["Stepped", "split", "AtEnd", "split_end"]
