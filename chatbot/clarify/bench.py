"""Planner benchmark: the direct exact search against the naive tree and against pomdp-py.

    python -m chatbot.clarify.bench --json

Measures, at 6 candidates and depth 4 on one scene's real questions (the template
describer; 12 questions, so 36 actions with the picks): `direct_ms`, our `planner.plan`
(median of warm runs); `naive_ms`, the same search as a plain recursion over ordered
paths (`plan_naive`); and, when pomdp-py is installed (it is not a dependency:
`pip install pomdp-py==1.3.5.1`), the same model in pomdp-py: its exact belief-tree
`value` on small cases (timed, and checked equal to ours; extrapolated to 6 / depth 4 by
its branching factor) and its POUCT Monte Carlo planner, with the exact value its root
action loses (`mean_regret`). pomdp-py's finite horizon may end on a question where ours
must pick, so values can differ at depth 1 (never seen at depth >= 2); its chosen action
is checked to be one of our optimal ones (ties are common: equal candidates).
Progress on stderr; one JSON line.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

import numpy as np

from chatbot.clarify.planner import Rewards, plan, plan_naive


def questions_6(seed: int = 0) -> np.ndarray:
    """p_yes (12, 6) for six alike mugs in a generated scene, through the template describer."""
    from dataclasses import replace

    from chatbot.clarify.pomdp import PomdpSession
    from chatbot.evaluation.evaluate import load_grounder
    from world.generate import generate

    scene = generate("tabletop", seed=seed, n_objects=6)
    scene = scene.with_objects([replace(o, kind="mug", size="medium") for o in scene.objects])
    grounder = load_grounder("template")
    ids = scene.ids
    session = PomdpSession({i: 1.0 for i in ids}, scene, grounder, lambda t: grounder.ground(t, scene).probabilities)
    return session.p_yes()


def _median_ms(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return 1000 * statistics.median(times)


def bench_direct(p_yes: np.ndarray, beliefs: np.ndarray, depth: int) -> dict:
    plan(beliefs[0], p_yes, depth)  # warm the cached lattice
    lattice_start = time.perf_counter()
    from chatbot.clarify import planner

    planner.clear_cache()
    plan(beliefs[0], p_yes, depth)
    first_ms = 1000 * (time.perf_counter() - lattice_start)
    per = [_median_ms(lambda b=b: plan(b, p_yes, depth), 3) for b in beliefs]
    return {"direct_ms": round(statistics.median(per), 3), "direct_first_call_ms": round(first_ms, 1)}


def pomdp_py_model(p_yes: np.ndarray, rewards: Rewards | None = None):
    """The disambiguation POMDP in pomdp-py's terms: S, A, Z, T, O, R (a 'done' state after a pick)."""
    import pomdp_py

    rewards = rewards or Rewards()
    n_q, n = p_yes.shape

    class S(pomdp_py.SimpleState):
        pass

    class A(pomdp_py.SimpleAction):
        """'ask:3' or 'pick:2' (pomdp-py's simple actions are named by a string)."""

        @property
        def data(self):
            kind, index = self.name.split(":")
            return kind, int(index)

    class Z(pomdp_py.SimpleObservation):
        pass

    states = [S(i) for i in range(n)] + [S("done")]
    actions = [A(f"ask:{q}") for q in range(n_q)] + [A(f"pick:{x}") for x in range(n)]
    observations = [Z("yes"), Z("no"), Z("none")]

    class Trans(pomdp_py.TransitionModel):
        def probability(self, next_state, state, action):
            target = S("done") if state.data == "done" or action.data[0] == "pick" else state
            return 1.0 if next_state == target else 0.0

        def sample(self, state, action):
            return S("done") if state.data == "done" or action.data[0] == "pick" else state

        def get_all_states(self):
            return states

    class Obs(pomdp_py.ObservationModel):
        def probability(self, observation, next_state, action):
            if next_state.data == "done" or action.data[0] == "pick":
                return 1.0 if observation.data == "none" else 0.0
            p = p_yes[action.data[1], next_state.data]
            return {"yes": p, "no": 1.0 - p}.get(observation.data, 0.0)

        def sample(self, next_state, action):
            if next_state.data == "done" or action.data[0] == "pick":
                return Z("none")
            return Z("yes") if np.random.random() < p_yes[action.data[1], next_state.data] else Z("no")

        def get_all_observations(self):
            return observations

    class Rew(pomdp_py.RewardModel):
        def sample(self, state, action, next_state):
            if state.data == "done":
                return 0.0
            if action.data[0] == "pick":
                return rewards.correct if action.data[1] == state.data else rewards.wrong
            return rewards.ask

    class Roll(pomdp_py.RolloutPolicy):
        def sample(self, state):
            return actions[np.random.randint(len(actions))]

        def get_all_actions(self, state=None, history=None):
            return actions

        def rollout(self, state, history=None):
            return self.sample(state)

    return states, actions, observations, Trans(), Obs(), Rew(), Roll()


def pomdp_py_exact(p_yes: np.ndarray, belief: np.ndarray, depth: int) -> tuple[str, int, float, float]:
    """pomdp-py's exact `qvalue` for every root action: (action, index, value, seconds)."""
    import pomdp_py

    states, actions, observations, t, o, r, _ = pomdp_py_model(p_yes)
    b = pomdp_py.Histogram({s: (float(belief[s.data]) if s.data != "done" else 0.0) for s in states})
    start = time.perf_counter()
    q = [pomdp_py.qvalue(b, a, states, actions, observations, t, o, r, 1.0, horizon=depth + 1) for a in actions]
    seconds = time.perf_counter() - start
    best = int(np.argmax(q))
    return actions[best].data[0], actions[best].data[1], float(q[best]), seconds


def pomdp_py_pouct(p_yes: np.ndarray, belief: np.ndarray, depth: int, num_sims: int) -> tuple[str, int, float]:
    """POUCT's root action after `num_sims` simulations: (action, index, seconds)."""
    import pomdp_py

    states, actions, observations, t, o, r, policy = pomdp_py_model(p_yes)
    b = pomdp_py.Histogram({s: (float(belief[s.data]) if s.data != "done" else 0.0) for s in states})
    agent = pomdp_py.Agent(b, policy, t, o, r)
    planner = pomdp_py.POUCT(max_depth=depth + 1, discount_factor=1.0, num_sims=num_sims, planning_time=-1,
                             exploration_const=10.0, rollout_policy=policy)
    start = time.perf_counter()
    action = planner.plan(agent)
    return action.data[0], action.data[1], time.perf_counter() - start


def _regret(p_yes: np.ndarray, belief: np.ndarray, depth: int, action: str, index: int) -> float:
    """Exact value lost by taking (action, index) at the root instead of the best action."""
    exact = plan(belief, p_yes, depth)
    q = exact.pick_values[index] if action == "pick" else exact.ask_values[index]
    return exact.value - q


def bench_pomdp_py(p_yes6: np.ndarray, beliefs: np.ndarray, depth: int) -> dict:
    out: dict = {}
    exact = {}
    for n, d in ((2, 2), (2, 3), (3, 2), (3, 3), (6, 1), (6, 2)):
        sub = p_yes6[np.r_[0:n, 6:6 + n]][:, :n]
        b = beliefs[1][:n] / beliefs[1][:n].sum()
        action, index, value, seconds = pomdp_py_exact(sub, b, d)
        ours = plan(b, sub, d)
        exact[f"n{n}_d{d}"] = {"ms": round(1000 * seconds, 2), "same_value": abs(value - ours.value) < 1e-6,
                               "action_optimal_for_us": _regret(sub, b, d, action, index) < 1e-9}
        print(f"[bench] pomdp-py exact n={n} depth={d}: {exact[f'n{n}_d{d}']}", file=sys.stderr)
    out["pomdp_py_exact"] = exact
    growth = exact["n6_d2"]["ms"] / max(exact["n6_d1"]["ms"], 1e-9)  # per extra level at 6 candidates
    out["pomdp_py_exact_ms_6_depth4_estimated"] = round(exact["n6_d2"]["ms"] * growth ** (depth - 2), 0)
    pouct = {}
    for sims in (500, 2000, 8000):
        regrets, secs = [], []
        for b in beliefs[:10]:
            action, index, seconds = pomdp_py_pouct(p_yes6, b, depth, sims)
            regrets.append(_regret(p_yes6, b, depth, action, index))
            secs.append(seconds)
        pouct[str(sims)] = {"ms": round(1000 * statistics.median(secs), 1),
                            "mean_regret": round(float(np.mean(regrets)), 3),
                            "optimal_share": float(np.mean([r < 1e-6 for r in regrets]))}
        print(f"[bench] POUCT {sims} sims: {pouct[str(sims)]}", file=sys.stderr)
    out["pomdp_py_pouct_6_depth4"] = pouct
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m chatbot.clarify.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON line (always the last line)")
    parser.add_argument("--depth", type=int, default=4, help="questions looked ahead (default 4)")
    parser.add_argument("--skip-naive", action="store_true", help="skip the slow naive recursion")
    args = parser.parse_args(argv)
    p_yes = questions_6()
    rng = np.random.default_rng(0)
    beliefs = np.vstack([np.full(6, 1 / 6), rng.dirichlet(np.ones(6), size=19)])
    result: dict = {"bench": "clarify_planner", "n_candidates": 6, "depth": args.depth,
                    "n_questions": int(p_yes.shape[0])}
    result.update(bench_direct(p_yes, beliefs, args.depth))
    worst = np.clip(0.01 + 0.98 * np.vstack([np.eye(6), np.eye(6)]) + rng.random((12, 6)) * 0.05, 0.0, 1.0)
    result["direct_ms_12_distinct_questions"] = bench_direct(worst, beliefs, args.depth)["direct_ms"]
    print(f"[bench] direct: {result['direct_ms']} ms per plan ({result['direct_ms_12_distinct_questions']} ms "
          "when no two questions are alike)", file=sys.stderr)
    if not args.skip_naive:
        start = time.perf_counter()
        slow = plan_naive(beliefs[0], p_yes, args.depth)
        result["naive_ms"] = round(1000 * (time.perf_counter() - start), 1)
        fast = plan(beliefs[0], p_yes, args.depth)
        result["naive_same_as_direct"] = (slow.action, slow.index) == (fast.action, fast.index)
        print(f"[bench] naive: {result['naive_ms']} ms", file=sys.stderr)
    try:
        import pomdp_py  # noqa: F401
    except ImportError:
        result["pomdp_py"] = None
        print("[bench] pomdp-py not installed; pip install pomdp-py==1.3.5.1 to compare", file=sys.stderr)
    else:
        result.update(bench_pomdp_py(p_yes, beliefs, args.depth))
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
