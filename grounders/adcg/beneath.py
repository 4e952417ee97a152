"""'The block under the white one': a relation the factor graph has no symbol for, read as the
converse of 'on' (the landmark stands on what is meant).

`split(text)` returns an `Under` (the command with its noun phrase, the landmark phrase) or
None; the grounder (grounders/adcg/grounder.py) grounds both with ADCG and keeps, among the
noun phrase's candidates, the one the landmark stands on (the highest below it: "directly under").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grounders import lexicon as lx

_UNDER = re.compile(r"^(?P<head>.*?\S)\s+(?:(?:that|which)\s+(?:is|are)\s+)?(?:directly\s+|right\s+|just\s+)?"
                    r"(?:under|underneath|beneath|below|supporting|holding\s+up)\s+(?P<landmark>(?:the|a|an|that|this|block|"
                    r"label_|[a-z0-9]).*)$")


@dataclass(frozen=True)
class Under:
    head: str  # the command with what is meant ("take the block")
    landmark: str  # what stands on it ("the white one")


def split(text: str) -> Under | None:
    """The 'X under Y' reading of `text`, or None (a place's destination "put it under ..." is not one)."""
    words = text.split()
    if not words or lx.ACTION_WORDS.get(words[0]) == "place":
        return None
    m = _UNDER.match(text)
    if m is None or not any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS or w in lx.COLOR_WORDS
                            for w in m["head"].split()):
        return None
    return Under(m["head"], m["landmark"])


__all__ = ["Under", "split"]
