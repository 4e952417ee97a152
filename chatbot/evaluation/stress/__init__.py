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
    hostile      real `robochat --no-tui` sessions as a hostile user: escapes, FIFOs, alias bombs,
                 a 50 MB line, many decimals, a file-size limit; every autosave replayed
"""

from __future__ import annotations

import hashlib
import resource
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

MEMORY_LIMIT_MB = 50.0
PEAK_RSS_LIMIT_MB = 1000.0  # issue 17: a 50 MB line reached 985 MB
ROOT = Path(__file__).resolve().parents[3]


def tree_state(root: Path = ROOT) -> str:
    """A hash of the name, size and time of every source, transcript and weights file: when it differs
    between the start and the end of a run, someone edited the tree meanwhile, and a replay
    difference may be theirs rather than nondeterminism (the report says so)."""
    rows = []
    for top in ("chatbot", "grounders", "world", "transcripts"):
        for path in sorted((root / top).rglob("*")):
            if path.is_file() and path.suffix in (".py", ".yaml", ".json", ".pt", ".pcfg"):
                st = path.stat()
                rows.append(f"{path.relative_to(root)} {st.st_size} {st.st_mtime_ns}")
    return hashlib.sha256("\n".join(rows).encode()).hexdigest()


def run_stress(utterances: int = 10_000, auto: int | None = None, files: int = 500, n_subprocess: int = 4,
               replays: int = 108, other_process: bool = True, turns: int = 1000, lines: int = 500, seed: int = 0,
               hostile: int = 1, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Run every part and return the summary (the issue's keys first, then extra counts and examples).

    Args:
        utterances: fuzzed utterances in all; `auto` of them (default 1%) go through grounder "auto".
        files: malformed files, half scenes and half transcripts; `n_subprocess` also run as processes.
        replays: transcript replays, round-robin over transcripts/; `other_process` adds one pass of
            each in another process.
        turns: length of the long conversation whose memory is measured.
        lines: typed lines (slash commands and words) through Session.run, recorded and replayed.
        seed: seed of the utterance and file generators.
        hostile: rounds of hostile `robochat --no-tui` sessions (escapes, FIFOs, alias bombs, a 50 MB
            line, many decimals, a file-size limit), their autosaves replayed afterwards.
        progress: called with a line of progress now and then.
    """
    from chatbot.evaluation.stress.fuzz import AUTO_SCENES, FuzzResult, run_fuzz
    from chatbot.evaluation.stress.hostile import HostileResult, run_hostile
    from chatbot.evaluation.stress.malformed import MalformedResult, run_malformed
    from chatbot.evaluation.stress.memory import MemoryResult, run_long_conversation
    from chatbot.evaluation.stress.replays import ReplayStats, run_replays
    from chatbot.evaluation.stress.slash import SlashResult, run_slash
    from grounders.router import AUTO

    say = progress or (lambda _m: None)
    tree_before = tree_state()
    stages: dict[str, float] = {}
    start = time.perf_counter()

    def lap(name: str) -> None:
        stages[name] = round(time.perf_counter() - start - sum(stages.values()), 1)

    n_auto = max(0, min(utterances, utterances // 100 if auto is None else auto))
    fuzz = FuzzResult()
    if utterances - n_auto:
        fuzz.add(run_fuzz(utterances - n_auto, seed=seed, progress=say))
    if n_auto:
        fuzz.add(run_fuzz(n_auto, seed=seed + 1, scenes=AUTO_SCENES, grounder=AUTO, progress=say))
    say(f"fuzz done: {fuzz.utterances} utterances, {fuzz.crashes} crashes, {fuzz.not_sentences} not sentences")
    lap("fuzz")
    slash = run_slash(lines, seed=seed, progress=say) if lines else SlashResult(recording_replays=True)
    lap("slash")
    bad = run_malformed(files, seed=seed, n_subprocess=n_subprocess, progress=say) if files else MalformedResult()
    say(f"malformed done: {bad.files} files, {bad.unclear_files} unclear")
    lap("malformed")
    rep = run_replays(replays, progress=say, other_process=other_process) if replays else ReplayStats()
    say(f"replays done: {rep.identical} of {rep.replays} identical")
    lap("replays")
    mem = run_long_conversation(turns, progress=say) if turns else MemoryResult()
    lap("conversation")
    host = run_hostile(hostile, progress=say) if hostile else HostileResult()
    say(f"hostile done: {host.sessions} sessions, {host.autosaves_replayed} of {host.autosaves} autosaves replay, "
        f"{host.escape_leaks} escape leaks, {host.hangs} hangs")
    lap("hostile")
    summary = _summary(fuzz, slash, bad, rep, mem, host)
    summary["source_changed_during_run"] = tree_state() != tree_before
    summary["stage_seconds"] = stages
    summary["examples"] = _examples(fuzz, slash, bad, rep, host)
    return summary


def _summary(fuzz: Any, slash: Any, bad: Any, rep: Any, mem: Any, host: Any) -> dict[str, Any]:
    """Issue 7's seven keys, issue 17's six, then the extra counts, then `ok`: every promise held."""
    out: dict[str, Any] = {
        "utterances": fuzz.utterances, "crashes": fuzz.crashes + slash.crashes,
        "malformed_files": bad.files, "unclear_errors": bad.unclear_files,
        "replays": rep.replays, "replays_identical": rep.identical, "memory_growth_mb": mem.growth_mb,
        "autosaves": host.autosaves, "autosaves_replayed": host.autosaves_replayed,
        "escape_leaks": host.escape_leaks, "hangs": host.hangs, "peak_rss_mb": _peak_rss_mb(host.peak_rss_mb),
        "disk_full_turns_lost": host.disk_full_turns_lost,
        "not_sentences": fuzz.not_sentences + slash.not_sentences, "unclear_replies": fuzz.unclear_replies,
        "refusal_changed_state": fuzz.refusal_changed_state, "reached_physics": fuzz.reached_physics,
        "slash_lines": slash.lines, "slash_crashes": slash.crashes, "recorded_turns_replayed": slash.recording_turns,
        "recordings_replay": slash.recording_replays, "malformed_checks": bad.checks,
        "replays_as_expected": rep.as_expected, "transcripts": rep.transcripts,
        "conversation_turns": mem.turns, "conversation_faults": mem.faults,
        "rss_mb": [round(mem.baseline_mb, 1), *mem.samples_mb] if mem.turns else [],
        "hostile_sessions": host.sessions, "disk_full_turns_reported": host.disk_full_turns_reported,
    }
    out["ok"] = (out["crashes"] == 0 and out["not_sentences"] == 0 and out["unclear_replies"] == 0
                 and out["refusal_changed_state"] == 0 and out["recordings_replay"] and out["unclear_errors"] == 0
                 and out["replays_identical"] == out["replays"] and not rep.load_errors
                 and out["memory_growth_mb"] <= MEMORY_LIMIT_MB and out["conversation_faults"] == 0
                 and out["autosaves_replayed"] == out["autosaves"] and out["escape_leaks"] == 0 and out["hangs"] == 0
                 and out["peak_rss_mb"] <= PEAK_RSS_LIMIT_MB and out["disk_full_turns_lost"] == 0)
    return out


def _peak_rss_mb(children_mb: float) -> float:
    """The largest resident set of this process or any child it waited for, over the whole run (MB)."""
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # Linux reports kB
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return round(max(own, children, children_mb), 1)


def _examples(fuzz: Any, slash: Any, bad: Any, rep: Any, host: Any) -> dict[str, list[str]]:
    """Up to five examples of each kind of failure, by part."""
    out = {f"fuzz {k}": v for k, v in fuzz.examples.items()}
    out.update({f"hostile {k}": v for k, v in host.examples.items()})
    out.update({f"slash {k}": v for k, v in slash.examples.items()})
    out.update({f"file {k}": v for k, v in bad.examples.items()})
    if rep.differences or rep.load_errors:
        out["replay differences"] = rep.differences + rep.load_errors
    return out


__all__ = ["run_stress", "tree_state", "MEMORY_LIMIT_MB", "PEAK_RSS_LIMIT_MB"]
