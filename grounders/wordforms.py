"""Inflected forms of known words: "bigger" is "big", "nearer" is "near", "spaces" is "space".

`base_form(word, vocabulary)` undoes an English inflection so that a form the grounder never
saw reads as the word it knows: comparatives and superlatives by suffix rules ("-er"/"-est",
a doubled consonant, "-ier" from "-y", "-r" after "e"), plurals and third persons ("-s") by
NLTK's Porter stemmer (data-free; its "-ing" and "-ed" reach too far: "rowing" is no row), and the few irregular forms in lexicon.IRREGULAR_FORMS. It returns
a word of `vocabulary` or None; it never guesses across meanings (the fuzzy typo matcher in
grounders/normalize.py does that, and reports ties).
"""

from __future__ import annotations

from functools import lru_cache

from nltk.stem import PorterStemmer

from grounders import lexicon as lx

_PORTER = PorterStemmer()


def _comparative_bases(word: str) -> list[str]:
    """Candidate bases of a comparative or superlative, most likely first."""
    out = []
    for suffix in ("est", "er"):
        if not word.endswith(suffix) or len(word) < len(suffix) + 2:
            continue
        stem = word[: -len(suffix)]
        out.append(stem)  # long -> longer
        if len(stem) > 2 and stem[-1] == stem[-2]:
            out.append(stem[:-1])  # big -> bigger
        if stem.endswith("i"):
            out.append(stem[:-1] + "y")  # tiny -> tinier
        out.append(stem + "e")  # close -> closer, large -> largest
    return out


@lru_cache(maxsize=64)
def _by_stem(vocabulary: frozenset[str]) -> dict[str, str]:
    """Porter stem -> the shortest vocabulary word with that stem."""
    table: dict[str, str] = {}
    for w in sorted(vocabulary, key=lambda v: (len(v), v)):
        if w.isalpha():
            table.setdefault(_PORTER.stem(w), w)
    return table


def base_form(word: str, vocabulary: frozenset[str]) -> str | None:
    """The known word `word` is an inflection of, else None (see the module docstring)."""
    if word in vocabulary or not word.isalpha() or len(word) < 4:
        return None
    irregular = lx.IRREGULAR_FORMS.get(word)
    if irregular in vocabulary:
        return irregular
    for base in _comparative_bases(word):
        if base in vocabulary and base != word:
            return base
    if not word.endswith("s"):
        return None  # "rowing" is no row, "topped" no top: only plurals and third persons go by the stemmer
    known = _by_stem(vocabulary).get(_PORTER.stem(word))
    return known if known and known != word else None


__all__ = ["base_form"]
