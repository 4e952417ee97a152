"""Asides people add to a description that a known word already says, read before the words are split.

    similes   "crooked as my old fence", "like a little staircase", "like a wall": a comparison
              with a thing that is not on the table (its noun is no word the grounders know)
              names no object; it goes, with a note, so that its words ("little") are not read
              as the object's. A comparison whose noun is known ("like the red one") stays.
    touching  "pressed together", "pushed up against each other", "squeezed together": the
              structure word "touching" (lexicon.TOUCH_WORDS), which the grounders read.
    shapes    how a hand-laid structure runs, said as a clause or a piece of its own ("the row that
              bends a bit", "the one that sort of climbs away as it goes to my right", "- it slants
              toward me -", "curving off to my right at the far end", "the column which is bending"):
              every structure a person lays is a little off and is recognised whatever its wobble
              (lexicon.SHAPE_WORDS), so the clause picks nothing out; it goes, with a note, so that
              its direction words ("away", "my right") are not read as the object's place.
    remarks   a piece between breaks that opens with a subject of its own and names nothing
              on the table (", my eyes aren't what they were", "- he'd want his tea", "otherwise
              tell me", "it's a long way up"): it says how the person feels or why, never which
              object; a piece with a word of a kind, colour, size, place or count stays.
`read(text, known)` returns (text, notes); input is lower-cased.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_BREAK = r"(?=\s*(?:[,;.!?()\u2014\u2013]|\s-+\s|$))"
_SIMILE = re.compile(r"[\s,]*\b(?:just\s+)?(?:like|as)\s+(?P<np>(?:a|an|my|your|our|some|the)\s+(?:[a-z']+\s+){0,3}"
                     r"(?P<noun>[a-z]+))" + _BREAK)
_TOUCHING = re.compile(r"\b(?:pressed|pushed|squeezed|squashed|jammed|packed|butted|squished|snuggled)\s+(?:up\s+)?"
                       r"(?:together|against\s+each\s+other|against\s+one\s+another)\b")


# Verbs for how a line or a tower runs off straight; "leans against" / "leans on" is a relation, not a shape.
_SHAPE_VERB = (r"(?:bend|bends|bending|bent|curve|curves|curving|curved|climb|climbs|climbing|slant|slants|slanting|"
               r"slope|slopes|sloping|lean|leans|leaning|veer|veers|veering|drift|drifts|drifting|wobble|wobbles|"
               r"wobbling|zigzag|zigzags|zigzagging|tilt|tilts|tilting|kink|kinks|kinking|wander|wanders|wandering|"
               r"snake|snakes|snaking|arc|arcs|arcing|bow|bows|bowing|sag|sags|sagging)\b(?!\s+(?:against|on|onto|into)\b)")
_HEDGE = r"(?:(?:sort|kind)\s+of\s+|a\s+(?:bit|little)\s+|slightly\s+|just\s+|gently\s+|really\s+)?"
_START = r"(?:(?:starts|begins|starting|beginning|start|begin)\s+(?:to\s+)?)?"
_COMMAND = "|".join(sorted((w for w in lx.ACTION_WORDS if w.isalpha()), key=len, reverse=True))
# a clause runs to the next break, or to the command said straight after it ("... that zigzags a bit take the ...")
_CLAUSE_TO_BREAK = (r"[^,;:.!?()\u2014\u2013]*?(?=\s*(?:[,;:.!?()\u2014\u2013]|\s-+\s|$)|\s+(?:(?:please|pls|now|then)\s+)?"
                    rf"(?:{_COMMAND})\b)")
_SHAPE_CLAUSE = re.compile(rf"\s*\b(?:that|which|who)\s+(?:is\s+|are\s+|'s\s+|s\s+)?{_HEDGE}{_START}{_HEDGE}"
                           rf"{_SHAPE_VERB}{_CLAUSE_TO_BREAK}")
_SHAPE_PIECE = re.compile(rf"^(?:and\s+|but\s+)?(?:(?:it|they|which|that)(?:\s+(?:is|are))?\s+|it's\s+|they're\s+)?{_HEDGE}"
                          rf"{_START}{_HEDGE}{_SHAPE_VERB}")


def _shapes(text: str, notes: list[str]) -> str:
    """`text` without the clauses and pieces that say how a structure runs (see the module docstring)."""
    def clause(m: re.Match) -> str:
        notes.append(f"left out '{m[0].strip()}': how the structure runs, it picks nothing out")
        return ""
    text = _SHAPE_CLAUSE.sub(clause, text)
    parts = _PIECES.split(text)
    out = [parts[0]]
    for k in range(1, len(parts) - 1, 2):
        piece = parts[k + 1].strip()
        if piece and _SHAPE_PIECE.match(piece):
            notes.append(f"left out '{piece}': how the structure runs, it picks nothing out")
            continue
        out += [parts[k], parts[k + 1]]
    return "".join(out)


_PIECES = re.compile(r"(\s*(?:[,;.!?\u2014\u2013]+|\s-+)\s*)")
_OWN_SUBJECT = re.compile(r"^(?:my|his|her|our|their|he|she|we|they|he'd|she'd|we'd|they'd|he's|she's|it's|it\s+is|"
                          r"that's|i'm|i've|i'll|it'll|otherwise|mind|though)\b")
_CONTENT = (set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS) | set(lx.COLOR_WORDS)
            | set(lx.SIZE_WORDS) | set(lx.SIZE_SUPERLATIVES) | set(lx.DIRECTION_WORDS) | set(lx.ORDINAL_WORDS)
            | set(lx.NUMBER_WORDS) | set(lx.PLACE_NOUNS) | set(lx.EXTENT_WORDS) | set(lx.CONTAINER_WORDS)
            | {w for w in lx.RELATION_WORDS if w not in ("of", "to", "at", "in", "on", "from")} | {"it", "them", "one"})
_WAY_UP = re.compile(r"\ba\s+long\s+way\s+(?:up|down|off|over)\b")  # "it's a long way up": no structure's length


def _remarks(text: str, known: frozenset[str], notes: list[str]) -> str:
    """`text` without the pieces that are remarks (see the module docstring); the first piece stays."""
    parts = _PIECES.split(text)
    out = [parts[0]]
    for k in range(1, len(parts) - 1, 2):
        piece = parts[k + 1].strip()
        words = re.findall(r"[a-z0-9']+", _WAY_UP.sub("", piece))
        remark = (bool(piece) and _OWN_SUBJECT.match(piece) is not None and k + 1 > 1
                  and not any(w in _CONTENT or (w in known and w not in lx.FUNCTION_WORDS and w not in _SKIP)
                              for w in words[1:]))
        if remark:
            notes.append(f"left out '{piece}': a remark, it names no object")
            continue
        out += [parts[k], parts[k + 1]]
    return "".join(out)


# Known words a remark may hold that name nothing ("want", "need", "get": verbs of the person).
_SKIP = set(lx.ACTION_WORDS) | {"s", "d", "ll", "ve", "m", "re", "is", "are", "was", "were", "a", "an", "the", "that", "this"}


def read(text: str, known: frozenset[str]) -> tuple[str, list[str]]:
    """(text with similes left out and touching phrases read, notes)."""
    notes: list[str] = []

    def simile(m: re.Match) -> str:
        if m["noun"] in known:
            return m[0]
        notes.append(f"left out '{m[0].strip(' ,')}': a comparison, it names no object")
        return ""
    text = _SIMILE.sub(simile, text)
    text = _shapes(text, notes)
    text = _remarks(text, known, notes)
    for m in list(_TOUCHING.finditer(text)):
        notes.append(f"read '{m[0]}' as 'touching'")
    return _TOUCHING.sub("touching", text), notes


def shapes(text: str) -> tuple[str, list[str]]:
    """(`text` without what it says about how a structure runs, notes): for a reader whose first rewrites
    would take a shape clause's direction words for the object's (the ADCG grounder, before its scopes)."""
    notes: list[str] = []
    return _shapes(text.lower(), notes), notes


__all__ = ["read", "shapes"]
