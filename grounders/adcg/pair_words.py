"""A touching pair or a loner said first as a statement, then which of it to take, read as one plain
description the grammar knows:

    in the long row two blocks are touching, give me the right one of them
                                            -> give me the rightmost touching block in the long row
    the back row has a pair pushed together - of the two, the one on the left
                                            -> take the leftmost touching block in the back row
    in that row, two touch and one stands apart - the one standing apart
                                            -> take the apart block in that row

The statement names the pair ("two ... touching", "a pair", "the 2 touching ones", "the green blocks
that are touching") and, anywhere before the pick, the structure it sits in or a place on the table
("in front"; neither said, the touching pair anywhere); said without a break, the pick starts at the last
command verb after the pair ("the two ... touching pick the left one"); the pick says a side ("the right one", "whichever is
further from me", "the nearer one of that pair") or that it stands apart. The pair's colour and
kind words carry over; words the lexicon does not know (the look of a hand-laid line) do not.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders.adcg import pair_units, structure_words

_SEPARATOR = re.compile(r"\s*(?:[,;:!?()]|\.+(?:\s|$)|\s-+\s|\s*—\s*)\s*")
_PAIR = re.compile(r"\b(?:two|2|pair|couple|both)\b")
# where the pick points: the first of these said in it
_SIDES = (
    (re.compile(r"\b(?:right|rightmost|right-hand)\b"), "rightmost"),
    (re.compile(r"\b(?:left|leftmost|left-hand)\b"), "leftmost"),
    (re.compile(r"\b(?:near|nearer|nearest|close|closer|closest)\b"), "nearest"),
    (re.compile(r"\b(?:far|farther|farthest|further|furthest|away)\b"), "farthest"),
    (re.compile(r"\b(?:top|upper|higher|highest)\b"), "top"),
    (re.compile(r"\b(?:bottom|lower|lowest)\b"), "bottom"),
)
_PICK = re.compile(r"\b(?:one|block|cube|whichever|which|leftmost|rightmost|nearest|closest|farthest|furthest)\b")  # "take the leftmost"
_OF_PAIR = re.compile(r"\b(?:of|from)\s+(?:them|those|these|that|the)(?:\s+(?:two|2|touching|pair))*\b")
_ACTION = re.compile(r"\b(take|grab|get|pick\s+up|pick|lift|give\s+me|hand\s+me|point\s+at|point\s+to|show\s+me|touch)\b")
_STRUCTURE = re.compile(rf"\b((?:[\w'-]+\s+){{0,3}}?)({'|'.join(sorted(lx.CONTAINER_WORDS, key=len, reverse=True))})\b")
_KEEP = set(lx.COLOR_WORDS) | set(lx.EXTENT_WORDS) | set(lx.DIRECTION_WORDS) | set(lx.SIZE_WORDS) | {
    "far", "near", "back", "front"}
_NEAR_ME = re.compile(r"\s+(?:near|nearest|close|closest)\s+(?:to\s+)?me\b")
_CUT = {"the", "a", "an", "of", "in", "at", "on", "from", "that", "this", "my", "your"}  # the structure's words follow the last


def _structure(clauses: list[str]) -> str | None:
    """'in the long row' from the first clause naming a (singular) structure, its known words only."""
    for clause in clauses:
        for m in _STRUCTURE.finditer(clause):
            if m[2] in lx.PLURAL_NOUNS:
                continue
            words = m[1].split()
            cut = max((k + 1 for k, w in enumerate(words) if w in _CUT), default=0)
            before = [w for w in words[cut:] if w in _KEEP]
            if _NEAR_ME.match(clause[m.end():]):
                before.insert(0, "near")  # "the row near me"
            return " ".join(["in the", *before, m[2]])
    return None


def _attributes(said: str) -> list[str]:
    """The colour and size words said before the pick ('two white blocks are touching', 'the pair of
    reds'), once each."""
    words = [w[:-1] if w.endswith("s") and w[:-1] in lx.COLOR_WORDS else w for w in said.split()]
    return list(dict.fromkeys(w for w in words if w in lx.COLOR_WORDS or w in lx.SIZE_WORDS))


# several things said touching, with no number: "the green blocks that are touching"
_PLURAL = re.compile(rf"\b(?:{'|'.join(sorted(lx.PLURAL_NOUNS, key=len, reverse=True))})\b")
# where a pair named with no structure stands: "the two blue blocks in front that are touching"
_PLACE = re.compile(r"\b(?:in|at|on)\s+(?:the\s+)?(?:front|back|far|near)(?:\s+(?:left|right))?\b"
                    r"(?:\s+(?:side|end|edge|corner))?|\b(?:on|at|to)\s+(?:the|my|your)\s+(?:left|right)\b")
_BARE_TOUCH = re.compile(r"\b((?:two|2|pair|couple)\s+(?:[\w-]+\s+){0,2}?)(?:touch|touches)\b")  # "two blocks touch"


def restate(text: str) -> str:
    """The text read as one plain description when it states a touching pair or a loner and then picks
    from it; otherwise unchanged."""
    if pair_units.names_pair(text.lower()):
        return text  # "the left block of the pair on the right": a pair as a unit, pair_units.py
    said = _BARE_TOUCH.sub(r"\1touching", structure_words.touching(text))
    clauses = _clauses(said)
    if len(clauses) < 2:
        return text
    pick_at = next((k for k in range(len(clauses) - 1, 0, -1) if _PICK.search(clauses[k])), None)
    if pick_at is None:
        return text
    pick = " ".join(clauses[pick_at:])
    if any(lx.ACTION_WORDS.get(w) == "place" for w in said.split()):
        return text  # a move: where it goes is the move reader's (moves.py)
    before = clauses[:pick_at]
    if not any("touching" in c.split() and (_PAIR.search(c) or _PLURAL.search(c)) for c in before):
        return text
    structure = _structure(before + [pick])
    if structure is None:  # no structure named: the pair stands where the statement puts it, or anywhere
        place = _PLACE.search(" ".join(before))
        structure = place[0] if place else ""
    act = _ACTION.search(said)
    verb = act[1] if act else "take"
    plain_pick = structure_words.plain(pick)
    if "apart" in plain_pick.split():
        return f"{verb} the apart block {structure}"
    side = next((word for pattern, word in _SIDES if pattern.search(_OF_PAIR.sub(" ", pick))), None)
    if side is None:
        return text
    return " ".join([verb, "the", side, "touching", *_attributes(" ".join(before)), "block", structure]).strip()


def _clauses(said: str) -> list[str]:
    """The statement and the pick: the clauses between separators or, where the line has none (as
    dictated: "the two blocks in the back row that are touching pick the left one"), the words before
    and from the last command verb said after the pair."""
    clauses = [c for c in _SEPARATOR.split(said) if c]
    if len(clauses) >= 2:
        return clauses
    touch = said.find("touching")
    verbs = [m for m in _ACTION.finditer(said) if touch >= 0 and m.start() > touch]
    if not verbs:
        return clauses
    cut = verbs[-1].start()
    return [said[:cut].strip(), said[cut:].strip()]


__all__ = ["restate"]
