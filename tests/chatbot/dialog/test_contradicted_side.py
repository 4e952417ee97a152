"""A stated side the only fitting object lacks is said and asked about, never acted over: the robot asks
among that object and the rest of its kind ("yes" takes it, "no, the blue one" another), and where it is
the only one of its kind it says so and moves nothing. The scene is written here; the user stands in
front (their left is -y)."""

import pytest

from chatbot.dialog import DialogManager
from world.scene import Scene, SceneObject

OBJECTS = (
    SceneObject(1, "block", "red", (0.52, 0.22, 0.025)),
    SceneObject(2, "block", "blue", (0.50, -0.20, 0.025)),
    SceneObject(3, "block", "green", (0.62, -0.16, 0.025)),
    SceneObject(4, "mug", "white", (0.50, 0.0, 0.045)),
    SceneObject(5, "duck", "yellow", (0.40, 0.22, 0.035)),
)


@pytest.fixture
def dm():
    manager = DialogManager(Scene(OBJECTS, user="front"), grounder="auto", transcript=False)
    yield manager
    manager.close()


def test_the_side_is_said_and_yes_takes_the_object(dm):
    reply = dm.handle("pick up the red block on the left")
    assert reply.held is None and "'on the left'" in reply.text and "right" in reply.text
    assert reply.text.rstrip().endswith("?")
    assert dm.handle("yes").held == 1


def test_a_no_with_a_description_takes_the_other(dm):
    assert dm.handle("grab the red one on my left").held is None
    assert dm.handle("no, the blue one").held == 2


def test_the_only_one_of_its_kind_is_named_and_nothing_moves(dm):
    reply = dm.handle("pick up the yellow duck on the left")
    assert reply.held is None and "the yellow duck" in reply.text
    assert dm.handle("the yellow duck").held == 5
