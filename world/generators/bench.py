"""Generator benchmark: how fast scenes are built and how many objects the gripper could take.

    python -m world.generators.bench --json [--seeds N]

For every generator, user position and size (8, 16 and the most it makes: 20 household
objects, 40 blocks), N seeds each. Progress goes to stderr; one JSON line to stdout: median
and worst milliseconds per scene at each size, and the share of objects free on top that
have no clear grasp (world/grasp.py's planner) at each size.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from world.generate import GENERATORS, generate
from world.generators.pickable import blocked, covered
from world.scene import USER_POSITIONS

SIZES = {"8": lambda name: 8, "16": lambda name: 16, "max": lambda name: 20 if name == "tabletop" else 40}


def run(seeds: int) -> dict:
    times: dict[str, list[float]] = {size: [] for size in SIZES}
    free = dict.fromkeys(SIZES, 0)
    boxed = dict.fromkeys(SIZES, 0)
    scenes = 0
    for name in GENERATORS:
        for size, count in SIZES.items():
            for user in USER_POSITIONS:
                for seed in range(seeds):
                    start = time.perf_counter()
                    scene = generate(name, seed=seed, n_objects=count(name), user=user)
                    times[size].append(time.perf_counter() - start)
                    free[size] += sum(not covered(o, scene.objects) for o in scene.objects)
                    boxed[size] += len(blocked(scene.objects))
                    scenes += 1
        print(f"{name}: {scenes} scenes so far", file=sys.stderr)
    out: dict = {"bench": "generate", "scenes": scenes, "seeds": seeds}
    for size in SIZES:
        out[f"median_ms_{size}"] = round(1000 * statistics.median(times[size]), 1)
        out[f"max_ms_{size}"] = round(1000 * max(times[size]), 1)
        out[f"boxed_in_share_{size}"] = round(boxed[size] / max(free[size], 1), 4)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m world.generators.bench", description=__doc__.split("\n")[0])
    parser.add_argument("--json", action="store_true", help="print the result as one JSON line (the default too)")
    parser.add_argument("--seeds", type=int, default=3, help="seeds per generator, user and size (default 3)")
    args = parser.parse_args(argv)
    print(json.dumps(run(max(1, args.seeds))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
