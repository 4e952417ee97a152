"""Held-out accuracy of DCG and ADCG (the paper's figure 4): root-phrase and complete-tree.

    python -m grounders.adcg.evaluate --json [--quick] [--plot FILE.png]

For each holdout fraction (0.2 to 0.8 in steps of 0.05; `--quick`: 0.5 only) and each of
`--runs` seeds, whole template families are held out (`corpus.split`), the tagger, the
PCFG and the factor weights are trained on the rest, and both searches ground the test
instructions through the parser's own trees. ADCG grounds every test instruction; the
exhaustive DCG, which needs seconds per instruction at 12 objects, grounds a seeded sample
of `--dcg-sample` of them under a time cap (a run past the cap counts as wrong and is
reported in `dcg_dnf`; `dcg_finished` is its accuracy over the runs that finished); ADCG's
accuracy on that same sample is reported beside it.
Progress goes to stderr; one JSON line per fraction, then the summary line
`{"dcg": {"root", "complete"}, "adcg": {"root", "complete"}, ...}` (the means at 0.5).
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time

from grounders.adcg.corpus import Example, build_corpus, split
from grounders.adcg.factors import Factors
from grounders.adcg.grammar import Parser
from grounders.adcg.model import Model
from grounders.adcg.scoring import accuracy
from grounders.adcg.search import SearchConfig

FRACTIONS = [round(0.2 + 0.05 * k, 2) for k in range(13)]


def train_split(train: list[Example], rows: dict[int, list]) -> Model:
    from grounders.adcg.train import fit, train_language

    tagger, grammar = train_language(train)
    weights = fit([r for ex in train for r in rows[id(ex)]])
    return Model(Factors(weights), tagger, Parser.from_text(grammar))


def one_run(examples, rows, holdout: float, seed: int, dcg_sample: int, dcg_cap: float) -> dict:
    train, test, held = split(examples, holdout, seed)
    model = train_split(train, rows)
    sample = random.Random(seed).sample(test, min(dcg_sample, len(test)))
    return {"holdout": holdout, "seed": seed, "held_out": held, "n_train": len(train),
            "adcg": accuracy(model, test, "adcg"),
            "adcg_on_dcg_sample": accuracy(model, sample, "adcg"),
            "dcg": accuracy(model, sample, "dcg", SearchConfig(mode="dcg", time_cap=dcg_cap))}


def _summary(runs: list[dict]) -> dict:
    def stat(key: str, metric: str) -> dict:
        vals = [r[key][metric] for r in runs]
        return {"mean": round(statistics.fmean(vals), 4), "sd": round(statistics.pstdev(vals), 4)}

    out = {"holdout": runs[0]["holdout"], "runs": len(runs)}
    for key in ("adcg", "adcg_on_dcg_sample", "dcg"):
        out[key] = {m: stat(key, m) for m in ("root", "complete")}
    out["dcg_dnf"] = sum(r["dcg"]["dnf"] for r in runs)
    out["dcg_finished"] = {m: stat("dcg", f"{m}_finished") for m in ("root", "complete")}
    return out


def plot(per_fraction: list[dict], path: str) -> None:
    """Figure 4: accuracy vs holdout fraction, both models, both metrics, mean +- sd."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs = [p["holdout"] for p in per_fraction]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, metric in zip(axes, ("root", "complete")):
        styles = (("dcg", "DCG (sample)", "s", "--", -0.006), ("adcg_on_dcg_sample", "ADCG (same sample)", "o", "-", 0.0),
                  ("adcg", "ADCG (all test)", "^", ":", 0.006))
        for key, label, marker, line, shift in styles:  # shifted a little so equal curves stay visible
            mean = [p[key][metric]["mean"] for p in per_fraction]
            sd = [p[key][metric]["sd"] for p in per_fraction]
            ax.errorbar([x + shift for x in xs], mean, yerr=sd, marker=marker, linestyle=line, capsize=3, label=label)
        ax.set_title(f"{metric}-{'phrase' if metric == 'root' else 'tree'} accuracy")
        ax.set_xlabel("holdout fraction (families)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("test accuracy")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="DCG vs ADCG accuracy on held-out template families (figure 4).")
    ap.add_argument("--json", action="store_true", help="print JSON lines (always on; kept for symmetry)")
    ap.add_argument("--quick", action="store_true", help="holdout 0.5 only, 3 runs unless --runs says otherwise")
    ap.add_argument("--runs", type=int, default=None, help="runs per fraction (default 9; 3 with --quick)")
    ap.add_argument("--examples", type=int, default=1500, help="corpus size (default 1500)")
    ap.add_argument("--seed", type=int, default=1, help="corpus seed (default 1, not the shipped model's 0)")
    ap.add_argument("--dcg-sample", type=int, default=40, help="test instructions the DCG grounds per run (default 40)")
    ap.add_argument("--dcg-cap", type=float, default=30.0, help="DCG seconds per instruction before 'did not finish'")
    ap.add_argument("--plot", metavar="FILE.png", help="draw figure 4 to this file")
    args = ap.parse_args(argv)
    runs = args.runs or (3 if args.quick else 9)
    fractions = [0.5] if args.quick else FRACTIONS
    start = time.time()
    examples = build_corpus(args.examples, args.seed)
    from grounders.adcg.train import build_rows

    rows = {id(ex): r for ex, r in zip(examples, build_rows(examples, args.seed))}
    per_fraction = []
    for holdout in fractions:
        done = []
        for seed in range(runs):
            done.append(one_run(examples, rows, holdout, seed, args.dcg_sample, args.dcg_cap))
            last = done[-1]
            print(f"holdout {holdout} run {seed}: adcg {last['adcg']['root']:.3f}/{last['adcg']['complete']:.3f} "
                  f"dcg {last['dcg']['root']:.3f}/{last['dcg']['complete']:.3f} ({time.time() - start:.0f} s)",
                  file=sys.stderr)
        per_fraction.append(_summary(done))
        print(json.dumps(per_fraction[-1]))
    if args.plot:
        plot(per_fraction, args.plot)
    mid = next(p for p in per_fraction if p["holdout"] == 0.5)
    final = {key: {m: mid[key][m]["mean"] for m in ("root", "complete")}
             for key in ("dcg", "adcg", "adcg_on_dcg_sample", "dcg_finished")}
    final.update({"holdout": 0.5, "runs": runs, "examples": len(examples), "dcg_sample": args.dcg_sample,
                  "dcg_dnf": mid["dcg_dnf"], "fractions": len(fractions), "seconds": round(time.time() - start, 1)})
    print(json.dumps(final))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
