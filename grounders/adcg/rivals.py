"""A structure named where the table has another of its kind that fits the words alike ("the row" over
two rows, "point at the tower" over two towers): the grounding keeps its plain referent, the first
structure found, and reports the rival so that only the answer the person gets asks which one.

Inside the grounder the plain reading stands: a scope ("in the row, ..."), a structure phrase a reader
grounds on its own (gap_words, framing, the placed scope) or a fallback that retries on an ambiguous
reading would otherwise lose the plain referent for a question that the whole sentence settles. So
`_core` only notes the rival (`note`), and `reported` makes the finished grounding ambiguous when the
note still speaks of its referents.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

from grounders import lexicon as lx
from grounders.adcg.search import Hyp
from grounders.adcg.symbols import Geometry
from grounders.base import Grounding
from world.scene import Scene

# words that rank structures by where they stand: a place, a person, an ordinal
RANKING = (set(lx.DIRECTION_WORDS) | set(lx.ME_WORDS) | set(lx.YOU_WORDS)
           | set(lx.ORDINAL_WORDS) | set(lx.SIZE_SUPERLATIVES))
RIVAL_MARK = "rival structure for"
RIVAL_MIN_MEMBERS = 3  # two strays lined up are no rival to a row of four (towers of two are towers)
RIVAL_CONFIDENCE = 0.5  # at most this sure: one of two alike structures, chosen by the search order


def rival(hyps: list[Hyp], best: Hyp | None, patient: Hyp | None, patient_of: Callable[[Hyp], Hyp | None],
          ratio: float, scene: Scene) -> Hyp | None:
    """Another reading naming a structure of the patient's type, with none of its members, at least
    `ratio` times as probable over the whole reading, and one a person would name (well formed, at
    least RIVAL_MIN_MEMBERS long or as long as the patient's); None when the patient is no structure
    (a set of objects, "the two middle blocks", is the member phrase's own question) or none is."""
    if best is None or patient is None or patient.g.kind != "container":
        return None
    said = [t.word for t in patient.phrase.all_tokens()]
    if any(w in RANKING for w in said):
        return None  # a place or a person ranks the structures: the search's choice stands
    counted = [lx.number_of(w) for w in said if w != "one" and lx.number_of(w)]
    sized = any(w in lx.EXTENT_WORDS for w in said)  # "the long row": a rival as long is still one
    colours = {lx.COLOR_WORDS[w] for w in said if w in lx.COLOR_WORDS}
    mine = patient.g.value
    geo = None
    for h in hyps:
        other = patient_of(h)
        if (h is best or other is None or other.g.kind != "container" or other.g.value.type != mine.type
                or set(other.g.value.members) & set(mine.members) or h.logp < best.logp + math.log(ratio)
                or (mine.type in ("row", "column")
                    and len(other.g.value.members) < min(RIVAL_MIN_MEMBERS, len(mine.members)))):
            continue
        n = len(other.g.value.members)
        if (colours and not all(scene.by_id(i).color in colours for i in other.g.value.members)) or (
                counted and n != counted[-1]) or (sized and n != len(mine.members)):
            continue
        geo = geo or Geometry(scene)
        if geo.well_formed_one(other.g.value):
            return other
    return None


def note(referents: tuple[int, ...], said: str, other: Hyp, mine: Hyp) -> str:
    """The note `reported` reads: the referents it is about, then why."""
    return f"{RIVAL_MARK} {sorted(referents)}: '{said}' fits {other.g} as well as {mine.g}"


def reported(g: Grounding) -> Grounding:
    """The finished grounding, ambiguous when a rival was noted for exactly its referents."""
    if g.ambiguous or not g.referents:
        return g
    mark = f"{RIVAL_MARK} {sorted(g.referents)}:"
    if not any(n.startswith(mark) for n in g.notes):
        return g
    return replace(g, ambiguous=True, confidence=min(g.confidence, RIVAL_CONFIDENCE))


__all__ = ["RIVAL_MARK", "rival", "note", "reported"]
