"""People's text -> the text the grounders read: informal words, fillers and typos, each change noted.

`normalize(text, vocabulary, labels)` keeps the command of a scene-setting text and applies a
self-repair ("the third — no, sorry, the second", grounders/discourse.py), lower-cases, spells out informal words ("gimme" ->
"give me", "isn't" -> "is not"), drops greetings, hedges and thanks ("hey robot pls",
"could you maybe", "thx"), puts a particle back after its verb ("pick the cube up" ->
"pick up the cube") and corrects typos against `vocabulary` (the grounder's words) with
rapidfuzz's optimal-string-alignment distance, so a swapped pair ("blokc") is one edit.

A word is corrected only when it is unknown, not a scene label, not a common word
(lexicon.NOT_TYPOS), at least 3 letters long, and a known word with the same first letter
lies within one edit (two for words of 7 letters or more). When the nearest candidates
tie and mean different things ("bock": "block" or "back"), the word is left as typed and
`Normalized.unsure` names it with its candidates, so the grounding can ask. Both
grounders and the router read text through here.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache, lru_cache

from rapidfuzz import fuzz, process
from rapidfuzz.distance import OSA

from grounders import abbreviations, asides, homophones, viewpoint
from grounders import lexicon as lx
from grounders.antecedents import said_in_steps
from grounders.discourse import command_only, repair
from grounders.phrasing import compared_sides, comparisons, heights_as_sizes, line_nouns, rephrase
from grounders.wordforms import base_form

_TOKEN = re.compile(r"[a-z0-9#]+(?:'[a-z]+)?")


# Words that are never typos: common words, and the words that name a label ("logo" is not "lego").
_LABEL_WORDS = {w for phrase in lx.LABEL_CUES + lx.LABEL_AFTER for w in phrase} | set(lx.LABEL_NUMBER_NOUNS)
# The words of distances ("a block's width", "5 cm", "one block towards me"): grounders/adcg/moves.py reads them.
# Comparatives ("further", "closer") are left out: wordforms reads them as their known base ("far").
_DISTANCE_WORDS = {w for unit in (*lx.DISTANCE_UNITS, *lx.DISTANCE_METRES, *lx.DISTANCE_DIRECTIONS)
                   for w in unit.split() if not w.endswith("er")}
# The words that change nothing (lexicon.NO_REFERENT_WORDS: function words, verbs of place, remarks) are
# words, never slips ("too" is not "top" or "two", "standing" not "slanting", "lined" not "line");
# "diagonal" is a shape word.
_PROTECTED = lx.NOT_TYPOS | lx.NO_REFERENT_WORDS | _LABEL_WORDS | _DISTANCE_WORDS | {"diagonally"}
# Besides the grounder's words, a typo may be of a politeness word ("plesae", "thaks", "jsut": dropped
# after correction), of "which", of a label word ("numbr", "lable"), or of a loner or uniqueness word ("singel",
# "solitery"; lexicon.LONER_WORDS, UNIQUENESS_WORDS).
_EXTRA_TARGETS = frozenset({w for p in lx.FILLER_PHRASES if len(p) == 1 for w in p if len(w) >= 4}
                           | {w for w in _LABEL_WORDS if len(w) >= 4}
                           | {"which", "thanks", "please"}
                           | {w for w in lx.LONER_WORDS | lx.UNIQUENESS_WORDS if len(w) >= 5}) \
    - {"careful"}  # "carefully" is a word of its own (a manner, noted by grounders/adcg/checks.py)
# Function words a slip of two swapped letters makes unknown ("wuold", "coudl", "shuold", "tehre"): only that
# slip is read as one, so "cold" stays a word of its own and never becomes "could".
_SWAPPED_ONLY = frozenset(w for w in lx.FUNCTION_WORDS if len(w) >= 5 and w.isalpha())


def _is_move(text: str) -> bool:
    """A place command: its first word a place verb, or "take X and put it ..."."""
    words = _TOKEN.findall(text)
    return bool(words) and (lx.ACTION_WORDS.get(words[0]) == "place"
                            or any(lx.ACTION_WORDS.get(w) == "place" for w in words[1:] if w in ("put", "place", "set")))


@dataclass(frozen=True)
class Normalized:
    """The text to ground, what was changed (notes) and the typos that tied (word, candidates)."""

    text: str
    notes: tuple[str, ...] = ()
    unsure: tuple[tuple[str, tuple[str, ...]], ...] = ()

    def reason(self) -> str | None:
        """The question for the first tied typo ("I'm not sure what 'bock' means: 'block' or 'back'?")."""
        if not self.unsure:
            return None
        word, candidates = self.unsure[0]
        return f"I'm not sure what '{word}' means: " + " or ".join(f"'{c}'" for c in candidates) + "?"


def _one_written_as_digit(words: list[str], k: int, labels: set[str]) -> bool:
    """Whether words[k] is "1" standing for the pronoun "one" ("the middle 1", "get the red 1"):
    after a describing word and before no noun or unit (not "1 space", "block 1", "number 1"),
    in a scene where no object is labelled 1."""
    if words[k] != "1" or "1" in labels or k == 0:
        return False
    before, after = words[k - 1], (words[k + 1] if k + 1 < len(words) else "")
    describing = (before in lx.COLOR_WORDS or before in lx.SIZE_WORDS or before in lx.ORDINAL_WORDS
                  or before in lx.POSITION_WORDS or before in ("the", "that", "this", "other"))
    noun = after in lx.KIND_WORDS or after in lx.GENERIC_NOUNS or after in lx.CONTAINER_WORDS or after in _DISTANCE_WORDS
    return describing and not noun


@cache
def _filler_table() -> tuple[dict[str, list[tuple[str, ...]]], frozenset[tuple[str, ...]]]:
    """Filler phrases by their first word, longest first; and those that go only at the start."""
    leading_only = {("robot",), ("ok",), ("okay",), ("hey",), ("now",), ("hi",), ("hello",), ("yo",)}
    leading_only |= {(w,) for w in lx.DISCOURSE_OPENERS} | {("next",)} | set(lx.CLEFT_OPENERS)  # "and next, the red one"; not "next to"
    by_first: dict[str, list[tuple[str, ...]]] = {}
    for phrase in sorted({*lx.FILLER_PHRASES, *((w,) for w in lx.DISCOURSE_OPENERS), ("next",), *lx.CLEFT_OPENERS},
                         key=len, reverse=True):
        by_first.setdefault(phrase[0], []).append(phrase)
    return by_first, frozenset(leading_only)


def _drop_fillers(words: list[str]) -> tuple[list[str], list[str]]:
    """Fillers anywhere except 'robot', 'now', 'ok', 'hey', 'so', ... which go only at the start."""
    by_first, leading_only = _filler_table()
    out, dropped, i = [], [], 0
    while i < len(words):
        for phrase in by_first.get(words[i], ()):
            if phrase == ("next",) and words[i + 1:i + 2] == ["to"]:
                continue
            if tuple(words[i:i + len(phrase)]) == phrase and (not out or phrase not in leading_only):
                dropped.append(" ".join(phrase))
                i += len(phrase)
                break
        else:
            out.append(words[i])
            i += 1
    return out, dropped


@lru_cache(maxsize=64)
def _targets(vocabulary: frozenset[str]) -> tuple[str, ...]:
    return tuple(sorted(w for w in vocabulary if len(w) >= 3 and w.isalpha()))


def _transposed(typed: str, known: str) -> bool:
    """Whether `typed` is `known` with two neighbouring letters swapped."""
    if len(typed) != len(known):
        return False
    diff = [i for i, (a, b) in enumerate(zip(typed, known)) if a != b]
    return len(diff) == 2 and diff[1] == diff[0] + 1 and typed[diff[0]] == known[diff[1]] and typed[diff[1]] == known[diff[0]]


def _g_dropped(word: str, vocabulary: frozenset[str]) -> str | None:
    """"sittin" -> "sitting", "touchin" -> "touching": an -in' spoken for -ing, where the -ing word is one
    the grounders know or one that changes nothing (lexicon.NO_REFERENT_WORDS); else None."""
    if len(word) < 4 or not word.endswith("in"):
        return None
    full = word + "g"
    return full if full in vocabulary or full in _PROTECTED or base_form(full, vocabulary) else None


def correct(word: str, vocabulary: frozenset[str], verb_here: bool = True) -> tuple[str | None, tuple[str, ...]]:
    """(correction or None, tied candidates): the nearest known word(s) with `word`'s first letter.

    `verb_here` False (the word neither opens the command nor follows 'and' / 'then') rules out
    the verbs among tied candidates: "the lft cube" is 'left', not 'lift'."""
    limit = 2 if len(word) >= 7 else 1
    pool = [w for w in _targets(vocabulary) if w[0] == word[0] and abs(len(w) - len(word)) <= limit]
    found = process.extract(word, pool, scorer=OSA.distance, score_cutoff=limit, limit=None)
    if not found:
        return None, ()
    best = min(d for _, d, _ in found)
    near = [w for w, d, _ in found if d == best]
    # Two neighbouring letters swapped is the commonest slip ("balck"): such a reading wins; then,
    # among equally near words, the one sharing most characters in order (Indel ratio).
    swapped = [w for w in near if _transposed(word, w)]
    near = swapped or near
    ratio = {w: fuzz.ratio(word, w) for w in near}
    top = max(ratio.values())
    near = sorted(w for w in near if ratio[w] == top)
    if not verb_here and len(near) > 1:
        near = [w for w in near if w not in lx.ACTION_WORDS] or near
    meanings = {lx.stem(w).rstrip("s") for w in near}
    if len(meanings) > 1:
        return None, tuple(near[:3])
    return near[0], ()


def normalize(text: str, vocabulary: Iterable[str], labels: Iterable[str] = ()) -> Normalized:
    """The text a grounder reads, with a note per change (see the module docstring); never raises."""
    if not isinstance(text, str):
        text = "" if text is None else str(text)
    text = text.lower().replace("’", "'")
    label_words = {w for lab in labels for w in _TOKEN.findall(str(lab).lower())}
    text, heard = homophones.read_text(text, label_words)  # before the repair: "on my write i mean my left"
    text, repaired = repair(text)  # before viewpoint, which drops an "i mean" of whose view
    text, chained = said_in_steps(text)  # "there's a bowl near the duck; drop the ball into it" (grounders/antecedents.py)
    text, compared = compared_sides(text)  # "further back than the duck": before "further" reads as "far"
    text, lines = line_nouns(text)  # "the six-block run": a line
    chained = [*chained, *compared, *lines]
    # A move's destination words are grounders/adcg/moves.py's to read ("on the far side of it",
    # "corners touching"): the viewpoint rewrites are for descriptions.
    text, seen = (text, ()) if _is_move(text) else viewpoint.rephrase(text)
    text, context = command_only(text)
    text, spelled = abbreviations.expand_text(text)
    vocab = frozenset(vocabulary) | label_words  # a misspelt brand ("addidas") corrects to its label
    text, aside = asides.read(text, vocab)
    spelled += aside
    raw, short = abbreviations.expand(_TOKEN.findall(text.lower()), label_words, vocab)
    notes: list[str] = [*heard, *(n for n in (repaired,) if n), *chained, *seen, *(n for n in (context,) if n),
                        *spelled, *short]
    words: list[str] = []
    for w in raw:
        if w in lx.INFORMAL_WORDS and w not in vocab:
            words.extend(lx.INFORMAL_WORDS[w].split())
            if lx.INFORMAL_WORDS[w] not in ("please",):
                notes.append(f"read '{w}' as '{lx.INFORMAL_WORDS[w]}'")
        else:
            words.append(w)
    words, dropped = _drop_fillers(words)
    if dropped:
        notes.append("left out " + ", ".join(f"'{d}'" for d in dict.fromkeys(dropped)))
    if any(_one_written_as_digit(words, k, label_words) for k in range(len(words))):
        words = ["one" if _one_written_as_digit(words, k, label_words) else w for k, w in enumerate(words)]
        notes.append("read '1' as 'one'")
    words = comparisons(heights_as_sizes(words, notes), vocab, notes)
    unsure: list[tuple[str, tuple[str, ...]]] = []
    out = []
    for w in words:
        base = base_form(w, vocab) if w in _PROTECTED else None
        if base in lx.PLACE_NOUNS:  # "the ends", "the corners": a common word, but its singular is known
            notes.append(f"read '{w}' as '{base}'")
            out.append(base)
            continue
        if (w in vocab or w in label_words or w in _PROTECTED or len(w) < 3 or not w.isalpha()
                or w in lx.INFORMAL_WORDS):
            out.append(w)
            continue
        base = base_form(w, vocab)
        if base:
            notes.append(f"read '{w}' as '{base}'")
            out.append(base)
            continue
        dropped_g = _g_dropped(w, vocab)
        if dropped_g:
            notes.append(f"read '{w}' as '{dropped_g}'")
            out.append(dropped_g)
            continue
        fixed, tied = correct(w, vocab | _EXTRA_TARGETS, verb_here=not out or out[-1] in ("and", "then"))
        if fixed is None and not tied:
            fixed = next((f for f in sorted(_SWAPPED_ONLY) if _transposed(w, f)), None)
        if fixed:
            notes.append(f"read '{w}' as '{fixed}' (typo)")
            out.append(fixed)
        else:
            if tied:
                unsure.append((w, tied))
                notes.append(f"'{w}' could be " + " or ".join(f"'{c}'" for c in tied))
            out.append(w)
    out, dropped = _drop_fillers(out)  # a politeness word that was misspelt
    if dropped:
        notes.append("left out " + ", ".join(f"'{d}'" for d in dict.fromkeys(dropped)))
    moved = rephrase(" ".join(out), vocab, notes)
    return Normalized(moved, tuple(notes), tuple(unsure))


__all__ = ["Normalized", "normalize", "correct"]
