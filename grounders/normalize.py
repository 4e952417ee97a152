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
from functools import lru_cache

from rapidfuzz import fuzz, process
from rapidfuzz.distance import OSA

from grounders import lexicon as lx
from grounders.discourse import command_only, repair
from grounders.wordforms import base_form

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
_LABEL_WORDS = {w for phrase in lx.LABEL_CUES + lx.LABEL_AFTER for w in phrase} | set(lx.LABEL_NUMBER_NOUNS)
_PROTECTED = lx.NOT_TYPOS | _LABEL_WORDS
# Besides the grounder's words, a typo may be of a politeness word ("plesae", "thaks", "jsut": dropped
# after correction), of "which", or of a label word ("numbr", "lable"): none of them names an attribute.
_EXTRA_TARGETS = frozenset({w for p in lx.FILLER_PHRASES if len(p) == 1 for w in p if len(w) >= 4}
                           | {w for w in _LABEL_WORDS if len(w) >= 4} | {"which", "thanks", "please"})
_SETTING = "|".join(sorted(lx.SETTING_NOUNS))
_POSTURE = "|".join(sorted(lx.POSTURE_VERBS))
_PARTS = "edge|edges|side|sides|corner|corners|end|ends|centre|center|middle"
# "the table's edge", "the board corner" -> "the edge"; "on the table", "of the board" -> gone.
_SETTING_PART = re.compile(rf"\b(?:the|this|that)\s+(?:{_SETTING})(?:'s)?\s+({_PARTS})\b")
_SETTING_PP = re.compile(rf"\s*\b(?:on|of|in|at|across|from|onto|upon)\s+(?:the|this|that|my|your|our)\s+"
                         rf"(?:{_SETTING})\b(?!\s+(?:{_PARTS})\b)")
_POSTURE_CLAUSE = re.compile(rf"\b(that|which|who)\s+(?:is\s+|are\s+)?(?:{_POSTURE})\b")
_NOUNS = "|".join(sorted(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS), key=len, reverse=True))
_POSTURE_AFTER_NOUN = re.compile(rf"\b({_NOUNS})\s+(?:{_POSTURE})\b")
_PLACE_VERBS = tuple(w for w, a in lx.ACTION_WORDS.items() if a == "place")
_SIDES = "left|right|far|near|back|front|top|bottom|upper|lower"
_BENEFICIARY = re.compile(r"^(" + "|".join(w for w, a in lx.ACTION_WORDS.items() if a == "pick" and "_" not in w
                                           and f"{w}_me" not in lx.ACTION_WORDS) + r")\s+me\s+(?=(?:the|a|an|that|this)\b)")
_HANDED = re.compile(r"\b(left|right)\s+hand(?:ed)?\b(?!\s+me\b)")  # "the right-hand end": 'hand' is no verb
# "the far side", "the left edge", "on the left side of X": the side is the direction
_SIDE_NOUN = re.compile(rf"\b({_SIDES})\s+(?:side|edge|half|part|area)\b")
_OWN_SIDE = re.compile(r"\b(?:on|at|from)\s+(my|your)\s+(?:side|end|half|edge)(?:\s+of\s+the\s+(?:table|board))?\b")
_WHICHEVER = re.compile(r"\b(?:whichever|whatever)\s+(?:(\w+)\s+)?(?:is|are|'s|s)\b|\bwhatevers\b|\bwhatever's\b")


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
    """Fillers anywhere except 'robot', 'now', 'ok', 'hey', 'so', ... which go only at the start."""
    leading_only = {("robot",), ("ok",), ("okay",), ("hey",), ("now",), ("hi",), ("hello",), ("yo",)}
    leading_only |= {(w,) for w in lx.DISCOURSE_OPENERS}
    phrases = sorted([*lx.FILLER_PHRASES, *((w,) for w in lx.DISCOURSE_OPENERS)], key=len, reverse=True)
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


def _transposed(typed: str, known: str) -> bool:
    """Whether `typed` is `known` with two neighbouring letters swapped."""
    if len(typed) != len(known):
        return False
    diff = [i for i, (a, b) in enumerate(zip(typed, known)) if a != b]
    return len(diff) == 2 and diff[1] == diff[0] + 1 and typed[diff[0]] == known[diff[1]] and typed[diff[1]] == known[diff[0]]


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
    text, context = command_only(text)
    text, repaired = repair(text)
    label_words = {w for lab in labels for w in _TOKEN.findall(str(lab).lower())}
    vocab = frozenset(vocabulary) | label_words  # a misspelt brand ("addidas") corrects to its label
    raw = _TOKEN.findall(text.lower().replace("’", "'"))
    notes: list[str] = [n for n in (context, repaired) if n]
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
    words = _comparisons(words, vocab, notes)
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
        fixed, tied = correct(w, vocab | _EXTRA_TARGETS, verb_here=not out or out[-1] in ("and", "then"))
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
    moved = _setting_and_posture(moved, notes)
    moved = _sides_and_wh(moved, vocab, notes)
    moved = _partitive(moved, notes)
    moved = _parts_of(moved, notes)
    moved = _BENEFICIARY.sub(r"\1 ", moved)  # "grab me the cube": the grammar has "give me", not "grab me"
    return Normalized(moved, tuple(notes), tuple(unsure))


def _superlative(comparative: str, vocab: frozenset[str]) -> str | None:
    """'smaller' -> 'smallest', 'bigger' -> 'biggest', 'closer' -> 'closest' (a word of `vocab`), else None."""
    stem = comparative[:-2]
    for form in (stem + "est", comparative[:-1] + "st"):
        if form in vocab:
            return form
    base = base_form(comparative, vocab) or lx.IRREGULAR_FORMS.get(comparative)
    return {"far": "farthest", "near": "nearest"}.get(base or "") if base else None


def _comparisons(words: list[str], vocab: frozenset[str], notes: list[str]) -> list[str]:
    """"the smaller of the two mugs" -> "the smallest mug", "the closer one" -> "the closest one", "the
    one that is farther away" -> "... farthest away": a comparative after 'the' or 'that is' (no
    'than') picks one of a pair, as the superlative does."""
    out: list[str] = []
    i = 0
    while i < len(words):
        w = words[i]
        chooses = out[-1:] == ["the"] or (out[-1:] in (["is"], ["are"]) and out[-2:-1] in (["that"], ["which"]))
        most = (_superlative(w, vocab) if chooses and w.endswith("er") and w not in vocab
                and words[i + 1:i + 2] != ["than"] else None)
        if most is None:
            out.append(w)
            i += 1
            continue
        out.append(most)
        notes.append(f"read '{w}' as '{most}'")
        i += 1
        if words[i:i + 1] == ["of"]:
            j = i + 1 + (words[i + 1:i + 2] in (["the"], ["these"], ["those"]))
            if words[j:j + 1] and words[j] in ("two", "both", "2", "pair"):
                i = j + 1  # "of the two red mugs" -> "red mug"
                rest = words[i:i + 4]
                for k, r in enumerate(rest):
                    if r in lx.PLURAL_NOUNS:
                        single = next((s for s in (r[:-1], r[:-2]) if lx.KIND_WORDS.get(s) == lx.KIND_WORDS.get(r)
                                       or s in lx.CONTAINER_WORDS or s in lx.GENERIC_NOUNS), None)
                        out.extend(rest[:k] + [single or r])
                        i += k + 1
                        break
                else:
                    out.append("one")
    return out


_PLURALS = "|".join(sorted(lx.PLURAL_NOUNS, key=len, reverse=True))
_MODIFIERS = "|".join(sorted(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS), key=len, reverse=True))
# "of the two ducks, take the one on my left" -> "take the duck on my left"
_PARTITIVE = re.compile(rf"^(?:of|from|out\s+of)\s+(?:the|these|those|all\s+the)\s+(?:(?:two|three|four|five|both|\d+)\s+)?"
                        rf"((?:(?:{_MODIFIERS})\s+)*)({_PLURALS})\s+(.*?)\bthe\s+((?:\w+\s+)?)one\b")


def _singular(plural: str) -> str:
    """'ducks' -> 'duck', 'boxes' -> 'box', 'teddies' -> 'teddy' (a lexicon noun), else the word."""
    for single in (plural[:-1], plural[:-2], plural[:-3] + "y"):
        if single in lx.KIND_WORDS or single in lx.CONTAINER_WORDS or single in lx.GENERIC_NOUNS:
            return single
    return plural


_CONTAINERS = "|".join(sorted(lx.CONTAINER_WORDS, key=len, reverse=True))
_PARTS_OF = "top|bottom|middle|centre|center|left|right|far|near|front|back|base"
# "top of the tall stack" (no noun before 'of') -> "the top one in the tall stack"
_BARE_PART = re.compile(rf"(?:^|(?<=\s))(?<!on\s)(?<!onto\s)(?:the\s+)?(?<!on\sthe\s)({_PARTS_OF})\s+of\s+"
                       rf"(?=(?:the|a|that|this)\s+(?:\w+\s+){{0,2}}(?:{_CONTAINERS})\b)")
# "the tall towers top one", "the red stack's top block" -> "the top one in the tall tower"
_POSSESSIVE = re.compile(rf"\b(the\s+(?:\w+\s+)?)({_CONTAINERS})(?:'s|s)\s+({_PARTS_OF}|last|first|second)\s+(one|block|cube)\b")


def _parts_of(text: str, notes: list[str]) -> str:
    """A part of a structure said without its noun ("top of the tall stack") or with a possessive
    ("the tall tower's top one"), as the grammar reads it: "the top one in the tall stack"."""
    kept = text
    text = re.sub(r"\b(on|onto)\s+the\s+(?=top\s+of\b)", r"\1 ", text)  # "on the top of X" is "on top of X"
    def part(m: re.Match) -> str:
        before = text[:m.start()].split()
        if before and before[-1] not in lx.ACTION_WORDS and before[-1] not in ("me", "and", "then", "up"):
            return m.group(0)  # "the block left of the row": a relation, not a part
        return f"the {m[1]} one in "
    text = _BARE_PART.sub(part, text)
    text = _POSSESSIVE.sub(lambda m: f"the {m[3]} {m[4]} in {m[1]}{_singular(m[2])}", text)
    text = " ".join(text.split())
    if text != kept:
        notes.append(f"read as '{text}'")
    return text


def _partitive(text: str, notes: list[str]) -> str:
    """A choice among a named group said first ("of the three mugs, I want the one closest to you")
    as the grammar reads it: the group's noun in place of 'one'."""
    m = _PARTITIVE.match(text)
    if m is None:
        return text
    out = f"{m[3]}the {m[4]}{m[1]}{_singular(m[2])}{text[m.end():]}"
    notes.append(f"read '{m.group(0)}' as '{out[:m.end()]}'")
    return " ".join(out.split())


def _sides_and_wh(text: str, vocab: frozenset[str], notes: list[str]) -> str:
    """People's ways to say a side, a relative 'whichever' and a comparison of two, in the forms the
    grammar reads: "the right-hand side" -> "the right", "on my side" -> "near me", "whichever tower is
    closest" -> "the tower closest", "the smaller of the two mugs" -> "the smallest mugs"."""
    kept = text
    text = _HANDED.sub(r"\1", text)
    if "side" not in vocab:
        text = _SIDE_NOUN.sub(r"\1", text)
        text = _OWN_SIDE.sub(lambda m: "near me" if m[1] == "my" else "near you", text)
    text = " ".join(_WHICHEVER.sub(lambda m: f"the {m[1]}" if m[1] else "the one", text).split())
    if text != kept:
        notes.append(f"read as '{text}'")
    return text


def _setting_and_posture(text: str, notes: list[str]) -> str:
    """Words that locate nothing: the table named as the place everything is ("the red block on
    the table" -> "the red block"; kept as a move's destination, "put it on the table") and verbs of
    where a thing is ("the block that sits left of the mug" -> "the block that is left of the mug")."""
    kept = text
    text = _SETTING_PART.sub(r"the \1", text)
    destination = None
    if text.split()[:1] and text.split()[0] in _PLACE_VERBS:
        last = list(_SETTING_PP.finditer(text))
        if last and last[-1].end() == len(text) and re.match(r"\s*(?:on|onto|upon)\b", last[-1].group(0)):
            destination = last[-1]
    text = "".join(part for part in _split_keeping(text, destination))
    text = _POSTURE_CLAUSE.sub(r"\1 is", text)
    text = _POSTURE_AFTER_NOUN.sub(r"\1", text)
    text = " ".join(text.split())
    if text != kept and text:
        notes.append(f"left out words that locate nothing (the table, 'sits'): '{text}'")
        return text
    return kept


def _split_keeping(text: str, keep: re.Match | None) -> list[str]:
    """`text` without its setting phrases, except `keep`."""
    parts, at = [], 0
    for m in _SETTING_PP.finditer(text):
        if keep is not None and m.span() == keep.span():
            continue
        parts.append(text[at:m.start()])
        at = m.end()
    parts.append(text[at:])
    return parts


__all__ = ["Normalized", "normalize", "correct"]
