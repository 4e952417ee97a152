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
(ranked in the combinatorial number system) stands for all of them: at 6 candidates (12 questions,
24 pairs) depth 4 has 17,550 leaves instead of 331,776, evaluated level by level in
numpy. Identical questions (equal rows of p_yes) are merged first (symmetry). The lattice
of multisets depends only on (pairs, depth) and is cached. `plan_naive` is the plain
recursive tree over ordered paths, kept for the parity test.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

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


@lru_cache(maxsize=8)
def _binomials(n_max: int, k_max: int) -> np.ndarray:
    """C(n, k) for n < n_max, k <= k_max, as int64 (the combinatorial number system's table)."""
    table = np.zeros((n_max, k_max + 1), dtype=np.int64)
    table[:, 0] = 1
    for n in range(1, n_max):
        table[n, 1:] = table[n - 1, 1:] + table[n - 1, :-1]
    return table


def _ranks(nodes: np.ndarray, binom: np.ndarray) -> np.ndarray:
    """Colex rank of each sorted multiset row: sum_i C(a_i + i, i + 1) (a bijection onto 0..count-1)."""
    k = nodes.shape[1]
    if k == 0:
        return np.zeros(len(nodes), dtype=np.intp)
    return binom[nodes + np.arange(k), np.arange(1, k + 1)].sum(axis=1).astype(np.intp)


@lru_cache(maxsize=16)
def _lattice(m: int, depth: int) -> tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """Multiset nodes per level, indexed by colex rank: each node's parent (its multiset less its
    largest pair) and that pair, and the child index for every (node, pair)."""
    binom = _binomials(m + depth + 1, depth + 1)
    nodes = np.zeros((1, 0), dtype=np.intp)
    parents, lasts, children = [np.zeros(1, dtype=np.intp)], [np.zeros(1, dtype=np.intp)], []
    for d in range(depth):
        grown = np.concatenate([np.repeat(nodes, m, axis=0), np.tile(np.arange(m), len(nodes))[:, None]], axis=1)
        grown.sort(axis=1)  # (n_d * m, d + 1)
        rank = _ranks(grown, binom)
        children.append(rank.reshape(len(nodes), m))
        nodes = np.empty((int(binom[m + d, d + 1]), d + 1), dtype=np.intp)
        nodes[rank] = grown
        parents.append(_ranks(nodes[:, :-1], binom))
        lasts.append(nodes[:, -1].copy())
    return parents, lasts, children


def clear_cache() -> None:
    """Forget the cached question lattices (a benchmark times the first, uncached call)."""
    _lattice.cache_clear()


def _merge_questions(p_yes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique rows of p_yes (in first-seen order) and, per original question, its unique row."""
    _, first, inverse = np.unique(np.round(p_yes, 12), axis=0, return_index=True, return_inverse=True)
    rank = np.empty_like(first)
    rank[np.argsort(first)] = np.arange(first.size)  # unique row -> position in first-seen order
    return p_yes[np.sort(first)], rank[inverse.reshape(-1)]


def _best_pick(u: np.ndarray, mass: np.ndarray, r: Rewards) -> np.ndarray:
    """max_x R_pick(u, x) for (N, n) unnormalised beliefs: correct * u_max + wrong * (|u| - u_max)."""
    top = u.max(axis=0)
    return r.correct * top + r.wrong * (mass - top)


def plan(belief, p_yes, depth: int = 4, rewards: Rewards = Rewards(), corrections: float = 0.0) -> Plan:
    """The best first action for `belief` (N,) with questions `p_yes` (Q, N), exact to `depth`.

    `corrections` (rho, default 0 = equation 4 exactly) is an optional third observation
    group for the ablation in the README: a "no" comes with a description that settles the
    target with probability rho, a leaf worth `_settled` per unit of mass. Ties: `_choose`.
    """
    b = np.asarray(belief, dtype=float)
    b = b / b.sum()
    pick_root = rewards.correct * b + rewards.wrong * (1.0 - b)
    p_yes = np.asarray(p_yes, dtype=float).reshape(-1, b.size)
    if depth <= 0 or p_yes.shape[0] == 0:
        return _choose(pick_root, np.array([-np.inf]), b, np.zeros((1, b.size)))
    unique, row_of = _merge_questions(p_yes)
    likelihood = np.empty((b.size, 2 * len(unique)))  # (N, pairs): pair 2q is yes to q, 2q+1 no
    likelihood[:, 0::2], likelihood[:, 1::2] = unique.T, 1.0 - unique.T
    parents, lasts, children = _lattice(likelihood.shape[1], depth)
    u = [b[:, None]]  # states on axis 0, so each reduction runs over a few long rows
    for d in range(1, depth + 1):
        u.append(u[d - 1][:, parents[d]] * likelihood[:, lasts[d]])  # (N, n_d)
    w = _best_pick(u[depth], u[depth].sum(axis=0), rewards)  # (n_depth,)
    for d in range(depth - 1, -1, -1):
        ch, mass = children[d], u[d].sum(axis=0)
        ask = rewards.ask * mass[:, None] + w[ch[:, 0::2]] + (1.0 - corrections) * w[ch[:, 1::2]]  # (n_d, Q)
        if corrections:
            ask += corrections * _settled(rewards) * ((1.0 - unique) @ u[d]).T
        if d == 0:
            ask_root = ask[0]
        w = np.maximum(_best_pick(u[d], mass, rewards), ask.max(axis=1))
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


__all__ = ["clear_cache", "Rewards", "Plan", "plan", "plan_naive"]
