"""Moves whose destination only the grounder reads (issue 13, item 7), through the dialog on the real sim
with the shipped ADCG grounder: a distance from a landmark or from the held object, a table corner,
"under" (said, not done), and a destination hidden by remarks ("on its left, with a little gap").
The user stands in front (their left is -y, toward them +x)."""

import math

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.events import Placed
from chatbot.dialog.placement import grounded_move, plain_words
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z))


SCENE = Scene(objects=(block(1, "red", 0.45, -0.10), block(2, "blue", 0.45, 0.05), block(3, "green", 0.60, 0.15),
                       SceneObject(4, "mug", "white", (0.60, -0.15, 0.045))), user="front", name="moves-test")


@pytest.fixture(scope="module")
def shared():
    from grounders.adcg import AdcgGrounder

    dm = DialogManager(SCENE, grounders={"adcg": AdcgGrounder.load()}, grounder="adcg", transcript=False)
    dm.load_models()
    yield dm
    dm.close()


@pytest.fixture
def dm(shared):
    shared.new_scene(SCENE)
    return shared


def placed_at(reply, obj_id):
    spots = [e.position for e in reply.events if isinstance(e, Placed) and e.object == obj_id]
    assert spots, reply.text
    return spots[-1][:2]


def test_a_distance_from_a_landmark(dm):
    reply = dm.handle("move the red block two spaces right of the blue block")
    assert "two spaces right of the blue block" in reply.text
    assert math.dist(placed_at(reply, 1), (0.45, 0.16)) < 0.03  # touching plus 1 cm, then one block width on


def test_a_distance_from_the_held_object(dm):
    dm.handle("pick up the green block")
    reply = dm.handle("slide it one block toward me")
    assert math.dist(placed_at(reply, 3), (0.65, 0.15)) < 0.01


def test_centimetres_and_a_corner(dm):
    assert math.dist(placed_at(dm.handle("put the blue block 5 cm left of the mug"), 2), (0.60, -0.245)) < 0.02
    assert math.dist(placed_at(dm.handle("shift the red block to the front left corner"), 1), (0.70, -0.30)) < 0.03


def test_under_is_refused_and_nothing_moves(dm):
    digest = dm._sim.state_digest()
    reply = dm.handle("put the red block under the mug")
    assert "under" in reply.text and dm._sim.state_digest() == digest


def test_remarks_that_hide_the_side(dm):
    reply = dm.handle("put the red block next to the mug, on its left, with a little gap")
    x, y = placed_at(reply, 1)
    assert y < -0.15 and "left of" in reply.text  # on the mug's left (-y), not on another object


def test_what_the_dialog_reads_itself_stays_its_own():
    assert grounded_move("put the red block on the left side of the table") is None
    assert grounded_move("put it next to the mug") is None
    assert plain_words("Put it next to the mug, on its left.") == "put it left of the mug"
    assert grounded_move("slide it two spaces to the left").steps == 2.0
