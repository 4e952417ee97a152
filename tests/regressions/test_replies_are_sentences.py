"""Every reply is a sentence (found by `python -m chatbot.stress`): the reply to an answer the dialog
could not read ended with a bare parenthesis, "Do you mean the brown ball? (yes, no, describe it,
or 'cancel')", in about one turn in ten of the fuzz while a question was open (chatbot/dialog/asking.py).
"""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.evaluation.stress.fuzz import is_sentence
from chatbot.evaluation.stress.utterances import utterances
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder


@pytest.fixture(scope="module")
def dm():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, grounder="adcg", transcript=False)
    yield dm
    dm.close()


def test_unreadable_answer_gets_a_sentence(dm):
    dm.new_scene(SCENE)
    question = dm.handle("pick up the red block")  # two red blocks: a question
    assert any(e.TYPE == "asked" for e in question.events)
    reply = dm.handle("blorp zzzt")
    assert any(e.TYPE == "unclear_answer" for e in reply.events)
    assert is_sentence(reply.text), reply.text
    assert "cancel" in reply.text and dm.state["mode"] == "clarifying"


def test_fuzzed_answers_while_asking_get_sentences(dm):
    dm.new_scene(SCENE)
    for i, (_kind, text) in enumerate(utterances(seed=5, n=60)):
        if i % 6 == 0:
            dm.handle("pick up the red block")  # keep a question open for most of the noise
        reply = dm.handle(text)
        assert is_sentence(reply.text), (text, reply.text)


@pytest.mark.parametrize("text,ok", [("Done.", True), ("Really?", True), ("Stop!", True), ("", False),
                                     ("   ", False), ("Do you mean it? (yes or no)", False), ("a list:", False)])
def test_sentence_check_itself(text, ok):
    assert is_sentence(text) is ok
