"""Physics faults through the DialogManager on the real sim (issue 7): a pick of an object that cannot be
grasped, a place onto a spot that is already taken, an object knocked off the table. Each is reported
in words, leaves the world as it was (the sim's state digest), and the conversation carries on.
"""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.evaluation.stress.fuzz import is_sentence
from tests.chatbot.dialog_support import ScriptedGrounder
from world.scene import Scene, SceneObject

OBJECTS = (
    SceneObject(1, "block", "red", (0.5, 0.15, 0.025)),
    SceneObject(2, "block", "blue", (0.5, -0.12, 0.025)),
    SceneObject(3, "block", "green", (0.5, -0.12, 0.075)),  # on the blue block: its top is taken
    SceneObject(4, "ball", "purple", (0.42, 0.0, 0.036), size="large"),  # 7.2 cm: wider than a 6 cm hand
    SceneObject(5, "mug", "yellow", (0.62, 0.05, 0.045)),
)
SCENE = Scene(OBJECTS, name="faults")


@pytest.fixture(scope="module")
def shared():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, grounder="adcg", transcript=False)
    dm.load_models()
    yield dm
    dm.close()


@pytest.fixture
def dm(shared):
    shared.new_scene(SCENE)
    return shared


def turn(dm: DialogManager, text: str):
    """The reply, its event types, and whether the world digest changed over the turn."""
    before = dm._sim.state_digest()
    reply = dm.handle(text)
    assert is_sentence(reply.text), reply.text
    return reply, [e.TYPE for e in reply.events], dm._sim.state_digest() != before


def test_pick_of_an_object_too_wide_to_grasp(dm, monkeypatch):
    import world.grasp

    monkeypatch.setattr(world.grasp, "MAX_OPENING", 0.06)  # every kind fits the real 8 cm hand
    reply, kinds, changed = turn(dm, "pick up the purple ball")
    assert "failed" in kinds and "picked" not in kinds
    assert "too wide" in reply.text and "Nothing changed" in reply.text
    assert not changed and dm.state["held"] is None and dm.state["mode"] == "idle"
    monkeypatch.undo()
    reply, kinds, changed = turn(dm, "pick up the red block")  # the dialog carries on
    assert "picked" in kinds and dm.state["held"] == 1 and changed


def test_place_onto_a_taken_spot(dm):
    turn(dm, "pick up the red block")
    reply, kinds, changed = turn(dm, "put it on the blue block")
    assert "failed" in kinds and "placed" not in kinds
    assert "green block" in reply.text and "already on it" in reply.text
    assert not changed and dm.state["held"] == 1  # still in the hand, nothing moved
    reply, kinds, _ = turn(dm, "put it on the green block")  # the top of the stack is free
    assert [e for e in reply.events if e.TYPE == "placed"][-1].onto == 3
    assert dm.state["held"] is None


def _knock_off(dm: DialogManager, object_id: int) -> None:
    """Someone's elbow: the object lands on the floor beside the table, between two turns."""
    sim = dm._sim
    sim.teleport(object_id, [0.6, 0.75, 0.3])
    for _ in range(4):
        sim.step(240)


def test_object_knocked_off_the_table(dm):
    _knock_off(dm, 5)
    reply, kinds, changed = turn(dm, "what do you see")
    seen, _, rest = reply.text.partition(". ")
    assert "yellow mug" not in seen and "blue block" in seen  # not listed as on the table
    assert rest.startswith("The medium yellow mug (5) has fallen off the table") and not changed
    reply, kinds, changed = turn(dm, "pick up the yellow mug")
    assert "failed" in kinds and "off the table" in reply.text and not changed
    reply, kinds, _ = turn(dm, "pick up the red block")  # everything else still works
    assert "picked" in kinds
    turn(dm, "put it down")
    reply, kinds, _ = turn(dm, "reset")
    assert "reset" in kinds and "fallen" not in turn(dm, "what do you see")[0].text
    assert "picked" in turn(dm, "pick up the yellow mug")[1]
