"""Calibrating `Grounding.confidence`: Platt scaling of the grounder's raw score on fresh data.

The raw score (the chosen referent's share of the object distribution times its factor
probability) ranks well but is not a probability. The calibration set mixes fresh corpus
instructions (label 1 when the referents are right) with deliberately ambiguous ones
("the block" among three blocks: the person meant one of them, so a pick is right with
probability 1/k), and fits p = sigmoid(a * logit(raw) + b) by maximum likelihood.
"""

from __future__ import annotations

import math
import random

import numpy as np

from grounders.adcg.corpus import Example, build_corpus


def _logit(p: float) -> float:
    p = min(max(p, 1e-4), 1 - 1e-4)
    return math.log(p / (1 - p))


def ambiguous_cases(examples: list[Example], rng: random.Random) -> list[tuple[str, object, set[int]]]:
    """(text, scene, objects it fits) for bare 'the <kind>' phrases that fit 2+ objects."""
    out = []
    for ex in examples:
        scene = ex.scene()
        kinds: dict[str, list[int]] = {}
        for o in scene.objects:
            kinds.setdefault(o.kind, []).append(o.id)
        multi = [k for k, ids in kinds.items() if len(ids) >= 2]
        if multi:
            kind = rng.choice(sorted(multi))
            word = {"teddy": "teddy bear"}.get(kind, kind)
            out.append((f"{rng.choice(['pick up', 'grab', 'point at'])} the {word}", scene, set(kinds[kind])))
    return out


def samples(grounder, n: int = 300, seed: int = 7000) -> tuple[list[float], list[float]]:
    """Confidences (of an uncalibrated grounder) and their target probabilities of being right."""
    rng = random.Random(seed)
    exs = [e for e in build_corpus(n, seed) if e.referents]
    raw, target = [], []
    for ex in exs:
        g = grounder.ground(ex.text, ex.scene())
        raw.append(g.confidence)
        target.append(float(sorted(g.referents) == sorted(ex.referents)))
    for text, scene, fits in ambiguous_cases(exs[: n // 2], rng):
        g = grounder.ground(text, scene)
        raw.append(g.confidence)
        target.append(1.0 / len(fits) if len(g.referents) == 1 and g.referents[0] in fits else 0.0)
    return raw, target


def fit_platt(raw: list[float], target: list[float], prior: float = 1.0, iters: int = 100) -> tuple[float, float]:
    """(a, b) maximising the likelihood of `target` under sigmoid(a * logit(raw) + b), with a
    Gaussian prior pulling toward the identity (a=1, b=0) so separable data stays finite
    (damped Newton)."""
    x = np.array([_logit(r) for r in raw])  # (N,)
    y = np.array(target)  # (N,)
    a, b = 1.0, 0.0
    for _ in range(iters):
        p = 1 / (1 + np.exp(-np.clip(a * x + b, -30, 30)))
        g = np.array([np.sum((p - y) * x) + prior * (a - 1), np.sum(p - y) + prior * b])
        w = p * (1 - p)
        h = np.array([[np.sum(w * x * x), np.sum(w * x)], [np.sum(w * x), np.sum(w)]]) + prior * np.eye(2)
        step = np.clip(np.linalg.solve(h, g), -1.0, 1.0)
        a, b = a - step[0], b - step[1]
        if np.abs(step).max() < 1e-8:
            break
    return float(a), float(b)


def apply(raw: float, ab: tuple[float, float] | None) -> float:
    """The calibrated probability for a raw score (the raw score when there is no calibration)."""
    if ab is None:
        return raw
    z = max(-30.0, min(30.0, ab[0] * _logit(raw) + ab[1]))
    return 1 / (1 + math.exp(-z))


def expected_calibration_error(conf: list[float], target: list[float], bins: int = 10) -> float:
    total, n = 0.0, len(conf)
    for k in range(bins):
        idx = [i for i, c in enumerate(conf) if k / bins <= c < (k + 1) / bins or (k == bins - 1 and c == 1.0)]
        if idx:
            total += len(idx) / n * abs(sum(conf[i] for i in idx) / len(idx) - sum(target[i] for i in idx) / len(idx))
    return round(total, 4)


__all__ = ["samples", "fit_platt", "apply", "expected_calibration_error", "ambiguous_cases"]
