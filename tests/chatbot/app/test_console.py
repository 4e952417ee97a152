"""`robochat --no-tui`: stdin lines in, replies and maps out, exit 0 at the end of input."""

from __future__ import annotations

import io
import subprocess
import sys
from pathlib import Path

from chatbot.app.console import converse
from chatbot.app.startup import StartConfig, start_session

ROOT = Path(__file__).resolve().parents[3]


def test_converse_prints_replies_and_the_changed_map(data_dir, tmp_path):
    config = StartConfig(scene_file=str(data_dir / "scenes" / "structures_front.json"), grounder="adcg",
                         transcript=str(tmp_path / "t.yaml"))
    session = start_session(config)
    out = io.StringIO()
    lines = io.StringIO("pick up the leftmost block in the row\n\n/frobnicate\n/undo\n")
    assert converse(session, lines, out, first_map="") == 0
    text = out.getvalue()
    assert "you> pick up the leftmost block in the row" in text
    assert "robot> Nothing typed" in text
    assert "unknown command '/frobnicate'" in text
    assert text.count("robot> ") == 4
    assert (tmp_path / "t.yaml").exists()


def test_no_tui_reads_stdin_and_exits_zero_at_eof(data_dir, tmp_path):
    scene = data_dir / "scenes" / "structures_front.json"
    proc = subprocess.run(
        [sys.executable, "-m", "chatbot.cli", "--no-tui", "--scene", str(scene), "--grounder", "adcg",
         "--transcript", str(tmp_path / "t.yaml")],
        input="what do you see\n/help\npick up the \xff red block\n".encode("latin-1"), capture_output=True,
        timeout=120, cwd=ROOT)
    stdout, stderr = proc.stdout.decode(), proc.stderr.decode()
    assert proc.returncode == 0, stderr
    assert "you> what do you see" in stdout
    assert "/replay FILE" in stdout
    assert "you> pick up the \ufffd red block" in stdout  # a byte that is not UTF-8 is no crash
    assert "transcript" in stderr


def test_no_tui_with_a_bad_scene_file_says_so_and_exits_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"version": 1, "objects": [{"id": 1, "kind": "unicorn"}]}')
    proc = subprocess.run([sys.executable, "-m", "chatbot.cli", "--no-tui", "--scene", str(bad)],
                          input="", capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert proc.returncode == 2
    assert str(bad) in proc.stderr and "robochat:" in proc.stderr
