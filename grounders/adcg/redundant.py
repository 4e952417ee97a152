"""A counted member named with a colour every member shares: "the second red block from the left in
the back row" where the whole back row is red.

Such a colour picks nothing out, yet the factors were trained on counts without one and spread
their mass over the row. `variants(text)` gives the text with each colour word on an ordinal or
middle phrase left out; the grounder (grounders/adcg/grounder.py) reads a variant only when the
said text came out ambiguous, and keeps its answer only when it is clear and the object it names
has the stated colour (a stated colour is never overridden), so the colour still holds.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_COLOR = lx.alternation(lx.COLOR_WORDS)
_ORD = lx.alternation({w for w, k in lx.ORDINAL_WORDS.items() if k > 0}
                       | {"next to last", "second to last", "third to last", "middle", "centre", "center"})
# the colour right after the count ("2nd red block", "the middle blue one"), with its noun or 'one'
_COUNTED_COLOR = re.compile(rf"\b({_ORD})\s+({_COLOR})\s+(?=\w)")


def variants(text: str) -> list[tuple[str, str]]:
    """(colour word, text without it) for each colour said on a counted member, first to last."""
    return [(m[2], text[:m.start(2)] + text[m.end():]) for m in _COUNTED_COLOR.finditer(text)]


def holds(word: str, color: str) -> bool:
    """Whether colour word `word` ("red", "crimson") names colour `color`."""
    return lx.COLOR_WORDS.get(word) == color


__all__ = ["variants", "holds"]
