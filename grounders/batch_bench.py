"""How many instructions a second `robochat ground --batch` grounds, models loaded once.

    python -m grounders.batch_bench --json [--grounder adcg] [--scenes 12] [--profile FILE]

Writes generated scenes (blocks, rows, columns, towers, groups, tabletop; 6-14 objects)
and a batch file of fixed instructions over them to a temporary folder, loads the
models, grounds a warm-up pass, then times (wall clock and this process's CPU time) the whole file through the same path as the
CLI (`Batch.run_file`: each scene loaded once, every line JSON-encoded). Progress goes
to stderr; the last line is `{"bench": "ground_batch", "instructions": n, "per_second": ...}`.
`--profile FILE` also writes the cProfile statistics of the timed pass, top 30 by
cumulative time.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import json
import pstats
import sys
import tempfile
import time
from pathlib import Path

from grounders.batch import Batch
from world.generate import generate
from world.provenance import cpu_name, git_commit

SCENES = (("row", 6), ("blocks", 10), ("tower", 8), ("column", 7), ("group", 9), ("mixed", 12),
          ("tabletop", 8), ("scatter", 10), ("mixed", 14), ("tabletop", 12))
TEXTS = (
    "pick up the red block", "the blue cube on the left", "pick up the middle block in the row",
    "take the second block from the right", "the top block of the tower", "point at the green one",
    "put the red block on the blue block", "pick up the two blocks on the left", "the block nearest to me",
    "give me the mug", "the yellow block behind the green block", "pick up the last block of the column",
    "move the small block next to the big one", "the leftmost block in the group", "the large blue block",
    "put it on the table on the right", "pick up the block between the red and the green blocks",
    "the third block from the front", "grab the cube at the back", "the biggest object",
)


def write_set(folder: Path, n_scenes: int) -> Path:
    """Scene files and a batch file over them in `folder`; returns the batch file's path."""
    lines = []
    for index in range(n_scenes):
        generator, n_objects = SCENES[index % len(SCENES)]
        scene = generate(generator, seed=index, n_objects=n_objects, user=("front", "left", "behind")[index % 3])
        (folder / f"scene{index}.json").write_text(scene.to_json(), encoding="utf-8")
        lines += [json.dumps({"id": f"{index}-{k}", "scene": f"scene{index}.json", "text": t})
                  for k, t in enumerate(TEXTS)]
    path = folder / "batch.jsonl"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def measure(path: Path, grounder: str, profile: str | None) -> dict:
    started = time.perf_counter()
    batch = Batch()
    batch.router(grounder).available()  # builds the models
    load_s = time.perf_counter() - started
    warm_scene = generate("mixed", seed=999, n_objects=10)  # warms the code paths, not the timed scene cache
    for text in TEXTS:
        batch.ground(text, warm_scene, grounder)
    profiler = cProfile.Profile() if profile else None
    start, cpu_start = time.perf_counter(), time.process_time()
    if profiler:
        profiler.enable()
    results = [json.dumps(r) for r in batch.run_file(path, grounder)]
    if profiler:
        profiler.disable()
    seconds, cpu_seconds = time.perf_counter() - start, time.process_time() - cpu_start
    if profiler:
        text = io.StringIO()
        pstats.Stats(profiler, stream=text).sort_stats("cumulative").print_stats(30)
        Path(profile).write_text(text.getvalue(), encoding="utf-8")
        print(f"profile written to {profile}", file=sys.stderr)
    errors = sum('"error"' in r for r in results)
    return {"bench": "ground_batch", "grounder": grounder, "instructions": len(results),
            "per_second": round(len(results) / seconds, 1), "seconds": round(seconds, 3),
            # this process's CPU time: the rate on an idle core, whatever else shares the machine
            "per_cpu_second": round(len(results) / max(cpu_seconds, 1e-9), 1),
            "load_seconds": round(load_s, 3), "errors": errors, "scenes": len(set(json.loads(r)["id"].split("-")[0]
                                                                                for r in results)),
            "cpu": cpu_name(), "commit": git_commit()}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Instructions a second through `robochat ground --batch`.")
    ap.add_argument("--grounder", choices=("auto", "adcg", "neural"), default="adcg", help="mode to time (default adcg)")
    ap.add_argument("--scenes", type=int, default=12, help=f"generated scenes, {len(TEXTS)} instructions each (default 12)")
    ap.add_argument("--profile", metavar="FILE", help="write cProfile statistics of the timed pass here")
    ap.add_argument("--json", action="store_true", help="print only the JSON line on stdout")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        path = write_set(Path(tmp), args.scenes)
        print(f"grounding {args.scenes * len(TEXTS)} instructions over {args.scenes} scenes with {args.grounder}",
              file=sys.stderr)
        result = measure(path, args.grounder, args.profile)
    if not args.json:
        print(f"{result['per_second']} instructions/s ({result['instructions']} in {result['seconds']} s; "
              f"models loaded in {result['load_seconds']} s)", file=sys.stderr)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
