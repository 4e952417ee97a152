"""Negation in a description: split "the cube that is not blue", "not the red one", "any block but
the green ones", "the block except the big one" into what is meant and what is excluded.

`split(text)` returns a `Negated` (the instruction without the negated part, the noun phrase
naming the excluded objects, whether "any" said that any survivor will do) or None. The
grounder grounds both with the same ADCG search and removes the excluded objects from the
first one's distribution (grounders/adcg/grounder.py), so the factor graph needs no
negation factor: "not X" composes two groundings it already makes.
Input is normalized text (grounders/normalize.py: "isn't" is already "is not").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grounders import lexicon as lx

_EXCEPT = "(?:" + "|".join(p.replace(" ", r"\s+") for p in lx.EXCEPT_PHRASES) + ")"
_IS_NOT = r"(?:(?:that|which|who)\s+)?(?:is|are)\s+not"
_ATTRIBUTES = set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS) | set(lx.SIZE_SUPERLATIVES)
# A place's destination after the negated words ends their scope: "put the block that is not blue on the mug".
_DESTINATION = re.compile(r"\s+(?=(?:on|onto|into|in|next|beside|near|by|to|left|right|behind|in front)\b)")


@dataclass(frozen=True)
class Negated:
    positive: str  # the instruction with the negation taken out ("pick up the cube")
    excluded: str  # a noun phrase for what is not meant ("the blue cube")
    any_: bool = False  # "any block but ...": any survivor will do, no need to ask


def _head_noun(words: list[str]) -> str:
    nouns = [w for w in words if w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS]
    return nouns[-1] if nouns else "one"


def _bare(np_words: list[str]) -> list[str]:
    """'the red one' -> 'the one': the excluded phrase without its distinguishing attributes."""
    kept = [w for w in np_words if w not in _ATTRIBUTES]
    return kept if any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS for w in kept) else ["the", "one"]


def _cut_destination(neg: str, place: bool) -> tuple[str, str]:
    if not place:
        return neg, ""
    parts = _DESTINATION.split(neg, maxsplit=1)
    return (parts[0], " " + parts[1]) if len(parts) == 2 and parts[0] else (neg, "")


# "the nearest but one", "last but one": an ordinal, not an exception (lexicon.BUT_ONE_WORDS).
_BUT_ONE_HEADS = "|".join(sorted({w.split("_")[0] for w in lx.BUT_ONE_WORDS} | {"last"}))
_BUT_ONE = re.compile(rf"\b(?:{_BUT_ONE_HEADS})[\s-]+but[\s-]+one\b")


def split(text: str) -> Negated | None:
    """The instruction's negation as a `Negated`, or None when nothing is negated."""
    words = _BUT_ONE.sub("", text).split()
    if not any(w in ("not", "but", "except", "excluding", "other", "apart", "besides") for w in words):
        return None
    place = bool(words) and lx.ACTION_WORDS.get(words[0]) == "place"
    m = re.match(rf"^(?P<pre>.*?\S)\s+{_IS_NOT}\s+(?P<neg>.+)$", text)
    if m:  # "the cube that is not blue": excluded = "the blue cube"
        neg, rest = _cut_destination(m["neg"], place)
        pre = m["pre"].split()
        noun = _head_noun(pre)
        neg_words = neg.split()
        if neg_words and neg_words[0] in ("a", "an", "the"):
            neg_words = neg_words[1:]
        excluded = (["the", *neg_words, noun] if all(w in _ATTRIBUTES for w in neg_words)
                    else ["the", noun, *neg_words])
        return Negated(m["pre"] + rest, " ".join(excluded), _any(pre))
    m = re.match(rf"^(?P<pre>.*?)(?:^|\s+){_EXCEPT}\s+(?P<neg>.+)$", text)
    if not m:
        return None
    neg, rest = _cut_destination(m["neg"], place)
    pre = m["pre"].split()
    neg_words = neg.split()
    if not neg_words:
        return None
    if neg_words[0] not in ("the", "a", "an", "that", "this", "those", "these", "any"):
        neg_words = ["the", *neg_words]
    if not any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS or w in lx.CONTAINER_WORDS for w in pre):
        # "not the red one", "pick up not the red one": what is meant is the excluded phrase, bare
        pre = [w for w in pre if w not in ("the", "a")] + _bare(neg_words)
    return Negated(" ".join(pre) + rest, " ".join(neg_words), _any(pre))


def _any(pre: list[str]) -> bool:
    """'any block', 'a block': any object left over will do."""
    return any(w in ("any", "a", "an", "whichever") for w in pre)


def in_destination(text: str) -> bool:
    """Whether a place's negation sits in its destination ("put it on the block that is not green")."""
    words = text.split()
    if not words or lx.ACTION_WORDS.get(words[0]) != "place":
        return False
    neg = next((k for k, w in enumerate(words) if w in ("not", "but", "except", "excluding")), None)
    rel = next((k for k, w in enumerate(words) if w in ("on", "onto", "into", "next", "beside", "near", "behind",
                                                         "left", "right", "in", "to")), None)
    return neg is not None and rel is not None and rel < neg


__all__ = ["Negated", "split", "in_destination"]
