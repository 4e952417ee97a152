"""Instructions people actually type: a bare description means "pick it up", a kind or colour that is
not on the table is said so (never swapped for another kind), and a new request during a question
replaces the question. Real sim, scripted grounder (tests/chatbot/dialog_support.py)."""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.events import Picked
from grounders.base import Grounding
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder


class WrongKindGrounder(ScriptedGrounder):
    """Always sure it is the yellow duck, whatever was said (a grounder that misreads the kind)."""

    def ground(self, text, scene):
        return Grounding(text, self.name, referents=(5,), probabilities={5: 0.9, 1: 0.1}, confidence=0.95)


def events(reply, kind):
    return [e for e in reply.events if e.TYPE == kind]


@pytest.mark.parametrize("text", ["the yellow duck", "yellow duck", "the duck please"])
def test_a_bare_description_is_picked(dm, text):
    reply = dm.handle(text)
    assert events(reply, "picked") and dm.state["held"] == 5, reply.text


def test_a_bare_verb_asks_which_object(dm):
    reply = dm.handle("grab")
    assert events(reply, "refused")[0].reason == "no object named" and "Which object?" in reply.text


def test_a_kind_not_on_the_table_is_named_not_swapped(dm):
    reply = dm.handle("pick up the bottle next to the duck")
    assert events(reply, "refused")[0].reason == "kind not on the table"
    assert "I don't see a bottle" in reply.text and dm.state["held"] is None
    reply = dm.handle("put the duck next to the bottle")  # the landmark's kind counts too
    assert "I don't see a bottle" in reply.text and dm.state["held"] is None


def test_a_colour_no_object_of_that_kind_has_is_said_and_asked(dm):
    reply = dm.handle("pick up the purple block")
    asked = events(reply, "asked")
    assert reply.text.startswith("I don't see a purple block on the table.") and asked
    assert dm.scene.by_id(asked[0].object).kind == "block" and dm.state["mode"] == "clarifying"
    reply = dm.handle("pick up the red mug")  # only one mug: named, not picked
    assert "the only mug is the medium green mug (4)" in reply.text and dm.state["held"] is None


def test_a_grounder_answer_of_another_kind_is_not_taken():
    dm = DialogManager(SCENE, grounders={"adcg": WrongKindGrounder("adcg")}, grounder="adcg", transcript=False)
    try:
        dm.load_models()
        reply = dm.handle("pick up the mug")
        assert events(reply, "picked") and dm.state["held"] == 4, reply.text  # the only mug, not the duck
    finally:
        dm.close()


def test_a_new_request_during_a_question_replaces_it(dm):
    assert events(dm.handle("pick up the red block"), "asked")  # two red blocks
    reply = dm.handle("grab")  # no new instruction: the question stays
    assert dm.state["mode"] == "clarifying" and "Do you mean" in reply.text
    reply = dm.handle("no, the duck")
    assert reply.text.startswith("OK, leaving that question.") and dm.state["held"] == 5


@pytest.mark.parametrize("text", ["the red one", "the robot", "the left"])
def test_a_phrase_that_names_no_kind_asks_what_to_do(dm, text):
    reply = dm.handle(text)
    assert events(reply, "refused")[0].reason == "no verb" and dm.state["held"] is None


def test_kind_synonyms_the_grounders_know_name_the_kind():
    from chatbot.clarify.claims import read_claims

    assert read_claims("the orange sphere").head.kinds == {"ball"}
    assert read_claims("the brown stuffed animal").head.kinds == {"teddy"}


class StructureGrounder(ScriptedGrounder):
    """Grounds anything to a group of three blocks, unsure which group (as ADCG does for "the group")."""

    def ground(self, text, scene):
        return Grounding(text, self.name, referents=(1, 2, 3), probabilities={1: 0.3, 2: 0.3, 3: 0.3},
                         ambiguous=True, confidence=0.4)


def test_a_structure_is_several_objects_even_when_the_grounder_is_unsure():
    # several objects where the command takes one: said, then asked about among them (nothing picked yet)
    dm = DialogManager(SCENE, grounders={"adcg": StructureGrounder()}, grounder="adcg", transcript=False)
    try:
        reply = dm.handle("pick up the group")
        assert "means 3 objects" in reply.text and dm.state["mode"] == "clarifying", reply.text
        assert dm.state.get("held") is None and not any(isinstance(e, Picked) for e in reply.events), reply.text
    finally:
        dm.close()
