"""world/outcome.py: the Reason values are the strings callers and transcripts match on, and
`fail()` builds every failed ActionResult the same way."""

from __future__ import annotations

import json

import pytest
import yaml

from world import outcome
from world.outcome import ActionResult, Reason, fail, name
from world.scene import SceneObject

OLD_STRINGS = {  # the reason strings as they were before the enum; transcripts hold them
    "OUT_OF_REACH": "out of reach",
    "TARGET_OCCUPIED": "target occupied",
    "TOO_CLOSE": "too close to another object",
    "GRASP_SLIPPED": "grasp slipped",
    "NOT_GRASPABLE": "object not graspable",
    "NOT_HELD": "not holding that object",
    "HAND_FULL": "already holding an object",
    "NO_SUCH_OBJECT": "no such object",
    "OFF_TABLE": "off the table",
    "NOTHING_TO_UNDO": "nothing to undo",
    "NOT_STACKABLE": "cannot stack on that object",
    "BAD_TARGET": "bad target",
}


def test_reason_values_are_the_old_strings():
    assert {r.name: r.value for r in Reason} == OLD_STRINGS
    for key, text in OLD_STRINGS.items():
        assert getattr(outcome, key) == text == Reason[key]  # the module-level names still compare equal
        assert f"{Reason[key]}" == str(Reason[key]) == text


def test_fail_builds_a_failed_result_with_the_plain_reason_string():
    r = fail("place", 3, Reason.TOO_CLOSE, "cannot place 3 (red block) there", target=(0.5, 0.1, 0.02),
             moved={2: 0.02})
    assert r == ActionResult(ok=False, action="place", object_id=3, reason="too close to another object",
                             message="cannot place 3 (red block) there", target=(0.5, 0.1, 0.02), moved={2: 0.02})
    assert type(r.reason) is str  # not the enum: it goes into transcripts and JSON as the bare string
    assert yaml.safe_dump({"reason": r.reason}) == "reason: too close to another object\n"
    assert json.dumps(r.reason) == '"too close to another object"'


def test_fail_accepts_the_string_value_and_records_only_int_ids():
    r = fail("pick", "7", "out of reach", "no")
    assert r.reason == Reason.OUT_OF_REACH and r.object_id is None and not r.ok


def test_fail_refuses_an_unknown_reason():
    with pytest.raises(ValueError, match="out of raech"):
        fail("pick", 1, "out of raech", "typo")


def test_name_words_an_object():
    obj = SceneObject(id=3, kind="block", color="red", size="medium", position=(0.5, 0.1, 0.02))
    assert name(obj) == "3 (red block)"
