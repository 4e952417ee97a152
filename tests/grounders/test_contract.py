"""The grounder seam: each grounder states its vocabulary, a grounder that breaks says so
(logged, raised as GroundingFailed) instead of answering "nothing found", the registry holds
the names. (Import circles, private access and `__all__`: tests/test_architecture.py.)"""

import logging

import pytest

from grounders import ADCG, GROUNDERS, NEURAL, lexicon
from grounders.base import Grounder, GrounderError, GroundingFailed
from world.scene import Scene, SceneObject

SCENE = Scene((SceneObject(1, "mug", "red", (0.5, 0.1, 0.045)), SceneObject(2, "block", "blue", (0.5, -0.1, 0.025))),
              user="front")


@pytest.fixture(scope="module", params=[ADCG, NEURAL])
def built(request) -> Grounder:
    return GROUNDERS[request.param]()


def test_registry_names_are_the_grounders_own(built):
    assert set(GROUNDERS) == {ADCG, NEURAL}
    assert built.name in GROUNDERS and isinstance(built, Grounder)


def test_vocabulary_is_lower_case_words_without_markers(built):
    words = built.vocabulary()
    assert isinstance(words, frozenset) and {"red", "mug", "block"} <= words
    assert all(w == w.lower() and not w.startswith("<") and " " not in w for w in words)


def test_adcg_vocabulary_is_its_lexicon_and_neural_its_networks():
    adcg = GROUNDERS[ADCG]()
    assert adcg.vocabulary() == lexicon.symbol_vocabulary()
    assert {"cube", "left", "between", "point", "at"} <= adcg.vocabulary()  # "point_at" is split
    neural = GROUNDERS[NEURAL]()
    assert neural.vocabulary() == {w for w in neural.model.vocab.words if not w.startswith("<")}


def test_a_grounder_that_breaks_is_logged_and_raised_not_nothing_found(built, caplog, monkeypatch):
    def broken(*args, **kwargs):
        raise ZeroDivisionError("scripted fault")

    monkeypatch.setattr(built, "_ground", broken)
    with caplog.at_level(logging.ERROR, logger=f"grounders.{built.name}"):
        with pytest.raises(GroundingFailed, match=f"the {built.name} grounder failed on 'the red mug'.*scripted fault") \
                as info:
            built.ground("the red mug", SCENE)
    assert isinstance(info.value, GrounderError) and info.value.grounder == built.name
    assert info.value.text == "the red mug"
    assert any(r.exc_info and r.exc_info[0] is ZeroDivisionError for r in caplog.records)


def test_bad_input_still_comes_back_with_a_reason(built):
    grounding = built.ground("", SCENE)
    assert grounding.reason and not grounding.referents
