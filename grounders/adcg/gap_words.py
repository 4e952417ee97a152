"""Members named from the gap in a line: "the two past the gap", "the one right by the gap", "the block
after the space", "the lone one beyond the break", "the first block after the gap on the left", "the
middle one of the three before the gap", "on the near side of the gap".

`split(text, scene)` finds the gap phrase and what it says of the members:

    side     past / after / beyond / on the other side of   the run away from the line's bulk (the
                                                             shorter run; equal runs: right, far)
             before / this side of / up to                   the other run
             on the left / near / far ... side of the gap    that run, in the person's view
    border   right after, just past, next to, by, the first  the member(s) touching the gap (with a
             after, where the gap starts                     side, that side's one)

The line is one of line_gaps.gapped_lines, the one the structure phrase said with it names ("in the
back row": the gapped line that holds most of what ADCG grounds that phrase to), else the one line
with a gap (of the type said). The words left name the member, which ADCG grounds among the chosen
members alone (scope.sub_scene); a singular left open among a side's run is the member by the gap.
None when no gap phrase is said or no line with a gap fits: the plain reading goes on.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, replace

from grounders import lexicon as lx
from grounders.adcg.line_gaps import GappedLine, gapped_lines
from grounders.adcg.pair_units import as_members
from grounders.adcg.scope import sub_scene
from grounders.adcg.symbols import Geometry
from grounders.base import Grounding
from world.scene import Scene

_WIDE = r"(?:(?:big|bigger|biggest|wide|wider|widest|large|larger|little|small|empty|open)\s+)?"
_NOUN = r"(?:gap|space|break|hole|opening|spacing|jump)"
_ART = r"(?:the|that|this|a|its|their)\s+"
_SIDES = {"left": "left", "left-hand": "left", "right": "right", "right-hand": "right",
          "near": "near", "nearer": "near", "close": "near", "closer": "near", "front": "near", "my": "near",
          "far": "far", "farther": "far", "further": "far", "back": "far", "other": "past", "this": "before"}
_SIDE = lx.alternation(_SIDES)
_PAST = r"past|beyond|after|across|over|behind|following"
_BEFORE = r"before|up\s+to|ahead\s+of|preceding"
_BORDER = r"(?:nearest|closest|nearer|closer)(?:\s+to)?|next\s+to|beside|besides|alongside|by|near|against|bordering|at|flanking|on\s+(?:either|each|both)\s+sides?\s+of|(?:either|each)\s+side\s+of"
_CLOSE = r"(?:right|just|directly|immediately|straight)\s+"
# the lead-in that only says the member stands there ("that's off", "which is sitting way out")
_LEAD = (r"(?:\s*,?\s*(?:that\s+is|that's|thats|which\s+is|which's|who\s+is|that|which)\s+)?"
         r"(?:(?:sitting|standing|lying|set|placed|is|are|stands|sits)\s+)?(?:(?:kind|sort)\s+of\s+|kinda\s+|sorta\s+)?"
         r"(?:(?:a\s+bit|a\s+little|slightly|way|all|far)\s+)?(?:(?:off|out|over|away)\s+)?"
         r"(?:(?:alone|apart|by\s+itself|on\s+its\s+own|by\s+themselves|on\s+their\s+own)\s*,?\s+)?")
_GAP = re.compile(
    rf"(?P<lead>{_LEAD})(?:\b(?:on\s+)?(?:the\s+|my\s+)?(?P<side>{_SIDE})(?:\s+hand)?\s+side\s+of\s+"
    rf"|\b(?P<side2>left|right)\s+of\s+"
    rf"|\b(?P<close>{_CLOSE})?(?:(?P<past>{_PAST})|(?P<before>{_BEFORE})|(?P<border>{_BORDER}))\s+"
    rf"|\b(?:right\s+)?(?:next\s+to\s+|by\s+|at\s+)?where\s+)"
    rf"(?:{_ART})?{_WIDE}(?P<noun>{_NOUN})\b(?!\s+(?:(?:right|left)\s+of|from)\b)(?P<where>\s+(?:starts|begins|is|opens|comes))?"
    rf"(?P<after>\s*,?\s*(?:-+\s*|—\s*)?(?:i\s+mean\s+)?(?:on\s+)?(?:the\s+|my\s+)?(?P<side3>{_SIDE})(?:[\s-]hand)?\s+side"
    rf"(?:\s+of\s+(?:it|the\s+gap|that))?(?:\s*,?\s*i\s+mean)?)?")
# "..., on the near side": a side said apart from the gap phrase
_SIDE_LATER = re.compile(rf"\s*,?\s*\b(?:i\s+mean\s+)?(?:on\s+)?(?:the\s+|my\s+)?(?P<s>{_SIDE})(?:[\s-]hand)?\s+side\b"
                         r"(?!\s+of\s+(?!it\b|that\b))(?:\s+of\s+(?:it|that))?")
# "the first block after the gap", "the next one past the break": the one by the gap
_FIRST = re.compile(r"\b(?:first|next|1st|closest|nearest)\s+(?=(?:[\w-]+\s+){0,2}?(?:one|block|cube|box|piece)s?\s*$)")
_CONTAINER = lx.alternation((w for w, t in lx.CONTAINER_WORDS.items() if t in ("row", "column")))
_STRUCTURE = re.compile(
    rf"(?:\b(?:in|of|from|on|along|at|within|inside)\s+)?(?:\b(?:the|that|this|my|your)\s+)?"
    rf"(?P<words>(?:(?!(?:in|of|from|on|the|and|but|one|block|blocks|cube|cubes)\b)[\w'-]+\s+){{0,3}}?)"
    rf"(?P<noun>{_CONTAINER})\b(?:\s+of\s+(?:\w+\s+)?(?:blocks|cubes|ones))?"
    rf"(?P<place>\s+(?:(?:right|just)\s+)?(?:closest|nearest|near|next|close|by|furthest|farthest|at\s+the\s+back|at\s+the\s+front)"
    rf"(?:\s+to)?\s+(?:me|you|us|the\s+robot))?")


@dataclass(frozen=True)
class GapSaid:
    """A gap phrase: which side (`past`, `before`, `left`, `right`, `near`, `far` or None: either) and
    whether only the member(s) bordering the gap are meant; `phrase` the words matched."""

    side: str | None
    border: bool
    phrase: str
    spans: tuple[tuple[int, int], ...]
    at: bool = False  # said "at the gap" (after a verb of placing, a place)


def find(text: str) -> GapSaid | None:
    """The gap phrase(s) in `text` read together ("on this side of the gap, the one nearest the gap"),
    or None. A side word ("the left side of the gap") outranks past / before."""
    found = list(_GAP.finditer(text))
    if not found:
        return None
    spans = [(m.start(), m.end()) for m in found]
    later = _SIDE_LATER.search(_without(text, tuple(spans)))
    if later is not None:
        later = next(x for x in _SIDE_LATER.finditer(text) if not any(a <= x.start() < b for a, b in spans))
        spans = sorted(spans + [(later.start(), later.end())])
    explicit = [_SIDES[w] for m in found for w in (m["side"], m["side2"], m["side3"]) if w] + ([_SIDES[later["s"]]] if later else [])
    ordered = ["past" if m["past"] else "before" for m in found if m["past"] or m["before"]]
    side = (explicit or ordered or [None])[0]
    border = any(m["close"] or m["border"] or m["where"] or not (m["past"] or m["before"] or m["side"] or m["side2"])
                 for m in found) or bool(_FIRST.search(text[:found[0].start()]))
    at = any(m["border"] in ("at", "by", "near", "next to", "beside") for m in found)
    return GapSaid(side, border, "; ".join(text[a:b].strip(" ,") for a, b in spans), tuple(spans), at)


def _without(text: str, spans: tuple[tuple[int, int], ...]) -> str:
    for a, b in reversed(spans):
        text = text[:a] + " " + text[b:]
    return text.strip()


def _structure(text: str) -> re.Match | None:
    return _STRUCTURE.search(text)


def _place(said: str | None) -> str:
    """The structure's place in the words the grammar reads best: "right by me" is "closest to me"."""
    if not said:
        return ""
    whom = "you" if re.search(r"\b(?:you|the\s+robot)\b", said) else "me"
    if re.search(r"\b(?:furthest|farthest)\b|\bat\s+the\s+back\b", said):
        return f" farthest from {whom}"
    return f" closest to {whom}"


def _side_run(line: GappedLine, side: str | None) -> tuple[int, ...]:
    """The run the side word names (None: both)."""
    if side is None:
        return line.members
    shorter_after = len(line.after) < len(line.before) or (len(line.after) == len(line.before))
    if side in ("past", "before"):
        after = shorter_after if side == "past" else not shorter_after
    elif line.type == "row":
        after = {"left": False, "right": True, "near": not shorter_after, "far": shorter_after}[side]
    else:
        after = {"near": False, "far": True, "left": not shorter_after, "right": shorter_after}[side]
    return line.after if after else line.before


def _by_gap(line: GappedLine, run: tuple[int, ...]) -> tuple[int, ...]:
    """The member(s) of `run` next to the gap."""
    return tuple(i for i in line.bordering if i in run)


def _counted(rest: str, n: int) -> str:
    """The rest without the count the gap phrase's run was said with ("the middle one of the 3", "there's
    2, the left one of those"): inside the run, it says nothing more."""
    words = {w for w, v in lx.NUMBER_WORDS.items() if v == n} | {str(n)}
    alt = lx.alternation(map(re.escape, words))
    rest = re.sub(rf"\b(?:of|from|among)\s+(?:the|those|these)\s+(?:{alt})(?:\s+(?:blocks|ones|cubes))?\b", " ", rest)
    rest = re.sub(rf"\b(?:there\s+(?:is|are)|there's|theres)\s+(?:{alt})(?:\s+(?:blocks|ones|cubes))?\b", " ", rest)
    rest = re.sub(r"\b(?:way\s+|far\s+)?out\s+(?=(?:at|on|by|there)\b)", " ", rest)  # "way out at the far end"
    return re.sub(r"\s+of\s+(?:those|them|these)\b", " ", rest)


@dataclass(frozen=True)
class GapMembers:
    """What the gap phrase leaves: `members` to pick among, `by_gap` the ones touching the gap (a
    singular left open is that one), `rest` the member's words, `note` for the grounding."""

    members: tuple[int, ...]
    by_gap: tuple[int, ...]
    rest: str
    note: str
    border: bool = False  # the member(s) by the gap: `nearest_first` ranks a side's run from the gap out
    nearest_first: tuple[int, ...] = ()


def split(text: str, scene: Scene, structure_of: Callable[[str], tuple[int, ...]]) -> GapMembers | None:
    """The members `text` names from a gap, or None (read it plainly). `structure_of(phrase)` grounds
    a structure phrase ("the back row") to its members (empty when it names none)."""
    said = find(text)
    if said is None or (said.at and any(lx.ACTION_WORDS.get(w) == "place" for w in text.split())):
        return None  # "put it at the gap": a destination
    lines = gapped_lines(Geometry(scene))
    rest = _without(text, said.spans)
    in_rest = _structure(rest)
    m = in_rest or _structure(text)
    if m is not None:
        kind = lx.CONTAINER_WORDS[m["noun"]]
        if m["noun"] not in lx.LINE_WORDS:
            lines = [ln for ln in lines if ln.type == kind]
        phrase = f"the {m['words']}{m['noun']}{_place(m['place'])}"
        named = set(structure_of(phrase)) if len(lines) > 1 else set()
        if named:
            lines = sorted(lines, key=lambda ln: (-len(named & set(ln.members)), len(ln.members) - len(named)))
            lines = [ln for ln in lines if named & set(ln.members)][:1]
        rest = (rest[:m.start()] + " " + rest[m.end():]) if in_rest is not None else rest
    if not lines:
        return None
    runs = [_side_run(line, said.side) for line in lines]  # several lines and no structure said: any of them
    if len(lines) > 1 and set(rest.split()) & set(lx.APART_WORDS):  # "the lone one beyond the break": a run of one
        kept = [(line, run) for line, run in zip(lines, runs) if len(run) == 1]
        lines, runs = [ln for ln, _ in kept] or lines, [r for _, r in kept] or runs
    by_gap = tuple(i for line, run in zip(lines, runs) for i in _by_gap(line, run))
    members = tuple(i for run in runs for i in run)
    rest = " ".join(_counted(_FIRST.sub("", rest), len(members)).split())
    where = "; ".join(f"the {line.type} {', '.join(map(str, line.members))} (its gap after {line.members[line.k]})"
                      for line in lines)
    nearest = tuple(sorted(members, key=lambda i: min(abs(ln.members.index(i) - ln.k - 0.5) for ln in lines if i in ln.members)))
    return GapMembers(by_gap if said.border and said.side is None else members, by_gap, rest,
                      f"read {said.phrase!r} as member(s) {', '.join(map(str, members))} of {where}",
                      said.border, nearest)


_PICKING = (set(lx.COLOR_WORDS) | set(lx.DIRECTION_WORDS) | set(lx.ORDINAL_WORDS) | set(lx.SIZE_WORDS)
            | set(lx.SIZE_SUPERLATIVES) | {"middle", "centre", "center", "end", "last", "other"})
_MANY = {w for w, n in lx.NUMBER_WORDS.items() if n > 1} | set(lx.PLURAL_NOUNS) | {"both", "all", "those", "these"}


def read(text: str, scene: Scene, structure_of: Callable[[str], tuple[int, ...]],
         ground: Callable[[str, Scene, frozenset[int]], Grounding]) -> Grounding | None:
    """The grounding of a member named from a gap: the rest of the words grounded by `ground` among
    the members the gap phrase leaves (scope.sub_scene); None when `split` finds none. A rest that
    picks nothing out ("the one", "the block") leaves them all: the one by the gap for a singular
    said of a side's run, else a question among them (or all of them, for a plural)."""
    said = split(text, scene, structure_of)
    if said is None or not said.members:
        return None
    if said.border:
        return _by_the_gap(said, scene, ground)
    g = _among(said.rest or "the block", scene, said.members, ground)
    note = (said.note,)
    words = set(re.findall(r"[a-z0-9_]+", said.rest))
    picks = bool(words & _PICKING) or any(w.startswith("label_") for w in words)
    chosen = tuple(i for i in g.referents if i in said.members) if picks else said.members
    if chosen and picks and not g.ambiguous and not g.reason:
        return replace(g, referents=chosen, notes=g.notes + note)
    plural = bool(words & _MANY) or any(w.isdigit() and int(w) > 1 for w in words)
    if plural and not g.reason and not picks:
        return as_members(g, said.members)
    if len(said.members) == 1 or (not plural and len(said.by_gap) == 1 and set(said.by_gap) <= set(chosen or said.members)):
        one = said.members if len(said.members) == 1 else said.by_gap
        return replace(g, referents=one, probabilities={one[0]: 1.0}, ambiguous=False, reason=None,
                       confidence=max(g.confidence, 0.5), notes=g.notes + note + ("the one by the gap",) * (len(said.members) > 1))
    among = tuple(sorted(chosen or said.members))
    return replace(g, referents=among, ambiguous=True, reason=None, confidence=0.0,
                   probabilities={i: 1.0 / len(among) for i in among}, notes=g.notes + note)


def _among(rest: str, scene: Scene, members: tuple[int, ...],
           ground: Callable[[str, Scene, frozenset[int]], Grounding]) -> Grounding:
    """The member's words grounded among `members` alone (scope.sub_scene); a move keeps the whole
    table, with every other object excluded as its referent, so that its destination's landmark stays."""
    if any(lx.ACTION_WORDS.get(w) == "place" for w in rest.split()):
        return ground(rest, scene, frozenset(scene.ids) - set(members))
    return ground(rest, sub_scene(scene, frozenset(members)), frozenset())


def _by_the_gap(said: GapMembers, scene: Scene, ground: Callable[[str, Scene, frozenset[int]], Grounding]) -> Grounding:
    """'the red one just past the gap', 'the one right by the gap': of the members of the colour said,
    the one nearest the gap on the side said; with no side, a question between the two by it."""
    words = set(re.findall(r"[a-z]+", said.rest))
    colours = {lx.COLOR_WORDS[w] for w in words if w in lx.COLOR_WORDS}
    pool = [i for i in said.nearest_first if i in said.members and (not colours or scene.by_id(i).color in colours)]
    g = _among(said.rest or "the block", scene, tuple(pool or said.members), ground)
    note = g.notes + (said.note, "the one nearest the gap")
    if not pool:
        return replace(g, referents=(), ambiguous=True, confidence=0.0, notes=note,
                       reason=f"nothing {' or '.join(sorted(colours))} stands by the gap")
    if len(said.members) == len(said.by_gap) and len(pool) > 1:  # no side said: either one by the gap
        return replace(g, referents=tuple(sorted(pool)), ambiguous=True, reason=None, confidence=0.0,
                       probabilities={i: 1.0 / len(pool) for i in pool}, notes=note)
    return replace(g, referents=tuple(pool[:1]), probabilities={pool[0]: 1.0}, ambiguous=False, reason=None,
                   confidence=max(g.confidence, 0.5), notes=note)


__all__ = ["GapSaid", "GapMembers", "find", "read", "split"]
