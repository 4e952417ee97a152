"""Penn POS tagger trained on the project's own tagged corpus (NLTK's pretrained data is offline).

Backoff chain (NLTK taggers): bigram -> unigram (both learned from the corpus) -> lexicon
(closed-class words and every concept word of `lexicon.py`) -> suffix/shape rules
(`RegexpTagger`) -> NN. Every word gets a tag; none raises. The learned tables save to
and load from plain JSON.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable, Sequence

from nltk.tag import BigramTagger, RegexpTagger, UnigramTagger
from nltk.tag.sequential import ContextTagger

from grounders import lexicon as lx

# Shape and suffix backoff for words neither the corpus nor the lexicon knows.
SHAPE_RULES = [
    (r"^\d+(st|nd|rd|th)$", "JJ"),
    (r"^\d+([.,]\d+)?$", "CD"),
    (r".*_(of|to|at)$", "IN"),
    (r".*most$", "JJS"),
    (r".*est$", "JJS"),
    (r".*(ous|ful|ish|ive|ic|al|ble)$", "JJ"),
    (r".*ly$", "RB"),
    (r".*ing$", "VBG"),
    (r".*ed$", "VBN"),
    (r".*[^s]s$", "NNS"),
    (r".*", "NN"),
]


def lexicon_tags() -> dict[str, str]:
    """The tag each lexicon word gets when the corpus never showed it."""
    tags: dict[str, str] = {}
    for word in lx.KIND_WORDS:
        tags[word] = "NNS" if word in lx.PLURAL_NOUNS else "NN"
    for word in lx.CONTAINER_WORDS:
        tags[word] = "NNS" if word in lx.PLURAL_NOUNS else "NN"
    for word in lx.GENERIC_NOUNS:
        tags[word] = "NNS" if word in lx.PLURAL_NOUNS else "NN"
    for table in (lx.COLOR_WORDS, lx.SIZE_WORDS):
        tags.update({w: "JJ" for w in table})
    tags.update({w: "JJS" for w in lx.SIZE_SUPERLATIVES})
    tags.update({w: ("JJS" if w in lx.SUPERLATIVE_DIRECTIONS else "JJ") for w in lx.DIRECTION_WORDS})
    tags.update({w: "CD" for w in lx.NUMBER_WORDS})
    tags.update({w: "JJ" for w in lx.ORDINAL_WORDS})
    tags.update({w: "IN" for w in lx.RELATION_WORDS})
    tags.update({w: "VB" for w in lx.ACTION_WORDS})
    for word in (*lx.EXTENT_WORDS, *lx.SHAPE_WORDS, *lx.APART_WORDS):  # "the longer row", "the touching row", "the leaning tower"
        tags.setdefault(word, "JJ")
    tags.update(lx.CLOSED_TAGS)
    for table in (lx.LAYOUT_NOUNS, lx.LEVEL_NOUNS, lx.COUNTING_WORDS, lx.GAP_WORDS):  # read by board.py, counting.py, moves.py
        tags.update({w: t for w, t in table.items() if w not in tags})
    return tags


class Tagger:
    """Bigram -> unigram -> lexicon -> shape backoff, mapped onto the grammar's tag set.

    Tags outside `lexicon.TAGSET` (RB, VBG, ...) map to the nearest tag the grammar knows,
    so the parser never meets a terminal it lacks.
    """

    _MAP = {"RB": "JJ", "VBG": "JJ", "VBN": "JJ", "VBD": "VB", "VBZ": "VB", "VBP": "VB", "NNP": "NN",
            "JJR": "JJ", "RBS": "JJS", "PRP$": "PRP$"}

    def __init__(self, unigram: dict[str, str], bigram: dict[tuple[str, str], str]) -> None:
        self.unigram, self.bigram = unigram, bigram
        shape = RegexpTagger(SHAPE_RULES)
        self._lexicon = lexicon_tags()
        lexical = UnigramTagger(model=self._lexicon, backoff=shape)
        learned = UnigramTagger(model=unigram, backoff=lexical)
        self._tagger = BigramTagger(model={((p,), w): t for (p, w), t in bigram.items()}, backoff=learned)

    @classmethod
    def train(cls, sentences: Iterable[Sequence[tuple[str, str]]], cutoff: int = 1) -> Tagger:
        """Learn the unigram and bigram tables from tagged sentences [(word, tag), ...]."""
        sents = [list(s) for s in sentences]
        uni = UnigramTagger(sents, cutoff=0)
        bi = BigramTagger(sents, cutoff=cutoff)
        unigram = _table(uni)
        bigram = {(ctx[0][0] if ctx[0] else "", ctx[1]): tag for ctx, tag in _table(bi).items()}
        return cls(unigram, bigram)

    def tag(self, words: Sequence[str]) -> list[str]:
        """One tag from the grammar's tag set per word; never raises."""
        if not words:
            return []
        tags = [t or "NN" for _, t in self._tagger.tag(list(words))]
        tags = [t if t in lx.TAGSET else self._MAP.get(t, "NN") for t in tags]
        # One Brill-style patch a left-to-right bigram cannot learn: a direction word right
        # before a noun modifies it ("the left tower"), whatever the word before it was.
        # Likewise a direction word with no noun after it is the noun ("from the top"), and
        # a command's first word that names an action is its verb ("stack it on ...").
        for i, word in enumerate(words):
            nxt = tags[i + 1] if i + 1 < len(words) else None
            if word in lx.DIRECTION_WORDS and tags[i] in ("NN", "JJ") and word not in lx.SUPERLATIVE_DIRECTIONS:
                tags[i] = "JJ" if nxt in ("NN", "NNS", "JJ") else "NN"
            elif (tags[i] == "NN" and nxt in ("NN", "NNS", "JJ") and word not in self.unigram
                  and word not in self._lexicon):
                tags[i] = "JJ"  # an unknown word before a noun modifies it ("the glorpy block")
        if words[0] in lx.ACTION_WORDS and len(words) > 1 and tags[1] in ("DT", "PRP", "RP", "PRP$", "CD", "JJ"):
            tags[0] = "VB"
        return tags

    def to_dict(self) -> dict:
        return {"unigram": self.unigram, "bigram": [[p, w, t] for (p, w), t in sorted(self.bigram.items())]}

    @classmethod
    def from_dict(cls, data: dict) -> Tagger:
        return cls(dict(data["unigram"]), {(p, w): t for p, w, t in data["bigram"]})


def _table(tagger: ContextTagger) -> dict:
    """A trained NLTK context tagger's context -> tag table, through its public JSON encoding
    (whose keys are the contexts' reprs)."""
    table = tagger.encode_json_obj()[0]
    return {ast.literal_eval(context): tag for context, tag in table.items()}

__all__ = ["Tagger", "lexicon_tags", "SHAPE_RULES"]
