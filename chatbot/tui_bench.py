"""`python -m chatbot.tui_bench --json`: seconds from launching the TUI to its first paint and to
its models being ready, median of 5 fresh processes (each a headless `App.run`, so import time
counts). Progress on stderr; the last stdout line is
`{"first_paint_s", "models_ready_s", "starts": 5, ...}`. Target: first paint <= 1.5 s.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CHILD_TIMEOUT_S = 300


def _child(transcript: str, grounder: str) -> int:
    """One headless start: print 'paint' and 'ready' (or 'failed') as they happen, then quit."""
    from chatbot.startup import StartConfig
    from chatbot.tui.app import RobochatApp

    def observe(event: str, seconds: float) -> None:
        print(f"{event} {seconds:.4f}", flush=True)
        if event in ("ready", "failed"):
            app.exit(0 if event == "ready" else 1)

    app = RobochatApp(StartConfig(grounder=grounder, transcript=transcript), observer=observe)
    app.run(headless=True, size=(120, 40))
    return app.return_code or 0


def _one_start(transcript: Path, grounder: str) -> dict[str, float]:
    """Launch a child and time (from just before the launch) when each of its events arrives."""
    started = time.perf_counter()
    cmd = [sys.executable, "-m", "chatbot.tui_bench", "--child", "--transcript", str(transcript),
           "--grounder", grounder]
    times: dict[str, float] = {}
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, env=os.environ.copy()) as child:
        assert child.stdout is not None
        for line in child.stdout:
            event, _, _inside = line.strip().partition(" ")
            times.setdefault(event, time.perf_counter() - started)
        child.wait(timeout=CHILD_TIMEOUT_S)
    if "failed" in times or "ready" not in times:
        raise SystemExit(f"tui_bench: a start did not get ready (events {times}); run robochat to see why")
    return times


def _commit() -> str:
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, timeout=5,
                             cwd=Path(__file__).resolve().parent)
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", action="store_true", help="print the result as one JSON line (always the last line)")
    parser.add_argument("--starts", type=int, default=5, help="fresh processes to time (default 5)")
    parser.add_argument("--grounder", default="auto", choices=("auto", "adcg", "neural"),
                        help="grounder setting of the timed app (default auto: both models load)")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--transcript", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        return _child(args.transcript, args.grounder)
    paints, readies = [], []
    with tempfile.TemporaryDirectory(prefix="tui_bench_") as tmp:
        for i in range(args.starts):
            times = _one_start(Path(tmp) / f"start{i}.yaml", args.grounder)
            paints.append(times["paint"])
            readies.append(times["ready"])
            print(f"tui_bench: start {i + 1}/{args.starts}: first paint {times['paint']:.3f} s, "
                  f"models ready {times['ready']:.3f} s", file=sys.stderr, flush=True)
    result = {"bench": "tui", "first_paint_s": round(statistics.median(paints), 3),
              "models_ready_s": round(statistics.median(readies), 3), "starts": args.starts,
              "grounder": args.grounder, "paint_all_s": [round(p, 3) for p in paints],
              "cpu": platform.processor() or platform.machine(), "commit": _commit()}
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
