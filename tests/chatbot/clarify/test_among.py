"""Answers read among the candidates (among.py), in context (session kinds), and questions that name the difference."""

import numpy as np
import pytest

from chatbot.clarify import Ask, Choose, Clarifier, ClarifyConfig, parse_answer
from chatbot.clarify.among import ground_among
from chatbot.clarify.contrast import contrast
from chatbot.clarify.session import ChooseAll
from chatbot.clarify.template_describer import TemplateGrounder
from world.scene import Scene, SceneObject

# The user stands in front: their left is the robot's -y... as world/frames.py says; the tests
# below only use the user's own words, checked against space.axis_value.
BALLS = Scene((
    SceneObject(1, "ball", "red", (0.45, 0.2, 0.024), "small"),
    SceneObject(2, "ball", "red", (0.6, 0.0, 0.036), "large"),
    SceneObject(3, "ball", "blue", (0.4, -0.15, 0.03), "medium"),
    SceneObject(4, "ball", "green", (0.65, -0.22, 0.03), "medium"),
    SceneObject(5, "bowl", "white", (0.45, 0.0, 0.036), "large"),
    SceneObject(6, "teddy", "brown", (0.66, 0.22, 0.06), "medium"),
), user="left")
IDS = [1, 2, 3, 4]


def chosen(text, ids=IDS, scene=BALLS):
    probs = ground_among(text, ids, scene)
    assert probs is not None, text
    return {i for i, p in zip(ids, probs) if p >= 0.5 * probs.max()}


@pytest.mark.parametrize("text, ids", [
    ("the small one", {1}),
    ("the biggest one", {2}),
    ("the red one", {1, 2}),
    ("the big red one", {2}),
    ("the one nearest to me please", {1}),  # the user stands at the robot's left (+y)
    ("the one furthest away from me", {4}),
    ("the one closest to the teddy", {1}),
    ("the one next to the teddy", {1}),
])
def test_answers_are_read_among_the_candidates(text, ids):
    assert chosen(text) == ids


def test_a_size_none_has_is_read_relatively():
    mugs = Scene((SceneObject(1, "mug", "red", (0.45, 0.1, 0.045), "medium"),
                  SceneObject(2, "mug", "red", (0.6, 0.1, 0.054), "large")))
    assert chosen("the small one", [1, 2], mugs) == {1}  # none is "small": the smaller of them


def test_words_that_say_nothing_here_fall_back():
    assert ground_among("the one with the label", IDS, BALLS) is None
    uniform = ground_among("the ball", IDS, BALLS)
    assert uniform is None or np.allclose(uniform, 0.25)


@pytest.mark.parametrize("text, kind", [
    ("this one", "this"), ("that one", "this"), ("either", "any"), ("any of them", "any"),
    ("whichever", "any"), ("both", "all"), ("all of them", "all"), ("the first one you said", "ordinal"),
    ("The tallest one, please.", "describe"), ("the one nxt to the mug", "describe"),
    ("hmm, the biggest one I suppose", "describe"),
])
def test_context_answer_kinds(text, kind):
    assert parse_answer(text).kind == kind


def reground_for(scene):
    grounder = TemplateGrounder()
    return grounder, (lambda text: grounder.ground(text, scene).probabilities)


@pytest.mark.parametrize("policy", ["pomdp", "heuristic", "generic"])
def test_this_any_ordinal_and_other_under_every_policy(policy):
    two = Scene(BALLS.objects[:2] + BALLS.objects[4:], user="left")
    g2, r2 = reground_for(two)
    s = Clarifier(policy).start({1: 0.5, 2: 0.5}, two, g2, r2)
    first = s.next()
    assert isinstance(first, Ask)
    s.answer("this one")  # a yes to the object asked about
    assert s.next() == Choose(first.object_id)

    grounder, reground = reground_for(BALLS)
    uniform = {i: 0.25 for i in IDS}

    s = Clarifier(policy).start(uniform, BALLS, grounder, reground)
    s.next()
    s.answer("either")
    assert isinstance(s.next(), Choose)

    s = Clarifier(policy).start(uniform, BALLS, grounder, reground)
    first = s.next()
    s.answer("the first one you said")
    assert s.next() == Choose(first.object_id)


def test_the_other_one_is_the_next_by_belief_not_the_one_asked():
    two = Scene(BALLS.objects[:2] + BALLS.objects[4:], user="left")
    grounder, reground = reground_for(two)
    s = Clarifier("pomdp").start({1: 0.6, 2: 0.4}, two, grounder, reground)
    asked = s.next()
    s.answer("no, the other one")
    step = s.next()
    assert isinstance(step, Choose) and step.object_id != asked.object_id


def test_both_is_a_plural_narrowed_by_its_words():
    grounder, reground = reground_for(BALLS)
    s = Clarifier("pomdp").start({i: 0.25 for i in IDS}, BALLS, grounder, reground)
    s.next()
    s.answer("both red ones")
    assert s.next() == ChooseAll((1, 2))


def test_questions_name_the_difference():
    blocks = Scene((SceneObject(1, "block", "red", (0.45, 0.15, 0.02), "small"),
                    SceneObject(2, "block", "blue", (0.45, -0.15, 0.02), "small"),
                    SceneObject(3, "block", "red", (0.6, -0.15, 0.02), "small")))
    one, two, three = blocks.objects
    assert contrast("small blue block", two, [one, three], blocks) == "small blue block"  # already tells it apart
    # every candidate is small: "small" tells nothing, so a position among them is said instead
    worded = contrast("small red block", one, [two, three], blocks)
    assert worded != "small red block" and "small" not in worded


@pytest.mark.parametrize("policy", ["pomdp", "heuristic", "generic"])
def test_a_success_target_acts_only_when_sure(policy):
    grounder, reground = reground_for(BALLS)
    confident = {1: 0.93, 2: 0.07}  # two candidates: no relevance cut (belief.py) renormalises them away
    s = Clarifier(policy, ClarifyConfig(target_success=0.9)).start(confident, BALLS, grounder, reground)
    assert s.next() == Choose(1)  # the belief supports 0.9 already: no question
    s = Clarifier(policy, ClarifyConfig(target_success=0.99)).start(confident, BALLS, grounder, reground)
    assert isinstance(s.next(), Ask)  # short of 0.99: it asks, even where the policy would have picked
