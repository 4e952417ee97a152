"""Counts and existence over a containment denied: "how many balls are still outside the bowl?",
"is there a block that isn't in the tower?" (chatbot/dialog/scene_questions.py `_OUTSIDE`): those of
the objects named that are not in it (nor on what is in it), answered in words, moving nothing."""

from __future__ import annotations

import pytest

from tests.chatbot.dialog_support import reply_changing_nothing
from world.scene import scene_from_dict

BALLS = scene_from_dict({"version": 1, "user": "left", "objects": [
    {"id": 1, "kind": "bowl", "color": "blue", "size": "large", "position": [0.5, 0.0, 0.0]},
    {"id": 2, "kind": "ball", "color": "red", "size": "small", "position": [0.5, 0.03, 0.0]},
    {"id": 3, "kind": "ball", "color": "green", "size": "small", "position": [0.5, -0.03, 0.0]},
    {"id": 4, "kind": "ball", "color": "yellow", "size": "small", "position": [0.66, 0.22, 0.0]},
    {"id": 5, "kind": "ball", "color": "white", "size": "small", "position": [0.38, -0.22, 0.0]},
    {"id": 6, "kind": "ball", "color": "red", "size": "small", "position": [0.62, -0.2, 0.0]},
    {"id": 7, "kind": "mug", "color": "white", "position": [0.4, 0.22, 0.0]},
]})


@pytest.fixture
def balls_dm(shared_dm):
    shared_dm.new_scene(BALLS)
    return shared_dm


@pytest.mark.parametrize("text, says", [
    ("how many balls are outside the bowl?", "That's 3."),
    ("How many balls aren't in the bowl", "That's 3."),
    ("how many balls stay out of the bowl", "That's 3."),
    ("how many balls are still outside of the blue bowl?", "That's 3."),
    ("how many balls remain outside the bowl now", "That's 3."),
    ("how many balls is not inside the bowl", "That's 3."),
    ("how many red balls are not in the bowl?", "That's 1."),
    ("how many things are outside the bowl", "That's 4."),
    ("is there a green ball outside the bowl?", "No"),
    ("is there a yellow ball out of the bowl", "Yes"),
])
def test_what_is_not_in_the_bowl_is_counted(balls_dm, text, says):
    reply = reply_changing_nothing(balls_dm, text)
    assert says in reply.text, reply.text
    assert "blue bowl" not in reply.text.split(":", 1)[-1] or "outside" in reply.text


def test_what_is_in_the_bowl_is_still_counted_as_before(balls_dm):
    assert "That's 2." in reply_changing_nothing(balls_dm, "how many balls are in the bowl?").text
