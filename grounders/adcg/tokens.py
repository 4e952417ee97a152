"""Raw text -> clean tokens: NLTK's data-free Treebank tokenizer, filler removal, multi-word joins.

`tokenize(text)` never raises: control characters are dropped, the text is cut to
`MAX_CHARS`, punctuation goes, politeness ("could you please", "pls") goes, and
multi-word prepositions and verbs ("next to", "in front of", "point at") become one
token each (NLTK's `MWETokenizer`), so the grammar stays small.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from nltk.tokenize import MWETokenizer, TreebankWordTokenizer

from grounders.lexicon import FILLER_PHRASES, MWES

MAX_CHARS = 400  # a spoken instruction; longer text is cut (and the cut is reported)
MAX_TOKENS = 30  # keeps CKY (cubic in length) within its time budget

_TREEBANK = TreebankWordTokenizer()
_MWE = MWETokenizer(MWES, separator="_")
_WORDLIKE = re.compile(r"^[a-z0-9][a-z0-9_'\-]*$")
# Fillers removed only at the start: elsewhere they carry meaning ("in front of the robot").
_LEADING_ONLY = {("robot",), ("ok",), ("okay",), ("hey",), ("now",)}


@dataclass(frozen=True)
class Tokens:
    """The words the parser sees, plus what cleaning did to the text (for `Grounding.notes`)."""

    words: tuple[str, ...]
    notes: tuple[str, ...] = ()


def _clean(text: str) -> tuple[str, list[str]]:
    notes = []
    if not isinstance(text, str):
        text = "" if text is None else str(text)
    if len(text) > MAX_CHARS:
        notes.append(f"text cut from {len(text)} to {MAX_CHARS} characters")
        text = text[:MAX_CHARS]
    stripped = "".join(ch if unicodedata.category(ch)[0] != "C" else " " for ch in text)
    if stripped != text:
        notes.append("control characters removed")
    return stripped.lower().replace("’", "'"), notes


def _by_first_word(phrases) -> dict[str, list[tuple[str, ...]]]:
    """Phrases by their first word, longest first."""
    table: dict[str, list[tuple[str, ...]]] = {}
    for phrase in sorted(phrases, key=len, reverse=True):
        table.setdefault(phrase[0], []).append(phrase)
    return table


_FILLERS_BY_FIRST = _by_first_word(FILLER_PHRASES)


def _drop_fillers(words: list[str]) -> list[str]:
    out, i = [], 0
    while i < len(words):
        for phrase in _FILLERS_BY_FIRST.get(words[i], ()):
            if tuple(words[i:i + len(phrase)]) == phrase and (i == 0 or phrase not in _LEADING_ONLY):
                i += len(phrase)
                break
        else:
            out.append(words[i])
            i += 1
    return out


def tokenize(text: str) -> Tokens:
    """Tokens for the tagger and parser; never raises.

    Args:
        text: the user's instruction, any string.

    Returns:
        `Tokens` with lower-case words (fillers removed, multi-word expressions joined)
        and notes on anything that was cut or dropped.
    """
    clean, notes = _clean(text)
    words = [w for w in _TREEBANK.tokenize(clean) if _WORDLIKE.match(w)]
    words = [w.strip("'") or w for w in words]
    # "next-to-last", "upper-left", "nearest-but-one": the parts, which the MWE joins re-join where known.
    words = [part for w in words for part in (w.split("-") if "-" in w.strip("-") else [w]) if part]
    words = _MWE.tokenize(_drop_fillers(words))
    if len(words) > MAX_TOKENS:
        notes.append(f"only the first {MAX_TOKENS} of {len(words)} words were read")
        words = words[:MAX_TOKENS]
    return Tokens(tuple(words), tuple(notes))


__all__ = ["Tokens", "tokenize", "MAX_CHARS", "MAX_TOKENS"]
