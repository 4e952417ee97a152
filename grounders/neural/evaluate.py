"""Held-out evaluation of the neural grounder, and the temperature fit that calibrates it.

`python -m grounders.neural.evaluate --json` renders test scenes (seeds no training or
validation scene used, natural colours, so the held-out colour x kind pairs occur) and
asks two kinds of question, each spoken in the user's frame for the scene's `user`:

    self-referential   the target is the only one of its colour and kind (or size):
                       "that blue cup", "the small red block"
    relational         the target has a twin of its colour and kind; a relation tells
                       them apart: "the red cup to the left of the teddy", "the leftmost red cup"

Correct means the chosen region's box overlaps the target's true (mask) box with IoU >= 0.5.
The last line is one JSON object with exactly the keys of issue 4.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from grounders.neural.dataset import region_facts, scene_for
from grounders.neural.expressions import (
    IMAGE_PHRASES,
    RELATION_PHRASES,
    RegionFact,
    image_relations,
    kind_word,
    relations,
    unique_self_expression,
)
from grounders.neural.perspective import to_speaker
from grounders.neural.resolve import prepare, score_expression


@dataclass(frozen=True)
class Item:
    """One question: the words (user frame), the object meant, and which set it belongs to."""

    text: str
    target: int
    kind: str  # "self" or "relational"


def relational_text(a: RegionFact, facts: list[RegionFact], rng: random.Random) -> str | None:
    """A camera-frame expression that tells `a` from its twins by a relation, or None."""
    twins = [f for f in facts if f.object_id != a.object_id and f.kind == a.kind and f.color == a.color]
    if not twins:
        return None
    options = []
    for rel in image_relations(a, twins)[:1]:
        noun = f"{a.color} {kind_word(a.kind, rng)}"
        options.append(rng.choice(IMAGE_PHRASES[rel]).format(k=noun))
    unique = [b for b in facts if b.object_id != a.object_id and b not in twins
              and sum(1 for f in facts if f.kind == b.kind and f.color == b.color) == 1]
    for b in rng.sample(unique, len(unique)):
        telling = [r for r in relations(a, b) if all(r not in relations(t, b) for t in twins)]
        if telling:
            phrase = rng.choice(RELATION_PHRASES[telling[0]]["test"])
            options.append(f"the {a.color} {kind_word(a.kind, rng)} {phrase} the {b.color} {kind_word(b.kind, rng)}")
            break
    return rng.choice(options) if options else None


def make_items(facts: list[RegionFact], user: str, rng: random.Random) -> list[Item]:
    """Self-referential and relational questions for one scene, spoken in the user's frame."""
    items = []
    for a in facts:
        text = unique_self_expression(a, facts, rng)
        if text is not None:
            items.append(Item(text, a.object_id, "self"))
        text = relational_text(a, facts, rng)
        if text is not None:
            spoken = to_speaker(text, user)  # canonical words in the user's frame; then test phrasings
            if rng.random() < 0.5:
                spoken = re.sub(r"\b(left|right) of\b", r"to the \1 of", spoken)
            items.append(Item(spoken, a.object_id, "relational"))
    return items


def _correct(region: int, view_boxes, truth_box) -> bool:
    from world.camera import iou

    return truth_box is not None and iou(view_boxes[region], truth_box) >= 0.5


def run_scene(model, scene, rng: random.Random, with_rgb: bool) -> list[dict]:
    """Every question of one scene through both stages (and through RGB proposals when asked)."""
    from world.camera import object_boxes, proposals_rgb, proposals_seg, render

    r = render(scene)
    seg = [p for p in proposals_seg(r) if p.centroid is not None]
    facts = region_facts(scene, seg)
    truth = object_boxes(r)
    views = {"seg": model.encode_render(r, seg)}
    if with_rgb:
        views["rgb"] = model.encode_render(r, proposals_rgb(r))
    out = []
    for item in make_items(facts, scene.user, rng):
        camera, _ = prepare(model, item.text, scene.user)
        row = {"kind": item.kind, "text": item.text}
        for name, view in views.items():
            if not view.boxes:
                row[name] = False
                continue
            scores = score_expression(model, view, camera)
            row[name] = _correct(scores.candidates[0], view.boxes, truth.get(item.target))
            if name == "seg":
                s_best = max(scores.stage1, key=scores.stage1_posterior.__getitem__)
                row["stage1"] = _correct(s_best, view.boxes, truth.get(item.target))
                true = [i for i in scores.posterior if _correct(i, view.boxes, truth.get(item.target))]
                row["log_posterior"] = {i: float(np.log(max(p, 1e-30))) for i, p in scores.posterior.items()}
                row["stage2"] = scores.used_stage2
                row["true_region"] = true[0] if true else None
        out.append(row)
    return out


def fit_temperature(rows: list[dict]) -> float:
    """The T that minimises the negative log-likelihood of the true region over the candidates.

    A row whose true region is not among the candidates counts as the candidates' uniform
    share of a miss (its mass should have been spread): without it, a model that is sure
    and wrong would never be cooled.
    """
    usable = [r for r in rows if r.get("log_posterior")]
    if not usable:
        return 1.0
    best_t, best_nll = 1.0, float("inf")
    # Never sharper than the model's own likelihoods (T < 1): a validation set it gets all
    # right would always ask for that, and held-out words and colours are not so easy.
    for t in np.exp(np.linspace(0.0, np.log(100.0), 60)):
        nll = sum(_row_nll(r, t) for r in usable)
        if nll < best_nll:
            best_t, best_nll = float(t), nll
    return best_t


def _tempered(row: dict, t: float) -> tuple[list[int], np.ndarray]:
    keys = list(row["log_posterior"])
    z = np.array([row["log_posterior"][k] for k in keys]) / t
    p = np.exp(z - z.max())
    return keys, p / p.sum()


def _row_nll(row: dict, t: float) -> float:
    keys, p = _tempered(row, t)
    if row.get("true_region") in keys:
        return -float(np.log(max(p[keys.index(row["true_region"])], 1e-12)))
    return -float(np.log(max(1.0 - p.max(), 1e-12)))  # sure of a wrong region: pay for the confidence


def calibration_error(rows: list[dict], t: float, bins: int = 10) -> float:
    """Expected calibration error of the top candidate's probability at temperature `t`."""
    usable = [r for r in rows if r.get("log_posterior")]
    if not usable:
        return 0.0
    conf, hit = [], []
    for r in usable:
        keys, p = _tempered(r, t)
        conf.append(float(p.max()))
        hit.append(float(keys[int(np.argmax(p))] == r.get("true_region")))
    conf_a, hit_a = np.array(conf), np.array(hit)
    edges = np.minimum((conf_a * bins).astype(int), bins - 1)
    return float(sum(abs(conf_a[edges == b].mean() - hit_a[edges == b].mean()) * (edges == b).sum()
                     for b in range(bins) if (edges == b).any()) / len(conf_a))


def accuracy(rows: list[dict], kind: str | None, key: str) -> float:
    sel = [r[key] for r in rows if (kind is None or r["kind"] == kind) and key in r]
    return round(float(np.mean(sel)), 4) if sel else 0.0


def calibrate(weights: Path, n_scenes: int = 60, seed: int = 0) -> dict:
    """Validation accuracies of freshly trained weights and the fitted temperature."""
    from grounders.neural.grounder import load_two_stage

    model = load_two_stage(weights)
    model.temperature = model.temperature_relational = 1.0
    rng = random.Random(seed)
    rows = [row for k in range(n_scenes) for row in run_scene(model, scene_for("val", k), rng, with_rgb=False)]
    one = [r for r in rows if not r.get("stage2")]
    two = [r for r in rows if r.get("stage2")]
    t1, t2 = fit_temperature(one), fit_temperature(two)
    return {"temperature": round(t1, 4), "temperature_relational": round(t2, 4), "val_items": len(rows),
            "val_calibration_error": round((calibration_error(one, t1) * len(one) + calibration_error(two, t2)
                                            * len(two)) / max(1, len(rows)), 4),
            "val_calibration_error_untempered": round(calibration_error(rows, 1.0), 4),
            "val_self_accuracy": accuracy(rows, "self", "seg"),
            "val_relational_accuracy": accuracy(rows, "relational", "seg"),
            "val_s_only_relational_accuracy": accuracy(rows, "relational", "stage1")}


def timing(model, n_objects: int, n_scenes: int = 8) -> float:
    """Mean seconds of both stages (encoding, captions, scoring) on given segmentation proposals."""
    from world.camera import proposals_seg, render
    from world.generate import generate

    rng = random.Random(n_objects)
    times = []
    for k in range(n_scenes):
        scene = generate("tabletop", seed=300_000 + k, n_objects=n_objects)
        r = render(scene)
        seg = [p for p in proposals_seg(r) if p.centroid is not None]
        facts = region_facts(scene, seg)
        a = rng.choice(facts)
        b = rng.choice([f for f in facts if f is not a])
        text = f"the {kind_word(a.kind, rng)} left of the {b.color} {kind_word(b.kind, rng)}"
        for rep in range(4):
            start = time.perf_counter()
            view = model.encode_render(r, seg)
            camera, _ = prepare(model, text, scene.user)
            score_expression(model, view, camera)
            if rep:  # the first call of each scene warms the caches
                times.append(time.perf_counter() - start)
    return float(np.mean(times))


def render_timing(n_scenes: int = 10) -> float:
    """Mean seconds to render a fresh 10-object scene and find its RGB proposals."""
    from world.camera import proposals_rgb, render
    from world.generate import generate

    times = []
    for k in range(n_scenes + 1):
        scene = generate("tabletop", seed=400_000 + k, n_objects=10)
        start = time.perf_counter()
        proposals_rgb(render(scene))
        if k:
            times.append(time.perf_counter() - start)
    return float(np.mean(times))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m grounders.neural.evaluate", description=__doc__.split("\n")[0])
    parser.add_argument("--json", action="store_true", help="end with one JSON line (always printed)")
    parser.add_argument("--scenes", type=int, default=200, help="held-out test scenes")
    parser.add_argument("--weights", type=Path, default=None, help="weights file (default: the shipped ones)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the question sampler")
    args = parser.parse_args(argv)
    import torch

    from grounders.base import GrounderError
    from grounders.neural.grounder import load_two_stage

    torch.set_num_threads(1)  # see grounder.load_two_stage: small batches, shared CPU
    try:
        model = load_two_stage(args.weights)
    except GrounderError as exc:
        print(f"robochat: {exc}", file=sys.stderr)
        return 2
    rng = random.Random(args.seed)
    rows = []
    for k in range(args.scenes):
        rows.extend(run_scene(model, scene_for("test", k), rng, with_rgb=True))
        if (k + 1) % 25 == 0:
            print(f"{k + 1}/{args.scenes} scenes, {len(rows)} questions, relational so far "
                  f"{accuracy(rows, 'relational', 'seg'):.3f}", file=sys.stderr)
    result = {
        "self_referential_accuracy": accuracy(rows, "self", "seg"),
        "relational_accuracy": accuracy(rows, "relational", "seg"),
        "s_only_relational_accuracy": accuracy(rows, "relational", "stage1"),
        "rgb_proposals_accuracy": accuracy(rows, None, "rgb"),
        "seconds_per_grounding_10": round(timing(model, 10), 4),
        "seconds_per_grounding_20": round(timing(model, 20), 4),
        "seconds_per_render": round(render_timing(), 4),
    }
    n_self = sum(r["kind"] == "self" for r in rows)
    print(f"{args.scenes} scenes: {n_self} self-referential and {len(rows) - n_self} relational questions",
          file=sys.stderr)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
