"""A structure named first as the set the rest of the sentence picks from (issue 13's chains).

    "in the big clump, the one right of the one closest to me"
    "of the blocks in the back row, the one left of the red one"
    "from the short row take the block nearest to the cluster"
    "looking at the column on my right, take the block in it nearest to me"

Everything said after the scope is read among the scope's members: each superlative ("closest to
me") and each landmark named only by its place ("the one closest to me" in "the one right of the
one closest to me") is ranked inside the structure, not over the whole table. `split` finds the
scope and the rest; the ADCG grounder grounds the scope, then the rest on `sub_scene` (the members
alone); where the rest names a landmark outside the scope ("the block closest to the little
cluster"), it grounds the rest on the whole table with every other object excluded as its referent.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from grounders import asides
from grounders import lexicon as lx
from grounders.adcg.symbols import Geometry
from world.scene import Scene

# Nouns that name a set of objects as one thing, beyond the lexicon's containers ("the pair", "the grid").
_SET_NOUNS = {"pair", "pairs", "trio", "grid", "cluster", "clusters", "set"}
_SCOPE_NOUNS = set(lx.CONTAINER_WORDS) | set(lx.PLURAL_NOUNS) | _SET_NOUNS
_ACTIONS = lx.verb_alternation()
_LEAD = re.compile(r"^\s*(?:(?:ok|okay|so|now|right|then)\s*,?\s+)?(?:(?:in|of|from|among|amongst|out\s+of|within|inside|"
                   r"along|looking\s+at|at|for)\s+)?")
_BREAK = re.compile(rf"\s*(?:[,;:\u2014\u2013]|\s-\s)\s*|\s+(?=(?:(?:please|pls|could\s+you|can\s+you|now|then)\s+)?"
                    rf"(?:{_ACTIONS})\b)")
# "in it", "of them", "from that one": the scope said again inside the rest
_BACK = re.compile(r"\s+(?:in|of|from|among|inside|within)\s+(?:it|them|that(?:\s+one)?|there|those)\b")
_NOT_A_SCOPE = re.compile(r"\b(?:not|except|but|then|and|it|its)\b")
_NUMBERS = lx.alternation(w for w in lx.NUMBER_WORDS if w.isalpha() and w != "one")
_COUNTED = re.compile(rf"^the\s+(?P<n>{_NUMBERS}|\d+)\s+(?:(?:blocks|ones|cubes|things|objects)\s+)?(?:in|of|from)\s+"
                      r"(?:the|that|this)\s+(?P<rest>(?:[a-z]+\s+){0,2}?(?:" + lx.alternation(lx.CONTAINER_WORDS)
                      + r"))$")
_NEXT = re.compile(r"^(?:then|and|after|before|next|but|though|although|except|not)\b")


@dataclass(frozen=True)
class Scoped:
    """`scope` names the structure or set ("the big clump"); `rest` what to pick from it."""

    scope: str
    rest: str


def _acts(words: list[str]) -> bool:
    """Whether the would-be scope names an action: a verb, or "stack" / "pile" as one ("stack it on ...");
    "stack on my right, middle one" names the stack."""
    nouns = set(lx.CONTAINER_WORDS)
    return any(w in lx.ACTION_WORDS and (w not in nouns or (k + 1 < len(words) and words[k + 1] in _VERB_OBJECTS))
               for k, w in enumerate(words))


_VERB_OBJECTS = {"the", "a", "an", "it", "them", "this", "that", "these", "those", "all", "every", "each", "my", "your"}


def split(text: str) -> Scoped | None:
    """'in the big clump, the one right of the one closest to me' -> Scoped('the big clump', 'the one
    right of the one closest to me'); None when the text does not open with a structure or a set
    (a plural, "the two mugs"), or names an action, a negation or a pronoun inside it."""
    lead = _LEAD.match(text)
    body = text[lead.end():]
    brk = _BREAK.search(body)
    if brk is None or brk.start() == 0:
        return None
    scope, rest = body[:brk.start()].strip(), body[brk.end():].strip()
    words = re.findall(r"[a-z]+", scope)
    preposition = lead.group(0).strip() != ""
    if (not words or len(words) > 8 or not set(words) & _SCOPE_NOUNS or _acts(words)
            or _NOT_A_SCOPE.search(scope) or not rest or _NEXT.match(rest)):
        return None
    if not preposition and not set(words) & (set(lx.CONTAINER_WORDS) | _SET_NOUNS):
        return None  # "the blocks, all of them": a bare plural first is a list, not a scope
    if not re.search(r"[a-z]", rest):
        return None
    if scope.split()[0] not in ("the", "that", "this", "those", "these", "my", "your"):
        scope = "the " + scope
    counted = _COUNTED.match(scope)
    if counted:  # "the three in that cluster": the cluster of three
        scope = f"the {counted['rest']} of {counted['n']}"
    rest = re.sub(r"\bits\b", "the", _BACK.sub("", f" {rest} "))  # "take its top block": the scope's
    return Scoped(scope, rest.strip(" ,.;:"))


_ORDINALS = lx.alternation(w for w in lx.ORDINAL_WORDS if " " not in w)
_CONTAINER_RE = lx.alternation(lx.CONTAINER_WORDS)
_PLAIN = r"(?:(?!(?:in|of|from|on|at|the|that|this|and|but|not)\b)[a-z-]+\s+)"  # a structure's own words ("crooked")
_MEMBER_THEN_PLACED = re.compile(
    rf"^(?P<verb>(?:(?:please|pls|could\s+you|can\s+you)\s+)?(?:(?:{_ACTIONS})\s+(?:up\s+)?)?)"
    rf"(?P<member>(?:(?:the|a)\s+|(?=(?:{_ORDINALS})\b)).+?)\s+(?:in|of|from|on|at|along)\s+"
    rf"(?P<scope>(?:the|that|this)\s+{_PLAIN}{{0,3}}?(?:{_CONTAINER_RE})\s+(?P<place>(?!of\b)[a-z].*?))\s*[.!?]*$")


@dataclass(frozen=True)
class Placed:
    """A member said before its structure and the structure's place: `text` with the structure first
    ("in the row nearest me, the second block from the left"), the structure with its place (`scope`)
    and without it (`bare`: "the row")."""

    text: str
    scope: str
    bare: str

    def rivals(self, scene: Scene) -> int:
        """How many structures the bare words fit (well-formed ones of the type named; of the colour
        said, where one is): one, and the place picks nothing out."""
        words = re.findall(r"[a-z]+", self.bare)
        types = {lx.CONTAINER_WORDS[w] for w in words if w in lx.CONTAINER_WORDS}
        if "line" in words or "lines" in words:
            types.add("column")
        colours = {lx.COLOR_WORDS[w] for w in words if w in lx.COLOR_WORDS}
        geo = Geometry(scene)
        return sum(1 for t in types for c in geo.well_formed(t)
                   if not colours or all(geo.obj[i].color in colours for i in c.members))


def placed_first(text: str) -> Placed | None:
    """'the second block from the left in the row nearest me' read with its structure first: a structure
    named by where it stands ("the stack on the right", "the line closest to me") said after its member,
    as the scope it is; for a grounder to try when the plain reading, which may hang the place on the
    member, leaves no single answer. None when no structure with a place follows."""
    m = _MEMBER_THEN_PLACED.match(asides.shapes(text)[0].strip())
    if m is None or _NOT_A_SCOPE.search(m["scope"]):
        return None
    bare = m["scope"][:len(m["scope"]) - len(m["place"])].strip()
    return Placed(f"in {m['scope']}, {m['verb']}{m['member']}", m["scope"], bare)


_ALONG = set(lx.ORDINAL_WORDS) | {"middle", "centre", "center", "top", "bottom", "end", "ends", "before", "after", "next"}


def counts_along(rest: str) -> bool:
    """Whether the rest counts or places along the structure ("the second block", "the top one", "the
    middle one"): the structure's own order says which, so the rest is read as a member of it, not
    among its members laid loose on the table."""
    words = re.findall(r"[a-z0-9_-]+", rest)
    return any(w in _ALONG or w.replace("-", "_") in _ALONG for w in words)


def member_of(said: Scoped) -> str | None:
    """'stack on my right, middle one' -> 'the middle one of the stack on my right': a member placed along
    its structure (counts_along), said as one noun phrase the grammar reads whole; None when the rest
    names a structure or a landmark of its own."""
    rest = said.rest.strip()
    words = rest.split()
    if (not words or names_structure(rest) or set(words) & (set(lx.RELATION_WORDS) | {"of", "in", "from", "at"})
            or set(words) & set(lx.ACTION_WORDS) or _BREAK.search(rest)):
        return None  # "..., take its top block": the command's own reading
    if words[0] not in ("the", "that", "this"):
        rest = "the " + rest
    if not set(words) & (set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS)):
        rest += " one"  # "the stack on my right, bottom"
    return f"{rest} of {said.scope}"


def names_structure(rest: str) -> bool:
    """Whether the rest names a structure of its own ("the block closest to the little cluster"): its
    landmark then lies outside the scope, so the rest is read on the whole table."""
    return bool(set(re.findall(r"[a-z]+", rest)) & (set(lx.CONTAINER_WORDS) | _SET_NOUNS))


def sub_scene(scene: Scene, members: frozenset[int] | set[int]) -> Scene:
    """The scene with only `members` on the table (the structures the generator recorded, where all
    their members are kept); the person stands where they stood."""
    kept = tuple(o for o in scene.objects if o.id in members)
    structures = {t: [s for s in lists if set(s) <= members] for t, lists in scene.structures.items()}
    return replace(scene, objects=kept, structures={t: s for t, s in structures.items() if s})


__all__ = ["member_of", "Placed", "Scoped", "split", "placed_first", "names_structure", "counts_along", "sub_scene"]
