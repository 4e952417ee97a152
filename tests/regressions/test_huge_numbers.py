"""Huge numbers in scene files: an integer past float's range, or longer than Python will read.

Found by `python -m chatbot.stress`: `load_scene` let OverflowError (a 400-digit coordinate) and
ValueError (a 5000-digit one, past the 4300-digit limit on int parsing) escape as tracebacks,
through `/load`, `robochat --scene` and inline scenes in transcripts alike.
"""

from __future__ import annotations

import json

import pytest

from chatbot.transcripts.format import TranscriptError, load_transcript
from world.scene import SceneError, load_scene

BASE = {"version": 1, "objects": [{"id": 1, "kind": "block", "color": "red", "position": [0.5, 0.0, 0.02]}]}


def _scene_text(number: str, field: str = "position") -> str:
    text = json.dumps(BASE)
    return text.replace("0.5", number, 1) if field == "position" else text.replace('"id": 1', f'"id": {number}')


@pytest.mark.parametrize("number", ["9" * 400, "-" + "9" * 400, "9" * 5000, "1e400"])
def test_huge_coordinate_is_refused_naming_file_and_field(tmp_path, number):
    path = tmp_path / "huge.json"
    path.write_text(_scene_text(number))
    with pytest.raises(SceneError) as err:
        load_scene(path)
    message = str(err.value)
    assert "huge.json" in message
    assert "position" in message or "digits" in message


def test_huge_id_and_yaw_are_refused(tmp_path):
    path = tmp_path / "id.json"
    path.write_text(_scene_text("9" * 400, field="id"))
    with pytest.raises(SceneError, match="'id'"):
        load_scene(path)
    raw = dict(BASE, objects=[dict(BASE["objects"][0], yaw=0.0)])
    path.write_text(json.dumps(raw).replace('"yaw": 0.0', '"yaw": ' + "9" * 400))
    with pytest.raises(SceneError, match="'yaw'"):
        load_scene(path)


def test_huge_coordinate_in_an_inline_transcript_scene(tmp_path):
    path = tmp_path / "t.yaml"
    path.write_text("version: 1\nscene: {objects: [{id: 1, kind: block, color: red, position: [%s, 0, 0.02]}]}\n"
                    "turns: []\n" % ("9" * 400))
    with pytest.raises(TranscriptError, match="t.yaml.*position"):
        load_transcript(path)
