"""The belief over the referred object and its update (INGRESS equation 3 and 5).

    b'(s) = p(z_r | s, a) * p(z_d | s) * b(s) / Z

`z_r` is the yes / no part of the answer, `z_d` its description ("the red one"):
p(yes | s, q) = 0.01 + 0.98 * fit[q, s] (truthful 99%, section 5.2.1); p(z_d | s) is the
grounder's probability of s for the description, re-grounded among the candidates and
smoothed by `epsilon` so that one grounding error cannot rule the target out for good.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from chatbot.clarify.answers import tokens
from chatbot.clarify.claims import kind_of
from chatbot.clarify.facts import POSITION_PHRASES, POSITION_SYNONYMS


@dataclass(frozen=True)
class BeliefConfig:
    """How candidates are chosen and answers weighed."""

    max_candidates: int = 8  # the planner's lattice at 8 candidates (32 answer pairs) is 52k leaves
    min_ratio: float = 0.05  # a candidate needs 5% of the best one's probability
    truthful: float = 0.99  # section 5.2.1's p(yes | x = x_q)
    epsilon: float = 0.02  # share of p(z_d | s) spread evenly: a wrong re-grounding is not fatal


def relevant_count(probs: list[float], gap: float = 2.0) -> int:
    """How many of `probs` (sorted, largest first) form the relevant cluster.

    INGRESS keeps the relevant cluster of a K-means (K = 2) split of the grounding scores
    before it disambiguates; in one dimension the best split is found exactly by trying
    each cut. The split is kept only when it is clear (the cluster's smallest is `gap`
    times the rest's largest) and leaves either several objects or one holding 90% of the
    mass, so that a single 0.6 never ends the question unasked.
    """
    n = len(probs)
    if n < 3:
        return n
    values = np.asarray(probs, dtype=float)
    sse = [values[:k].var() * k + values[k:].var() * (n - k) for k in range(1, n)]
    k = 1 + int(np.argmin(sse))
    clear = values[k - 1] >= gap * values[k]
    enough = k >= 2 or values[0] >= 0.9 * values.sum()
    return k if clear and enough else n


def select_candidates(candidates: dict[int, float], valid_ids: set[int], config: BeliefConfig) -> dict[int, float]:
    """The plausible referents, renormalised: ids in the scene with a finite positive probability,
    at least `min_ratio` of the best, in the relevant cluster (`relevant_count`), at most
    `max_candidates`."""
    clean = {}
    for k, v in (candidates or {}).items():
        try:
            p = float(v)
        except (TypeError, ValueError):
            continue
        if k in valid_ids and np.isfinite(p) and p > 0:
            clean[k] = p
    if not clean:
        return {}
    best = max(clean.values())
    kept = sorted((kv for kv in clean.items() if kv[1] >= config.min_ratio * best), key=lambda kv: (-kv[1], kv[0]))
    kept = kept[: relevant_count([p for _, p in kept])][: config.max_candidates]
    total = sum(p for _, p in kept)
    return {k: p / total for k, p in kept}


def response_likelihood(fit_row: np.ndarray, says_yes: bool, truthful: float) -> np.ndarray:
    """p(z_r | s, q) for every state s, from how well question q fits s (equation 3's first factor)."""
    lie = 1.0 - truthful
    p_yes = lie + (truthful - lie) * np.asarray(fit_row, dtype=float)
    return p_yes if says_yes else 1.0 - p_yes


def description_likelihood(probs: np.ndarray, epsilon: float) -> np.ndarray:
    """p(z_d | s): the re-grounding among the candidates, smoothed (equation 3's second factor)."""
    return (1.0 - epsilon) * probs + epsilon / probs.size


def update(belief: np.ndarray, *likelihoods: np.ndarray) -> np.ndarray:
    """Multiply and renormalise (equation 5); an impossible answer leaves the belief as it was."""
    post = np.asarray(belief, dtype=float).copy()
    for lik in likelihoods:
        post = post * lik
    total = post.sum()
    return post / total if total > 0 and np.isfinite(total) else np.asarray(belief, dtype=float)


RELATION_STARTS = ("on", "in", "at", "to", "next", "near", "behind", "beside", "by", "closest", "nearest", "farthest",
                   "furthest", "left", "right", "close", "of", "between", "from", "under", "below", "above", "that",
                   "which", "with")  # words that end a description's head noun phrase


def with_kind(description: str, kind: str | None) -> str:
    """'the red one' -> 'the red mug', 'left' -> 'the mug on the left': re-ground among the right kind.

    Only the head (the words before a relation) is checked for a kind: in "the one next to the
    yellow can" the can is the landmark, and the one is still a mug.
    """
    if not kind:
        return description
    words = description.split()
    low = tokens(description)
    if len(low) == 1 and low[0] in POSITION_SYNONYMS:
        return f"the {kind} {POSITION_PHRASES.get(POSITION_SYNONYMS[low[0]], low[0])}"
    if low and low[0] in RELATION_STARTS:
        return f"the {kind} {description}"
    head = low[: next((i for i, w in enumerate(low) if i > 0 and w in RELATION_STARTS and w not in ("left", "right")),
                      len(low))]
    if any(kind_of(w) for w in head):
        return description
    for i, w in enumerate(words):
        if w.lower().strip(",.!?") in ("one", "ones"):
            words[i] = kind
            return " ".join(words)
    if len(head) < len(low):
        return description  # "the thing by the can": no head word to replace, leave it as said
    return f"{description} {kind}"


__all__ = ["BeliefConfig", "relevant_count", "select_candidates", "response_likelihood", "description_likelihood", "update",
           "with_kind"]
