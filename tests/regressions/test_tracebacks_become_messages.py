"""Tracebacks (issue 17, class 5): a lone surrogate in a label killed `--no-tui`
(UnicodeEncodeError in the console), a raw control byte in a transcript gave a
yaml.reader.ReaderError traceback and aborted a multi-file replay, missing or truncated weights
gave a GrounderError traceback from `robochat ground`, and stdout on /dev/full or closed gave a
traceback. Each is now one clear line (or a replaced character) and an exit status.
"""

from __future__ import annotations

import io
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from chatbot.app.console import converse
from chatbot.app.startup import StartConfig, start_session
from chatbot.transcripts.format import TranscriptError, parse_transcript
from chatbot.transcripts.replay import replay_files

ROOT = Path(__file__).resolve().parents[2]


def test_a_lone_surrogate_label_prints_on_a_strict_utf8_stream(tmp_path):
    scene = tmp_path / "s.json"
    scene.write_text('{"version": 1, "objects": [{"id": 1, "kind": "block", "color": "red", '
                     '"position": [0.5, 0.0, 0.02], "label": "\\ud800"}]}')
    session = start_session(StartConfig(scene_file=str(scene), grounder="adcg", transcript=str(tmp_path / "t.yaml")))
    raw = io.BytesIO()
    out = io.TextIOWrapper(raw, encoding="utf-8", errors="strict")
    try:
        converse(session, io.StringIO("what do you see\n"), out)
        out.flush()
    finally:
        session.dialog.close()
    assert "\ufffd" in raw.getvalue().decode("utf-8")


def test_a_raw_control_byte_is_a_line_numbered_error():
    with pytest.raises(TranscriptError, match=r"bell.yaml: line 4: a raw control character U\+0007"):
        parse_transcript("version: 1\nscene: {generator: tabletop}\nturns:\n  - user: ring\x07\n", "bell.yaml")


def test_replay_goes_on_past_a_file_with_a_control_byte(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_bytes(b"version: 1\nscene: {generator: tabletop}\nturns:\n  - user: ring\x07\n")
    good = tmp_path / "good.yaml"
    good.write_text("version: 1\nscene: {generator: tabletop, seed: 1, objects: 4}\nturns: []\n")
    assert replay_files([str(bad), str(good)]) == 1
    out = capsys.readouterr()
    assert "good.yaml" in out.out + out.err and "Traceback" not in out.out + out.err


def _cli(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "chatbot.cli", *args], cwd=ROOT, text=True, timeout=300, **kwargs)


def test_ground_with_missing_weights_is_one_line_and_exit_2(tmp_path, data_dir, monkeypatch):
    from chatbot.app import cli
    from grounders.adcg import model

    weights = tmp_path / "weights"
    shutil.copytree(model.WEIGHTS_DIR, weights)
    (weights / "tagger.json").unlink()
    monkeypatch.setattr(model, "WEIGHTS_DIR", weights)
    scene = data_dir / "scenes" / "four_front.json"
    assert cli.main(["ground", "--grounder", "adcg", "--scene", str(scene), "--text", "the red block"]) == 2
    (weights / "tagger.json").write_text('{"unigram": {')  # truncated
    assert cli.main(["ground", "--grounder", "adcg", "--scene", str(scene), "--text", "the red block", "--json"]) == 2


def test_ground_error_reaches_stderr_as_one_line(tmp_path, data_dir, capsys, monkeypatch):
    from chatbot.app import cli
    from grounders.adcg import model

    monkeypatch.setattr(model, "WEIGHTS_DIR", tmp_path / "none")
    cli.main(["ground", "--grounder", "adcg", "--scene", str(data_dir / "scenes" / "four_front.json"),
              "--text", "the red block"])
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("robochat: ") and "python -m grounders.adcg.train" in err[0]


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
def test_stdout_full_or_closed_is_one_line(data_dir):
    scene = str(data_dir / "scenes" / "four_front.json")
    with open("/dev/full", "w") as full:
        proc = _cli("scene", "--file", scene, "--json", stdout=full, stderr=subprocess.PIPE)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr
    assert "standard output is closed or full" in proc.stderr
    closed = subprocess.run(f"{sys.executable} -m chatbot.cli scene --file {scene} >&-", shell=True, cwd=ROOT,
                            capture_output=False, stderr=subprocess.PIPE, text=True, timeout=300)
    assert closed.returncode == 1 and "Traceback" not in closed.stderr and "closed" in closed.stderr
