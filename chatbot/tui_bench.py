"""`python -m chatbot.tui_bench --json`: seconds from launching the TUI to its first paint and to
its models being ready, median of 5 fresh processes (each a headless `App.run`, so import time
counts). Progress on stderr; the last stdout line is
`{"first_paint_s", "models_ready_s", "starts": 5, ...}` for the app as shipped (the dialog in
its own process), with the same numbers for the dialog in a UI-process thread under "thread".
Target: first paint <= 1.5 s.
`ui_stall_ms` is the median over starts of the longest gap between 20 ms UI ticks while one
instruction ran in its worker (grounding and a real pick): how long the screen froze.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from grounders.router import DEFAULT_MODE, MODES
from world.provenance import cpu_name, git_commit

CHILD_TIMEOUT_S = 300
TICK_S = 0.02  # the UI ticker while a turn runs: a gap much longer than this is a frozen screen
DEFAULT_TURN = "pick up the pink bowl"  # the default scene's one bowl: the neural grounder renders its view


def _child(transcript: str, grounder: str, turn: str, dialog: str) -> int:
    """One headless start: print 'paint' and 'ready' (or 'failed') as they happen; then type
    `turn` and print the longest gap between 20 ms UI ticks while it ran ('stall'), and quit."""
    from chatbot.app.startup import StartConfig
    from chatbot.tui.app import RobochatApp

    ticks = {"last": 0.0, "max": 0.0}

    def tick() -> None:
        now = time.perf_counter()
        ticks["max"] = max(ticks["max"], now - ticks["last"])
        ticks["last"] = now

    def observe(event: str, seconds: float) -> None:
        print(f"{event} {seconds:.4f}", flush=True)
        if event == "failed" or (event == "ready" and not turn):
            app.exit(0 if event == "ready" else 1)
        elif event == "ready":
            ticks["last"] = time.perf_counter()
            app.set_interval(TICK_S, tick)
            app.chat.submit(turn)
        elif event == "turn":
            print(f"stall {ticks['max'] * 1000:.1f}", flush=True)
            app.exit(0)

    factory = None  # the app's default: the dialog in a child process
    if dialog == "thread":
        from chatbot.dialog import DialogManager as factory
    app = RobochatApp(StartConfig(grounder=grounder, transcript=transcript), observer=observe, factory=factory)
    app.run(headless=True, size=(120, 40))
    return app.return_code or 0


def _one_start(transcript: Path, grounder: str, turn: str, dialog: str) -> dict[str, float]:
    """Launch a child and time (from just before the launch) when each of its events arrives;
    'stall' is the child's own measure (seconds)."""
    started = time.perf_counter()
    cmd = [sys.executable, "-m", "chatbot.tui_bench", "--child", "--transcript", str(transcript),
           "--grounder", grounder, "--turn", turn, "--dialog", dialog]
    times: dict[str, float] = {}
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, env=os.environ.copy()) as child:
        assert child.stdout is not None
        for line in child.stdout:
            event, _, value = line.strip().partition(" ")
            if event == "stall":
                times["stall"] = float(value) / 1000
            else:
                times.setdefault(event, time.perf_counter() - started)
        child.wait(timeout=CHILD_TIMEOUT_S)
    if "failed" in times or "ready" not in times:
        raise SystemExit(f"tui_bench: a start did not get ready (events {times}); run robochat to see why")
    return times



def _variant(dialog: str, args: argparse.Namespace, tmp: Path) -> dict[str, object]:
    """Median first paint, models ready and UI stall over `args.starts` fresh starts."""
    paints, readies, stalls = [], [], []
    for i in range(args.starts):
        times = _one_start(tmp / f"{dialog}{i}.yaml", args.grounder, args.turn, dialog)
        paints.append(times["paint"])
        readies.append(times["ready"])
        stalls.extend([times["stall"]] if "stall" in times else [])
        print(f"tui_bench: {dialog} start {i + 1}/{args.starts}: first paint {times['paint']:.3f} s, "
              f"models ready {times['ready']:.3f} s, longest UI stall during {args.turn!r} "
              f"{times.get('stall', float('nan')) * 1000:.0f} ms", file=sys.stderr, flush=True)
    return {"first_paint_s": round(statistics.median(paints), 3), "models_ready_s": round(statistics.median(readies), 3),
            "ui_stall_ms": round(statistics.median(stalls) * 1000, 1) if stalls else None,
            "paint_all_s": [round(p, 3) for p in paints]}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", action="store_true", help="print the result as one JSON line (always the last line)")
    parser.add_argument("--starts", type=int, default=5, help="fresh processes to time per variant (default 5)")
    parser.add_argument("--grounder", default=DEFAULT_MODE, choices=MODES,
                        help="grounder setting of the timed app (default auto: both models load)")
    parser.add_argument("--turn", default=DEFAULT_TURN,
                        help=f"instruction typed once ready, to time UI stalls ('' for none; default {DEFAULT_TURN!r})")
    parser.add_argument("--dialog", default="both", choices=("process", "thread", "both"),
                        help="where the dialog runs: its own process (the app's default), a thread of the UI "
                             "process, or both, compared (default both)")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--transcript", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        return _child(args.transcript, args.grounder, args.turn, args.dialog)
    with tempfile.TemporaryDirectory(prefix="tui_bench_") as tmp:
        variants = {d: _variant(d, args, Path(tmp)) for d in (("process", "thread") if args.dialog == "both"
                                                               else (args.dialog,))}
    main_variant = "process" if "process" in variants else args.dialog
    result: dict[str, object] = {"bench": "tui", **variants[main_variant], "starts": args.starts,
                                 "dialog": main_variant, "grounder": args.grounder, "turn": args.turn}
    if len(variants) == 2:
        result["thread"] = variants["thread"]
        stall, thread_stall = variants["process"]["ui_stall_ms"], variants["thread"]["ui_stall_ms"]
        if stall and thread_stall:
            result["stall_ratio_thread_vs_process"] = round(thread_stall / stall, 1)
    result.update({"cpu": cpu_name(), "commit": git_commit() or "unknown"})
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
