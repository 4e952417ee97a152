"""Transcript expectations for plans: `picks` / `places` as ordered lists, and `after:` world facts."""

import json

import pytest

from chatbot.dialog.events import Picked, Placed
from chatbot.dialog.reply import Reply
from chatbot.transcripts.format import TranscriptError, parse_transcript
from chatbot.transcripts.replay import check_after, check_turn
from world.scene import Scene, SceneObject

OBJECTS = [SceneObject(1, "block", "red", (0.5, 0.0, 0.025)), SceneObject(2, "block", "blue", (0.5, 0.0, 0.075)),
           SceneObject(3, "block", "green", (0.5, 0.2, 0.025)), SceneObject(4, "mug", "white", (0.35, 0.0, 0.05))]
SCENE = Scene(objects=tuple(OBJECTS), user="front")
SCENE_LINE = "scene: " + json.dumps(SCENE.to_dict())


def doc(expect: str) -> str:
    return f"version: 1\n{SCENE_LINE}\nturns:\n  - user: hi\n    expect: {expect}\n"


def test_lists_and_after_load():
    t = parse_transcript(doc("{picks: [1, 3], places: [{object: 1, onto: 3}, {object: 3, near: [0.5, 0.1]}], "
                             "after: {rests_on: [[2, 1]], held: null, on_table: [1], moved: [3], unmoved: [4], "
                             "left_of: [[3, 1]], next_to: [[1, 4]]}}"))
    e = t.turns[0].expect
    assert e.picks == (1, 3) and e.places[1] == {"object": 3, "near": [0.5, 0.1]}
    assert e.after == {"rests_on": ((2, 1),), "held": None, "on_table": (1,), "moved": (3,), "unmoved": (4,),
                       "left_of": ((3, 1),), "next_to": ((1, 4),)}


@pytest.mark.parametrize("expect, words", [
    ("{after: {on: [[1, 2]]}}", "quote it"), ("{after: {under: [[1, 2]]}}", "unknown key 'under'"),
    ("{after: {rests_on: [1, 2]}}", "items must be pairs"),
    ("{after: {rests_on: [[1, 1]]}}", "names one object twice"),
    ("{after: {moved: 3}}", "must be a list of object ids"),
    ("{after: {held: blue}}", "'held' (an object id, or null"),
    ("{after: {}}", "is empty"),
    ("{picks: []}", "empty list"),
    ("{places: [{object: 1}]}", "exactly one of 'onto' or 'near'"),
])
def test_bad_after_names_the_line(expect, words):
    with pytest.raises(TranscriptError) as err:
        parse_transcript(doc(expect), "t.yaml")
    assert "t.yaml: line 5" in str(err.value) and words in str(err.value)


def test_after_facts_hold_or_say_why():
    start = {o.id: o.position for o in OBJECTS}
    assert check_after({"rests_on": ((2, 1),), "on_table": (1, 3), "held": None, "unmoved": (1, 2, 3, 4),
                        "next_to": ((1, 4),), "in_front_of": ((1, 4),)}, SCENE, None, start) == []
    # the user in front: +y is their left... whichever way, exactly one of left_of / right_of holds
    one = check_after({"left_of": ((3, 1),)}, SCENE, None, start)
    other = check_after({"right_of": ((3, 1),)}, SCENE, None, start)
    assert len(one) + len(other) == 1
    bad = check_after({"rests_on": ((1, 2),), "on_table": (2,), "held": 3, "moved": (4,)}, SCENE, None, start)
    assert len(bad) == 4 and "resting on object 2" in bad[0] and "empty hand" in bad[2]
    assert "scene does not have" in check_after({"moved": (9,)}, SCENE, None, start)[0]


def test_ordered_picks_and_places():
    reply = Reply(text="", events=(Picked(1), Placed(1, 3, (0.5, 0.2, 0.07)), Picked(2), Placed(2, None, (0.4, 0.1, 0.02))))
    ok = parse_transcript(doc("{picks: [1, 2], places: [{object: 1, onto: 3}, {object: 2, near: [0.4, 0.1]}]}"))
    assert check_turn(ok.turns[0].expect, reply) == []
    wrong = parse_transcript(doc("{picks: [2, 1], places: [{object: 2, near: [0.4, 0.1]}, {object: 1, onto: 3}]}"))
    assert len(check_turn(wrong.turns[0].expect, reply)) == 2
