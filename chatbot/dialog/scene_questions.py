"""Questions about the table that move nothing: "how many ducks are there?", "is there a red
block?", "what are you holding?".

`inventory` and `look` say what is on the table ("what do you see"); `answer(cmd, scene, held)` reads the object words with the clarifier's claim reader (kinds,
colours, sizes; words, never substrings) and counts the objects that have them; with a `ground`
function it reads relations to a landmark or a structure ("how many blocks are in the left tower?")
and parts of the table ("how many cans are on the right side?").
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable

from chatbot.clarify.claims import read_claims
from chatbot.dialog import actions
from chatbot.dialog.intent import Command
from grounders.labels import mark_labels
from grounders.lexicon import PLACE_REGIONS
from world import space
from world.checks import reach_problem, standing_on
from world.frames import user_coords
from world.scene import Scene, SceneObject

KINDS = ("count", "exists", "holding", "what")
# "how many blocks are left of the blue block": the object words, a relation, the landmark words
_REL = re.compile(r"^(?P<obj>.*?)\s*\b(?:(?:are|is)\s+)?(?:(?:still|now|sitting|standing|lying|stacked|left|stay|stays|remain|remaining|sit|sits|kept)\s+)*"
                  r"(?P<rel>on\s+top\s+of|on\s+the\s+left\s+of|on\s+the\s+right\s+of|in\s+front\s+of|on|in|inside|under|underneath|beneath|below|above|to\s+the\s+left\s+of|"
                  r"left\s+of|on\s+the\s+left\s+of|to\s+the\s+right\s+of|right\s+of|on\s+the\s+right\s+of|"
                  r"in\s+front\s+of|behind|next\s+to|beside|near|closest\s+to|nearest\s+to|nearest|closest|"
                  r"farthest\s+from|furthest\s+from)\s+(?P<landmark>.+?)(?:\s+(?:now|still|itself|at\s+the\s+moment|"
                  r"at\s+this\s+point|right\s+now))*(?P<aside>\s*,\s*(?:not|counting|including|excluding)\b.*)?$", re.I)
_ON_TABLE_ITSELF = re.compile(r"\b(?:still|left|remaining)\b.*\bon\s+the\s+table\b|\bon\s+the\s+table\s+(?:itself|now)\b|"
                              r"\bon\s+the\s+table\b.*\bnot\s+(?:in|on)\b", re.I)
_STRUCTURE_WORDS = re.compile(r"\b(?:row|column|line|tower|stack|pile|group|cluster)\b")
_TALL = re.compile(r"^(?P<obj>\w+)\s+(?:tall|high)\s+(?:is|are)\s+(?P<landmark>.+?)(?:\s+(?:now|still))?$", re.I)
_REL_NAMES = {"on top of": "on", "on": "on", "in": "on", "inside": "on", "above": "on", "under": "under",
              "underneath": "under", "beneath": "under", "below": "under", "to the left of": "left of",
              "left of": "left of", "on the left of": "left of", "to the right of": "right of", "right of": "right of",
              "on the right of": "right of", "in front of": "in front of", "behind": "behind", "next to": "next to",
              "beside": "next to", "near": "next to", "closest to": "closest", "nearest to": "closest",
              "nearest": "closest", "closest": "closest", "farthest from": "farthest", "furthest from": "farthest"}
_GENERIC = frozenset("thing things object objects item items".split())
WHERE_USER = {"front": "in front of me", "behind": "behind me", "left": "at my left", "right": "at my right"}
_NUMBERS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve")


_QUESTION = re.compile(r"^(?:what|what's|whats|which|where|how|who|is|are|(?:do|can)\s+you\s+see|could\s+you\s+tell)\b",
                       re.I)


# a remark that opens on "is" but asks nothing ("is ok, put it back", "it's fine. the mug back"): the rest decides
_REMARK_OPENING = re.compile(r"^(?:(?:it|that)(?:'?s|\s+is)|is)\s+(?:(?:all\s+)?(?:ok|okay|fine|alright|all\s+right|good|"
                             r"cool|no\s+problem|no\s+worries)\b)(?:\s+(?:now|then|thanks|thank\s+you))*\s*[.,;:!-]+\s*|"
                             r"^(?:(?:it|that)(?:'?s|\s+is)|is)\s+(?:ok|okay|fine|alright|all\s+right|good)\s+(?=(?:now\s+|so\s+|then\s+)?"
                             r"(?:put|place|move|take|set|bring|give|pick|stack|swap|the)\b)", re.I)


def is_question(text: str) -> bool:
    """The words ask something rather than tell the robot to act ("what's on the red block?")."""
    said = text.strip()
    said = _REMARK_OPENING.sub("", said, count=1) or said
    return bool(_QUESTION.match(said)) and not re.match(r"^(?:can|could)\s+you\s+(?!tell)", said, re.I)


def inventory(scene: Scene, held: int | None) -> str:
    """'I can see ...': the objects on the table, and the ones that fell off it."""
    objs = scene.objects
    if not objs:
        return "The table is empty."
    # A knocked-off object is still in the scene (on the floor): say so rather than list it as on the table.
    fallen = [o for o in objs if o.id != held and reach_problem(o.position, table_only=True) is not None]
    on = [o for o in objs if o not in fallen]
    shown = ", ".join(actions.name(o) for o in on[:12])
    more = f" and {len(on) - 12} more" if len(on) > 12 else ""
    text = f"I can see {shown}{more}." if on else "Nothing is left on the table."
    if fallen:
        names = ", ".join(actions.name(o) for o in fallen)
        text += (f" {names[0].upper()}{names[1:]} {'has' if len(fallen) == 1 else 'have'} fallen off the table, out of my reach; "
                 "'reset' puts everything back.")
    return text


def look(scene: Scene, held: int | None) -> str:
    """The reply to 'what do you see': the inventory, what the arm holds, where the user stands."""
    holding = f" I'm holding {actions.name(scene.by_id(held))}." if held is not None else ""
    return f"{inventory(scene, held)}{holding} You're standing {WHERE_USER[scene.user]}."


def matching(scene: Scene, phrase: str) -> list[SceneObject] | None:
    """The objects with every kind, colour and size `phrase` names (all of them for "things"); None when
    it names none of those. A label printed on an object is its name ("the dad mug", "block 7"): the
    objects named so, when the phrase names one (grounders/labels.py)."""
    named = mark_labels(phrase, scene).named
    if named:
        return [o for o in scene.objects if o.id in named]
    np = read_claims(phrase).head
    if not (np.kinds or np.colors or np.sizes):
        return list(scene.objects) if _GENERIC.intersection(np.words) else None
    return [o for o in scene.objects if (not np.kinds or o.kind in np.kinds) and (not np.colors or o.color in np.colors)
            and (not np.sizes or o.size in np.sizes)]


def answer(cmd: Command, scene: Scene, held: int | None,
           ground: Callable[[str], list[int]] | None = None, shown: list[int] | None = None) -> str:
    """The reply to a question about the table (`cmd.kind` in KINDS).

    `ground(phrase)` finds the objects a phrase names (a landmark, "the back row"); without it
    relations are not read and only kinds, colours and sizes count. `shown`, when given, gets the
    ids of the objects a relation question's answer names, for the map to highlight."""
    if cmd.kind == "holding":
        return f"I'm holding {actions.name(scene.by_id(held))}." if held is not None else "Nothing: my gripper is empty."
    phrase = cmd.target or ""
    shown = [] if shown is None else shown
    if cmd.kind == "what":
        return _what(cmd, scene, held, ground, shown)
    tall = _TALL.match(phrase) if ground is not None and cmd.kind == "count" else None
    if tall and _STRUCTURE_WORDS.search(tall.group("landmark")):  # "how many blocks tall is that tower?"
        members = _landmark(scene, tall.group("landmark"), ground)
        return _said("count", members, f"any {tall.group('obj')} in {tall.group('landmark')}")
    outside = _OUTSIDE.search(phrase) if ground is not None and cmd.kind in ("count", "exists") \
        and not _ON_TABLE_ITSELF.search(cmd.text) else None
    if outside:  # "how many balls are outside the bowl?": those of them that are not in it
        rel = _REL.match(phrase[:outside.start()] + " in " + phrase[outside.end():])
        if rel and rel.group("landmark").strip() not in ("the table", "table"):
            return _relational(cmd, scene, held, ground, rel, shown, outside=True)
    rel = _REL.match(phrase) if ground is not None else None
    on_table = _ON_TABLE_ITSELF.search(cmd.text) if cmd.kind in ("count", "exists") else None
    if on_table:  # "how many blocks are still on the table?": the ones standing on nothing else
        obj_words = re.split(r"\s+(?:are|is)\s+", phrase, maxsplit=1)[0].strip()
        among = matching(scene, obj_words) or []
        found = [o for o in among if o.id != held and not any(o.id in standing_on(scene, x.id) for x in scene.objects)]
        return _said(cmd.kind, found, f"any {obj_words} on the table itself")
    if rel and rel.group("landmark").strip() not in ("the table", "table"):
        return _relational(cmd, scene, held, ground, rel, shown)
    stacks = _TOWERS.match(phrase) if cmd.kind in ("count", "exists") else None
    if stacks:  # "how many towers are there now?": the stacks of two or more on the table
        return _towers_said(cmd.kind, scene, held)
    found = matching(scene, phrase)
    if found is None:
        return (f"I can tell you about objects by kind, colour and size, e.g. 'how many red blocks are there?'; "
                f"'{phrase}' names none of those.")
    return _said(cmd.kind, found, f"any {phrase} on the table")


# a containment denied: "outside (of) the bowl", "out of the bowl", "not in the tower", "aren't on the pile"
_OUTSIDE = re.compile(r"\s*\b(?:(?:(?:are|is)\s+not|aren'?t|isn'?t|not)\s+(?:in(?:side)?|on|within|part\s+of)|outside(?:\s+of)?|"
                      r"out\s+of|apart\s+from|away\s+from)\s+(?=\S)", re.I)
_TOWERS = re.compile(r"^(?:the\s+|any\s+|some\s+|separate\s+)?(?:towers?|stacks?|piles?)(?:\s+of\s+(?:blocks|things|objects))?"
                     r"(?:\s+(?:are|is|there|now|still|left|standing|on\s+the\s+table|altogether|in\s+total|at\s+the\s+moment))*$",
                     re.I)


def _towers_said(kind: str, scene: Scene, held: int | None) -> str:
    """How many stacks of two or more stand on the table (a bowl with things in it is no tower), each
    named by its bottom and top."""
    from chatbot.dialog.towers import towers_on

    stacks = [t for t in towers_on(scene, {held} if held is not None else set()) if scene.by_id(t[0]).kind != "bowl"]
    if not stacks:
        return "None: nothing on the table is stacked." if kind == "count" else "No, nothing on the table is stacked."
    named = "; ".join(f"{len(t)} high, {actions.name(scene.by_id(t[0]))} at the bottom and {actions.name(scene.by_id(t[-1]))} "
                      "on top" for t in stacks)
    if kind == "exists":
        return f"Yes: {named}."
    count = _NUMBERS[len(stacks)] if len(stacks) < len(_NUMBERS) else str(len(stacks))
    return f"{count.capitalize()}: {named}. That's {len(stacks)}."


def _said(kind: str, found: list[SceneObject], none: str) -> str:
    names = _listed(found)
    if kind == "count":
        count = _NUMBERS[len(found)] if len(found) < len(_NUMBERS) else str(len(found))
        return f"{count.capitalize()}: {names}. That's {len(found)}." if found else f"None: I don't see {none}."
    return f"Yes: {names}." if found else f"No, I don't see {none}."


def related(scene: Scene, relation: str, landmark: SceneObject, among: list[SceneObject],
            held: int | None = None) -> list[SceneObject]:
    """The objects of `among` that stand in `relation` to `landmark` (world/space.py's tests; "on" and
    "under" mean standing directly on / under; "closest" the nearest one)."""
    among = [o for o in among if o.id != landmark.id and o.id != held]
    if relation == "on":
        ids = standing_on(scene, landmark.id)
        return [o for o in among if o.id in ids]
    if relation == "under":
        return [o for o in among if landmark.id in standing_on(scene, o.id)]
    if relation in ("closest", "farthest"):
        if not among:
            return []
        pick = min if relation == "closest" else max
        return [pick(among, key=lambda o: space.distance(o, landmark))]
    return [o for o in among if space.relation_holds(relation, o, landmark, scene.user)]


_SIDE_ADJECTIVE = re.compile(r"\b(?:left|right|leftmost|rightmost|front|back|far|near)\s+(?=(?:\w+\s+)?(?:row|column|line|tower|"
                             r"stack|pile|group|cluster)s?\b)")
_HEAD_END = re.compile(r"\s(?:in|on|of|at|from|near|next|behind|beside|left|right|under|that|which)\s")


def _names_structure(phrase: str) -> bool:
    """'the front row', 'the row of blue blocks': the landmark is a structure itself, not an object in one
    ('the green block in the back row')."""
    # "that tower" starts with a determiner, "the left tower" has a side for an adjective: neither ends the head
    said = _SIDE_ADJECTIVE.sub("", re.sub(r"^\s*(?:that|this|those|these)\s+", "the ", phrase.lower()))
    cut = _HEAD_END.search(" " + said + " ")
    head = (" " + said + " ")[:cut.start()] if cut else said
    return bool(_STRUCTURE_WORDS.search(head))


def _landmark(scene: Scene, phrase: str, ground: Callable[[str], list[int]]) -> list[SceneObject]:
    return [scene.by_id(i) for i in ground(phrase) if i in scene.ids]


def _relational(cmd: Command, scene: Scene, held: int | None, ground: Callable[[str], list[int]], rel,
                shown: list[int], outside: bool = False) -> str:
    """The answer to a question over a relation; `outside`: over those of the objects named that are
    NOT in (on, part of) the landmark ("how many balls are still outside the bowl?")."""
    obj_words, rel_words, land_words = rel.group("obj").strip(), rel.group("rel").lower(), rel.group("landmark").strip()
    if outside:
        return _outside(cmd, scene, held, ground, obj_words, land_words, shown)
    relation = _REL_NAMES.get(re.sub(r"\s+", " ", rel_words), "next to")
    among = matching(scene, obj_words) if obj_words else list(scene.objects)
    if among is None:
        among = list(scene.objects)
    side = _TABLE_SIDE.match(land_words.lower())
    if side and relation == "on" and rel_words in ("on", "in", "at"):  # "how many cans are on the right side?"
        region = PLACE_REGIONS.get(re.sub(r"\s+", " ", side.group(1)), "middle")
        found = [o for o in among if o.id != held and space.in_region(o, region, scene.user)]
        shown.extend(o.id for o in found)
        return _said(cmd.kind, found, f"any {obj_words or 'objects'} {rel_words} {land_words}")
    marks = _landmark(scene, land_words, ground)
    if _names_structure(land_words) and relation == "on":
        found = [o for o in among if o.id in {m.id for m in marks}]  # "how many blocks are in the front row"
        shown.extend(o.id for o in found)
        return _said(cmd.kind, found, f"any {obj_words or 'objects'} {rel_words} {land_words}")
    if _STRUCTURE_WORDS.search(land_words) and len(marks) > 1 and relation in _SIDES:
        # "how many cans are left of the tower": in that relation to every member of it
        found = [o for o in among if o not in marks and o.id != held
                 and all(space.relation_holds(relation, o, m, scene.user) for m in marks)]
        return _said(cmd.kind, found, f"any {obj_words or 'objects'} {rel_words} {land_words}")
    if len(marks) != 1:
        what = "nothing" if not marks else f"{len(marks)} objects"
        return f"I can't tell which object '{land_words}' is (it fits {what}), so I can't answer that."
    mark = marks[0]
    if relation == "on" and mark.kind != "bowl" and rel_words in ("in", "inside"):
        relation = "on"
    if relation == "on" and cmd.kind == "count" and re.search(r"\b(?:stacked|piled)\b", cmd.target or ""):
        found = [o for o in among if o.id != held and o.id in _above(scene, mark.id)]  # the whole pile on it
    else:
        found = related(scene, relation, mark, among, held)
    shown.extend(o.id for o in found)
    return _said(cmd.kind, found, f"any {obj_words or 'objects'} {rel_words} {actions.name(mark)}")


def _outside(cmd: Command, scene: Scene, held: int | None, ground: Callable[[str], list[int]], obj_words: str,
             land_words: str, shown: list[int]) -> str:
    among = (matching(scene, obj_words) if obj_words else None) or list(scene.objects)
    marks = _landmark(scene, land_words, ground)
    if _names_structure(land_words):
        inside = {m.id for m in marks}  # "not in the front row": the row's own members are in it
    elif len(marks) == 1:
        inside = {marks[0].id} | _above(scene, marks[0].id)
    else:
        what = "nothing" if not marks else f"{len(marks)} objects"
        return f"I can't tell which object '{land_words}' is (it fits {what}), so I can't answer that."
    found = [o for o in among if o.id not in inside and o.id != held]
    shown.extend(o.id for o in found)
    return _said(cmd.kind, found, f"any {obj_words or 'objects'} outside {land_words}")


_SIDES = ("left of", "right of", "in front of", "behind", "next to")
# a part of the table as a landmark: "the right side", "the left", "the back half", "the far side of the table"
_TABLE_SIDE = re.compile(r"^(?:the\s+|my\s+|your\s+)?(left|right|front|back|near\s+side|far\s+side|middle|centre|center)"
                         r"(?:\s+(?:side|half|end|part|edge))?(?:\s+of\s+the\s+table)?$")


def _above(scene: Scene, base: int) -> set[int]:
    """Every object in the pile standing on `base`, however high."""
    out, todo = set(), [base]
    while todo:
        for k in standing_on(scene, todo.pop()):
            if k not in out and k != base:
                out.add(k)
                todo.append(k)
    return out


def _what(cmd: Command, scene: Scene, held: int | None, ground: Callable[[str], list[int]] | None,
          shown: list[int]) -> str:
    """'what's under the red block?', 'which mug is closest to the duck?', 'what's in the back row?'."""
    text = cmd.target or ""
    which = re.match(r"^which\s+((?:\w+\s+){0,2}?\w+)\s+(?:is|are)\b", cmd.text)
    most = _MOST.match(cmd.text)
    if most:  # "which bowl has more balls in it?"
        return _most(scene, most, held, shown)
    rel = _REL.match(text)
    people = re.match(r"^(?P<rel>closest|nearest|farthest|furthest)(?:\s+(?:to|from))?\s+(?P<who>me|you|us)$", text)
    if which and people:  # "which mug's closest to me?": by the distance from the person's (or the robot's) side
        among = [o for o in (matching(scene, which.group(1)) or []) if o.id != held]
        if not among:
            return f"I don't see any {which.group(1)} here."
        def near(o):
            return user_coords(o.position, scene.user)[1] if people.group("who") != "you" else -math.hypot(*o.position[:2])
        best = (max if people.group("rel") in ("closest", "nearest") else min)(among, key=near)
        shown.append(best.id)
        return f"{actions.name(best)[:1].upper()}{actions.name(best)[1:]} is {people.group('rel')} to {'you' if people.group('who') != 'you' else 'me'}."

    if rel is None or ground is None:
        return look(scene, held)
    land_words = rel.group("landmark").strip()
    if land_words in ("the table", "table"):
        return look(scene, held)
    rel_words = re.sub(r"\s+", " ", rel.group("rel").lower())
    relation = _REL_NAMES.get(rel_words, "next to")
    among = (_which(scene, which.group(1)) if which else None) or list(scene.objects)
    marks = _landmark(scene, land_words, ground)
    if _names_structure(land_words):  # "what's in the back row?", not "what's on the block in the back row?"
        found = [m for m in marks if m in among and m.id != held]
        if found and rel_words == "on top of" and re.search(r"\b(?:tower|stack|pile)s?\b", land_words):
            found = [max(found, key=lambda o: o.position[2])]  # "what's on top of the tower?": its top block
        shown.extend(o.id for o in found)
        return f"{_listed(found)[:1].upper()}{_listed(found)[1:]}." if found else f"Nothing is {rel_words} {land_words}."
    if len(marks) != 1:
        return f"I can't tell which object '{land_words}' is, so I can't say what is {rel_words} it."
    mark = marks[0]
    found = related(scene, relation, mark, among, held)
    shown.extend(o.id for o in found)
    if not found:
        return f"Nothing is {rel_words} {actions.name(mark)}."
    verb = "is" if len(found) == 1 else "are"
    names = _listed(found)
    return f"{names[0].upper()}{names[1:]} {verb} {rel_words} {actions.name(mark)}."


# "which bowl has more balls in it?", "which tower has the most blocks?", "which bowl holds fewer things?"
_MOST = re.compile(r"^which\s+(?P<kind>\w+)\s+(?:has|holds|contains|has\s+got|'s\s+got)\s+(?:the\s+)?"
                   r"(?P<how>more|most|fewer|fewest|less|least)\s+(?P<obj>.+?)(?:\s+(?:in|on)(?:\s+(?:it|them))?)?$", re.I)


def _most(scene: Scene, m: re.Match, held: int | None, shown: list[int]) -> str:
    """Which of the containers (or towers' bases) named holds the most (fewest) of the objects named."""
    holders = [o for o in (matching(scene, m.group("kind")) or []) if o.id != held]
    things = {o.id for o in (matching(scene, m.group("obj")) or [])} - {held}
    if len(holders) < 2 or not things:
        return f"I need at least two {m.group('kind')} and some {m.group('obj')} to compare."
    held_in = {o.id: [k for k in _above(scene, o.id) if k in things] for o in holders}
    counts = sorted({len(v) for v in held_in.values()})
    want = counts[-1] if m.group("how") in ("more", "most") else counts[0]
    best = [o for o in holders if len(held_in[o.id]) == want]
    shown.extend(o.id for o in best)
    said = "; ".join(f"{actions.name(o)} has {len(held_in[o.id])}" for o in holders)
    if len(best) > 1:
        return f"They have as many: {said}."
    return f"{actions.name(best[0])[:1].upper()}{actions.name(best[0])[1:]}: {said}."


def _which(scene: Scene, words: str) -> list[SceneObject] | None:
    """The objects 'which numbered block', 'which red mug' asks among: a label word keeps the labelled ones."""
    found = matching(scene, words) or matching(scene, words.split()[-1])
    if found and re.search(r"\b(?:numbered|labell?ed|lettered|marked)\b", words):
        found = [o for o in found if o.label]
    return found


def _listed(objects: list[SceneObject]) -> str:
    """'the red block (1), the blue block (2) and the duck (5)'."""
    names = [actions.name(o) for o in objects]
    if len(names) < 2:
        return "".join(names)
    return ", ".join(names[:-1]) + " and " + names[-1]


__all__ = ["KINDS", "WHERE_USER", "answer", "is_question", "related", "inventory", "look", "matching"]
