"""`python -m chatbot.tasks --json`: generated multi-step episodes over generated scenes.

Each episode is one to two instructions to a fresh conversation on a seeded scene: a
sequence of 2-4 moves, a quantified move ("put the red blocks next to the mug"), a stack,
a row, a swap, a put-back, or a do-the-same. What the world must look like afterwards is
written as `after:`-style facts (chatbot/transcripts/replay.py's `check_after`), plus,
for swaps, "A stands where B stood". The last stdout line is JSON:

    {"episodes", "success" (every fact holds), "step_success" (moves done / moves asked),
     "seconds_per_step" (median over episodes of wall time per move), "partial_kept" (of the
     failed episodes that finished some moves, the share whose finished moves stayed), ...}

Progress goes to stderr. `--episodes N` for a quick run.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from dataclasses import dataclass, field
from typing import Any

from chatbot.evaluation.bench import unique_descriptions
from world.scene import Scene

KINDS = ("sequence", "quantified", "stack", "row", "swap", "put_back", "same")
SCENES = (("blocks", 8), ("tabletop", 8), ("blocks", 10), ("tabletop", 10), ("scatter", 8))
SWAP_M = 0.02  # a swapped object stands within this of where the other one stood


@dataclass
class Episode:
    """The words said, in turns, the facts that must hold after the last, and the moves asked for."""

    kind: str
    scene: Scene
    turns: list[str]
    after: dict[str, Any]
    moves: int
    swapped: tuple[tuple[int, int], ...] = ()
    notes: dict[str, Any] = field(default_factory=dict)


def _free(scene: Scene) -> list[tuple[Any, str]]:
    """Objects that a few words name alone and that stand free (nothing on them, on the table)."""
    under = {i for tower in scene.structures.get("tower", []) for i in tower[:-1]}
    on_top = {i for tower in scene.structures.get("tower", []) for i in tower[1:]}
    return [(o, w) for o, w in unique_descriptions(scene) if o.id not in under and o.id not in on_top]


def _groups(scene: Scene, free_ids: set[int]) -> list[tuple[str, str, list[int]]]:
    """(colour, kind, ids) for every colour and kind that 2-4 free objects share, and no other object has."""
    out = []
    for color in sorted({o.color for o in scene.objects}):
        for kind in sorted({o.kind for o in scene.objects}):
            ids = [o.id for o in scene.objects if o.color == color and o.kind == kind]
            if 2 <= len(ids) <= 4 and set(ids) <= free_ids and kind not in ("bowl",):
                out.append((color, kind, ids))
    return out


def _plural(kind: str) -> str:
    return "teddies" if kind == "teddy" else kind + "s"


def episode(index: int, scene: Scene) -> Episode | None:
    """The `index`-th episode kind on `scene`, or None when the scene has no objects for it."""
    free = _free(scene)
    kind = KINDS[index % len(KINDS)]
    if kind == "sequence":
        n = 2 + index % 3
        if len(free) < 2 * n:
            n = len(free) // 2
        if n < 2:
            return None
        movers, marks = free[:n], free[n:2 * n]
        parts, after = [], {"held": None, "next_to": [], "rests_on": []}
        for (o, w), (m, mw) in zip(movers, marks):
            if o.kind in ("block", "lego") and m.kind in ("block", "lego", "can") and o.size != "large":
                parts.append(f"put {w} on {mw}")
                after["rests_on"].append((o.id, m.id))
            else:
                parts.append(f"put {w} next to {mw}")
                after["next_to"].append((o.id, m.id))
        joiners = (", then ", " and then ", " and ", ", after that ")
        text = parts[0]
        for j, part in enumerate(parts[1:]):
            text += joiners[(index + j) % len(joiners)] + (part if j % 2 == 0 else part.removeprefix("put "))
        return Episode(kind, scene, [text], {k: v for k, v in after.items() if v != []}, n)
    if kind in ("quantified", "stack", "row"):
        groups = _groups(scene, {o.id for o, _ in free})
        if kind == "stack":
            groups = [g for g in groups if g[1] in ("block", "lego")]
        if not groups:
            return None
        color, okind, ids = groups[index % len(groups)]
        words = f"the {color} {_plural(okind)}"
        if kind == "quantified":
            marks = [(m, mw) for m, mw in free if m.id not in ids]
            if not marks:
                return None
            m, mw = marks[index % len(marks)]
            quant = ("all", "both" if len(ids) == 2 else "all", "every one of")[index % 3]
            text = f"put {quant} {words} next to {mw}" if quant != "every one of" else f"move every {color} {okind} next to {mw}"
            return Episode(kind, scene, [text], {"held": None, "next_to": [(i, m.id) for i in ids]}, len(ids))
        if kind == "stack":
            text = (f"stack {words}", f"make a tower of {words}", f"stack {words} on top of each other")[index % 3]
            return Episode(kind, scene, [text], {"held": None}, len(ids) - 1, notes={"tower": ids})
        start = {o.id: o.position for o in scene.objects}
        for k in range(4):  # a side where they do not stand in a row already
            region = ("front", "back", "left", "right")[(index + k) % 4]
            text = f"put {words} in a row along the {region}" if index % 2 else f"line up {words} at the {region}"
            ep = Episode(kind, scene, [text], {"held": None, "on_table": ids}, len(ids), notes={"row": (ids, region)})
            if _extra_facts(ep, scene, start):
                return ep
        return None
    if len(free) < 3:
        return None
    (a, aw), (b, bw), (c, _) = free[index % 2], free[2], free[(index % 2) ^ 1]
    if kind == "swap":
        text = (f"swap {aw} and {bw}", f"swap {aw} with {bw}", f"switch {aw} and {bw}")[index % 3]
        return Episode(kind, scene, [text], {"held": None}, 3, swapped=((a.id, b.id), (b.id, a.id)))
    if kind == "put_back":
        move = f"put {aw} next to {bw}" if index % 2 else f"pick up {aw} and put it next to {bw}"
        back = ("put it back", f"put {aw} back where it was", "put it back where it was")[index % 3]
        return Episode(kind, scene, [move, back], {"held": None, "unmoved": (a.id,)}, 2)
    other = c if c.id != a.id else free[3][0] if len(free) > 3 else None
    if other is None or other.id in (a.id, b.id):
        return None
    ow = next(w for o, w in free if o.id == other.id)
    same = ("do the same with", "same with", "now do the same with")[index % 3]
    return Episode(kind, scene, [f"put {aw} next to {bw}", f"{same} {ow}"],
                   {"held": None, "next_to": [(a.id, b.id), (other.id, b.id)]}, 2)


def episodes(n: int) -> list[Episode]:
    from world.generate import generate

    out: list[Episode] = []
    seed = 0
    while len(out) < n:
        generator, n_objects = SCENES[seed % len(SCENES)]
        scene = generate(generator, seed=seed, n_objects=n_objects)
        got = episode(len(out) + seed // len(SCENES), scene)
        if got is not None:
            out.append(got)
        seed += 1
    return out


def _extra_facts(ep: Episode, scene: Scene, start: dict[int, tuple]) -> list[str]:
    """The facts `after:` has no key for: a swap's new places, a tower's shape, a row's region."""
    from chatbot.transcripts.replay import on_table, resting_ids
    from world import space

    problems = []
    for a, b in ep.swapped:
        d = math.dist(scene.by_id(a).position[:2], start[b][:2])
        if d > SWAP_M:
            problems.append(f"object {a} is {d:.3f} m from where {b} stood")
    tower = ep.notes.get("tower")
    if tower:
        base = [i for i in tower if on_table(scene.by_id(i))]
        stacked = [i for i in tower if any(i in resting_ids(scene, j) for j in tower if j != i)]
        if len(base) != 1 or len(stacked) != len(tower) - 1:
            problems.append(f"not one tower of {tower}: {len(base)} on the table, {len(stacked)} stacked")
    row = ep.notes.get("row")
    if row:
        ids, region = row
        ys = sorted(space.axis_value(scene.by_id(i), "left" if region in ("front", "back") else "front", scene.user)
                    for i in ids)
        across = [space.axis_value(scene.by_id(i), "front" if region in ("front", "back") else "left", scene.user)
                  for i in ids]
        if max(across) - min(across) > 0.03 or any(b - a < 0.04 for a, b in zip(ys, ys[1:])):
            problems.append(f"{ids} do not stand in a row")
        outside = [i for i in ids if not space.in_region(scene.by_id(i), region, scene.user)]
        if outside:
            problems.append(f"{outside} are not on the {region} of the table")
    return problems


def run(eps: list[Episode], progress: bool = True) -> dict[str, Any]:
    from chatbot.dialog import DialogManager
    from chatbot.dialog.events import Placed
    from chatbot.transcripts.replay import check_after
    from world.sim import Sim

    sim = None
    ok = steps_asked = steps_done = 0
    failed_partial = kept = 0
    per_step: list[float] = []
    by_kind: dict[str, list[int]] = {}
    try:
        for i, ep in enumerate(eps):
            sim = sim or Sim(ep.scene)
            dm = DialogManager(ep.scene, transcript=False)
            dm.attach_sim(sim)
            dm.load_models(warm=False)
            start = {o.id: o.position for o in dm.scene.objects}
            t0 = time.perf_counter()
            placed: list[Any] = []
            reply = None
            for text in ep.turns:
                reply = dm.handle(text)
                placed.extend(e for e in reply.events if isinstance(e, Placed))
            per_step.append((time.perf_counter() - t0) / max(ep.moves, 1))
            scene = dm.scene
            problems = check_after(ep.after, scene, reply.held if reply else None, start) + _extra_facts(ep, scene, start)
            done = min(len({(e.object, e.position) for e in placed}), ep.moves)
            if ep.kind == "put_back":
                done = min(len(placed), ep.moves)
            steps_asked += ep.moves
            steps_done += done if not problems else min(done, ep.moves - 1)
            ok += not problems
            by_kind.setdefault(ep.kind, [0, 0])
            by_kind[ep.kind][0] += 1
            by_kind[ep.kind][1] += not problems
            if problems and placed:
                failed_partial += 1
                last = {}
                for e in placed:
                    last[e.object] = e.position
                kept += all(pos is None or math.dist(scene.by_id(k).position, pos) < 0.02 for k, pos in last.items()
                            if k != (reply.held if reply else None))
            if progress:
                mark = "ok" if not problems else "FAIL " + "; ".join(problems)[:200]
                print(f"[{i + 1}/{len(eps)}] {ep.kind}: {' / '.join(ep.turns)!r}: {mark}", file=sys.stderr)
                if problems and reply is not None:
                    print(f"    robot: {reply.text[:300]!r}", file=sys.stderr)
            dm.detach_sim()
            dm.close()
    finally:
        if sim is not None:
            sim.close()
    n = len(eps)
    return {"episodes": n, "success": round(ok / n, 4) if n else None,
            "step_success": round(steps_done / steps_asked, 4) if steps_asked else None,
            "seconds_per_step": round(statistics.median(per_step), 4) if per_step else None,
            "partial_kept": round(kept / failed_partial, 4) if failed_partial else None,
            "failed_with_finished_steps": failed_partial,
            "by_kind": {k: {"episodes": v[0], "success": round(v[1] / v[0], 4)} for k, v in sorted(by_kind.items())}}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m chatbot.tasks", description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the result as one JSON line (the default too)")
    ap.add_argument("--episodes", type=int, default=210, help="how many episodes (default 210)")
    ap.add_argument("--quiet", action="store_true", help="no progress on stderr")
    args = ap.parse_args(argv)
    if args.episodes < 1:
        ap.error("--episodes must be at least 1")
    result = run(episodes(args.episodes), progress=not args.quiet)
    from world.provenance import git_commit

    result["git_commit"] = git_commit()
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
