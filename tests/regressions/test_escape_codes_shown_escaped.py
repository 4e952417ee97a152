"""Escape codes reaching the terminal raw (issue 17, class 3): a scene label
"\\u001b]0;PWNED\\u0007\\u001b[2J" was printed as is by `--no-tui` (it retitled the terminal and
cleared the screen) and written raw by the TUI; the same for a string id, a name, U+202E in a
label and the file names echoed by /load, /save and /replay. Now every output path goes through
chatbot.text_safety: the person sees the escape spelled out, the terminal obeys none of it.
"""

from __future__ import annotations

import io
import json

import pytest

from chatbot.app.console import converse
from chatbot.app.startup import StartConfig, start_session
from chatbot.text_safety import unsafe_characters
from world.scene import SceneError, load_scene

OSC = "\u001b]0;PWNED\u0007\u001b[2J"


@pytest.fixture
def hostile_scene(tmp_path):
    objects = [{"id": 1, "kind": "block", "color": "red", "size": "small", "position": [0.5, 0.15, 0.02], "label": OSC},
               {"id": 2, "kind": "block", "color": "blue", "size": "small", "position": [0.5, -0.15, 0.02],
                "label": "abc\u202edef"}]
    path = tmp_path / "hostile.json"
    path.write_text(json.dumps({"version": 1, "name": f"n{OSC}", "objects": objects}))
    return path


def _talk(scene, tmp_path, *lines: str) -> str:
    session = start_session(StartConfig(scene_file=str(scene), grounder="adcg", transcript=str(tmp_path / "t.yaml")))
    out = io.StringIO()
    try:
        converse(session, io.StringIO("".join(line + "\n" for line in lines)), out)
    finally:
        session.dialog.close()
    return out.getvalue()


def test_labels_names_and_file_names_are_shown_escaped(hostile_scene, tmp_path):
    odd = tmp_path / "o\u001b[31m\u202e.json"
    odd.write_text(hostile_scene.read_text())
    text = _talk(hostile_scene, tmp_path, "what do you see", "pick up the red block", f"/load {odd}",
                 f"/save {tmp_path}/s\u001b]0;x\u0007.yaml", f"/replay {tmp_path}/s\u001b]0;x\u0007.yaml",
                 f"/load {tmp_path}/missing\u202e.json", "typed \u001b[2J \u009b \u0007")
    assert unsafe_characters(text) == []
    assert "\\x1b]0;PWNED\\x07\\x1b[2J" in text  # shown, spelled out
    assert "abc\\u202edef" in text and "o\\x1b[31m\\u202e.json" in text and "missing\\u202e.json" in text


def test_a_string_id_with_escapes_is_refused_with_it_escaped(tmp_path):
    path = tmp_path / "id.json"
    path.write_text(json.dumps({"version": 1, "objects": [{"id": OSC, "kind": "block", "color": "red",
                                                           "position": [0.5, 0.0, 0.02]}]}))
    with pytest.raises(SceneError) as err:
        load_scene(path)
    from chatbot.text_safety import safe_text

    assert unsafe_characters(safe_text(str(err.value))) == []


async def test_the_tui_log_and_map_show_escapes_spelled_out():
    from textual.app import App

    from chatbot.tui.widgets.conversation import ConversationLog
    from chatbot.tui.widgets.scene_panel import ScenePanel

    class Probe(App):
        def compose(self):
            yield ConversationLog()
            yield ScenePanel()

    app = Probe()
    async with app.run_test() as pilot:
        turn = app.query_one(ConversationLog).say("robot", f"label {OSC} and \u202e")
        panel = app.query_one(ScenePanel)
        panel.show(f"map b1 {OSC}\n", held=[1], labels={1: OSC})
        await pilot.pause()
        from textual.widgets import Static

        shown = [turn, *panel.query(Static)]  # the log entry; the panel's picture and notes
        texts = [getattr(w.render(), "plain", None) or str(w.render()) for w in shown]
        assert all(unsafe_characters(t) == [] for t in texts)
        assert "\\x1b]0;PWNED" in texts[0] and any("\\x1b]0;PWNED" in t for t in texts[1:])
