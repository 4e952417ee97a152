"""Plain-English commands: what the user wants done, and which phrases name what.

`parse_command(text)` splits an utterance into a `Command`: its kind (pick, place,
put_down, put_back, point, undo, reset, look, help, unknown), the phrase that names
the object ("the red cup"), a pronoun when the object is "it" / "that one" / "the other
one", and for a place the relation ("on", "next to", "left of", ...) and the phrase
that names the landmark or table region. Grounding those phrases is the grounders' job;
this module only reads the verbs and the relation words, matched as whole words.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from chatbot.dialog.line_bounds import MAX_LINE, cut_length
from grounders.lexicon import REGION_WORDS, RELATION_PATTERNS

KINDS = ("pick", "place", "put_down", "put_back", "point", "undo", "reset", "look", "help", "what", "unknown")

_POLITE = re.compile(
    r"^(?:(?:ok(?:ay)?|(?:hey|hi|hiya|hello|yo)(?:\s+there)?|good\s+(?:morning|afternoon|evening)|robot|so|now|then|and|also|next|alright|right|well|um+|uh+|"
    r"please|pls|plz|kindly|just|go\s+ahead\s+and|i\s+(?:want|need)\s+you\s+to|i(?:'?d|\s+would)\s+(?:like|love)\s+(?:you|u)\s+to|"
    r"(?:could|can|would|will)\s+(?:you|u|ya)(?:\s+please)?(?:\s+(?:kindly|maybe|perhaps))?|would\s+you\s+mind|"
    r"(?:would|could)\s+you\s+be\s+so\s+kind\s+as\s+to|actually|oops|whoops|wait|"
    r"oh\s+no)\b[\s,]*)+",
    re.I,
)
# punctuation a dictating speaker says as words, at the end of the line
_DICTATED = re.compile(r"[\s,]+(?:period|full\s+stop|question\s+mark|exclamation\s+(?:mark|point)|end\s+of\s+sentence)\s*$",
                       re.I)
# "where has the yellow ball got to", "where did the duck go", "where's the cup gone", "where did it end up"
_WHERE_GONE = re.compile(r"^where(?:'s|\s+has|\s+have|\s+did|\s+is)\s+(?P<obj>.+?)\s+(?:got\s+to|gone(?:\s+to)?|go|went|"
                         r"ended\s+up|end\s+up|got\s+to\s+now)$", re.I)
_TRAILING = re.compile(r"[\s,]*\b(?:please|pls|plz|thanks|thank\s+you|now|for\s+me|cheers|ta)\s*[.!?]*$|[\s.!?]+$"
                       # a request tagged at the end: "..., would you", "..., if you don't mind", "..., won't you?"
                       r"|,\s*(?:(?:would|could|will|can|won'?t)\s+(?:you|ya|u)(?:\s+please)?|if\s+you\s+(?:would|could|can|"
                       r"don'?t\s+mind|please)|when\s+you\s+(?:can|get\s+a\s+(?:chance|moment)))\s*[.!?]*$", re.I)

# "nope, undo", "sorry, I think that was a mistake. Please undo that": a remark before the undo itself
_SORRY = (r"[\s,.!?;]*(?:(?:no|nope|nah|oops|whoops|sorry|oh\s+no|oh\s+dear|dear\s+me|oh|drat|darn|dang|damn|blast|argh|ugh|hmm|"
          r"actually|wait|wrong|my\s+bad|that'?s\s+wrong|hang\s+on|hold\s+on)\b"
          r"(?:[^.!?;]*[.!?;]|[\s,]+)\s*)*")
_PATTERNS: list[tuple[str, re.Pattern]] = [
    ("help", re.compile(r"^(?:help|\?+|what\s+can\s+you\s+do|how\s+does\s+this\s+work|commands?|what\s+do\s+i\s+say)\b", re.I)),
    ("undo", re.compile(_SORRY + r"(?:no\b[\s,]*(?:wait\b[\s,]*)?)?(?:(?:please|pls|can\s+you|could\s+you|just)\s+)?(?:(?:undo|revert|reverse)(?:\s+(?:that|it|this|everything|all(?:\s+of)?(?:\s+(?:that|it|this))?|"
                        r"the\s+whole\s+(?:thing|command|lot)|(?:that|the|your|my)\s+last(?:\s+\w+)?|"
                        r"(?:that|the|your|this)\s+(?:move|moves|step|steps|command|action|swap|stack|tower|row|"
                        r"pick|put|placement)))?|take\s+(?:that|it)\s+back)$", re.I)),
    ("reset", re.compile(r"^(?:reset(?:\s+the\s+(?:table|scene|world))?|start\s+(?:over|again)|restore\s+the\s+table)$", re.I)),
    # questions about the table (chatbot/dialog/scene_questions.py)
    ("count", re.compile(r"^how\s+many\s+(?P<obj>.+?)(?:\s+(?:are|is)\s+there|\s+(?:do|can)\s+you\s+see|"
                         r"\s+(?:are|is)\s+(?:there\s+)?on\s+the\s+table)?$", re.I)),
    ("exists", re.compile(r"^(?:is|are)\s+there\s+(?:a|an|any|some)\s+(?P<obj>.+?)(?:\s+here)?$"
                          r"|^(?:do|can)\s+you\s+see\s+(?:a|an|any|some)\s+(?P<obj2>.+)$", re.I)),
    ("holding", re.compile(r"^(?:what(?:'s|\s+is|\s+are)\s+(?:you\s+holding|in\s+your\s+(?:hand|gripper))"
                           r"|are\s+you\s+holding\s+(?:anything|something)|what\s+do\s+you\s+have(?:\s+in\s+your\s+hand)?)$",
                           re.I)),
    ("look", re.compile(r"^(?:what\s+(?:do\s+you\s+see|can\s+you\s+see|is\s+on\s+the\s+table|'?s\s+on\s+the\s+table|is\s+there)"
                        r"|describe\s+the\s+(?:scene|table)|look(?:\s+around)?|list\s+(?:the\s+)?objects)\b", re.I)),
    # "what's under the red block?", "which mug is closest to the duck?", "what is left of the mug?"
    ("what", re.compile(r"^(?:what(?:'s|s|\s+is|\s+are)|which\s+(?P<kind>(?:\w+\s+){0,2}?\w+)\s+(?:is|are))\s+(?:(?:sitting|standing|lying|"
                        r"stacked|left|directly|right|just|immediately|now)\s+){0,2}(?P<obj>(?:on|in|under|underneath|beneath|below|above|on\s+top\s+of|inside|"
                        r"to\s+the\s+(?:left|right)\s+of|left\s+of|right\s+of|in\s+front\s+of|behind|next\s+to|"
                        r"beside|near|closest\s+to|nearest\s+to|nearest|closest|farthest\s+from|furthest\s+from)\b.*)$"
                        # "which bowl has more balls in it?": scene_questions.py compares what each holds
                        r"|^which\s+\w+\s+(?:has|holds|contains|has\s+got)\s+(?:the\s+)?(?:more|most|fewer|fewest|less|least)\b.*$",
                        re.I)),
    ("put_back", re.compile(r"^(?:put|place|set)\s+(?P<obj>.*?)\s*\bback(?:\s+where\s+it\s+was)?$|^return\s+(?P<obj2>.+)$", re.I)),
    ("put_down", re.compile(r"^(?:(?:put|place|set|lay)\s+(?P<obj>.*?)\s*\bdown|drop\s+(?P<obj2>.+)|let\s+(?:it\s+)?go|release(?:\s+it)?)$",
                            re.I)),
    ("point", re.compile(r"^(?:point\s+(?:at|to|towards?)|show\s+me|indicate|which\s+(?:one\s+)?is|where\s+is)\s+(?P<obj>.+)$", re.I)),
    ("place", re.compile(r"^(?:put|place|move|set|stack|lay|drop|stick|slide|shift|push|nudge|drag)\s+(?P<obj>.+)$", re.I)),
    ("pick", re.compile(r"^(?:pick\s+up|pick|grab|take|get|lift|fetch|hold|give\s+me|hand\s+me|bring\s+me|pass\s+me|"
                        r"i\s+(?:want|need)|can\s+i\s+have|i'?d\s+like)(?:\s+(?P<obj>.+?))?(?:\s+up)?$", re.I)),
]

RELATIONS = RELATION_PATTERNS  # (name, regular expression), longest first: grounders/lexicon.py
# After "the" a relation word is an adjective: "the near red block" ("a" may be a label: "block a on block b").
_RELATION = re.compile(r"(?<!\bthe\s)\b(?:" + "|".join(f"(?P<r{i}>{p})" for i, (_, p) in enumerate(RELATIONS))
                       + r")\s+", re.I)
_DANGLING = re.compile(r"(?:^|\s+)(?:" + "|".join(p for _, p in RELATIONS) + r")(?:\s+the)?$", re.I)
# A place's destination can be a table region: "put it on the left", "move it to the middle".
_REGION = re.compile(r"^(?:on|to|at|in|towards?)\s+(?:the\s+)?(?:(your|my)\s+)?"
                     r"(left|right|front|back|middle|centre|center|near\s+side|far\s+side)(?:\s+(?:side|edge|end))?"
                     r"(?:\s+of\s+the\s+table)?$", re.I)
_TRAILING_REGION = re.compile(r"^(?P<obj>.*?)\s+(?P<tail>(?:on|to|at|in|towards?)\s+(?:the\s+)?(?:(?:your|my)\s+)?"
                              r"(?:left|right|front|back|middle|centre|center|near\s+side|far\s+side)"
                              r"(?:\s+(?:side|edge|end))?(?:\s+of\s+the\s+table)?)$", re.I)
_TABLE = re.compile(r"^(?:on|onto)\s+the\s+table$", re.I)
# "the mug on the table", "the cup off the table": every object is on the table, so this says nothing.
_ON_THE_TABLE = re.compile(r"\s+(?:(?:that|which)(?:\s+is|'s)\s+)?(?:on|from|off)(?:\s+of)?\s+the\s+table$", re.I)
# A particle between a place's object and its destination ("put it down on the left", "move the mug over
# to the left"); after "the" it is a noun ("the block at the back").
_PARTICLE = re.compile(r"(?<!\bthe)\s+(?:down|over|back)$", re.I)
# A word that sharpens the relation after it ("right next to", "just behind", "directly on"); after "the"
# (or "my", "your") "right" is the side: "the one on the right next to it".
_INTENSIFIER = re.compile(r"(?<!\bthe)(?<!\bmy)(?<!\byour)\s+(?:right|just|directly|immediately|exactly|straight)$", re.I)
# "put it (down) on the table next to the mug": the table is said as well as the landmark the spot is by
_TABLE_THEN = re.compile(r"\s+(?:down\s+)?(?:on|onto)\s+the\s+table\s+(?:(?:right|just)\s+)?(?=(?:by|next\s+to|beside|near|"
                         r"close\s+to|behind|in\s+front\s+of|to\s+the\s+(?:left|right)\s+of|left\s+of|right\s+of)\s)")
PRONOUNS = ("it", "that", "this", "that one", "this one", "the other one", "the other", "other one", "them",
            "the same one", "the last one", "one", "him", "her")


@dataclass(frozen=True)
class Command:
    """One parsed instruction.

    `target` is the phrase naming the object ("the red cup"), None when the object is a
    pronoun (then `pronoun` holds it) or unspoken ("put it down"). `relation` and
    `destination` describe a place: the landmark phrase, or `region` for a table area
    ("left", "middle", with `region_frame` "your"/"my" when said).
    """

    kind: str
    text: str
    target: str | None = None
    pronoun: str | None = None
    relation: str | None = None
    destination: str | None = None
    region: str | None = None
    region_frame: str | None = None


def normalise(text: str) -> str:
    """Lower-case, drop politeness and trailing punctuation, squeeze spaces."""
    text = re.sub(r"\s+", " ", text.strip().lower())
    text = text.replace("\u2019", "'")
    text = _POLITE.sub("", text)
    text = _TRAILING.sub("", text)
    text = re.sub(r"\bover\s+(?=to\s+the\s+(?:left|right|front|back)\b)", "", text)  # "over to the right of X"
    text = re.sub(r"(?<=\w)\s+'?em\b(?!')", " them", text)  # "pile em on the white one", "put 'em back"
    text = _DICTATED.sub("", text)  # "... right of the tower period", "... full stop"
    text = _WHERE_GONE.sub(lambda m: f"where is {m.group('obj')}", text)  # "where has the ball got to?"
    text = re.sub(r"\bat\s+the\s+(?:very\s+)?top\s+of\b", "on top of", text)  # "what's at the very top of the pile"
    text = re.sub(r"^(which\s+\w+)'s\s+", r"\1 is ", text)  # "which mug's closest to me"
    text = re.sub(r"^what\s+(?!is\b|are\b|do\b|does\b|can\b|should\b|was\b)((?:\w+\s+){0,2}?\w+)\s+(is|are)\s+(?=(?:on|in|under|"
                  r"underneath|beneath|below|above|behind|next|beside|near|closest|nearest|farthest|furthest|to|left|right|"
                  r"directly|just|right|sitting|standing|stacked)\b)", r"which \1 \2 ", text)  # "what block is on top of the red one"
    return text.strip(" ,")


def _object(phrase: str | None) -> tuple[str | None, str | None]:
    """('the red cup', None) or (None, 'it') for a pronoun, (None, None) for nothing."""
    if phrase is None:
        return None, None
    phrase = phrase.strip(" ,")
    if not phrase:
        return None, None
    if phrase in PRONOUNS:
        return None, phrase
    if phrase == "up":  # "pick up" with nothing after it
        return None, None
    if phrase.startswith(("up ", "it up")):
        return _object(phrase[3:] if phrase.startswith("up ") else "it")
    without = _ON_THE_TABLE.sub("", phrase).strip()
    if without and without != phrase:
        return _object(without)
    return phrase, None


Place = tuple[str, str | None, str | None, str | None, str | None]  # (object, relation, destination, region, frame)


def _region_place(obj: str, region: re.Match) -> Place:
    return obj, "region", None, re.sub(r"\s+", " ", region.group(2)), region.group(1)


def _relation_name(m: re.Match) -> str:
    return next(RELATIONS[i][0] for i in range(len(RELATIONS)) if m.group(f"r{i}"))


def _split_place(rest: str) -> Place:
    """'the red block on the green block' -> ('the red block', 'on', 'the green block', None, None).

    The split is at the last relation word whose object is not a bare table region, so
    that "the cup on the left on the plate" keeps "on the left" in the object phrase.
    """
    pronoun = _pronoun_place(rest)
    if pronoun is not None:
        return pronoun
    tail = _TRAILING_REGION.match(rest)
    if tail and tail.group("obj").strip():
        return _region_place(tail.group("obj").strip(), _REGION.match(tail.group("tail")))
    matches = list(_RELATION.finditer(" " + rest + " "))
    for m in reversed(matches):
        start = m.start() - 1
        obj, tail = rest[:max(start, 0)].strip(), rest[max(start, 0):].strip()
        region = _REGION.match(tail)
        if region and (obj in PRONOUNS or not obj or not _RELATION.search(" " + obj + " ")):
            return _region_place(obj, region)
        if _TABLE.match(tail):
            return obj, "table", None, None, None
        if region:
            continue
        dest = rest[m.end() - 1:].strip()
        if not obj or not dest or dest in ("the", "a", "an"):  # "put it on the": no destination yet
            continue
        return obj, _relation_name(m), dest, None, None
    return rest, None, None, None, None


def _pronoun_place(rest: str) -> Place | None:
    """'it on top of the block in the row' -> ('it', 'on', 'the block in the row', None, None): a pronoun
    takes no modifiers, so everything after its relation is the destination. None when `rest` does not
    start with a pronoun and a relation."""
    for pronoun in sorted(PRONOUNS, key=len, reverse=True):
        if not rest.startswith(pronoun + " "):
            continue
        tail = rest[len(pronoun) + 1:].strip()
        # "set it down right next to the bottle", "put it over just behind the mug": the particle and the
        # intensifier before the relation say nothing of where
        tail = re.sub(r"^(?:(?:down|over)\s+)?(?:(?:right|just|directly|immediately)\s+)?(?=(?:next|beside|behind|near|"
                      r"between|by|in\s+front|on|onto|into|in|to\s+the)\b)", "", tail) if re.match(
                          r"^(?:down|over)\s", tail) else tail
        region = _REGION.match(tail)
        if region:
            return _region_place(pronoun, region)
        if _TABLE.match(tail):
            return pronoun, "table", None, None, None
        m = _RELATION.match(tail + " ")
        dest = tail[m.end():].strip() if m else ""
        if m and dest and dest not in ("the", "a", "an"):
            return pronoun, _relation_name(m), dest, None, None
        return None
    return None


def parse_command(text: str) -> Command:
    """Read what the user wants done. Never raises; unknown text comes back as kind 'unknown'."""
    norm = normalise(text)
    for kind, pattern in _PATTERNS:
        m = pattern.match(norm)
        if not m:
            continue
        groups = m.groupdict()
        obj = groups.get("obj") or groups.get("obj2")
        if kind == "put_down" and obj and _split_place(obj)[1] is not None:
            kind = "place"  # "drop it next to the duck": a place, not a put-down where it is
        if kind == "place":
            obj = _TABLE_THEN.sub(" ", obj or "")  # "on the table by the orange one": beside it, on the table
            phrase, relation, dest, region, region_frame = _split_place(obj)
            phrase = _PARTICLE.sub("", phrase)  # "put the red block down next to the mug"
            if relation is not None:
                phrase = _INTENSIFIER.sub("", phrase)  # "right next to it", "just behind the mug"
            if relation is None:
                if kind == "place" and norm.startswith(("move", "put", "place", "set", "slide", "shift", "push", "nudge", "drag")):
                    # "put the red block on", "move it to the left of": the destination is still to come
                    target, pronoun = _object(_DANGLING.sub("", phrase))
                    return Command("place", norm, target, pronoun)
                continue
            target, pronoun = _object(phrase)
            return Command("place", norm, target, pronoun, relation, dest, region, region_frame)
        target, pronoun = _object(obj)
        return Command(kind, norm, target, pronoun)
    if norm in PRONOUNS or re.match(r"^(?:the|a|an)\s+\w", norm):
        return Command("unknown", norm, *_object(norm))
    return Command("unknown", norm)




_ESCAPES = re.compile(r"\x1b\[[0-9;?]*[ -/]*[@-~]|\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)?|\x1b[@-_]")
_AROUND = re.compile(r"^[\s\"'`.,;:!?*~\u2026\u2013\u2014\u201c\u201d\u2018-]+(?=\w)"
                     r"|(?<=\w)[\s\"'`,;:*~\u2026\u2013\u2014\u201c\u201d-]*[\"'`,;:*~\u2026\u2013\u2014\u201c\u201d-]$")
MAX_CHARS = 500  # one instruction; a longer paste is refused whole rather than grounded in part


def clean_input(text: object) -> tuple[str, str | None]:
    """(cleaned text, None) or ("", reason) for input the dialog cannot take.

    Terminal escape sequences and whitespace (tabs, newlines, line separators) become spaces;
    other control and format characters (a stray NUL, a zero-width space, a lone surrogate) are
    dropped, so "pi\\x00ck" still reads "pick" (a pasted escape code must not reach the grounders
    or the terminal). Quotes and punctuation around the words go ('"...give me the duck'), runs of
    spaces collapse, and over-long text is refused.
    """
    if not isinstance(text, str):
        return "", f"I can only read text, not {type(text).__name__}. Nothing changed."
    cut = cut_length(text)
    if cut is not None:  # the reader kept only the start of the line (line_bounds.py)
        return "", (f"That line was {cut} characters; I read the first {MAX_LINE} and take one instruction of at "
                    f"most {MAX_CHARS} characters at a time. Nothing changed; please type a single instruction.")
    cleaned = _ESCAPES.sub(" ", text)  # terminal escape sequences, whole, not just their ESC byte
    cleaned = "".join(ch if ch.isprintable() else " " if ch.isspace() else "" for ch in cleaned)
    cleaned = re.sub(r"\s+", " ", cleaned).strip()
    cleaned = _AROUND.sub("", cleaned)
    if not cleaned:
        if text.strip():
            return "", "That was only control characters; I read plain words. Nothing changed."
        return "", "Say something like 'pick up the red block', or 'help' for what I can do."
    if len(cleaned) > MAX_CHARS:
        return "", (f"That's {len(cleaned)} characters; I take one instruction of at most {MAX_CHARS} "
                    "characters at a time. Nothing changed; please type a single instruction.")
    return cleaned, None


__all__ = ["KINDS", "RELATIONS", "REGION_WORDS", "PRONOUNS", "MAX_CHARS", "Command", "normalise", "parse_command",
           "clean_input"]
