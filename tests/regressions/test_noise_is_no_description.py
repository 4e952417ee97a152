"""A line of noise was read as a corrective description (found by `python -m chatbot.stress`): while
"Do you mean ...?" was open, 'bX7iY+w|DG`:O fFXtN}L#)!,m(/h$/ P%NL`<&*yi;PzTiO[1nj@j=5#<c' counted
as a description because one token was a digit, the noise was re-grounded, and the robot pointed
at an object nobody had described (chatbot/clarify/answers.py).
"""

from __future__ import annotations

import pytest

from chatbot.clarify.answers import parse_answer
from chatbot.dialog import DialogManager
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder

NOISE = "bX7iY+w|DG`:O fFXtN}L#)!,m(/h$/ P%NL`<&*yi;PzTiO[1nj@j=5#<c"


@pytest.mark.parametrize("text", [NOISE, "qq 3 zz", "x 1 y 2 w", "no, zork 9 blat flimp"])
def test_noise_with_a_digit_is_not_a_description(text):
    assert parse_answer(text).kind in ("unknown", "no")


@pytest.mark.parametrize("text,kind,description", [
    ("no, the red one", "correct", "the red one"), ("the big red block on the left", "describe", None),
    ("the 7", "describe", "the 7"), ("no, the one with the adidas logo", "correct", None),
])
def test_real_descriptions_still_count(text, kind, description):
    answer = parse_answer(text, extra_words={"adidas"})
    assert answer.kind == kind and answer.description
    assert description is None or answer.description == description


def test_noise_while_asking_moves_nothing():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, grounder="adcg", transcript=False)
    try:
        assert any(e.TYPE == "asked" for e in dm.handle("point at the red block").events)
        reply = dm.handle(NOISE)
        kinds = [e.TYPE for e in reply.events]
        assert "unclear_answer" in kinds and "pointed" not in kinds and dm.state["mode"] == "clarifying"
    finally:
        dm.close()
