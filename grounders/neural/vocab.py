"""Word <-> index vocabulary with padding, sentence marks and an unknown token, plus the tokeniser.

The tokeniser is the one place text becomes words, so training data, grounding input
and METEOR all split the same way (lower case, letters and digits, commas dropped).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

PAD, BOS, EOS, UNK = "<pad>", "<bos>", "<eos>", "<unk>"
SPECIALS = (PAD, BOS, EOS, UNK)
_WORD = re.compile(r"[a-z0-9]+")


def tokenize(text: str) -> list[str]:
    """'Pick up the Blue cup!' -> ['pick', 'up', 'the', 'blue', 'cup']."""
    return _WORD.findall(text.lower())


@dataclass(frozen=True)
class Vocab:
    """An ordered word list; index 0 is padding, 1 and 2 mark a sentence, 3 is unknown."""

    words: tuple[str, ...]

    @classmethod
    def build(cls, sentences: Iterable[str]) -> Vocab:
        """Every word of `sentences`, sorted so that the same data gives the same indices."""
        seen = {w for s in sentences for w in tokenize(s)}
        return cls(SPECIALS + tuple(sorted(seen - set(SPECIALS))))

    def __post_init__(self) -> None:
        object.__setattr__(self, "_index", {w: i for i, w in enumerate(self.words)})

    def __len__(self) -> int:
        return len(self.words)

    def __contains__(self, word: str) -> bool:
        return word in self._index

    @property
    def pad(self) -> int:
        return 0

    @property
    def bos(self) -> int:
        return 1

    @property
    def eos(self) -> int:
        return 2

    @property
    def unk(self) -> int:
        return 3

    def encode(self, text: str) -> list[int]:
        """Word indices of `text` followed by the end mark; unknown words map to <unk>."""
        return [self._index.get(w, self.unk) for w in tokenize(text)] + [self.eos]

    def decode(self, indices: Iterable[int]) -> str:
        """Words up to the first end mark, specials dropped."""
        out = []
        for i in indices:
            if i == self.eos:
                break
            if i >= len(SPECIALS):
                out.append(self.words[i])
        return " ".join(out)

    def unknown(self, text: str) -> list[str]:
        """The words of `text` this vocabulary has never seen, in order, without repeats."""
        return list(dict.fromkeys(w for w in tokenize(text) if w not in self._index))


__all__ = ["PAD", "BOS", "EOS", "UNK", "SPECIALS", "tokenize", "Vocab"]
