"""The destination words of a move that the grammar does not read, split off the instruction.

People give moves as "move X two spaces right of the one in the corner", "slide it one block
toward me", "put it 5 cm left of the mug", "set it a block's width from the bowl", "put it at the
far end of the row", "place it diagonally behind the tower, corners touching", "put it in the back
left corner", "move it to the middle of the table", "put it near me", "put the block at the end
of the row on top of the red one" (the object described by a place of its own). Each `split_*` takes
normalized text (grounders/normalize.py) that starts with a place verb and returns a frozen record:
the instruction without its destination (`head`) and what the destination words say; or None.
The grounder (grounders/adcg/grounder.py) grounds the head and the landmark with its own search, and
grounders/adcg/destinations.py turns the record into a point. `take_and` first reads "take X and
put it ..." as "put X ...", so the same splits apply.

Not read here: "under" (putting X under Y means lifting Y first; `split_under` finds it so the
grounder can say so), and a destination inside a negation (grounders/adcg/negation.py).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grounders import lexicon as lx

_COUNT = {**{w: float(n) for w, n in lx.NUMBER_WORDS.items() if w not in ("both", "pair")}, **lx.DISTANCE_COUNTS}
_COUNTS = lx.alternation(c.replace(" ", r"\s+") for c in _COUNT)
_UNIT_WORDS = {**{u: ("steps", v) for u, v in lx.DISTANCE_UNITS.items()},
               **{u: ("metres", v) for u, v in lx.DISTANCE_METRES.items()}}
_UNITS = lx.alternation(re.escape(u).replace(r"\ ", r"\s+") for u in _UNIT_WORDS)
# Beside the lexicon's: the forms the normalizer leaves of "more to the left" ("on the left"), and learners' "at right".
_DIRECTIONS = {**lx.DISTANCE_DIRECTIONS, "on the left": "left", "on the right": "right", "at left": "left",
               "at right": "right", "at the left": "left", "at the right": "right", "to left": "left", "to right": "right",
               "close to me": "front", "near me": "front", "nearer to me": "front"}
_DIRS = lx.alternation(re.escape(d).replace(r"\ ", r"\s+") for d in _DIRECTIONS)
_HEDGE = r"(?:(?:about|around|roughly|approximately|maybe|exactly|just|only)\s+)?"
# "2 block widths right of where it is now", "of its current spot": from the moved object itself
_HERE = r"(?:where\s+(?:it|they)(?:'s|\s+is|\s+are|\s+stands|\s+sits)(?:\s+now)?|(?:its|it's)\s+(?:current|present)\s+(?:spot|place|position))"
_SO_IT = r"(?:so\s+(?:that\s+)?(?:it|they)(?:'s|\s+sits|\s+is|\s+lies|\s+ends\s+up|\s+stands|\s+goes)\s+)?"
# "two spaces", "5 cm", "5cm", "a block's width", "a couple of blocks"
_AMOUNT = rf"(?:(?P<n>\d+(?:\.\d+)?)\s*|(?P<w>{_COUNTS})\s+)(?P<unit>{_UNITS})"
_NOUN = lx.alternation({*lx.KIND_WORDS, *lx.GENERIC_NOUNS, *lx.CONTAINER_WORDS})
_COLOUR = lx.alternation(lx.COLOR_WORDS)
# A landmark with its article, or said bare as people type it ("right of red block", "left of blue")
_LANDMARK = (rf"(?P<landmark>(?:the|a|an|that|this|it|my|your|box|block|number|label_\w+)\b.*|"
             rf"(?:(?:\w+\s+){{0,2}}(?:{_NOUN})|(?:{_COLOUR}))(?:\s+(?:one|{_NOUN}))?)")
_PATTERN = re.compile(
    rf"^(?P<head>.+?)\s+{_SO_IT}{_HEDGE}{_AMOUNT}\s+"
    rf"(?:(?:further|farther|far|more|over)\s+){{0,2}}(?P<dir>{_DIRS})(?:\s+(?:of|from)?\s*(?:{_HERE}|{_LANDMARK}))?$")
# "a block's width from the bowl", "5 cm away from the mug": a distance with no side named.
_FROM = re.compile(rf"^(?P<head>.+?)\s+{_SO_IT}{_HEDGE}{_AMOUNT}\s+"
                   rf"(?:away\s+)?from\s+{_LANDMARK}$")
# "move it left by two spaces", "slide the cube to the right 5 cm"
_DIR_FIRST = re.compile(rf"^(?P<head>.+?)\s+(?:over\s+)?(?P<dir>{_DIRS})\s+(?:by\s+)?{_HEDGE}{_AMOUNT}$")
_TAKE_AND = re.compile(r"^(?:take|grab|pick\s+up|pick|get|lift|fetch|grasp)\s+(?P<obj>.+?)\s+(?:up\s+)?(?:,\s*)?and\s+"
                       r"(?:then\s+)?(?P<verb>\w+)\s+(?:it|that|this|that\s+one|this\s+one)\s+(?P<rest>.+)$")


def take_and(text: str) -> str:
    """'take the red block and put it two spaces left' -> 'put the red block two spaces left'; else `text`."""
    m = _TAKE_AND.match(text)
    if m and lx.ACTION_WORDS.get(m["verb"]) == "place":
        return f"{m['verb']} {m['obj']} {m['rest']}"
    return text


def _is_place(text: str) -> bool:
    words = text.split()
    return bool(words) and lx.ACTION_WORDS.get(words[0]) == "place"


@dataclass(frozen=True)
class Stepped:
    head: str  # the instruction without the distance ("move the block at the far left")
    steps: float  # in slots (space.MOVE_STEP each); 0 when `metres` says the distance
    direction: str | None  # left / right / front / back in the user's frame; None: toward the moved object
    landmark: str | None  # the landmark's words, or None: from the moved object itself
    phrase: str  # the distance phrase as said, for notes
    metres: float | None = None  # a measured distance ("5 cm", "a block's width"), from the landmark's side
    pitch: float | None = None  # metres a step is, where the unit names a block ("two block lengths"); None: the moved object's width


BLOCK_PITCH = 0.05  # metres: "a block", "a block length" said of a move is a block's length, whatever is moved
_BLOCK_UNITS = {"block", "blocks", "block length", "block lengths", "cube", "cubes"}


def _count(n: str) -> float:
    return float(n) if n[0].isdigit() else _COUNT.get(" ".join(n.split()), 1.0)


def split(text: str) -> Stepped | None:
    """The distance phrase of a place instruction as a `Stepped`, or None."""
    if not _is_place(text):
        return None
    m = _PATTERN.match(text) or _FROM.match(text) or _DIR_FIRST.match(text)
    if not m:
        return None
    kind, per = _UNIT_WORDS[" ".join(m["unit"].split())]
    amount = _count(m["n"] or m["w"]) * per
    groups = m.groupdict()
    direction = _DIRECTIONS[" ".join(groups["dir"].split())] if groups.get("dir") else None
    landmark = groups.get("landmark")
    if groups.get("dir") == "away" and landmark not in (None, "it", "me"):  # "5 cm away from the mug": no side named
        direction = None
    if landmark in ("it", None):
        landmark = None
    if direction is None and landmark is None:
        return None
    start = min(m.start(k) for k in ("n", "w", "dir") if groups.get(k))
    if kind == "metres":
        return Stepped(m["head"], 0.0, direction, landmark, text[start:], metres=amount)
    unit = " ".join(m["unit"].split())
    return Stepped(m["head"], amount, direction, landmark, text[start:], pitch=BLOCK_PITCH if unit in _BLOCK_UNITS else None)


# "the far right end" and "the very left end" are the right and left ends: "far" there is a degree
# the last end named is the place ("move the block at the left end of the row against the right end of that row")
_END = re.compile(r"^(?P<head>.+)\s+(?:at|on|to|onto|by|against|up\s+against)\s+(?:the\s+)?(?P<which>(?:(?:far|very|extreme)[\s-]+(?=(?:left|right)))?"
                  r"(?:far|near|other|left|right|front|back|top|bottom|leftmost|rightmost)(?:[\s-]*hand)?\s+)?end\s+of\s+(?P<line>.+)$")


# "the right end of that same row" / "of its own row": the line the moved object's words named
_SAME_LINE = re.compile(r"^(?:(?:that|the|this)\s+(?:same|very\s+same)|its(?:\s+own)?|that)\s+(?P<noun>row|line|column)$")
_HEAD_LINE = re.compile(r"\bthe\s+(?:[\w-]+\s+){0,2}?(?P<noun>row|line|column)\b")
_LATER_PLACE = re.compile(r"\b(?:on\s+top\s+of|onto|next\s+to|beside|behind|in\s+front\s+of|between|into)\b")


@dataclass(frozen=True)
class AtEnd:
    head: str  # the instruction without the destination ("put the green block")
    which: str | None  # left / right / front / back / other, or None for an end not named
    line: str  # the structure's words ("the row")


def split_end(text: str) -> AtEnd | None:
    """'put X at the far end of the row' as an `AtEnd`, or None."""
    if not _is_place(text):
        return None
    m = _END.match(text)
    if not m:
        return None
    if _LATER_PLACE.search(m["line"]):  # "at the left end of the row on top of the 10": the end is the object's
        return None
    same = _SAME_LINE.match(m["line"])
    named = _HEAD_LINE.search(m["head"]) if same else None
    if named is not None and lx.CONTAINER_WORDS.get(named["noun"]) == lx.CONTAINER_WORDS.get(same["noun"]):
        m = _END.match(f"{m['head']} at the {m['which'] or ''} end of {named[0]}")  # "... of the short row ... of that same row"
    which = re.split(r"[\s-]+", m["which"].strip())[-2 if "hand" in m["which"] else -1] if m["which"] else None
    line = m["line"]
    said = _END_AFTER.match(line) if which is None else None
    if said is not None and _along(said["line"], said["way"]):  # "the end of the column nearest me": its near end
        return AtEnd(m["head"], _end_way(said["way"]), said["line"])
    return AtEnd(m["head"], lx.LINE_END_WORDS.get(which) if which else None, line)


# "the end of the column nearest me", "the end of the row on the left": the end, named after the line
_END_AFTER = re.compile(r"^(?P<line>.+?)\s+(?:that(?:'s|\s+is)\s+)?(?P<way>(?:nearest|closest|nearer|closer|close)(?:\s+to)?\s+me|near\s+me|"
                        r"(?:farthest|furthest|farther|further)\s+(?:away\s+)?from\s+me|away\s+from\s+me|"
                        r"(?:on|at|to)\s+(?:the|my)\s+(?:left|right)(?:\s+(?:hand\s+)?side)?)$")


def _end_way(way: str) -> str:
    side = re.search(r"\b(left|right)\b", way)
    if side:
        return side[1]
    return "back" if re.match(r"(?:farthest|furthest|farther|further|away)\b", way) else "front"


def _along(line: str, way: str) -> bool:
    """Whether `way` runs along the line, so that it names an end, not which line: near and far along a
    column, left and right along a row ("the row on the left" among rows is which row)."""
    noun = next((w for w in reversed(line.split()) if lx.CONTAINER_WORDS.get(w) in ("row", "column")), None)
    kind = lx.CONTAINER_WORDS.get(noun) if noun else None
    sideways = bool(re.search(r"\b(?:left|right)\b", way))
    return (kind == "row" and sideways) or (kind == "column" and not sideways)


_SIDE = r"(?:to\s+the\s+|on\s+the\s+)?(?P<{}>left|right)"
_DEPTH = r"(?P<{}>behind|in\s+front|in\s+back)"
_DIAGONAL = re.compile(
    rf"^(?P<head>.+?)\s+{_SO_IT}diagonally\s+(?:(?:{_DEPTH.format('d1')})(?:\s+of)?(?:\s+and)?(?:\s+{_SIDE.format('s1')})?"
    rf"|(?:{_SIDE.format('s2')})(?:\s+of)?(?:\s+and)?(?:\s+{_DEPTH.format('d2')})?|(?:across\s+)?from|to|next\s+to|beside|off)"
    rf"(?:\s+of)?\s+(?P<landmark>.+?)(?P<touch>\s*,?\s*(?:with\s+(?:the|their|its)\s+)?corners?\s+(?:touching|to\s+corner)"
    rf"|\s*,?\s*touching\s+(?:at\s+)?(?:the|a)\s+corners?)?$")


@dataclass(frozen=True)
class Diagonal:
    head: str
    depth: str | None  # front / back in the user's frame, or None: the side toward the moved object
    side: str | None  # left / right, or None: the side toward the moved object
    landmark: str
    touching: bool  # "corners touching": no gap at the corner


# The corner named as one word pair ("front right", "back-left", "right and behind") and a landmark's corner
# said as a place: "at the front right corner of the red block", "diagonal to X, front right", "so it touches X's
# back left corner", "diagonally front-right of X", "in front of X and to the right, diagonally".
_PAIR = (r"(?:(?P<d>front|back|near|far|rear)[\s-]*(?:and\s+)?(?:to\s+the\s+)?(?P<s>left|right)"
         r"|(?P<s2>left|right)[\s-]*(?:and\s+)?(?P<d2>front|back|near|far|rear|behind|in\s+front))")
_TOUCH = r"(?P<touch>\s*,?\s*(?:with\s+(?:the|their|its)\s+)?corners?\s+(?:touching|to\s+corner)|\s*,?\s*touching(?:\s+(?:at\s+)?(?:the|a)\s+corners?)?)?"
_AT = r"(?:(?:right|just|up)\s+)?(?:at|to|on|by|against|off|onto|next\s+to|touching)\s+"
_NOT_TABLE = rf"(?!(?:the\s+)?(?:table|workspace|{lx.alternation(lx.LAYOUT_NOUNS)})\b)"  # those corners are the table's
_CORNER_FORMS = (
    re.compile(rf"^(?P<head>.+?)\s+{_SO_IT}{_AT}the\s+{_PAIR}\s+corner\s+of\s+{_NOT_TABLE}(?P<landmark>(?:the|that|this|label_\w+)\s+.+?){_TOUCH}$"),
    re.compile(rf"^(?P<head>.+?)\s+(?:so\s+(?:that\s+)?it\s+(?:touches|sits\s+(?:at|against|off))\s+|{_AT})"
               rf"(?P<landmark>(?:the|that|this|label_\w+)\s+.+?)'s\s+{_PAIR}\s+corner{_TOUCH}$"),
    re.compile(rf"^(?P<head>.+?)\s+{_SO_IT}diagonal(?:ly)?\s+(?:to|from|of|with|off)\s+(?P<landmark>.+?)\s*,?\s+"
               rf"(?:(?:on|at|to|off)\s+(?:the|its)\s+)?{_PAIR}(?:\s+(?:corner|side|of\s+it))?{_TOUCH}$"),
    re.compile(rf"^(?P<head>.+?)\s+{_SO_IT}diagonally\s+(?:to\s+the\s+)?{_PAIR}\s+(?:of|from)\s+(?P<landmark>.+?){_TOUCH}$"),
)
_THEN_DIAGONALLY = re.compile(r"^(?P<head>.+?)\s+(?P<rel>in\s+front\s+of|behind|in\s+back\s+of)\s+(?P<landmark>.+?)\s+and\s+"
                              r"(?:to\s+the\s+|on\s+the\s+|to\s+its\s+)?(?P<s>left|right)(?:\s+of\s+it)?\s*,?\s+diagonally" + _TOUCH + "$")
_DEPTH_OF = {"front": "front", "near": "front", "in front": "front", "back": "back", "far": "back", "rear": "back", "behind": "back"}


def _corner_form(text: str) -> Diagonal | None:
    """A landmark's corner said as a place (`_CORNER_FORMS`, `_THEN_DIAGONALLY`) as a `Diagonal`, or None."""
    m = _THEN_DIAGONALLY.match(text)
    if m:
        depth = "front" if m["rel"].startswith("in front") else "back"
        return Diagonal(m["head"], depth, m["s"], m["landmark"].strip(), m["touch"] is not None)
    for k, form in enumerate(_CORNER_FORMS):
        m = form.match(text)
        if m:
            depth = _DEPTH_OF[" ".join((m["d"] or m["d2"]).split())]
            touching = m["touch"] is not None or k < 2  # set at its corner: corner to corner
            return Diagonal(m["head"], depth, m["s"] or m["s2"], m["landmark"].strip(), touching)
    return None


def split_diagonal(text: str) -> Diagonal | None:
    """'place it diagonally behind the tower, corners touching' as a `Diagonal`, or None."""
    if not _is_place(text):
        return None
    m = _DIAGONAL.match(text)
    if not m:
        return _corner_form(text)
    depth_word = m["d1"] or m["d2"]
    depth = None if depth_word is None else "back" if depth_word.split()[-1] in ("behind", "back") else "front"
    return Diagonal(m["head"], depth, m["s1"] or m["s2"], m["landmark"].strip(), m["touch"] is not None)


# Table regions people name that the grammar does not: corners, "... of the table", the user's side.
_DEPTH_WORD = r"far|near|back|front|top|bottom|upper|lower|rear"
_CORNER = re.compile(rf"^(?:(?P<d1>{_DEPTH_WORD})[\s-]*(?P<s1>left|right)|(?P<s2>left|right)[\s-]*(?P<d2>{_DEPTH_WORD}))"
                     r"(?:[\s-]*hand)?\s+corner(?:\s+of\s+the\s+(?:table|workspace))?$")
# "the corner at the back on the left", "the left corner at the far side"
_CORNER_AFTER = re.compile(rf"^corner\s+(?:at|in|on)\s+the\s+(?P<d>{_DEPTH_WORD})(?:\s+side)?\s+(?:on\s+the\s+|to\s+the\s+|and\s+)?(?P<s>left|right)"
                           r"(?:\s+side)?(?:\s+of\s+the\s+(?:table|workspace))?$")
_OF_TABLE = re.compile(rf"^(?:(?:very|far)\s+)?(?P<r>left|right|{_DEPTH_WORD}|middle|centre|center)(?:[\s-]*hand)?"
                       r"(?:\s+(?:side|edge|end|half|part|area))?\s+of\s+the\s+(?:table|workspace)$")
# "toward the front edge", "over to the left side" (the table's words left out before this reads it)
_EDGE = re.compile(rf"^(?P<r>left|right|{_DEPTH_WORD})(?:[\s-]*hand)?\s+(?:edge|side)$")
_MIDDLE = re.compile(r"^(?:very\s+|exact\s+)?(?:middle|centre|center)(?:\s+of\s+(?:the\s+)?(?:table|workspace|everything))?$")
_TOWARD_USER = re.compile(r"^(?:(?:near|close\s+to|closer\s+to|next\s+to|by|toward|towards|in\s+front\s+of)\s+me|my\s+side"
                          r"|the\s+(?:side|edge)\s+(?:nearest|closest)\s+(?:to\s+)?me|(?:near|my)\s+(?:side|edge))"
                          r"(?:\s+of\s+the\s+table)?$")
_AWAY = re.compile(r"^(?:(?:away\s+from|far\s+from|farther\s+from|further\s+from)\s+me|(?:toward|towards|near|close\s+to)"
                   r"\s+(?:you|the\s+robot)|your\s+side|the\s+(?:far|robot's)\s+(?:side|edge))(?:\s+of\s+the\s+table)?$")
_PREPOSITION = re.compile(r"^(?:all\s+the\s+way\s+)?(?:over\s+)?(?:in|on|to|at|into|onto|up\s+to|down\s+to|over|toward|towards)\s+(?:the\s+)?")
# A head that already names a destination ("put it on the block in the corner"): the region is the landmark's.
_HEAD_DESTINATION = re.compile(r"\b(?:on|onto|upon|atop|next\s+to|beside|between|behind|near|by|left\s+of|right\s+of|"
                               r"in\s+front\s+of|close\s+to|under|into|inside|in\s+(?:the|that|this|a)\s+(?:[\w-]+\s+){0,3}?bowls?)\b")
# where the object stands, said in its description ("the end block on the right of the row"): no destination
_SIDE_SAID = re.compile(r"\b(?:on|at|in)\s+the\s+(?:(?:far|very|extreme)\s+)?(?:left|right|front|back)(?:[\s-]+hand)?(?:\s+(?:end|side))?\b")
_DEPTHS = {"far": "back", "back": "back", "top": "back", "upper": "back", "rear": "back",
           "near": "front", "front": "front", "bottom": "front", "lower": "front"}


@dataclass(frozen=True)
class Region:
    head: str
    depth: str | None  # front / back in the user's frame
    side: str | None  # left / right; both None: the middle of the table
    phrase: str
    keep_side: bool = False  # "toward me": the object keeps its left-right place, only comes nearer


def _region_of(place: str) -> tuple[str | None, str | None, bool] | None:
    m = _CORNER.match(place)
    if m:
        return _DEPTHS[m["d1"] or m["d2"]], m["s1"] or m["s2"], False
    m = _CORNER_AFTER.match(place)
    if m:
        return _DEPTHS[m["d"]], m["s"], False
    m = _OF_TABLE.match(place)
    if m:
        r = m["r"]
        return (_DEPTHS[r], None, False) if r in _DEPTHS else (None, r, False) if r in ("left", "right") else (None, None, False)
    m = _EDGE.match(place)
    if m:
        r = m["r"]
        return (_DEPTHS[r], None, False) if r in _DEPTHS else (None, r, False)
    if _MIDDLE.match(place) and "of" in place.split():
        return None, None, False
    if _TOWARD_USER.match(place):
        return "front", None, place.split()[0] in ("toward", "towards", "closer")
    if _AWAY.match(place):
        return "back", None, place.split()[0] in ("away", "farther", "further", "toward", "towards")
    return None


def split_region(text: str) -> Region | None:
    """'put X in the back left corner', '... in the middle of the table', '... near me' as a `Region`, or None.

    Plain regions ("on the left", "in the middle") are the grammar's; only the forms above come here."""
    if not _is_place(text):
        return None
    words = text.split()
    for cut in range(2, len(words)):  # the longest tail that is a region, after the object's words
        head, tail = " ".join(words[:cut]), " ".join(words[cut:])
        for candidate in dict.fromkeys((_PREPOSITION.sub("", tail), tail)):
            got = _region_of(candidate)
            if got is None:
                continue
            if _HEAD_DESTINATION.search(_SIDE_SAID.sub(" ", " ".join(words[1:cut]))):
                return None
            depth, side, keep = got
            return Region(re.sub(r"\s+(?:down|over)$", "", head), depth, side, tail, keep)
    return None


# "put the block on the left end of the row on top of the red one": the last "on top of" is the place,
# the relation before it describes the object.
_ONTO = re.compile(r"^(?P<head>\w+\s+.+?)\s+(?:on\s+top\s+of|onto|up\s+onto|on\s+to)\s+(?P<landmark>(?:the|a|that|this|label_\w+)\s+"
                   r"(?:(?!\b(?:on\s+top\s+of|onto|on\s+to)\b).)+)$")
_DESCRIBING = re.compile(r"\b(?:on|in|at|of|from|near|next\s+to|beside|behind|left|right|front|by|off)\b")


@dataclass(frozen=True)
class Onto:
    head: str  # the instruction up to the place ("put the block on the left end of the row")
    landmark: str  # what it goes on top of ("the red one")


def split_onto(text: str) -> Onto | None:
    """'put X <relation> Y on top of Z' (the object described by a place of its own) as an `Onto`, or None."""
    if not _is_place(text):
        return None
    m = _ONTO.match(text)
    if not m or not _DESCRIBING.search(m["head"].split(" ", 1)[1]):
        return None
    return Onto(m["head"], m["landmark"])


# "put X in the gap in the row", "into the empty spot of the blue line", "in the row's gap", "fill the hole in the
# row with X", "put X where the row has a gap": the room between the two members either side of the line's gap.
# A spot or space needs its adjective ("the empty spot"): "the space between X and Y" is between's.
_HOLE = r"(?:(?:empty|open|free|missing|vacant|blank)\s+(?:gap|hole|spot|space|slot|place|position)|gap|hole|opening|break)"
_GAP_LINE = r"(?P<line>(?:the|that|this)\s+(?:(?!\bbetween\b)[\w-]+\s+){0,4}?(?:row|line|column|file)(?:\s+of\s+[\w\s-]+?)?)"
_GAP_FORMS = (
    re.compile(rf"^(?P<head>\w+\s+.+?)\s+(?:right\s+|back\s+|down\s+)?(?:in|into|inside|in\s+to|to|at)\s+(?:the|that)\s+{_HOLE}"
               rf"(?:\s+(?:in|of|along|within|on)\s+{_GAP_LINE})?$"),
    re.compile(rf"^(?P<head>\w+\s+.+?)\s+(?:right\s+)?(?:in|into|to)\s+{_GAP_LINE}'s\s+{_HOLE}$"),
    re.compile(rf"^(?P<head>\w+\s+.+?)\s+where\s+{_GAP_LINE}\s+has\s+(?:a|an|its|the)\s+{_HOLE}$"),
)
_FILL = re.compile(rf"^(?:fill|plug|fill\s+in|plug\s+up|fill\s+up)\s+(?:the|that)\s+{_HOLE}(?:\s+(?:in|of|along)\s+{_GAP_LINE})?"
                   rf"\s+(?:with|using)\s+(?P<obj>(?:the|that|this|a|an)\s+.+)$")


@dataclass(frozen=True)
class InGap:
    head: str  # the instruction without the destination ("put the yellow block")
    line: str | None  # the line's words ("the blue row"), or None: the one gap the table has


def split_gap(text: str) -> InGap | None:
    """'put X in the gap in the row' (or 'fill the gap in the row with X') as an `InGap`, or None."""
    m = _FILL.match(text)
    if m:
        return InGap(f"put {m['obj']}", m["line"])
    if not _is_place(text):
        return None
    for form in _GAP_FORMS:
        m = form.match(text)
        if m:
            return InGap(m["head"], m.groupdict().get("line"))
    return None


def split_onto_any(text: str) -> Onto | None:
    """'put X on top of Y' (or onto / on Y) as an `Onto` whatever X's words: the grounder reads X and Y apart
    when the plain parse cannot tell the place (a loner or counting word in Y's description), or None."""
    if not _is_place(text):
        return None
    m = _ONTO.match(text) or _ON.match(text)
    return Onto(m["head"], m["landmark"]) if m else None


_ON = re.compile(r"^(?P<head>\w+\s+(?:the|that|this|a|an|label_\w+)\s+(?:(?!\bon\b).)+?)\s+on\s+(?P<landmark>(?:the|a|that|this|label_\w+)\s+.+)$")


_UNDER = re.compile(r"^(?P<head>.+?)\s+(?:under|underneath|beneath|below)\s+(?P<landmark>.+)$")


def split_under(text: str) -> str | None:
    """The landmark's words of 'put X under Y' (which this robot cannot do), or None."""
    m = _UNDER.match(text) if _is_place(text) else None
    return m["landmark"] if m else None


def under_head(text: str) -> str:
    """The words before the 'under' (or 'below', 'beneath') of a move `split_under` reads; `text` otherwise."""
    m = _UNDER.match(text) if _is_place(text) else None
    return m["head"] if m else text


__all__ = ["Onto", "split_onto", "Stepped", "split", "AtEnd", "split_end", "Diagonal", "split_diagonal", "Region", "split_region",
           "split_under", "under_head", "take_and", "InGap", "split_gap", "split_onto_any"]
