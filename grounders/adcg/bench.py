"""Inference time and symbols searched, DCG vs ADCG (the paper's table 1), plus parse time.

    python -m grounders.adcg.bench --json [--instructions 8] [--dcg-cap 60]

For 4, 5, 7, 10 and 12 objects both searches ground the same instructions (corpus
families over `mixed` block scenes, parsed once beforehand: the factor-graph search is
timed, as the paper's table 1 times it); at 16, 20 and 40 objects only ADCG runs (the
DCG space there is 4 x 2^N). A DCG run past `--dcg-cap` seconds is stopped and counted
at the cap, so a ratio with any such run is a lower bound (`dcg_dnf` says how many).
Tag + parse time is measured separately with a cold parse cache. Progress goes to stderr;
the last line is `{"rows", "ratio_at_12", "adcg_s_at_20", "adcg_s_at_40", "parse_s", ...}`.
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time

from grounders.adcg.corpus import make_example
from grounders.adcg.model import Model
from grounders.adcg.search import SearchConfig
from world.provenance import cpu_name, git_commit

BOTH = (4, 5, 7, 10, 12)
ADCG_ONLY = (16, 20, 40)
LONG = (  # 16-17 words each after cleaning: at least the tag + parse target's 15
    "pick up the second block from the left in the row of five blocks on the right",
    "take the third cube from the top in the stack of four cubes on the left",
    "put the small red block on the big blue block in the row on the left",
    "point to the second box from the right in the line of six boxes at the back",
    "pick up the two blocks on the right in the column of five blocks at the front",
    "pick up the 2nd block from the front in the column of three blocks on my right",
)
FAMILIES = ("idx_in", "idx_of_n", "nest_from", "cont_ref", "cont_members", "cont_all", "cont_whole",
            "dir_region", "attr_plain", "plural_region")


def instructions(n_objects: int, count: int, seed: int) -> list:
    """`count` corpus instructions over `mixed` scenes of exactly `n_objects` blocks."""
    rng = random.Random(f"bench:{seed}:{n_objects}")
    out, tries = [], 0
    while len(out) < count and tries < 400 * count:
        tries += 1
        spec = ("mixed", rng.randrange(10**6), n_objects, rng.choice(["front", "front", "behind", "left"]))
        ex = make_example(rng, FAMILIES[len(out) % len(FAMILIES)], spec)
        if ex is not None:
            out.append(ex)
    return out


def _time_search(model: Model, root, scene, cfg: SearchConfig) -> tuple[float, int, int, bool]:
    start = time.perf_counter()
    res = model.search(root, scene, cfg)
    seconds = time.perf_counter() - start
    return (seconds if res.finished else max(seconds, cfg.time_cap)), res.n_symbols, res.n_phrases, res.finished


def _stats(times: list[float], phrases: list[int], symbols: list[int]) -> dict:
    return {"s": round(statistics.fmean(times), 6), "s_sd": round(statistics.pstdev(times), 6),
            "s_per_phrase": round(statistics.fmean(t / max(1, p) for t, p in zip(times, phrases)), 6),
            "symbols": round(statistics.fmean(symbols), 1)}


def bench_size(model: Model, n: int, count: int, seed: int, dcg: bool, cap: float) -> dict:
    exs = instructions(n, count, seed)
    roots = [(model.analyze(ex.text).root, ex.scene()) for ex in exs]
    roots = [(r, s) for r, s in roots if r is not None]
    row: dict = {"n_objects": n, "instructions": len(roots), "phrases": 0}
    for mode in (("dcg", "adcg") if dcg else ("adcg",)):
        cfg = SearchConfig(mode=mode, time_cap=cap)
        if mode == "adcg" and roots:
            model.search(*roots[0], cfg)  # warm up the code path
        runs = [_time_search(model, r, s, cfg) for r, s in roots]
        stats = _stats([t for t, *_ in runs], [p for _, _, p, _ in runs], [k for _, k, _, _ in runs])
        row.update({f"{mode}_{k}": v for k, v in stats.items()})
        row["phrases"] = round(statistics.fmean(p for _, _, p, _ in runs), 2)
        if mode == "dcg":
            row["dcg_dnf"] = sum(not f for *_, f in runs)
        print(f"{n} objects {mode}: {stats['s'] * 1000:.2f} ms/instruction, {stats['symbols']:.0f} symbols",
              file=sys.stderr)
    if dcg:
        row["ratio"] = round(row["dcg_s"] / row["adcg_s"], 1)
    return row


def parse_times(model: Model, texts: list[str]) -> tuple[float, float | None]:
    """Mean cold-cache tag + parse seconds per instruction, and over those of >= 15 words."""
    model.analyze("pick up the red block")  # warm up the code path, not the cache
    times, long_times = [], []
    for text in texts:
        model.parser.clear_cache()
        start = time.perf_counter()
        an = model.analyze(text)
        t = time.perf_counter() - start
        times.append(t)
        if len(an.words) >= 15:
            long_times.append(t)
    return statistics.fmean(times), (statistics.fmean(long_times) if long_times else None)



def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="DCG vs ADCG inference time and symbols searched (table 1).")
    ap.add_argument("--json", action="store_true", help="print JSON lines (always on; kept for symmetry)")
    ap.add_argument("--instructions", type=int, default=8, help="instructions per size (default 8)")
    ap.add_argument("--seed", type=int, default=0, help="scene and instruction seed (default 0)")
    ap.add_argument("--dcg-cap", type=float, default=60.0, help="DCG seconds per instruction before 'did not finish'")
    args = ap.parse_args(argv)
    model = Model.load()
    rows, texts = [], []
    for n in BOTH + ADCG_ONLY:
        rows.append(bench_size(model, n, args.instructions, args.seed, n in BOTH, args.dcg_cap))
        print(json.dumps(rows[-1]))
        texts += [ex.text for ex in instructions(n, args.instructions, args.seed)]
    parse_s, _ = parse_times(model, texts)
    _, parse_15 = parse_times(model, list(LONG))
    by_n = {r["n_objects"]: r for r in rows}
    out = {"bench": "adcg", "rows": rows, "ratio_at_12": by_n[12]["ratio"],
           "ratio_at_12_is_lower_bound": by_n[12]["dcg_dnf"] > 0,
           "adcg_s_at_20": by_n[20]["adcg_s"], "adcg_s_at_40": by_n[40]["adcg_s"],
           "parse_s": round(parse_s, 6), "parse_s_15_words": round(parse_15, 6) if parse_15 else None,
           "instructions_per_size": args.instructions, "dcg_cap_s": args.dcg_cap, "seed": args.seed,
           "cpu": cpu_name(), "commit": git_commit()}
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
