"""Scoring one grounded instruction against its gold annotation: root-phrase and complete-tree.

Root phrase: the command's action, its referent set and its destination (relation and
landmark) all match. Complete tree: the root matches and every annotated gold phrase
appears in the parser's own tree (same label and span) with the gold grounding. `accuracy`
sums both over examples (evaluate.py and train.py both call it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from grounders.adcg.search import Hyp, SearchConfig

if TYPE_CHECKING:
    from grounders.adcg.corpus import Example
    from grounders.adcg.model import Model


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


def score(model: Model, ex: Example, cfg: SearchConfig) -> tuple[bool, bool, bool]:
    """(root correct, complete tree correct, search finished) for one instruction."""
    an = model.analyze(ex.text)
    if an.root is None:
        return False, False, True
    res = model.search(an.root, ex.scene(), cfg)
    if not res.finished:
        return False, False, False
    root = root_correct(res.best, ex.action, ex.referents, ex.destination)
    return root, root and complete_correct(res.best, ex.gold), True


def accuracy(model: Model, examples: list[Example], mode: str = "adcg", cfg: SearchConfig | None = None) -> dict:
    """Root-phrase and complete-tree accuracy (and unfinished searches) over `examples`."""
    cfg = cfg or SearchConfig(mode=mode)
    got = [score(model, ex, cfg) for ex in examples]
    n = max(1, len(got))
    done = [g for g in got if g[2]]
    return {"root": round(sum(g[0] for g in got) / n, 4), "complete": round(sum(g[1] for g in got) / n, 4),
            "n": len(got), "dnf": len(got) - len(done),
            "root_finished": round(sum(g[0] for g in done) / max(1, len(done)), 4),
            "complete_finished": round(sum(g[1] for g in done) / max(1, len(done)), 4)}

__all__ = ["Answer", "answer_of", "root_correct", "complete_correct", "score", "accuracy"]
