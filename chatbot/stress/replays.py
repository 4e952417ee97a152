"""Deterministic replays: the transcripts in `transcripts/`, replayed again and again, must come out
byte-identical every time: the same reply texts, the same events (what was grounded, asked, picked,
placed, with positions) and the same world digests after every turn and at the end.

The first replay of each transcript runs on a fresh simulator; the later ones share one simulator
that is reset between transcripts (as `robochat replay` does), so a reset that leaves anything
behind (a held constraint, a body, a cached belief) shows up as a difference. One more pass runs
in a separate process with another PYTHONHASHSEED (`python -m chatbot.stress.replays`), so that
an order taken from a set or a dict of strings, or any other per-process state, shows up too.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

TRANSCRIPTS = Path(__file__).resolve().parents[2] / "transcripts"


@dataclass
class ReplayStats:
    """Counts from the replays; `differences` names the transcripts that changed between runs."""

    replays: int = 0
    identical: int = 0
    as_expected: int = 0
    transcripts: int = 0
    load_errors: list[str] = field(default_factory=list)
    differences: list[str] = field(default_factory=list)


def fingerprint(result) -> str:
    """sha256 over every turn's reply, events and digest, and the final digest: equal means byte-identical."""
    rows = [[t.reply, json.dumps(list(t.events), sort_keys=True, default=repr), t.digest] for t in result.turns]
    rows.append(["final", result.digest])
    return hashlib.sha256(json.dumps(rows).encode()).hexdigest()


def _first_difference(a, b) -> str:
    for ta, tb in zip(a.turns, b.turns):
        if (ta.reply, ta.digest, ta.events) != (tb.reply, tb.digest, tb.events):
            return f"turn {ta.index}: {ta.reply!r} / {ta.digest} vs {tb.reply!r} / {tb.digest}"
    return f"final digest {a.digest} vs {b.digest}"


def fingerprints_main(folder: Path = TRANSCRIPTS, names: list[str] | None = None) -> dict[str, str]:
    """Replay each transcript in `folder` (or only `names` there) once, on one shared sim: {name: fingerprint}."""
    from chatbot.replay import replay
    from chatbot.transcript import load_transcript
    from world.sim import Sim

    out, sim = {}, None
    try:
        for path in sorted(folder.glob("*.yaml")):
            if names and path.name not in names:
                continue
            transcript = load_transcript(path)
            sim = sim or Sim(transcript.scene)
            out[path.name] = fingerprint(replay(transcript, sim=sim))
    finally:
        if sim is not None:
            sim.close()
    return out


def _other_process(folder: Path, names: list[str], hash_seed: str) -> dict[str, str]:
    env = dict(os.environ, PYTHONHASHSEED=hash_seed, PYTHONWARNINGS="ignore")
    proc = subprocess.run([sys.executable, "-m", "chatbot.stress.replays", str(folder), *names], capture_output=True,
                          text=True, timeout=900, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"the replay process failed (exit {proc.returncode}): {proc.stderr[-500:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def run_replays(n: int, folder: Path = TRANSCRIPTS, progress: Callable[[str], None] | None = None,
                other_process: bool = True) -> ReplayStats:
    """`n` replays, round-robin over the transcripts in `folder`, each compared with its first replay;
    then (`other_process`) one replay of each in another process, compared the same way."""
    from chatbot.replay import replay
    from chatbot.transcript import TranscriptError, load_transcript
    from world.sim import Sim

    say = progress or (lambda _m: None)
    stats = ReplayStats()
    loaded = []
    for path in sorted(folder.glob("*.yaml")):
        try:
            loaded.append(load_transcript(path))
        except TranscriptError as exc:
            stats.load_errors.append(str(exc))
    stats.transcripts = len(loaded)
    if not loaded:
        return stats
    first: dict[int, tuple[str, object]] = {}
    shared = None
    start = time.perf_counter()
    try:
        for i in range(n):
            k = i % len(loaded)
            transcript = loaded[k]
            if k in first:
                shared = shared or Sim(transcript.scene)
            result = replay(transcript, sim=shared if k in first else None)
            mark = fingerprint(result)
            stats.replays += 1
            stats.as_expected += result.ok
            if k not in first:
                first[k] = (mark, result)
                stats.identical += 1
            elif mark == first[k][0]:
                stats.identical += 1
            elif len(stats.differences) < 10:
                stats.differences.append(f"{transcript.path.name}: {_first_difference(first[k][1], result)}")
            if (i + 1) % 20 == 0:
                say(f"replays: {i + 1}/{n}, {stats.identical} identical, {time.perf_counter() - start:.0f} s")
    finally:
        if shared is not None:
            shared.close()
    if other_process:
        _compare_other_process(stats, folder, {loaded[k].path.name: mark for k, (mark, _) in first.items()}, say)
    return stats


def _compare_other_process(stats: ReplayStats, folder: Path, marks: dict[str, str], say: Callable[[str], None]) -> None:
    say("replays: one more pass in another process (another PYTHONHASHSEED)")
    try:
        theirs = _other_process(folder, sorted(marks), hash_seed="12345")
    except (RuntimeError, subprocess.TimeoutExpired, ValueError) as exc:
        stats.load_errors.append(str(exc))
        return
    for name, mark in marks.items():
        stats.replays += 1
        if theirs.get(name) == mark:
            stats.identical += 1
        else:
            stats.differences.append(f"{name}: differs in another process (PYTHONHASHSEED=12345)")


__all__ = ["ReplayStats", "run_replays", "fingerprint", "fingerprints_main", "TRANSCRIPTS"]


if __name__ == "__main__":
    import logging

    logging.basicConfig(level=logging.CRITICAL)
    print(json.dumps(fingerprints_main(Path(sys.argv[1]) if len(sys.argv) > 1 else TRANSCRIPTS, sys.argv[2:])))
