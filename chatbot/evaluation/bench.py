"""Benchmark: seconds from a typed, unambiguous instruction to the pick finished in simulation.

    python -m chatbot.bench --json [--instructions 50] [--grounder auto]

Runs the real path (DialogManager.handle: cleaning, perspective, command parsing,
routing, grounding, the pybullet pick with its physical checks, the ASCII map) on
generated tabletop and block scenes. Each instruction names one object by a
description no other object shares ("pick up the blue mug"), so no question is asked;
after each pick an untimed undo puts the object back. The median is over the
instructions that ended in the right pick (`picked_right` of `instructions`). Models load and warm up first
(not timed; reported as `load_seconds`). Progress goes to stderr; the last line on
stdout is one JSON object with `median_seconds_to_pick` (target <= 1 s).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from grounders.router import DEFAULT_MODE, MODES
from world.provenance import cpu_name, git_commit
from world.scene import Scene, SceneObject

SCENES = (("tabletop", 8), ("tabletop", 12), ("row", 6), ("mixed", 10), ("scatter", 8))
VERBS = ("pick up", "grab", "take", "please pick up", "could you get")


def unique_descriptions(scene: Scene) -> list[tuple[SceneObject, str]]:
    """Objects that a colour and kind (or size, colour and kind) name alone, with those words."""
    out = []
    # A block with another on top cannot be picked at all: leave it out, the bench times picks.
    covered = {i for tower in scene.structures.get("tower", []) for i in tower[:-1]}
    for obj in (o for o in scene.objects if o.id not in covered):
        same = [o for o in scene.objects if o.kind == obj.kind and o.color == obj.color]
        if len(same) == 1:
            out.append((obj, f"the {obj.color} {obj.kind}"))
        elif sum(o.size == obj.size for o in same) == 1:
            out.append((obj, f"the {obj.size} {obj.color} {obj.kind}"))
    return out


def instructions(n: int) -> list[tuple[Scene, int, str]]:
    """`n` (scene, object id, instruction) triples, cycling over seeded scenes."""
    from world.generate import generate

    out: list[tuple[Scene, int, str]] = []
    seed = 0
    while len(out) < n:
        for generator, n_objects in SCENES:
            scene = generate(generator, seed=seed, n_objects=n_objects)
            for k, (obj, words) in enumerate(unique_descriptions(scene)[:3]):
                out.append((scene, obj.id, f"{VERBS[(seed + k) % len(VERBS)]} {words}"))
        seed += 1
    return out[:n]



def run(n: int, grounder: str) -> dict:
    """Time `n` instructions; returns the JSON record."""
    from chatbot.dialog import DialogManager
    from chatbot.dialog.events import Grounded, Picked

    cases = instructions(n)
    start = time.perf_counter()
    dm = DialogManager(cases[0][0], grounder=grounder, transcript=False)
    dm.load_models(progress=lambda msg: print(f"bench: {msg}", file=sys.stderr, flush=True))
    dm.handle("what do you see")  # warm-up: first parses, first render
    load_s = time.perf_counter() - start
    times, picked, failures, grounders_used = [], [], [], {}
    current = None
    for i, (scene, obj_id, text) in enumerate(cases):
        if scene is not current:
            dm.new_scene(scene)
            current = scene
        t0 = time.perf_counter()
        reply = dm.handle(text)
        times.append(time.perf_counter() - t0)
        got = [e.object for e in reply.events if isinstance(e, Picked)]
        for e in reply.events:
            if isinstance(e, Grounded):
                grounders_used[e.grounder] = grounders_used.get(e.grounder, 0) + 1
        if got == [obj_id]:
            picked.append(times[-1])
        else:
            failures.append({"text": text, "want": obj_id, "reply": reply.text[:120]})
        if dm.state["held"] is not None or got:
            dm.undo()
        if dm.state["mode"] != "idle":
            dm.handle("cancel")
        print(f"bench: {i + 1}/{len(cases)} {times[-1]:.3f}s {text!r}", file=sys.stderr, flush=True)
    dm.close()
    # The median is over the instructions that ended in the right pick: a refusal ("too wide for
    # my gripper") is fast and would flatter the number.
    picked.sort()
    timed = picked or sorted(times)
    return {"bench": "dialog_pick", "instructions": len(times), "grounder": grounder,
            "median_seconds_to_pick": round(statistics.median(timed), 4),
            "p90_seconds": round(timed[int(0.9 * (len(timed) - 1))], 4), "max_seconds": round(timed[-1], 4),
            "median_seconds_all_replies": round(statistics.median(times), 4),
            "picked_right": len(picked), "grounders_used": grounders_used, "load_seconds": round(load_s, 2),
            "failures": failures[:5], "cpu": cpu_name(), "commit": git_commit()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m chatbot.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print only the JSON line on stdout (the default output)")
    parser.add_argument("--instructions", type=int, default=50, help="how many instructions to time (default 50)")
    parser.add_argument("--grounder", choices=MODES, default=DEFAULT_MODE, help="routing (default auto)")
    args = parser.parse_args(argv)
    if args.instructions < 1:
        parser.error(f"--instructions must be at least 1, got {args.instructions}")
    print(json.dumps(run(args.instructions, args.grounder)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
