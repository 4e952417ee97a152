"""Files that never end or block: `load_scene('/dev/zero')` read forever (and grew without bound), a
named pipe blocked `/load` and `robochat --scene`, and a transcript's size check passed /dev/zero
(st_size 0). Found by `python -m chatbot.stress`; now refused unread, naming the path.
"""

from __future__ import annotations

import os

import pytest

from chatbot.app.commands import Session
from chatbot.transcripts.format import MAX_BYTES, TranscriptError, load_transcript
from world.scene import SceneError, load_scene


@pytest.fixture
def specials(tmp_path):
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)
    link = tmp_path / "zero.yaml"
    link.symlink_to("/dev/zero")
    return {"pipe": fifo, "zero": link, "dir": tmp_path}


@pytest.mark.parametrize("which", ["pipe", "zero", "dir"])
def test_scene_loader_refuses_unread(specials, which):
    with pytest.raises(SceneError) as err:
        load_scene(specials[which])
    assert str(specials[which]) in str(err.value)
    assert "not a regular file" in str(err.value) or "directory" in str(err.value)


@pytest.mark.parametrize("which", ["pipe", "zero", "dir"])
def test_transcript_loader_refuses_unread(specials, which):
    with pytest.raises(TranscriptError, match="not a regular file|directory"):
        load_transcript(specials[which])


def test_slash_load_of_a_pipe_returns(specials):
    outcome = Session(None).run(f"/load {specials['pipe']}")
    assert not outcome.ok and "not a regular file" in outcome.text


def test_oversized_files_are_refused_by_size(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_bytes(b"#" * (MAX_BYTES + 10))
    with pytest.raises(TranscriptError, match="big.yaml.*over"):
        load_transcript(big)
    huge = tmp_path / "huge.json"
    huge.write_bytes(b" " * 5_000_001)
    with pytest.raises(SceneError, match="huge.json.*over"):
        load_scene(huge)
