"""A phrase that means several objects where the command takes one ("point at the row", "show me the
stack") is a question among them, and the answer is read as one (chatbot/dialog/finding.py): before,
the robot said "Which one?" and then did not take "the middle one" as the answer. Real ADCG, real sim."""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.events import Asked, Pointed
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z), size="medium")


# a person in front: a red row of three at the back (their left is -y), a green tower of two on their right
TABLE = Scene((block(1, "red", 0.45, -0.16), block(2, "red", 0.45, -0.06), block(3, "red", 0.45, 0.04),
               block(4, "green", 0.62, 0.2), block(5, "green", 0.62, 0.2, 0.075)), user="front", name="plural")


@pytest.fixture(scope="module")
def shared():
    from grounders.adcg import AdcgGrounder

    dm = DialogManager(TABLE, grounders={"adcg": AdcgGrounder.load()}, grounder="adcg", transcript=False)
    dm.load_models()
    yield dm
    dm.close()


@pytest.mark.parametrize("ask, answer, gold", [
    ("point at the row", "the middle one", 2),
    ("show me the row", "the one on my left", 1),
    ("point to the row of red blocks", "the rightmost one", 3),
    ("which is the red row", "the one in the middle", 2),
    ("point at the tower", "the top one", 5),
    ("show me the stack", "the bottom one", 4),
    ("point at the green stack", "the one on top", 5),
    ("show me the line of blocks", "the left one", 1),
])
def test_a_plural_is_asked_about_and_the_answer_read(shared, ask, answer, gold):
    shared.new_scene(TABLE)
    first = shared.handle(ask)
    assert any(isinstance(e, Asked) for e in first.events), first.text
    second = shared.handle(answer)
    assert [e.object for e in second.events if isinstance(e, Pointed)] == [gold], (first.text, second.text)
