"""`DialogProcess`: the real DialogManager in a child process, behind the same API."""

from __future__ import annotations

import pytest

from chatbot.app.commands import Session
from chatbot.app.dialog_process import DialogProcess, DialogProcessError
from chatbot.dialog.events import Picked
from world.scene import Scene, load_scene


def test_the_dialog_in_a_child_process_answers_like_the_real_one(data_dir, tmp_path):
    scene = load_scene(data_dir / "scenes" / "four_front.json")
    steps: list[str] = []
    dialog = DialogProcess(scene, grounder="adcg", policy="pomdp", user=None, transcript=str(tmp_path / "t.yaml"))
    try:
        dialog.load_models(progress=steps.append)
        assert steps and dialog.models_ready
        reply = dialog.handle("pick up the red block")
        assert Picked(1) in reply.events
        assert dialog.state["held"] == 1 and isinstance(dialog.scene, Scene)
        assert dialog.transcript_path == tmp_path / "t.yaml"
        existing = tmp_path / "taken.yaml"
        existing.write_text("precious")
        with pytest.raises(FileExistsError, match="already exists"):
            dialog.save_transcript(existing)  # the child's exception arrives as itself
        with pytest.raises(AttributeError):
            dialog.no_such_thing  # noqa: B018 - the attribute access is the test
        dialog._process.kill()
        dialog._process.join(5)
        with pytest.raises(DialogProcessError, match="stopped|gone"):
            dialog.handle("pick up the blue block")
        outcome = Session(dialog).run("pick up the blue block")
        assert not outcome.ok and "DialogProcessError" in outcome.text  # a sentence in the log, no crash
    finally:
        dialog.close()
    assert "pick up the red block" in (tmp_path / "t.yaml").read_text()
