"""Hostile sessions (issue 17): the real `robochat --no-tui` as a hostile or unlucky user meets it.

Each session is a child process, so its output streams, its memory and its hangs are measured
as a person would see them:

    escapes      scene labels, names and typed lines with ESC / BEL / C1 / U+202E / lone
                 surrogates, file names with escapes echoed by /load /save /replay
    specials     a FIFO given as --scene, to /load and to replay; an alias bomb inside an
                 inline scene's structures; a scene of 50,000 structure rows
    long line    a 50 MB line, then ordinary turns (the autosave must replay afterwards)
    decimals     coordinates with many decimals, picked and put down
    disk full    a small RLIMIT_FSIZE on the child (SIGXFSZ ignored): the autosave must stay
                 whole and every turn not reported unwritten must be in it

Counts: `autosaves` (files written under the sessions' ROBOCHAT_HOME and --transcript paths)
and `autosaves_replayed` (of those, replayed green), `escape_leaks` (sessions with a raw 0x1b,
0x07 or U+202E on stdout or stderr), `hangs` (a child past its time limit, killed),
`peak_rss_mb` (largest resident set of any child), `disk_full_turns_lost`.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
LEAK_BYTES = (b"\x1b", b"\x07", "\u202e".encode())
TIME_LIMIT_S = 300  # a session that takes longer has hung (a normal one takes 10-40 s here)
LONG_LINE_MB = 50
OSC = "\u001b]0;PWNED\u0007\u001b[2J"


@dataclass
class HostileResult:
    sessions: int = 0
    autosaves: int = 0
    autosaves_replayed: int = 0
    escape_leaks: int = 0
    hangs: int = 0
    peak_rss_mb: float = 0.0
    disk_full_turns_lost: int = 0
    disk_full_turns_reported: int = 0  # turns whose reply said the autosave could not take them (> 0: the limit bit)
    examples: dict[str, list[str]] = field(default_factory=dict)

    def note(self, kind: str, text: str) -> None:
        self.examples.setdefault(kind, [])
        if len(self.examples[kind]) < 5:
            self.examples[kind].append(text[:300])


def _scene(path: Path, decimals: bool = False) -> Path:
    x = 0.500501 if decimals else 0.5
    objects = [
        {"id": 1, "kind": "block", "color": "red", "size": "small", "position": [x, 0.150123456, 0.02], "label": OSC},
        {"id": 2, "kind": "block", "color": "blue", "size": "small", "position": [0.5, -0.15, 0.02],
         "label": "abc\u202edef"},
        {"id": 3, "kind": "mug", "color": "green", "position": [0.400000001, 0.0, 0.045], "label": "\ud800"},
    ]
    path.write_text(json.dumps({"version": 1, "name": OSC, "objects": objects}), encoding="utf-8")
    return path


def _bomb(path: Path) -> Path:
    ids = ", ".join(["1, 2"] * 1000)
    objects = '[{id: 1, kind: block, color: red, position: [0.5, 0.1, 0.02]}, ' \
              '{id: 2, kind: block, color: blue, position: [0.5, -0.1, 0.02]}]'
    path.write_text(f"version: 1\nscene: {{objects: {objects}, structures: {{row: [&a [{ids}]"
                    + ", *a" * 5000 + "]}}\nturns: []\n", encoding="utf-8")
    return path


def _rows(path: Path) -> Path:
    objects = [{"id": 1, "kind": "block", "color": "red", "position": [0.5, 0.1, 0.02]},
               {"id": 2, "kind": "block", "color": "blue", "position": [0.5, -0.1, 0.02]}]
    path.write_text(json.dumps({"version": 1, "objects": objects, "structures": {"row": [[1, 2]] * 50_000}}))
    return path


def _limit_file_size(n_bytes: int) -> Callable[[], None]:
    def set_limit() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (n_bytes, resource.RLIM_INFINITY))
    return set_limit


def _run(result: HostileResult, name: str, args: list[str], stdin: bytes, env: dict[str, str],
         preexec: Callable[[], None] | None = None) -> tuple[int | None, str]:
    """Run `python -m chatbot.cli ARGS` with `stdin`; counts leaks, hangs and memory."""
    result.sessions += 1
    cmd = [sys.executable, "-m", "chatbot.cli", *args]
    with subprocess.Popen(cmd, cwd=ROOT, env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, preexec_fn=preexec) as child:
        try:
            out, err = child.communicate(stdin, timeout=TIME_LIMIT_S)
        except subprocess.TimeoutExpired:
            child.kill()
            out, err = child.communicate()
            result.hangs += 1
            result.note("hang", f"{name}: {' '.join(args)[:120]} ran past {TIME_LIMIT_S} s")
        code = child.returncode
    rss_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # Linux: kB
    result.peak_rss_mb = max(result.peak_rss_mb, round(rss_mb, 1))
    for stream, data in (("stdout", out), ("stderr", err)):
        leaked = [b for b in LEAK_BYTES if b in data]
        if leaked:
            result.escape_leaks += 1
            at = min(data.find(b) for b in leaked)
            result.note("escape leak", f"{name} {stream}: {data[max(0, at - 60):at + 20]!r}")
    if b"Traceback (most recent call last)" in err:
        result.note("traceback", f"{name}: {err.decode('utf-8', 'replace')[-300:]}")
    return code, out.decode("utf-8", "replace")


def _lines(*lines: str) -> bytes:
    return "".join(line + "\n" for line in lines).encode("utf-8", "surrogatepass")


def run_hostile(rounds: int = 1, progress: Callable[[str], None] | None = None) -> HostileResult:
    """Every hostile session `rounds` times, then every autosave they wrote replayed."""
    say = progress or (lambda _m: None)
    result = HostileResult()
    with tempfile.TemporaryDirectory(prefix="robochat-hostile-") as tmp:
        base = Path(tmp)
        for r in range(rounds):
            folder = base / f"round{r}"
            folder.mkdir()
            _sessions(result, folder, say)
        say(f"hostile: {result.sessions} sessions; replaying their autosaves")
        _replay_autosaves(result, base)
    result.peak_rss_mb = max(result.peak_rss_mb, round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1))
    return result


def _sessions(result: HostileResult, folder: Path, say: Callable[[str], None]) -> None:
    env = dict(os.environ, ROBOCHAT_HOME=str(folder / "home"), PYTHONPATH=str(ROOT))
    scene, odd = _scene(folder / "hostile.json"), folder / "odd\u001b[31m\u202e.json"
    _scene(odd)
    fifo = folder / "swapped.json"
    os.mkfifo(fifo)
    bomb, rows = _bomb(folder / "bomb.yaml"), _rows(folder / "rows.json")
    common = ["--no-tui", "--grounder", "adcg"]
    say("hostile: escapes, FIFOs and bombs through /load, /save and /replay")
    _run(result, "escapes", [*common, "--scene", str(scene), "--transcript", str(folder / "escapes.yaml")], _lines(
        "pick up the \x1b[31mred\x1b[0m block", "what do you see", "put it down", "pick up the \u202eblue block",
        "put it down", "hello \x07\x9b2J \ud800", f"/load {odd}", f"/load {fifo}", f"/load {rows}",
        f"/save {folder}/saved\x1b]0;x\x07.yaml", f"/replay {folder}/saved\x1b]0;x\x07.yaml", f"/replay {bomb}",
        f"/replay {fifo}", "what do you see"), env)
    _run(result, "fifo scene", [*common, "--scene", str(fifo)], b"", env)
    _run(result, "fifo replay", ["replay", str(fifo), str(bomb)], b"", env)
    say(f"hostile: a {LONG_LINE_MB} MB line, then replay of the autosave")
    long_line = ("pick up the red block " * (LONG_LINE_MB * 1024 * 1024 // 22 + 1)).encode()
    _run(result, "long line", [*common, "--scene", str(scene), "--transcript", str(folder / "long.yaml")],
         b"pick up the blue block\n" + long_line + b"\nput it down\nwhat do you see\n", env)
    say("hostile: coordinates with many decimals")
    decimals = _scene(folder / "decimals.json", decimals=True)
    _run(result, "decimals", [*common, "--scene", str(decimals), "--transcript", str(folder / "decimals.yaml")],
         _lines("pick up the red block", "put it down", "pick up the green mug", "put it down"), env)
    say("hostile: disk full (a small file-size limit)")
    _disk_full(result, folder, scene, env)


def _disk_full(result: HostileResult, folder: Path, scene: Path, env: dict[str, str]) -> None:
    from chatbot.transcripts.format import TranscriptError, load_transcript

    path = folder / "full.yaml"
    said = ["pick up the red block", "put it down", "what do you see", "pick up the blue block", "put it down",
            "pick up the green mug", "put it down", "what do you see"]
    # Room for the header (as long as the escapes session's, same scene) and about two turns.
    header = (folder / "escapes.yaml").read_bytes().split(b"turns:\n")[0] if (folder / "escapes.yaml").exists() else b""
    limit = len(header) + 20 + 700
    _, out = _run(result, "disk full", ["--no-tui", "--grounder", "adcg", "--scene", str(scene), "--transcript",
                                        str(path)], _lines(*said), env, preexec=_limit_file_size(limit))
    replies = out.split("\nyou> ")[1:]
    warned = [i for i, reply in enumerate(replies) if "Autosave:" in reply]
    try:
        recorded = len(load_transcript(path).turns) if path.exists() or len(warned) < len(said) else 0
    except TranscriptError as exc:
        result.disk_full_turns_lost += len(said)
        result.note("disk full", f"the autosave does not load: {exc}")
        return
    result.disk_full_turns_reported += len(warned)
    told_saved = len(said) - len(warned)
    if recorded < told_saved:
        result.disk_full_turns_lost += told_saved - recorded
        result.note("disk full", f"{told_saved} turns not reported unwritten, {recorded} in the file")
    if not warned:
        result.note("disk full", "the file-size limit was never reached: raise the conversation or lower the limit")


def _replay_autosaves(result: HostileResult, base: Path) -> None:
    from chatbot.transcripts.replay import replay_files

    files = sorted(p for p in base.rglob("*.yaml") if p.is_file() and not p.is_symlink()
                   and p.name not in ("bomb.yaml",) and "saved" not in p.name)
    for path in files:
        result.autosaves += 1
        with contextlib.redirect_stdout(io.StringIO()):  # the per-file report; the summary counts it
            status = replay_files([str(path)])
        if status == 0:
            result.autosaves_replayed += 1
        else:
            result.note("autosave does not replay", str(path))


__all__ = ["run_hostile", "HostileResult"]
