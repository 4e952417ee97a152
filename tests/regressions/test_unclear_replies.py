"""Replies that quoted nothing or blamed the wrong word (found by `python -m chatbot.stress`):

- "hello", "please", "thanks", "ok": the courtesy words are stripped, and the reply was
  "I didn't understand ''." (chatbot/dialog/handlers.py);
- "pick up the", "point at the", "pick up the 🐍": ADCG said "I don't know the words 'the'",
  though 'the' is a word it knows; the phrase just names nothing (grounders/adcg/grounder.py).
"""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.evaluation.stress.fuzz import unclear
from grounders.adcg import AdcgGrounder
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder


@pytest.fixture(scope="module")
def dm():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, grounder="adcg", transcript=False)
    yield dm
    dm.close()


@pytest.mark.parametrize("text", ["hello", "please", "thanks", "ok", "hey robot, please"])
def test_courtesies_alone_get_a_prompt_not_an_empty_quote(dm, text):
    reply = dm.handle(text)
    assert "''" not in reply.text and not unclear(reply.text)
    assert "tell me what to do" in reply.text and "pick up the red block" in reply.text


@pytest.mark.parametrize("phrase", ["the", "a", "the 🐍"])
def test_function_words_alone_are_not_called_unknown(phrase):
    g = AdcgGrounder.load().ground(phrase, SCENE)
    assert not g.referents and "don't know" not in g.reason
    assert "object, a colour or a place" in g.reason


def test_really_unknown_words_are_named():
    g = AdcgGrounder.load().ground("the flibbertigibbet", SCENE)
    assert "flibbertigibbet" in g.reason


@pytest.mark.parametrize("text,bad", [("I didn't understand ''.", True), ("It's the 'red' one.", False),
                                      ("Say 'yes'.", False), ("Quote: '' then", True),
                                      ("I didn't understand ''[juw'.", False), ("understand 'x-=''. Try", False),
                                      ("I didn't understand '')s7'.", False)])
def test_unclear_detector(text, bad):
    assert unclear(text) is bad
