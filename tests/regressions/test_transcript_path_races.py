"""Races on the transcript path (issue 17, class 7): a symbolic link swapped in for the autosave
mid-conversation made the next turn append to the link's target, and a link planted between
`check_target` and `shutil.copyfile` let `/save o.yaml --overwrite` overwrite the victim. Now
both files are opened with O_NOFOLLOW and checked by fstat on the descriptor (the autosave must
still be the very file it created), and nothing is written through a link.
"""

from __future__ import annotations

import os

import pytest

import chatbot.transcripts.saving as saving
from chatbot.app.commands import Session
from chatbot.dialog import DialogManager
from chatbot.dialog.events import TranscriptNotWritten
from chatbot.transcripts.turn_log import TurnLog, TurnLogError, write_new
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder


def _dialog(path):
    return DialogManager(SCENE, grounders={"adcg": ScriptedGrounder()}, grounder="adcg", transcript=path)


def test_link_swapped_in_for_the_autosave_is_not_followed(tmp_path):
    path, victim = tmp_path / "auto.yaml", tmp_path / "victim.txt"
    victim.write_text("precious\n")
    dm = _dialog(path)
    try:
        dm.handle("pick up the blue block")
        path.unlink()
        path.symlink_to(victim)
        reply = dm.handle("put it down")
        assert "Autosave" in reply.text and "symbolic link" in reply.text
        assert any(isinstance(e, TranscriptNotWritten) for e in reply.events)
        assert reply.state["transcript_error"]  # what the TUI's status line shows
        assert victim.read_text() == "precious\n"
        saved = dm.save_transcript(tmp_path / "whole.yaml")  # memory still has every turn
        assert "put it down" in saved.read_text()
    finally:
        dm.close()


def test_a_file_swapped_for_another_is_not_appended_to(tmp_path):
    log = TurnLog.create(tmp_path / "t.yaml", "version: 1\n", sync=False)
    (tmp_path / "t.yaml").unlink()
    (tmp_path / "t.yaml").write_text("someone else's\n")
    with pytest.raises(TurnLogError, match="replaced"):
        log.append("- user: hi\n")
    assert (tmp_path / "t.yaml").read_text() == "someone else's\n"


def test_link_planted_after_the_check_is_refused_by_save_overwrite(tmp_path, monkeypatch):
    target, victim = tmp_path / "o.yaml", tmp_path / "victim.txt"
    target.write_text("old\n")
    victim.write_text("precious\n")
    real_check = saving.check_target

    def check_then_plant(path, overwrite):
        checked = real_check(path, overwrite)
        target.unlink()
        target.symlink_to(victim)  # the race: after the check, before the write
        return checked

    monkeypatch.setattr(saving, "check_target", check_then_plant)
    session = Session(_dialog(tmp_path / "auto.yaml"))
    try:
        outcome = session.run(f"/save {target} --overwrite")
    finally:
        session.dialog.close()
    assert not outcome.ok and "symbolic link" in outcome.text
    assert victim.read_text() == "precious\n"


def test_write_new_refuses_links_and_pipes(tmp_path):
    victim = tmp_path / "victim"
    victim.write_text("v")
    (tmp_path / "link").symlink_to(victim)
    with pytest.raises(TurnLogError, match="symbolic link"):
        write_new(tmp_path / "link", "x", overwrite=True)
    os.mkfifo(tmp_path / "pipe")
    with pytest.raises(TurnLogError, match="named pipe"):
        write_new(tmp_path / "pipe", "x", overwrite=True)
    assert victim.read_text() == "v"
