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

TRANSCRIPTS = Path(__file__).resolve().parents[3] / "transcripts"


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
    rows = [[t.reply, json.dumps([e.to_dict() for e in t.events], sort_keys=True), t.digest] for t in result.turns]
    rows.append(["final", result.digest])
    return hashlib.sha256(json.dumps(rows).encode()).hexdigest()


def _first_difference(a, b) -> str:
    for ta, tb in zip(a.turns, b.turns):
        if (ta.reply, ta.digest, ta.events) != (tb.reply, tb.digest, tb.events):
            return f"turn {ta.index}: {ta.reply!r} / {ta.digest} vs {tb.reply!r} / {tb.digest}"
    return f"final digest {a.digest} vs {b.digest}"


def fingerprints_main(folder: Path = TRANSCRIPTS, names: list[str] | None = None) -> dict[str, str]:
    """Replay each transcript in `folder` (or only `names` there) once, on one shared sim: {name: fingerprint}."""
    from chatbot.transcripts.format import load_transcript
    from chatbot.transcripts.replay import replay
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


def _start_other_process(folder: Path, names: list[str], hash_seed: str = "12345") -> subprocess.Popen:
    """`python -m chatbot.stress.replays` on `names`, started now so that it reads the same files as this
    process does (others may be editing the tree) and runs alongside the replays here."""
    env = dict(os.environ, PYTHONHASHSEED=hash_seed, PYTHONWARNINGS="ignore")
    return subprocess.Popen([sys.executable, "-m", "chatbot.evaluation.stress.replays", str(folder), *names],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def _load(folder: Path, stats: ReplayStats) -> list:
    from chatbot.transcripts.format import TranscriptError, load_transcript

    loaded = []
    for path in sorted(folder.glob("*.yaml")):
        try:
            loaded.append(load_transcript(path))
        except TranscriptError as exc:
            stats.load_errors.append(str(exc))
    stats.transcripts = len(loaded)
    return loaded


def run_replays(n: int, folder: Path = TRANSCRIPTS, progress: Callable[[str], None] | None = None,
                other_process: bool = True) -> ReplayStats:
    """`n` replays, round-robin over the transcripts in `folder`, each compared with its first replay;
    and (`other_process`) one replay of each in another process, compared the same way."""
    say = progress or (lambda _m: None)
    stats = ReplayStats()
    loaded = _load(folder, stats)
    if not loaded or n <= 0:
        return stats
    names = [t.path.name for t in loaded[:n]]
    child = _start_other_process(folder, names) if other_process else None
    try:
        first = _rounds(n, loaded, stats, say)
    except BaseException:
        if child is not None:
            child.kill()
            child.communicate()
        raise
    if child is not None:
        _compare_other_process(stats, child, {name: first[k] for k, name in enumerate(names)}, say)
    return stats


def _rounds(n: int, loaded: list, stats: ReplayStats, say: Callable[[str], None]) -> dict[int, str]:
    """Replay round-robin; each transcript's first replay on a fresh sim, the rest on one shared sim."""
    from chatbot.transcripts.replay import replay
    from world.sim import Sim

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
            elif mark != first[k][0] and len(stats.differences) < 10:
                stats.differences.append(f"{transcript.path.name}: {_first_difference(first[k][1], result)}")
            stats.identical += mark == first[k][0]
            if (i + 1) % 20 == 0:
                say(f"replays: {i + 1}/{n}, {stats.identical} identical, {time.perf_counter() - start:.0f} s")
    finally:
        if shared is not None:
            shared.close()
    return {k: mark for k, (mark, _) in first.items()}


def _compare_other_process(stats: ReplayStats, child: subprocess.Popen, marks: dict[str, str],
                           say: Callable[[str], None]) -> None:
    say("replays: waiting for the pass in another process (another PYTHONHASHSEED)")
    try:
        out, err = child.communicate(timeout=900)
        if child.returncode != 0:
            raise RuntimeError(f"the replay process failed (exit {child.returncode}): {err[-500:]}")
        theirs = json.loads(out.strip().splitlines()[-1])
    except (RuntimeError, subprocess.TimeoutExpired, ValueError, IndexError) as exc:
        child.kill()
        child.communicate()
        stats.load_errors.append(f"another process: {exc}")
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
