"""Minor (issue 17, class 8): `scene: {file: ...}` in a transcript read any JSON file and echoed
its key names in the error ("unknown field(s) 'api_token', 'password'"). Now a JSON file that is
not a scene (no 'version', no 'objects') is refused as such, naming the file, not its keys; a
real scene with a mistyped field still has that field named. (Objects over the table's edge and
"Infinity" by name were fixed earlier, in world/scene.py.)
"""

from __future__ import annotations

import json

import pytest

from chatbot.transcripts.format import TranscriptError, load_transcript


def test_other_json_keys_are_not_echoed(tmp_path):
    (tmp_path / "secrets.json").write_text(json.dumps({"api_token": "x", "password": "y"}))
    (tmp_path / "t.yaml").write_text("version: 1\nscene: {file: secrets.json}\nturns: []\n")
    with pytest.raises(TranscriptError) as err:
        load_transcript(tmp_path / "t.yaml")
    message = str(err.value)
    assert "secrets.json" in message and "not a robochat scene" in message
    assert "api_token" not in message and "password" not in message


def test_a_scene_with_a_mistyped_field_still_names_it(tmp_path):
    (tmp_path / "s.json").write_text(json.dumps({"version": 1, "objects": [], "colour": "red"}))
    (tmp_path / "t.yaml").write_text("version: 1\nscene: {file: s.json}\nturns: []\n")
    with pytest.raises(TranscriptError, match="'colour'"):
        load_transcript(tmp_path / "t.yaml")


def test_a_fifo_named_as_the_scene_file_is_refused_unread(tmp_path):
    import os

    os.mkfifo(tmp_path / "pipe.json")
    (tmp_path / "t.yaml").write_text("version: 1\nscene: {file: pipe.json}\nturns: []\n")
    with pytest.raises(TranscriptError, match="named pipe"):
        load_transcript(tmp_path / "t.yaml")
