"""Scoring one grounded instruction against its gold annotation: root-phrase and complete-tree.

Root phrase: the command's action, its referent set and its destination (relation and
landmark) all match. Complete tree: the root matches and every annotated gold phrase
appears in the parser's own tree (same label and span) with the gold grounding.
"""

from __future__ import annotations

from dataclasses import dataclass

from grounders.adcg.search import Hyp


@dataclass(frozen=True)
class Answer:
    action: str | None
    referents: tuple[int, ...]
    destination: dict[str, str] | None


def answer_of(best: Hyp | None) -> Answer:
    """The command a root hypothesis expresses."""
    if best is None:
        return Answer(None, (), None)
    if best.phrase.label != "VP":
        return Answer(None, best.g.objects(), None)
    patient = next((h for h in best.children if h.phrase.label == "NP"), None)
    dest_pp = next((h for h in best.children if h.phrase.label == "PP"), None)
    destination = None
    if dest_pp is not None and dest_pp.children:
        destination = {"relation": dest_pp.g.value, "landmark": dest_pp.children[0].g.key()}
    return Answer(best.g.value, patient.g.objects() if patient else (), destination)


def root_correct(best: Hyp | None, action, referents, destination) -> bool:
    a = answer_of(best)
    return a.action == action and sorted(a.referents) == sorted(referents) and a.destination == destination


def complete_correct(best: Hyp | None, gold: dict[str, str]) -> bool:
    if best is None:
        return False
    found = {f"{h.phrase.label}:{h.phrase.span[0]}:{h.phrase.span[1]}": h.g.key() for h in best.walk()}
    return all(found.get(k) == v for k, v in gold.items())


__all__ = ["Answer", "answer_of", "root_correct", "complete_correct"]
