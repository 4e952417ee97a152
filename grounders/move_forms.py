"""A move said in a form other than "verb X place", rewritten as that plain command.

People wrap a move in a request ("would you mind moving X behind Y", "how about sliding X left",
"I need X moved behind Y", "I'd like X put on the tower", "let's have X on top of Y", "X, I want it
next to the mug", "can we get X over by the bowl"), say the place first ("at the end of the row,
put X", "two spaces left of the mug, set X"), or soften the place with a degree word ("a little to
the right of Y", "slightly behind Y", "a bit further left"), or name the line it lengthens ("extend the
row with X": X at its end). `command(text)` returns the plain
command ("move X behind Y", "put X on top of Y", "put X right of Y", "move X 3 cm left") and a note
per change; any other text comes back as it was. A bare request with no place ("I'd like the red
block") stays a request: only a participle ("moved", "put"), "to go/be", "it" standing for the
topic, or "let's have" with a place after it makes one a move. Input is lower-cased text, with or
without commas; grounders/move_words.py calls it before its own reading, so both grounders and the
dialog read the same command.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders.lexicon import ACTION_WORDS

# Gerunds of the place verbs people use in "would you mind moving ..."
_GERUNDS = {"moving": "move", "putting": "put", "placing": "place", "setting": "set", "sliding": "slide",
            "shifting": "shift", "dropping": "drop", "sticking": "stick", "popping": "pop", "parking": "park",
            "plonking": "plonk", "nudging": "nudge", "pushing": "push", "scooting": "scoot", "shoving": "shove",
            "stacking": "stack", "laying": "lay", "tucking": "tuck", "positioning": "position"}
_GERUND = "|".join(_GERUNDS)
# Where a place begins: a relation, a distance, an end, a table region.
_PLACE = (r"(?:(?:right|just|directly|somewhere|up|down|over|back)\s+)?(?:on\s+top\s+of|onto|on|in\s+front\s+of|inside|into|in|"
          r"behind|beside|next\s+to|between|by|near|close\s+to|against|at|to\s+the|(?:to\s+)?(?:the\s+)?(?:left|right)\s+of|"
          r"diagonally|touching|\d+(?:\.\d+)?\s*\w+|(?:one|two|three|four|five|a|an|half\s+a|a\s+couple\s+of)\s+"
          r"(?:spaces?|blocks?|block\s+widths?|block's\s+width|cm|centimet(?:re|er)s?|inch(?:es)?|steps?|spots?)|"
          r"(?:further|farther|over)\s+\w+|where)\b")
_OPEN = r"^(?:(?:hey|ok|okay|so|well|alright|right|now|please|robot)[\s,]+)*"
_ASK = (r"(?:(?:could|would|can|will)\s+you\s+(?:please\s+)?(?:mind\s+)?|would\s+you\s+be\s+so\s+kind\s+as\s+to\s+|"
        r"(?:do\s+you\s+)?mind\s+|how\s+about\s+|what\s+about\s+|try\s+|start\s+by\s+|i'd\s+like\s+you\s+to\s+try\s+)")
_WRAPPED_GERUND = re.compile(_OPEN + _ASK + rf"(?P<verb>{_GERUND})\s+(?P<rest>.+)$")
_WANT = (r"(?:i(?:'d|\s+would)\s+(?:like|love|prefer)|i\s+(?:want|need|wanna\s+have)|we\s+need|"
         r"(?:can|could|may)\s+(?:i|we)\s+(?:have|get)|let's\s+(?:have|get)|lets\s+(?:have|get)|let\s+us\s+(?:have|get)|"
         r"(?:can|could)\s+you\s+(?:get|have))")
# ("sitting", "going" would describe: "I need the block sitting by the mug" asks for that block)
_PARTICIPLE = (r"(?:moved|put|placed|set|shifted|slid|dropped|stuck|popped|parked|nudged|pushed|"
               r"to\s+(?:go|be|sit|stand|end\s+up)(?:\s+(?:moved|put|placed|set))?)")
# "i need the orange block moved behind the red one"; "let's have the red block on the tower"
_WANTED = re.compile(_OPEN + _WANT + rf"\s+(?P<obj>(?:the|that|this|a|an)\s+.+?)\s+(?P<part>{_PARTICIPLE}\s+)?(?P<place>{_PLACE}.*)$")
# A hesitant request before a place verb ("I was wondering if you could put ...", "would it be possible to
# move ...", "i guess put ...") and the politeness after the place ("..., if that's ok", "that would be great")
_HEDGE_OPEN = re.compile(r"^(?:(?:um+|uh+|er+m?|hmm+|so|well|ok|okay|oh|right|now)[\s,.]+)*(?:i\s+was\s+wondering\s+if\s+you\s+(?:could|can|might)|"
                         r"i\s+wonder\s+if\s+you\s+(?:could|can|might)|would\s+it\s+be\s+possible\s+(?:for\s+you\s+)?to|"
                         r"is\s+it\s+possible\s+(?:for\s+you\s+)?to|do\s+you\s+think\s+you\s+(?:could|can)|if\s+you\s+(?:could|can|would)|"
                         r"i\s+guess|i\s+think|(?:maybe|perhaps)\s+you\s+(?:could|can)|you\s+(?:could|can|might)|"
                         r"(?:could|can|would)\s+you\s+(?:maybe|perhaps|possibly|please)|(?:maybe|perhaps))[\s,.]+(?=(?:\w+[\s,.]+){0,2}?"
                         rf"(?:{'|'.join(w for w, a in ACTION_WORDS.items() if a == 'place' and w.isalpha())}|{_GERUND})\b)")
_HEDGE_CLOSE = re.compile(r"[\s,.]+(?:(?:if\s+(?:that's|that\s+is|it's|it\s+is)\s+(?:ok|okay|alright|all\s+right|fine|possible)|"
                          r"if\s+you\s+(?:don't|do\s+not)\s+mind|if\s+you\s+can|if\s+possible|(?:that|it)\s+would\s+be\s+"
                          r"(?:great|lovely|nice|good|perfect|brilliant|awesome)|thanks?(?:\s+you)?|please|maybe|perhaps|i\s+think|"
                          r"i\s+guess|or\s+something)[\s,.?!]*)+$")


# "the orange block, i want it behind the red one"; "that one, i'd like it moved onto the tower"
_TOPIC = re.compile(rf"^(?:(?:ok|okay|so|now|right|well|um+|uh+|er+m?|hmm+)[\s,]+)*(?P<obj>(?:the|that|this)\s+.+?)\s*,?\s+(?:{_WANT}|i\s+want|"
                    rf"(?:could|can|would)\s+you\s+(?:put|move|set|place|get|have))\s+(?:it|that\s+one|this\s+one)\s+"
                    rf"(?:{_PARTICIPLE}\s+)?(?P<place>{_PLACE}.*?)(?:{_HEDGE_CLOSE.pattern})?$")
_VERBS = lx.alternation((w for w, a in ACTION_WORDS.items() if a == "place" and w.isalpha()))
# "at the far end of the row, put the orange block"; "two spaces left of the mug, set the red one down"
_FRONTED = re.compile(rf"^(?!(?:on\s+second|by\s+the\s+way|in\s+that\s+case|at\s+(?:last|once|least)|in\s+fact|on\s+reflection|"
                      rf"to\s+the\s+(?:best|robot)|in\s+(?:the\s+)?(?:meantime|end))\b)(?P<place>{_PLACE}.+?)\s*,\s*(?:(?:please|pls|can\s+you|could\s+you)\s+)?(?P<verb>{_VERBS})\s+"
                      r"(?P<obj>(?:the|that|this|a|an)\s+.+?)(?:\s+(?:down|there|please|pls))*$")
# Degree words that soften a place: "a little to the right of", "slightly behind", "a bit further left"
_DEGREE = r"(?:just\s+)?(?:a\s+(?:little|tiny|wee|small)(?:\s+bit)?(?:\s+way)?|a\s+(?:bit|tad|touch|smidge|hair)|slightly|somewhat|a\s+little\s+more)"
_SOFT_PLACE = re.compile(rf"\s+{_DEGREE}\s+(?:(?:further|farther|more)\s+)?(?=(?:to\s+the\s+|over\s+to\s+the\s+)?(?:left|right)\s+of\b|"
                         r"in\s+front\s+of\b|behind\b|closer\s+to\s+(?!me\b)|nearer\s+(?:to\s+)?(?!me\b))")
# With no landmark after it, the degree says a small distance from where the object stands.
_SOFT_STEP = re.compile(rf"(?:\s+and|\s*,)?\s+{_DEGREE}\s+(?:(?:further|farther|more|over)\s+)*(?P<dir>(?:over\s+)?(?:to\s+(?:the|my)\s+)?(?:left|right)|"
                        r"(?:towards?|closer\s+to|nearer(?:\s+to)?)\s+me|(?:away\s+from\s+me)|back|forwards?|"
                        r"(?:further|farther)\s+(?:back|away))$")
# Without a participle a want is a move only after "let's", or with a place only a move reaches ("onto", "into"):
# "I'd like the block on the tower" may ask for the one that is there.
_LETS = re.compile(_OPEN + r"(?:let'?s|let\s+us)\s")
_MOTION = re.compile(r"(?:right\s+|just\s+)?(?:onto|into|over\s+to|across\s+to)\s")
_LANDMARKED = re.compile(r"\b(?:in\s+front\s+of|behind|(?:left|right)\s+of|next\s+to|beside|by|between|near)\s+(?:the|that|this)\s+\w")
_SO_ITS = re.compile(r"\bso\s+(?:that\s+)?its\s+(?=(?:right|just|directly|in|on|behind|next|beside|between|left|to|at|touching|\d|one|two|a)\b)")
SMALL_STEP = "3 cm"  # "a little to the left": about a finger's width or two, less than a block


# A line lengthened by the move: "extend the row with X", "continue the blue line with X on the right", "carry the
# row on with X", "make the column one longer with X", "use X to extend the row", "put X so it continues the line",
# "set X down, carrying the row on one more block", "put X in line with the blue ones", "line X up with the row":
# X at its end (the side said, else the end nearer X).
_LENGTHEN = (r"(?:extend|extends|extending|continue|continues|continuing|lengthen|lengthens|lengthening|grow|grows|growing|"
             r"finish|finishes|finishing|complete|completes|completing|carry\s+on|carries\s+on|carrying\s+on|add\s+to|adds\s+to|"
             r"adding\s+to)")
_LINE = (r"(?P<line>(?:the|that|this|its)\s+(?:[\w-]+\s+){0,3}?(?:row|line|column|file|ones|others|blocks|cubes)"
         r"(?:\s+of\s+(?:[\w-]+\s+){0,2}?(?:blocks|cubes|boxes|ones))?)")
# the end said before "with": "extend the row on the left with X", "... toward me with X", "make the row one longer on the right with X"
_PRE_END = (r"(?:\s*,?\s+(?:(?:on|at|to|off)\s+(?:the|its|my)\s+(?P<pre>left|right|near|far|front|back)(?:[\s-]+hand)?(?:\s+(?:end|side))?"
            r"|(?P<way>towards?\s+me|closer\s+to\s+me|away\s+from\s+me|further\s+from\s+me|farther\s+from\s+me)))?")
_OBJ = r"(?P<obj>(?:the|that|this|a|an)\s+.+?)"
_SIDE_END = (r"(?:\s*,?\s+(?:on|at|to|off)\s+(?:the|its)\s+(?P<side>left|right|near|far|front|back)(?:[\s-]+hand)?(?:\s+(?:end|side))?"
             r"(?:\s+of\s+(?:it|the\s+\w+))?)?")
_ONE_MORE = r"(?:\s+(?:by\s+)?(?:one|a|another)\s+(?:more\s+)?(?:block|space|cube|slot|place)s?)?"
_EXTEND_FORMS = (
    re.compile(rf"^{_LENGTHEN}\s+{_LINE}(?:\s+on)?{_PRE_END}\s+(?:with|by\s+adding|using|by)\s+{_OBJ}{_SIDE_END}$"),
    re.compile(rf"^carry\s+{_LINE}\s+on{_PRE_END}\s+(?:with|using|by\s+adding)\s+{_OBJ}{_SIDE_END}$"),
    re.compile(rf"^make\s+{_LINE}\s+(?:one|a\s+block|a\s+bit|one\s+block)?\s*longer{_PRE_END}\s+(?:with|using|by\s+adding)\s+{_OBJ}{_SIDE_END}$"),
    re.compile(rf"^use\s+{_OBJ}\s+to\s+{_LENGTHEN}\s+{_LINE}{_ONE_MORE}{_SIDE_END}$"),
    re.compile(rf"^(?:\w+)\s+{_OBJ}\s*,?\s+(?:down\s*,?\s+)?(?:so\s+(?:that\s+)?it\s+|to\s+|and\s+)?{_LENGTHEN}\s+{_LINE}(?:\s+on)?{_ONE_MORE}{_SIDE_END}$"),
    re.compile(rf"^(?:\w+)\s+{_OBJ}\s+(?:down\s+)?(?:right\s+)?in\s+line\s+with\s+{_LINE}{_SIDE_END}$"),
    re.compile(rf"^line\s+{_OBJ}\s+up\s+(?:with|alongside)\s+{_LINE}{_SIDE_END}$"),
    re.compile(rf"^(?:add|attach|append|join)\s+{_OBJ}\s+(?:on\s*)?to\s+{_LINE}{_SIDE_END}$"),  # "add X to the row, on the right end"
    re.compile(rf"^(?:\w+)\s+{_OBJ}\s*,?\s+(?:down\s*,?\s+)?(?:so\s+(?:that\s+)?it\s+|to\s+|and\s+)?carr(?:y|ies|ying)\s+{_LINE}\s+on"
               rf"{_ONE_MORE}{_SIDE_END}$"),
)
# "put X at the end of the row to extend it": the end says where
_TO_EXTEND = re.compile(rf"(\bend\s+of\s+.+?)\s+(?:so\s+(?:that\s+)?it\s+|to\s+|and\s+)?{_LENGTHEN}\s+(?:it|them|the\s+\w+)(?:\s+on)?{_ONE_MORE}$")


def _extended(text: str) -> str | None:
    """'put X at the [side] end of LINE' for a move said as lengthening a line, else None."""
    for k, form in enumerate(_EXTEND_FORMS):
        m = form.match(text)
        if m is None or (k in (4, 5, 7) and ACTION_WORDS.get(text.split()[0]) != "place"):  # "put X ...", not "see X ..."
            continue
        said = m.groupdict()
        way = said.get("way")
        side = m["side"] or said.get("pre") or (way and ("far" if "from" in way else "near"))
        end = f"the {side} end" if side else "the end"
        return f"put {m['obj'].strip(' ,')} at {end} of {m['line']}"
    m = _TALLER.match(text)
    if m:
        return f"put {m['obj'].strip(' ,')} on top of {m['tower']}"
    return None


# A tower grown by the move: "make the yellow tower taller with X", "build the stack up with X", "top the tower off with X"
_TALLER = re.compile(r"^(?:make|build|grow|top)\s+(?P<tower>(?:the|that|this)\s+(?:[\w-]+\s+){0,3}?(?:tower|stack|pile))\s+"
                     r"(?:(?:one|a\s+block|one\s+block|a\s+bit|a\s+level|one\s+level)\s+)?(?:taller|higher|bigger|up|off)\s+"
                     r"(?:with|using|by\s+adding)\s+(?P<obj>(?:the|that|this|a|an)\s+.+?)(?:\s+on\s+top)?$")


# "the red block goes behind the mug", "X should go on top of the tower", "X needs to go two spaces left"
_GOES = re.compile(rf"^(?:(?:ok|okay|so|now|right|well)[\s,]+)*(?P<obj>(?:the|that|this)\s+.+?)(?<!\bthat)(?<!\bwhich)\s+(?:goes|should\s+go|needs\s+to\s+go|"
                   rf"has\s+to\s+go|must\s+go|is\s+to\s+go|will\s+go|belongs|wants\s+to\s+go|ought\s+to\s+go)\s+(?P<place>{_PLACE}.*)$")
# "one closer to me", "two further left": a count of spaces said without the unit
_BARE_COUNT = re.compile(r"\b(?P<n>one|two|three)\s+(?=(?:further|farther|closer|nearer|more)\s)")


# A carrying verb with the goal it carries to: "bring the red block to the front", "take X into the bowl", "pull X
# toward me", "get X onto the tower". Said with a place it is a move; "take the block next to the mug" (no goal
# word after the object) and "take the block to the left of the mug" (where it stands) still pick, as does a bare
# side with a break or the line it stands in after it ("the second one to the right in the back row", "the green
# cube to the left; i mean your left"): that side says which one, as "the block to the left" does.
_GOAL = (r"(?P<place>(?:(?:over|back|across|down|up|right|just|all\s+the\s+way)\s+)*(?:(?:to|into|onto)\s+(?!(?:me|you)\b)|towards?\s+)"
         r"(?!(?:the\s+|my\s+|your\s+)?(?:far\s+|very\s+)?(?:left|right|front|back|rear|near|side)(?:\s+(?:of\b(?!\s+the\s+table)|side\b)|"
         r"\s*[;:,.!?(]|\s+-|\s+(?:in|on|at|among|within)\s+(?:the|my|your|this|that)\b|$))"
         r"(?!the\s+(?:one|ones)\b).+)")
_CARRY = re.compile(rf"^(?P<verb>bring|take|carry|get|pull|haul|ferry)\s+(?P<obj>(?:the|that|this|a|an|label_\w+)\s+[^,]+?)\s+{_GOAL}$")
# "take the cup towards you" and "the one toward me" say where it stands: only a verb that carries says where it goes
_TOWARD = re.compile(r"^(?:(?:over|back|across|down|up|right|just|all\s+the\s+way)\s+)*towards?\b")
_CARRIES = {"bring", "carry", "pull", "haul", "ferry"}
# The same said with no verb at all: "yellow block to the middle", "the red one into the bowl", "orange cube onto
# the tower" (a description would say "in" or "on", and "the block to the left" keeps its words).
_NOUN = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_VERBLESS = re.compile(rf"^(?P<obj>(?:(?:the|that|this|a|an)\s+)?(?:[\w-]+\s+){{0,3}}?(?:{_NOUN}))\s+{_GOAL}$")
# words that close a description of where the object is: "the block next to ...", "the cube closest to ..."
_DESCRIBING_END = {"next", "close", "closer", "closest", "near", "nearer", "nearest", "due", "and", "then"}


# The object said first and the command after it with no comma, as dictation writes it: "the mug that's not white
# put it in the bowl", "number 4 from the left stack it on the tower" -> "put the mug that's not white in the bowl"
_SAID_FIRST = re.compile(rf"^(?P<obj>(?:(?:the|that|this|a|an|number|no|box|block|label_\w+)\s+|(?=(?:{lx.alternation(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS))})\s))"
                         rf"[^,;:.?!]+?)\s+(?P<verb>{_VERBS})\s+"
                         r"(?P<pro>it|that|this|that\s+one|this\s+one)\s+(?:down\s+|over\s+|back\s+)?(?P<place>\S.*)$")


_BEFORE_A_NOUN = {"the", "a", "an", "that", "this", "its", "my", *lx.COLOR_WORDS, *lx.SIZE_WORDS, *lx.EXTENT_WORDS}
_SETS_UP = re.compile(r"\b(?:has|have|had|got|it|its)\b")  # "the mug has a block behind it put it ...": antecedents.py's


def _said_first(text: str) -> str | None:
    """'VERB X PLACE' for 'X VERB it PLACE' (no verb in X, which a clause before the command would have), else None."""
    m = _SAID_FIRST.match(text)
    if m is not None and m["verb"] in lx.CONTAINER_WORDS and (m["pro"] != "it" or m["obj"].split()[-1] in _BEFORE_A_NOUN):
        return None  # "the block in the stack that is ...", "the tall stack it sits on": "stack" is the noun there
    if m is None or any(ACTION_WORDS.get(w) for w in m["obj"].split()) or _SETS_UP.search(m["obj"]) \
            or m["obj"].split()[-1] in ("and", "then", "so", "or") or m["place"].strip() in ("there", "here", "down"):
        return None
    return f"{m['verb']} {m['obj']} {m['place']}"


def _carried(text: str) -> str | None:
    """'put X <goal>' for a move said with a carrying verb or with no verb, else None."""
    m, words = _CARRY.match(text), text.split()
    if m is None and words and words[0] not in ACTION_WORDS:  # an empty line has no verb to look at
        m = _VERBLESS.match(text)
    if m is not None and _TOWARD.match(m["place"]) and m.groupdict().get("verb") not in _CARRIES:
        return None
    if m is None or m["obj"].split()[-1] in _DESCRIBING_END or " and " in m["obj"] or _TO_THING.match(m["place"]) \
            or _RANKS.search(m["obj"]) or _TO_SOMEONE.match(m["place"]):
        return None
    return f"put {m['obj']} {m['place']}"


# "take the can that is farthest to your left", "the block closest to you - to the robot": where it stands
_RANKS = re.compile(r"\b(?:\w+est|\w+most|next|close|closer|near|nearer|far|farther|further)$|\b(?:\w+est|next|close)\s+to\b")
_TO_SOMEONE = re.compile(r"^(?:(?:over|back|across|down|up|right|just)\s+)*to\s+(?:the\s+)?(?:robot|you|u|me|your|my)\b")
# "carry X to the tower" is onto it, "bring X to the bowl" into it: grounders/adcg/relative.py reads a thing as the goal
_THING = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS))
_TO_THING = re.compile(rf"^(?:(?:over|back|across|down|up|right|just)\s+)*to\s+(?:the|that|this|a|an|my)\s+(?:[\w-]+\s+){{0,3}}?(?:{_THING})$")


def _unhedged(text: str) -> str:
    """The request without its hedges, where a place verb follows them; else `text`."""
    cut = _HEDGE_OPEN.sub("", text)
    if cut == text:
        return text
    return _HEDGE_CLOSE.sub("", cut) or text


def command(text: str) -> tuple[str, tuple[str, ...]]:
    """(the plain command, notes) for a wrapped, place-first or softened move; `text` unchanged otherwise
    (a description that softens a place, "the block a little to the left", keeps its words)."""
    notes: list[str] = []
    said = text
    text = _unhedged(text)
    m = _WRAPPED_GERUND.match(text)
    if m:
        text = f"{_GERUNDS[m['verb']]} {m['rest']}"
    else:
        m = _WANTED.match(text) or _TOPIC.match(text)
        if m and (m.re is _TOPIC or m["part"] or _LETS.match(text) or _MOTION.match(m["place"])):
            text = f"put {m['obj'].strip(' ,')} {m['place']}"
    m = _GOES.match(text)
    if m:
        text = f"put {m['obj']} {m['place']}"
    text = _extended(text) or _TO_EXTEND.sub(r"\1", text)
    text = _carried(text) or _said_first(text) or text
    if text != said:
        notes.append("read the request as the move it asks for")
    m = _FRONTED.match(text)
    if m and not ACTION_WORDS.get(text.split()[0]) == "place":
        text = f"{m['verb']} {m['obj']} {m['place']}"
        notes.append("read the place said first")
    if not _placing(text):  # a description ("the block a little to the left") keeps its words
        return text, tuple(notes)
    text = _BARE_COUNT.sub(lambda c: f"{c['n']} space ", text)
    text = _SO_ITS.sub("so it's ", text)  # "so its right of the green one": a texter's it's
    soft = _SOFT_PLACE.sub(" ", text)
    if soft != text:
        text = " ".join(soft.split())
        notes.append("'a little' beside a landmark is the careful spot beside it")
    beside = _LANDMARKED.search(text)  # "behind the red block and a little to the left": the spot behind it, near enough
    soft = _SOFT_STEP.sub("" if beside else lambda s: f" {SMALL_STEP} {_plain_dir(s['dir'])}", text)
    if soft != text:
        text = " ".join(soft.split())
        notes.append(f"'a little' is a small distance ({SMALL_STEP})")
    return text, tuple(notes)


_OPENING = {"please", "pls", "could", "can", "would", "will", "you", "now", "ok", "okay", "robot", "hey", "kindly", "then", "just"}
_TAKE_AND = re.compile(r"\b(?:take|grab|pick|get|lift|fetch|grasp)\s.+?\sand\s+(?:then\s+)?(?P<verb>\w+)\s+(?:it|that|this)\b")


def _placing(text: str) -> bool:
    """A place command: a place verb first (after a polite opening), or "take X and put it ..."."""
    words = [w.strip(",.?!") for w in text.split()]
    lead = next((w for w in words if w not in _OPENING), None)
    if lead is not None and ACTION_WORDS.get(lead) == "place":
        return True
    took = _TAKE_AND.search(text)
    return bool(took) and ACTION_WORDS.get(took["verb"]) == "place"


def _plain_dir(words: str) -> str:
    words = re.sub(r"^over\s+", "", words)
    return re.sub(r"^to\s+my\s+", "to the ", words)


__all__ = ["command", "SMALL_STEP"]
