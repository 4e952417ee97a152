"""Blocks named by what they touch, as people set them by hand (issue 13): "the orange cube that's
jammed right up against the purple one", "which red block is pushed up against a white?", "the yellow
one kind of touching the red", "the block which touches its neighbour at the right", "the two in the
far row who are touching each other".

`split(text)` finds the contact phrase and returns the description (`head`) and what it touches
(`landmark`: a noun phrase, "its neighbour" with the side it is on, or each other). `read` keeps, of
the candidates the head's noun phrase compares (exclusions.candidates), those whose faces meet one of
the landmark's candidates within space.TOUCH_GAP (side by side, not one on the other), and grounds the
head with the others excluded, so that superlatives and places rank among the touching ones. None
when no contact phrase is said, a place verb makes it a destination ("push it up against the mug"),
or no candidate touches: the plain reading goes on.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, replace

from grounders import lexicon as lx
from grounders.adcg.symbols import Geometry
from grounders.base import Grounding
from world import space
from world.scene import Scene

_CONTACT = re.compile(
    r"(?<!\bnot)(?<!n't)\s*,?\s*(?:\b(?:that\s+is|that's|thats|which\s+is|who\s+is|who\s+are|that\s+are|which\s+are|"
    r"which|that|who|is|are)\s+)?(?:(?:kind|sort)\s+of\s+|kinda\s+|sorta\s+)?(?:(?:is|are)\s+)?"
    r"(?:(?:pushed|jammed|snug|snugly|snuggled|pressed|butted|squeezed|shoved|packed|tucked|sitting|set|placed|sat|"
    r"lying|standing)\s+)?(?:(?:right|hard|flush|tight|tightly|up|close|directly|snug)\s+)*"
    r"(?:\b(?P<verb>(?:up\s+)?against|touching|touches|touch|in\s+contact\s+with|butting\s+up\s+to|abutting)"
    r"(?:\s+(?:to|with))?\s+"
    r"(?P<lm>each\s+others?|one\s+another|(?:the|a|an|its|their|one|another|some|any)\b[^,;:!?()\u2014]*?)"
    r"|\b(?P<together>(?:(?:pushed|jammed|butted|pressed|squeezed|packed|shoved|set|placed|snuggled|huddled)\s+)?"
    r"(?:(?:up|right|flush|tight|tightly|close|closer|snug)\s+)*together|touching|touch)(?:\s+(?:each\s+other|one\s+another))?)"
    r"(?=\s*(?:[,;:!?()\u2014]|\.(?:\s|$)|\s-+\s|$)|\s+(?:not|but|except|rather|please|pls|thanks)\b"
    rf"|\s+(?:(?:now|then|and|so)\s+)?(?:{lx.verb_alternation()})\b)")
_NEIGHBOUR = re.compile(r"^(?:its|their|the|a)\s+neighbou?rs?\b(?:\s+(?:on|at|to)\s+(?:the\s+|its\s+|my\s+)?"
                        r"(?P<side>left|right)(?:[\s-]hand)?(?:\s+side)?)?(?:\s+side)?$")
_CONTRAST = re.compile(r"\s*(?:[,;\u2014]|\s-+)\s*(?:but\s+)?not\b.*$")
_NEGATED = re.compile(r"(?:\bnot|n't|\bnever|\bno|\bisnt|\barent|\bnt)\s*(?:(?:that|which|is|are|really|quite|actually)\s+)*$")
_STRUCTURE_OF = re.compile(r"\b(?:" + lx.alternation(lx.CONTAINER_WORDS) + r")\s+of\s+(?:[\w-]+\s+)?"
                           r"(?:blocks|cubes|ones|boxes)\s*(?:that|which|who)?\s*(?:are|is)?\s*$")
# The contact phrase said of a landmark: after a relation word and the landmark's noun group
_LANDMARK_BEFORE = re.compile(r"\b(?:of|behind|beside|near|next\s+to|in\s+front\s+of|above|below|under|beneath|on|from|than|by)"
                              r"\s+(?:the|a|an|that|this)\s+(?:[\w-]+\s+){0,2}?(?:one|block|cube|box|thing)\s*$")
_EACH_OTHER = re.compile(r"^(?:each\s+others?|one\s+another)$")


@dataclass(frozen=True)
class Contact:
    """`head` the description of what touches; `landmark` what it touches (None: a neighbour in its line,
    or each other); `side` the neighbour's side ("left" / "right") where said; `mutual` for each other."""

    head: str
    landmark: str | None
    side: str | None = None
    mutual: bool = False
    phrase: str = ""


def split(text: str) -> Contact | None:
    """The contact phrase in `text`, or None."""
    m = _CONTACT.search(text)
    if m is None:
        return None
    if _NEGATED.search(text[:m.start() + len(m[0]) - len(m[0].lstrip(" ,"))]):
        return None  # "the one that isn't touching another": negation.py's
    if _LANDMARK_BEFORE.search(text[:m.start()]):
        return None  # "the block right of the one that touches the can": the landmark's, a chain's
    head = (text[:m.start()] + " , " + text[m.end():]).strip(" ,")
    words = text.split()
    if not re.search(r"[a-z]", text[:m.start()]) or (
            (m["verb"] or "").endswith("against") and any(lx.ACTION_WORDS.get(w) == "place" for w in words)):
        return None
    if m["together"]:  # "the two pushed up tight together", "the blocks that are touching": each other
        before = text[:m.start()]
        if not re.search(r"\b(?:two|2|pair|both|couple|blocks|ones|cubes)\b", before) or _STRUCTURE_OF.search(before):
            return None  # "the row of blocks that are touching": the touching row, structure_words.py's
        return Contact(head, None, mutual=True, phrase=m[0].strip(" ,"))
    lm = " ".join(m["lm"].split())
    if _EACH_OTHER.match(lm):
        return Contact(head, None, mutual=True, phrase=m[0].strip(" ,"))
    n = _NEIGHBOUR.match(lm)
    if n is not None:
        return Contact(head, None, side=n["side"], phrase=m[0].strip(" ,"))
    if re.match(r"^(?:another|one)$", lm):
        return Contact(head, None, mutual=True, phrase=m[0].strip(" ,"))
    return Contact(head, lm, phrase=m[0].strip(" ,"))


_CLAUSES = re.compile(r"\s*(?:[,;:\u2014]|\s-+\s|\.\s)\s*")
_OF_PAIR = re.compile(r"^(?:(?:and|so|now|then)\s+)?(?:of|from|out\s+of)\s+(?:that|this|the|those|these)\s+(?:touching\s+)?"
                      r"(?:pair|two|2|couple)(?:\s+of\s+(?:them|blocks))?\s*")


def _pick_clause(head: str) -> str | None:
    """The last clause of a statement about a touching pair when it picks one ("take the one further
    from me"), without "of that pair"; None when the head is one clause."""
    clauses = [c for c in _CLAUSES.split(head) if c.strip()]
    if len(clauses) < 2:
        return None
    last = _OF_PAIR.sub("", clauses[-1].strip())
    if not last and len(clauses) >= 2:
        return None
    return last if any(w in lx.ACTION_WORDS or w in lx.DIRECTION_WORDS for w in last.split()) else None


def touches(geo: Geometry, a: int, b: int) -> bool:
    """Side by side with their faces within space.TOUCH_GAP (not one on the other)."""
    return a != b and not geo.stacked(a, b) and geo.face_gap(a, b) <= space.TOUCH_GAP


def read(text: str, scene: Scene, pool_of: Callable[[str], list[int]],
         ground: Callable[[str, frozenset[int]], Grounding]) -> Grounding | None:
    """The head grounded among its candidates that touch the landmark (`pool_of(phrase)`: the ids a
    noun phrase compares; `ground(text, exclude)`: a grounding with those ids excluded), or None."""
    said = split(text)
    if said is None:
        return None
    geo = Geometry(scene)
    pick = _pick_clause(said.head) if said.mutual else None
    # "the two in the column that are touching, pick the near one": the pair is the statement's
    pool = pool_of(said.head[:said.head.rfind(pick)].strip(" ,") if pick else said.head)
    if said.mutual:
        touching = [i for i in pool if any(touches(geo, i, j) for j in pool)]
    elif said.landmark is None:  # "touches its neighbour at the right": the one beside it on that side
        def beside(i: int, j: int) -> bool:
            lead = geo.coord(j, said.side, "user") - geo.coord(i, said.side, "user") if said.side else 1.0
            return lead > 0
        touching = [i for i in pool if any(touches(geo, i, j) and beside(i, j) for j in geo.ids)]
    else:
        marks = set(pool_of(said.landmark)) - set(pool) or set(pool_of(said.landmark))
        touching = [i for i in pool if any(touches(geo, i, j) for j in marks if j != i)]
    if not touching or (said.mutual and len(touching) == len(pool)):
        return None  # all of them touch: "each other" picks none out, the plain reading goes on
    g = ground(said.head, frozenset(pool) - set(touching))
    if pick is not None and (g.ambiguous or not set(g.referents) <= set(touching)):
        # "two of them touch each other - of that pair, take the one further from me": the pick alone
        g = ground(pick, frozenset(scene.ids) - set(touching))
    if (not g.referents or g.reason) and _CONTRAST.search(said.head):
        # "the orange one up against the purple one - not the one further down": the contrast restates it
        contrast = _CONTRAST.search(said.head)[0].strip(" ,;-\u2014")
        g = ground(_CONTRAST.sub("", said.head), frozenset(pool) - set(touching))
        g = replace(g, notes=g.notes + (f"left out {contrast!r}: the contact already says which",))
    if not g.referents or not set(g.referents) <= set(touching):
        return None
    note = f"read {said.phrase!r}: of {', '.join(map(str, pool))}, only {', '.join(map(str, touching))} touch(es) it"
    survivors = [i for i in g.probabilities if i in touching]
    if g.ambiguous and not g.reason and len(touching) == 1 and survivors == touching:
        g = replace(g, ambiguous=False, confidence=max(g.confidence, 0.5))
    return replace(g, notes=g.notes + (note,))


__all__ = ["Contact", "split", "touches", "read"]
