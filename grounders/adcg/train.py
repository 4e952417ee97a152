"""Train the ADCG model: tagger and PCFG from the corpus trees, factor weights by L2-regularised
maximum likelihood (torch LBFGS) over every phrase's correspondence variables.

    python -m grounders.adcg.train [--examples 3000] [--seed 0] [--l2 0.01] [--out DIR]

Training rows come from the gold trees with the gold child groundings (each factor is
conditioned on its children, eq. 3): for a noun phrase, every object, direction, person
and a sample of containers (the ADCG proposals over all objects, the gold container,
near misses and random subsets); for a PP every relation; for a VP every action.
Writes factors.json (weights by feature name), tagger.json, grammar.pcfg and
manifest.json (command, seed, corpus size, measured accuracy) to `weights/`. Progress goes
to stderr; the last stdout line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from pathlib import Path

from nltk import Tree

from grounders.adcg.corpus import Example, build_corpus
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
from grounders.adcg.grammar import grammar_text, induce
from grounders.adcg.groundings import G, describe_words, parse_key
from grounders.adcg.phrases import Phrase, attach_regions, from_tree, is_conjunction, repair_attachment
from grounders.adcg.search import DIRECTION_SYMBOLS
from grounders.adcg.symbols import ACTIONS, CONTAINER_TYPES, Container, Geometry, adcg_containers
from grounders.adcg.tagger import Tagger
from grounders.integrity import file_entries
from grounders.lexicon import RELATIONS

Row = tuple[dict[str, float], float]


def gold_phrases(ex: Example) -> Phrase:
    root = from_tree(Tree.fromstring(ex.tree))
    root, _ = repair_attachment(root)
    return attach_regions(root)


def gold_groundings(ex: Example, root: Phrase, geo: Geometry) -> dict[tuple, G | None]:
    return {p.key(): (parse_key(ex.gold[f"{p.label}:{p.span[0]}:{p.span[1]}"], geo)
                      if f"{p.label}:{p.span[0]}:{p.span[1]}" in ex.gold else None) for p in root.walk()}


def _children(ph: Phrase, gold: dict) -> list[Child]:
    out = []
    for c in ph.children:
        if c.label == "PP":
            rel = gold.get(c.key())
            lm = c.children[0] if c.children else None
            out.append(Child(rel.value if rel else "", gold.get(lm.key()) if lm else None,
                             describe_words(lm.words, lm.tags) if lm else None))
        else:
            out.append(Child("", gold.get(c.key()), describe_words(c.words, c.tags)))
    return out


def _container_sample(geo: Geometry, gold: G | None, number: int | None, rng: random.Random) -> list[Container]:
    cands = {c.key(): c for c in adcg_containers(geo.ids, geo, number)}
    if gold is not None and gold.kind == "container":
        g = gold.value
        cands[g.key()] = g
        rest = [i for i in geo.ids if i not in g.members]
        if len(g.members) > 2:
            for drop in (g.members[0], g.members[-1]):
                m = [i for i in g.members if i != drop]
                cands.setdefault(Container(g.type, geo.order(g.type, m)).key(), Container(g.type, geo.order(g.type, m)))
        for extra in rng.sample(rest, min(2, len(rest))):
            m = list(g.members) + [extra]
            cands.setdefault(f"{g.type}+{extra}", Container(g.type, geo.order(g.type, m)))
        for t in CONTAINER_TYPES:
            if t != g.type:
                cands.setdefault(f"{t}~", Container(t, geo.order(t, g.members)))
    for _ in range(6):
        k = rng.randint(2, min(6, len(geo.ids)))
        t = rng.choice(CONTAINER_TYPES)
        m = rng.sample(geo.ids, k)
        cands.setdefault(f"r{t}{sorted(m)}", Container(t, geo.order(t, m)))
    return list(cands.values())


def _np_rows(ph: Phrase, gold: dict, g: G, geo: Geometry, rng: random.Random, shapes: dict) -> list[Row]:
    desc = describe_words(ph.words, ph.tags)
    if desc.pronoun:
        return []
    children = _children(ph, gold)
    feats = object_features(desc, make_view(desc, children, geo), geo)
    if g.kind in ("obj", "objs") or desc.conjunction:
        positive = set(g.objects())  # a conjunction's concrete correspondences: its conjuncts' objects
    elif g.kind == "container":
        kinds = [k for c in children if c.relation == "of" and c.desc for k in c.desc.kinds] + list(desc.kinds)
        # A container phrase's concrete correspondences are the objects its words describe
        # (eq. 4's seed); which of them form the container is the abstract factor's job.
        positive = {i for i in geo.ids if (not kinds or geo.obj[i].kind in kinds)
                    and (not desc.colors or geo.obj[i].color in desc.colors)}
    else:
        positive = set()
    rows = [(f, float(i in positive)) for i, f in feats.items()]
    rows += [(direction_features(desc, s), float(s.key() == g.key())) for s in DIRECTION_SYMBOLS]
    numbers = [d.number for d in [desc] + [c.desc for c in children if c.desc] if d.number]
    wording = container_wording(desc, children, geo)
    for c in _container_sample(geo, g, numbers[0] if numbers else None, rng):
        shape = shapes.get((c.type, c.members)) or shapes.setdefault((c.type, c.members), container_geometry(c, geo))
        rows.append((container_features(wording, c, geo, shape), float(g.kind == "container" and c.key() == g.key())))
    return rows


def example_rows(ex: Example, rng: random.Random) -> list[Row]:
    """Every correspondence variable of one example, with its features and gold value."""
    geo = Geometry(ex.scene())
    root = gold_phrases(ex)
    gold = gold_groundings(ex, root, geo)
    rows: list[Row] = []
    shapes: dict = {}
    for ph in root.walk():
        g = gold.get(ph.key())
        if g is None:
            continue
        if ph.label == "NP":
            rows += _np_rows(ph, gold, g, geo, rng, shapes)
        elif ph.label == "PP":
            lm = gold.get(ph.children[0].key()) if ph.children else None
            pair = bool(ph.children) and is_conjunction(ph.children[0])
            rows += [(relation_features(ph.words, r, lm, pair), float(g.value == r)) for r in RELATIONS]
        elif ph.label == "VP":
            has_dest = any(c.label == "PP" for c in ph.children)
            pronoun = any(gold.get(c.key()) is not None and gold[c.key()].kind == "it" for c in ph.children)
            rows += [(action_features(ph.words, a, has_dest, pronoun), float(g.value == a)) for a in ACTIONS]
    return rows


def fit(rows: list[Row], l2: float = 1.0, max_iter: int = 500) -> dict[str, float]:
    """Maximum-likelihood weights with an L2 penalty: torch LBFGS on the logistic loss.

    Identical rows (same features, same label) are merged and weighted by their count,
    which leaves the likelihood unchanged and shrinks the problem several-fold.
    """
    import torch

    counts: dict[tuple, float] = {}
    for f, label in rows:
        key = (tuple(sorted(f.items())), label)
        counts[key] = counts.get(key, 0.0) + 1.0
    names = sorted({k for (items, _) in counts for k, _ in items})
    index = {k: j for j, k in enumerate(names)}
    X = torch.zeros(len(counts), len(names), dtype=torch.float64)  # (U, F) unique rows
    for r, (items, _) in enumerate(counts):
        for k, v in items:
            X[r, index[k]] = v
    y = torch.tensor([label for (_, label) in counts], dtype=torch.float64)  # (U,)
    n = torch.tensor(list(counts.values()), dtype=torch.float64)  # (U,) how many rows each stands for
    w = torch.zeros(len(names), dtype=torch.float64, requires_grad=True)  # (F,)
    opt = torch.optim.LBFGS([w], lr=1.0, max_iter=max_iter, line_search_fn="strong_wolfe",
                            tolerance_grad=1e-5, tolerance_change=1e-10)

    def closure():
        opt.zero_grad()
        z = X @ w  # (U,)
        loss = (n * torch.nn.functional.binary_cross_entropy_with_logits(z, y, reduction="none")).sum()
        loss = loss + l2 * (w * w).sum()
        loss.backward()
        return loss

    opt.step(closure)
    return {k: round(float(v), 5) for k, v in zip(names, w.detach().tolist())}


def train_language(examples: list[Example]) -> tuple[Tagger, str]:
    trees = [Tree.fromstring(e.tree) for e in examples]
    return Tagger.train([t.pos() for t in trees]), grammar_text(induce(trees))


def build_rows(examples: list[Example], seed: int = 0, progress: bool = False) -> list[list[Row]]:
    rng = random.Random(seed)
    out = []
    for k, ex in enumerate(examples):
        out.append(example_rows(ex, rng))
        if progress and k % 500 == 0:
            print(f"features: {k}/{len(examples)} examples", file=sys.stderr)
    return out


def _calibrate(out: Path, weights: dict[str, float], l2: float) -> dict:
    """Fit the Platt scaling of Grounding.confidence on fresh data and store it with the weights."""
    from grounders.adcg import calibrate
    from grounders.adcg.grounder import AdcgGrounder
    from grounders.adcg.model import Model

    raw, target = calibrate.samples(AdcgGrounder(Model.load(out), calibrated=False))
    theta = calibrate.fit_platt(raw, target)
    (out / "factors.json").write_text(json.dumps({"weights": weights, "l2": l2, "calibration": [round(v, 5) for v in theta]},
                                                 indent=0, sort_keys=True) + "\n")
    cal = [calibrate.apply(r, theta) for r in raw]
    return {"theta": [round(v, 4) for v in theta], "n": len(raw),
            "ece_raw": calibrate.expected_calibration_error([a * b for a, b in raw], target),
            "ece_calibrated": calibrate.expected_calibration_error(cal, target)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Train the ADCG tagger, grammar and factor weights.")
    ap.add_argument("--examples", type=int, default=3000, help="corpus size (default 3000)")
    ap.add_argument("--seed", type=int, default=0, help="corpus and sampling seed (default 0)")
    ap.add_argument("--l2", type=float, default=1.0, help="L2 penalty: l2 * |w|^2 added to the summed log-loss (default 1)")
    ap.add_argument("--out", default=str(Path(__file__).parent / "weights"), help="output folder")
    ap.add_argument("--no-eval", action="store_true", help="skip the held-out accuracy check")
    args = ap.parse_args(argv)
    start = time.time()
    print(f"building a corpus of {args.examples} examples (seed {args.seed})", file=sys.stderr)
    examples = build_corpus(args.examples, args.seed)
    tagger, grammar = train_language(examples)
    rows = [r for rs in build_rows(examples, args.seed, progress=True) for r in rs]
    print(f"fitting {len(rows)} correspondence rows", file=sys.stderr)
    weights = fit(rows, args.l2)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "manifest.json").unlink(missing_ok=True)  # its hashes are of the old files: loads in between skip them
    (out / "factors.json").write_text(json.dumps({"weights": weights, "l2": args.l2}, indent=0, sort_keys=True) + "\n")
    (out / "tagger.json").write_text(json.dumps(tagger.to_dict(), sort_keys=True) + "\n")  # the same bytes each run
    (out / "grammar.pcfg").write_text(grammar)
    result = {"command": " ".join(["python -m grounders.adcg.train", *(argv if argv is not None else sys.argv[1:])]),
              "seed": args.seed, "examples": len(examples), "rows": len(rows), "features": len(weights),
              "grammar_rules": grammar.count("\n")}
    if not args.no_eval:
        from grounders.adcg.model import Model
        from grounders.adcg.scoring import accuracy

        result["calibration"] = _calibrate(out, weights, args.l2)
        fresh = build_corpus(400, args.seed + 1000)
        result["accuracy_fresh_400"] = accuracy(Model.load(out), fresh, mode="adcg")
    result["seconds"] = round(time.time() - start, 1)
    result["files"] = file_entries(out, ("factors.json", "tagger.json", "grammar.pcfg"))  # checked at load
    (out / "manifest.json").write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
