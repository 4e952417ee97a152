"""A move whose object is clear and whose place is not (Grounding.asks == "destination"): the dialog
asks about the place, naming the landmark words, and moves nothing. Real sim, shipped ADCG grounder;
two blue blocks, so "the blue block" as a landmark does not say which."""

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.events import Placed
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z))


SCENE = Scene(objects=(block(1, "red", 0.45, -0.10), block(2, "blue", 0.45, 0.05), block(3, "green", 0.60, 0.15),
                       block(5, "blue", 0.62, -0.02), SceneObject(4, "mug", "white", (0.60, -0.15, 0.045))),
              user="front", name="destination-asks")


@pytest.fixture(scope="module")
def dm():
    from grounders.adcg import AdcgGrounder

    manager = DialogManager(SCENE, grounders={"adcg": AdcgGrounder.load()}, grounder="adcg", transcript=False)
    manager.load_models()
    yield manager
    manager.close()


@pytest.mark.parametrize("text", ["move the red block two spaces right of the blue block",
                                  "put the red block diagonally behind the blue block",
                                  "set the red block a hand's width from the blue block"])
def test_an_unclear_landmark_is_asked_about_not_the_object(dm, text):
    dm.new_scene(SCENE)
    reply = dm.handle(text)
    assert "'the blue block'" in reply.text and "red" not in reply.text.split("'the blue block'")[0], reply.text
    assert not [e for e in reply.events if isinstance(e, Placed)]
