"""What people say about a structure and its members, read as the plain forms the grammar knows.

    the taller of the two towers          -> the taller tower
    the far end of the column             -> the farthest one of the column
    the top of the short stack            -> the top one of the short stack
    the row of blocks that are touching   -> the touching row of blocks
    the green block on top of the tower   -> the top green block of the tower   (not after a place verb)

A part noun ("end", "top", "middle") names the member at that place only when a structure word
follows it; after a preposition ("put it at the far end of the row") it names a place, which the
move reader (moves.py) handles, so it is left alone.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_WORDS = lambda table: lx.alternation(table)  # noqa: E731 (a regex alternation)
_CONTAINER = _WORDS(lx.CONTAINER_WORDS)
_CONTAINER_RE = re.compile(rf"\b(?:{_CONTAINER})\b")
_PLURALS = {w for w in lx.CONTAINER_WORDS if w in lx.PLURAL_NOUNS or (w.endswith("s") and w[:-1] in lx.CONTAINER_WORDS)}
_PLURAL_CONTAINER = _WORDS(_PLURALS)
_SINGULAR = {w: w[:-1] if w[:-1] in lx.CONTAINER_WORDS else next(
    (s for s, t in lx.CONTAINER_WORDS.items() if t == lx.CONTAINER_WORDS[w] and s not in _PLURALS), w) for w in _PLURALS}
_EXTENT = _WORDS(lx.EXTENT_WORDS)
_KIND = _WORDS(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_COUNT = r"(?:(?:two|three|four|five|both|2|3|4|5)\s+)?"
_DET = r"(?:the|that|this|these|those)"

# "the longer of the two rows", "the shortest one of the stacks"
_PARTITIVE = re.compile(rf"\b{_DET}\s+({_EXTENT})\s+(?:one\s+)?(?:of|among)\s+{_DET}\s+{_COUNT}({_PLURAL_CONTAINER})\b")

# "the row of blocks that are touching", "the row of touching blocks", "the spread out group"
_SPACING_AFTER = re.compile(
    rf"\b({_CONTAINER})\s+of\s+((?:\w+\s+){{0,2}}?(?:{_KIND}))\s+(?:that\s+|which\s+)?(?:are\s+|is\s+)?"
    r"(touching|touch|spread\s+out|spaced\s+out|spaced\s+apart|close\s+together|packed\s+together)(?:\s+each\s+other)?\b")
_SPACING_BEFORE = re.compile(rf"\b({_CONTAINER})\s+of\s+(touching|packed|loose|spread[\s-]out|spaced[\s-]out)\s+")
_SPACED_OUT = re.compile(r"\b(?:spread|spaced)[\s-](?:out|apart)\b")
_SPACING_WORD = {"touch": "touching", "touching": "touching", "close together": "tight", "packed together": "packed"}

# "the far end of the column", "the very top of the tall tower", "the middle of the row"
_PREPOSITIONS = {"at", "to", "on", "onto", "from", "by", "near", "past", "beyond", "toward", "towards", "into", "off",
                 "beside", "in", "of", "next_to", "close_to", "behind"}
_END_SIDE = {"left": "leftmost", "leftmost": "leftmost", "right": "rightmost", "rightmost": "rightmost",
             "near": "nearest", "nearer": "nearest", "nearest": "nearest", "close": "nearest", "closest": "nearest",
             "front": "nearest", "far": "farthest", "farther": "farthest", "farthest": "farthest", "back": "farthest",
             "top": "top", "upper": "top", "bottom": "bottom", "lower": "bottom"}
_PART = re.compile(
    rf"(^|\S+\s+)(?:the\s+|(my|your)\s+)?(?:very\s+)?(?:({_WORDS(_END_SIDE)})\s+)?(end|top|bottom|middle|centre|center)\s+"
    rf"(of|in|on)\s+(?=({_DET}\s+)?(?:[\w-]+\s+){{0,4}}?(?:{_CONTAINER})\b)")
# "the green block on top of the short tower" (a description, not a destination)
_ON_TOP = re.compile(rf"\bthe\s+((?:[\w-]+\s+){{0,3}}?(?:{_KIND}))\s+(?:on|at)\s+(?:the\s+)?top\s+of\s+"
                     rf"(?={_DET}\s+(?:[\w-]+\s+){{0,3}}?(?:{_CONTAINER})\b)")


# "the shorter stack, the one with only two blocks in it" -> "the shorter stack of two"
_APPOSITION = re.compile(
    rf"\b({_CONTAINER})\s*,?\s+(?:the\s+one\s+)?(?:with|that\s+has|that\s*'?s|that\s+is|which\s+has|which\s+is)\s+"
    r"(?:only\s+|just\s+)?(\w+)\s+(?:blocks?|cubes?|boxes|high|tall|long|in\s+it)(?:\s+in\s+it)?\b")
# "the taller tower, the four-high one", "the long row - the five-block one": its size said again
_SIZED_ONE = re.compile(
    rf"\b({_CONTAINER})\s*,?\s+(?:the|that)\s+(two|three|four|five|six|seven|2|3|4|5|6|7)[\s-]+(?:blocks?[\s-]+)?"
    r"(?:high|tall|long|blocks?|cubes?|storey|story|level)\s+(?:one|stack|tower|row|line|column)\b(?=\s*(?:,|$))")
# "short row left end", "tall tower 2nd from top", "short towers top block": a structure named first,
# with no comma, then its member (a possessive without its apostrophe).
_MEMBER_WORDS = {"end", "top", "bottom", "middle", "centre", "center", "one", "1", "block", "cube", "piece",
                 "leftmost", "rightmost", "nearest", "farthest", "furthest", "closest", "highest", "lowest", "first",
                 "last", "left", "right", "far", "near", "front", "back", "upper", "lower", "2nd", "3rd", "second",
                 "third", "next_to_last", "penultimate"}
# A superlative with its complement after a structure picks the structure ("the tower closest to you").
_COMPARED = {"nearest", "closest", "farthest", "furthest", "leftmost", "rightmost", "highest", "lowest"}
_COMPLEMENT = {"to", "from", "me", "you", "u", "my", "your", "the", "us", "of", "on", "in", "at"}
_LEADING = re.compile(
    rf"^(?:the\s+)?((?:[\w-]+\s+){{0,2}}?(?:{_CONTAINER}))(?:'s|s'|s)?\s+"
    rf"(?=(?:{_WORDS(_MEMBER_WORDS)})\b)(.+)$")


def _partitive(text: str) -> str:
    """'the longer of the two rows' -> 'the longer row'."""
    return _PARTITIVE.sub(lambda m: f"the {m[1]} {_SINGULAR.get(m[2], m[2])}", text)


_HAND = re.compile(r"\b(left|right)[\s-]hand(?:ed)?\b")


# "the two-high stack", "the 5-block row": the count before the noun -> "the stack of two"
_SIZED_BEFORE = re.compile(
    rf"\b(the|that|this|a)\s+((?:[\w]+\s+){{0,2}}?)(two|three|four|five|six|seven|2|3|4|5|6|7)[\s-]+(?:blocks?[\s-]+)?"
    rf"(?:high|tall|long|blocks?|cubes?|storey|story|level)\s+({_CONTAINER})\b")


def _apposition(text: str) -> str:
    """'the shorter stack, the one with only two blocks in it' -> 'the shorter stack of two';
    'the right-hand end' -> 'the right end'."""
    text = _SIZED_ONE.sub(lambda m: f"{m[1]} of {m[2]}", _HAND.sub(r"\1", text))
    text = _SIZED_BEFORE.sub(lambda m: f"{m[1]} {m[2]}{m[4]} of {m[3]}", text)
    return _APPOSITION.sub(lambda m: f"{m[1]} of {m[2]}", text)


_VERB_FIRST = re.compile(rf"^((?:please\s+)?(?:{_WORDS({w for w in lx.ACTION_WORDS if '_' not in w})}))\s+(?=the\s+)")


def _member_first(text: str) -> str:
    """'short row left end' -> 'the left end in the short row' (only when the rest names no structure
    and no action: 'tower of three' or 'row then ...' stay as they are)."""
    verb = _VERB_FIRST.match(text)  # "take the row's far end": the verb, then the same reading
    if verb is not None and _LEADING.match(text[verb.end():]) and "'s" in text[verb.end():].split()[1]:
        rest = _member_first(text[verb.end():])
        return text if rest == text[verb.end():] else f"{verb[1]} {rest}"
    m = _LEADING.match(text)
    if m is None:
        return text
    structure, member = m[1], m[2].strip()
    words = member.split()
    if (any(w in lx.CONTAINER_WORDS or w in lx.ACTION_WORDS for w in words)
            or any(w in lx.ACTION_WORDS for w in structure.split()) or words[0] in _PREPOSITIONS):
        return text
    if words[0] in _COMPARED and len(words) > 1 and words[1] in _COMPLEMENT:
        return text  # "the tower closest to you", "the row nearest me": which structure, not a member of it
    if len(words) > 2 and words[0] in ("left", "right") and words[1] == "of":
        return text  # "the tower left of the mug": which structure, by its side of a landmark
    head = structure.split()[-1]
    if head in _SINGULAR:  # "towers top block": "tower's"
        structure = structure[: -len(head)] + _SINGULAR[head]
    return f"the {member} in the {structure}"


# "the red stack is all wonky, 2nd block from bottom", "the blue line's crooked; get the one in the
# middle of it", "there are two towers on the right. from the taller of the two, ...": a sentence about
# a structure, then what to take from it. The statement's verb and what follows it describe the
# structure's look (every hand-laid one is a little off), so only the structure's words are kept.
_SEPARATOR = re.compile(r"\s*(?:[,;:!?]|\.+|\s-+\s|\s*—\s*)\s*")
_STATEMENT = re.compile(
    rf"^(?:(?:there|here)\s+(?:is|are|'s)\s+)?((?:[\w-]+\s+){{0,6}}?(?:{_CONTAINER})\b(?:\s+(?:of|on|in|at|near|with)\s+.*?)?)"
    r"(?:'s\b|(?:\s+(?:only|just|really|all|kinda|slightly|also))?"
    r"\s+(?:is|are|looks|look|leans|lean|goes|go|has|have|sits|runs|seems|was|were)\b)(.*)$")
_OF_IT = re.compile(r"\b(of|in|on|from|off)\s+(?:it|that|them|those|this)\b")
_ITS = re.compile(r"\bits\s+((?:[\w-]+\s+){0,2}(?:end|top|bottom|middle|centre|center|block|cube|one|side))\b")
_GO_TO = re.compile(r"^(?:(?:then|now|so|and)\s+)?(?:go|look|move|turn)\s+(?:over\s+)?(?:to|at)\s+(.+?)\s+(?:and\s+)?(?:then\s+)?"
                    r"(?=(?:take|grab|pick|get|lift|remove|point|touch)\b)(.*)$")
_INTRODUCED = re.compile(rf"(?:^|\b(?:there\s+(?:are|is|'re)|of|from|among)\s+)(?:the\s+)?(?:two|three|four|2|3|4|some)\s+({_PLURAL_CONTAINER})\b")
_BARE_EXTENT = re.compile(rf"\bthe\s+({_EXTENT})(?:\s+one|\s+of\s+(?:the\s+)?(?:two|three|four|2|3|4|them|those))\b")


_INTRO_PART = re.compile(rf"^(?:there\s+(?:are|is|'re)\s+|of\s+|from\s+|among\s+)?(?:the\s+)?"
                         rf"(?:two|three|four|2|3|4|some)\s+(?:{_PLURAL_CONTAINER})\b")


def _acts(part: str) -> bool:
    """Whether a part of the sentence has a verb (a container noun like 'stack' is no verb here)."""
    return any(w in lx.ACTION_WORDS and w not in lx.CONTAINER_WORDS for w in part.split())


# "the reds", "two blues": a colour said as a noun names things of that colour
_COLOR_PLURAL = re.compile(rf"\b({_WORDS(lx.COLOR_WORDS)})s\b")
_NUMBER = r"(?:two|three|four|five|both|pair|couple|2|3|4|5)"
# "the 2 touching ones", "those three red blocks", "the pair of blues that touch": a few things said first
_FEW = re.compile(rf"^(?:(?:so|and|now|ok|okay)\s+)?(?:the|those|these)\s+(?:{_NUMBER}\s+)(?:of\s+)?(?:[\w-]+\s+){{0,3}}?"
                  rf"(?:{_WORDS(lx.PLURAL_NOUNS)}|touching)\b(?:\s+(?:touching|that\s+touch|that\s+are\s+touching)\b)?"
                  r"(?:\s+(?:at|on|in|near|by)\s+.*)?$")
# then the one of them to take: "get the right one (of those)", "grab the left block"
_ONE_OF = re.compile(r"\bthe\s+((?:[\w-]+\s+){0,2}?)(one|block|cube|box)\b(\s+(?:of|from|among)\s+(?:those|them|these|the\s+two|the\s+pair)\b)?")


def _one_of_few(parts: list[str]) -> str | None:
    """'the 2 reds that touch .. get the right one of those' -> 'get the right one of the 2 red ones that touch':
    a few things named in one part, then which of them to take in the last; None when the parts are no such pair.
    Earlier parts that name no action (the row they sit in) are left out: the few already say which."""
    parts = [touching(_COLOR_PLURAL.sub(r"\1 ones", p)) for p in parts]  # "that touch" says how they sit: no action
    if len(parts) < 2 or any(_acts(p) for p in parts[:-1]):
        return None
    few, rest = parts[-2], parts[-1]
    if not _FEW.match(few) or _CONTAINER_RE.search(few):
        return None
    one = _ONE_OF.search(rest)
    if one is None or not one[1].strip() or rest[one.end():].strip():
        return None  # "the right one": a member word is needed, and nothing may follow it
    return rest[:one.start()] + f"the {one[1]}{one[2]} of {few}"


# "the tower more high", "the most close block": a comparison said with more / most, as one word
_GRADED = {"high": ("higher", "highest"), "tall": ("taller", "tallest"), "long": ("longer", "longest"),
           "short": ("shorter", "shortest"), "big": ("bigger", "biggest"), "small": ("smaller", "smallest"),
           "far": ("farther", "farthest"), "close": ("closer", "closest"), "near": ("nearer", "nearest"),
           "low": ("lower", "lowest")}
_MORE = re.compile(rf"\b(more|most)\s+({_WORDS(_GRADED)})\b")
# "the tower higher" (what _MORE makes of "the tower more high"): the comparison before its noun
_AFTER_NOUN = re.compile(rf"\b(the|a)\s+((?:[\w-]+\s+){{0,2}}?)({_CONTAINER}|{_KIND})\s+"
                         rf"({_WORDS({f for pair in _GRADED.values() for f in pair})})\b(?!\s+(?:than|from|to|away|my|your|me|you|the|this|that|it)\b)")


# "get the middle 1", "the far left 1": the digit stands for "one" after a place word (after a noun,
# "block 1", it is a label)
_ONE_DIGIT = re.compile(r"\b(the\s+(?:very\s+|far\s+)?(?:middle|left|right|leftmost|rightmost|top|bottom|last|first|near|far|"
                        r"nearest|farthest|furthest|closest|front|back|other|centre|center|end|upper|lower)\s+)1\b(?![.\d])")


def graded(text: str) -> str:
    """'the top block of the tower more high' -> 'the top block of the higher tower'; 'the one most close
    to me' -> 'the one closest to me'."""
    text = _MORE.sub(lambda m: _GRADED[m[2]][m[1] == "most"], text)
    return _AFTER_NOUN.sub(lambda m: f"{m[1]} {m[4]} {m[2]}{m[3]}", text)


# "from the shortest stack take the top block": the structure, then the command, with no comma between
_FROM_THEN_VERB = re.compile(rf"^((?:from|in|out\s+of|of)\s+(?:the|that|this)\s+(?:[\w-]+\s+){{0,3}}?(?:{_CONTAINER})"
                             rf"(?:\s+of\s+(?:\w+\s+)?(?:{_KIND}|\d+|two|three|four|five|six))?)\s+"
                             r"((?:please\s+)?(?:take|grab|get|pick|lift|remove|give|hand|point|show)\b.*|the\s+\S.*)$")


# "the triangle", "the little triangle-ish clump", "the square of four", "the l shape": a clump named for
# its outline is the group of those blocks; "the point of the triangle" is one of its blocks
_SHAPE_NOUN = re.compile(r"\b(?:triangle|triangular|square|l[\s-]shape|l[\s-]shaped)(?:[\s-]ish)?"
                         rf"(?:\s+(?:thing|shape|formation|(?:{_CONTAINER})))?(?=\s+of\s+(?:three|four|five|3|4|5)\b|\b)")
_SHAPED = re.compile(r"\b(?:triangle|triangular|l[\s-]shape|l[\s-]shaped)\b|\bsquare\s+of\s+(?:four|4)\b|\bsquare[\s-]ish\b")
_AT_POINT = re.compile(r"\b(?:at|on)\s+the\s+(?:point|tip|apex|corner)\s+(?=of\s)")
_POINT = re.compile(r"\bthe\s+(?:point|tip|apex|corner)\b(?!\s+(?:at|to)\b)")


_MAKE_GROUP = re.compile(rf"\b(?:the\s+)?((?:[\w-]+\s+){{0,4}}?(?:{_KIND}))\s+(?:make|makes|form|forms|are\s+in)\s+(?:a|an|one)\s+group\b")
_OF_GROUP = re.compile(r"\s+(?:of|in)\s+(?:the|that|this)\s+group\b")


# "the one on the right-hand side of that clump": the member at that side of a structure said before
_SIDE_OF_IT = re.compile(r"\bthe\s+(one|block|cube)\s+(?:on|at)\s+the\s+(left|right|far|near|back|front)(?:[\s-]hand)?\s+side\s+"
                         rf"of\s+(that|this|the\s+same)\s+({_CONTAINER})\b")


def _side_of_it(text: str) -> str:
    return _SIDE_OF_IT.sub(lambda m: f"the {_END_SIDE[m[2]]} {m[1]} of {m[3]} {m[4]}", text)


def shapes(text: str) -> str:
    """A clump named for its outline ('the black triangle thing, the point that's furthest') read as
    the group it is ('the black group, the one that's furthest'); unchanged when no outline is named."""
    if not _SHAPED.search(text):
        return text
    text = " ".join(_SHAPE_NOUN.sub("group", _POINT.sub("the one", _AT_POINT.sub("", text))).split())
    made = _MAKE_GROUP.search(text)
    if made:  # "the three green blocks make a group ..., the one of the group ...": said once is enough
        attrs = [w for w in made[1].split() if w in lx.COLOR_WORDS or w in lx.SIZE_WORDS]
        rest = _OF_GROUP.sub("", text[made.end():])
        text = text[:made.start()] + " ".join(["the", *attrs, "group"]) + rest
    return text


# "the blue ones are all squished together, get the middle one", "legos are pushed up in a line - the left
# one": how some things stand, said of them, then which of them to take (the look of a hand-laid clump).
_LOOK = (r"(?:touching|touch|squished|squashed|squeezed|pushed|packed|jammed|crammed|bunched|shoved|butted|"
         r"lined|lying|sitting|standing|set|placed|laid|put|huddled|clustered|close|next)")
_PLURAL_STATEMENT = re.compile(
    rf"^(?:(?:so|ok|okay|well|now)\s+)?(?:(?:the|those|these|all\s+the)\s+)?((?:(?:{_WORDS(lx.COLOR_WORDS)}|{_WORDS(lx.SIZE_WORDS)}|"
    rf"two|three|four|five|2|3|4|5)\s+){{0,3}})({_WORDS({w for w in lx.PLURAL_NOUNS if w not in lx.CONTAINER_WORDS})})"
    rf"((?:\s+(?:in|of|on|at)\s+(?:the|that|this)\s+(?:[\w-]+\s+){{0,2}}?(?:{_CONTAINER}))?)"
    rf"\s+(?:are|'re|r|were|sit|stand|lie)\b(?:\s+(?:all|kind\s+of|kinda|sort\s+of|really|just|pretty\s+much))*"
    rf"\s+{_LOOK}\b(.*)$")
_IN_A_LINE = re.compile(r"\bin\s+(?:a|one)\s+(line|row|column)\b")
_ONE_IN_MIDDLE = re.compile(r"\bthe\s+(one|block|cube)\s+(?:(?:that\s+is\s+|that's\s+)?(?:squeezed|squished|stuck|sitting|sat|"
                            r"caught|jammed|wedged)\s+)?in\s+the\s+(?:very\s+)?middle\b(?!\s+of\b)")
_ONE_ON_SIDE = re.compile(r"\bthe\s+(one|block|cube)\s+(?:on|at|to)\s+(?:the\s+|my\s+)?(left|right)(?:\s+end|\s+side)?\b(?!\s+of\b)")
_PICK_WORD = re.compile(r"\b(?:one|1|block|cube|box)\b")


def _plural_statement(parts: list[str]) -> str | None:
    """'the blue ones are all squished together , get the middle one' -> 'get the middle one of the blue
    ones'; 'legos are squished in a line , middle one' -> 'the middle one in the row of legos'. None when
    the first part says nothing of that shape or the last names no member."""
    m = _PLURAL_STATEMENT.match(parts[0])
    if m is None or _CONTAINER_RE.search(m[2]) or not _PICK_WORD.search(parts[-1]):
        return None
    pick = _ONE_ON_SIDE.sub(r"the \2 \1", _ONE_IN_MIDDLE.sub(lambda b: f"the middle {b[1]}", " , ".join(parts[1:])))
    pick = pick if re.match(r"^(?:\w+\s+)?(?:the|that|this)\b", pick) or pick.split()[0] in lx.ACTION_WORDS \
        else f"the {pick}"
    things = f"{m[1]}{m[2]}{m[3]}".strip()
    line = _IN_A_LINE.search(m[4])
    if line and not m[3]:
        return f"{pick} in the {line[1]} of {things}"
    return f"{pick} of the {things}"


def said_of(text: str) -> str:
    """How some things stand, then which of them to take, as one description (`_plural_statement`);
    read before framing.py, which would join the two clauses; otherwise unchanged."""
    parts = [p for p in _SEPARATOR.split(text.strip()) if p]
    return (_plural_statement(parts) or text) if len(parts) >= 2 else text


def statement(text: str) -> str:
    """A sentence about a structure followed by what to take from it, as one description
    ('the red stack, 2nd block from bottom'; 'get the one in the middle of the blue line')."""
    text = _partitive(_apposition(graded(_ONE_DIGIT.sub(r"\1one", _side_of_it(shapes(restated_end(text)))))))
    text = _FROM_THEN_VERB.sub(r"\1 , \2", text)
    parts = [p for p in _SEPARATOR.split(text.strip()) if p]
    if len(parts) == 1 and _GO_TO.match(parts[0]):  # "go to the longer line and take its middle block"
        go = _GO_TO.match(parts[0])
        parts = [go[1], go[2]]
    if len(parts) < 2:
        return _member_at(text, ends=False)
    said_of = _plural_statement(parts)
    if said_of is not None:
        return said_of
    picked = _one_of_few(parts)
    if picked is not None:
        return picked
    introduced = _INTRODUCED.search(text)
    if introduced:  # "of the two towers, ... the taller one": the taller tower
        noun = _SINGULAR.get(introduced[1], introduced[1])
        parts = [_BARE_EXTENT.sub(lambda m, n=noun: f"the {m[1]} {n}", p) for p in parts]
        if _INTRO_PART.match(parts[0]) and not _acts(parts[0]):
            parts = parts[1:]  # the introduction itself names nothing to take
    if len(parts) == 1 and _GO_TO.match(parts[0]):  # "go to the longer line and take its middle block"
        go = _GO_TO.match(parts[0])
        parts = [go[1], go[2]]
    m = _STATEMENT.match(parts[0]) if parts else None
    if m is None and len(parts) == 2 and _GO_TO.match(" ".join(parts[0:1]) + " and take") is None \
            and _CONTAINER_RE.search(parts[0]) and not _acts(parts[0]) \
            and (_OF_IT.search(parts[1]) or _ITS.search(parts[1])):
        m = re.match(r"(.*)()", parts[0])  # the structure named alone, then "its" / "of it"
    if m is None or any(w in lx.ACTION_WORDS for w in m[1].split() if w not in lx.CONTAINER_WORDS) or len(parts) < 2:
        return " , ".join(parts) if introduced and parts else text
    named = re.sub(r"^(?:from|in|out\s+of|of)\s+", "", m[1])  # "from the red line, the block at its end"
    structure = named if named.startswith(("the ", "that ", "this ")) else f"the {named}"
    rest = " , ".join(parts[1:])
    go = _GO_TO.match(rest)
    if go:
        rest = go[2]
    if _OF_IT.search(rest) or _ITS.search(rest):
        rest = _ITS.sub(lambda b: f"the {b[1]} of {structure}", _OF_IT.sub(lambda b: f"{b[1]} {structure}", rest))
        return _member_at(rest, ends=False)
    return f"{structure} , {rest}"


# "the middle one of the three blue ones", "the right one of the 2 red blocks" -> "the middle blue one"
_PLURAL_KIND = _WORDS({w for w in lx.PLURAL_NOUNS if w not in lx.CONTAINER_WORDS})
_MEMBER_OF_PLURAL = re.compile(
    rf"\bthe\s+((?:[\w-]+\s+){{0,2}}?)(one|block|cube|box)\s+(?:of|among)\s+(?:the|these|those)\s+"
    rf"(?:(?:two|three|four|five|2|3|4|5)\s+)?((?:[\w-]+\s+){{0,2}}?)({_PLURAL_KIND})\b(?!\s+(?:in|of|on)\b)")
_SINGULAR_KIND = {"ones": "one", "boxes": "box", "blocks": "block", "cubes": "cube"}


def _member_of_plural(m: re.Match) -> str:
    attrs = m[3].split()
    if not m[1].strip() or any(w not in lx.COLOR_WORDS and w not in lx.SIZE_WORDS and w not in lx.TOUCH_WORDS
                               for w in attrs):
        return m[0]
    noun = _SINGULAR_KIND.get(m[4], m[4][:-1] if m[4].endswith("s") else m[4])
    noun = m[2] if noun == "one" and m[2] != "one" else noun
    return f"the {m[1]}{' '.join(attrs)} {noun}".replace("  ", " ")


# "pushed together", "squished up against each other", "butted flush together", "in contact", "that touch" -> "touching"
_TOUCH = re.compile(r"\b(?:(?:that|which|who)\s+(?:are\s+|is\s+)?(?:all\s+)?)?(?:(?:pushed|squished|squashed|packed|jammed|crammed|"
                    r"bunched|shoved|butted|snuggled|nestled|squeezed|huddled)\s+(?:right\s+)?(?:up\s+)?"
                    r"(?:flush\s+|snug\s+|tight\s+|tightly\s+)?"
                    r"(?:together|against\s+each\s+other|against\s+one\s+another|up\s+against\s+each\s+other)"
                    r"|(?:(?:sat|set|placed|sit|sits|sitting|stand|stands|standing|lying|laid|stuck)\s+)?(?:flush|snug|tight)\s+(?:up\s+)?"
                    r"(?:together|against\s+each\s+other|against\s+one\s+another)"
                    r"|(?:butting|abutting|kissing)\s+(?:up\s+)?(?:against\s+)?(?:each\s+other|one\s+another)"
                    r"|in\s+contact(?:\s+with\s+(?:each\s+other|one\s+another))?"
                    r"|touching\s+(?:each\s+others?|one\s+another)"
                    r"|(?<=that\s)(?:are|is)\s+(?:all\s+)?touching|(?<=which\s)(?:are|is)\s+(?:all\s+)?touching"
                    r"|(?<=who\s)(?:are|is)\s+(?:all\s+)?touching"
                    r"|(?<=that\s)touch(?:es)?(?:\s+each\s+other|\s+one\s+another)?"
                    r"|(?<=which\s)touch(?:es)?(?:\s+each\s+other|\s+one\s+another)?)\b"
                    r"(?:\s+so\s+(?:that\s+)?they\s+touch)?")
_TOUCHING_AFTER = re.compile(rf"\b(the|those|these)\s+((?:(?:two|three|four|2|3|4)\s+)?(?:[\w-]+\s+){{0,2}}?(?:{_KIND}))\s+touching\b")


# "the two blocks in the long row touching" (what _TOUCH makes of "... that touch each other"): the
# clause said after the structure still says which blocks
_TOUCHING_TRAIL = re.compile(rf"\b(the|those|these)\s+((?:two|three|four|2|3|4)\s+)?((?:[\w-]+\s+){{0,2}}?(?:{_KIND}))\s+"
                             rf"((?:in|of|from|on)\s+(?:the\s+)?(?:[\w-]+\s+){{0,3}}?(?:{_CONTAINER}))\s+touching\b")


def touching(text: str) -> str:
    """Ways of saying blocks touch, as one word before the noun: 'the two blue ones pushed together'
    -> 'the two touching blue ones'; 'the blocks that touch' -> 'the touching blocks'."""
    text = _TOUCH.sub("touching", text)
    text = _TOUCHING_TRAIL.sub(lambda m: f"{m[1]} {m[2] or ''}touching {m[3]} {m[4]}", text)
    text = re.sub(r"\b(the\s+(?:two|three|four|2|3|4))\s+touching\b(?!\s+(?:[\w-]+\s+){0,2}?[\w-]*(?:s|ones)\b)", r"\1 touching ones", text)
    return _TOUCHING_AFTER.sub(lambda m: f"{m[1]} touching {m[2]}" if not re.match(r"(?:two|three|four|2|3|4)\s", m[2])
                               else f"{m[1]} " + m[2].split(maxsplit=1)[0] + " touching " + m[2].split(maxsplit=1)[1], text)


# "the one squeezed in the middle", "the block sitting at the end": how it sits, then where
_POSTURE = re.compile(r"\b(one|block|cube|box)\s+(?:that\s+is\s+|that's\s+|which\s+is\s+)?(?:squeezed|sitting|sat|stuck|"
                      r"standing|lying|placed|wedged|jammed|perched|resting)\s+(?=in|at|on|between|by|near|to)\b")


# "the one sitting apart", "the block off by itself", "the one which is alone after the gap" -> "the apart one"
_APART = re.compile(
    r"\b(the|that|this)\s+((?:[\w-]+\s+){0,2}?)(one|block|cube|box|piece)\s+(?:that\s+is\s+|that's\s+|which\s+is\s+|"
    r"who\s+is\s+|that\s+|which\s+)?(?:(?:sitting|standing|stands|sits|set|placed|lying|is|left)\s+)?"
    r"(?:(?:a\s+)?(?:little|bit|a\s+bit|slightly|way)\s+)?(?:off\s+)?(?:apart|by\s+itself|alone|all\s+alone|on\s+its\s+own)\b"
    r"(?:\s+(?:from|after|past|beyond)\s+(?:the\s+)?(?:others?|rest|them|(?:big\s+|wide\s+)?gap|other\s+(?:two|three|ones)))?")


# "in my row there is a big gap": a remark on the line's look; "the one with the bigger gap before it"
# is the one standing apart
_GAP_REMARK = re.compile(r"(?:(?:^|(?<=\s))(?:there\s+(?:is|are|'s)\s+)(?:a|one)\s+(?:big|bigger|wide|wider|large|larger)\s+gap"
                         r"(?:\s+in\s+it)?|\s*,?\s*\b(?:after|past|beyond|behind)\s+the\s+(?:big|bigger|wide|wider|large|larger)\s+gap)"
                         r"(?=\s*(?:[,;.]|\s-\s|$))")
_GAP_IN = re.compile(r"\b(?:there\s+(?:is|are|'s)\s+)?(?:a|one)\s+(?:big|bigger|wide|wider|large|larger)\s+gap\s+"
                     rf"((?:in|of)\s+(?:the|my|that|this)\s+(?:[\w-]+\s+){{0,3}}?(?:{_CONTAINER})\b)")
_GAP_ONE = re.compile(r"(?:\b(the|that)\s+((?:[\w-]+\s+){0,2}?)(one|block|cube)\s+|\s+)(?:with|that\s+has|which\s+has)\s+(?:the|a)\s+"
                      r"(?:big|bigger|biggest|wide|wider|widest|large|larger)\s+gap\s+(?:before|after|beside|next\s+to)\s+it\b")


# how a block stands where it is ("the block which stays on the top of the tower"): nothing more
_STANDS = r"(?:sits|sitting|sat|stays|staying|stands|standing|rests|resting|lies|lying|is\s+sitting|is\s+standing)"
# "the bottom block, underneath all the others", "the very bottom of it, sort of the base": the end said again
_RESTATED = re.compile(
    r"\s*(?:,|\s-+|\u2014)\s*(?:(?:kind|sort)\s+of\s+|kinda\s+|sorta\s+|like\s+)?(?:right\s+|just\s+|the\s+one\s+)?"
    r"(?:(?:underneath|under|below|beneath|on\s+top\s+of|above|over)\s+(?:all\s+)?(?:of\s+)?(?:the\s+)?"
    r"(?:others|rest|other\s+(?:ones|blocks|two|three|four))|the\s+(?:base|foundation|cap|bottom\s+one|top\s+one))"
    r"(?:\s+of\s+(?:it|them|the\s+(?:tower|stack|pile)))?(?=\s*(?:[,;.!?]|\s-+\s|$))")
_END_SAID = re.compile(r"\b(?:top|bottom|topmost|bottommost|highest|lowest|uppermost|lowermost)\b")


def restated_end(text: str) -> str:
    """A tower's end said again after its top or bottom member is named ("the bottom block, underneath
    all the others"; "the top one, the cap") left out: it names the same member; otherwise unchanged."""
    m = _RESTATED.search(text)
    if m is None or not _END_SAID.search(text[:m.start()]):
        return text
    return text[:m.start()] + text[m.end():]


# "the block at the very top of the tall tower", "the one right at the bottom of it": a thing said, then
# where in the structure it sits, is that member (a place after a verb of placing is a destination)
_MEMBER_AT = re.compile(
    rf"\bthe\s+((?:[\w-]+\s+){{0,2}}?)({_KIND}|one)\s+(?:(?:that|which|who)\s+(?:is\s+|'s\s+)?(?:{_STANDS}\s+)?|that's\s+(?:{_STANDS}\s+)?|(?:{_STANDS})\s+)?"
    rf"(?:right\s+|up\s+|down\s+)?(?:at|on)\s+(?:the\s+)?(?:(?:very|tippy|tip|way)[\s-]+)*(?:({_WORDS(_END_SIDE)})\s+)?"
    rf"(end|top|bottom|middle|centre|center)(?:\s+one)?\s+(of|in|on)\s+(?=(?:{_DET}\s+)?(?:[\w-]+\s+){{0,4}}?(?:{_CONTAINER})\b)")


def _member_at(text: str, ends: bool = True) -> str:
    """'the block at the very top of the tall tower' -> 'the top block of the tall tower' (the head noun only;
    an end too where `ends`: a sentence about a structure keeps "at its near end" for the counting words)."""
    def one(m: re.Match) -> str:
        before = text[:m.start()].split()
        # a destination after a verb of placing; a landmark after the head noun; a bare "end" (which end?) stays
        if (any(lx.ACTION_WORDS.get(w) == "place" for w in before) or (m[4] == "end" and (not m[3] or not ends))
                or any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS or w == "one" for w in before)):
            return m[0]
        word = (_END_SIDE[m[3]] if m[3] else "end") if m[4] == "end" else (
            "middle" if m[4] in ("centre", "center") else m[4])
        return f"the {word} {m[1]}{m[2]} {m[5]} "
    return _MEMBER_AT.sub(one, text)


# "the back row block", "a far row cube", "the red back row block", "the left column one": a structure said as its
# member's modifier (a colour before the structure's own words is the member's)
_STRUCTURE_MODIFIER = re.compile(
    rf"\b(the|a|an|any|that|this)\s+((?:(?:{_WORDS(lx.COLOR_WORDS)})\s+){{0,2}})"
    rf"((?:(?:{_WORDS(set(lx.DIRECTION_WORDS) | set(lx.SIZE_WORDS))})\s+){{0,2}})"
    rf"({_WORDS(w for w, t in lx.CONTAINER_WORDS.items() if t in ('row', 'column') and w not in lx.PLURAL_NOUNS)})\s+"
    rf"((?:(?:{_WORDS(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS))})\s+){{0,2}})(block|cube|one|box)\b(?!\s+(?:of|in)\b)")


# A member that stands out of its line or group toward a side: "the one sticking out toward me", "the block
# that's set back further than the rest", "the one that sits out in front of the other two", "the cube poking
# out to my left" -> the member furthest that way ("the nearest one"), which the structure's words then scope.
_HEDGE = r"(?:(?:a\s+)?(?:bit|little|tad|touch|slightly|somewhat|just|way|more|kind\s+of|sort\s+of)\s+)*"
_OTHERS = r"(?:(?:the\s+)?other\s+(?:two|three|four|ones|blocks)|the\s+others?|the\s+rest(?:\s+of\s+(?:them|the\s+\w+))?)"
_TOWARD = {
    "nearest": r"toward(?:s)?\s+(?:me|us|my\s+side|the\s+front|my\s+end)|forward(?:s)?|(?:to|at)\s+the\s+front|in\s+front"
               r"|(?:nearer|closer)(?:\s+to\s+me)?",
    "farthest": r"(?:toward(?:s)?\s+|to\s+)the\s+back|away\s+from\s+me|backward(?:s)?|(?:further|farther|far)\s+back"
                r"|back(?:\s+(?:further|farther|far))?|behind|(?:further|farther|far)(?:\s+from\s+me|\s+away)?",
    "leftmost": r"(?:toward(?:s)?|to|on)\s+(?:the|my)\s+left|leftward(?:s)?",
    "rightmost": r"(?:toward(?:s)?|to|on)\s+(?:the|my)\s+right|rightward(?:s)?",
}
_SIDE_GROUPS = "|".join(f"(?P<{side}>{words})" for side, words in _TOWARD.items())
_STANDS_OUT = re.compile(
    r"\b(?P<noun>one|block|cube|box|piece)\s+"
    rf"(?P<within>(?:in|of|from)\s+(?:the|that|this)\s+(?:[\w-]+\s+){{0,2}}?(?:{_CONTAINER})\s+)?"  # "one block in the blue line sticks out"
    r"(?:(?:that|which)(?:\s+is|'s|\s+s)?\s+|is\s+)?" + _HEDGE
    + r"(?P<verb>(?:sticking|sticks|stick|jutting|juts|poking|pokes|standing|stands|sitting|sits|set|pushed|pulled|placed"
      r"|moved|shifted|nudged|is)\s+)?" + _HEDGE
    + r"(?P<out>(?:out|proud|off)\s+(?:(?:of|from)\s+(?:the\s+)?(?:line|row|column|group|others|rest)\s+)?)?" + _HEDGE
    + r"(?:(?:(?:a\s+)?(?:bit|little|tad|touch)\s*)?,\s*)?"
    + rf"(?:{_SIDE_GROUPS})\b(?:\s+(?:than\s+|of\s+|from\s+)?{_OTHERS}\b)?(?:\s+(?:a\s+)?(?:bit|little|tad|touch)\b)?")
# standing out said with no side ("the one sitting proud of the row"), where the line says the side too
_OUT_BARE = re.compile(r"\s+(?:that\s+is\s+|that's\s+|which\s+is\s+)?(?:(?:(?:sitting|standing|sticking|poking|jutting|set|is)\s+)?proud"
                       r"|(?:sitting|standing|sticking|poking|jutting|set|is)\s+out)"
                       r"(?:\s+(?:of|from)\s+(?:the\s+)?(?:line|row|column|group|others|rest))?\b")


def _stands_out(m: re.Match) -> str:
    side = next(k for k in _TOWARD if m[k])
    compared = re.search(rf"\b{_OTHERS}\b", m[0]) is not None
    set_back = side == "farthest" and m["verb"] in ("set ", "pushed ", "moved ", "shifted ", "nudged ", "placed ")
    jut = m["verb"] is not None and m["verb"].startswith(("stick", "jut", "pok"))
    if not (m["out"] or compared or set_back or jut):
        return m[0]  # "the one toward me" is the grammar's; only standing out of the others is read here
    return f"{side} {m['noun']} {m['within'] or ''}"


def standing_out(text: str) -> tuple[str, tuple[int, int]] | None:
    """(side, span) of the first member said to stand out of its line or group toward a side ("the one
    sticking out toward me": "nearest"), else None (standing_out.py measures it off the line)."""
    for m in _STANDS_OUT.finditer(text):
        if _stands_out(m) != m[0]:
            return next(k for k in _TOWARD if m[k]), m.span()
    return None


def _standing_out(text: str) -> str:
    """`_STANDS_OUT` read; a bare "sitting proud of the row" left out where a side is said too."""
    said = _STANDS_OUT.sub(_stands_out, text)
    if said != text:
        said = _OUT_BARE.sub("", said)
    return re.sub(r"\s{2,}", " ", said).strip() if said != text else text


# "the group of three purple ones", "the pile of 4 purple": the colour said of the members is the structure's
# -> "the purple group of three"
_OF_COUNT_COLOUR = re.compile(
    rf"\b(the|that|this)\s+({_CONTAINER})\s+of\s+({_WORDS(w for w, n in lx.NUMBER_WORDS.items() if n > 1)}|[2-9])\s+"
    rf"((?:{_WORDS(lx.COLOR_WORDS)})(?:\s+and\s+(?:{_WORDS(lx.COLOR_WORDS)}))?)"
    rf"(?:\s+(?:{_WORDS(lx.PLURAL_NOUNS)}))?(?=\s|$|[,;.!?])")


def plain(text: str) -> str:
    """The text with structure phrases rewritten to their plain forms (unchanged when none applies)."""
    text = _OF_COUNT_COLOUR.sub(lambda m: f"{m[1]} {m[4]} {m[2]} of {m[3]}", _standing_out(text))
    text = _STRUCTURE_MODIFIER.sub(lambda m: f"{m[1]} {m[2]}{m[5]}{m[6]} in the {m[3]}{m[4]}", text)
    text = _member_at(text)
    text = _GAP_ONE.sub(lambda m: f"{m[1]} {m[2]}{m[3]} apart" if m[1] else "", _GAP_REMARK.sub("", _GAP_IN.sub(r"\1", text)))
    text = _APART.sub(lambda m: f"{m[1]} apart {m[2]}{m[3]}", text)
    text = touching(_POSTURE.sub(r"\1 ", text))
    text = _MEMBER_OF_PLURAL.sub(_member_of_plural, text)
    text = _member_first(_apposition(text))
    text = _partitive(text)
    text = _SPACING_AFTER.sub(lambda m: f"{_spacing(m[3])} {m[1]} of {m[2]}", text)
    text = _SPACING_BEFORE.sub(lambda m: f"{_spacing(m[2])} {m[1]} of ", text)
    text = _SPACED_OUT.sub("spread", text)
    text = _PART.sub(_part, text)
    text = _NEAREST_ME_IN.sub(r"the \2 \1 ", text)
    text = _BARE_MEMBER.sub(lambda m: f"the {m[1]} one {m[2]} the ", text)
    if not any(lx.ACTION_WORDS.get(w) == "place" for w in text.split()):
        text = _ON_TOP.sub(lambda m: f"the top {m[1]} of ", text)
    return text


# "rightmost in shorter row" (what structure_first makes of "shorter row, rightmost"): the member needs a noun
_BARE_MEMBER = re.compile(rf"^(?:the\s+)?({_WORDS(_END_SIDE.values())}|middle|first|last|second|third|2nd|3rd)\s+"
                          rf"(in|of|on)\s+(?:the\s+)?(?=(?:[\w-]+\s+){{0,4}}?(?:{_CONTAINER})\b)")


# "the one nearest me in the row": the member nearest the person, not the one near "me in the row"
_NEAREST_ME_IN = re.compile(
    rf"(?:\bthe\s+|^)((?:(?:{_WORDS(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS))})\s+){{0,2}}(?:{_KIND}))\s+(nearest|closest|farthest|furthest)\s+(?:to\s+|from\s+)?me\s+"
    rf"(?=(?:in|of|from|on)\s+(?:{_DET}\s+)?(?:[\w-]+\s+){{0,3}}?(?:{_CONTAINER})\b)")


def _spacing(said: str) -> str:
    said = " ".join(said.split())
    if said.startswith(("spread", "spaced")) or said == "loose":
        return "spread"
    return _SPACING_WORD.get(said, said)


def _part(m: re.Match) -> str:
    before = m[1]
    if before.strip() in _PREPOSITIONS:
        return m[0]
    whose, side, part = m[2], m[3], m[4]
    if part == "end":
        word = _END_SIDE[side] if side else "end"
    else:
        word = "middle" if part in ("centre", "center") else part
    # "your left end of the row": the robot's leftmost one
    return f"{before}{whose or 'the'} {word} one {m[5]} " + ("" if m[6] else "the ")


__all__ = ["standing_out", "plain", "statement", "touching", "graded", "restated_end"]
