"""Hurried noun phrases, as the grammar reads them (issue 13: people's words).

    plain("the top white")             -> "the top white one"      (a colour standing for its object)
    plain("the tall towers top")       -> "the top block of the tall tower"
    plain("the right end row block")   -> "the block at the right end of the row"
    plain("far-end blue")              -> "the blue one at the far end"
    plain("move right end of far row") -> "move the block at the right end of far row"
    arrow("orange one -> end of the blue row") -> "move orange one to end of the blue row"

Input is normalized text (grounders/normalize.py), except for `arrow`, which reads the raw line
(normalizing drops the arrow).
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_COLOURS = lx.alternation(lx.COLOR_WORDS)
_LINES = r"row|column|line|tower|stack|pile"
_NOUNS = set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS) | set(lx.COLOR_WORDS) \
    | set(lx.SIZE_WORDS) | {"one", "ones"}
# After a colour these end its noun phrase: the colour stands for the object ("put black on the stack").
_ENDS = set(lx.RELATION_WORDS) | {"from", "to", "at", "then", "please", "pls"} | set(lx.NUMBER_WORDS)
_NOT_BEFORE = {"is", "are", "not", "isn't", "aren't", "but", "than", "and", "or"}

_POSSESSIVE = re.compile(rf"\b(?:the\s+)?(?P<s>(?:\w+\s+)?(?:{_LINES}))(?:'s|s)\s+(?P<p>top|bottom|left|right|first|last|"
                         r"middle|leftmost|rightmost)(?:\s+(?P<n>block|one|cube))?\b")
_END_LINE_NOUN = re.compile(rf"\b(?:the\s+)?(?P<end>far|near|left|right|front|back|top|bottom)[\s-]+end\s+(?P<line>{_LINES})"
                            r"\s+(?P<n>block|cube|one)\b")
_END_COLOUR = re.compile(rf"\b(?:the\s+)?(?P<end>far|near|left|right|front|back)[\s-]end\s+(?P<c>{_COLOURS})"
                         r"(?:\s+(?P<n>block|cube|one))?\b")
_BARE_END = re.compile(rf"^(?P<v>\w+)\s+(?:the\s+)?(?P<end>far|near|left|right|front|back)\s+end\s+of\s+"
                       rf"(?=(?:the\s+)?(?:\w+\s+)?(?:{_LINES})\b)")
_HAND = re.compile(r"\b(left|right)[\s-]+hand\b")  # "the right-hand end" is its right end
_ARROW = re.compile(r"^\s*(?P<obj>[^-=>→]+?)\s*(?:->|=>|→|-->)\s*(?:to\s+)?(?P<dest>.+)$")


def arrow(text: str) -> str:
    """'X -> Y' as 'move X to Y' (an arrow between an object and a place is a move); else `text`."""
    m = _ARROW.match(text)
    if not m or m["obj"].split()[0].lower() in lx.ACTION_WORDS:
        return text
    return f"move {m['obj']} to {m['dest']}"


def plain(text: str) -> str:
    """The hurried forms above rewritten; anything else unchanged."""
    text = _HAND.sub(r"\1", text)
    text = _POSSESSIVE.sub(lambda m: f"the {m['p']} {m['n'] or 'block'} of the {m['s']}", text)
    text = _END_LINE_NOUN.sub(lambda m: f"the {m['n']} at the {m['end']} end of the {m['line']}", text)
    text = _END_COLOUR.sub(lambda m: f"the {m['c']} {m['n'] or 'one'} at the {m['end']} end", text)
    m = _BARE_END.match(text)
    if m and lx.ACTION_WORDS.get(m["v"]):
        rest = text[m.end():]
        text = f"{m['v']} the block at the {m['end']} end of {rest if rest.startswith('the ') else 'the ' + rest}"
    return _elided_noun(text)


def _elided_noun(text: str) -> str:
    """'the top white' -> 'the top white one': a colour whose noun phrase ends at it names its object."""
    words = text.split()
    out = []
    for i, w in enumerate(words):
        out.append(w)
        if w not in lx.COLOR_WORDS or (i and words[i - 1] in _NOT_BEFORE):
            continue
        after = words[i + 1] if i + 1 < len(words) else None
        if after is None or (after not in _NOUNS and (after in _ENDS or after.isdigit())):
            out.append("one")
    return " ".join(out)


__all__ = ["arrow", "plain"]
