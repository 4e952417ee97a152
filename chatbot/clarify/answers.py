"""Answers to a clarifying question: yes / no / "no, the red one" / "the other one" / "neither" / "cancel".

`parse_answer(text) -> Answer` matches WORDS and word sequences after tokenising, never
substrings: INGRESS matched substrings, so "me" fired inside "metal" and "our" inside
"four"; here "snow" is not "no", "eyes" is not "yes" and "know" is not "no".

Kinds:
    yes        "yes", "yeah", "that's it" (a description after it is kept: "yes, the red one")
    no         "no", "nope", "not that one"
    correct    a no with a description: "no, the red one", "nope the one on the left"
    describe   a description alone: "the red one", "the left one", "the one on the right"
    other      "the other one", "no, the other one" (the next candidate by belief)
    this       "this one", "that one", "that's the one I mean" (the object just asked about)
    any        "either", "any of them", "whichever" (any is fine: the likeliest)
    all        "both", "all of them", "both red ones" (a plural; `description` narrows it)
    ordinal    "the first one you said": `index` counts the questions asked (-1 the last)
    none       "neither", "none of them"
    cancel     "cancel", "never mind", "stop"
    unknown    anything else; the dialog says it did not understand and asks again
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from nltk.tokenize import wordpunct_tokenize

from grounders import homophones
from grounders.lexicon import KIND_SYNONYMS
from grounders.router import STRUCTURE_WORDS
from world.scene import COLORS, KINDS, SIZES

KINDS_OF_ANSWER = ("yes", "no", "correct", "describe", "other", "this", "any", "all", "ordinal", "none", "cancel",
                   "unknown")

YES_WORDS = frozenset({"yes", "yeah", "yep", "yup", "yea", "ya", "sure", "correct", "exactly", "affirmative",
                       "ok", "okay", "indeed", "absolutely", "definitely", "certainly", "aye"})
NO_WORDS = frozenset({"no", "nope", "nah", "not", "wrong", "negative", "nay", "incorrect"})
# Word sequences, matched as whole-token runs.
YES_PHRASES = (("that", "'", "s", "it"), ("thats", "it"), ("that", "is", "it"), ("that", "'", "s", "right"),
               ("thats", "right"), ("that", "is", "right"), ("uh", "huh"), ("i", "do"), ("you", "got", "it"),
               ("that", "'", "s", "the", "one"), ("thats", "the", "one"), ("that", "is", "the", "one"))
CANCEL_PHRASES = (("cancel",), ("stop",), ("abort",), ("quit",), ("never", "mind"), ("nevermind",),
                  ("forget", "it"), ("forget", "about", "it"))
NONE_PHRASES = (("neither",), ("none",), ("nothing",), ("not", "any"))
OTHER_WORDS = frozenset({"other", "another"})
ANY_PHRASES = (("either",), ("whichever",), ("any", "of", "them"), ("any", "one"), ("anyone",), ("any",),
               ("doesn", "'", "t", "matter"), ("does", "not", "matter"), ("don", "'", "t", "care"))
ALL_PHRASES = (("both",), ("all", "of", "them"), ("all", "three"), ("all", "four"), ("all",), ("each", "of", "them"),
               ("the", "two"), ("the", "three"), ("those", "two"), ("these", "two"), ("them", "both"))
THIS_PHRASES = (("this", "one"), ("that", "one"), ("this",), ("that",), ("it",))
# "the first one you said": an ordinal of the questions asked, not of positions on the table
SAID_PHRASES = (("you", "said"), ("you", "asked"), ("you", "mentioned"), ("you", "named"), ("you", "suggested"))
ORDINAL_INDEX = {"first": 0, "1st": 0, "second": 1, "2nd": 1, "third": 2, "3rd": 2, "last": -1, "latest": -1}
# Relation words inside an answer: neither a description nor noise ("the one closest TO ME").
RELATION_FILLER = frozenset({"to", "from", "away", "me", "my", "myself", "in", "on", "at", "of", "row", "side",
                             "your", "yours", "end", "edge", "corner", "by"})
TYPOS = {"nxt": "next", "nex": "next", "rigth": "right", "lef": "left", "smal": "small", "bigest": "biggest",
         "closet": "closest", "furthst": "furthest", "tallst": "tallest"}
ARTICLES = frozenset({"the", "a", "an"})
# Words that carry no description: "no, I mean the one" has nothing to re-ground.
FILLER = frozenset({"the", "a", "an", "one", "ones", "i", "mean", "meant", "it", "its", "is", "was", "that", "this",
                    "please", "um", "uh", "erm", "oh", "well", "actually", "sorry", "like", "want", "wanted",
                    "thing", "object", "item", "just", "rather", "instead", "but", "you", "of", "them", "those",
                    "s", "'", "m", "do", "did", "thanks", "thank", "fine", "good", "great", "okay", "ok", "hmm", "hm", "suppose", "guess", "think",
                    "maybe", "probably", "go", "with", "take", "pick", "grab", "get", "up"})
DIRECTION_WORDS = frozenset({"left", "right", "front", "back", "behind", "near", "nearest", "closest", "closer",
                             "nearer", "farther", "close",
                             "far", "farthest", "furthest", "further", "middle", "center", "centre", "between",
                             "next", "beside", "top", "bottom", "rear", "leftmost", "rightmost", "robot", "above",
                             "below", "under"})
SIZE_WORDS = frozenset(SIZES) | {"big", "bigger", "biggest", "little", "tiny", "smaller", "smallest", "larger",
                                 "largest", "tall", "taller", "tallest", "short", "shorter", "shortest", "huge",
                                 "highest", "lowest", "widest", "wider", "thinnest", "narrowest"}
ORDINAL_WORDS = frozenset({"first", "second", "third", "fourth", "last", "1st", "2nd", "3rd"})
MATERIAL_WORDS = frozenset({"metal", "plastic", "wooden", "glass", "shiny", "round", "square", "striped",
                            "plain", "dark", "light", "bright", "pale", "four", "number", "label", "labelled",
                            "labeled", "with", "written", "grey", "gray", "silver", "gold", "cyan"})
DESCRIPTION_WORDS = (frozenset(COLORS) | frozenset(KINDS) | frozenset(KIND_SYNONYMS) | DIRECTION_WORDS
                     | SIZE_WORDS | MATERIAL_WORDS | ORDINAL_WORDS | STRUCTURE_WORDS)  # "the one in the right row"


@dataclass(frozen=True)
class Answer:
    """One parsed answer. `description` is the words to re-ground ("the red one"), or "".

    `note` says why an answer was not used as given (e.g. the generic policy takes only
    yes or no), for the dialog to pass on.
    """

    kind: str
    description: str = ""
    note: str = ""
    index: int = 0  # for kind 'ordinal': which question asked (0 the first, -1 the last)

    @property
    def says_yes(self) -> bool:
        return self.kind == "yes"

    @property
    def says_no(self) -> bool:
        return self.kind in ("no", "correct", "other")

    @property
    def names_asked(self) -> bool:
        """'this one', 'yes': the answer means the object just asked about."""
        return self.kind in ("yes", "this")


def tokens(text: str) -> list[str]:
    """Lower-case word tokens (nltk's regexp `wordpunct_tokenize`: needs no downloaded data), a
    dictated word read as the one said ("the read one", grounders/homophones.py)."""
    words = [TYPOS.get(t, t) for t in wordpunct_tokenize(text.lower()) if re.fullmatch(r"[a-z0-9']+", t)]
    return homophones.read(words, set(), command=False)[0]


def _find(seq: list[str], phrase: tuple[str, ...]) -> int:
    """Index where `phrase` starts as a whole-token run in `seq`, or -1."""
    n = len(phrase)
    for i in range(len(seq) - n + 1):
        if tuple(seq[i:i + n]) == phrase:
            return i
    return -1


def _has_any(seq: list[str], phrases) -> bool:
    return any(_find(seq, p) >= 0 for p in phrases)


def _without(seq: list[str], phrases) -> list[str]:
    """`seq` with every whole-token run of `phrases` removed ("yes, that's right" -> ["yes"])."""
    out = list(seq)
    for phrase in phrases:
        while (i := _find(out, phrase)) >= 0:
            del out[i:i + len(phrase)]
    return out


def _description_after(words: list[str], start: int, extra: frozenset[str]) -> str:
    """The words after the response word, if any of them describes something."""
    rest = [w for w in words[start:] if w not in YES_WORDS and w not in NO_WORDS]
    content = [w for w in rest if w not in FILLER and w not in RELATION_FILLER]
    known = [w for w in content if w in DESCRIPTION_WORDS or w in extra or w.isdigit()]
    # Half the words at least must describe: a line of noise with one digit in it is no description.
    if not known or 2 * len(known) < len(content):
        return ""
    c = next(i for i, w in enumerate(rest) if w not in FILLER)  # drop "I meant", "that one", ...
    if c >= 1 and rest[c - 1] in ARTICLES:
        c -= 1
    elif c >= 2 and rest[c - 2] in ARTICLES and rest[c - 1] in ("one", "ones"):
        c -= 2
    return " ".join(rest[c:]).replace(" ' s", "'s").strip()


def _drop_negated_clauses(text: str, extra: frozenset[str]) -> tuple[str, bool]:
    """'not the blue one, the red one' -> ('the red one', True): a clause that starts with
    "not" and describes something is a rejection, not the description to re-ground."""
    clauses = [c.strip() for c in re.split(r"[,;.!?]|\bbut\b", text) if c.strip()]
    if len(clauses) < 2:
        return text, False
    kept, dropped = [], False
    for clause in clauses:
        words = tokens(clause)
        describes = any(w in DESCRIPTION_WORDS or w in extra for w in words)
        if words and words[0] in ("not", "isn't", "isnt") and describes:
            dropped = True
        else:
            kept.append(clause)
    if not dropped or not any(tokens(c) for c in kept):
        return text, False
    return ", ".join(kept), True


def _special(words: list[str], extra: frozenset[str]) -> Answer | None:
    """The answers that point into the question's context: any / all / ordinal / this."""
    said = _has_any(words, SAID_PHRASES)
    ordinal = next((ORDINAL_INDEX[w] for w in words if w in ORDINAL_INDEX), None)
    if said and ordinal is not None:
        return Answer("ordinal", index=ordinal)
    if _has_any(words, ALL_PHRASES):
        description = _description_after(_without(words, ALL_PHRASES), 0, extra)
        return Answer("all", description)
    if _has_any(words, ANY_PHRASES) and not any(w in NO_WORDS for w in words):
        return Answer("any")
    content = [w for w in _without(words, YES_PHRASES) if w not in FILLER and w not in YES_WORDS]
    if _has_any(words, THIS_PHRASES[:2]) and not content and not any(w in NO_WORDS for w in words):
        return Answer("this")
    return None


def parse_answer(text: str, extra_words: frozenset[str] | set[str] = frozenset()) -> Answer:
    """Classify a reply to "Do you mean ...?" by its words.

    Args:
        text: what the user typed; anything (empty, a long paste, control characters).
        extra_words: more words that count as describing (the scene's labels, a
            grounder's vocabulary), lower case.

    Returns:
        An `Answer`; `kind` is one of `KINDS_OF_ANSWER`, never raises.
    """
    if not isinstance(text, str):
        return Answer("unknown", note=f"an answer must be text, got {type(text).__name__}")
    extra = frozenset(w.lower() for w in extra_words)
    text = text[:2000]
    text, rejected = _drop_negated_clauses(text, extra)
    words = tokens(text)
    if rejected and not any(w in NO_WORDS for w in words):
        words = ["no", *words]
    if not words:
        return Answer("unknown", note="an empty answer; say yes, no, or describe the object")
    if _has_any(words, CANCEL_PHRASES):
        return Answer("cancel")
    if _has_any(words, NONE_PHRASES):
        return Answer("none")
    special = _special(words, extra)
    if special is not None:
        return special
    first_yes = next((i for i, w in enumerate(words) if w in YES_WORDS), -1)
    first_no = next((i for i, w in enumerate(words) if w in NO_WORDS), -1)
    if first_yes < 0 and first_no < 0 and (_has_any(words, YES_PHRASES) or words == ["right"]):
        first_yes = 0
    has_other = any(w in OTHER_WORDS for w in words)
    if first_yes >= 0 and first_no >= 0:
        return Answer("unknown", note=f"{text.strip()[:60]!r} says both yes and no; which is it?")
    if has_other:
        description = _description_after([w for w in words if w not in OTHER_WORDS], 0, extra)
        return Answer("correct" if description else "other", description)
    if first_yes >= 0:
        rest = _without(words[first_yes:], YES_PHRASES)
        return Answer("yes", _description_after(rest, 0, extra))
    if first_no >= 0:
        description = _description_after(words, first_no + 1, extra)
        return Answer("correct", description) if description else Answer("no")
    description = _description_after(words, 0, extra)
    if description:
        return Answer("describe", description)
    return Answer("unknown", note=f"I did not understand {text.strip()[:60]!r}; say yes, no, or describe it")


__all__ = ["Answer", "KINDS_OF_ANSWER", "parse_answer", "tokens", "DESCRIPTION_WORDS", "KIND_SYNONYMS",
           "SIZE_WORDS", "DIRECTION_WORDS"]
