"""Evaluate the clarification policies against the simulated user: `python -m chatbot.evaluate --json`.

Each scenario is a seeded tabletop scene (`world.generate`, 6..12 objects) with 2..4
objects of one kind, sometimes two of them alike in colour, a target among them, and the
instruction "pick up the <kind>". The grounder grounds it; every policy then clarifies
the SAME scenario against a `SimUser` with the same seed, until it picks or gives up.
Reported per policy: mean questions asked, success (picked the target), mean seconds per
decision (`plan_seconds`, question building excluded: `model_seconds`), and the mean
questions for 2, 3 and 4 objects alike (`questions_by_alike`), and the mean `reward` under the
paper's reward table (+10 right, -10 wrong, -1 per question); `differences` gives the
paired per-scenario difference in questions between policies, with its standard error. For the POMDP,
`plan_seconds_6` is the mean time of one depth-4 plan with 6 candidates (`planning_speed`),
and `plan_seconds_6_distinct` the same when no two of its questions (12 to 16) are alike.
`--p-describe` sets how often the simulated user adds a description to an answer;
`--dialogs FILE` writes every dialog, for reading where the policies differ.

`crowded` is the pre-registered crowded set (chatbot/evaluation/crowded.py: 600 scenarios of
4-8 look-alikes, a 90%-truthful user with partial corrections), in the same shape.
`calibration` runs the POMDP with a success target P (`ClarifyConfig.target_success`) for P in
`TARGETS` on both sets: measured `success` on the ambiguous episodes, `questions`, and
`asked_unambiguous`, the share of unambiguous episodes (the target named outright) that asked
anything. `--quick` runs a small sample of each for a smoke check; the default is the full measurement.
Progress goes to stderr; the last stdout line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from dataclasses import replace
from statistics import mean

import numpy as np

from chatbot.clarify import Ask, Choose, Clarifier, ClarifyConfig
from chatbot.clarify.planner import Rewards, plan
from chatbot.clarify.policies import POLICIES, POMDP
from chatbot.clarify.pomdp import PomdpSession
from chatbot.evaluation.crowded import CROWDED_CONFIG, N_CROWDED, crowded_scenario
from chatbot.evaluation.simuser import SimUser, SimUserConfig
from grounders.base import GrounderError
from grounders.router import ADCG, GROUNDER_NAMES
from world.generate import generate
from world.scene import Scene

MAX_TURNS = 12  # a session that neither picks nor gives up by then counts as a failure
TARGETS = (0.85, 0.90, 0.95, 0.99)  # the success targets the calibration measures
N_CALIBRATION = 200  # scenarios per set and target (ambiguous and unambiguous episodes each)
CROWDED_USER = SimUserConfig(truthful=0.9, p_describe=0.5, partial=True)  # crowded.py's user

BASELINE_FIRST = tuple(reversed(POLICIES))  # the JSON line lists generic, heuristic, pomdp


def load_grounder(name: str):
    """The grounder named on the command line; 'template' is the attribute/geometry stand-in."""
    if name == "template":
        from chatbot.clarify.template_describer import TemplateGrounder

        return TemplateGrounder()
    from grounders import GROUNDERS

    return GROUNDERS[name]()


def scenario(index: int, base_seed: int = 0) -> tuple[Scene, str, int]:
    """(scene, kind, target id) for scenario `index`: 2..4 objects of `kind` among 6..12."""
    rng = random.Random(f"clarify-scenario-{base_seed}-{index}")
    k = 2 + index % 3  # as many scenarios with 2, 3 and 4 alike
    for attempt in range(200):
        n = rng.randint(6, 12)
        user = rng.choice(("front", "behind", "left", "right"))
        scene = generate("tabletop", seed=base_seed * 100_003 + index * 1009 + attempt, n_objects=n, user=user)
        kinds = sorted({o.kind for o in scene.objects if sum(p.kind == o.kind for p in scene.objects) == k})
        if kinds:
            break
    else:
        raise RuntimeError(f"scenario {index}: no tabletop scene with {k} objects of a kind in 200 tries")
    kind = rng.choice(kinds)
    same = [o for o in scene.objects if o.kind == kind]
    if rng.random() < 0.35:  # two alike in colour: self-referential questions stop being informative
        a, b = rng.sample(same, 2)
        scene = scene.with_objects([replace(o, color=a.color) if o.id == b.id else o for o in scene.objects])
    return scene, kind, rng.choice(same).id


def run_session(policy: str, scene: Scene, target: int, candidates: dict[int, float], grounder, reground,
                user_seed: int, config: ClarifyConfig | None = None, user: SimUserConfig | None = None) -> dict:
    """One clarification dialog; returns questions, success and timings."""
    session = Clarifier(policy, config).start(candidates, scene, grounder, reground)
    user = SimUser(scene, target, seed=user_seed, config=user)
    step = session.next()
    turns = []
    for _ in range(MAX_TURNS):
        if not isinstance(step, Ask):
            break
        said = user.answer(step)
        answer = session.answer(said)
        turns.append({"asked": step.text, "about": step.object_id, "kind": step.kind, "answer": said,
                      "read_as": answer.kind, "belief": {i: round(p, 3) for i, p in session.belief.items()}})
        step = session.next()
    return {"questions": session.n_questions, "success": isinstance(step, Choose) and step.object_id == target,
            "plan_seconds": session.plan_seconds, "model_seconds": session.model_seconds,
            "n_candidates": len(session.ids), "unclear": user.n_unclear, "turns": turns,
            "chose": step.object_id if isinstance(step, Choose) else None}


def _mean_best_of_three(p_yes: np.ndarray, beliefs: np.ndarray, depth: int) -> float:
    plan(beliefs[0], p_yes, depth)  # builds the cached lattice
    times = []
    for b in beliefs:
        runs = []
        for _ in range(3):  # best of three: the other processes on a shared machine are not the planner
            start = time.perf_counter()
            plan(b, p_yes, depth)
            runs.append(time.perf_counter() - start)
        times.append(min(runs))
    return float(np.mean(times))


def planning_speed(grounder, n_candidates: int = 6, n_plans: int = 50, seed: int = 0) -> tuple[float, float]:
    """Mean seconds of one depth-4 plan over `n_candidates` candidates (6 mugs), after one warm-up.

    Each of `n_plans` random beliefs is planned three times and the fastest run kept. Returns
    (the scene's own questions, the same made pairwise distinct so that none merge).
    """
    scene = generate("tabletop", seed=seed, n_objects=12)
    ids = [o.id for o in scene.objects[:n_candidates]]
    scene = scene.with_objects([replace(o, kind="mug") if o.id in ids else o for o in scene.objects])
    try:
        from world.scene import check_layout

        check_layout(scene.objects, "planning_speed")
    except ValueError:
        scene = scene.with_objects([o for o in scene.objects if o.id in ids])
    session = PomdpSession({i: 1.0 for i in ids}, scene, grounder, lambda t: grounder.ground(t, scene).probabilities)
    p_yes = session.p_yes()
    rng = np.random.default_rng(seed)
    beliefs = rng.dirichlet(np.ones(len(ids)), size=n_plans)
    # worst case: no two of the 2N questions alike, so none can be merged
    distinct = np.clip(p_yes + rng.uniform(0.0, 0.01, p_yes.shape), 0.0, 1.0)
    depth = session.config.depth
    return _mean_best_of_three(p_yes, beliefs, depth), _mean_best_of_three(distinct, beliefs, depth)


def evaluate(n_scenarios: int, grounder_name: str, base_seed: int = 0, policies=BASELINE_FIRST,
             config: ClarifyConfig | None = None, user: SimUserConfig | None = None, dialogs=None,
             planning: bool = True) -> dict:
    """Run every policy on the same scenarios; returns the summary dict printed as JSON.

    `user` changes how the simulated user answers (SimUserConfig; default: as the paper's
    observation model, corrections with 80% of its truthful answers). `dialogs`, a text
    file, gets one JSON line per scenario: every policy's questions, answers and outcome."""
    user = user or SimUserConfig()
    grounder = load_grounder(grounder_name)
    results: dict[str, list[dict]] = {p: [] for p in policies}
    for i in range(n_scenarios):
        scene, kind, target = scenario(i, base_seed)
        cache: dict[str, dict[int, float]] = {}

        def reground(text, scene=scene, cache=cache):
            if text not in cache:
                cache[text] = dict(grounder.ground(text, scene).probabilities)
            return cache[text]

        candidates = reground(f"pick up the {kind}")
        n_alike = sum(o.kind == kind for o in scene.objects)
        rows = {policy: run_session(policy, scene, target, candidates, grounder, reground, 7919 * i + 1, config, user)
                for policy in policies}
        for policy, row in rows.items():
            results[policy].append({**row, "n_alike": n_alike})
        if dialogs is not None:
            dialogs.write(json.dumps({"scenario": i, "kind": kind, "n_alike": n_alike, "target": target,
                                      **{p: {k: r[k] for k in ("questions", "success", "chose", "turns")}
                                         for p, r in rows.items()}}) + "\n")
        if (i + 1) % 25 == 0 or i + 1 == n_scenarios:
            done = ", ".join(f"{p} {mean(r['questions'] for r in results[p]):.2f}q "
                             f"{mean(r['success'] for r in results[p]):.3f}" for p in policies)
            print(f"[evaluate] {i + 1}/{n_scenarios} scenarios: {done}", file=sys.stderr, flush=True)
    summary: dict = {"scenarios": n_scenarios, "grounder": grounder_name, "p_describe": user.p_describe}
    if config is not None and config.plan_corrections:
        summary["plan_corrections"] = config.plan_corrections
    for policy in policies:
        rows = results[policy]
        times = [t for r in rows for t in r["plan_seconds"]]
        summary[policy] = {"questions": round(mean(r["questions"] for r in rows), 3),
                           "success": round(mean(r["success"] for r in rows), 3),
                           "reward": round(mean(dialog_reward(r) for r in rows), 3),
                           "plan_seconds": round(mean(times), 6) if times else 0.0,
                           "model_seconds": round(mean(r["model_seconds"] for r in rows), 6),
                           "questions_by_alike": {str(k): round(mean(r["questions"] for r in rows if r["n_alike"] == k), 3)
                                                  for k in sorted({r["n_alike"] for r in rows})}}
    summary["differences"] = paired_differences(results)
    if POMDP in summary and planning:
        own, distinct = planning_speed(grounder)
        summary[POMDP]["plan_seconds_6"] = round(own, 6)
        summary[POMDP]["plan_seconds_6_distinct"] = round(distinct, 6)
    return summary


def _reground_for(grounder, scene: Scene):
    cache: dict[str, dict[int, float]] = {}

    def reground(text):
        if text not in cache:
            cache[text] = dict(grounder.ground(text, scene).probabilities)
        return cache[text]

    return reground


def evaluate_crowded(n_scenarios: int, grounder, base_seed: int = 0, policies=BASELINE_FIRST) -> dict:
    """Every policy on the crowded set (crowded.py), paired; the same shape as `evaluate`'s policies."""
    results: dict[str, list[dict]] = {p: [] for p in policies}
    for i in range(n_scenarios):
        c = crowded_scenario(i, base_seed)
        reground = _reground_for(grounder, c.scene)
        candidates = reground(c.instruction)
        for policy in policies:
            results[policy].append(run_session(policy, c.scene, c.target, candidates, grounder, reground,
                                               7919 * i + 3, CROWDED_CONFIG, CROWDED_USER))
        if (i + 1) % 50 == 0 or i + 1 == n_scenarios:
            done = ", ".join(f"{p} {mean(r['questions'] for r in results[p]):.2f}q "
                             f"{mean(r['success'] for r in results[p]):.3f}" for p in policies)
            print(f"[evaluate] crowded {i + 1}/{n_scenarios}: {done}", file=sys.stderr, flush=True)
    summary: dict = {"scenarios": n_scenarios}
    for policy in policies:
        rows = results[policy]
        summary[policy] = {"questions": round(mean(r["questions"] for r in rows), 3),
                           "success": round(mean(r["success"] for r in rows), 3),
                           "reward": round(mean(dialog_reward(r) for r in rows), 3)}
    summary["differences"] = paired_differences(results)
    summary["differences"].update(paired_differences(results, "reward"))
    return summary


def unambiguous_instruction(scene: Scene, target: int) -> tuple[str, int] | None:
    """An instruction that names one object outright: the target by colour and kind (or size, colour
    and kind) when no other object shares them, else an object alone of its kind, else one alone in
    its colour and kind; None when the scene has no such object."""
    def alone(obj, keys):
        return sum(all(getattr(o, k) == getattr(obj, k) for k in keys) for o in scene.objects) == 1

    t = scene.by_id(target)
    if alone(t, ("kind", "color")):
        return f"pick up the {t.color} {t.kind}", target
    if alone(t, ("kind", "color", "size")):
        return f"pick up the {t.size} {t.color} {t.kind}", target
    for o in scene.objects:
        if alone(o, ("kind",)):
            return f"pick up the {o.kind}", o.id
    for o in scene.objects:
        if alone(o, ("kind", "color")):
            return f"pick up the {o.color} {o.kind}", o.id
    return None


def calibration(n_scenarios: int, grounder, targets=TARGETS, base_seed: int = 0) -> list[dict]:
    """The POMDP with a success target P on both sets (module docstring): one row per set and P."""
    rows = []
    for set_name in ("default", "crowded"):
        episodes = []
        for i in range(n_scenarios):
            if set_name == "default":
                scene, kind, target = scenario(i, base_seed)
                phrase = f"pick up the {kind}"
                plain, plain_target = unambiguous_instruction(scene, target) or (None, None)
                user, config = SimUserConfig(), ClarifyConfig()
            else:
                c = crowded_scenario(i, base_seed)
                scene, phrase, target = c.scene, c.instruction, c.target
                plain, plain_target = c.unambiguous, c.unambiguous_target
                user, config = CROWDED_USER, CROWDED_CONFIG
            episodes.append((scene, phrase, target, plain, plain_target, user, config, 7919 * i + 5))
        for p in targets:
            ambiguous, asked_plain = [], []
            for scene, phrase, target, plain, plain_target, user, config, seed in episodes:
                reground = _reground_for(grounder, scene)
                cfg = replace(config, target_success=p)
                ambiguous.append(run_session(POMDP, scene, target, reground(phrase), grounder, reground, seed, cfg,
                                             user))
                if plain is not None:
                    got = run_session(POMDP, scene, plain_target, reground(plain), grounder, reground, seed, cfg, user)
                    asked_plain.append(got["questions"] > 0)
            rows.append({"set": set_name, "target": p, "success": round(mean(r["success"] for r in ambiguous), 3),
                         "questions": round(mean(r["questions"] for r in ambiguous), 3),
                         "asked_unambiguous": round(mean(asked_plain), 3)})
            print(f"[evaluate] calibration {rows[-1]}", file=sys.stderr, flush=True)
    return rows


def dialog_reward(row: dict, rewards: Rewards | None = None) -> float:
    """The dialog's return under INGRESS's reward table (what the POMDP maximises): +10 for the
    right object, -10 for a wrong one or none, -1 per question."""
    r = rewards or Rewards()
    return (r.correct if row["success"] else r.wrong) + r.ask * row["questions"]


def paired_differences(results: dict[str, list[dict]], what: str = "questions") -> dict[str, dict[str, float]]:
    """Mean per-scenario difference in questions, with its standard error, for each neighbouring
    pair of policies ('pomdp-heuristic', 'heuristic-generic'): the same scenarios, so the
    comparison is paired, and a difference within about two errors is no difference."""
    out = {}
    value = dialog_reward if what == "reward" else (lambda r: r["questions"])
    suffix = "" if what == "questions" else f" {what}"
    for a, b in zip(POLICIES, POLICIES[1:]):
        if a in results and b in results and len(results[a]) > 1:
            d = np.array([value(ra) - value(rb) for ra, rb in zip(results[a], results[b])], dtype=float)
            out[f"{a}-{b}{suffix}"] = {what: round(float(d.mean()), 3),
                                       "se": round(float(d.std(ddof=1) / np.sqrt(d.size)), 3)}
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m chatbot.evaluate", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the summary as one JSON line (always the last line)")
    parser.add_argument("--scenarios", type=int, default=200, help="how many ambiguous scenarios (default 200)")
    parser.add_argument("--grounder", default=ADCG, choices=(*GROUNDER_NAMES, "template"),
                        help="who grounds, describes and re-grounds: the real ADCG (default) or neural grounder, "
                             "or the attribute/geometry template stand-in")
    parser.add_argument("--seed", type=int, default=0, help="base seed of the scenarios (default 0)")
    parser.add_argument("--plan-corrections", type=float, default=0.0, metavar="RHO",
                        help="ablation: the POMDP plans with a third answer group, a 'no' whose description "
                             "settles the target with probability RHO (default 0: equation 4's yes/no, the paper)")
    parser.add_argument("--p-describe", type=float, default=SimUserConfig.p_describe, metavar="P",
                        help="how often the simulated user adds a description to a truthful answer "
                             f"(default {SimUserConfig.p_describe}); 0 answers yes / no only")
    parser.add_argument("--target-success", type=float, metavar="P",
                        help="run the default set's policies with a success target P: act only when the belief "
                             "gives the likeliest object at least P (the calibration rows measure P in "
                             f"{', '.join(map(str, TARGETS))} whatever this says)")
    parser.add_argument("--quick", action="store_true",
                        help="a smoke run: 30 default scenarios, 30 crowded, 20 per calibration row "
                             "(the default, without it, is the full measurement)")
    parser.add_argument("--no-crowded", action="store_true", help="skip the crowded set and the calibration")
    parser.add_argument("--dialogs", type=argparse.FileType("w"), metavar="FILE",
                        help="also write every scenario's dialogs (questions, answers, outcome per policy) "
                             "to FILE, one JSON line per scenario")
    args = parser.parse_args(argv)
    if args.scenarios < 1:
        parser.error(f"--scenarios must be at least 1, got {args.scenarios}")
    if not 0.0 <= args.plan_corrections <= 1.0:
        parser.error(f"--plan-corrections must be a probability 0..1, got {args.plan_corrections}")
    if not 0.0 <= args.p_describe <= 1.0:
        parser.error(f"--p-describe must be a probability 0..1, got {args.p_describe}")
    if args.target_success is not None and not 0.0 < args.target_success < 1.0:
        parser.error(f"--target-success must be a probability between 0 and 1, got {args.target_success}")
    n_default = 30 if args.quick else args.scenarios
    try:
        summary = evaluate(n_default, args.grounder, args.seed, config=ClarifyConfig(
            plan_corrections=args.plan_corrections, target_success=args.target_success),
            user=replace(SimUserConfig(), p_describe=args.p_describe), dialogs=args.dialogs)
        if not args.no_crowded:
            grounder = load_grounder(args.grounder)
            summary["crowded"] = evaluate_crowded(30 if args.quick else N_CROWDED, grounder, args.seed)
            summary["calibration"] = calibration(20 if args.quick else N_CALIBRATION, grounder, base_seed=args.seed)
    except (ImportError, GrounderError) as exc:
        print(f"cannot load the {args.grounder} grounder: {exc}; or try --grounder template", file=sys.stderr)
        return 2
    finally:
        if args.dialogs is not None:
            args.dialogs.close()
    if not args.json:
        for policy in BASELINE_FIRST:
            print(f"{policy:10s} {summary[policy]}", file=sys.stderr)
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
