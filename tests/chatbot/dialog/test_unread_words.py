"""Never act on a word you ignored: what the grounder could not read is said before the question."""

from pathlib import Path

from chatbot.dialog import DialogManager
from world.scene import load_scene

SCENE = Path(__file__).resolve().parents[2] / "data" / "scenes" / "four_front.json"


def test_an_unknown_modifier_is_named_and_the_robot_asks():
    dm = DialogManager(load_scene(SCENE), grounder="adcg", transcript=False)
    try:
        reply = dm.handle("pick up the striped block")
        assert "I don't know the word 'striped'" in reply.text and reply.text.rstrip().endswith("?")
        assert reply.held is None  # nothing picked on a word it did not read
        assert dm.handle("the red one").held == 1
    finally:
        dm.close()
