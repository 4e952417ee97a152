"""People's ways of counting from an end, rewritten into the forms the grammar reads.

"the one before the last", "the second from last", "two in from the far end", "the block second
from the top", "the 2nd counting from the end nearest me", "no. 2 from the left" all name an
ordinal counted from one end of a set or a structure; the grammar reads one form of each
("the next-to-last one", "the second block from the near end"). `rewrite(text)` maps the others
onto it and returns the notes saying what it read. The words are the lexicon's
(ORDINAL_WORDS, END_PHRASES); the counting itself is done by the features (features.py).
"""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders import rewrite_rules

_ORD_BY_K = {k: w for w, k in lx.ORDINAL_WORDS.items() if 0 < k <= 12 and not w[0].isdigit()}
_FROM_LAST = {2: "next to last", 3: "third to last", 4: "fourth to last"}
_ORD = lx.alternation((w for w, k in lx.ORDINAL_WORDS.items() if 0 < k <= 12))
_NUM = lx.alternation([w for w in lx.NUMBER_WORDS if w not in ("both", "pair")] + [str(k) for k in range(1, 13)])
_NOUN = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_S = r"[\s-]+"  # people join these words with spaces or hyphens
# a noun's own modifiers ("the small red"), never a phrase of its own ("the one in the row")
_MODS = r"(?:(?!(?:the|a|an|in|of|on|at|from|to|and|that|which|is)\b)\w+ )*?"
_ATTR = lx.alternation(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS))
_DIR = lx.alternation(lx.DIRECTION_WORDS)
_CONTAINERS = lx.alternation(lx.CONTAINER_WORDS)
_VERB = lx.alternation(lx.ACTION_WORDS)


# "4th from the top of the tall one", "fourth from my left in the long bent one": a structure said by its size, its
# noun left out; counted from the top or bottom it is a tower, from a side or an end a line
_HEIGHT = r"(?:tall|taller|tallest|high|higher|highest|short|shorter|shortest|low|lower|lowest|big|bigger|biggest|small|smaller|smallest|little)"
_LENGTH = r"(?:long|longer|longest|short|shorter|shortest|bent|crooked|wavy|wobbly|straight)"
_SIZED_ONE = re.compile(rf"\b(of|in|from) the ((?:[\w-]+ ){{0,2}}?)({_HEIGHT}|{_LENGTH})((?: [\w-]+)?) one\b")


def _sized_one(text: str) -> tuple[str, list[str]]:
    """'... of the tall one' -> '... of the tall tower' (counted from the top or bottom), '... in the long one' ->
    '... in the long line' (counted from a side or an end); else unchanged."""
    if not re.search(rf"\b(?:{_ORD}|next to last|middle|top|bottom)\b", text):
        return text, []
    vertical = re.search(r"\b(?:top|bottom)\b", text) is not None
    sideways = re.search(r"\bfrom (?:the |my |your )?(?:left|right|near|far|front|back)\b|\bend\b", text) is not None

    def noun(m: re.Match) -> str:
        size = m[3]
        if vertical and re.fullmatch(_HEIGHT, size):
            return f"{m[1]} the {m[2]}{size}{m[4]} tower"
        if sideways and not vertical and re.fullmatch(_LENGTH, size):
            return f"{m[1]} the {m[2]}{size}{m[4]} line"
        return m[0]

    said = _SIZED_ONE.sub(noun, text)
    return said, (["a structure said by its size"] if said != text else [])


def _k(word: str) -> int:
    """2 for 'second', '2nd', 'two' or '2'."""
    return lx.ORDINAL_WORDS.get(word) or lx.NUMBER_WORDS.get(word) or int(word)


def _ordinal(k: int) -> str:
    return _ORD_BY_K.get(k, f"{k}th")


def _from_last(k: int) -> str:
    return "last" if k == 1 else _FROM_LAST.get(k, f"{_ordinal(k)} to last")


# "the second nearest", "2nd-closest", "the third leftmost block": an ordinal said on a superlative, counted from
# the end that superlative names ("the second nearest" is "the nearest but one"); "the 2nd closest to the bowl" is a
# ranking by a landmark, left to the grammar
_SUPERLATIVE_END = {"nearest": "near end", "closest": "near end", "farthest": "far end", "furthest": "far end",
                    "leftmost": "left", "rightmost": "right", "highest": "top", "topmost": "top", "uppermost": "top",
                    "lowest": "bottom", "bottommost": "bottom"}
_BUT_ONE_OF = {"nearest": "nearest", "closest": "closest", "farthest": "farthest", "furthest": "furthest",
               "leftmost": "leftmost", "rightmost": "rightmost", "highest": "highest", "topmost": "top",
               "uppermost": "top", "lowest": "lowest", "bottommost": "lowest"}
_SUP = lx.alternation(_SUPERLATIVE_END)


def _ordinal_superlative(m: re.Match) -> str:
    k, sup, noun = _k(m[1]), m[2], (m[3] or "").strip()
    if k == 2:
        return f"the {_BUT_ONE_OF[sup]} but one" + (f" {noun}" if noun else "")
    return f"the {_ordinal(k)} {noun or 'one'} from the {_SUPERLATIVE_END[sup]}"



# fillers between a relative clause's verb and its ordinal ("the block that's, like, second from my left")
_HEDGE = r"(?:like|um+|uh+|er+|erm|sort of|kind of|kinda|sorta|maybe|probably|perhaps|roughly|about|i think|i guess)"
_FROM_END = (r"from (?:the |my |your )?(?:very )?(?:left|right|top|bottom|near|far|front|back|end)(?:[\s-]+hand)?"
             r"(?: side| end)?")

_PLURAL = lx.alternation(lx.PLURAL_NOUNS)
_COUNT_WORD = rf"(?:{_ORD}|next to last|second to last|third to last|penultimate|last|first|middle)"


def _single(plural: str) -> str:
    """'ones' -> 'one', 'blocks' -> 'block', 'boxes' -> 'box' (a lexicon noun), else the word."""
    for single in (plural[:-1], plural[:-2], plural[:-3] + "y"):
        if single in lx.KIND_WORDS or single in lx.GENERIC_NOUNS:
            return single
    return plural


def _set_noun(said: str) -> str:
    """'red ones' -> 'red one', 'blue blocks' -> 'blue block', 'red' -> 'red one'."""
    words = said.split()
    last = words[-1]
    return " ".join(words[:-1] + [_single(last)]) if last in lx.PLURAL_NOUNS else f"{said} one"


# the set ends at its plural or colour: "of the blue stack" names a structure, no set ("the middle of the blue stack")
_SET = rf"(?P<set>(?:(?:{_ATTR}) )*(?:{_PLURAL}|{_ATTR}))\b(?!(?: [\w-]+)? (?:{_PLURAL}|{_NOUN}|{_CONTAINERS})\b)"
# "of the reds in the back row, the second from the left": the set said first, then the count among it
_SET_FIRST = re.compile(rf"^(?:of|from|among|out of) (?:the|those|these) {_SET}"
                        rf"(?P<where>(?: (?:in|on|at|of|along) the (?:[\w-]+ ){{0,2}}?(?:{_CONTAINERS}))?)"
                        rf" (?:(?:i want|take|grab|give me|get|pick up|pick) )?the (?P<k>{_COUNT_WORD})(?: one)?\b(?P<rest>.*)$")


_RULES: list[tuple[re.Pattern, object, str]] = [
    # "the third of the red ones", "the second of the reds", "the last of the blue blocks": counted among that set
    (re.compile(rf"\bthe (?P<k>{_COUNT_WORD}) (?:one )?of (?:the|those|these) {_SET}"),
     lambda m: f"the {m['k']} {_set_noun(m['set'])}", "an ordinal of a set"),
    (_SET_FIRST, lambda m: f"the {m['k']} {_set_noun(m['set'])}{m['rest']}{m['where']}", "an ordinal of a set said first"),

    (re.compile(rf"\b(that is|that's|which is|who is) (?:{_HEDGE} )+(?=(?:{_ORD}|next to last|second to last|last|first)\b)"),
     r"\1 ", "a filler before an ordinal"),
    (re.compile(rf"\b(?:the )?({_ORD}){_S}({_SUP})\b(?!(?: [\w-]+){{0,2}} (?:to|from) (?!me\b|us\b))((?: (?:{_MODS})(?:{_NOUN}))?)"),
     _ordinal_superlative, "an ordinal on a superlative"),
    # "the second closest to me", "2nd farthest from me": that end is the person's anyway
    (re.compile(rf"\b((?:nearest|closest|farthest|furthest) but one(?: (?:{_MODS})(?:{_NOUN}))?) (?:to|from) (?:me|us)\b"),
     r"\1", "an ordinal on a superlative"),
    (re.compile(rf"\b((?:{_ORD}) (?:(?:{_MODS})(?:{_NOUN}) )?from the (?:near|far) end) (?:to|from) (?:me|us)\b"),
     r"\1", "an ordinal on a superlative"),
    # "the nearest but one of the 3 in the yellow column": the count of the set a structure names restates it
    (re.compile(rf"\b((?:{_ORD}|but one|one|block|cube)) (?:of|from) the (?:{_NUM}) (?=(?:in|of|on|at|from) the\b)"),
     r"\1 ", "a count of a structure's members"),
    # "the block in the right column that is second from the top" -> "the second block from the top in the right column"
    (re.compile(rf"\bthe ({_MODS})({_NOUN}) ((?:in|of|from|on) the (?:[\w-]+ ){{0,2}}?(?:{_CONTAINERS})) "
                rf"(?:that is|that's|which is|who is) ({_ORD}|next to last|second to last|third to last|last|first) "
                rf"({_FROM_END})"),
     r"the \4 \1\2 \5 \3", "an ordinal after its structure"),
    # "counting from the left", "counted from", "starting from", "going from": the side counted from
    (re.compile(r"\b(?:counting|counted|starting|beginning|going|as you count|if you count)\s+(?:from|at)\b"),
     "from", "counting from"),
    # "if you count from left", "when i count from the right": the side counted from
    (re.compile(r",?\s*\b(?:when|if|as|while)\s+(?:i|you|we|one)\s+(?:count|counts|start|begin)(?:\s+them|\s+it)?\s+"
                r"(?:from|at)\b"), " from", "counting from"),
    # "the before-last block", "the block before last": the next to last
    (re.compile(rf"\bthe before{_S}(?:the{_S})?last\b"), "the next to last", "the one before the last"),
    # "from the left-hand side", "from the left side" -> "from the left"
    (re.compile(rf"\bfrom the (left|right){_S}(?:hand{_S})?(?:side|edge)\b"), r"from the \1", "side"),
    # "from my left-hand end", "from your right end": a side's end is that side ("from my left")
    (re.compile(rf"\bfrom (my|your|the) (left|right)(?:{_S}hand)?(?:{_S}side)?{_S}end(?: of\b)?"),
     lambda m: f"from {m[1]} {m[2]}" + (" in" if m[0].endswith(" of") else ""), "a side's end"),
    # "from the end on my right", "the end to my left", "the end at the left": that side's end is that side
    (re.compile(rf"\bfrom the end (?:that is |that's |which is )?(?:on|at|to|toward|towards|by) (my|your|the) (left|right)"
                rf"(?:{_S}hand)?(?:{_S}side)?\b"), r"from \1 \2", "a side's end"),
    # "the end nearest me", "my end", "this end", "the end on my side": the near end (the person's frame)
    (re.compile(r"\b(?:the end (?:(?:that is|that's|which is)\s+)?(?:nearest|closest|nearer|closer|near|next)(?: to)? (?:me|us)"
                r"|the end (?:on|at|by) my side|the end by me|my end|this end|the end (?:facing|toward|towards) me)\b"),
     "the near end", "the end nearest you"),
    (re.compile(r"\bthe end (?:(?:that is|which is)\s+)?(?:farthest|furthest|farther|further) (?:away )?from (?:me|us)\b"
                r"|\bthe end away from (?:me|us)\b|\bthat end\b"), "the far end", "the end away from you"),
    # "your end", "the end nearest the robot", "the robot's side": counted from the robot
    (re.compile(r"\b(?:your end|your side|the end (?:nearest|closest|nearer|closer|near|next)(?: to)? (?:you|the robot)"
                r"|the robot(?:'s| s)? (?:side|end)|the end (?:on|at|by) (?:your|the robot's) side)\b"),
     "the robot's end", "the robot's end"),
    # "the end of the row nearest me" -> "the near end of the row"
    (re.compile(rf"\bthe end of (the (?:\w+ )?(?:{'|'.join(lx.CONTAINER_WORDS)})) (?:(?:that is|which is) )?"
                rf"(?:nearest|closest|near)(?: to)? me\b"),
     r"the near end of \1", "the end nearest you"),
    # "the second from last", "the 2nd block to last", "the second last", "the third from the end"
    (re.compile(rf"\b({_ORD}|{_NUM})(?:{_S}({_NOUN}))?{_S}(?:from|to){_S}(?:the{_S})?(?:very{_S})?(?:last|end)\b"
                rf"(?!{_S}but)"),
     lambda m: _from_last(_k(m[1])) + (f" {m[2]}" if m[2] else ""), "counted from the last"),
    (re.compile(rf"\b({_ORD}){_S}last\b(?!{_S}but)"), lambda m: _from_last(_k(m[1])), "counted from the last"),
    (re.compile(rf"\blast{_S}but{_S}(two|three)\b"), lambda m: _from_last(_k(m[1]) + 1), "counted from the last"),
    (re.compile(rf"\b(?:one{_S})?but{_S}last\b"), "next to last", "counted from the last"),
    # "the before-last block" (French "l'avant-dernier", German "vorletzte")
    (re.compile(rf"\bbefore{_S}(?:the{_S})?last\b(?={_S}(?:{_NOUN})\b)"), "next to last", "counted from the last"),
    # "the one (just) before the last (one)" -> "the next to last one"; "the one after the first" -> "the second one"
    (re.compile(rf"\bthe ({_MODS})({_NOUN}) (?:just |right |immediately )?before (?:the )?(?:very )?last(?: (?:{_NOUN}))?\b"),
     r"the next to last \1\2", "the one before the last"),
    (re.compile(rf"\bthe ({_MODS})({_NOUN}) (?:just |right |immediately )?after the first(?: (?:{_NOUN}))?\b"),
     r"the second \1\2", "the one after the first"),
    # "the next-to-top one", "the one just below the top", "the block above the bottom one": second from that end
    (re.compile(rf"\bnext{_S}to{_S}(top|bottom)(?:{_S}most)?(?: (?:one|block|cube))?\b"), r"second from the \1",
     "counted from the top or bottom"),
    (re.compile(r"\b(the (?:one|block|cube)) (?:just |right |directly )?(?:below|under|underneath|beneath) the (?:very )?top"
                r"(?: one| block| cube)?\b"), r"\1 second from the top", "counted from the top or bottom"),
    (re.compile(r"\b(the (?:one|block|cube)) (?:just |right |directly )?(?:above|over|on top of) the (?:very )?bottom"
                r"(?: one| block| cube)?\b"), r"\1 second from the bottom", "counted from the top or bottom"),
    # "the second one down from the top", "third up from the bottom", "the 2nd block along from the left": the way the
    # count runs said between the ordinal and its end
    (re.compile(rf"\b({_ORD})((?: (?:{_MODS})(?:{_NOUN}))?) (?:down|up|along|over|across|back) (?=from\b)"),
     r"\1\2 ", "the way the count runs"),
    # "counting up three from the table": a tower counted from its bottom
    (re.compile(rf"\b((?:{_ORD}|{_NUM})\b(?: [\w-]+){{0,3}}? )from the (?:table|ground|floor|base)\b"
                r"(?! (?:edge|top|centre|center|middle|surface|of)\b)"), r"\1from the bottom", "counted from the table"),
    # "two down from the top", "one up from the bottom": that many steps from the end, so one more counted
    (re.compile(rf"\b({_NUM}) (?:down|below) from the (?:very )?top\b"),
     lambda m: f"{_ordinal(_k(m[1]) + 1)} from the top", "steps from the top or bottom"),
    (re.compile(rf"\b({_NUM}) (?:up|above) from the (?:very )?bottom\b"),
     lambda m: f"{_ordinal(_k(m[1]) + 1)} from the bottom", "steps from the top or bottom"),
    # "no. 2 from the left", "number two from the right", "#3 from the top" (a label would have been read already)
    (re.compile(rf"\b(?:the )?(?:({_NOUN}) )?(?:no\.?|number|nr\.?|num\.?|#)\s*({_NUM})(?= (?:from|counting)\b)"),
     lambda m: f"the {_ordinal(_k(m[2]))} {m[1] or 'one'}", "a number counted from an end"),
    # "count two from the right", "count in three from the left end", "counting down two from the top": the one the
    # count stops at, the second / third from that end
    (re.compile(rf"\b(?:count|counting)(?: (?:them|it|along|over|across|in|down|up|back|off))* ({_NUM}|{_ORD})"
                rf"(?: (?:{_NOUN}))?(?: (?:in|down|up|along|over|across|back|off))? (?=from\b)"),
     lambda m: f"the {_ordinal(_k(m[1]))} one ", "a count that stops"),
    # "two in from the far end", "the block two in from the left" -> "the second (block) from ..."
    (re.compile(rf"\b(?:the )?(?:({_NOUN}) )?({_NUM}|{_ORD}) in from\b"),
     lambda m: f"the {_ordinal(_k(m[2]))} {m[1] + ' ' if m[1] else ''}from", "counted in from an end"),
    # "the middle two blocks", "the centre 2 of the row": a place before a count -> "the two middle blocks" (the
    # grammar's order: count, then the place, then the noun; "the middle pair" is a pair unit, pair_units.py)
    (re.compile(rf"(?:\bthe |^)(?:very )?(middle|centre|center|central) (?!one\b)({_NUM})\b(?: (?:of )?({_NOUN}))?"),
     lambda m: f"the {m[2]} middle {m[3] if m[3] and m[3] not in ('one', 'ones') else 'ones'}",
     "a place before a count"),
    # "2nd red from left", "middle blue in the bottom row": an ordinal and a colour with no noun -> "the 2nd red one"
    (re.compile(rf"\b(?:the )?({_ORD}|middle|next to last)((?: (?:{_ATTR}))+)(?= (?:from|in|on|at|of)\b|$)"),
     r"the \1\2 one", "an ordinal without its noun"),
    # "3rd from the left", "grab 2nd in the row": an ordinal with no noun and no article -> "the 3rd one"
    (re.compile(rf"(^|\b(?:{_VERB}) )({_ORD})(?= (?:from|in|on|of|at)\b)"), r"\1the \2 one", "an ordinal without its noun"),
    # "next to last from the right on the near row", "grab second to last in the row": no article either
    (re.compile(rf"(^|\b(?:{_VERB}) |, )(next to last|second to last|third to last|penultimate)(?= (?:from|in|on|of|at)\b)"),
     r"\1the \2 one", "an ordinal without its noun"),
    (re.compile(rf"\bthe ({_ORD}) (?=(?:from|in|on|of|at)\b)"), r"the \1 one ", "an ordinal without its noun"),
    # "from left" -> "from the left"; "in back row" -> "in the back row"
    (re.compile(r"\bfrom (?=(?:left|right|front|back|top|bottom|far|near)\b)"), "from the ", "a missing article"),
    (re.compile(rf"\b(in|of|on) ((?:(?:{_DIR}|{_ATTR}) )+(?:{_CONTAINERS}))\b"), r"\1 the \2", "a missing article"),
    # "3rd from the left back row" -> "3rd from the left in the back row"
    (re.compile(rf"\b(from the (?:left|right|front|back|top|bottom|far|near)(?: end)?) ((?:(?:{_DIR}|{_ATTR}) )*"
                rf"(?:{_CONTAINERS}))\b"), r"\1 in the \2", "a missing preposition"),
    # "3rd from the left in the back", "2nd from right at the front": counted across the things along that edge,
    # which is the row there ("in the back row")
    (re.compile(rf"^(?!.*\b(?:{_CONTAINERS})\b)(.*\b(?:{_ORD}|next to last)\b.*\bfrom the (?:left|right)\b.*?"
                rf"\b(?:in|at|along) the (?:back|front|far|near))$"), r"\1 row", "a row along an edge"),
    # "next to last on the right" -> "second from the right"
    (re.compile(r"\b(?:next to last|second to last|penultimate)( one| block| cube)? on the (left|right)\b"),
     r"second\1 from the \2", "counted from the last"),
    # "2nd from the end in the far row, right side end" -> "2nd from the right end in the far row"
    (re.compile(r"\bfrom the end\b(.*?) (left|right|far|near)(?: hand| side)* end$"), r"from the \2 end\1",
     "which end"),
    # "far end of the blue line" (no head noun) -> "the one at the far end of the blue line"
    (re.compile(r"^(?:the )?((?:far|near|left|right|top|bottom|front|back) end)\b(?= of\b| in\b|$)"),
     r"the one at the \1", "an end without its noun"),
    # "the one next to last in the back row", "the block second to last": counted from the last, after its noun
    (re.compile(rf"\bthe ({_MODS})({_NOUN}) (?:(?:that is|that's|which is) )?(next to last|second to last|third to last)"
                r"(?= (?:in|of|on|from|at)\b|$)"), r"the \3 \1\2", "an ordinal after its noun"),
    # "the back row's next to last block", "the tower's second block from the top": the structure's member
    (re.compile(rf"\bthe ((?:\w+ )?(?:{_CONTAINERS}))(?:'s| s) ((?:{_ORD}|next to last|second to last|third to last|last"
                rf"|first|middle) (?:{_MODS})(?:{_NOUN})(?: from the (?:left|right|top|bottom|near end|far end))?)"),
     r"the \2 in the \1", "an ordinal of a structure's"),
    # "the biggest group's yellow block", "the column's blue one": a member named by its own words
    (re.compile(rf"\bthe ((?:\w+ )?(?:{_CONTAINERS}))(?:'s| s) ((?:(?:{_ATTR}) )+(?:{_NOUN}))\b"),
     r"the \2 in the \1", "a structure's member"),
    # "the block second from the top" -> "the second block from the top"
    (re.compile(rf"\bthe ({_MODS})({_NOUN}) (?:(?:that is|that's|which is) )?({_ORD}|next to last|second to last"
                rf"|third to last|last|first) (?=from\b)"), r"the \3 \1\2 ", "an ordinal after its noun"),
    # "the second from the left of the far row" -> "... from the left in the far row" (not "left of" the row)
    (re.compile(rf"\b(from (?:the|my|your) (?:left|right|far end|near end|(?:left|right)(?: hand)?(?: side| end)))"
                rf" of (the (?:\w+ )?(?:{_CONTAINERS}))\b"),
     r"\1 in \2", "a missing preposition"),
    # "the last one on the left of the back row": the side of the row's members, not the place left of the row
    (re.compile(rf"\b((?:{_ORD}|next to last|first|last) (?:{_MODS})(?:{_NOUN}) (?:on|to|at) (?:the|my|your) (?:left|right)"
                rf"(?: side| hand side| end)?) of (the (?:\w+ )?(?:{_CONTAINERS}))\b"), r"\1 in \2", "a missing preposition"),
    # "the second one on the left (side) in the back row": counted from the left ("the last one on the left" is its first)
    (re.compile(rf"\b(?!last\b|first\b)({_ORD}) ((?:{_MODS})(?:{_NOUN})) (?:on|to|at) (the|my|your) (left|right)"
                rf"(?: side| hand side| end)?(?= (?:in|of) the\b|,|$)"), r"\1 \2 from \3 \4", "counted from a side"),
    # "the next to last of the long row" -> "the next to last one in the long row"
    (re.compile(rf"(?<!\bin )(?<!\bat )\bthe ({_ORD}|next to last) (?:of|in) (the (?:\w+ )?(?:{_CONTAINERS}))\b"),
     r"the \1 one in \2", "an ordinal without its noun"),
    # "in the row that is behind the mug": a structure's relation said as a clause
    (re.compile(rf"\b(the (?:\w+ )?(?:{_CONTAINERS})) (?:that is|that's|that s|which is|which s) (?=(?:behind|in front of"
                r"|left of|right of|next to|near|beside|closest to|nearest to|by|on)\b)"), r"\1 ", "a structure's relation"),
    # "in the row the next to last block from the right": the structure said first, with no comma
    (re.compile(rf"^((?:in|of|from) the (?:\w+ )?(?:{_CONTAINERS})"
                rf"(?: (?:behind|in front of|left of|right of|next to|near|beside|closest to|nearest to|by) the "
                rf"(?:\w+ ){{0,2}}?(?:{_NOUN}))?) ((?:(?:{_VERB}) (?:up )?)?)(the (?:{_ORD}|next to last|middle)\b.*|"
                r"the .*\b(?:leftmost|rightmost|nearest|farthest|furthest|closest|top|bottom)\b.*)$"),
     r"\2\3 \1", "the structure said first"),
    # "the second one from the left in the red in the back row" (the set said first, moved after): among the reds
    (re.compile(rf"\bthe (?P<k>{_COUNT_WORD}) one (?P<end>(?:{_FROM_END} )?)in (?:the|those|these) {_SET}"
                rf"(?= (?:in|on|of|along) the\b)"),
     lambda m: f"the {m['k']} {_set_noun(m['set'])} {m['end']}".rstrip(), "an ordinal of a set said first"),
]


# "the block after the blue one", "the one just before the white one", "the cube following the red one":
# the neighbour on the side the counting runs toward (after) or comes from (before)
_SEQUENCE = re.compile(rf"\bthe ({_MODS})({_NOUN}) (?:(?:that|which) (?:comes?|is|sits?|stands?) |coming |sitting )?"
                       r"(?:just |right |immediately |directly |straight )?(?:next )?(after|before|following|preceding)"
                       rf" the ({_MODS})({_NOUN})\b")
# the end counted from, as the rules above leave it ("from the left", "from the near end", "from the top")
_COUNTED_FROM = re.compile(r"\bfrom (?:the |my |your )?(left|right|near|front|far|back|top|bottom)\b")
# the side "after" lies on, counted from each end: away from that end
_AFTER_FROM = {"left": "right of", "right": "left of", "near": "behind", "front": "behind", "far": "in front of",
               "back": "in front of"}
_OPPOSITE = {"right of": "left of", "left of": "right of", "behind": "in front of", "in front of": "behind",
             "on": "under", "under": "on"}


def _after_side(text: str) -> str:
    """The relation that "after" means in `text`: away from the end it counts from; else in the
    order people count a structure (a row left to right, a column from the near end, a tower up)."""
    words = set(text.split())
    tower = any(lx.CONTAINER_WORDS.get(w) == "tower" for w in words)
    said = _COUNTED_FROM.findall(text)
    if said:
        end = said[-1]
        if end in ("top", "bottom"):
            return ("under" if end == "top" else "on") if tower else ("in front of" if end == "top" else "behind")
        return _AFTER_FROM[end]
    if tower:
        return "on"
    return "behind" if any(lx.CONTAINER_WORDS.get(w) == "column" for w in words) else "right of"


def _sequence(text: str) -> tuple[str, list[str]]:
    """'the block after the blue one' -> 'the block right of the blue one' (see _after_side)."""
    m = _SEQUENCE.search(text)
    if m is None:
        return text, []
    side = _after_side(text)
    side = side if m[3] in ("after", "following") else _OPPOSITE[side]
    said = f"the {m[1]}{m[2]} {side} the {m[4]}{m[5]}"
    text = text[:m.start()] + said + text[m.end():]
    # the end counted from has said which way "after" runs; the grammar has no use for it beside a neighbour
    return " ".join(_COUNTED_FROM.sub("", text).split()).replace(" ,", ","), ["the one after another"]


# "next to last from the right", "the second-to-last block from my left": the one next to that end's last, the second
# counted from it. Read on the words as said (grounders/adcg/grounder.py), before the rewriters move a count's end
# next to its ordinal: "the next-to-last one in the front row, counting from my left" and "the block before the last
# when i count from left" are the last but one of that count.
_NEXT_TO_LAST_FROM = re.compile(rf"\b(?:next{_S}to{_S}last|second{_S}to{_S}last|penultimate)( one| block| cube)? (from (?:the|my|your) "
                                r"(?:left|right|top|bottom|near end|far end|front|back))\b")


def next_to_last_from(text: str) -> tuple[str, list[str]]:
    """'next to last from the right' -> 'second from the right' (see _NEXT_TO_LAST_FROM), with a note."""
    said = _NEXT_TO_LAST_FROM.sub(r"second\1 \2", text)
    return said, (["read 'next to last from' an end as the second from it"] if said != text else [])


def rewrite(text: str) -> tuple[str, list[str]]:
    """(text in the forms the grammar reads, a note per kind of rewrite applied)."""
    text, sized = _sized_one(text)
    text, fired = rewrite_rules.apply(_RULES, text)
    fired = sized + fired
    text, seq = _sequence(text)
    fired += seq
    return text, ([f"read counting words ({', '.join(fired)}) as: {text!r}"] if fired else [])


__all__ = ["rewrite", "next_to_last_from"]
