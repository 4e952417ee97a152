"""Counting said aloud, read as the ordinal it stops on ("count from my left: one, two, three - that one").

People count the members out loud before they say which one they mean: "let's count together from
the right: one, two... the second one", "start at the far end and count: one, two. that one", "count
up the tower from the table, one, two". `count_words(text)` takes the counting out and leaves the
forms the framing reader (framing.py) and the counting rules (counting.py) read: the end counted
from as "counting from ...", the structure counted along kept, and where nothing after the count says
which one ("that one", "that's the one", "and stop there"), the last number counted as its ordinal.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_CONTAINER = lx.alternation(lx.CONTAINER_WORDS)
_NOUN = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | {"item", "items", "stuff"})

# "count from my end: one, two - that second one": the counting said aloud. Its last number is the
# ordinal where no ordinal is said after it ("one, two, three - that one", "..., and stop there")
_SEP = r"(?:\s*[,.]+\s*|\s*-+\s*|\s+)"  # between numbers counted aloud: "one, two", "1 2", "one-two", never "12"
_COUNTED = ("one", "two", "three", "four", "five", "six", "seven", "eight")


def _counted_on(k: int) -> str:
    """'two' (then maybe 'three' ...) after 'one': each number counted aloud from the k-th on."""
    if k >= len(_COUNTED):
        return ""
    return rf"{_SEP}(?:{_COUNTED[k]}|{k + 1})\b" + (f"(?:{_counted_on(k + 1)})?" if k + 1 < len(_COUNTED) else "")


_CHANT = re.compile(r"[:,]?\s*\b(?:one|1)" + _counted_on(1)
                    + r"(?:\s*(?:\.\.+|…|-+|—|,|\.|!|(?:and\s+)?stop\s+there|(?:and\s+)?that'?s\s+(?:it|where\s+i\s+stop)))*"
                    r"(?=\s+(?:and\s+)?(?:the|that|this|it's|its|take|grab|pick|give|get|hand|lift|from|counting|there"
                    r"|yes|please)\b|\s*$)")
# what points at the one the count stopped on ("that one", "that's the one", "take that block")
_STOPPED_ON = re.compile(rf"\b(?:(?:that|this|it)(?:'s|\s+is)\s+the\s+one|(?:that|this|the)\s+((?:{_NOUN})\b|one\b)"
                         r"(?!\s+(?:on|in|at|of|from|by|near|next|that|which|left|right|behind)\b)"
                         r"|(?:that|this)\s*$)")
# "count up the tower from the table": from its bottom (the tower said stays)
_COUNT_UP = re.compile(rf"\bcount(?:ing)?\s+up(?:\s+(?P<what>(?:the|that)\s+(?:\w+\s+)?(?:{_CONTAINER})))?\s+from\s+the\s+"
                       r"(?:table|bottom|ground)\b")
# "let's count together from ...", "count them from ...", "start at the left end and count": the end counted from
_COUNT_LEAD = re.compile(r"\b(?:(?:now\s+)?let'?s|let\s+us|we(?:'ll|\s+will)?)\s+(?=count\b)|"
                         r"(?<=\bcount)(?:\s+(?:them|it|these|those|together|along|off|with\s+me))+(?=[\s,.:;!]|$)")
_START_AT = re.compile(r"\b(?:start|begin)(?:ning)?\s+(?:at|from)\s+(?P<end>(?:the|my|your)\s+[^,.:;]*?)"
                       r"\s+and\s+count(?:\s+(?:in|along|up|down))?\b")
_CHANT_ORD = lx.alternation({w for w, k in lx.ORDINAL_WORDS.items() if k > 0} | {"last", "penultimate"})


def _chant(text: str) -> str:
    """The counting said aloud goes; where nothing after it says which one, its last number does."""
    m = _CHANT.search(text)
    if m is None:
        return text
    n = len(re.findall(r"\b(?:one|two|three|four|five|six|seven|eight|[1-8])\b", m[0]))
    before, rest = text[:m.start()], re.sub(r"^\s*and\s+", " ", text[m.end():])
    if not re.search(rf"\b(?:{_CHANT_ORD}|middle|next[\s-]to[\s-]last)\b", text):
        ordinal = next(w for w, k in lx.ORDINAL_WORDS.items() if k == n and w.isalpha())
        said = _STOPPED_ON.search(rest)
        if said is not None:
            rest = f"{rest[:said.start()]}the {ordinal} {said[1] or 'one'}{rest[said.end():]}"
        else:
            rest = f", the {ordinal} one{rest}"
    return f"{before}, {rest.strip(' ,')}".strip(" ,")


def count_words(text: str) -> str:
    """'let's count together from X', 'start at X and count', 'count up the tower from the table', counting
    aloud: in the forms the counting clauses below read."""
    text = _START_AT.sub(lambda m: f"counting from {m['end']},", _COUNT_LEAD.sub("", text))
    text = _COUNT_UP.sub(lambda m: (f"{m['what']}, " if m["what"] else "") + "counting from the bottom", text)
    return _chant(text)



__all__ = ["count_words"]
