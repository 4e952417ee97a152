"""Read a short object description into claims: "the small red mug left of the blue ball".

`read_claims(text) -> Claims`: the head noun phrase (kinds, colours, sizes, position
words, whose frame) and an optional relation to a landmark noun phrase. The template
grounder scores objects against the claims; the simulated user checks them against
what it knows. Words are tokens, never substrings.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from chatbot.clarify.answers import tokens
from grounders.lexicon import KIND_SYNONYMS, POSITION_SYNONYMS, RELATION_PHRASES, SIZE_SYNONYMS
from world.scene import COLORS, KINDS


@dataclass(frozen=True)
class NounPhrase:
    """What one noun phrase says about an object."""

    kinds: frozenset[str] = frozenset()
    colors: frozenset[str] = frozenset()
    sizes: frozenset[str] = frozenset()
    positions: tuple[str, ...] = ()  # among the objects the phrase describes: "the mug on the left"
    frame: str = "user"  # "robot" when the words say "your" / "the robot's"
    words: tuple[str, ...] = ()
    regions: tuple[str, ...] = ()  # of the table: "the mug at the back left of the table"

    @property
    def empty(self) -> bool:
        return not (self.kinds or self.colors or self.sizes or self.positions or self.regions)


@dataclass(frozen=True)
class Claims:
    """A description read into a head phrase and an optional relation to a landmark."""

    head: NounPhrase = field(default_factory=NounPhrase)
    relation: str | None = None
    landmark: NounPhrase | None = None

    @property
    def empty(self) -> bool:
        return self.head.empty and self.relation is None


def kind_of(word: str) -> str | None:
    """The scene kind a word names ('cup' -> 'mug'), or None."""
    if word in KINDS:
        return word
    if word.endswith("s") and word[:-1] in KINDS:
        return word[:-1]
    return KIND_SYNONYMS.get(word)


def read_phrase(words: list[str]) -> NounPhrase:
    """The kinds, colours, sizes and position words in a run of tokens."""
    kinds = {k for k in (kind_of(w) for w in words) if k}
    colors = {w for w in words if w in COLORS}
    sizes = {SIZE_SYNONYMS[w] for w in words if w in SIZE_SYNONYMS}
    positions = tuple(dict.fromkeys(POSITION_SYNONYMS[w] for w in words if w in POSITION_SYNONYMS))
    frame = "robot" if ("your" in words or "robot" in words or "robots" in words) else "user"
    regions: tuple[str, ...] = ()
    if "table" in words:  # "at the back left of the table": places on the table, not among the objects
        regions, positions = positions, ()
    return NounPhrase(frozenset(kinds), frozenset(colors), frozenset(sizes), positions, frame, tuple(words), regions)


def _relation_at(words: list[str]) -> tuple[int, int, str] | None:
    """(start, end, relation) of the first relation phrase followed by a landmark noun phrase."""
    for i in range(len(words)):
        for phrase, relation in RELATION_PHRASES:
            n = len(phrase)
            if tuple(words[i:i + n]) != phrase:
                continue
            rest = read_phrase(words[i + n:])
            if rest.kinds or rest.colors:  # "behind" alone is a position, "behind the ball" a relation
                return i, i + n, relation
    return None


def read_claims(text: str) -> Claims:
    """Read `text` ("no" and "yes" already stripped) into `Claims`; never raises."""
    words = tokens(text or "")[:60]
    found = _relation_at(words)
    if found is None:
        return Claims(read_phrase(words))
    start, end, relation = found
    return Claims(read_phrase(words[:start]), relation, read_phrase(words[end:]))


__all__ = ["NounPhrase", "Claims", "read_claims", "read_phrase", "kind_of", "SIZE_SYNONYMS"]
