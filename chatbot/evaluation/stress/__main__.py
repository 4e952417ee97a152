"""`python -m chatbot.stress --json`: the reliability run (issue 7) in one command.

Progress goes to stderr; the last line on stdout is one JSON object:
{"utterances", "crashes", "malformed_files", "unclear_errors", "replays", "replays_identical",
 "memory_growth_mb", "autosaves", "autosaves_replayed", "escape_leaks", "hangs", "peak_rss_mb",
 "disk_full_turns_lost", ...} with a few extra counts (not_sentences, refusal_changed_state, slash_lines,
 recordings_replay, conversation_turns, rss_mb, seconds, ...) and, under "examples", what went wrong
 when something did.
The exit status is 0 when every promise held, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time

from chatbot.evaluation.stress import run_stress


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m chatbot.stress", description=__doc__.splitlines()[0])
    p.add_argument("--utterances", type=int, default=10_000, help="fuzzed utterances (default 10000)")
    p.add_argument("--auto", type=int, default=None,
                   help="of those, how many go through grounder 'auto' (the router and the neural grounder; "
                        "default 1%%: its questions are slow)")
    p.add_argument("--files", type=int, default=500, help="malformed scene and transcript files (default 500)")
    p.add_argument("--subprocess", type=int, default=4, help="of those, how many also run as a real process (default 4)")
    p.add_argument("--replays", type=int, default=108, help="transcript replays in this process (default 108: 6 of each of 18); one more of each runs in another process")
    p.add_argument("--no-other-process", action="store_true",
                   help="skip the replay pass in another process (the fast test tier does)")
    p.add_argument("--turns", type=int, default=1000, help="turns of the long conversation (default 1000)")
    p.add_argument("--lines", type=int, default=500,
                   help="typed lines with slash commands through the screens' Session, recorded and replayed (default 500)")
    p.add_argument("--hostile", type=int, default=1,
                   help="rounds of hostile robochat --no-tui sessions (escapes, FIFOs, alias bombs, a 50 MB line, "
                        "many decimals, a file-size limit), each autosave replayed (default 1; 0 skips them)")
    p.add_argument("--seed", type=int, default=0, help="seed of the generators (default 0)")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON line (always the last line)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.CRITICAL)  # the dialog logs every swallowed fault; we count them instead
    start = time.perf_counter()

    def say(message: str) -> None:
        print(f"stress: {message}", file=sys.stderr, flush=True)

    summary = run_stress(utterances=args.utterances, auto=args.auto, files=args.files, n_subprocess=args.subprocess,
                         replays=args.replays, other_process=not args.no_other_process, turns=args.turns, lines=args.lines, seed=args.seed, hostile=args.hostile, progress=say)
    summary["seconds"] = round(time.perf_counter() - start, 1)
    if not args.json:
        for key, value in summary.items():
            if key != "examples":
                print(f"{key:>24}: {value}")
    print(json.dumps(summary, ensure_ascii=True))
    return 0 if summary["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
