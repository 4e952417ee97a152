"""Malformed files through the real loaders: every one must be refused with a clear message.

Each case from `bad_scenes` / `bad_transcripts` is written to its own file in a temporary
folder and loaded through every public way in:
- the library loaders, `world.scene.load_scene` and `chatbot.transcripts.format.load_transcript`
  (only SceneError / TranscriptError may come out);
- the slash commands `/load FILE` and `/replay FILE` (`chatbot.app.commands.Session`);
- the command line, `robochat --scene FILE --no-tui` and `robochat replay FILE`, run in process
  through `chatbot.cli.main` (exit status 2 / 1, no traceback), and for a few files as a real
  subprocess.

A refusal is *clear* when its message names the file (its name appears) and the problem (one of
the case's problem words appears). Anything else, a traceback, an unexpected exception type or
a file that loads, counts as an unclear error, with an example kept for the report.
"""

from __future__ import annotations

import contextlib
import io
import os
import random
import subprocess
import sys
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from chatbot.evaluation.stress.bad_scenes import Case, scene_cases
from chatbot.evaluation.stress.bad_transcripts import transcript_cases


@dataclass
class MalformedResult:
    """Counts from one run, and up to five examples of unclear refusals per family and way in."""

    files: int = 0
    unclear_files: int = 0
    unclear_checks: int = 0
    checks: int = 0
    examples: dict[str, list[str]] = field(default_factory=dict)

    def note(self, key: str, message: str) -> None:
        shown = self.examples.setdefault(key, [])
        if len(shown) < 5:
            shown.append(message if len(message) <= 300 else message[:297] + "...")


def clear(message: str, path: Path, case: Case) -> str | None:
    """None when `message` names the file and the problem, else what it lacks."""
    low = message.lower()
    if "traceback" in low:
        return "a traceback"
    lacks = []
    if path.name.lower() not in low:
        lacks.append("the file")
    if not any(w.lower() in low for w in case.problem_words):
        lacks.append(f"the problem (any of {', '.join(case.problem_words)})")
    return " and ".join(lacks) or None


def _library(path: Path, case: Case) -> str:
    """The loader's refusal, or a description of what went wrong instead."""
    from chatbot.transcripts.format import TranscriptError, load_transcript
    from world.scene import SceneError, load_scene

    expected = SceneError if case.suffix == ".json" else TranscriptError
    try:
        (load_scene if case.suffix == ".json" else load_transcript)(path)
    except expected as exc:
        return str(exc)
    except Exception as exc:  # noqa: BLE001 - an unexpected type is what we count
        return f"Traceback: unexpected {type(exc).__name__}: {exc}"
    return "Traceback: loaded without complaint"


def _slash(path: Path, case: Case) -> str:
    from chatbot.app.commands import Session

    command = "/load" if case.suffix == ".json" else "/replay"
    outcome = Session(None).run(f"{command} {path}")  # no dialog: a refused file never reaches one
    if outcome.ok:
        return f"Traceback: {command} accepted it: {outcome.text}"
    if "went wrong inside" in outcome.text:  # the catch-all: the file got past the loader
        return f"Traceback: {command} got past the loader: {outcome.text}"
    return outcome.text


def _cli(path: Path, case: Case) -> str:
    from chatbot.app.cli import main

    argv = ["--scene", str(path), "--no-tui"] if case.suffix == ".json" else ["replay", str(path)]
    want = 2 if case.suffix == ".json" else 1
    out, err = io.StringIO(), io.StringIO()
    stdin = sys.stdin
    try:
        sys.stdin = io.StringIO("")
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(argv)
    except SystemExit as exc:
        code = exc.code
    except Exception as exc:  # noqa: BLE001
        return f"Traceback: robochat raised {type(exc).__name__}: {exc}"
    finally:
        sys.stdin = stdin
    text = err.getvalue() + out.getvalue()
    if code != want:
        return f"Traceback: robochat exited {code}, not {want}: {text}"
    return text


def _subprocess(path: Path, case: Case) -> str:
    argv = ["--scene", str(path), "--no-tui"] if case.suffix == ".json" else ["replay", str(path)]
    try:
        proc = subprocess.run([sys.executable, "-m", "chatbot.cli", *argv], stdin=subprocess.DEVNULL, capture_output=True,
                              text=True, timeout=120, env=dict(os.environ, PYTHONWARNINGS="ignore"))
    except subprocess.TimeoutExpired:
        return "Traceback: robochat did not finish within 120 s (a loader that blocks?)"
    want = 2 if case.suffix == ".json" else 1
    if proc.returncode != want:
        return f"Traceback: exit {proc.returncode}, not {want}: {proc.stderr[-500:]}"
    return proc.stderr + proc.stdout


WAYS: dict[str, Callable[[Path, Case], str]] = {"library": _library, "slash": _slash, "cli": _cli}


def cases(seed: int, n: int) -> Iterator[Case]:
    """`n` cases, scenes and transcripts alternately (about half each), the same for one seed."""
    rng = random.Random(seed)
    scenes = scene_cases(rng, (n + 1) // 2)
    transcripts = transcript_cases(rng, n // 2)
    for i in range(n):
        yield next(scenes) if i % 2 == 0 else next(transcripts)


def _write(folder: Path, index: int, case: Case) -> Path:
    sub = folder / f"{index:04d}"
    sub.mkdir()
    for name, content in case.side_files:
        (sub / name).write_bytes(content)
    path = sub / f"bad-{index:04d}-{case.family.replace(' ', '-')}{case.suffix}"
    if case.special == "fifo":
        os.mkfifo(path)  # opening it to read would wait for a writer forever
    elif case.special == "devzero":
        path.symlink_to("/dev/zero")  # reading it never ends
    elif case.special == "dir":
        path.mkdir()
    else:
        path.write_bytes(case.content)
    return path


def run_malformed(n: int, seed: int = 0, n_subprocess: int = 4,
                  progress: Callable[[str], None] | None = None) -> MalformedResult:
    """Write `n` malformed files and load each one every way; `n_subprocess` of them also as a process."""
    say = progress or (lambda _m: None)
    result = MalformedResult()
    with tempfile.TemporaryDirectory(prefix="robochat-malformed-") as tmp:
        folder = Path(tmp)
        old_home, old_cwd = os.environ.get("ROBOCHAT_HOME"), Path.cwd()
        os.environ["ROBOCHAT_HOME"] = str(folder / "home")  # a file that loads by mistake autosaves here
        os.chdir(folder)  # and a PWNED written by executed content would land here, where we look
        try:
            every = max(1, n // max(1, n_subprocess)) if n_subprocess else 0
            for index, case in enumerate(cases(seed, n)):
                path = _write(folder, index, case)
                ways = dict(WAYS)
                if every and index % every == every // 2 and index // every < n_subprocess:
                    ways["process"] = _subprocess
                _judge(result, path, case, ways)
                if (index + 1) % 100 == 0:
                    say(f"malformed: {index + 1}/{n} files, {result.unclear_files} unclear")
            if list(folder.rglob("PWNED")):
                result.unclear_files += 1
                result.note("executed", "a file's content was executed: PWNED exists")
        finally:
            os.chdir(old_cwd)
            if old_home is None:
                os.environ.pop("ROBOCHAT_HOME", None)
            else:
                os.environ["ROBOCHAT_HOME"] = old_home
    return result


def _judge(result: MalformedResult, path: Path, case: Case, ways: dict[str, Callable[[Path, Case], str]]) -> None:
    result.files += 1
    unclear = False
    for way, load in ways.items():
        result.checks += 1
        message = load(path, case)
        lacks = clear(message, path, case)
        if lacks:
            unclear = True
            result.unclear_checks += 1
            result.note(f"{case.suffix} {case.family} ({way})", f"lacks {lacks}: {message.strip()}")
    result.unclear_files += unclear


__all__ = ["MalformedResult", "run_malformed", "cases", "clear"]
