"""How people build an instruction out of several pieces: self-repairs and scene-setting sentences.

Self-repairs: "take the third block — no, sorry, second" means "take the second block".
People correct themselves mid-instruction: "... the white block — no, wait, the black one",
"in the top row — sorry, I mean the bottom row — grab ...", "two spaces right — no, just one".
`repair(text)` finds the repair marker (a break in the text, then "no", "nope", "oops" or
"sorry" or "wait", optionally "wait", "I mean", "actually"; or, without punctuation, "i mean", "no wait", "wait no",
"sorry" before the correction), takes the correction up to the next break, and
puts it in place of the last word in what came before that is of the same class as the
correction's first content word (a colour for a colour, an ordinal for an ordinal, a direction,
a kind, a size, a number, a relation word), the determiner before it too when the correction
brings its own. A one-word correction swaps that word only. Without a marker, or without a word
of that class before it, the text is returned as it was.

Scene-setting: "The blocks along the far side spell out ROBOT. Take the B." `command_only(text)`
drops the sentences before the command (the last sentence with an action verb) when none of them
has one and the command refers back to nothing in them (no "it", "its", "them", "those", "that
tower", "there"): what they say is already in the scene, and the command names its object itself.

Restatements: "the block left of the block left of the yellow one - so two steps left from the yellow",
"the block above the one above the 8 — above meaning farther from me". `restated(text)` splits off a last
piece after a dash that says again, in other words, what came before it (it opens "so", "meaning", "i.e.",
"that is", "in other words", "two steps", "follow it", "X meaning ...", "... from where I am"); a grounder
that cannot read the whole line reads the description before it alone (grounders/adcg/grounder.py).
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_BREAK = r"(?:\s*[\u2014\u2013;,.!]+\s*|\s+-+\s+)"
_MARKER = re.compile(_BREAK + r"(?:(?:hmm|um|uh|oh)[\s,]+)?(?:no|nope|oops|sorry|wait)\b[\s,!.]*"
                     r"(?:(?:wait|sorry|i\s+mean|i\s+meant|actually|rather|make\s+that|scratch\s+that)\b[\s,!.]*)*",
                     re.IGNORECASE)
# Said without punctuation (dictated, or typed in a hurry): "the can on my right i mean my left",
# "the third one no wait the second", "the 3rd wait no the 4th", "the red one sorry the blue one".
_SPOKEN_MARKER = re.compile(r"\s+(?:(?:no\s+)?(?:wait\s+|sorry\s+)*(?:i\s+mean|i\s+meant|or\s+rather|make\s+that)"
                            r"|no\s+(?:wait|sorry)|wait(?:\s+(?:no|nope|sorry))*|sorry|oops)\s+(?=(?:the|my|your|a|an)\b|\w+\s*$)",
                            re.IGNORECASE)
_NEXT_BREAK = re.compile(r"\s*[\u2014\u2013;]+\s*|\s+-+\s+")
_WORD = re.compile(r"[a-z0-9]+(?:-[a-z0-9]+)*(?:'[a-z]+)?")
_DETERMINERS = {"the", "a", "an", "that", "this"}
_SKIP = {"just", "only", "actually", "the", "a", "an", "that", "this", "it's", "its", "make", "it", "my", "your"}
_CLASSES = (
    ("ordinal", set(lx.ORDINAL_WORDS) | {w.replace("_", "-") for w in lx.ORDINAL_WORDS}),
    ("number", set(lx.NUMBER_WORDS) - {"one"} | {"one"}),
    ("colour", set(lx.COLOR_WORDS)),
    ("size", set(lx.SIZE_WORDS) | set(lx.SIZE_SUPERLATIVES)),
    ("direction", set(lx.DIRECTION_WORDS)),
    ("kind", set(lx.KIND_WORDS) | set(lx.CONTAINER_WORDS)),
    ("relation", {w for w in lx.RELATION_WORDS if "_" not in w} | {"next", "left", "right"}),
)


def _class(word: str) -> str | None:
    if word.isdigit():
        return "number"
    return next((name for name, words in _CLASSES if word in words), None)


def repair(text: str) -> tuple[str, str | None]:
    """(text with the self-repair applied, a note) or (text, None); see the module docstring."""
    m = _MARKER.search(text) or _SPOKEN_MARKER.search(text)
    if m is None or not text[:m.start()].strip():
        return text, None
    before, after = text[:m.start()], text[m.end():]
    nxt = _NEXT_BREAK.search(after)
    fix, rest = (after[:nxt.start()], after[nxt.end():]) if nxt else (after, "")
    fix_words = _WORD.findall(fix.lower())
    content = [w for w in fix_words if w not in _SKIP]
    if not content or _class(content[0]) is None:
        return text, None
    kind = _class(content[0])
    old = _WORD.findall(before.lower())
    k = next((i for i in range(len(old) - 1, -1, -1) if old[i] == content[0]), None)  # "on top of" for "on ..."
    if k is None:
        k = next((i for i in range(len(old) - 1, -1, -1) if _class(old[i]) == kind), None)
    if k is None:
        return text, None
    if len(content) == 1:
        new = old[:k] + content + old[k + 1:]
        return " ".join(new) + (f", {rest.strip()}" if rest.strip() else ""), \
            f"read the correction '{content[0]}' in place of '{old[k]}'"
    else:
        start = fix_words.index(content[0])
        if start > 0 and fix_words[start - 1] in _DETERMINERS and k > 0 and old[k - 1] in _DETERMINERS:
            k -= 1
            start -= 1
        new = old[:k] + fix_words[start:]
        kinds = [w for w in old[k:] if w in lx.KIND_WORDS]
        if kinds and new[-1] == "one":  # "the blue block, no, the white one": still a block
            new[-1] = kinds[0]
    joined = " ".join(new) + (f", {rest.strip()}" if rest.strip() else "")
    return joined, f"read the correction '{fix.strip()}' in place of '{' '.join(old[k:])}'"


_SENTENCE = re.compile(r"(?<=[.?!])\s+(?=\S)")
_BACK = {"it", "its", "it's", "them", "they", "their", "those", "these", "there", "ones", "that's"}
_DEMONSTRATIVE = re.compile(r"\b(?:that|this|those|these)\s+(?:\w+\s+)?(?:" + "|".join(
    sorted(set(lx.KIND_WORDS) | set(lx.CONTAINER_WORDS) | set(lx.GENERIC_NOUNS), key=len, reverse=True)) + r")\b")
_WANT = re.compile(r"\bi\s*(?:want|'d\s+like|would\s+like|need)\b")


def _commands(sentence: str) -> bool:
    words = _WORD.findall(sentence.lower())
    return any(lx.ACTION_WORDS.get(w) for w in words) or bool(_WANT.search(sentence.lower()))


def command_only(text: str) -> tuple[str, str | None]:
    """(the command sentence, a note) when the sentences before it only set the scene, else (text, None)."""
    sentences = [s for s in _SENTENCE.split(text.strip()) if s.strip()]
    if len(sentences) < 2 or not _commands(sentences[-1]) or any(_commands(s) for s in sentences[:-1]):
        return text, None
    command = sentences[-1]
    low = command.lower()
    if any(w in _BACK for w in _WORD.findall(low)) or _DEMONSTRATIVE.search(low):
        return text, None
    said = " ".join(sentences[:-1])
    return command, f"read '{command}' alone: '{said[:80]}' sets the scene"


_DASH = re.compile(r"\s+-+\s+|\s*[\u2014\u2013]+\s*")
_RESTATING = re.compile(r"^(?:so|i\.?e\.?|that\s+is|in\s+other\s+words|meaning|as\s+in|or|like|basically)\b|"
                        r"^(?:\w+\s+){0,2}(?:meaning|means|as\s+in)\b|"
                        r"^(?:follow|go|count|move|step)\s+(?:it\s+|along\s+|on\s+|down\s+|up\s+|back\s+)|"
                        r"^(?:one|two|three|\d)\s+(?:steps?|blocks?|places?|along|over|back|in)\b|"
                        r"\bfrom\s+where\s+i\s+(?:am|stand|sit)\b|\bfrom\s+my\s+(?:side|view|point\s+of\s+view)\b",
                        re.IGNORECASE)


def restated(text: str) -> tuple[str, str] | None:
    """(the description, its restatement) when `text` ends in a restatement after a dash, else None."""
    parts = _DASH.split(text.strip())
    if len(parts) < 2 or not parts[0].strip():
        return None
    tail = parts[-1].strip().rstrip(".!?")
    if not _RESTATING.search(tail):
        return None
    head = " - ".join(p.strip() for p in parts[:-1])
    return head, tail


__all__ = ["repair", "command_only", "restated"]
