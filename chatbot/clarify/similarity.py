"""METEOR between two descriptions (section 5.1's informativeness): nltk, exact and stem matches.

nltk's `meteor_score` also matches WordNet synonyms. We pass it a reader with no
synonyms instead of WordNet, on purpose: the descriptions compared here all come from
one describer, which names kinds, colours and sizes by the scene's own words, and
WordNet joins none of those (over 5,151 pairs of "the <colour> <kind>" / "the <size>
<colour> mug" the scores are identical; only "block" / "cube", a word no describer
mixes in, would differ), while loading Debian's WordNet as `grounders/neural/meteor.py`
does costs about 6 s per process, paid by every dialog that uses the heuristic.
"""

from __future__ import annotations

from functools import lru_cache

from nltk.translate.meteor_score import meteor_score

from chatbot.clarify.answers import tokens


class _NoSynonyms:
    """Stands in for nltk's WordNet reader: no synonyms, so only exact and stem matches count."""

    def synsets(self, *args, **kwargs) -> list:
        return []


_NO_SYNONYMS = _NoSynonyms()


@lru_cache(maxsize=4096)
def meteor(reference: str, hypothesis: str) -> float:
    """METEOR of `hypothesis` against one `reference` (0..1); 0 when either is empty."""
    ref, hyp = tokens(reference), tokens(hypothesis)
    if not ref or not hyp:
        return 0.0
    return float(meteor_score([ref], hyp, wordnet=_NO_SYNONYMS))


__all__ = ["meteor"]
