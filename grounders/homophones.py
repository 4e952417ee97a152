"""Words speech-to-text writes for the words said: "the read mug" is the red mug, "on the write end"
the right end, "blew blocks" blue ones, "the forth one" the fourth, and, where a block is labelled
with the number, "put the to between the for and the 1" names blocks 2 and 4.

Dictation writes a real word, so the typo corrector would leave it or turn it into a wrong one
("write" is one edit from "white"). Each word is read from one table (lexicon.HOMOPHONES,
lexicon.NUMBER_HOMOPHONES), only where the word it was heard as cannot stand: "read" and "write"
stay verbs where a command's verb goes, and "to" / "for" become a label only where a name goes
("the for", "block to", "the one that says for") and the scene has a block labelled so.
"""

from __future__ import annotations

from grounders import lexicon as lx

_VERB_BEFORE = ("and", "then", "please", "to", "you")  # "and then read", "can you write"
_NAME_BEFORE = ("the", "number", "no", "block", "box", "cube", "says", "reads", "labelled", "labeled", "marked",
                "numbered", "with")
_NOT_A_NAME_AFTER = {"the", "a", "an", "it", "them", "me", "you", "my", "your", "its", "this", "that", "one", "ones"}


def read(words: list[str], labels: set[str], command: bool = True) -> tuple[list[str], list[str]]:
    """`words` with what dictation wrote read as what was said, and one note per word read.
    `command` False: an answer to a question, which has no verb ("read one" is the red one)."""
    out, notes = [], []
    for k, w in enumerate(words):
        before = out[-1] if out else ""
        after = words[k + 1] if k + 1 < len(words) else ""
        said = None
        if w in lx.HOMOPHONES and not (w in ("read", "write") and command and (k == 0 or before in _VERB_BEFORE)):
            said = lx.HOMOPHONES[w]
        elif (lx.NUMBER_HOMOPHONES.get(w) in labels and before in _NAME_BEFORE
              and after not in _NOT_A_NAME_AFTER and after not in lx.KIND_WORDS):
            said = lx.NUMBER_HOMOPHONES[w]
        elif w == "logos" and all(lab.isdigit() for lab in labels):
            said = "legos"  # no brand printed on anything: the toy bricks
        if said is None:
            out.append(w)
            continue
        out.append(said)
        notes.append(f"read '{w}' as '{said}' (as heard)")
    return out, notes


__all__ = ["read"]
