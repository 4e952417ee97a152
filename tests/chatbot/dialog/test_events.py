"""Events are frozen dataclasses whose `to_dict()` is the plain form transcripts and JSON lines show."""

from __future__ import annotations

import dataclasses

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog import events as ev
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder


def test_to_dict_keeps_the_keys_and_their_order():
    assert list(ev.Placed(2, 6, (0.5, 0.1, 0.8)).to_dict().items()) == [
        ("type", "placed"), ("object", 2), ("onto", 6), ("position", [0.5, 0.1, 0.8])]
    assert ev.Placed(2, None, None).to_dict() == {"type": "placed", "object": 2, "position": None}
    assert list(ev.Failed("pick", 3, "out of reach").to_dict()) == ["type", "action", "object", "reason"]
    assert ev.Failed("undo", None, "no state").to_dict() == {"type": "failed", "action": "undo", "reason": "no state"}
    assert ev.Setting("policy", "generic").to_dict() == {"type": "setting", "policy": "generic"}
    assert ev.Grounded("target", "adcg", "why", (1, 2), True).to_dict()["referents"] == [1, 2]


def test_every_type_string_has_one_class():
    assert len(ev.EVENT_TYPES) == 16 and all(cls.TYPE == name for name, cls in ev.EVENT_TYPES.items())


def test_events_are_frozen_and_name_their_object():
    with pytest.raises(dataclasses.FrozenInstanceError):
        ev.Picked(1).object = 2
    assert ev.about(ev.Asked(4, "generic", "This one?")) == 4 and ev.about(ev.Refused("plural")) is None and ev.about(ev.Undone(1)) is None


def test_a_turn_reports_events_as_classes_and_held_as_an_int():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, grounder="adcg", transcript=False)
    try:
        reply = dm.handle("pick up the blue block")
        assert [type(e) for e in reply.events] == [ev.Grounded, ev.Picked]
        assert reply.held == reply.events[-1].object == dm.state["held"]
        assert dm.handle("put it down").held is None
    finally:
        dm.close()
