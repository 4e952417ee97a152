"""'The block under the white one': a relation the factor graph has no symbol for, read as the
converse of 'on' (the landmark stands on what is meant).

`split(text)` returns an `Under` (the command with its noun phrase, the landmark phrase) or
None; "the block the blue one is sitting on" is the block under the blue one. The landmark is read
whole, so a chain of them nests ("the one under the one under the top block"); the grounder (grounders/adcg/grounder.py) grounds both with ADCG and keeps, among the
noun phrase's candidates, the one the landmark stands on (the highest below it: "directly under").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grounders import lexicon as lx

_UNDER = re.compile(r"^(?P<head>.*?\S)\s+(?:(?:that|which)\s+(?:is|are)\s+)?(?:directly\s+|right\s+|just\s+)?"
                    r"(?:under|underneath|beneath|below|supporting|holding\s+up)\s+(?P<landmark>(?:the|a|an|that|this|block|"
                    r"label_|[a-z0-9]).*)$")


# "the block the blue one's sitting on", "the one that the red cube rests on top of": what is meant is
# under the object said inside the clause (the clause's subject stands on it)
_HEAD_NOUNS = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_CARRIES = re.compile(rf"^(?P<head>.*?\b(?:{_HEAD_NOUNS}))\s+(?:that\s+|which\s+)?(?P<landmark>(?:the|a|an|that|this)\s+.+?)"
                      r"(?:'s|\s+(?:is|s|'s|are|was))?(?:\s+(?:sitting|sits|sat|resting|rests|standing|stands|stacked|stack|lying|lies|"
                      r"perched|placed|set|put|balanced))?\s+(?:on|on_top_of|on\s+top\s+of|upon|atop|on\s+top)$")


_BELOW = frozenset({"under", "underneath", "beneath", "below", "supporting"})


@dataclass(frozen=True)
class Under:
    head: str  # the command with what is meant ("take the block")
    landmark: str  # what stands on it ("the white one")


def split(text: str) -> Under | None:
    """The 'X under Y' reading of `text`, or None (a place's destination "put it under ..." is not one)."""
    words = text.split()
    if not words or lx.ACTION_WORDS.get(words[0]) == "place":
        return None
    carried = _CARRIES.match(text)
    if carried is not None and not any(w in lx.RELATION_WORDS or w in _BELOW for w in carried["head"].split()[1:]) \
            and any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS for w in carried["landmark"].split()):
        return Under(carried["head"], carried["landmark"])
    m = _UNDER.match(text)
    if m is None or not any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS or w in lx.COLOR_WORDS
                            for w in m["head"].split()):
        return None
    return Under(m["head"], m["landmark"])


__all__ = ["Under", "split"]
