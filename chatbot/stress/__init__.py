"""Reliability stress run (issue 7): fuzzed utterances, malformed files, repeated replays, a long talk.

    run_stress(...) -> dict     the summary `python -m chatbot.stress --json` prints

Parts (each its own module, each usable alone):
    utterances   seeded generator of hostile utterances
    fuzz         utterances through DialogManager.handle on several scenes: no escapes, sentences only
    bad_scenes, bad_transcripts, malformed
                 malformed scene JSON / transcript YAML through every loader: clear refusals only
    replays      the transcripts in transcripts/, replayed many times: byte-identical
    slash        typed lines with slash commands through Session.run, and the recording replayed
    memory       a 1,000-turn conversation: resident memory growth after warm-up
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

MEMORY_LIMIT_MB = 50.0


def run_stress(utterances: int = 10_000, auto: int | None = None, files: int = 500, n_subprocess: int = 4,
               replays: int = 108, turns: int = 1000, lines: int = 500, seed: int = 0,
               progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Run every part and return the summary (the issue's keys first, then extra counts and examples).

    Args:
        utterances: fuzzed utterances in all; `auto` of them (default 1%) go through grounder "auto".
        files: malformed files, half scenes and half transcripts; `n_subprocess` also run as processes.
        replays: transcript replays, round-robin over transcripts/.
        turns: length of the long conversation whose memory is measured.
        lines: typed lines (slash commands and words) through Session.run, recorded and replayed.
        seed: seed of the utterance and file generators.
        progress: called with a line of progress now and then.
    """
    from chatbot.stress.fuzz import AUTO_SCENES, FuzzResult, run_fuzz
    from chatbot.stress.malformed import run_malformed
    from chatbot.stress.memory import run_long_conversation
    from chatbot.stress.replays import run_replays
    from chatbot.stress.slash import run_slash

    say = progress or (lambda _m: None)
    clock = [time.perf_counter()]
    stages: dict[str, float] = {}

    def lap(name: str) -> None:
        now = time.perf_counter()
        stages[name] = round(now - clock[0], 1)
        clock[0] = now

    n_auto = max(0, min(utterances, utterances // 100 if auto is None else auto))
    fuzz = FuzzResult()
    if utterances - n_auto:
        fuzz.add(run_fuzz(utterances - n_auto, seed=seed, progress=say))
    if n_auto:
        fuzz.add(run_fuzz(n_auto, seed=seed + 1, scenes=AUTO_SCENES, grounder="auto", progress=say))
    say(f"fuzz done: {fuzz.utterances} utterances, {fuzz.crashes} crashes, {fuzz.not_sentences} not sentences")
    lap("fuzz")
    slash = run_slash(lines, seed=seed, progress=say) if lines else None
    lap("slash")
    bad = run_malformed(files, seed=seed, n_subprocess=n_subprocess, progress=say) if files else None
    say(f"malformed done: {bad.files if bad else 0} files, {bad.unclear_files if bad else 0} unclear")
    lap("malformed")
    rep = run_replays(replays, progress=say) if replays else None
    say(f"replays done: {rep.identical if rep else 0} of {rep.replays if rep else 0} identical")
    lap("replays")
    mem = run_long_conversation(turns, progress=say) if turns else None
    lap("conversation")
    summary: dict[str, Any] = {
        "utterances": fuzz.utterances, "crashes": fuzz.crashes + (slash.crashes if slash else 0),
        "malformed_files": bad.files if bad else 0, "unclear_errors": bad.unclear_files if bad else 0,
        "replays": rep.replays if rep else 0, "replays_identical": rep.identical if rep else 0,
        "memory_growth_mb": mem.growth_mb if mem else 0.0,
        "not_sentences": fuzz.not_sentences + (slash.not_sentences if slash else 0),
        "unclear_replies": fuzz.unclear_replies, "refusal_changed_state": fuzz.refusal_changed_state,
        "slash_lines": slash.lines if slash else 0, "slash_crashes": slash.crashes if slash else 0,
        "recorded_turns_replayed": slash.recording_turns if slash else 0,
        "recordings_replay": slash.recording_replays if slash else True,
        "reached_physics": fuzz.reached_physics, "malformed_checks": bad.checks if bad else 0,
        "replays_as_expected": rep.as_expected if rep else 0, "transcripts": rep.transcripts if rep else 0,
        "conversation_turns": mem.turns if mem else 0, "conversation_faults": mem.faults if mem else 0,
        "rss_mb": [round(mem.baseline_mb, 1), *mem.samples_mb] if mem else [],
        "stage_seconds": stages,
    }
    examples = {f"fuzz {k}": v for k, v in fuzz.examples.items()}
    if slash:
        examples.update({f"slash {k}": v for k, v in slash.examples.items()})
    if bad:
        examples.update({f"file {k}": v for k, v in bad.examples.items()})
    if rep and (rep.differences or rep.load_errors):
        examples["replay differences"] = rep.differences + rep.load_errors
    summary["ok"] = (summary["crashes"] == 0 and summary["not_sentences"] == 0 and fuzz.refusal_changed_state == 0
                     and fuzz.unclear_replies == 0
                     and summary["recordings_replay"]
                     and summary["unclear_errors"] == 0 and summary["replays_identical"] == summary["replays"]
                     and not (rep and rep.load_errors) and summary["memory_growth_mb"] <= MEMORY_LIMIT_MB
                     and summary["conversation_faults"] == 0)
    summary["examples"] = examples
    return summary


__all__ = ["run_stress", "MEMORY_LIMIT_MB"]
