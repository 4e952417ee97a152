"""`robochat` itself: refusals before the screen opens, and (slow) a real terminal session in a
pty, where pybullet's C-level banner must not land on the screen."""

from __future__ import annotations

import os
import select
import sys
import time
from pathlib import Path

import pytest

from chatbot.app.cli import main

ROOT = Path(__file__).resolve().parents[3]


def test_an_existing_transcript_is_refused_before_the_screen_opens(tmp_path, capsys):
    existing = tmp_path / "t.yaml"
    existing.write_text("precious")
    assert main(["--transcript", str(existing)]) == 2
    assert "already exists" in capsys.readouterr().err
    assert existing.read_text() == "precious"


def test_a_bad_scene_file_is_refused_before_the_screen_opens(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text('{"version": 1, "objects": [{"id": 1, "kind": "unicorn", "color": "red", "position": [0.5, 0, 0]}]}')
    assert main(["--scene", str(bad)]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "unicorn" in err


def _read_for(fd: int, seconds: float, until: bytes | None = None) -> bytes:
    out, end = b"", time.monotonic() + seconds
    while time.monotonic() < end and (until is None or until not in out):
        ready, _, _ = select.select([fd], [], [], 0.1)
        if ready:
            try:
                out += os.read(fd, 65536)
            except OSError:
                break
    return out


@pytest.mark.slow
def test_a_real_terminal_session_picks_and_quits_cleanly(tmp_path, data_dir):
    import fcntl
    import pty
    import struct
    import termios

    transcript = tmp_path / "t.yaml"
    pid, fd = pty.fork()
    if pid == 0:  # the child: robochat on a 120x40 pseudo-terminal
        os.chdir(ROOT)
        os.environ["TERM"] = "xterm-256color"
        os.execv(sys.executable, [sys.executable, "-m", "chatbot.cli", "--scene", str(data_dir / "scenes" / "four_front.json"),
                                  "--grounder", "adcg", "--transcript", str(transcript)])
    fcntl.ioctl(fd, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 120, 0, 0))
    out = _read_for(fd, 60, until=b"Ready")
    os.write(fd, b"pick up the red block\r")
    out += _read_for(fd, 30, until=b"picked")
    os.write(fd, b"\x11")  # ctrl+q
    out += _read_for(fd, 10)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0
    assert b"picked" in out
    assert b"pybullet build time" not in out
    assert "pick up the red block" in transcript.read_text()
