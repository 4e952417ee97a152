"""World benchmark: real picks and places on generated scenes of every kind.

    python -m world.bench --json [--episodes N] [--grasp friction|constraint] [--crowded]

Episode i uses generator GENERATORS[i % 7] with seed i. Each episode picks several objects
and sets each down at a random free spot on the table or onto another object (place_on).
A pick whose object finds no spot is undone. A request the sim refuses before moving (out of reach, too wide, something on top, no room)
is counted under `refused` by reason and not as an attempt; every attempt that ran physics
counts, success or failure. `refusals_removed` counts the picks that ran where the hand model
before the turning hand (`world.grasp.DISC_HAND`) would have refused for want of room;
`refusals_removed_measured` those where the turning hand before the arm was measured
(`world.grasp.PREVIOUS_HAND`: wrist disc, flat forearm box, footprint circles) would have.
`--crowded` sets crowded household tables (tabletop, 14..20 objects) instead of the mix.
Progress goes to stderr; one JSON line to stdout.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import statistics
import sys
import time
from collections import Counter, defaultdict

from world.checks import resting_on
from world.generate import generate
from world.grasp import DISC_HAND, PREVIOUS_HAND, HandModel, NoGrasp, plan_grasp
from world.placing import STACK_ONTO
from world.scene import REACH_RADIUS, REACH_X, REACH_Y, Scene
from world.sim import Sim, SimConfig

GENERATORS = ("tabletop", "row", "column", "tower", "group", "scatter", "mixed")
N_OBJECTS = {"tabletop": (6, 12), "row": (5, 10), "column": (4, 8), "tower": (4, 10), "group": (5, 12),
             "scatter": (5, 14), "mixed": (8, 16)}
CROWDED_OBJECTS = (14, 20)
OPS_PER_EPISODE = {"tabletop": 8}  # household scenes try more objects, so that every kind gets picked
DEFAULT_OPS = 4
STACK_SHARE = 0.35  # this share of the places go onto another object


class Tally:
    """Counts attempts and outcomes per kind and per generator."""

    def __init__(self):
        self.picks = self.picked = self.places = self.placed = 0
        self.errors: list[float] = []
        self.pick_seconds = 0.0
        self.pick_cpu_seconds = 0.0  # process CPU time: what a pick costs when other work shares the cores
        self.refused: Counter = Counter()
        self.refusals_removed = 0
        self.refusals_removed_measured = 0
        self.failures: Counter = Counter()
        self.by_kind = defaultdict(lambda: [0, 0, 0, 0])  # picks, picked, places, placed
        self.by_generator = defaultdict(lambda: [0, 0, 0, 0])

    def add(self, keys, col: int, ok: bool) -> None:
        """Count one attempt (col 0: pick, 2: place) and whether it worked, under (kind, generator)."""
        for table, key in zip((self.by_kind, self.by_generator), keys):
            table[key][col] += 1
            table[key][col + 1] += int(ok)


def _free_spot(sim: Sim, oid: int, rng: random.Random) -> tuple[float, float] | None:
    """A random reachable table spot with 2 cm of air around the object."""
    scene = sim.scene()
    obj = scene.by_id(oid)
    for _ in range(60):
        x, y = rng.uniform(REACH_X[0] + 0.03, REACH_X[1] - 0.03), rng.uniform(REACH_Y[0] + 0.03, REACH_Y[1] - 0.03)
        if math.hypot(x, y) < REACH_RADIUS - 0.03 and all(math.dist((x, y), o.position[:2]) >= obj.radius * 1.42 + o.radius * 1.42 + 0.02
               for o in scene.objects if o.id != oid):
            return x, y
    return None


def _support(sim: Sim, oid: int, rng: random.Random) -> int | None:
    """A random object with a free flat top that `oid` could stand on (None if there is none)."""
    scene = sim.scene()
    obj = scene.by_id(oid)
    poses = [(o, o.position) for o in scene.objects]
    options = [o.id for o in scene.objects if o.id != oid and o.kind in STACK_ONTO and o.radius * 1.6 >= obj.radius
               and not [i for i in resting_on(poses, o.id) if i != oid] and o.position[2] + o.height < 0.3]
    return rng.choice(options) if options else None


def _choose(sim: Sim, rng: random.Random) -> list[int]:
    """Candidate ids to pick in a random order (seeded by the episode, so an episode reruns alone)."""
    ids = sim.scene().ids
    rng.shuffle(ids)
    return ids


def _disc_hand_refuses(sim: Sim, oid: int, hand: HandModel = DISC_HAND) -> bool:
    """Whether an older hand model (the fixed disc by default) would have found no room to pick
    `oid` as it stands now."""
    scene = sim.scene()
    obj = scene.by_id(oid)
    others = [(o, o.position) for o in scene.objects if o.id != oid]
    plan = plan_grasp(obj, obj.position, obj.yaw, others, hand)
    return isinstance(plan, NoGrasp) and plan.why == "blocked"


def episode(index: int, tally: Tally, config: SimConfig, crowded: bool = False) -> None:
    """One scene, OPS_PER_EPISODE pick-and-place attempts."""
    gen = "tabletop" if crowded else GENERATORS[index % len(GENERATORS)]
    rng = random.Random(index)
    scene: Scene = generate(gen, seed=index, n_objects=rng.randint(*(CROWDED_OBJECTS if crowded else N_OBJECTS[gen])))
    with Sim(scene, config) as sim:
        done = 0
        for oid in _choose(sim, rng):
            if done >= OPS_PER_EPISODE.get(gen, DEFAULT_OPS):
                break
            kind = sim.scene().by_id(oid).kind
            disc_refuses = _disc_hand_refuses(sim, oid)
            previous_refuses = _disc_hand_refuses(sim, oid, PREVIOUS_HAND)
            steps, start, cpu = sim.n_steps, time.perf_counter(), time.process_time()
            r = sim.pick(oid)
            if sim.n_steps == steps:  # refused before moving
                tally.refused[r.reason] += 1
                print(f"  episode {index} ({gen}) pick {oid} refused: {r.message}", file=sys.stderr)
                continue
            done += 1
            tally.refusals_removed += int(disc_refuses)
            tally.refusals_removed_measured += int(previous_refuses)
            tally.picks += 1
            tally.pick_seconds += time.perf_counter() - start
            tally.pick_cpu_seconds += time.process_time() - cpu
            tally.picked += int(r.ok)
            tally.add((kind, gen), 0, r.ok)
            if not r.ok:
                tally.failures[f"pick: {r.reason}"] += 1
                print(f"  episode {index} ({gen}) pick {oid} failed: {r.message}", file=sys.stderr)
                continue
            if not _place(sim, oid, (kind, gen, f"episode {index} ({gen})"), rng, tally) or sim.held == oid:
                sim.undo()  # not set down (no spot, or a failed place kept it in hand): put it back


def _place(sim: Sim, oid: int, keys, rng: random.Random, tally: Tally) -> bool:
    """Set the held `oid` down somewhere; False when every spot tried was refused before moving.

    `keys` is (kind, generator, tag for messages).
    """
    kind, gen, tag = keys
    support = _support(sim, oid, rng) if rng.random() < STACK_SHARE else None
    for attempt in range(3):
        steps = sim.n_steps
        if support is not None and attempt == 0:
            r, what = sim.place_on(oid, support), f"place {oid} on {support}"
        else:
            spot = _free_spot(sim, oid, rng)
            if spot is None:
                return False
            r, what = sim.place(oid, spot), f"place {oid} at {spot[0]:.2f}, {spot[1]:.2f}"
        if sim.n_steps == steps:  # refused before moving: try another spot
            tally.refused[r.reason] += 1
            print(f"  {tag}: {what} refused: {r.message}", file=sys.stderr)
            continue
        tally.places += 1
        tally.placed += int(r.ok)
        if r.error_m is not None:
            tally.errors.append(r.error_m)
        tally.add((kind, gen), 2, r.ok)
        if not r.ok:
            tally.failures[f"place: {r.reason}"] += 1
            print(f"  {tag}: {what} failed: {r.message}", file=sys.stderr)
        return True
    return False


def _rates(table) -> dict:
    return {k: {"picks": v[0], "pick_success": round(v[1] / v[0], 3) if v[0] else None,
                "places": v[2], "place_success": round(v[3] / v[2], 3) if v[2] else None}
            for k, v in sorted(table.items())}


def run_bench(episodes: int = 40, grasp: str = "friction", crowded: bool = False) -> dict:
    """Run the benchmark; returns the result dict that --json prints."""
    tally, config = Tally(), SimConfig(grasp=grasp)
    start = time.perf_counter()
    for i in range(episodes):
        episode(i, tally, config, crowded)
        print(f"episode {i + 1}/{episodes}: {tally.picked}/{tally.picks} picks, {tally.placed}/{tally.places} "
              f"places ok", file=sys.stderr)
    return {
        "episodes": episodes,
        "picks": tally.picks,
        "pick_success": round(tally.picked / tally.picks, 4) if tally.picks else None,
        "place_success": round(tally.placed / tally.places, 4) if tally.places else None,
        "median_place_error_m": round(statistics.median(tally.errors), 4) if tally.errors else None,
        "seconds_per_pick": round(tally.pick_seconds / tally.picks, 4) if tally.picks else None,
        "cpu_seconds_per_pick": round(tally.pick_cpu_seconds / tally.picks, 4) if tally.picks else None,
        "places": tally.places,
        "grasp": grasp,
        "refused": dict(sorted(tally.refused.items())),
        "refusals_removed": tally.refusals_removed,
        "refusals_removed_measured": tally.refusals_removed_measured,
        "crowded": crowded,
        "failures": dict(sorted(tally.failures.items())),
        "per_kind": _rates(tally.by_kind),
        "per_generator": _rates(tally.by_generator),
        "seconds": round(time.perf_counter() - start, 1),
    }


def main(argv: list[str] | None = None) -> int:
    """Command line: parse flags, run, print one JSON line; returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m world.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=40, help="scenes to run (default 40, 4 picks each)")
    parser.add_argument("--grasp", choices=("friction", "constraint"), default="friction",
                        help="how the gripper holds objects (default friction)")
    parser.add_argument("--crowded", action="store_true",
                        help=f"crowded household tables ({CROWDED_OBJECTS[0]}..{CROWDED_OBJECTS[1]} objects) only")
    parser.add_argument("--json", action="store_true", help="print the result as one JSON line (the default)")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error(f"--episodes must be at least 1, got {args.episodes}")
    print(json.dumps(run_bench(args.episodes, args.grasp, args.crowded)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
