"""Asides people add to a description that a known word already says, read before the words are split.

    similes   "crooked as my old fence", "like a little staircase", "like a wall": a comparison
              with a thing that is not on the table (its noun is no word the grounders know)
              names no object; it goes, with a note, so that its words ("little") are not read
              as the object's. A comparison whose noun is known ("like the red one") stays.
    touching  "pressed together", "pushed up against each other", "squeezed together": the
              structure word "touching" (lexicon.TOUCH_WORDS), which the grounders read.
`read(text, known)` returns (text, notes); input is lower-cased.
"""

from __future__ import annotations

import re

_BREAK = r"(?=\s*(?:[,;.!?()\u2014\u2013]|\s-+\s|$))"
_SIMILE = re.compile(r"[\s,]*\b(?:just\s+)?(?:like|as)\s+(?P<np>(?:a|an|my|your|our|some|the)\s+(?:[a-z']+\s+){0,3}"
                     r"(?P<noun>[a-z]+))" + _BREAK)
_TOUCHING = re.compile(r"\b(?:pressed|pushed|squeezed|squashed|jammed|packed|butted|squished|snuggled)\s+(?:up\s+)?"
                       r"(?:together|against\s+each\s+other|against\s+one\s+another)\b")


def read(text: str, known: frozenset[str]) -> tuple[str, list[str]]:
    """(text with similes left out and touching phrases read, notes)."""
    notes: list[str] = []

    def simile(m: re.Match) -> str:
        if m["noun"] in known:
            return m[0]
        notes.append(f"left out '{m[0].strip(' ,')}': a comparison, it names no object")
        return ""
    text = _SIMILE.sub(simile, text)
    for m in list(_TOUCHING.finditer(text)):
        notes.append(f"read '{m[0]}' as 'touching'")
    return _TOUCHING.sub("touching", text), notes


__all__ = ["read"]
