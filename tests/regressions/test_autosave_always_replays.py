"""Autosaves that robochat's own replay rejected (issue 17, class 1): a coordinate with more than
4 decimals was written rounded into the header (turn 1's digest then failed), a pasted line over
20,000 characters was refused in the reply but recorded in full (replay refused the file), and
about 9,500 short turns passed the 2 MB transcript limit. Now what is recorded is what the dialog
used (full precision; the line cut with a marker, as the reply says), and a recording that grows
past the limit continues in NAME.part2.yaml, which replay chains.
"""

from __future__ import annotations

import pytest

import chatbot.transcripts.recorder as recorder
from chatbot.dialog import DialogManager
from chatbot.transcripts.format import load_transcript
from chatbot.transcripts.replay import replay_files
from tests.chatbot.dialog_support import ScriptedGrounder
from world.scene import Scene, SceneObject


def _dialog(path, scene=None):
    scene = scene or Scene((SceneObject(1, "block", "red", (0.500501, 0.15, 0.02), size="small"),
                            SceneObject(2, "block", "blue", (0.5, -0.15123456, 0.02), size="small")), user="front")
    return DialogManager(scene, grounders={"adcg": ScriptedGrounder()}, grounder="adcg", transcript=path)


def _replays(*paths) -> bool:
    return replay_files([str(p) for p in paths], grounders={"adcg": ScriptedGrounder()}) == 0


def test_many_decimals_replay(tmp_path):
    path = tmp_path / "decimals.yaml"
    dm = _dialog(path)
    try:
        assert dm.handle("pick up the red block").state["held"] == 1
        dm.handle("put it down")
    finally:
        dm.close()
    assert "0.500501" in path.read_text()
    assert _replays(path)


@pytest.mark.parametrize("n_chars", [20_001, 250_000])
def test_an_over_long_line_is_recorded_cut_and_replays(tmp_path, n_chars):
    path = tmp_path / "long.yaml"
    dm = _dialog(path)
    try:
        reply = dm.handle("pick up the red block " + "x" * n_chars)
        dm.handle("pick up the red block")
    finally:
        dm.close()
    assert f"{n_chars + 22} characters" in reply.text and "first 10000" in reply.text
    turn = load_transcript(path).turns[0]
    assert len(turn.user) < 10_100 and turn.user.endswith(f"[line cut: {n_chars + 22} characters in all]")
    assert _replays(path)


def test_a_long_recording_rolls_over_into_parts_that_replay(tmp_path, monkeypatch):
    monkeypatch.setattr(recorder, "PART_BYTES", 2_500)  # the real bound is 1.9 MB, ~9,500 turns
    path, saved = tmp_path / "talk.yaml", tmp_path / "saved.yaml"
    dm = _dialog(path)
    try:
        for i in range(24):
            dm.handle("pick up the red block" if i % 2 == 0 else "put it down")
        dm.save_transcript(saved)
    finally:
        dm.close()
    parts = sorted(tmp_path.glob("talk*.yaml"))
    assert len(parts) >= 3 and all(p.stat().st_size <= 2_500 for p in parts)
    last = tmp_path / f"talk.part{len(parts)}.yaml"
    assert len(load_transcript(last).turns) == 24  # the last part replays the whole conversation
    assert _replays(*parts)
    saved_parts = sorted(tmp_path.glob("saved*.yaml"))
    assert [p.read_text().split("turns:")[1] for p in saved_parts] == [p.read_text().split("turns:")[1] for p in parts]
