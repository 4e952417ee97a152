"""Half-finished place commands (found by `python -m chatbot.stress`): "move it to the left of" was
grounded as the object phrase "it to the left of" ("I can't find it to the left of here"), and "put it
on the" grounded "the" as a landmark. Now the destination counts as not said yet, and the dialog asks
where to put the object (chatbot/dialog/intent.py).
"""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.intent import parse_command
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder


@pytest.mark.parametrize("text,target,pronoun", [
    ("move it to the left of", None, "it"), ("put the red block on", "the red block", None),
    ("put it on the", None, "it"), ("set the bowl on top of", "the bowl", None), ("put it in front of", None, "it"),
])
def test_dangling_relation_leaves_no_destination(text, target, pronoun):
    cmd = parse_command(text)
    assert (cmd.kind, cmd.target, cmd.pronoun, cmd.relation, cmd.destination) == ("place", target, pronoun, None, None)


def test_whole_place_commands_still_parse():
    cmd = parse_command("put it on the blue block")
    assert (cmd.pronoun, cmd.relation, cmd.destination) == ("it", "on", "the blue block")


def test_dialog_asks_where():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, grounder="adcg", transcript=False)
    try:
        assert "picked" in [e.TYPE for e in dm.handle("pick up the blue block").events]
        for text in ("move it to the left of", "put it on the"):
            reply = dm.handle(text)
            assert reply.text.startswith("Where should I put the medium blue block (2)?"), reply.text
            assert dm.state["held"] == 2
    finally:
        dm.close()
