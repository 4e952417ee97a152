"""Bottom-up beam search over the phrase tree: DCG (exhaustive abstract space) and ADCG (eq. 5).

    for phrase in tree, children first:                          (paper sec. 3.3)
        for each of the `beam` best assignments of the children's groundings:
            concrete: p(phi | object / direction / person, phrase, children)
            abstract: ADCG: seed O(i) = objects with p >= threshold (or the top n when the
                            phrase states n, eq. 4); score only containers built from O(i)
                      DCG:  score every subset of >= 2 objects x every container type
            keep the phrase's hypotheses (grounding, log-probability)
        keep the `beam` best hypotheses of the phrase
    the root's best hypothesis grounds the command

Both modes use the same factors and features; they differ only in the abstract space.
`SearchResult.n_symbols` counts every symbol a factor scored. The DCG stops when its
time cap passes and says so (`finished=False`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

from grounders import lexicon as lx
from grounders.adcg.factors import Factors
from grounders.adcg.features import (
    Child,
    action_features,
    container_features,
    container_geometry,
    container_wording,
    direction_features,
    make_view,
    object_features,
    relation_features,
)
from grounders.adcg.groundings import G, describe_words
from grounders.adcg.phrases import Phrase, is_conjunction
from grounders.adcg.symbols import (
    ACTIONS,
    CONTAINER_TYPES,
    DIRECTIONS,
    FRAMES,
    Container,
    Geometry,
    adcg_containers,
    dcg_subsets,
)
from grounders.labels import named_ids
from grounders.lexicon import RELATIONS

DIRECTION_SYMBOLS = [G("dir", (d, f)) for d in DIRECTIONS for f in FRAMES] + [G("person", "user"), G("person", "robot")]
FLOOR = 1e-6
LABEL_HIT, LABEL_MISS = 0.99, 0.01  # an NP that names a label: its object, and at most this for the rest


@dataclass(frozen=True)
class SearchConfig:
    mode: str = "adcg"  # adcg | dcg
    beam: int = 4
    threshold: float = 0.75  # eq. 4's p_T: objects at least this probable seed the abstract space
    time_cap: float = 30.0  # seconds; the DCG marks a run that passes it "did not finish"
    # Objects the command's own noun phrase may not mean ("the block that is not red": the red
    # ones), so superlatives and ordinals rank among the rest (grounders/adcg/negation.py).
    exclude: frozenset[int] = frozenset()


@dataclass(frozen=True)
class Hyp:
    """One grounding of one phrase, with its children's hypotheses."""

    phrase: Phrase
    g: G
    logp: float
    p: float
    children: tuple[Hyp, ...] = ()
    object_probs: dict[int, float] | None = None

    def walk(self):
        for child in self.children:
            yield from child.walk()
        yield self


@dataclass
class SearchResult:
    best: Hyp | None
    hyps: list[Hyp]
    n_symbols: int = 0
    n_phrases: int = 0
    finished: bool = True
    seconds: float = 0.0
    notes: list[str] = field(default_factory=list)


class _Run:
    def __init__(self, factors: Factors, geo: Geometry, cfg: SearchConfig) -> None:
        self.f, self.geo, self.cfg = factors, geo, cfg
        self.n_symbols, self.finished = 0, True
        self.deadline = time.perf_counter() + cfg.time_cap
        self.shapes: dict[tuple[str, tuple[int, ...]], dict[str, float]] = {}
        self.target: tuple[str, tuple[int, int]] | None = None  # the patient NP's key, where `exclude` applies

    def phrase(self, ph: Phrase) -> list[Hyp]:
        kids = [self.phrase(c) for c in ph.children]
        if ph.label == "PP":
            return self._pp(ph, kids)
        if ph.label == "VP":
            return self._vp(ph, kids)
        return self._np(ph, kids)

    def _combos(self, kids: list[list[Hyp]]) -> list[tuple[Hyp, ...]]:
        combos: list[tuple[Hyp, ...]] = [()]
        for hyps in kids:
            combos = sorted((c + (h,) for c in combos for h in hyps), key=lambda c: -sum(h.logp for h in c))
            combos = combos[: self.cfg.beam]
        return combos

    def _top(self, hyps: list[Hyp]) -> list[Hyp]:
        return sorted(hyps, key=lambda h: -h.logp)[: self.cfg.beam]

    def _pp(self, ph: Phrase, kids: list[list[Hyp]]) -> list[Hyp]:
        out = []
        for combo in self._combos(kids) if kids else [()]:
            landmark = combo[0] if combo else None
            base = sum(h.logp for h in combo)
            pair = landmark is not None and is_conjunction(landmark.phrase)
            for rel in RELATIONS:
                p = self.f.prob(relation_features(ph.words, rel, landmark.g if landmark else None, pair))
                self.n_symbols += 1
                out.append(Hyp(ph, G("rel", rel), base + math.log(max(p, FLOOR)), p, combo))
        return self._top(out)

    def _vp(self, ph: Phrase, kids: list[list[Hyp]]) -> list[Hyp]:
        out = []
        for combo in self._combos(kids):
            has_dest = any(h.phrase.label == "PP" for h in combo)
            pronoun = any(h.g.kind == "it" for h in combo)
            base = sum(h.logp for h in combo)
            for action in ACTIONS:
                p = self.f.prob(action_features(ph.words, action, has_dest, pronoun))
                self.n_symbols += 1
                out.append(Hyp(ph, G("action", action), base + math.log(max(p, FLOOR)), p, combo))
        return self._top(out)

    def _np(self, ph: Phrase, kids: list[list[Hyp]]) -> list[Hyp]:
        desc = describe_words(ph.words, ph.tags)
        if desc.pronoun:
            return [Hyp(ph, G("it"), 0.0, 1.0)]
        out: list[Hyp] = []
        for combo in self._combos(kids):
            out += self._np_combo(ph, desc, combo)
        return self._top(out)

    def _np_combo(self, ph: Phrase, desc, combo: tuple[Hyp, ...]) -> list[Hyp]:
        children = [as_child(h) for h in combo]
        base = sum(h.logp for h in combo)
        view = make_view(desc, children, self.geo)
        excluded = self.cfg.exclude if self.cfg.exclude and ph.key() == self.target else frozenset()
        if excluded:
            view.pool = [i for i in view.pool if i not in excluded] or view.pool
        feats = object_features(desc, view, self.geo)
        p_obj = {i: (FLOOR if i in excluded else self.f.prob(f)) for i, f in feats.items()}
        named = named_ids(ph.words)
        if named:  # a label is a name (grounders/labels.py): it picks its object whatever else is said
            p_obj = {i: LABEL_HIT if i in named else min(p, LABEL_MISS) for i, p in p_obj.items()}
        p_dir = [(self.f.prob(direction_features(desc, s)), s) for s in DIRECTION_SYMBOLS]
        self.n_symbols += len(p_obj) + len(p_dir)
        numbers = [d.number for d in [desc] + [c.desc for c in children if c.desc] if d.number]
        scored = self._containers(desc, children, p_obj, numbers[0] if numbers else None)
        best_c = scored[0][0] if scored else 0.0
        best_d = max(p_dir, key=lambda t: t[0])
        best_o = max(p_obj.values(), default=0.0)

        def hyp(g: G, p: float) -> Hyp:
            return Hyp(ph, g, base + math.log(max(p, FLOOR)), p, combo, p_obj)

        # The abstract factor decides, but a container noun ("the pile") lowers the bar: the
        # factor's probabilities are calibrated against near-miss containers, not objects.
        if scored and (best_c > 0.5 or (desc.container and best_c >= 0.05)) and best_c >= min(best_d[0], 0.5):
            return [hyp(G("container", c), p) for p, c in scored[: self.cfg.beam]]
        if best_d[0] > 0.5 and best_d[0] > best_o:
            return [hyp(s, p) for p, s in sorted(p_dir, key=lambda t: -t[0])[: self.cfg.beam]]
        ranked = sorted(p_obj.items(), key=lambda kv: (-kv[1], kv[0]))
        if desc.plural:
            # No number stated: every object about as probable as the best one.
            top = ranked[0][1] if ranked else 0.0
            n = desc.number or max(1, sum(p > 0.5 or p >= 0.5 * top for _, p in ranked))
            chosen = ranked[:n]
            p = math.exp(sum(math.log(max(q, FLOOR)) for _, q in chosen) / len(chosen))
            return [hyp(G("objs", tuple(sorted(i for i, _ in chosen))), p)]
        return [hyp(G("obj", i), p) for i, p in ranked[: self.cfg.beam]]

    def _containers(self, desc, children, p_obj: dict[int, float], number: int | None) -> list[tuple[float, Container]]:
        wording = container_wording(desc, children, self.geo)
        # "the orange row", "the blue line": a stated colour is the members' own (never overridden)
        colored = set(wording.colors) if wording.colors and wording.conjuncts is None else None
        if self.cfg.mode == "dcg":
            space = (Container(t, self.geo.order(t, s)) for s in dcg_subsets(self.geo.ids) for t in CONTAINER_TYPES
                     if colored is None or all(self.geo.obj[i].color in colored for i in s))
        else:
            seed = [i for i, p in p_obj.items() if p >= self.cfg.threshold]
            if number and len(seed) < number:
                seed = [i for i, _ in sorted(p_obj.items(), key=lambda kv: -kv[1])[:number]]
            if colored is not None:
                seed = [i for i in seed if self.geo.obj[i].color in colored] or seed
            if wording.kinds and wording.conjuncts is None:  # "the line of three mugs": its members are mugs
                seed = [i for i in seed if self.geo.obj[i].kind in wording.kinds] or seed
            space = adcg_containers(seed, self.geo, number, whole=desc.conjunction)
            if wording.either_line and not any(c.type == "row" for c in space):
                # "the blue line" where the blue blocks run toward the person: no row to prefer, the column is the line
                wording = replace(wording, container="column", either_line=False)
            if wording.container == "tower" and set(desc.stems) & _HEAP_STEMS and not any(
                    c.type == "tower" and (not number or len(c.members) == number) for c in space):
                # "the blue pile of four" where four blue blocks lie together on the table: a pile is a heap there
                wording = replace(wording, container="group")
            space = iter(space)
        scored = []
        for k, c in enumerate(space):
            if k % 512 == 0 and time.perf_counter() > self.deadline:
                self.finished = False
                break
            shape = self.shapes.get((c.type, c.members))
            if shape is None:
                shape = self.shapes[(c.type, c.members)] = container_geometry(c, self.geo)
            scored.append((self.f.prob(container_features(wording, c, self.geo, shape)), c))
        self.n_symbols += len(scored)
        scored.sort(key=lambda t: -t[0])
        return scored


_HEAP_STEMS = frozenset(lx.stem(w) for w in ("pile", "piles"))  # a tower's word that a heap on the table is called too


def as_child(h: Hyp) -> Child:
    """A child PP hypothesis as its parent NP sees it: relation, landmark, landmark's words."""
    if h.phrase.label != "PP":
        return Child("", h.g, describe_words(h.phrase.words, h.phrase.tags))
    landmark = h.children[0] if h.children else None
    desc = describe_words(landmark.phrase.words, landmark.phrase.tags) if landmark is not None else None
    return Child(h.g.value if h.g.kind == "rel" else "", landmark.g if landmark else None, desc)


def patient_key(root: Phrase) -> tuple[str, tuple[int, int]] | None:
    """The key of the phrase naming what the command acts on: a bare NP, or the VP's first NP."""
    if root.label == "NP":
        return root.key()
    np_ = next((c for c in root.children if c.label == "NP"), None) if root.label == "VP" else None
    return np_.key() if np_ is not None else None


def search(root: Phrase, factors: Factors, geo: Geometry, cfg: SearchConfig | None = None) -> SearchResult:
    """Ground every phrase of the tree; the best root hypothesis first in `hyps`."""
    cfg = cfg or SearchConfig()
    start = time.perf_counter()
    run = _Run(factors, geo, cfg)
    run.target = patient_key(root)
    hyps = run.phrase(root)
    n_phrases = sum(1 for _ in root.walk())
    return SearchResult(hyps[0] if hyps else None, hyps, run.n_symbols, n_phrases, run.finished,
                        time.perf_counter() - start)


__all__ = ["SearchConfig", "Hyp", "SearchResult", "search", "patient_key", "as_child", "DIRECTION_SYMBOLS"]
