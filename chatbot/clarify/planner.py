"""Exact depth-limited belief-tree search for the disambiguation POMDP (INGRESS section 5.2.2).

States are the candidates; actions Ask(q) for each question q and Pick(x); planning uses
the yes/no observation model of equation 4, p(yes | s, q) = `p_yes[q, s]`. Rewards:
Pick right +10, Pick wrong -10, each question -1 (Rewards). Depth D counts questions: a
node after D answers must pick.

    W(u) = max( max_x R_pick(u, x),  max_q  -|u| + W(u * p_yes[q]) + W(u * (1 - p_yes[q])) )
    at depth D:  W(u) = max_x R_pick(u, x),  R_pick(u, x) = 10 u_x - 10 (|u| - u_x)

Work is shared, the tree is not shrunk: `u` is the *unnormalised* belief b * prod of the
answers' likelihoods, W is homogeneous in u (W(c u) = c W(u)), and the product does not
depend on the order of the answers. So every ordered path of (question, answer) pairs
with the same multiset of pairs has the same u, and one node per multiset
(`combinations_with_replacement`) stands for all of them: at 6 candidates (12 questions,
24 pairs) depth 4 has 17,550 leaves instead of 331,776, evaluated level by level in
numpy. Identical questions (equal rows of p_yes) are merged first (symmetry). The lattice
of multisets depends only on (pairs, depth) and is cached. `plan_naive` is the plain
recursive tree over ordered paths, kept for the parity test.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations_with_replacement

import numpy as np


@dataclass(frozen=True)
class Rewards:
    """INGRESS section 5.2.1's reward table."""

    correct: float = 10.0
    wrong: float = -10.0
    ask: float = -1.0


@dataclass(frozen=True)
class Plan:
    """The chosen action: ('pick', state index) or ('ask', question index), its value, and the Q values."""

    action: str
    index: int
    value: float
    pick_values: tuple[float, ...]
    ask_values: tuple[float, ...]


@lru_cache(maxsize=16)
def _lattice(m: int, depth: int) -> tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """Multiset nodes per level: parent index and added pair per node, and child index per (node, pair)."""
    levels = [[()]]
    for _ in range(depth):
        levels.append(list(combinations_with_replacement(range(m), len(levels))))
    index = [{c: i for i, c in enumerate(level)} for level in levels]
    parents = [np.zeros(1, dtype=np.intp)]
    lasts = [np.zeros(1, dtype=np.intp)]
    children = []
    for d in range(1, depth + 1):
        parents.append(np.array([index[d - 1][c[:-1]] for c in levels[d]], dtype=np.intp))
        lasts.append(np.array([c[-1] for c in levels[d]], dtype=np.intp))
    for d in range(depth):
        table = np.empty((len(levels[d]), m), dtype=np.intp)
        for i, c in enumerate(levels[d]):
            for e in range(m):
                k = bisect.bisect_right(c, e)
                table[i, e] = index[d + 1][c[:k] + (e,) + c[k:]]
        children.append(table)
    return parents, lasts, children


def _pick_values(u: np.ndarray, r: Rewards) -> np.ndarray:
    """(n, N) unnormalised beliefs -> (n, N) expected pick rewards, scaled by the node's mass."""
    mass = u.sum(axis=1, keepdims=True)
    return r.correct * u + r.wrong * (mass - u)


def _merge_questions(p_yes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique rows of p_yes (in first-seen order) and, per original question, its unique row."""
    _, first, inverse = np.unique(np.round(p_yes, 12), axis=0, return_index=True, return_inverse=True)
    rank = np.empty_like(first)
    rank[np.argsort(first)] = np.arange(first.size)  # unique row -> position in first-seen order
    return p_yes[np.sort(first)], rank[inverse.reshape(-1)]


def plan(belief, p_yes, depth: int = 4, rewards: Rewards = Rewards(), corrections: float = 0.0) -> Plan:
    """The best first action for `belief` (N,) with questions `p_yes` (Q, N), exact to `depth`.

    `corrections` (rho, default 0 = equation 4 exactly) is an optional third observation
    group for the ablation in the README: a "no" comes with a description that settles the
    target with probability rho, a leaf worth `CORRECTION_VALUE` per unit of mass. Ties go
    to picking (fewer questions), then to the lower index.
    """
    b = np.asarray(belief, dtype=float)
    b = b / b.sum()
    pick_root = _pick_values(b[None, :], rewards)[0]
    p_yes = np.asarray(p_yes, dtype=float).reshape(-1, b.size)
    if depth <= 0 or p_yes.shape[0] == 0:
        x = int(np.argmax(pick_root))
        return Plan("pick", x, float(pick_root[x]), tuple(float(v) for v in pick_root), ())
    unique, row_of = _merge_questions(p_yes)
    likelihood = np.empty((2 * len(unique), b.size))
    likelihood[0::2], likelihood[1::2] = unique, 1.0 - unique  # pair 2q: yes to q, 2q+1: no
    parents, lasts, children = _lattice(likelihood.shape[0], depth)
    u = [b[None, :]]
    for d in range(1, depth + 1):
        u.append(u[d - 1][parents[d]] * likelihood[lasts[d]])  # (n_d, N)
    w = _pick_values(u[depth], rewards).max(axis=1)  # (n_depth,)
    for d in range(depth - 1, -1, -1):
        ch = children[d]
        ask = rewards.ask * u[d].sum(axis=1)[:, None] + w[ch[:, 0::2]] + (1.0 - corrections) * w[ch[:, 1::2]]
        if corrections:
            ask += corrections * _settled(rewards) * (u[d] @ (1.0 - unique).T)  # (n_d, Q)
        if d == 0:
            ask_root = ask[0]
        w = np.maximum(_pick_values(u[d], rewards).max(axis=1), ask.max(axis=1))
    return _choose(pick_root, ask_root[row_of], b, p_yes)


def _settled(r: Rewards) -> float:
    """Value per unit of mass of a belief a corrective description settled (98% right)."""
    return 0.98 * r.correct + 0.02 * r.wrong


def _choose(pick_values: np.ndarray, ask_values: np.ndarray, belief: np.ndarray, p_yes: np.ndarray) -> Plan:
    """The best action; equal values (within 1e-9, so float noise decides nothing) go to picking,
    then to the most specific question (fewest candidates it fits), then to the likeliest yes."""
    x = int(np.flatnonzero(pick_values >= pick_values.max() - 1e-9)[0])
    tied = np.flatnonzero(ask_values >= ask_values.max() - 1e-9)
    if len(tied) > 1 and p_yes.size:
        n_fits = (p_yes[tied] > 0.5).sum(axis=1)
        p_said_yes = p_yes[tied] @ belief
        tied = tied[np.lexsort((-p_said_yes, n_fits))]
    q = int(tied[0])
    picks, asks = tuple(float(v) for v in pick_values), tuple(float(v) for v in ask_values)
    if pick_values[x] >= ask_values[q] - 1e-9:
        return Plan("pick", x, picks[x], picks, asks)
    return Plan("ask", q, asks[q], picks, asks)


def plan_naive(belief, p_yes, depth: int = 4, rewards: Rewards = Rewards(), corrections: float = 0.0) -> Plan:
    """The same search as `plan`, as the textbook recursion over ordered paths (for tests)."""
    b = np.asarray(belief, dtype=float)
    b = b / b.sum()
    p_yes = np.asarray(p_yes, dtype=float).reshape(-1, b.size)

    def picks(bel):
        return rewards.correct * bel + rewards.wrong * (1.0 - bel)

    def value(bel, d):
        best = picks(bel).max()
        if d == 0:
            return best
        return max(best, max(ask(bel, q, d) for q in range(p_yes.shape[0])))

    def ask(bel, q, d):
        total = rewards.ask
        for lik, keep in ((p_yes[q], 1.0), (1.0 - p_yes[q], 1.0 - corrections)):
            p_z = float(lik @ bel)
            if p_z > 0:
                total += keep * p_z * value(lik * bel / p_z, d - 1) + (1.0 - keep) * p_z * _settled(rewards)
        return total

    ask_values = np.array([ask(b, q, depth) for q in range(p_yes.shape[0])]) if depth > 0 else np.array([])
    return _choose(picks(b), ask_values if ask_values.size else np.array([-np.inf]), b, p_yes)


__all__ = ["Rewards", "Plan", "plan", "plan_naive"]
