"""People's typing tidied before a command is read: typos in command words corrected, hesitations dropped.

`tidy(text, known, labels)` keeps the words' order and every comma, full stop and semicolon
(the plan reader splits steps at them, chatbot/dialog/steps.py) and changes only what the
command reader would trip over: a misspelt verb, relation or sequence word ("pikc up",
"nxet to", "thne", "adn") and hesitations ("um", "uh", "like" before a verb). A misspelt word
is corrected first against the command words (so "thne" is "then", not "the"), then against
the content words of `known` (every word a grounder reads; never to a function word: "arm" is not "are") with grounders/normalize.py's rule: same first letter,
one edit (two from 7 letters), a tie between meanings left as typed. Label words printed on
the table's objects are never corrected away, and a label said as a bare name is given the
cue grounders/labels.py reads ("dad's mug" -> "the dad mug", "put A on B" -> "put block A on
block B"). The grounders read each phrase through
grounders/normalize.py again, so nothing here needs to be complete.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from nltk.stem import PorterStemmer
from rapidfuzz.distance import OSA

from grounders import lexicon as lx
from grounders.normalize import correct

# The words the command and plan readers match (chatbot/dialog/intent.py, steps.py): verbs,
# relation words, sequence and quantifier words.
COMMAND_WORDS = frozenset("""
pick up grab take get lift put place move set stack lay drop swap switch exchange give hand pass bring line make
build return point show undo reset help then and after afterwards finally next front left right behind between
beside near onto into inside top bottom back where all every each both rest other same too also tower row apart
unstack first second third last them used stood started
""".split())
HESITATIONS = frozenset({"um", "umm", "uh", "uhh", "uhm", "erm", "er", "hmm", "hm", "ehm"})
# Acknowledgements people open a turn with ("good.", "cool, now ..."): words of their own, never a typo of a
# colour or a grid word ("gold", "col"); the plan reader drops them as courtesies.
ACKNOWLEDGEMENTS = frozenset("good cool great nice fine super lovely perfect awesome brilliant excellent sweet neat "
                             "right wonderful fab ace done".split())
# "teh" -> "the", "gimme" -> "give me", "whats" -> "what is" (a negation, "dont", is the grounders' to read)
_SPELT = {w: s for w, s in lx.INFORMAL_WORDS.items() if "'" not in w and "not" not in s.split()}
_WORD = re.compile(r"[A-Za-z0-9#]+(?:'[A-Za-z]+)?")
_PROTECTED = lx.NOT_TYPOS | lx.FUNCTION_WORDS | ACKNOWLEDGEMENTS | {w for phrase in lx.FILLER_PHRASES for w in phrase}


_STEMMER = PorterStemmer()


def _inflected(word: str, known: frozenset[str]) -> bool:
    """`word` is a known word with an ending ("stacked" of "stack"), by NLTK's data-free Porter stemmer."""
    stem = _STEMMER.stem(word)
    return stem != word and any(_STEMMER.stem(k) == stem for k in known if k[:2] == word[:2])


def _command_word(word: str) -> str | None:
    """The one command word within one edit of `word` (same first letter), else None."""
    near = [w for w in COMMAND_WORDS if len(w) >= 3 and w[0] == word[0] and OSA.distance(word, w) <= 1]
    return near[0] if len(near) == 1 else None


def _fixed(word: str, before: str | None, after: str | None, vocab: frozenset[str], targets: frozenset[str]) -> str:
    """What `word` becomes: "" for a hesitation, a correction, or itself."""
    low = word.lower()
    if low in HESITATIONS:
        return ""
    if low == "like" and after and (after in COMMAND_WORDS or _command_word(after)) \
            and before in ("you", "and", "then", "just", None):
        return ""  # "could you like put ...": a hesitation, not "like the red one"
    if low in _SPELT and low not in vocab:
        return _SPELT[low]
    if not low.isalpha() or len(low) < 3 or low in vocab or low in _PROTECTED or low in lx.INFORMAL_WORDS:
        return word
    if _inflected(low, vocab | targets):  # "stacked", "lined": an inflection of a known word, not a typo
        return word
    return _command_word(low) or correct(low, targets)[0] or word


# "on the teddy's left" -> "to the left of the teddy": the relation the command reader knows
_SIDE_OF = re.compile(r"\b(?:on|to|at)\s+(?:the\s+)?([A-Za-z]+)'s\s+(left|right)(?:[\s-]+(?:hand\s+)?side)?\b", re.I)
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "my", "your"})
_DESCRIBING = frozenset(lx.COLOR_WORDS) | frozenset(lx.SIZE_WORDS) | frozenset(lx.KIND_WORDS) | lx.GENERIC_NOUNS \
    | frozenset(lx.SIZE_SUPERLATIVES)
_CUED = frozenset(lx.KIND_WORDS) | set(lx.LABEL_NUMBER_NOUNS) | _DETERMINERS | {"labelled", "labeled", "letter", "marked"}


def _label_name(word: str, before: str | None, after: str | None, kinds: dict[str, str]) -> str | None:
    """A label said as a bare name, rewritten the way grounders/labels.py reads one: "dad's mug" -> "the
    dad mug", "put A on B" (capital letters that are labels) -> "put block A on block B"; None otherwise."""
    low = word.lower()
    if low.endswith("'s") and low[:-2] in kinds:
        return word[:-2] if before in _DETERMINERS else f"the {word[:-2]}"
    if len(word) == 1 and word.isupper() and word != "I" and low in kinds and before not in _CUED:
        if word == "A" and after in _DESCRIBING:
            return None  # "A red block ...": the article
        return f"{kinds[low]} {word}"
    return None


def tidy(text: str, known: Iterable[str], labels: dict[str, str] | Iterable[str] = ()) -> str:
    """`text` with command-word typos corrected and hesitations dropped (module docstring); never raises.

    `labels`: the labels printed on the table's objects, each mapped to its object's kind word
    ({"A": "block"}) where known, for labels said as bare names."""
    kinds = {str(lab).strip().lower(): (labels[lab] if isinstance(labels, dict) else "block") for lab in labels}
    label_words = {w for lab in kinds for w in re.findall(r"[a-z0-9#]+", lab)}
    vocab = frozenset(known) | COMMAND_WORDS | label_words
    targets = vocab - lx.FUNCTION_WORDS  # a typo is of a content word: "arm" is not "are"
    text = _SIDE_OF.sub(lambda m: f"to the {m.group(2).lower()} of the {m.group(1)}"
                        if m.group(1).lower() in lx.KIND_WORDS else m.group(0), text)
    spans = list(_WORD.finditer(text))
    out, at = [], 0
    for i, m in enumerate(spans):
        before = spans[i - 1].group(0).lower() if i else None
        after = spans[i + 1].group(0).lower() if i + 1 < len(spans) else None
        word = _label_name(m.group(0), before, after, kinds) or _fixed(m.group(0), before, after, vocab, targets)
        out.append(text[at:m.start()])
        out.append(word)
        at = m.end()
    out.append(text[at:])
    tidied = "".join(out)
    if tidied == text:
        return text
    tidied = re.sub(r"\s+", " ", tidied)
    tidied = re.sub(r"\s+([,;.!?])", r"\1", tidied)
    tidied = re.sub(r"([,;])(?:\s*[,;])+", r"\1", tidied)  # "put it, um, there" -> "put it, there"
    return tidied.strip(" ,;")


__all__ = ["ACKNOWLEDGEMENTS", "COMMAND_WORDS", "HESITATIONS", "tidy"]
