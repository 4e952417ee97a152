"""Words speech-to-text writes for the words said: "the read mug" is the red mug, "on the write end"
the right end, "blew blocks" blue ones, "the forth one" the fourth, and, where a block is labelled
with the number, "put the to between the for and the 1" names blocks 2 and 4.

Dictation writes a real word, so the typo corrector would leave it or turn it into a wrong one
("write" is one edit from "white"). Each word is read from one table (lexicon.HOMOPHONES,
lexicon.NUMBER_HOMOPHONES), only where the word it was heard as cannot stand: "read" and "write"
stay verbs where a command's verb goes, and "to" / "for" become a label only where a name goes
("the for", "block to", "the one that says for") and the scene has a block labelled so. A label
said letter by letter ("the one with the b m w on it") is the label, where the scene prints it.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_VERB_BEFORE = ("and", "then", "please", "to", "you")  # "and then read", "can you write"
_NAME_BEFORE = ("the", "number", "no", "block", "box", "cube", "says", "reads", "labelled", "labeled", "marked",
                "numbered", "with")
_NOT_A_NAME_AFTER = {"the", "a", "an", "it", "them", "me", "you", "my", "your", "its", "this", "that", "one", "ones"}


_WORD = re.compile(r"[a-z0-9]+(?:'[a-z]+)?")


def read(words: list[str], labels: set[str], command: bool = True) -> tuple[list[str], list[str]]:
    """`words` with what dictation wrote read as what was said, and one note per word read.
    `command` False: an answer to a question, which has no verb ("read one" is the red one)."""
    out, notes = [], []
    k = 0
    while k < len(words):
        w = words[k]
        before = out[-1] if out else ""
        after = words[k + 1] if k + 1 < len(words) else ""
        spelled = _spelled_label(words, k, labels)
        if spelled:
            out.append(spelled)
            notes.append(f"read '{' '.join(spelled)}' as '{spelled}' (spelled out)")
            k += len(spelled)
            continue
        said = _said(w, before, after, labels, verb_here=command and (k == 0 or before in _VERB_BEFORE))
        out.append(said or w)
        if said:
            notes.append(f"read '{w}' as '{said}' (as heard)")
        k += 1
    return out, notes


def read_text(text: str, labels: set[str]) -> tuple[str, list[str]]:
    """`read` on the words of `text`, its punctuation kept (the self-repair reader needs it)."""
    spans = [(m.start(), m.end()) for m in _WORD.finditer(text)]
    words = [text[a:b] for a, b in spans]
    read_words, notes = read(words, labels)
    if not notes:
        return text, []
    if len(read_words) != len(words):  # letters spelled out were joined: rebuild from the words
        return " ".join(read_words), notes
    pieces, last = [], 0
    for (a, b), w in zip(spans, read_words):
        pieces += [text[last:a], w]
        last = b
    return "".join(pieces) + text[last:], notes


def _said(w: str, before: str, after: str, labels: set[str], verb_here: bool) -> str | None:
    """The word said where dictation wrote `w` between `before` and `after`, or None."""
    if w in ("read", "write") and verb_here and not (after in lx.KIND_WORDS or after in lx.GENERIC_NOUNS):
        return None  # a verb ("read the label"), unless a noun follows at once ("read block farthest from me")
    if w in lx.HOMOPHONES:
        return lx.HOMOPHONES[w]
    if (lx.NUMBER_HOMOPHONES.get(w) in labels and before in _NAME_BEFORE
            and after not in _NOT_A_NAME_AFTER and after not in lx.KIND_WORDS):
        return lx.NUMBER_HOMOPHONES[w]
    if w == "logos" and all(len(lab) == 1 or lab.isdigit() for lab in labels):
        return "legos"  # no brand printed on anything: the toy bricks
    return None


def _spelled_label(words: list[str], k: int, labels: set[str]) -> str | None:
    """A label said letter by letter ("the b m w one" is bmw), when the scene prints it."""
    for n in range(min(6, len(words) - k), 1, -1):
        letters = words[k:k + n]
        if all(len(c) == 1 and c.isalpha() for c in letters) and "".join(letters) in labels:
            return "".join(letters)
    return None


__all__ = ["read", "read_text"]
