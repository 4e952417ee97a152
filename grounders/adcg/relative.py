"""A move's destination as one relation to a landmark, read apart from the grammar.

People name a destination in more ways than the grammar parses whole: with no verb ("blue block next
to the red one", "the red block goes left of the mug", "can the red block go behind it"), with a verb
it had no word for ("tuck it in behind the can", "bring X over to Y", "add X to the tower"), with a
side said as a noun ("on the mug's left", "on the far side of the bowl", "on my side of it", "on
green block right side"), a "between" said loosely ("in between the red and blue blocks", "midway
between", "in the gap between A and B", "in the middle of A and B"), the place first ("behind the
can, put the red block"), or a place an object holds ("where the green one was").

`resolve(text, g, scene, ground)` is the grounder's fallback after its own reading `g`: where `g`
found no place, saw no move, asked, read a table region after an object's relation, or the words
are ones the grammar misreads (`misread`), it tries `candidates(text)` (frozen `Relative` records:
the moved object's words, the relation in world/space.py's names or BETWEEN/ON/IN/AT/TO, the
landmark's words), last relation first since an object may be described by a place of its own, and
takes the first whose object and landmark the grounder's own search finds, each alone. A line with
no verb is a move only where its object's words are plain (colour, size, kind), and the object does
not already stand so (then the words describe it). The point is the one every destination uses
(world/landmark_points.py: touching plus a centimetre on the free side nearest the moved object, or
the named side, with the moved object's own footprint). `as_put`/`kept` give the same no-verb and
new-verb lines to grounders/adcg/moves.py's distance, end and corner readings. Input is normalized
text (grounders/normalize.py).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from grounders import lexicon as lx
from grounders.adcg.moves import split_region
from grounders.base import Grounding
from world import landmark_points, space
from world.scene import Scene, SceneObject

BETWEEN, ON, IN, AT, TO = "between", "on", "in", "at", "to"  # TO: "bring X over to Y", beside it (on it, for a stack)

# The relation phrases, each a regex over normalized text; the longest that matches at a place wins.
_SIDE_NOUN = r"(?:[\s-]*hand)?(?:\s+side)?"
_RELATIONS: list[tuple[str, str]] = [
    (r"(?:midway|halfway|right|exactly|just)\s+between|in\s+(?:the\s+)?(?:gap|space|middle|spot|room)\s+between|in\s+between"
     r"|in\s+the\s+middle\s+of(?=\s+.+\s+and\s)|between"
     r"|betwixt", BETWEEN),
    (r"(?:to|on|at)\s+(?:the\s+)?left" + _SIDE_NOUN + r"\s+of|left\s+(?:side\s+)?of", space.LEFT_OF),
    (r"(?:to|on|at)\s+(?:the\s+)?right" + _SIDE_NOUN + r"\s+of|right\s+(?:side\s+)?of", space.RIGHT_OF),
    (r"in\s+(?:the\s+)?front\s+of|in\s+front(?!\s+of)|(?:on|at|to)\s+(?:the\s+)?(?:near|front|nearer|closer)(?:\s+side)?\s+of|(?:on|at)\s+my(?:\s+side)?\s+of|near\s+me\s+of"
     r"|(?:on|at)\s+the\s+side\s+nearest\s+(?:to\s+)?me\s+of|(?:at|to)\s+the\s+front\s+of", space.IN_FRONT_OF),
    (r"behind|in\s+back\s+of|(?:on|at|to)\s+(?:the\s+)?(?:far|back|other|farther|further|rear)(?:\s+side)?\s+of"
     r"|(?:at|to)\s+the\s+(?:back|rear)\s+of|beyond", space.BEHIND),
    (r"(?:so\s+(?:that\s+)?it\s+)?(?:touches|touch|is\s+touching|touching)|(?:right\s+|just\s+|up\s+)?(?:next\s+to|beside|besides|alongside|by\s+the\s+side\s+of|close\s+to|near\s+to|near|by|against"
     r"|up\s+against|over\s+by)", space.NEXT_TO),
    (r"(?:up\s+)?(?:on\s+top\s+of|onto|on\s+to|atop|upon|on\s+the\s+top\s+of|to\s+the\s+top\s+of|at\s+the\s+top\s+of|on)", ON),
    (r"into|inside(?:\s+of)?|in", IN),
    (r"(?:over\s+|across\s+|back\s+|up\s+|down\s+)?to", TO),
]
_PATTERN = re.compile("|".join(f"(?P<r{k}>\\b(?:{p})\\b)" for k, (p, _) in enumerate(_RELATIONS)))
_SIDE_PHRASES = "|".join(p for p, rel in _RELATIONS if rel not in (IN, ON, TO))
_FRONTED = re.compile(rf"^(?P<place>(?:{_SIDE_PHRASES})\s+(?:the|that|this|a)\s+.+?)\s+(?P<verb>\w+)\s+(?P<obj>(?:the|that|this|a)\s+.+)$")
# "on the mug's left", "to the red block's right hand side": the landmark before the side
_POSSESSIVE = re.compile(r"\b(?:on|to|at)\s+(?P<lm>(?:the|that|this)\s+(?:\w+\s+){0,3}?\w+)'s\s+(?P<side>left|right|front|near|back|far)"
                         + _SIDE_NOUN + r"(?=\s|$)")
_NOUN_WORDS = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS))
# "on the green block right side" (a learner's possessive), "on green block right" (the normalizer drops 'side')
_BARE_SIDE = re.compile(rf"\b(?:on|to|at)\s+(?P<lm>(?:(?:the|that|this)\s+)?(?:\w+\s+){{0,2}}?(?:{_NOUN_WORDS}))\s+"
                        r"(?P<side>left|right|front|near|back|far)(?:(?:[\s-]*hand)?\s+side(?=\s|$)|$)")
_POSSESSIVE_SIDE = {"left": "left of", "right": "right of", "front": "in front of", "near": "in front of", "back": "behind",
                    "far": "behind"}
# "where the green one was", "in the green block's place", "in place of the red block": the spot it holds
_WHERE = re.compile(r"^(?P<head>.+?)\s+(?:(?:over\s+)?(?:to|in|into|at)\s+)?(?:(?:the\s+)?(?:spot|place)\s+)?where\s+"
                    r"(?P<lm>.+?)(?:\s+(?:is|was|were|stood|stands|sat|sits|used\s+to\s+be|had\s+been|is\s+now|lies|lay)(?:\s+before)?)?$"
                    r"|^(?P<head2>.+?)\s+in\s+(?P<lm2>(?:the|that)\s+.+?)'s\s+(?:old\s+)?(?:place|spot)$"
                    r"|^(?P<head3>.+?)\s+in\s+(?:the\s+)?place\s+of\s+(?P<lm3>.+)$")
# Verbs of a move the lexicon reads as something else or not at all; "bring X to Y" is a move, "bring me X" a pick.
_PICK_VERBS = {"take", "bring", "carry", "get"}  # a move only with "to": "take X next to Y" picks the X there
_MOVE_VERBS = {"tuck", "stick", "park", "transfer", "relocate", "reposition", "carry", "bring", "take", "rest", "stand",
               "sit", "settle", "return", "get", "add", "lower", "deposit", "stash", "plant", "send", "pull", "haul"}
_GOES = re.compile(r"^(?P<obj>.+?)\s+(?:goes|go|should\s+go|needs\s+to\s+go|has\s+to\s+go|must\s+go|belongs|moves|to\s+go)\s+")
_PARTICLE = re.compile(r"\s+(?:down|over|in|back|up|away|across|along|instead|again|too)$")
_FILLER = re.compile(r"\s+(?:please|pls|plz|thanks|thank\s+you|thx|now|then|too|as\s+well|for\s+me)$")
_LANDMARK_START = re.compile(r"^(?:the|a|an|that|this|those|these|my|your|its|it|them|each|both|label_\w+|box|block|number|\w+)\b")
_NOUNS = set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS) | set(lx.COLOR_WORDS) | set(lx.PLURAL_NOUNS)
_HOLDERS = ("bowl", "mug")  # kinds a thing is put in
_PRONOUNS = {"it", "them", "that", "this", "that one", "this one", "those", "these"}


@dataclass(frozen=True)
class Relative:
    head: str  # the moved object's words, verb and particles gone ("the blue block")
    relation: str  # space.NEXT_TO / LEFT_OF / RIGHT_OF / IN_FRONT_OF / BEHIND, or BETWEEN, ON, IN, AT
    landmarks: tuple[str, ...]  # the landmark's words; two for "between A and B" (one when a plural names both)
    verb: str  # "place" or "pick" (take/bring X to Y): a verb said it is a move; "": the words alone ("blue block next to the red one")
    phrase: str  # the destination as said, for notes


_LEAD = re.compile(r"^(?:and\s+then|and|then|also|next(?!\s+to\b)|after\s+that|so)\s+|^(?:can|could|would|will|shall|should)\s+(?=(?:the|a|an|that|this)\s.*\sgo\b)")


def _tidy(text: str) -> str:
    text = " ".join(text.split())
    text = _LEAD.sub("", _LEAD.sub("", text))
    while True:
        cut = _FILLER.sub("", text)
        if cut == text:
            return text
        text = cut


_TAKE_AND = re.compile(r"^(?:take|grab|pick\s+up|pick|get|lift|fetch|grasp)\s+(?P<obj>.+?)\s+(?:up\s+)?and\s+(?:then\s+)?"
                       r"(?P<verb>\w+)\s+(?:it|that|this|that\s+one|this\s+one)(?:\s+(?:down|over|in|back|up|away))?$")


def _verb_and_object(head: str) -> tuple[str, str] | None:
    """(how it was said: "place", "pick" for take/bring with "to", or "" for no verb; the object's words),
    or None when the head is no move's object. "take X and pop it" is a place verb's."""
    took = _TAKE_AND.match(head)
    if took and lx.ACTION_WORDS.get(took["verb"]) == "place":
        return "place", took["obj"]
    topic = re.match(r"^(?P<obj>(?:the|that|this|a)\s+.+?)\s+(?P<verb>\w+)\s+(?:it|that\s+one|this\s+one)(?:\s+(?:down|over))?$", head)
    if topic and lx.ACTION_WORDS.get(topic["verb"]) == "place":  # "the red block, put it behind the can"
        return "place", topic["obj"]
    words = head.split()
    if not words:
        return None
    first = words[0]
    if lx.ACTION_WORDS.get(first) == "place" or first in _MOVE_VERBS:
        if len(words) > 1 and words[1] == "me":  # "bring me the red block": a pick
            return None
        obj = _PARTICLE.sub("", " ".join(words[1:]))
        return ("pick" if first in _PICK_VERBS else "place", obj) if obj else None
    if first in lx.ACTION_WORDS:  # "show me ...", "pick up ...": no move
        return None
    goes = _GOES.match(head + " ")
    if goes:
        return "place", goes["obj"]
    return "", _PARTICLE.sub("", head)


def _landmarks(words: str, relation: str) -> tuple[str, ...] | None:
    words = words.strip()
    if not words or not _LANDMARK_START.match(words):
        return None
    if words in _PRONOUNS:
        return (words,)
    if not any(w in _NOUNS or w.startswith("label_") or w.isdigit() for w in words.split()):
        return None
    if relation != BETWEEN:
        return (words,)
    parts = [p.strip() for p in re.split(r"\s+and\s+", words, maxsplit=1)]
    if len(parts) == 1:
        return (words,)  # "between the two bottles": a plural names both
    first, second = parts
    noun = next((w for w in reversed(second.split()) if w in _NOUNS and w not in lx.COLOR_WORDS), None)
    if noun is not None and not any(w in _NOUNS and w not in lx.COLOR_WORDS for w in first.split()):
        first = f"{first} {_singular(noun)}"  # "the red and the blue blocks": the red block
    if noun is not None and second.split()[-1] == noun and noun in lx.PLURAL_NOUNS:
        second = " ".join(second.split()[:-1] + [_singular(noun)])
    return _determined(first), _determined(second)


def _determined(words: str) -> str:
    """'red block' -> 'the red block': a conjunct of "between red and blue" as the grammar reads a landmark."""
    return words if words.split()[0] in ("the", "a", "an", "that", "this", "my") or words.startswith("label_") else f"the {words}"


def _singular(noun: str) -> str:
    if noun.endswith("es") and noun[:-2] in _NOUNS:
        return noun[:-2]
    if noun.endswith("s") and noun[:-1] in _NOUNS:
        return noun[:-1]
    return noun


def _relation_of(m: re.Match) -> str:
    return next(rel for k, (_, rel) in enumerate(_RELATIONS) if m[f"r{k}"])


def candidates(text: str) -> list[Relative]:
    """Every reading of `text` as 'move X <relation> Y', the last relation first (maybe none)."""
    text = _tidy(text)
    text = _POSSESSIVE.sub(lambda m: f"{_POSSESSIVE_SIDE[m['side']]} {m['lm']}", text)
    text = _BARE_SIDE.sub(lambda m: f"{_POSSESSIVE_SIDE[m['side']]} {m['lm']}", text)
    fronted = _FRONTED.match(text)  # "behind the green block, put the red block"
    if fronted and lx.ACTION_WORDS.get(fronted["verb"]) == "place":
        text = f"{fronted['verb']} {fronted['obj']} {fronted['place']}"
    out: list[Relative] = []
    where = _WHERE.match(text)
    if where:
        head, lm = next((where[h], where[k]) for h, k in (("head", "lm"), ("head2", "lm2"), ("head3", "lm3")) if where[h])
        got = _verb_and_object(head)
        if got is not None and got[0] != "pick" and _landmarks(lm, AT):
            out.append(Relative(got[1], AT, (lm,), got[0], text[len(head):].strip()))
    for m in reversed(list(_PATTERN.finditer(text))):
        head, rest = text[:m.start()].strip(), text[m.end():]
        relation = _relation_of(m)
        if relation == IN and re.match(r"\s+(?:the\s+)?(?:middle|centre|center|corner|back|front|left|right)\b", rest):
            continue  # a region of the table or of a structure: moves.py's and the grammar's
        got = _verb_and_object(head)
        lms = _landmarks(rest, relation)
        if got is None or lms is None or not got[1] or (got[0] == "pick" and relation != TO):
            continue
        if relation == IN and not any(lx.KIND_WORDS.get(w) in _HOLDERS for w in rest.split()):
            continue  # "in the row", "in the group": which one it is, not where it goes
        if relation == ON and re.match(r"\s+(?:the\s+)?(?:left|right|end|edge|side|table|floor|middle)\b", rest):
            continue
        out.append(Relative(got[1], relation, lms, got[0], text[m.start():].strip()))
    return out


# The phrases the grammar reads wrongly rather than not at all: these readings beat a parse that found a place.
_MISREAD = re.compile(r"\btouch(?:es|ing)?\b|\bin\s+front\s+(?!of\b)|\b(?:left|right|front|near|back|far)(?:\s+side)?$|^add\s.+\sto\s+(?:the|that)\s+(?:\w+\s+)?(?:tower|stack|pile)$|\b(?:side\s+of|near\s+me\s+of|(?:near|far|other|my|farther|further|nearer)\s+of|back\s+of|(?:on|at|to)\s+the\s+(?:front|near|far|rear|other|back)\s+of|'s\s+(?:left|right|front|back|near|far)"
                      r"|midway|halfway|gap\s+between|space\s+between|middle\s+between|in\s+between|middle\s+of\s+.+\s+and\s+"
                      r"|where\s+.+\s+(?:was|were|stood|used\s+to\s+be|sat)|place\s+of|beyond)\b")


def misread(text: str) -> bool:
    """Whether `text` says its place in a way the grammar reads wrongly (see _MISREAD)."""
    return bool(_MISREAD.search(text))


@dataclass(frozen=True)
class Put:
    text: str  # the instruction with "put" for its verb ("put the red block in the back left corner")
    verbless: bool  # no verb was said: a move only where the object is not at that place already


def as_put(text: str) -> Put | None:
    """'add X to the end of the row' / 'tuck X in the corner' / 'red block in the top left corner' with "put" for
    the verb, for the distance, end, corner and diagonal readings (grounders/adcg/moves.py); None when the
    verb is already a place verb, or names another action."""
    words = text.split()
    if not words or lx.ACTION_WORDS.get(words[0]) == "place":
        return None
    if words[0] in _MOVE_VERBS - _PICK_VERBS and len(words) > 1 and words[1] != "me":
        return Put("put " + " ".join(words[1:]), False)
    if words[0] in lx.ACTION_WORDS or words[0] in _MOVE_VERBS or len(words) < 3:
        return None
    goes = _GOES.match(text + " ")
    if goes:
        return Put(f"put {goes['obj']} {text[goes.end():]}".strip(), False)
    if _ASIDE.search(text):
        return None
    plain = 0
    while plain < len(words) and (words[plain] in _PLAIN_WORDS or words[plain].startswith("label_")):
        plain += 1
    if not any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS or w.startswith("label_") for w in words[:plain]):
        return None  # "the second block at the end of the row": a description that ranks or counts
    return Put("put " + text, True)


MOVED_AWAY = 0.03  # metres: a verbless place this far from where the object stands is a move, not a description
# Words of an aside that describes where a named object is ("the one next to the bowl", "it's at the end of
# the row, I think", "top meaning the far side"): a line with no verb that has one describes, it moves nothing.
_ASIDE = re.compile(r"\b(?:the\s+one|that\s+one|it's|it\s+is|i\s+think|meaning|which\s+is|that\s+is|there|i\s+mean|i\s+guess)\b")


def kept(g: Grounding | None, put: Put, scene: Scene) -> Grounding | None:
    """A reading of `put.text` (the grounder's move readings), kept when a verb was said, or when the words
    alone name one object whose place they are not (the place is somewhere else: a move)."""
    if g is None or not put.verbless:
        return g
    if len(g.referents) != 1 or g.ambiguous or not g.destination or g.destination.get("position") is None:
        return None
    obj = scene.by_id(g.referents[0])
    if math.dist(obj.position[:2], g.destination["position"][:2]) < MOVED_AWAY:
        return None
    region = split_region(put.text) if g.relation == "in" else None
    # "in" a region by more than a near tie: a block on the centre line stands in neither half
    if region is not None and all(space.region_margin(obj, r, scene.user) > space.DIR_TIE for r in (region.depth, region.side) if r) \
            and (region.depth or region.side or space.in_region(obj, "middle", scene.user)):
        return None  # "the mug in the front left corner": it stands in that part of the table
    return replace(g, notes=g.notes + ("no verb, and it is not there now: a move",))


GroundWords = Callable[[str], Grounding]  # the grounder's own search over a noun phrase's words
_STACKS = {w for w, t in lx.CONTAINER_WORDS.items() if t == "tower"}


def _one_of(g: Grounding) -> tuple[int, ...] | None:
    return tuple(g.referents) if g.referents and not g.ambiguous else None


def _holds(scene: Scene, moved: SceneObject, relation: str, ids: Sequence[int]) -> bool:
    """Whether `moved` already stands `relation` the landmark: then the words describe it, they move nothing."""
    objs = [scene.by_id(i) for i in ids]
    if relation in (ON, IN):
        return any(space.distance(moved, o) < space.ON_XY_MAX for o in objs)
    if relation == AT:
        return any(space.distance(moved, o) < space.MOVED_TOLERANCE for o in objs)
    if relation == BETWEEN:
        mid = space.midpoint([o.position[:2] for o in objs])
        return mid is not None and math.dist(mid, moved.position[:2]) < 0.3 * space.distance(objs[0], objs[-1])
    if relation in (TO, space.NEXT_TO):  # plainly beside it: "next to" as a describer says it
        return any(space.distance(moved, o) < space.NEXT_TO_CLOSE for o in objs)
    return any(_plainly(scene, moved, relation, o) for o in objs)


_PLAIN_WORDS = {"the", "a", "an", "that", "this", "my"} | set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS) | set(lx.KIND_WORDS) \
    | set(lx.GENERIC_NOUNS)


def _described(scene: Scene, g: Grounding, moved: SceneObject, relation: str, ids: Sequence[int]) -> bool:
    """Whether the whole line read as a description names another object that does stand there."""
    other = g.referents[0] if len(g.referents) == 1 and g.referents[0] != moved.id else None
    return other is not None and other not in ids and _holds(scene, scene.by_id(other), relation, ids)


def _plain_head(words: str) -> bool:
    """Only colour, size and kind words: with no verb, a head that ranks or counts ("the second block", "the
    leftmost one") is the start of a description ("the leftmost one behind the mug"), not a move's object."""
    return all(w in _PLAIN_WORDS or w.startswith("label_") for w in words.split())


def _plainly(scene: Scene, moved: SceneObject, relation: str, landmark: SceneObject) -> bool:
    """`moved` stands plainly on that side of `landmark`: mostly that way, clearly, and not far (how a person describes it)."""
    (ml, mn), (ll, ln) = space.coords(moved, scene.user), space.coords(landmark, scene.user)
    dl, dn = space.SIDE_OF[relation]
    along, across = dl * (ml - ll) + dn * (mn - ln), abs(dn * (ml - ll)) + abs(dl * (mn - ln))
    return along > space.SIDE_MIN_LEAD and along >= across and space.distance(moved, landmark) < PLAINLY_MAX


PLAINLY_MAX = 0.25  # metres: farther off, a side is no way to describe where an object stands


def destination(scene: Scene, relation: str, ids: Sequence[int], moved: SceneObject | None,
                words: str = "") -> tuple[dict | None, str]:
    """({"position": ...} or {"object": id}, the relation as the grounding names it) for `relation` the landmark `ids`."""
    objs = [scene.by_id(i) for i in ids]
    stack = relation == TO and any(w in _STACKS for w in words.split())
    if relation == ON or stack:
        return {"object": max(objs, key=lambda o: o.position[2]).id}, "on"
    if relation == IN:
        return {"object": max(objs, key=lambda o: (o.kind in _HOLDERS, o.radius)).id}, "in"
    if relation == AT:
        return {"position": space.clamp_to_reach(*objs[0].position[:2])}, "at"
    if relation == BETWEEN:
        mid = space.midpoint([o.position[:2] for o in objs])
        return ({"position": space.clamp_to_reach(*mid)} if mid is not None else None), "between"
    side = space.NEXT_TO if relation == TO else relation
    return {"position": landmark_points.beside_point(scene, ids, side, moved)}, side


def _landmark_ids(rel: Relative, ground: GroundWords) -> tuple[int, ...] | None:
    if rel.landmarks[0] in _PRONOUNS:
        return None  # "next to it": the dialog's object, not this line's
    got = [_one_of(ground(words)) for words in rel.landmarks]
    if any(g is None for g in got):
        return None
    ids = tuple(dict.fromkeys(i for g in got for i in g))
    return ids if rel.relation != BETWEEN or len(ids) >= 2 else None


def _wanted(text: str, g: Grounding) -> bool:
    """Whether the grounding leaves the move's place to this reading: no place found, no move seen, a
    phrase the grammar misreads, a table region read after an object's relation, or an ambiguity it may settle."""
    region = (g.relation or "").startswith("at the")  # "in front of the can on the right": 'on the right' is the can's
    lost_between = g.relation != "between" and _BETWEEN_SAID.search(text) is not None  # a fallback parse kept one of the pair
    return g.action != "place" or g.destination is None or g.ambiguous or misread(text) or region or lost_between


_BETWEEN_SAID = re.compile(r"\bbetween\s+\S.*\sand\s+\S")


def resolve(text: str, g: Grounding, scene: Scene, ground: GroundWords) -> Grounding:
    """`g`, or the first reading of `candidates(text)` whose object and landmark are each found (see the module docstring).

    A reading with no verb is a move only when the object is not already so placed ("the blue block
    next to the red one" where it stands next to it describes it)."""
    if not _wanted(text, g):
        return g
    for rel in candidates(text):
        head = ground(rel.head)
        pronoun = rel.head in _PRONOUNS
        moved_ids = _one_of(head)
        if not pronoun and (moved_ids is None or len(moved_ids) != 1):
            continue
        ids = _landmark_ids(rel, ground)
        if ids is None or (moved_ids and set(moved_ids) & set(ids)):
            continue
        moved = scene.by_id(moved_ids[0]) if moved_ids else None
        if not rel.verb and (moved is None or not _plain_head(rel.head) or _ASIDE.search(text)
                             or _holds(scene, moved, rel.relation, ids)
                             or _described(scene, g, moved, rel.relation, ids)):
            continue
        dest, relation = destination(scene, rel.relation, ids, moved, " ".join(rel.landmarks))
        if dest is None:
            continue
        said = f"read the place as '{rel.phrase}'" + ("" if rel.verb else " (no verb, and it is not there now: a move)")
        return replace(head, action="place", destination=dest, relation=relation, ambiguous=False, reason=None,
                       notes=g.notes + (said,))
    return g


__all__ = ["Put", "as_put", "kept", "MOVED_AWAY", "BETWEEN", "ON", "IN", "AT", "TO", "Relative", "candidates", "misread", "destination", "resolve"]
