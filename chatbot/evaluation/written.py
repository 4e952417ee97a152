"""`python -m chatbot.evaluation.written --json`: the people-written dialogs replayed as transcripts.

Replays every transcript in tests/data/people/dialogs/compound/ (compound and quantified
instructions) and tests/data/people/dialogs/clarify/ (clarification dialogs) and counts,
per folder, the files whose every turn held and the turns whose every expectation held
(`after:` facts included). The last line of stdout is one JSON object:

    {"compound": {"files", "files_green", "turns", "turns_green"}, "clarify": {...}}

Progress and each failing turn go to stderr (`--failures` for every failing turn's reply).
These files were written by people-like writers; nothing here reads their answers into the
dialog, it only measures.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

FOLDERS = ("compound", "clarify")
ROOT = Path(__file__).resolve().parents[2] / "tests" / "data" / "people" / "dialogs"


def measure(folder: Path, sim=None, verbose: bool = False) -> dict[str, int]:
    """Replay every *.yaml in `folder`; the counts of files and turns, all and green."""
    from chatbot.transcripts.format import TranscriptError, load_transcript
    from chatbot.transcripts.replay import replay

    files = sorted(folder.glob("*.yaml"))
    out = {"files": len(files), "files_green": 0, "turns": 0, "turns_green": 0}
    for i, path in enumerate(files):
        try:
            transcript = load_transcript(path)
        except TranscriptError as exc:
            print(f"  unreadable: {exc}", file=sys.stderr)
            continue
        result = replay(transcript, sim=sim)
        green = sum(not t.problems for t in result.turns)
        out["turns"] += len(transcript.turns)
        out["turns_green"] += green
        out["files_green"] += result.ok
        print(f"[{folder.name} {i + 1}/{len(files)}] {path.name}: {green}/{len(result.turns)} turns", file=sys.stderr)
        if verbose:
            for t in result.turns:
                if t.problems:
                    print(f"    turn {t.index} {t.user!r}\n      got: {t.reply!r}", file=sys.stderr)
                    for p in t.problems:
                        print(f"      {p}", file=sys.stderr)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m chatbot.evaluation.written", description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the result as one JSON line (the default too)")
    ap.add_argument("--failures", action="store_true", help="every failing turn's reply and problems on stderr")
    ap.add_argument("--root", type=Path, default=ROOT, help="the folder holding compound/ and clarify/")
    args = ap.parse_args(argv)
    from world.sim import Sim

    started = time.perf_counter()
    sim = None
    result: dict[str, dict[str, int]] = {}
    try:
        for name in FOLDERS:
            folder = args.root / name
            if sim is None:
                first = next(iter(sorted(folder.glob("*.yaml"))), None)
                if first is not None:
                    from chatbot.transcripts.format import load_transcript

                    sim = Sim(load_transcript(first).scene)
            result[name] = measure(folder, sim, args.failures)
    finally:
        if sim is not None:
            sim.close()
    print(f"{time.perf_counter() - started:.0f} s", file=sys.stderr)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
