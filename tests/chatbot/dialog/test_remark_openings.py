"""A reply that opens on "is" or "it's" but asks nothing ("it's fine, put the duck back"): the remark
goes and the rest decides whether it is a question (chatbot/dialog/scene_questions.py `is_question`),
so the command after it runs; a question after the remark is still a question."""

from __future__ import annotations

import math

import pytest

from chatbot.dialog.scene_questions import is_question


@pytest.mark.parametrize("text", [
    "it's ok, put the duck back",
    "that's fine. the duck - put it back",
    "is fine, put the duck back where it was",
    "is alright. now put the duck back",
    "it is okay, put the duck back in its place",
    "thats fine, put the duck back",
    "is ok then. the duck back where it was please",
    "it's all right: put the yellow duck back",
])
def test_the_command_after_the_remark_runs(dm, text):
    start = dm.scene.by_id(5).position
    first = dm.handle("put the duck next to the green mug")
    assert "next to" in first.text, first.text
    assert not is_question(text)
    reply = dm.handle(text)
    assert "back where it was" in reply.text, reply.text
    assert math.dist(dm.scene.by_id(5).position[:2], start[:2]) < 0.01


@pytest.mark.parametrize("text", ["is the duck in the bowl?", "is it ok to move the mug?", "is there a duck?",
                                  "it's ok, what is on the red block?", "is that fine with you, the mug?",
                                  "are the blocks red?"])
def test_questions_stay_questions(text):
    assert is_question(text)
