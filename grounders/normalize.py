"""People's text -> the text the grounders read: informal words, fillers and typos, each change noted.

`normalize(text, vocabulary, labels)` lower-cases, spells out informal words ("gimme" ->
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
from functools import lru_cache

from rapidfuzz import fuzz, process
from rapidfuzz.distance import OSA

from grounders import lexicon as lx
from grounders import phrasing

_TOKEN = re.compile(r"[a-z0-9#]+(?:'[a-z]+)?")
# "take X and put it on Y" -> "put X on Y"; "move X so it sits on Y" -> "move X on Y" (a distance
# after "so it sits" is grounders/adcg/moves.py's to read).
_TAKE_AND_PUT = re.compile(r"^(?:take|grab|pick\s+up|get|lift)\s+(?P<obj>.+?)\s+and\s+(?:then\s+)?"
                           r"(?P<verb>put|place|set|move|drop|stack|slide|lay)\s+(?:it|them)\s+(?:down\s+)?(?P<dest>.+)$")
_SO_IT_SITS = re.compile(r"^(?P<head>(?:move|put|place|set|slide|shift)\s+.+?)\s+so\s+(?:that\s+)?(?:it|they)\s+"
                         r"(?:sits|is|lies|ends\s+up|stands|goes|rests)\s+(?P<dest>(?:on|onto|in|into|next|beside|near|by|"
                         r"behind|left|right|to|at)\b.*)$")
_PARTICLE = re.compile(r"^(pick|lift|take|grab)\s+((?:the|a|that|this|those|these)\s+(?:\w+\s+){0,4}?\w+)\s+up$")


# Words that are never typos: common words, and the words that name a label ("logo" is not "lego").
_PROTECTED = lx.NOT_TYPOS | {w for phrase in lx.LABEL_CUES + lx.LABEL_AFTER for w in phrase} | set(lx.LABEL_NUMBER_NOUNS)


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


def _drop_fillers(words: list[str]) -> tuple[list[str], list[str]]:
    """Fillers anywhere except 'robot', 'now', 'ok', 'hey', ... which go only at the start."""
    leading_only = {("robot",), ("ok",), ("okay",), ("hey",), ("now",), ("hi",), ("hello",), ("yo",)}
    phrases = sorted(lx.FILLER_PHRASES, key=len, reverse=True)
    out, dropped, i = [], [], 0
    while i < len(words):
        for phrase in phrases:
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


def correct(word: str, vocabulary: frozenset[str]) -> tuple[str | None, tuple[str, ...]]:
    """(correction or None, tied candidates): the nearest known word(s) with `word`'s first letter."""
    limit = 2 if len(word) >= 7 else 1
    pool = [w for w in _targets(vocabulary) if w[0] == word[0] and abs(len(w) - len(word)) <= limit]
    found = process.extract(word, pool, scorer=OSA.distance, score_cutoff=limit, limit=None)
    if not found:
        return None, ()
    best = min(d for _, d, _ in found)
    near = [w for w, d, _ in found if d == best]
    # Among equally near words, the one sharing most characters in order (Indel ratio) wins.
    ratio = {w: fuzz.ratio(word, w) for w in near}
    top = max(ratio.values())
    near = sorted(w for w in near if ratio[w] == top)
    meanings = {lx.stem(w).rstrip("s") for w in near}
    if len(meanings) > 1:
        return None, tuple(near[:3])
    return near[0], ()


def normalize(text: str, vocabulary: Iterable[str], labels: Iterable[str] = ()) -> Normalized:
    """The text a grounder reads, with a note per change (see the module docstring); never raises."""
    if not isinstance(text, str):
        text = "" if text is None else str(text)
    text, notes = phrasing.rephrase(text.lower().replace("’", "'"))
    notes = list(notes)
    label_words = {w for lab in labels for w in _TOKEN.findall(str(lab).lower())}
    vocab = frozenset(vocabulary) | label_words  # a misspelt brand ("addidas") corrects to its label
    raw = _TOKEN.findall(text)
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
    unsure: list[tuple[str, tuple[str, ...]]] = []
    out = []
    for w in words:
        if (w in vocab or w in label_words or w in _PROTECTED or len(w) < 3 or not w.isalpha()
                or w in lx.INFORMAL_WORDS):
            out.append(w)
            continue
        fixed, tied = correct(w, vocab)
        if fixed:
            notes.append(f"read '{w}' as '{fixed}' (typo)")
            out.append(fixed)
        else:
            if tied:
                unsure.append((w, tied))
                notes.append(f"'{w}' could be " + " or ".join(f"'{c}'" for c in tied))
            out.append(w)
    joined = " ".join(out)
    moved = _PARTICLE.sub(r"\1 up \2", joined)
    if moved != joined:
        notes.append("read the verb's 'up' after the object as 'pick up ...'")
    m = _TAKE_AND_PUT.match(moved)
    if m:
        moved = f"{m['verb']} {m['obj']} {m['dest']}"
        notes.append(f"read 'take ... and {m['verb']} it ...' as one move: '{moved}'")
    m = _SO_IT_SITS.match(moved)
    if m:
        moved = f"{m['head']} {m['dest']}"
        notes.append(f"read 'so it sits ...' as the destination: '{moved}'")
    return Normalized(moved, tuple(notes), tuple(unsure))


__all__ = ["Normalized", "normalize", "correct"]
