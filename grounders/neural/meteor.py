"""METEOR between a generated caption and the input expression (NLTK's `meteor_score`).

METEOR's synonym stage needs WordNet. NLTK's own WordNet data is not on this machine, and
NLTK 3.10 refuses data paths it was not told about; Debian's `wordnet-base`
(/usr/share/wordnet) has the database but not the `lexnames` file NLTK's reader opens
first. So `load_wordnet()` authorises that folder on `nltk.data.path`, and builds the
reader directly, serving `lexnames` (the 45 standard lexicographer files, generated
here) from memory. Where no WordNet can be had, METEOR falls back to exact and stem
matching plus the dataset's own one-word synonyms (cup = mug, tin = can, big = large:
`expressions.py`), so a region captioned "the medium cup" still matches "the mug", and
says so once on stderr.
"""

from __future__ import annotations

import functools
import io
import os
import sys
import warnings
from pathlib import Path

from nltk.stem.porter import PorterStemmer

WORDNET_DIRS = (os.environ.get("ROBOCHAT_WORDNET", ""), "/usr/share/wordnet")
# WordNet 3.0's lexicographer files in order (wndb(5WN) / lexnames(5WN)); NLTK wants "NN name pos".
_LEXNAMES = (
    "adj.all adj.pert adv.all noun.Tops noun.act noun.animal noun.artifact noun.attribute noun.body "
    "noun.cognition noun.communication noun.event noun.feeling noun.food noun.group noun.location "
    "noun.motive noun.object noun.person noun.phenomenon noun.plant noun.possession noun.process "
    "noun.quantity noun.relation noun.shape noun.state noun.substance noun.time verb.body verb.change "
    "verb.cognition verb.communication verb.competition verb.consumption verb.contact verb.creation "
    "verb.emotion verb.motion verb.perception verb.possession verb.social verb.stative verb.weather adj.ppl"
).split()
_POS_NUMBER = {"noun": 1, "verb": 2, "adj": 3, "adv": 4}
_NEEDED = ("data.noun", "index.noun", "data.adj", "index.adj", "data.verb", "index.verb", "data.adv",
           "index.adv", "noun.exc", "adj.exc", "verb.exc", "adv.exc")


def lexnames_text() -> str:
    """The `lexnames` file NLTK's WordNet reader expects, one 'index name pos' line per file."""
    return "".join(f"{i:02d}\t{name}\t{_POS_NUMBER[name.split('.')[0]]}\n" for i, name in enumerate(_LEXNAMES))


_STEMMER = PorterStemmer()


class _NoWordNet:
    """Stands in for WordNet when none is installed: no synsets, so METEOR matches exact words and stems."""

    def synsets(self, *args, **kwargs) -> list:
        return []


class _Lemma:
    def __init__(self, word: str) -> None:
        self._word = word

    def name(self) -> str:
        return self._word


class _Synset:
    def __init__(self, words: tuple[str, ...]) -> None:
        self._lemmas = [_Lemma(w) for w in words]

    def lemmas(self) -> list[_Lemma]:
        return self._lemmas


class SynonymTable:
    """The part of WordNet's interface NLTK's METEOR uses (`synsets(word)` -> lemmas' names), over word groups."""

    def __init__(self, groups: list[tuple[str, ...]]) -> None:
        self._synsets: dict[str, list[_Synset]] = {}
        for group in groups:
            # NLTK's METEOR looks synonyms up after its stem stage, on stemmed words ("larg"): know both forms.
            forms = tuple(dict.fromkeys((*group, *(_STEMMER.stem(w) for w in group))))
            synset = _Synset(forms)
            for word in forms:
                self._synsets.setdefault(word, []).append(synset)

    def synsets(self, word: str, *args, **kwargs) -> list[_Synset]:
        return self._synsets.get(word, [])


def dataset_synonyms() -> SynonymTable:
    """The one-word kind and size synonyms the expressions are generated with."""
    from grounders.neural.expressions import KIND_WORDS, SIZE_WORDS

    groups = [tuple(w for w in words if " " not in w) for words in (*KIND_WORDS.values(), *SIZE_WORDS.values())]
    return SynonymTable([g for g in groups if len(g) > 1])


def _reader_class():
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

    class DebianWordNetReader(WordNetCorpusReader):
        """NLTK's reader over Debian's files, with `lexnames` served from memory."""

        def open(self, fileid):
            if fileid == "lexnames":
                return io.StringIO(lexnames_text())
            return super().open(fileid)

        def map_wn(self, version="wordnet"):
            return None  # this is WordNet 3.0 itself: no mapping to NLTK's copy to build

    return DebianWordNetReader


@functools.cache
def load_wordnet(directory: str | None = None):
    """A WordNet reader over `directory` (default: $ROBOCHAT_WORDNET, then /usr/share/wordnet), or None."""
    import nltk
    from nltk.data import FileSystemPathPointer

    candidates = (directory,) if directory else WORDNET_DIRS
    for folder in candidates:
        if not folder or not all((Path(folder) / name).is_file() for name in _NEEDED):
            continue
        if folder not in nltk.data.path:
            nltk.data.path.append(folder)  # NLTK 3.10 opens only files under its data paths
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # "multilingual functions are not available": we need none
                return _reader_class()(FileSystemPathPointer(folder), None)
        except (OSError, ValueError, LookupError, AssertionError) as exc:
            print(f"robochat: WordNet in {folder} could not be read ({exc}); trying the next", file=sys.stderr)
    return None


@functools.cache
def _wordnet_or_fallback():
    wn = load_wordnet()
    if wn is None:
        print("robochat: WordNet not found (install Debian's wordnet-base, or set ROBOCHAT_WORDNET); "
              "METEOR matches exact words, stems and the dataset's kind and size synonyms", file=sys.stderr)
        return dataset_synonyms()
    return wn


def meteor(reference: list[str], hypothesis: list[str], wordnet=None) -> float:
    """NLTK METEOR of `hypothesis` (generated caption words) against `reference` (the expression's).

    Args:
        wordnet: a reader, or None for the default (Debian WordNet, else exact + stem matching).
    """
    from nltk.translate.meteor_score import meteor_score

    if not reference or not hypothesis:
        return 0.0
    wn = _wordnet_or_fallback() if wordnet is None else wordnet
    return float(meteor_score([reference], hypothesis, stemmer=_STEMMER, wordnet=wn))


def has_wordnet() -> bool:
    """Whether METEOR is using real WordNet synonyms here."""
    return not isinstance(_wordnet_or_fallback(), SynonymTable)


NO_WORDNET = _NoWordNet()

__all__ = ["meteor", "load_wordnet", "has_wordnet", "lexnames_text", "NO_WORDNET", "SynonymTable", "dataset_synonyms"]
