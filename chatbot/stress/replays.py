"""Deterministic replays: the transcripts in `transcripts/`, replayed again and again, must come out
byte-identical every time: the same reply texts, the same events (what was grounded, asked, picked,
placed, with positions) and the same world digests after every turn and at the end.

The first replay of each transcript runs on a fresh simulator; the later ones share one simulator
that is reset between transcripts (as `robochat replay` does), so a reset that leaves anything
behind (a held constraint, a body, a cached belief) shows up as a difference.
"""

from __future__ import annotations

import hashlib
import json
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


def run_replays(n: int, folder: Path = TRANSCRIPTS, progress: Callable[[str], None] | None = None) -> ReplayStats:
    """`n` replays, round-robin over the transcripts in `folder`, each compared with its first replay."""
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
    return stats


__all__ = ["ReplayStats", "run_replays", "fingerprint", "TRANSCRIPTS"]
