"""Board words for a person facing the table, rewritten into the forms the grammar reads.

For a person at the table its far side is the "top" ("upper", "back") and their own side the
"bottom" ("lower", "front"): features.py reads top / bottom that way when the objects lie flat.
People also name corners ("the block in the upper-left corner", "the top right one", "the
lower left corner of the grid"), the whole layout ("the grid", "the board", "the table") and a
tower's "levels". `rewrite(text)` puts these in the grammar's forms: a corner becomes two
direction adjectives on the noun ("the upper left block"), a grid is the group of blocks it is
("of the grid" -> "in the group"), "of the board" / "of the layout" go (the layout is every
object), a level is one of the tower's blocks. The words are the lexicon's (LAYOUT_NOUNS,
LEVEL_NOUNS). "The row nearest to me" named alone is the front row (framing.py)."""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders import rewrite_rules

_NOUN = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_DEPTH = r"top|upper|bottom|lower|back|far|front|near|rear"
_SIDE = r"left|right"
_S = r"[\s-]+"
# a noun's own modifiers ("the small red"), never a phrase of its own ("the one in the row")
_MODS = r"(?:(?!(?:the|a|an|in|of|on|at|from|to|and|that|which|is)\b)\w+ )*?"
_CONTAINER = lx.alternation(lx.CONTAINER_WORDS)
_GRID = "grids?"
_LAYOUT = lx.alternation(set(lx.LAYOUT_NOUNS) - {"grid"})
_LEVEL = lx.alternation(lx.LEVEL_NOUNS)
# "upper left", "top-right", "left top", "bottom right hand": depth and side in either order
_CORNER = rf"(?:very{_S}|far{_S})?(?:(?P<d1>{_DEPTH}){_S}(?P<s1>{_SIDE})|(?P<s2>{_SIDE}){_S}(?P<d2>{_DEPTH}))(?:{_S}hand)?"


# "the green one in the far right stack": a side said of a structure, no corner of the table
_NO_STRUCTURE = rf"(?!{_S}(?:{_CONTAINER})\b)"


def _corner_words(m: re.Match) -> str:
    return f"{m['d1'] or m['d2']} {m['s1'] or m['s2']}"


def _corner_np(m: re.Match) -> str:
    return f"the {_corner_words(m)} {m['pre'] or ''}{m['noun']}"


_RULES: list[tuple[re.Pattern, object, str]] = [
    # "the far right end of the row" is its right end: "far" there is a degree, and an end is no corner
    (re.compile(rf"\b(?:far|very|extreme){_S}((?:{_SIDE})(?:{_S}hand)?{_S}ends?)\b"), r"\1", "an end, not a corner"),
    # "the line in the middle of the grid": a place in the layout is that place on the table ("in the middle")
    (re.compile(rf"\b((?:in|at|on|along|across) the (?:very )?(?:{_DEPTH}|{_SIDE}|middle|centre|center)"
                rf"(?:{_S}(?:{_SIDE}|side|edge|half))?) of (?:the |this |that )?(?:whole |entire )?(?:{_GRID})\b"),
     r"\1", "a place in the grid"),
    # "except the ones in the grid": what is excluded is the group of blocks laid in rows and columns
    (re.compile(rf"\b(not|except|but|excluding)\b(.*?)\b(?:of|in|on|across|from) (?:the |this |that )"
                rf"(?:whole |entire |square |big |little |small )?(?:{_GRID})(?: of (?:{_NOUN}))?\b"),
     r"\1\2in the group", "a grid"),
    # "the top left block of the grid": elsewhere the grid alone is the whole layout, so it adds nothing
    (re.compile(rf"\s+(?:of|in|on|across|from) (?:the |this |that )(?:whole |entire )?(?:{_GRID})\b(?! of)"), "",
     "a grid"),
    # "of the square grid of blocks": a grid named as a thing of its own is the group of blocks it is
    (re.compile(rf"\b(?:of|in|on|across|from) (?:the |this |that )(?:whole |entire |square |big |little |small )?"
                rf"(?:{_GRID})(?: of (?:{_NOUN}))?\b"), "in the group", "a grid"),
    # "on the board", "of the whole layout", "of the table layout": the layout is every object, so it adds nothing
    (re.compile(rf"\s+(?:of|in|on|across|from) (?:the |this |that )?(?:whole |entire |table )?(?:{_LAYOUT})"
                rf"(?: of (?:{_NOUN}))?\b"), "", "the layout"),
    # "the grid's top left" -> "the top left"
    (re.compile(rf"\bthe (?:{_LAYOUT})(?:'s| s) "), "the ", "the layout"),
    # "the red block in the upper-left corner (of the table)" -> "the upper left red block"
    (re.compile(rf"\b(?:the|which|what|a|any) (?P<pre>{_MODS})(?P<noun>{_NOUN}) (?:(?:that is|that's|which is|is) )?"
                rf"(?:(?:sitting|standing|lying|placed|located) )?(?:in|at|on|near|by|nearest to|closest to|nearest|closest|next to) "
                rf"(?:the )?{_CORNER}(?:{_S}corner)?(?: of the table)?\b{_NO_STRUCTURE}"), _corner_np, "a corner"),
    # "give me block in upper left corner", "block at top right": the article left out
    (re.compile(rf"(?:^|(?<=\bme )|(?<=\bgrab )|(?<=\btake )|(?<=\bpick )|(?<=\bget ))(?P<pre>(?:(?:{'|'.join(sorted(lx.COLOR_WORDS, key=len, reverse=True))}) )?)(?P<noun>{_NOUN}) "
                rf"(?:in|at|on) (?:the )?{_CORNER}(?:{_S}corner)?\b{_NO_STRUCTURE}"), _corner_np, "a corner"),
    (re.compile(rf"\b(?:whatever|whichever|anything|something|what)(?: is)?(?: (?:sitting|standing|lying|placed))? "
                rf"(?:in|at|on|near|by|nearest to|closest to) the {_CORNER}(?:{_S}corner)?(?: of the table)?\b"),
     lambda m: f"the {_corner_words(m)} one", "a corner"),
    # "the upper left corner block", "the top-right corner cube" -> "the upper left block"
    (re.compile(rf"\b(?:the )?{_CORNER}{_S}corner{_S}(?P<pre>)(?P<noun>{_NOUN})\b"), _corner_np, "a corner"),
    # "the top right corner (of the table)", "top left corner" as the whole noun phrase -> "the top right one"
    (re.compile(rf"\b(?:the )?{_CORNER}{_S}corner(?: of the table)?\b"), lambda m: f"the {_corner_words(m)} one",
     "a corner"),
    # "the top level of the tower", "the second layer" -> "the top one of the tower"
    (re.compile(rf"\b(?:{_LEVEL})\b"), "one", "a level of a tower"),
    # "the far side of the table", "the top edge" -> the back: "at the back"
    (re.compile(r"\b(?:on|at|along|by|near) the (?:far|top|upper|back) (?:side|edge)(?: of the table)?(?! of)\b"),
     "at the back", "the far side"),
    (re.compile(r"\b(?:on|at|along|by|near) the (?:near|bottom|lower|front) (?:side|edge)(?: of the table)?(?! of)\b"
                r"|\bon my side(?: of the table)?\b"), "in front", "the near side"),
    # "the block which is most at right", "most to the left": the rightmost, the leftmost
    (re.compile(r"\b(?:the )?most (?:at|to|on|toward|towards)? ?(?:the |my |your )?(left|right)\b(?! of)"), r"\1most",
     "a side"),
    # "nearest my edge of the table", "at my edge": the person's side
    (re.compile(r"\b(?:nearest|closest|near|next to|by|at|along) (?:to )?my (?:edge|side|end)(?: of the table)?\b"),
     "nearest me", "the near side"),
    # "the left-hand block", "on the right hand side" -> "the left block", "on the right"
    (re.compile(rf"\b(left|right){_S}hand(?:{_S}side)?\b"), r"\1", "a side"),
]


def rewrite(text: str) -> tuple[str, list[str]]:
    """(text in the forms the grammar reads, a note naming each kind of rewrite applied)."""
    text, fired = rewrite_rules.apply(_RULES, text)
    return text, ([f"read board words ({', '.join(fired)}) as: {text!r}"] if fired else [])


__all__ = ["rewrite"]
