"""Word orders and phrasings that hurried and non-native speakers use, rewritten into the forms the
plan reader (chatbot/dialog/steps.py) knows.

`reword(text)` works on a whole normalised command, before it is cut into clauses:

- the object named first: "the cup, put it on the tray", "the cup put on the tray", "the ball take
  out of the bowl" -> "put the cup on the tray", "take the ball off the bowl";
- "next of" / "behind of" / "in front the" -> "next to" / "behind" / "in front of"; "on the far side of" /
  "on the near side of" -> "behind" / "in front of";
- (`where_it_goes`, before anything else reads the command) the object first with where it belongs: "the
  mug goes next to the duck", "the ball should be in the bowl" -> "put the mug next to the duck";
- "back on its place", "to their places", "how they were", "where it was before" -> "back (where it was)";
- "in the gap it leaves", "into the space left by the blue block", "in the duck's old spot" -> "where it
  / the blue block / the duck was".

`clause_form(clause)` reads one verbless clause that only names an object and "back"
("..., then the mug back where it was") as a put-back.

`ordered_stack(command)` reads a tower whose levels are said in order ("stack the cups with the white one
at the bottom, then the red one, then the blue one", "build a tower of X, Y and Z, X at the bottom,
Y on X and Z on top", "stack them on the box - red first, then blue"): (the members' phrase, the
levels bottom first, the block it goes on or None), or None.

`shared_noun(parts)` gives a noun said once to every part of a list ("the red and the blue mug").
"""

from __future__ import annotations

import re

_MOVE_VERBS = r"(?:put|place|set|give|hand|pass|move|take|bring|stack|stand|lay|return|drop)"
_LEAD = r"(?P<lead>^|,\s*(?:and\s+)?(?:also\s+)?|;\s*|\band\s+(?:also\s+)?|\b(?:then|also|now|next)\s+)"
_OBJECT_FIRST = re.compile(
    _LEAD + r"(?P<np>(?:the|a|an|this|that)\s+(?:(?!" + _MOVE_VERBS + r"\b|and\b|then\b)[^\s,;]+\s+){0,7}?"
    r"(?:(?!" + _MOVE_VERBS + r"\b|and\b|then\b)[^\s,;]+))\s*,?\s+(?:(?:you\s+)?(?:can|could|please)\s+)?"
    r"(?<!\bthe )(?<!\ba )(?<!\bthat )(?<!\bthis )(?P<verb>" + _MOVE_VERBS + r"(?:\s+up)?)\b(?:\s+(?P<pro>it|them))?(?=\s|$)", re.I)
_WORD_FIXES = (
    # words said to the robot, not about the table: "be a dear and ...", "..., dear, ...", "... for me, love"
    (re.compile(r"\b(?:(?:could|would|can|will)\s+you\s+)?(?:be\s+a\s+(?:dear|love|star|darling|sweetheart|pal)|do\s+me\s+a\s+"
                r"(?:favou?r|kindness))\s+and\s+"), ""),
    (re.compile(r"(?:\s+for\s+me)?,?\s+\b(?:dear|love|darling|sweetie|sweetheart|honey|hun|mate|buddy|pal|my\s+friend)\b"
                r"(?=\s*(?:[,.;!?]|$))"), ""),
    (re.compile(r"\s+for\s+me(?=\s*(?:,|;|$|\band\b|\bthen\b))"), ""),
    # "on the far side of the mug": behind it as the person sees it; "the near side": in front of it
    (re.compile(r"\b(?:on|to|at|over)\s+the\s+(?:far|back|farther|further)\s+side\s+of\b"), "behind"),
    (re.compile(r"\b(?:on|to|at)\s+the\s+(?:near|nearer|front|close|closer)\s+side\s+of\b"), "in front of"),
    (re.compile(r"\bnext\s+of\b"), "next to"),
    (re.compile(r"\b(?:near|close|closer)\s+of\b"), "near"),
    # the robot told what it does, as a learner says it: "you take the mug and you put him near the duck"
    (re.compile(r"(?:^|(?<=\band\s)|(?<=\bthen\s)|(?<=[,.;]\s))you\s+(?=(?:take|put|place|move|give|bring|grab|pick|set|stack|lift|"
                r"swap|drop)\b)"), ""),
    (re.compile(r"\bbehind\s+of\b"), "behind"),
    (re.compile(r"\bin\s+front\s+(?!of\b)(?=the\b|a\b)"), "in front of "),
    (re.compile(r"\bon\s+(left|right)\s+side\b"), r"on the \1 side"),
    (re.compile(r"\b(?:stand|sit)\s+(?=(?:it|them|the|a)\b)"), "put "),
)
# "the A block goes at the end of the row", "the mug should go next to the duck", "the ball needs to be in
# the bowl": the object said first, then where it belongs -> "put the A block at ..."
_GOES = re.compile(r"(?P<lead>^|,\s*(?:and\s+)?(?:also\s+)?|;\s*|\band\s+(?:also\s+)?|\b(?:then|also|now|next|first|so)\s+)"
                   r"(?P<np>(?:the|a|an|this|that|my|your)\s+(?:(?!" + _MOVE_VERBS + r"\b|and\b|then\b)[^\s,;]+\s+)"
                   r"{0,5}?[^\s,;]+)\s+(?:goes|go|should\s+go|must\s+go|needs\s+to\s+go|has\s+to\s+go|can\s+go|"
                   r"will\s+go|belongs|should\s+sit|should\s+be|needs\s+to\s+be|has\s+to\s+be|must\s+be)\s+"
                   r"(?=(?:on|onto|in|into|inside|at|to|next|beside|behind|left|right|in\s+front|by|near|between|back)\b)", re.I)
_OWN_PLACE = re.compile(r"(?:\s+back)?\s+(?:on|to|in|at|into)\s+(?:his|her|its|their)\s+(?:own\s+)?(?:old\s+|original\s+|"
                        r"first\s+)?(?:place|spot|position|places|spots|positions)\b")
_HOW_THEY_WERE = re.compile(r"\bback\s+(?:how|as|like)\s+(?:it|they)\s+(?:was|were)\b")
_WHERE_BEFORE = re.compile(r"\b(where\s+(?:it|they)\s+(?:was|were|came\s+from|stood|started))\s+(?:before|at\s+first|"
                           r"originally|earlier)\b")
# "put everything back exactly where it was at the start", "... back the way it was": back, each where it was
_EXACTLY_BACK = re.compile(r"\bback\s+(?:(?:exactly|just|precisely|right)\s+)?(?:(?:to\s+)?(?:where|how|the\s+way)\s+"
                           r"(?P<who>it|they|everything|things)\s+(?:was|were|stood)(?:\s+(?:at\s+the\s+(?:start|beginning)|"
                           r"at\s+first|originally|before|earlier|to\s+begin\s+with))?)$")
# "in the gap it leaves", "into the space the blue block left", "in the hole left by it", "in the blue
# block's old spot": where that object stood before it moved ("it": the object the step before moved)
_GAP_WORDS = r"(?:gap|space|hole|slot|spot|empty\s+(?:spot|space|place)|place|position)"
_GAP_LEFT = re.compile(r"\b(?:in(?:to)?|to|at|on)\s+(?:the\s+)?(?:same\s+)?" + _GAP_WORDS +
                       r"\s+(?:that\s+|which\s+)?(?P<who>it|that(?:\s+one)?|the\s+(?:\w+\s+){0,2}?\w+)\s+"
                       r"(?:leaves|left|will\s+leave|has\s+left|made|makes|vacated|vacates|had|occupied|was\s+in)\b")
_GAP_BY = re.compile(r"\b(?:in(?:to)?|to|at)\s+(?:the\s+)?" + _GAP_WORDS + r"\s+(?:left\s+)?(?:by|of)\s+"
                     r"(?P<who>it|that(?:\s+one)?|the\s+(?:\w+\s+){0,2}?\w+?)(?=\s*(?:$|[,;.]|\s+(?:and|then)\b))")
_GAP_OF = re.compile(r"\b(?:in(?:to)?|to|at|on)\s+(?P<who>the\s+(?:\w+\s+){0,2}?\w+)'s\s+(?:old\s+|former\s+|"
                     r"original\s+|empty\s+)?" + _GAP_WORDS + r"\b")
_STARTED = re.compile(r"\b(?:back\s+)?to\s+where\s+(it|they)\s+(?:started|began|came\s+from|stood)\b")
_NP_BACK = re.compile(r"^(?!(?:put|place|set|move|take|bring|give|hand|return|stack|lay|drop|get|pick|come|go|step|bring)\b)"
                      r"(?P<np>(?:the|a|an|that|this|both|all|each|every|\d+|\w+)\b[^,;]*?)(?<!\bthe)(?<!\bat)(?<!\bin)(?<!\bto)\s+back(?:\s+(?:where|were)\s+(?:it|they)\s+(?:was|were|"
                      r"came\s+from))?$")


def reword(text: str) -> str:
    """`text` (normalised) with the forms above rewritten; anything else stays as it was."""
    out = text
    for pattern, plain in _WORD_FIXES:
        out = pattern.sub(plain, out)
    for gap in (_GAP_LEFT, _GAP_BY, _GAP_OF):
        out = gap.sub(lambda m: f"where {m.group('who')} was", out)
    out = _OWN_PLACE.sub(" back", out)
    out = _EXACTLY_BACK.sub(lambda m: "back where they were" if m.group("who") in ("they", "things") else
                            "back where it was", out)
    out = _HOW_THEY_WERE.sub(r"back where they were", out)
    out = _WHERE_BEFORE.sub(r"\1", out)
    out = _STARTED.sub(lambda m: f"back where {m.group(1)} {'was' if m.group(1) == 'it' else 'were'}", out)
    out = re.sub(r"\bwhere\s+(it|they)\s+(?:stood|started)\b",
                 lambda m: f"where {m.group(1)} {'was' if m.group(1) == 'it' else 'were'}", out)
    out = re.sub(r"\breturn\s+(.+?)\s+back\b", r"put \1 back", out)
    out = _OBJECT_FIRST.sub(_object_after_verb, out)
    out = _REBUILD.sub(_rebuilt, out)
    # "the duck on the bottle's left", "the mug on its right": the side of that landmark
    out = re.sub(r"\bon\s+(?:the\s+)?(\w+(?:\s+\w+)?)'s\s+(left|right)(?:\s+(?:hand\s+)?side)?\b", r"to the \2 of the \1", out)
    out = re.sub(r"\bon\s+its\s+(left|right)(?:\s+(?:hand\s+)?side)?\b", r"to the \1 of it", out)
    return re.sub(r"\b(take|get|lift|pick)\s+(.+?)\s+out\s+(?:of|from)\b", r"\1 \2 off", out)


# "take the whole row and rebuild it as one tower on the brown block: black at the bottom, ...": stack its members
_REBUILD = re.compile(r"^(?:(?:take|use|grab)\s+(?P<set>.+?)\s+and\s+(?:re)?(?:build|make|turn|stack|pile|put)\s+(?:it|them)"
                      r"(?:\s+up)?\s+(?:as|into|in)\s+(?:one|a|a\s+single|the\s+one)\s+(?:tower|stack|pile)"
                      r"|(?:re)?(?:build|stack|turn|make)\s+(?P<set2>.+?)\s+(?:as|into)\s+(?:one|a|a\s+single)\s+(?:tower|stack|pile))"
                      r"(?P<base>\s+on(?:\s+top\s+of)?\s+.+?)?(?P<levels>\s*[:,]\s*.*)?$")


def _rebuilt(m: re.Match) -> str:
    members = re.sub(r"^the\s+(?:whole|entire)\s+", "the ", (m.group("set") or m.group("set2")).strip())
    if re.fullmatch(r"(?:the|that|this)\s+(?:\w+\s+)?(?:row|line|column|group|cluster)", members):
        members = f"the blocks in {members}"  # "the whole row": its members
    levels = re.sub(r"^\s*:\s*", ", ", m.group("levels") or "")
    return f"stack {members}{m.group('base') or ''}{levels}"


def where_it_goes(text: str) -> str:
    """'the mug goes next to the duck', 'and the ball should be in the bowl' -> 'put the mug next to the duck',
    'and put the ball in the bowl': the object said first, then where it belongs."""
    return _GOES.sub(lambda m: f"{m.group('lead')}put {m.group('np')} ", text)


def _object_after_verb(m: re.Match) -> str:
    np, verb = m.group("np"), m.group("verb")
    if re.fullmatch(r"(?:the|a|an|this|that)\s+(?:one|way|same|other)", np):
        return m.group(0)
    return f"{m.group('lead')}{verb} {np}"


_KIND_NOUNS = frozenset("block blocks cube mug mugs cup cups can cans bottle bottles bowl bowls ball balls duck ducks "
                        "teddy teddies lego legos brick bricks".split())


_ATTRIBUTES_ONLY = re.compile(r"^(?:(?:the|a|an)\s+)?(?:(?:red|blue|green|yellow|white|black|orange|purple|pink|brown|grey|gray|"
                              r"small|little|tiny|big|large|medium|tall|short)\s*)+$")


def shared_noun(parts: list[str]) -> list[str]:
    """'the red', 'the blue mug' -> 'the red mug', 'the blue mug': a noun said once serves every part."""
    last = parts[-1].split()
    if len(last) < 2 or last[-1] not in _KIND_NOUNS:
        return parts
    noun = last[-1]  # "the red and blue blocks" stays plural: every red block and every blue one
    return [f"{p} {noun}" if _ATTRIBUTES_ONLY.match(p) else p for p in parts[:-1]] + [parts[-1]]


_NP_WHERE = re.compile(r"^(?!(?:put|place|set|move|take|bring|give|hand|return|stack|lay|drop|get|pick)\b)"
                       r"(?P<np>(?:\w+\s+){0,5}?\w+)\s+(?:back\s+)?(?:in\s+the\s+spot\s+|to\s+)?where\s+(?!(?:it|they)\b)"
                       r"(?:\w+\s+){1,5}?(?:was|were|used\s+to\s+be|stood|had\s+been)\b")


def clause_form(clause: str) -> str:
    """'the mug back where it was', 'both cups back', '12 back', 'the duck where the mug was' -> the same
    with 'put' before it; other clauses unchanged."""
    if _NP_BACK.match(clause) or _NP_WHERE.match(clause):
        return f"put {clause}"
    return clause


_STACK_HEAD = re.compile(r"^(?P<verb>stack(?:\s+up)?|pile(?:\s+up)?|(?:make|build)\s+(?:a\s+)?(?:tower|stack|pile)\s+"
                         r"(?:of|from|with|out\s+of)|put|place|move|set)\s+(?P<obj>.+?)"
                         r"(?P<pile>\s+in(?:to)?\s+(?:a\s+)?(?:tower|stack|pile))?"
                         r"(?:\s+(?:on|onto)\s+(?:(?:the\s+)?top\s+of\s+)?(?P<base>.+))?$")
# "build a tower on the box from A, B and C": the block it goes on said before the members
_BASE_FIRST = re.compile(r"^(?P<verb>make|build)\s+(?:a\s+)?(?:tower|stack|pile)\s+(?:on|onto)\s+(?:(?:the\s+)?top\s+of\s+)?"
                         r"(?P<base>.+?)\s+(?:of|from|with|out\s+of|using)\s+(?P<obj>.+)$")
_ORDER_CUT = re.compile(r"(?:\s+with\s+|\s*[,:;.]\s*(?:with\s+)?|\s+-+\s+)(?=[^,.;]*\b(?:bottom|base|first|lowest)\b)")
_BOTTOM = re.compile(r"^(?P<np>.+?)\s+(?:(?:is|goes|should\s+be|sits)\s+)?(?:(?:at|on)\s+(?:the\s+)?(?:bottom|base)"
                     r"(?:\s+of\s+it)?|first|lowest|down\s+first)$")
_LEVEL = re.compile(r"^(?:and\s+)?(?:then\s+)?(?!then\b)(?P<np>.+?)(?:\s+(?:(?:is|goes)\s+)?(?:on\s+(?:top\s+of\s+)?(?!top\b)\S+"
                    r"(?:\s+one)?|(?:at|on)\s+(?:the\s+)?top|on\s+top|next|after\s+that|last|second|third|"
                    r"in\s+the\s+middle))?$")


def ordered_stack(command: str) -> tuple[str, tuple[str, ...], str | None] | None:
    """A tower whose levels are said in order: (members' phrase, levels bottom first, the block it
    goes on or None), else None. One level is enough ("..., blue first"): the rest follow it."""
    # the last place the levels can start: "stack the green, red and white blocks on the box with the green
    # one at the bottom" lists its members with commas before the levels begin
    for cut in reversed(list(_ORDER_CUT.finditer(command))):
        got = _levels_after(command, cut)
        if got is not None:
            return got
    return None


def _levels_after(command: str, cut: re.Match) -> tuple[str, tuple[str, ...], str | None] | None:
    m = _STACK_HEAD.match(_BASE_FIRST.sub(r"\g<verb> a tower of \g<obj> on \g<base>", command[:cut.start()]))
    if not m or (m.group("verb") in ("put", "place", "move", "set") and not (m.group("pile") or m.group("base"))):
        return None
    rest = command[cut.end():].strip(" ,:;-")
    parts = [p.strip() for p in re.split(r"\s*[,.;]\s*(?:and\s+)?(?:then\s+)?|\s+(?:and\s+)?then\s+|\s+and\s+", rest)
             if p.strip()]
    levels: list[str] = []
    for n, part in enumerate(parts):
        bottom = _BOTTOM.match(part) if n == 0 else None
        got = bottom or _LEVEL.match(part)
        if not got or not got.group("np"):
            return None
        levels.append(named(got.group("np")))
    return (m.group("obj"), tuple(levels), m.group("base")) if levels else None


def named(level: str) -> str:
    """'yellow' / 'the yellow one' / 'a' (a label) -> a phrase the grounders read."""
    level = level.strip()
    if re.match(r"^(?:the|a|an)\s", level) and len(level.split()) > 1:
        return level
    return f"the {level}"


__all__ = ["clause_form", "named", "ordered_stack", "reword", "shared_noun", "where_it_goes"]
