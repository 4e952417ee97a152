"""Calibrating `Grounding.confidence`: Platt scaling of the grounder's raw score on fresh data.

The two raw inputs, the chosen referent's share of the object distribution and its own
factor probability (how well the words fit it), rank well but are not a probability. The
calibration set mixes fresh corpus instructions (label 1 when the referents are right)
with deliberately ambiguous ones ("the block" among three blocks, "the red block" between
two: the person meant one of them, so a pick is right with probability 1/k), and fits
p = sigmoid(a1 * logit(share) + a2 * logit(fit) + b) by maximum likelihood.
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
        if not multi:
            continue
        kind = rng.choice(sorted(multi))
        word = {"teddy": "teddy bear"}.get(kind, kind)
        fits = set(kinds[kind])
        colors: dict[str, set[int]] = {}
        for i in fits:
            colors.setdefault(scene.by_id(i).color, set()).add(i)
        shared = [c for c, ids in colors.items() if len(ids) >= 2]
        if shared and rng.random() < 0.6:
            color = rng.choice(sorted(shared))
            word, fits = f"{color} {word}", colors[color]
        out.append((f"{rng.choice(['pick up', 'grab', 'point at'])} the {word}", scene, fits))
    return out


def samples(grounder, n: int = 300, seed: int = 7000) -> tuple[list[tuple[float, float]], list[float]]:
    """Confidences (of an uncalibrated grounder) and their target probabilities of being right."""
    rng = random.Random(seed)
    exs = [e for e in build_corpus(n, seed) if e.referents]
    raw, target = [], []
    for ex in exs:
        g = grounder.ground(ex.text, ex.scene())
        if not g.referents:
            continue
        raw.append(grounder.last_confidence_inputs)
        target.append(float(sorted(g.referents) == sorted(ex.referents)))
    for text, scene, fits in ambiguous_cases(exs[: n // 2], rng):
        g = grounder.ground(text, scene)
        if not g.referents:
            continue
        raw.append(grounder.last_confidence_inputs)
        target.append(1.0 / len(fits) if len(g.referents) == 1 and g.referents[0] in fits else 0.0)
    return raw, target


def _inputs(raw) -> np.ndarray:
    share, fit = raw
    return np.array([_logit(share), _logit(fit), 1.0])


def fit_platt(raw: list[tuple[float, float]], target: list[float], prior: float = 1.0,
              iters: int = 100) -> tuple[float, float, float]:
    """(a1, a2, b) maximising the likelihood of `target` under sigmoid(a1 * logit(share) +
    a2 * logit(fit) + b), with a Gaussian prior toward (1, 1, 0) so separable data stays
    finite (damped Newton)."""
    X = np.stack([_inputs(r) for r in raw])  # (N, 3)
    y = np.array(target)  # (N,)
    theta0 = np.array([1.0, 1.0, 0.0])
    theta = theta0.copy()
    for _ in range(iters):
        p = 1 / (1 + np.exp(-np.clip(X @ theta, -30, 30)))  # (N,)
        g = X.T @ (p - y) + prior * (theta - theta0)
        h = (X * (p * (1 - p))[:, None]).T @ X + prior * np.eye(3)
        step = np.clip(np.linalg.solve(h, g), -1.0, 1.0)
        theta -= step
        if np.abs(step).max() < 1e-8:
            break
    return tuple(float(v) for v in theta)


def apply(raw: tuple[float, float], theta: tuple[float, ...] | None) -> float:
    """The calibrated probability for (share, fit); their product when there is no calibration."""
    if theta is None or len(theta) != 3:
        return raw[0] * raw[1]
    z = float(np.clip(_inputs(raw) @ np.array(theta), -30, 30))
    return 1 / (1 + math.exp(-z))


def expected_calibration_error(conf: list[float], target: list[float], bins: int = 10) -> float:
    total, n = 0.0, len(conf)
    for k in range(bins):
        idx = [i for i, c in enumerate(conf) if k / bins <= c < (k + 1) / bins or (k == bins - 1 and c == 1.0)]
        if idx:
            total += len(idx) / n * abs(sum(conf[i] for i in idx) / len(idx) - sum(target[i] for i in idx) / len(idx))
    return round(total, 4)


__all__ = ["samples", "fit_platt", "apply", "expected_calibration_error", "ambiguous_cases"]
