"""Counting over a part of the table ("how many cans are on the right side?", chatbot/dialog/scene_questions.py),
on a scene written for these tests, as the person in front sees it (their right is the robot's +y, their near side bigger x)."""

from __future__ import annotations

import pytest

from chatbot.dialog.intent import parse_command
from chatbot.dialog.scene_questions import answer
from world.scene import Scene, SceneObject

TABLE = Scene((
    SceneObject(1, "can", "red", (0.45, 0.22, 0.055)),
    SceneObject(2, "can", "green", (0.62, 0.25, 0.055)),
    SceneObject(3, "can", "blue", (0.55, -0.24, 0.055)),
    SceneObject(4, "block", "red", (0.42, -0.2, 0.025)),
    SceneObject(5, "block", "blue", (0.72, 0.1, 0.025)),
    SceneObject(6, "mug", "white", (0.34, 0.12, 0.045)),
), user="front", name="region-counts")


def ask(text):
    return answer(parse_command(text), TABLE, None, ground=lambda phrase: [])


@pytest.mark.parametrize("text,says", [
    ("how many cans are on the right side", "That's 2"),
    ("how many cans are on the right?", "That's 2"),
    ("how many cans are there on the left side of the table?", "That's 1"),
    ("how many blocks are on the left", "That's 1"),
    ("how many things are at the back?", "white mug"),
    ("how many objects are on the near side", "blue block"),
    ("are there any cans on the left side?", "Yes"),
    ("how many mugs are on the left side now?", "None"),
])
def test_a_part_of_the_table_is_counted(text, says):
    assert says in ask(text)
