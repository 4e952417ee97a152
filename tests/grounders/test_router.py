"""Router: the auto rules, forced grounders, confidence when both are asked, unavailable grounders."""

import pytest

from grounders.base import GrounderError, Grounding
from grounders.router import Router, rule_for
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder
from world.scene import Scene, SceneObject

BLOCKS = Scene((SceneObject(1, "block", "red", (0.5, 0.1, 0.025)), SceneObject(2, "block", "blue", (0.5, -0.1, 0.025))))


@pytest.mark.parametrize("text, scene, want, why", [
    ("the middle block in the row", SCENE, "adcg", "structure word 'row'"),
    ("the two blocks on the left", SCENE, "adcg", "count word 'two'"),
    ("the 3 blocks", SCENE, "adcg", "count word '3'"),
    ("the second mug from the left", SCENE, "adcg", "ordinal word 'second'"),
    ("the red one", BLOCKS, "adcg", "a scene of blocks only"),
    ("the rubber duck", SCENE, "neural", "open-vocabulary word 'rubber'"),
    ("the shiny striped duck", SCENE, "neural", "open-vocabulary words 'shiny', 'striped'"),
    ("the green mug", SCENE, None, "no rule applies"),
])
def test_auto_rules(text, scene, want, why):
    assert rule_for(text, scene) == (want, why)


@pytest.mark.parametrize("text", [
    "the block just after the gap",
    "grab the stray cube beside the mug",
    "the lone block, the one off to the side",
    "the two that are touching - take the left one",
    "take the block on the second tier",
    "the penultimate cube",
    "the top level of the blocks",
    "the solitary block by the mug",
    "the cubes stacked up, the highest",
])
def test_what_only_a_structure_has_goes_to_adcg_on_a_mixed_table(text):
    # a gap, a loner, touching blocks, a level: ADCG's symbols, never a caption scorer's open vocabulary
    assert rule_for(text, SCENE)[0] == "adcg", rule_for(text, SCENE)


def test_rules_match_words_not_substrings():
    # "rowing" holds "row", "metal" holds "me": neither is a structure word here.
    assert rule_for("the rowing duck", SCENE)[0] == "neural"


def test_forced_grounder_is_used_for_everything():
    adcg, neural = ScriptedGrounder("adcg"), ScriptedGrounder("neural")
    route = Router("neural", {"adcg": adcg, "neural": neural}).route("the middle block in the row", SCENE)
    assert route.grounder == "neural" and "chosen for this conversation" in route.reason and not adcg.calls


def test_both_asked_confidence_decides():
    router = Router("auto", {"adcg": ScriptedGrounder("adcg", 0.6), "neural": ScriptedGrounder("neural", 0.8)})
    route = router.route("the green mug", SCENE)
    assert route.grounder == "neural" and route.reason == "both asked: neural 0.80 vs adcg 0.60"
    assert route.considered == {"adcg": 0.6, "neural": 0.8}


def test_confidences_a_hair_apart_are_a_tie_that_goes_to_adcg():
    router = Router("auto", {"adcg": ScriptedGrounder("adcg", 0.997), "neural": ScriptedGrounder("neural", 1.0)})
    assert router.route("the green mug", SCENE).grounder == "adcg"
    router = Router("auto", {"adcg": ScriptedGrounder("adcg", 0.96), "neural": ScriptedGrounder("neural", 1.0)})
    assert router.route("the green mug", SCENE).grounder == "neural"


def test_a_grounder_that_finds_nothing_yields_to_the_other():
    class Blind(ScriptedGrounder):
        def ground(self, text, scene):
            return super().ground("nothing", scene)

    router = Router("auto", {"adcg": ScriptedGrounder("adcg"), "neural": Blind("neural")})
    route = router.route("the green shiny mug", SCENE)
    assert route.grounder == "adcg" and "neural found nothing" in route.reason


def test_unavailable_grounder_is_skipped_with_the_reason():
    def missing():
        raise GrounderError("weights missing; run python -m grounders.neural.train")

    router = Router("auto", {"adcg": ScriptedGrounder("adcg"), "neural": missing})
    route = router.route("the rubber duck", SCENE)
    assert route.grounder == "adcg" and "weights missing" in route.reason
    assert "neural" in router.unavailable
    assert Router("neural", {"neural": missing}).route("the duck", SCENE) is None


def test_unknown_mode_is_refused():
    with pytest.raises(ValueError, match="choose one of auto, adcg, neural"):
        Router("magic", {})


def test_an_unsure_rule_choice_is_checked_against_the_other():
    router = Router("auto", {"adcg": ScriptedGrounder("adcg", 0.9), "neural": ScriptedGrounder("neural", 0.3)})
    route = router.route("the rubber duck", SCENE)
    assert route.grounder == "adcg" and "unsure (0.30): adcg 0.90 decided" in route.reason
    sure = Router("auto", {"adcg": ScriptedGrounder("adcg", 0.4), "neural": ScriptedGrounder("neural", 0.8)})
    assert sure.route("the rubber duck", SCENE).grounder == "neural"


class Certain:
    """A pixel grounder that is sure of the first object of the kind, whatever the words."""

    name = "neural"

    def ground(self, text, scene):
        from grounders.base import Grounding

        mug = min(o.id for o in scene.objects if o.kind == "mug")
        return Grounding(text, "neural", referents=(mug,), probabilities={mug: 1.0}, confidence=1.0)

    def vocabulary(self):
        return frozenset()

    def describe(self, obj, scene):
        return "the mug"

    def describe_relation(self, obj, other, scene):
        return "the mug on the table"


def test_certainty_about_one_of_several_alike_objects_yields_to_asking():
    scene = Scene(objects=(SceneObject(1, "mug", "red", (0.45, 0.2, 0.045)),
                           SceneObject(2, "mug", "blue", (0.45, -0.2, 0.045)),
                           SceneObject(3, "duck", "yellow", (0.6, 0.0, 0.035))))
    router = Router("auto", {"adcg": ScriptedGrounder("adcg", 0.2), "neural": Certain()})
    route = router.route("the mug", scene)
    assert route.grounder == "adcg" and route.grounding.ambiguous
    assert "2 objects that fit alike" in route.reason


def test_adcgs_reasoned_nothing_for_a_structure_stands():
    """"the row of five" with no such row: ADCG's "nothing forms a row of five" is the answer, not the
    neural grounder's best guess (it has no rows or counts)."""
    class NoRow(ScriptedGrounder):
        def ground(self, text, scene):
            return Grounding(text, self.name, reason="nothing on the table forms a row of five")

    router = Router("auto", {"adcg": NoRow("adcg"), "neural": ScriptedGrounder("neural")})
    route = router.route("the duck in the row of five", SCENE)
    assert route.grounder == "adcg" and not route.grounding.referents and "row of five" in route.grounding.reason
    route = router.route("the green mug", SCENE)  # outside rule 1 the other grounder's answer counts
    assert route.grounder == "neural" and route.grounding.referents


class _Raising(ScriptedGrounder):
    """A grounder that fails the way grounders report a fault: GrounderError, after logging."""

    def ground(self, text, scene):
        self.calls.append(text)
        raise GrounderError("factor graph exploded")


def test_a_grounder_that_raises_is_a_failure_not_nothing_found(caplog):
    from grounders.base import GroundingFailed

    broken, other = _Raising(), ScriptedGrounder("neural")
    router = Router("auto", {"adcg": broken, "neural": other})
    with pytest.raises(GroundingFailed) as info:
        router.route("the middle block in the row", SCENE)  # rule 1: adcg, which raises
    assert info.value.grounder == "adcg" and "factor graph exploded" in str(info.value)
    assert len(broken.calls) == 1 and other.calls == []  # the failure was not passed to the other grounder
    logged = [r for r in caplog.records if r.name == "grounders.adcg"]
    assert logged and logged[0].exc_info is not None  # logged with its traceback, by the grounder's name


def test_the_dialog_says_the_grounder_failed_and_moves_nothing():
    from chatbot.dialog import DialogManager
    from chatbot.dialog.events import Failed

    dm = DialogManager(SCENE, grounders={"adcg": _Raising()}, grounder="adcg", transcript=False)
    try:
        before = dm.state
        reply = dm.handle("pick up the blue block")
        assert "adcg grounder failed" in reply.text and "factor graph exploded" in reply.text
        assert Failed("ground", None, "grounder failed") in reply.events and reply.held is None
        assert dm.state["mode"] == before["mode"] == "idle"
    finally:
        dm.close()


class _Fixed:
    """A grounder that answers every text with one grounding."""

    def __init__(self, name, **kw):
        self.name, self.kw, self.calls = name, kw, 0

    def ground(self, text, scene):
        self.calls += 1
        return Grounding(text=text, grounder=self.name, **self.kw)

    def vocabulary(self):
        return frozenset()


_LEFT = {"position": [0.5, 0.3, 0.0]}


@pytest.mark.parametrize("neural_place, adcg_kw, takes_adcg", [
    ((None, None), {"referents": (1,), "destination": _LEFT, "relation": "left of"}, True),  # neural found no place
    (({"position": [0.2, 0.0, 0.0]}, "left of"), {"referents": (1,), "destination": _LEFT, "relation": "left of"}, True),
    (({"position": [0.2, 0.0, 0.0]}, "left of"), {"referents": (1,), "destination": _LEFT, "relation": "at the left"}, False),
    ((None, None), {"referents": (2,), "destination": _LEFT, "relation": "left of"}, False),  # another object
    ((None, None), {"referents": (1,), "destination": _LEFT, "ambiguous": True}, False),  # ADCG unsure
    ((None, None), {"referents": (1,)}, False),
])
def test_a_move_the_neural_grounder_takes_gets_adcgs_place_where_they_agree(neural_place, adcg_kw, takes_adcg):
    dest, rel = neural_place
    neural = _Fixed("neural", referents=(1,), confidence=0.9, action="place", destination=dest, relation=rel)
    router = Router("auto", {"adcg": _Fixed("adcg", action="place", confidence=0.4, **adcg_kw), "neural": neural})
    route = router.route("put the green mug left of the bowl", SCENE)
    assert route.grounder == "neural" and route.grounding.referents == (1,)
    assert route.grounding.destination == (adcg_kw["destination"] if takes_adcg else dest)


def test_a_move_verb_the_neural_grounder_did_not_read_is_adcgs_move():
    neural = _Fixed("neural", referents=(1,), confidence=0.9)  # "scoot the mug ...": no action, no place
    adcg = _Fixed("adcg", referents=(1,), confidence=0.4, action="place", destination=_LEFT, relation="left of")
    route = Router("auto", {"adcg": adcg, "neural": neural}).route("scoot the green mug left of the bowl", SCENE)
    assert route.grounding.action == "place" and route.grounding.destination == _LEFT


@pytest.mark.parametrize("text, adcg_relation, takes_adcg", [
    ("put the green mug in the gap between the bowl and the can", "between", True),  # two landmarks: only ADCG reads both
    ("put the green mug on the bowl's left", "left of", True),  # a side said as a noun
    ("put the green mug on the far side of the bowl", "behind", True),
    ("put the green mug on the bowl", "next to", False),  # they read different places: the neural one stands
])
def test_adcgs_reading_of_two_landmarks_or_a_side_noun_beats_a_neural_place(text, adcg_relation, takes_adcg):
    neural = _Fixed("neural", referents=(1,), confidence=0.9, action="place", destination={"object": 2}, relation="in")
    router = Router("auto", {"adcg": _Fixed("adcg", action="place", confidence=0.4, referents=(1,), destination=_LEFT,
                                            relation=adcg_relation), "neural": neural})
    route = router.route(text, SCENE)
    assert route.grounding.destination == (_LEFT if takes_adcg else {"object": 2})


def _fixed_router(adcg: dict, neural: dict):
    from tests.grounders.fixed import OBJECTS, FixedGrounder
    from world.scene import Scene, SceneObject

    scene = Scene(objects=tuple(SceneObject(o["id"], o["kind"], o["color"], tuple(o["position"])) for o in OBJECTS),
                  user="front")
    text = "the top block of the short tower"  # a structure word: rule 1 chooses adcg
    router = Router("auto", {"adcg": FixedGrounder("adcg", {text: adcg}), "neural": FixedGrounder("neural", {text: neural})})
    return router.route(text, scene)


@pytest.mark.parametrize("neural_ambiguous, winner", [(True, "adcg"), (False, "neural")])
def test_an_answer_that_would_ask_never_overrules_one_that_would_ask_too(neural_ambiguous, winner):
    """ADCG, chosen by a structure word, is unsure and asks; the neural grounder, more confident but
    asking too, does not take over (its object is not one ADCG's symbols read); a sure one still does."""
    route = _fixed_router({"referents": (1,), "ambiguous": True, "confidence": 0.2},
                          {"referents": (2,), "ambiguous": neural_ambiguous, "confidence": 0.4})
    assert route.grounder == winner, route.reason


class _Answers:
    """A grounder that always answers `ids` with `confidence`, its candidates `probabilities`."""

    def __init__(self, name, ids, confidence, probabilities=None, ambiguous=False):
        self.name, self.ids, self.confidence = name, tuple(ids), confidence
        self.probabilities = probabilities if probabilities is not None else {i: 1.0 for i in ids}
        self.ambiguous = ambiguous

    def ground(self, text, scene):
        return Grounding(text, self.name, referents=self.ids, probabilities=self.probabilities,
                         confidence=self.confidence, ambiguous=self.ambiguous)

    def vocabulary(self):
        return frozenset()

    def describe(self, obj, scene):
        return "the block"

    def describe_relation(self, obj, other, scene):
        return "the block"


@pytest.mark.parametrize("text", ["the middle block of the crooked row", "the second one from the top of the stack",
                                  "the block after the gap", "the one of the three that sticks out"])
def test_an_unsure_structure_reading_is_overruled_only_from_inside_it(text):
    # ADCG unsure of its member of the row (1, 2, 3 its candidates): a caption scorer, which has no rows,
    # may not take block 4 outside it; it may still pick another candidate
    adcg = _Answers("adcg", [2], 0.3, {1: 0.2, 2: 0.5, 3: 0.3})
    outside = Router("auto", {"adcg": adcg, "neural": _Answers("neural", [4], 0.9)}).route(text, BLOCKS)
    assert outside.grounder == "adcg" and outside.grounding.referents == (2,)
    inside = Router("auto", {"adcg": adcg, "neural": _Answers("neural", [3], 0.9)}).route(text, BLOCKS)
    assert inside.grounder == "neural" and inside.grounding.referents == (3,)
