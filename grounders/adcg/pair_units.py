"""Pairs as units: a line laid in twos, or two blocks standing together, named as one thing and
then picked from ("the right block of the left pair", "in the pair on my right, the nearer one",
"the pair on the right").

    grab the right block of the left pair    -> pair (1, 2), then "grab the right block" inside it
    purple row is 2 pairs, get the left pair -> pair (1, 2) itself
    the far pair's left cube                 -> the pair farthest from the person, then its left cube

`split(text, scene)` finds the pair phrase (a side word said of "pair"), picks the pair it names
among the scene's pairs (symbols.pair_units of every well-formed row and column, and two blocks
standing together apart from the rest), by that side in the person's frame (the robot's after
"your"), clear by space.CORPUS_LEAD; the words left name the member, which ADCG then grounds with
every object outside the pair excluded. Colours said of the pair or of its line ("the purple row
is two pairs") narrow the pairs. None when no pair phrase is said or no pair leads clearly: the
plain reading goes on.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from grounders import lexicon as lx
from grounders.adcg.symbols import Geometry, adcg_containers, line_fit, linked_components, pair_units
from grounders.base import Grounding
from world import space
from world.scene import Scene
from world.space import LINE_PAIR_GAP

_SIDE = {"left": "left", "leftmost": "left", "left-hand": "left", "lefthand": "left",
         "right": "right", "rightmost": "right", "right-hand": "right", "righthand": "right",
         "near": "front", "nearer": "front", "nearest": "front", "close": "front", "closer": "front",
         "closest": "front", "front": "front", "bottom": "front", "lower": "front",
         "far": "back", "farther": "back", "farthest": "back", "further": "back", "furthest": "back",
         "back": "back", "rear": "back", "top": "back", "upper": "back",
         "middle": "middle", "centre": "middle", "center": "middle", "central": "middle"}
_SIDES = lx.alternation(_SIDE)
_COLORS = lx.alternation(lx.COLOR_WORDS)
_OWNER = r"(?:(?:my|your|the\s+robot's|the)\s+)"
# "the left pair", "that right-hand touching pair", "the pair on my right", "the pair nearest me", "left pair's"
_PAIR = re.compile(
    rf"(?:\b(?:of|in|from|within|out\s+of)\s+)?\b(?:(?:the|that|this)\s+)?"
    rf"(?:(?P<owner1>my|your)\s+)?(?:(?P<side1>{_SIDES})(?:\s+hand)?\s+)?(?:(?P<colour>{_COLORS})\s+)?(?:touching\s+)?"
    rf"pair(?P<poss>'s|s'|s)?\b(?:\s+of\s+(?:blocks|cubes|boxes|ones))?"
    rf"(?:\s+(?:on|to|at|toward|towards)\s+{_OWNER}?(?P<side2>{_SIDES})(?:\s+hand)?(?:\s+side)?\b"
    rf"|\s+(?P<side3>nearest|closest|nearer|closer|farthest|furthest|farther|further)"
    rf"(?:\s+(?:to|from)\s+(?P<whom>me|you|us))?\b)?")
# where a clause ends (a comma, a dash, a full stop ...) and "its" / "of it", for every reader of a
# shape's member (this one, diagonals.py, ell_words.py)
CLAUSE_BREAK = re.compile(r"\s*(?:[,;:!?()]|\.+(?:\s|$)|\s-+\s|\s*—\s*)\s*")
ITS = re.compile(r"\b(?:its|their)\b|\b(?:of|in|from)\s+(?:it|that|them|those)\b")
_LINE_COLOUR = re.compile(rf"\b({_COLORS})\s+(?:ones?\s+)?(?:row|line|column|blocks|cubes|ones)\b")
_CONTAINERS = lx.alternation(lx.CONTAINER_WORDS)
# the line the pair is in, said beside the member's words ("in the yellow row"): the pair says it all
_IN_LINE = re.compile(rf"(?:\b(?:in|of|from|on|at|within)\s+)?\b(?:the\s+|that\s+)?(?:[\w-]+\s+){{0,2}}?"
                      rf"(?:{_CONTAINERS})(?:'s|s')?\b")
MEMBER_WORDS = frozenset(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.COLOR_WORDS) | set(lx.DIRECTION_WORDS) | set(
    lx.ORDINAL_WORDS) | set(lx.SIZE_WORDS)


@dataclass(frozen=True)
class PairSaid:
    """The pair a phrase names and the words left to pick its member (`rest`; None: the pair itself)."""

    pair: tuple[int, int]
    rest: str | None
    note: str

    def member_text(self, text: str) -> str:
        """What ADCG grounds inside the pair: the member's words, or "the two blocks" for the pair itself."""
        return self.rest if self.rest is not None else f"{_verb(text)} the two blocks".strip()


def scene_pairs(scene: Scene, within: str | None = None) -> list[tuple[int, int]]:
    """Every pair a person would see as a unit: the pairs each well-formed row and column is laid in,
    a line of just two, and two blocks standing together with nothing else linked to them; `within`
    ("row" / "column") keeps only the pairs of lines of that type."""
    geo = Geometry(scene)
    found: dict[frozenset, tuple[int, int]] = {}
    # every linked line, not only the regular ones: a row laid in pairs has gaps wider than its touching ones
    for c in adcg_containers(geo.ids, geo):
        if c.type not in ("row", "column") or within not in (None, c.type) or not line_fit(geo, c.type, c.members):
            continue
        units = [c.members] if len(c.members) == 2 and geo.face_gap(*c.members) <= LINE_PAIR_GAP else pair_units(
            geo, c.members)
        for pair in units:
            found.setdefault(frozenset(pair), tuple(pair))
    ground = [i for i in geo.ids if geo.on_table[i] and not geo.links["tower"][i]]
    for comp in linked_components(geo, "group", ground) if within is None else ():
        if len(comp) == 2:
            found.setdefault(frozenset(comp), (comp[0], comp[1]))
    return list(found.values())


def _line_type(text: str) -> str | None:
    """The line type the text names besides the pair ("in the yellow row", "the column's pairs"), if one."""
    said = {lx.CONTAINER_WORDS[w] for w in re.findall(r"[a-z]+", text) if w in lx.CONTAINER_WORDS}
    said &= {"row", "column"}
    return said.pop() if len(said) == 1 else None


def _colours(text: str, m: re.Match) -> set[str]:
    """Colours said of the pair itself or of the line it is part of ("the purple row is two pairs")."""
    said = {lx.COLOR_WORDS[m["colour"]]} if m["colour"] else set()
    said |= {lx.COLOR_WORDS[c] for c in _LINE_COLOUR.findall(text)}
    for clause in CLAUSE_BREAK.split(text):
        if re.search(r"\bpairs?\b", clause):
            said |= {lx.COLOR_WORDS[w] for w in clause.split() if w in lx.COLOR_WORDS}
    return said


def _pick(pairs: list[tuple[int, int]], side: str, frame: str, scene: Scene) -> tuple[int, int] | None:
    """The pair lying clearly furthest toward `side` (or in the middle of three or more), else None."""
    geo = Geometry(scene)
    if side == "middle":
        across = sorted(pairs, key=lambda p: sum(geo.coord(i, "left", frame) for i in p))
        return across[len(across) // 2] if len(across) % 2 == 1 and len(across) >= 3 else None
    ranked = sorted(pairs, key=lambda p: -sum(geo.coord(i, side, frame) for i in p) / 2)
    if len(ranked) == 1:
        return ranked[0]
    lead = (sum(geo.coord(i, side, frame) for i in ranked[0]) - sum(geo.coord(i, side, frame) for i in ranked[1])) / 2
    return ranked[0] if lead >= space.CORPUS_LEAD else None


def _after_statement(clause: str) -> str:
    """A clause without its statement about pairs ("the blocks go in pairs give me ..." keeps "give me ...")."""
    words = clause.split()
    said = [k for k, w in enumerate(words) if w in ("pair", "pairs")]
    if not said:
        return clause
    verb = next((k for k in range(said[-1] + 1, len(words)) if words[k] in lx.ACTION_WORDS), None)
    return " ".join(words[verb:]) if verb is not None else ""


def _rest(text: str, m: re.Match) -> str | None:
    """The words that pick the member, without the pair phrase and the clauses that only state pairs."""
    left = (text[:m.start()] + " " + text[m.end():]).strip()
    clauses = [_after_statement(c) for c in CLAUSE_BREAK.split(left) if c]
    words = _IN_LINE.sub(" ", " ".join(clauses)).split()
    if not any(w in MEMBER_WORDS for w in words):
        return None
    return " ".join(words)


def _verb(text: str) -> str:
    return next((w for w in text.split() if w in lx.ACTION_WORDS), "")


def as_members(g: Grounding, members: tuple[int, ...]) -> Grounding:
    """ADCG's reading of "the blocks" inside a pair or a line, answered as all its members (their share
    of the probability mass), keeping its action and notes."""
    mass = sum(g.probabilities.get(i, 0.0) for i in members) or 1.0
    return replace(g, referents=tuple(sorted(members)), probabilities={i: mass / len(members) for i in members},
                   ambiguous=False, reason=None)


def as_pair(g: Grounding, said: PairSaid) -> Grounding:
    """The pair itself, from ADCG's reading of "the two blocks" inside it."""
    return as_members(g, said.pair)


def whole_text(text: str) -> str:
    """What ADCG grounds for a named pair or line itself: the command's verb and "the blocks"."""
    return f"{_verb(text)} the two blocks".strip()


def names_pair(text: str) -> bool:
    """Whether `text` names a pair by a side ("the left pair", "the pair on my right"): `split`'s to read."""
    return "pair" in text and any(m["side1"] or m["side2"] or m["side3"] for m in _PAIR.finditer(text))


# "the pair", "the yellow pair's": the pair named by no side (what follows it names the member)
_NAMED_PAIR = re.compile(rf"(?:\b(?:of|in|from|within|out\s+of)\s+)?\b(?:the|that|this)\s+(?:(?:{_COLORS})\s+)?(?:touching\s+)?"
                         r"pair(?:'s)?\b(?:\s+of\s+(?:blocks|cubes|boxes|ones))?")
_MEMBER_NOUNS = frozenset(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.ORDINAL_WORDS)


def _the_only_pair(text: str, scene: Scene, m: re.Match) -> PairSaid | None:
    """'of the green pair, the one on your left', 'the cube on the left end of the pair': a pair named by no side
    of its own, where the scene (its colour said) has just one, and a member's noun said outside it; else None."""
    if m["side1"] or re.search(r"\b(?:not|isn't|except|but|besides|other\s+than|apart\s+from)\b|n't\b", text):
        return None  # "not one of the touching pair", "the pair, not the one on the left": an exclusion, negation.py's
    if any(lx.ACTION_WORDS.get(w) == "place" for w in text.split()):
        return None  # a move's place is read on the whole table
    bare = _NAMED_PAIR.match(text, m.start())
    if bare is None or bare.start() != m.start():
        return None
    left = (text[:bare.start()] + " " + text[bare.end():]).split()
    if not any(w in _MEMBER_NOUNS for w in left):
        return None
    pairs = scene_pairs(scene, _line_type(text))
    colours = _colours(text, m)
    if colours:
        pairs = [p for p in pairs if all(scene.by_id(i).color in colours for i in p)]
    if len(pairs) != 1:
        return None
    rest = _rest(text, bare)
    if rest is None:
        return None
    chosen = pairs[0]
    return PairSaid(pair=chosen, rest=rest, note=f"read {bare[0].strip()!r} as the pair {chosen[0]}, {chosen[1]}, the only "
                                                 f"one; its member by {rest!r}")


def split(text: str, scene: Scene) -> PairSaid | None:
    """The pair `text` names as a unit and the words left for its member, or None (read it plainly)."""
    if "pair" not in text:
        return None
    for m in _PAIR.finditer(text):
        alone = _the_only_pair(text, scene, m)
        if alone is not None:
            return alone
        side_word = m["side1"] or m["side2"] or m["side3"]
        if side_word is None:
            continue
        side = _SIDE[side_word]
        frame = "robot" if "your" in (m["owner1"], m["whom"]) or re.search(
            rf"\b(?:your|the\s+robot's)\s+{re.escape(side_word)}\b", m[0]) else "user"
        if m["whom"] in ("you",) and side in ("front", "back"):
            frame = "robot"
        pairs = scene_pairs(scene, _line_type(text))
        colours = _colours(text, m)
        if colours:
            pairs = [p for p in pairs if all(scene.by_id(i).color in colours for i in p)] or pairs
        chosen = _pick(pairs, side, frame, scene) if pairs else None
        if chosen is None:
            return None
        rest = _rest(text, m)
        return PairSaid(pair=chosen, rest=rest,
                        note=f"read {m[0].strip()!r} as the pair {chosen[0]}, {chosen[1]}"
                             + (f"; its member by {rest!r}" if rest else ""))
    return None


__all__ = ["CLAUSE_BREAK", "ITS", "MEMBER_WORDS", "PairSaid", "as_members", "as_pair", "whole_text", "names_pair", "scene_pairs", "split"]
