"""Questions about the table: counts, "is there ...?", "what are you holding?"; they move nothing,
and asked during a clarification they leave the question open."""

from __future__ import annotations

import pytest

from tests.chatbot.dialog_support import reply_changing_nothing


@pytest.mark.parametrize("text, says", [
    ("how many red blocks are there?", "Two: the medium red block (1) and the small red block (3)."),
    ("How many blocks do you see", "Four: "),
    ("how many things are on the table", "Six: "),
    ("how many cups are there", "One: the medium green mug (4)."),  # a synonym of the kind
    ("how many bottles are there", "None: I don't see any bottles on the table."),
    ("is there a yellow duck?", "Yes: the medium yellow duck (5)."),
    ("are there any blue mugs", "No, I don't see any blue mugs on the table."),
    ("do you see a green block", "Yes: the medium green block (6)."),
    ("how many shiny", "names none of those"),
    ("what are you holding?", "Nothing: my gripper is empty."),
])
def test_questions_about_the_table_move_nothing(dm, text, says):
    assert says in reply_changing_nothing(dm, text).text


def test_holding_names_what_is_in_the_hand(dm):
    dm.handle("pick up the yellow duck")
    assert dm.handle("what's in your hand").text == "I'm holding the medium yellow duck (5)."


def test_a_question_about_the_table_keeps_the_clarification_open(dm):
    dm.handle("pick up the red block")
    assert dm.state["mode"] == "clarifying"
    reply = dm.handle("how many red blocks are there")
    assert reply.text.startswith("Two: ") and "Do you mean" in reply.text and dm.state["mode"] == "clarifying"
