"""What people say about a structure and its members, read as the plain forms the grammar knows.

    the taller of the two towers          -> the taller tower
    the far end of the column             -> the farthest one of the column
    the top of the short stack            -> the top one of the short stack
    the row of blocks that are touching   -> the touching row of blocks
    the green block on top of the tower   -> the top green block of the tower   (not after a place verb)

A part noun ("end", "top", "middle") names the member at that place only when a structure word
follows it; after a preposition ("put it at the far end of the row") it names a place, which the
move reader (moves.py) handles, so it is left alone.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_WORDS = lambda table: "|".join(sorted(table, key=len, reverse=True))  # noqa: E731 (a regex alternation)
_CONTAINER = _WORDS(lx.CONTAINER_WORDS)
_PLURAL_CONTAINER = _WORDS(w for w in lx.CONTAINER_WORDS if w in lx.PLURAL_NOUNS)
_SINGULAR = {w: next((s for s, t in lx.CONTAINER_WORDS.items() if t == lx.CONTAINER_WORDS[w] and s not in lx.PLURAL_NOUNS
                     and s[0] == w[0]), w[:-1]) for w in lx.CONTAINER_WORDS if w in lx.PLURAL_NOUNS}
_EXTENT = _WORDS(lx.EXTENT_WORDS)
_KIND = _WORDS(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_COUNT = r"(?:(?:two|three|four|five|both|2|3|4|5)\s+)?"
_DET = r"(?:the|that|this|these|those)"

# "the longer of the two rows", "the shortest one of the stacks"
_PARTITIVE = re.compile(rf"\b{_DET}\s+({_EXTENT})\s+(?:one\s+)?(?:of|among)\s+{_DET}\s+{_COUNT}({_PLURAL_CONTAINER})\b")

# "the row of blocks that are touching", "the row of touching blocks", "the spread out group"
_SPACING_AFTER = re.compile(
    rf"\b({_CONTAINER})\s+of\s+((?:\w+\s+){{0,2}}?(?:{_KIND}))\s+(?:that\s+|which\s+)?(?:are\s+|is\s+)?"
    r"(touching|touch|spread\s+out|spaced\s+out|spaced\s+apart|close\s+together|packed\s+together)(?:\s+each\s+other)?\b")
_SPACING_BEFORE = re.compile(rf"\b({_CONTAINER})\s+of\s+(touching|packed|loose|spread[\s-]out|spaced[\s-]out)\s+")
_SPACED_OUT = re.compile(r"\b(?:spread|spaced)[\s-](?:out|apart)\b")
_SPACING_WORD = {"touch": "touching", "touching": "touching", "close together": "tight", "packed together": "packed"}

# "the far end of the column", "the very top of the tall tower", "the middle of the row"
_PREPOSITIONS = {"at", "to", "on", "onto", "from", "by", "near", "past", "beyond", "toward", "towards", "into", "off",
                 "beside", "in", "of", "next_to", "close_to", "behind"}
_END_SIDE = {"left": "leftmost", "leftmost": "leftmost", "right": "rightmost", "rightmost": "rightmost",
             "near": "nearest", "nearer": "nearest", "nearest": "nearest", "close": "nearest", "closest": "nearest",
             "front": "nearest", "far": "farthest", "farther": "farthest", "farthest": "farthest", "back": "farthest",
             "top": "top", "upper": "top", "bottom": "bottom", "lower": "bottom"}
_PART = re.compile(
    rf"(^|\S+\s+)(?:the\s+)?(?:very\s+)?(?:({_WORDS(_END_SIDE)})\s+)?(end|top|bottom|middle|centre|center)\s+"
    rf"(of|in|on)\s+(?={_DET}\s+(?:[\w-]+\s+){{0,4}}?(?:{_CONTAINER})\b)")
# "the green block on top of the short tower" (a description, not a destination)
_ON_TOP = re.compile(rf"\bthe\s+((?:[\w-]+\s+){{0,3}}?(?:{_KIND}))\s+(?:on|at)\s+(?:the\s+)?top\s+of\s+"
                     rf"(?={_DET}\s+(?:[\w-]+\s+){{0,3}}?(?:{_CONTAINER})\b)")


# "the shorter stack, the one with only two blocks in it" -> "the shorter stack of two"
_APPOSITION = re.compile(
    rf"\b({_CONTAINER})\s*,?\s+(?:the\s+one\s+)?(?:with|that\s+has|that\s*'?s|that\s+is|which\s+has|which\s+is)\s+"
    r"(?:only\s+|just\s+)?(\w+)\s+(?:blocks?|cubes?|boxes|high|tall|long|in\s+it)(?:\s+in\s+it)?\b")
# "short row left end", "tall tower 2nd from top", "short towers top block": a structure named first,
# with no comma, then its member (a possessive without its apostrophe).
_MEMBER_WORDS = {"end", "top", "bottom", "middle", "centre", "center", "one", "1", "block", "cube", "piece",
                 "leftmost", "rightmost", "nearest", "farthest", "furthest", "closest", "highest", "lowest", "first",
                 "last", "left", "right", "far", "near", "front", "back", "upper", "lower", "2nd", "3rd", "second",
                 "third", "next_to_last", "penultimate"}
_LEADING = re.compile(
    rf"^(?:the\s+)?((?:[\w-]+\s+){{0,2}}?(?:{_CONTAINER}))(?:'s|s'|s)?\s+"
    rf"(?=(?:{_WORDS(_MEMBER_WORDS)})\b)(.+)$")


def _member_first(text: str) -> str:
    """'short row left end' -> 'the left end in the short row' (only when the rest names no structure
    and no action: 'tower of three' or 'row then ...' stay as they are)."""
    m = _LEADING.match(text)
    if m is None:
        return text
    structure, member = m[1], m[2].strip()
    words = member.split()
    if (any(w in lx.CONTAINER_WORDS or w in lx.ACTION_WORDS for w in words)
            or any(w in lx.ACTION_WORDS for w in structure.split()) or words[0] in _PREPOSITIONS):
        return text
    head = structure.split()[-1]
    if head in _SINGULAR:  # "towers top block": "tower's"
        structure = structure[: -len(head)] + _SINGULAR[head]
    return f"the {member} in the {structure}"


def plain(text: str) -> str:
    """The text with structure phrases rewritten to their plain forms (unchanged when none applies)."""
    text = _member_first(_APPOSITION.sub(lambda m: f"{m[1]} of {m[2]}", text))
    text = _PARTITIVE.sub(lambda m: f"the {m[1]} {_SINGULAR.get(m[2], m[2])}", text)
    text = _SPACING_AFTER.sub(lambda m: f"{_spacing(m[3])} {m[1]} of {m[2]}", text)
    text = _SPACING_BEFORE.sub(lambda m: f"{_spacing(m[2])} {m[1]} of ", text)
    text = _SPACED_OUT.sub("spread", text)
    text = _PART.sub(_part, text)
    if not any(lx.ACTION_WORDS.get(w) == "place" for w in text.split()):
        text = _ON_TOP.sub(lambda m: f"the top {m[1]} of ", text)
    return text


def _spacing(said: str) -> str:
    said = " ".join(said.split())
    if said.startswith(("spread", "spaced")) or said == "loose":
        return "spread"
    return _SPACING_WORD.get(said, said)


def _part(m: re.Match) -> str:
    before = m[1]
    if before.strip() in _PREPOSITIONS:
        return m[0]
    side, part = m[2], m[3]
    if part == "end":
        word = _END_SIDE[side] if side else "end"
    else:
        word = "middle" if part in ("centre", "center") else part
    return f"{before}the {word} one {m[4]} "


__all__ = ["plain"]
