"""Shorthand people type, read as the words the grounders know, each reading noted (issue 13).

One table, lexicon.ABBREVIATIONS, holds the shorthand that always means one word ("grn" ->
"green", "col" -> "column", "btm" -> "bottom"). A few need their context, read here:

    "blk"      "block", but "black" before a noun ("the blk cube") unless a colour comes
               before it ("the white blk one space left");
    "l", "r"   "left" / "right" where a side is said ("from the L", "to the R", "the L end",
               "further R"), never when a scene object carries that letter, and never where a
               shape is named ("the corner of the L", "the L's short arm": those still ask);
    "w/o"      "without"; "n't" contractions ("doesn't", "won't") -> "... not", and "doesn't
               say X" -> "is not labelled X" (the label cue the negation reads);
    "point it out" -> "point at it"; "get it out" -> "get it"; "count together" -> "count";
    "X for Y"  a spelled letter ("the K, K for kitten", "D as in dog"): the aside goes.
`expand_text(text)` works on the raw line (the slash and apostrophe are still there),
`expand(words, labels, known)` on its words, `line(text, labels, known)` on a line whose
punctuation other rewrites still read; each returns what it changed as notes.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_NOUNS = set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS)
# A side letter follows these ("2nd from the L", "to the R", "one blk further R") ...
_SIDE_BEFORE = {"to", "from", "on", "at", "toward", "towards", "further", "farther", "more", "my", "your", "far",
                "the"}
# ... or precedes these ("the L end", "R side", "L hand corner").
_SIDE_AFTER = {"end", "ends", "side", "sides", "hand", "edge", "corner", "most", "of"}
_SIDE_LETTERS = {"l": "left", "r": "right"}
_NOT = {"can't": "can not", "won't": "will not", "shan't": "shall not", "ain't": "is not"}
_CONTRACTION = re.compile(r"\b([a-z]+)n't\b")
# "the mug that doesn't say dad" is "the mug that is not labelled dad": the negation reads a label cue.
_SAYS_NOT = re.compile(r"\b(?:does|do|did)\s+not\s+(?:say|read|show|bear)\b")
_WITHOUT = re.compile(r"\bw\s*/\s*o\b")  # viewpoint.rephrase spaces a slash out
# "the K, K for kitten", "D for dear, ha", "the M - M as in mother": the second letter and its word go.
_SPELLED = re.compile(r"(?P<sep>[\s,;\u2014\u2013-]+)(?P<l>[a-z])\s+(?:for|as\s+in|like\s+in)\s+(?P<w>[a-z]+)\b")


# "point it out to me" is "point at it"; "let's count together" counts all the same.
_POINT_OUT = re.compile(r"\bpoint\s+(?:(?P<o>it|them|that|this|those)\s+)?out\b(?:\s+to\s+me\b)?")
# "if you can get it out without toppling the rest": the object comes out of its place; 'out' says no more.
_GET_OUT = re.compile(r"\b(?P<v>get|take|pull|lift|slide|ease|wiggle)\s+(?P<o>it|them)\s+out\b(?!\s+of\b)")
_TOGETHER = re.compile(r"\b(?P<v>count|counting)\s+(?:it\s+)?(?:together|with\s+me)\b")


def expand_text(text: str) -> tuple[str, list[str]]:
    """(text with 'w/o', "n't" and a spelled letter read, notes); lower-cased input."""
    notes: list[str] = []
    if _WITHOUT.search(text):
        text = _WITHOUT.sub("without", text)
        notes.append("read 'w/o' as 'without'")
    for said, read in _NOT.items():
        if re.search(rf"\b{said}\b", text):
            text = re.sub(rf"\b{said}\b", read, text)
            notes.append(f"read '{said}' as '{read}'")
    for m in list(_CONTRACTION.finditer(text)):
        notes.append(f"read '{m[0]}' as '{m[1]} not'")
    text = _CONTRACTION.sub(r"\1 not", text)
    if _SAYS_NOT.search(text):
        text = _SAYS_NOT.sub("is not labelled", text)
        notes.append("read 'does not say' as 'is not labelled'")

    if _POINT_OUT.search(text):
        text = _POINT_OUT.sub(lambda m: "point at " + (m["o"] or ""), text).replace("point at  ", "point at ")
        notes.append("read 'point out' as 'point at'")
    if _GET_OUT.search(text):
        text = _GET_OUT.sub(lambda m: f"{m['v']} {m['o']}", text)
        notes.append("left out 'out' after 'get it': it says no more")
    if _TOGETHER.search(text):
        text = _TOGETHER.sub(lambda m: m["v"], text)
        notes.append("left out 'together': counting with someone counts the same")

    def spelled(m: re.Match) -> str:
        if not m["w"].startswith(m["l"]):
            return m[0]
        notes.append(f"left out '{m['l']} for {m['w']}': it spells the letter")
        return ""
    text = _SPELLED.sub(spelled, text)
    text = re.sub(r"^(?P<l>[a-z])\s+(?:for|as\s+in)\s+(?P<w>[a-z]+)\b",
                  lambda m: m["l"] if m["w"].startswith(m["l"]) else m[0], text)
    return text, notes


def _side_letter(words: list[str], k: int, labels: set[str]) -> str | None:
    """'left' / 'right' for a side letter at words[k] (see the module docstring), else None."""
    w = words[k]
    if w not in _SIDE_LETTERS or w in labels:
        return None
    before = words[k - 1] if k else None
    after = words[k + 1] if k + 1 < len(words) else None
    if after in _SIDE_AFTER and not (after == "of" and before not in ("the", "on", "at", "to")):
        return _SIDE_LETTERS[w]
    if before == "the":  # "from the L", "on the R", but not "of the L" (a shape) nor "the L" alone
        return _SIDE_LETTERS[w] if k >= 2 and words[k - 2] in _SIDE_BEFORE - {"the", "my", "your"} else None
    return _SIDE_LETTERS[w] if before in _SIDE_BEFORE else None


def _blk(words: list[str], k: int) -> str:
    """'block' after a colour ("the white blk one space left"), else 'black' before a noun ("blk
    cube"), else 'block'."""
    after = words[k + 1] if k + 1 < len(words) else None
    return "black" if after in _NOUNS and not (k and words[k - 1] in lx.COLOR_WORDS) else "block"


def _reading(words: list[str], k: int, labels: set[str], known: frozenset[str]) -> str | None:
    w = words[k]
    if w in labels or w in known:
        return None
    return (_blk(words, k) if w == "blk" else _side_letter(words, k, labels) if w in _SIDE_LETTERS
            else lx.ABBREVIATIONS.get(w))


def expand(words: list[str], labels: set[str], known: frozenset[str] = frozenset()) -> tuple[list[str], list[str]]:
    """(words with the shorthand read, notes); a scene label or a `known` word is left as typed."""
    out: list[str] = []
    notes: list[str] = []
    for k, w in enumerate(words):
        read = _reading(words, k, labels, known)
        if read is None:
            out.append(w)
            continue
        out.extend(read.split())
        notes.append(f"read '{w}' as '{read}'")
    return out, notes


_PIECE = re.compile(r"[a-z0-9#]+(?:'[a-z]+)?|[^a-z0-9#]+")


def line(text: str, labels: set[str], known: frozenset[str] = frozenset()) -> tuple[str, list[str]]:
    """(a lower-cased line with its shorthand read, punctuation kept, notes): for the rewrites that
    read a line before it is split into words ("wavy back row, middle blk")."""
    pieces = _PIECE.findall(text.lower())
    at = [i for i, p in enumerate(pieces) if p[0].isalnum() or p[0] == "#"]
    words = [pieces[i] for i in at]
    notes: list[str] = []
    for k, i in enumerate(at):
        read = _reading(words, k, labels, known)
        if read is not None:
            pieces[i] = read
            notes.append(f"read '{words[k]}' as '{read}'")
    return "".join(pieces), notes


__all__ = ["expand", "expand_text", "line"]
