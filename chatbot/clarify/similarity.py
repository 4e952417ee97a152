"""METEOR between two descriptions (section 5.1's informativeness), with or without WordNet.

nltk's `meteor_score` matches exact words, stems and WordNet synonyms. WordNet is a
separate nltk download; when it is missing we pass a reader with no synsets, so METEOR
still runs on exact and Porter-stem matches instead of failing.
"""

from __future__ import annotations

from functools import lru_cache

from nltk.translate.meteor_score import meteor_score

from chatbot.clarify.answers import tokens


class _NoSynonyms:
    """Stands in for nltk's WordNet reader: no synonyms, so only exact and stem matches count."""

    def synsets(self, *args, **kwargs) -> list:
        return []


@lru_cache(maxsize=1)
def _wordnet():
    try:
        from nltk.corpus import wordnet

        wordnet.synsets("cup")
        return wordnet
    except LookupError:
        return _NoSynonyms()


@lru_cache(maxsize=4096)
def meteor(reference: str, hypothesis: str) -> float:
    """METEOR of `hypothesis` against one `reference` (0..1); 0 when either is empty."""
    ref, hyp = tokens(reference), tokens(hypothesis)
    if not ref or not hyp:
        return 0.0
    return float(meteor_score([ref], hyp, wordnet=_wordnet()))


__all__ = ["meteor"]
