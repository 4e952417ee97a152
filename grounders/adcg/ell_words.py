"""The L-shape: a row and a column meeting at a corner block (symbols.Geometry.corners), named as one
shape ("the corner block of the L", "the L's short arm, the end block", "the block where the row and
the column meet").

    the corner block of the L              -> the corner block
    pick up the block where they meet      -> the corner block (one L on the table)
    the long side of the L, its middle one -> "the middle one" among the longer line's blocks

`split(text, scene)` returns the blocks meant (the corner, or one arm, corner included) and the words
left to pick a member of an arm, which ADCG grounds with every other object excluded; None when
no L is named or the table has not exactly one.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grounders import lexicon as lx
from grounders.adcg.pair_units import CLAUSE_BREAK, ITS, MEMBER_WORDS
from grounders.adcg.symbols import Geometry
from world.scene import Scene

_L = r"(?:l|l-shape|l-shaped|l\s+shape|ell)"
_ARM = r"(?:arm|side|leg|bar|part|stroke|line)"
_CORNER = re.compile(
    rf"\b(?:(?:the|that)\s+)?(?:corner|bend|elbow|angle)(?:\s+(?:block|cube|one|piece))?\s+(?:of|in)\s+(?:the\s+)?{_L}\b"
    rf"|\b(?:the\s+)?{_L}(?:'s|s)\s+(?:corner|bend|elbow)\b"
    r"|\bwhere\s+(?:they|the\s+(?:row|line)\s+and\s+the\s+column|the\s+column\s+and\s+the\s+(?:row|line)|the\s+two"
    r"(?:\s+lines)?)\s+(?:meet|join|touch|cross)\b")
_ARM_NAMED = re.compile(
    rf"\b(?:(?:of|in|from|on|along)\s+)?(?:the\s+)?(?P<size>long|longer|longest|short|shorter|shortest)\s+{_ARM}\s+"
    rf"(?:of|in)\s+(?:the\s+)?{_L}\b"
    rf"|\b(?:(?:of|in|from|on|along)\s+)?(?:the\s+)?{_L}(?:'s|s)\s+(?P<size2>long|longer|longest|short|shorter|shortest)\s+{_ARM}\b")
_OBJECT_WORDS = MEMBER_WORDS | {"end"}


@dataclass(frozen=True)
class EllSaid:
    """The blocks an L phrase names (the corner alone, or an arm) and the words left for an arm's member."""

    members: tuple[int, ...]
    rest: str | None
    note: str


def _rest(text: str, span: tuple[int, int]) -> str | None:
    left = ITS.sub(" ", text[:span[0]] + " " + text[span[1]:])
    words = " ".join(c for c in CLAUSE_BREAK.split(left) if c and not re.search(rf"\b{_L}\b", c)).split()
    if not any(w in _OBJECT_WORDS for w in words):
        return None
    if words[0] not in lx.ACTION_WORDS and words[0] not in ("the", "that", "this"):
        words.insert(0, "the")
    return " ".join(words)


def split(text: str, scene: Scene) -> EllSaid | None:
    """The L's corner or arm `text` names, or None (read it plainly)."""
    if any(lx.ACTION_WORDS.get(w) == "place" for w in text.split()):
        return None  # "put it in the corner of the L": a place, the move reader's
    corner_said, arm_said = _CORNER.search(text), _ARM_NAMED.search(text)
    if corner_said is None and arm_said is None:
        return None
    corners = Geometry(scene).corners
    if len({c for c, _, _ in corners}) != 1:
        return None
    corner, row, col = corners[0]
    if arm_said is not None:
        size = arm_said["size"] or arm_said["size2"]
        longer, shorter = (row, col) if len(row) >= len(col) else (col, row)
        if len(row) == len(col):
            return None
        arm = longer if size.startswith("long") else shorter
        rest = _rest(text, arm_said.span())
        if rest and re.search(r"\b(?:end|tip)\b", rest) and not any(w in lx.DIRECTION_WORDS for w in rest.split()):
            end = arm[-1] if arm[0] == corner else arm[0]  # an arm's end is the one away from the corner
            return EllSaid(members=(end,), rest=None, note=f"read {arm_said[0].strip()!r} as the L's arm "
                           f"{', '.join(map(str, arm))}, and its end as {end}, away from the corner")
        return EllSaid(members=arm, rest=rest, note=f"read {arm_said[0].strip()!r} as the L's arm "
                       f"{', '.join(map(str, arm))}" + (f"; its member by {rest!r}" if rest else ""))
    return EllSaid(members=(corner,), rest=None, note=f"read {corner_said[0].strip()!r} as the L's corner block {corner}")


__all__ = ["EllSaid", "split"]
