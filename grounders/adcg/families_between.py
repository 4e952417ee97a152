"""Corpus templates for "between": an object between two others, and a place between two objects.

The landmark of "between" is a pair, an abstract symbol: a conjunction ("the red block
and the blue block", gold `group:a,b`, each conjunct gold `obj:a` / `obj:b`) or a plural
naming exactly two objects ("the two mugs", gold `objs:a,b`). A target is described only
when it is clearly the one between: its projection falls inside the segment joining the
pair, it lies close to that segment (relative to the pair's spacing), and every other
object of the same description lies well off it.

    btw_and       the block between the red block and the blue block
    btw_in        the cube in between the red one and the big green block
    btw_pair      the middle block between the two mugs (else a conjunction)
    place (verb)  put it between the red block and the blue block
"""

from __future__ import annotations

import math

from nltk import Tree

from grounders.adcg.pairs import between_geometry
from grounders.adcg.realize import Realizer, leaf, node
from grounders.adcg.symbols import Container
from world.space import BETWEEN_INSIDE
from world.space import BETWEEN_MAX_RATIO as MAX_RATIO
from world.space import BETWEEN_MIN_SPACING as MIN_SPACING
from world.space import BETWEEN_PLACE_SPACING as PLACE_SPACING

MIN_LEAD = 0.2  # how much farther (in units of the pair's spacing) the next candidate of that description must be


def _spacing(rz: Realizer, a: int, b: int) -> float:
    return math.dist(rz.geo.obj[a].position[:2], rz.geo.obj[b].position[:2])


def between_target(rz: Realizer, a: int, b: int, kind: str, color: str | None = None) -> int | None:
    """The one object of `kind` (and `color`) clearly between `a` and `b`, or None."""
    cands = []
    for i in rz.kind_set(kind, color):
        if i in (a, b):
            continue
        t, r = between_geometry(rz.geo, i, a, b)
        if BETWEEN_INSIDE[0] <= t <= BETWEEN_INSIDE[1]:
            cands.append((r, i))
    cands.sort()
    if not cands or cands[0][0] > MAX_RATIO or (len(cands) > 1 and cands[1][0] - cands[0][0] < MIN_LEAD):
        return None
    return cands[0][1]


def _setup(rz: Realizer) -> tuple[int, str | None, int, int] | None:
    """(target, colour word or None, a, b): a random target and a pair it is clearly between."""
    ids = rz.geo.ids
    if len(ids) < 3:
        return None
    target = rz.rng.choice(ids)
    o = rz.geo.obj[target]
    color = o.color if rz.rng.random() < 0.3 else None
    pairs = [(a, b) for a in ids for b in ids if a < b and target not in (a, b) and _spacing(rz, a, b) >= MIN_SPACING
             and between_target(rz, a, b, o.kind, color) == target]
    if not pairs:
        return None
    a, b = rz.rng.choice(pairs)
    return (target, color, b, a) if rz.rng.random() < 0.5 else (target, color, a, b)


def conjunction(rz: Realizer, a: int, b: int) -> Tree | None:
    """'the red block and the blue one': each conjunct singles out its object."""
    ta, tb = rz.np_object(a), rz.np_object(b)
    if ta is None or tb is None:
        return None
    return node("NP", ta, leaf("CC", "and"), tb, gold=Container("group", (a, b)).key())


def plural_pair(rz: Realizer, a: int, b: int) -> Tree | None:
    """'the two mugs', 'the red blocks': a plural that names exactly the pair, else None."""
    oa, ob = rz.geo.obj[a], rz.geo.obj[b]
    if oa.kind != ob.kind:
        return None
    color = oa.color if oa.color == ob.color and rz.rng.random() < 0.5 else None
    if sorted(rz.kind_set(oa.kind, color)) != sorted((a, b)):
        color = oa.color if oa.color == ob.color else None
        if color is None or sorted(rz.kind_set(oa.kind, color)) != sorted((a, b)):
            return None
    noun = rz.noun(oa.kind, plural=True)
    number = [rz.number(2)] if rz.rng.random() < 0.7 else []
    words = [leaf("DT", "the"), *number, *([leaf("JJ", color)] if color else []), *noun]
    return node("NP", *words, gold=f"objs:{min(a, b)},{max(a, b)}")


def _between_pp(rz: Realizer, landmark: Tree, prep: str | None = None) -> Tree:
    return rz.pp(prep or rz.rng.choice(["between", "between", "in_between"]), landmark, "between")


def _referring(rz: Realizer, landmark_of, prep: str | None = None) -> tuple[Tree, tuple[int, ...]] | None:
    setup = _setup(rz)
    if setup is None:
        return None
    target, color, a, b = setup
    landmark = landmark_of(rz, a, b)
    if landmark is None:
        return None
    o = rz.geo.obj[target]
    middle = [leaf("JJ", "middle")] if rz.rng.random() < 0.12 else []
    head = node("NP", *rz.det(), *middle, *([leaf("JJ", color)] if color else []), *rz.noun(o.kind))
    return node("NP", head, _between_pp(rz, landmark, prep), gold=f"obj:{target}"), (target,)


def btw_and(rz: Realizer):
    return _referring(rz, conjunction, "between")


def btw_in(rz: Realizer):
    """The same meaning in other words: 'in between'."""
    return _referring(rz, conjunction, "in_between")


def btw_pair(rz: Realizer):
    """'between the two mugs' where the scene has such a pair, else a conjunction: every
    family teaches the conjunction, so none held out leaves the grammar without it."""
    return _referring(rz, lambda r, a, b: plural_pair(r, a, b) or conjunction(r, a, b))


def place_between(rz: Realizer, patient: Tree, exclude: int | None) -> tuple[Tree, dict[str, str]] | None:
    """'put it between the red block and the blue block': the destination is the pair."""
    ids = [i for i in rz.geo.ids if i != exclude]
    pairs = [(a, b) for a in ids for b in ids if a != b and _spacing(rz, a, b) >= PLACE_SPACING]
    if not pairs:
        return None
    a, b = rz.rng.choice(pairs)
    landmark = (plural_pair(rz, a, b) if rz.rng.random() < 0.25 else None) or conjunction(rz, a, b)
    if landmark is None:
        return None
    gold = landmark.gold
    dest = _between_pp(rz, landmark)
    verb = rz.rng.choice(["put", "put", "place", "set", "move"])
    tree = node("S", node("VP", leaf("VB", verb), patient, dest, gold="place"))
    return tree, {"relation": "between", "landmark": gold}


__all__ = ["btw_and", "btw_in", "btw_pair", "place_between", "between_target", "conjunction", "plural_pair"]

