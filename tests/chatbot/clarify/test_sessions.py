"""Sessions: each policy's first question on a fixed scene, belief updates, and the odd answers."""

import pytest

from chatbot.clarify import Ask, Choose, Clarifier, GiveUp
from world.scene import Scene, SceneObject


def start(policy, mugs, template, reground, candidates):
    return Clarifier(policy).start(candidates, mugs, template, reground)


def test_generic_points_and_asks_this_one(mugs, template, reground, uniform):
    step = start("generic", mugs, template, reground, uniform).next()
    assert step == Ask("Do you mean this one?", 1, "generic", pointing=True)


def test_heuristic_asks_relational_when_self_description_is_not_informative(mugs, template, reground, uniform):
    # "the blue mug" vs "the blue mug" and "the red mug": mean METEOR 0.66 >= 0.5 -> relational
    step = start("heuristic", mugs, template, reground, uniform).next()
    assert step == Ask("Do you mean the blue mug on the right?", 1, "relational", pointing=True)


def test_heuristic_asks_self_when_informative(mugs, template, reground):
    step = start("heuristic", mugs, template, reground, {3: 0.5, 1: 0.25, 2: 0.25}).next()
    assert step == Ask("Do you mean the red mug?", 3, "self", pointing=True)


def test_pomdp_asks_a_question_that_splits_the_two_blue_mugs(mugs, template, reground, uniform):
    session = start("pomdp", mugs, template, reground, uniform)
    step = session.next()
    assert isinstance(step, Ask) and not step.pointing
    assert step.text != "Do you mean the blue mug?"  # the useless question, with two blue mugs
    # a question about one of the blue mugs names what tells it from the other (contrast.py)
    assert step.object_id == 3 or step.kind == "relational" or "right" in step.text or "left" in step.text


def test_pomdp_picks_when_confident(mugs, template, reground):
    assert start("pomdp", mugs, template, reground, {1: 0.98, 2: 0.01, 3: 0.01}).next() == Choose(1)


@pytest.mark.parametrize("policy", ["heuristic", "pomdp"])
def test_yes_picks_the_asked_object(policy, mugs, template, reground, uniform):
    session = start(policy, mugs, template, reground, uniform)
    asked = session.next()
    assert session.answer("yes").kind == "yes"
    assert session.next() == Choose(asked.object_id)
    assert session.done and session.n_questions == 1


def test_pomdp_no_lowers_the_asked_object(mugs, template, reground, uniform):
    session = start("pomdp", mugs, template, reground, uniform)
    asked = session.next()
    session.answer("no")
    assert session.belief[asked.object_id] < 0.05
    assert sum(session.belief.values()) == pytest.approx(1.0)


@pytest.mark.parametrize("policy", ["heuristic", "pomdp"])
def test_correction_regrounds_the_description(policy, mugs, template, reground, uniform):
    session = start(policy, mugs, template, reground, uniform)
    assert session.next().object_id != 2
    assert session.answer("no, the blue one on the left").kind == "correct"
    assert max(session.belief, key=session.belief.get) == 2
    assert session.next() == Choose(2)


@pytest.mark.parametrize("policy", ["heuristic", "pomdp"])
def test_a_bare_description_answers_by_what_it_means(policy, mugs, template, reground):
    # "Do you mean the red mug?" -> "the red one" is a yes; "Do you mean the blue mug?" -> "the red
    # one" a no: either way the red mug, after one question
    session = start(policy, mugs, template, reground, {1: 0.5, 3: 0.5})
    session.next()
    assert session.answer("the red one").kind == "describe"
    assert session.belief[1] < 0.05
    assert session.next() == Choose(3) and session.n_questions == 1


@pytest.mark.parametrize("policy", ["heuristic", "pomdp"])
def test_a_bare_description_that_fits_both_is_neither_yes_nor_no(policy, mugs, template, reground):
    # "Do you mean the blue mug on the right?" -> "the blue one" (both are blue): no evidence
    # either way, so the asked mug stays in and the robot asks again
    session = start(policy, mugs, template, reground, {1: 0.5, 2: 0.5})
    asked = session.next()
    assert session.answer("the blue one").kind == "describe"
    assert session.belief[asked.object_id] == pytest.approx(0.5, abs=0.05)
    assert isinstance(session.next(), Ask) and session.n_questions == 2


def test_pomdp_keeps_history_the_heuristic_forgets(mugs, template, reground):
    # ask about blue mug 1, "no, the blue one": only the POMDP remembers that 1 was ruled out
    candidates = {1: 0.4, 2: 0.3, 3: 0.3}
    pomdp = start("pomdp", mugs, template, reground, candidates)
    first = pomdp.next()
    pomdp.answer("no, the blue one")
    if first.object_id == 1:
        assert max(pomdp.belief, key=pomdp.belief.get) == 2 and pomdp.belief[1] < 0.05
    heuristic = start("heuristic", mugs, template, reground, candidates)
    assert heuristic.next().object_id == 1
    heuristic.answer("no, the blue one")
    assert heuristic.next() == Choose(2)  # this turn's "no" still counts


def test_other_one_with_two_left(mugs, template, reground):
    session = start("pomdp", mugs, template, reground, {1: 0.5, 2: 0.5})
    asked = session.next()
    assert session.answer("the other one").kind == "other"
    assert session.next() == Choose(2 if asked.object_id == 1 else 1)


@pytest.mark.parametrize("policy", ["generic", "heuristic", "pomdp"])
def test_neither_and_cancel_end_without_an_object(policy, mugs, template, reground, uniform):
    session = start(policy, mugs, template, reground, uniform)
    session.next()
    session.answer("neither")
    assert isinstance(session.next(), GiveUp) and not session.cancelled
    session = start(policy, mugs, template, reground, uniform)
    session.next()
    session.answer("never mind")
    assert session.next() == GiveUp("cancelled") and session.cancelled


@pytest.mark.parametrize("policy", ["generic", "heuristic", "pomdp"])
def test_unknown_answer_changes_nothing_and_repeats_the_question(policy, mugs, template, reground, uniform):
    session = start(policy, mugs, template, reground, uniform)
    asked = session.next()
    before = session.belief
    assert session.answer("banana republic").kind == "unknown"
    assert session.belief == before
    assert session.next() == asked and session.n_questions == 1


def test_generic_ignores_descriptions(mugs, template, reground, uniform):
    session = start("generic", mugs, template, reground, uniform)
    session.next()
    answer = session.answer("no, the red one")
    assert answer.note and session.next() == Ask("Do you mean this one?", 2, "generic", pointing=True)
    assert session.answer("the red one").kind == "unknown"


def test_generic_picks_the_last_candidate_without_asking(mugs, template, reground, uniform):
    session = start("generic", mugs, template, reground, uniform)
    for _ in range(2):
        session.next()
        session.answer("no")
    assert session.next() == Choose(3) and session.n_questions == 2


def test_bad_candidates_and_failing_grounder(mugs, template):
    assert isinstance(Clarifier("pomdp").start({}, mugs, template).next(), GiveUp)
    assert Clarifier("pomdp").start({99: 1.0, 2: float("nan"), 3: 0.4}, mugs, template).next() == Choose(3)

    def broken(text):
        raise RuntimeError("grounder down")

    session = Clarifier("pomdp").start({1: 0.5, 2: 0.5}, mugs, template, broken)
    assert isinstance(session.next(), Ask)
    assert session.answer("no, the red one", broken).kind == "correct"  # the no still counts
    assert isinstance(session.next(), Choose)


def test_unknown_policy_names_the_choices():
    with pytest.raises(ValueError, match="pomdp, heuristic|generic"):
        Clarifier("magic")


def test_without_reground_identical_descriptions_fit_each_other(mugs, template):
    from dataclasses import replace

    from chatbot.clarify.questions import QuestionBank

    bank = QuestionBank([1, 2, 3], mugs, template)
    # the self questions name what tells the two blue mugs apart (contrast.py), so they fit one each
    assert bank.questions[0].description != bank.questions[1].description
    assert bank.fit[0].tolist() == [1.0, 0.0, 0.0]
    assert bank.fit[3].tolist() == [1.0, 0.0, 0.0]  # "the blue mug on the right" only mug 1
    bank.questions[1] = replace(bank.questions[1], description=bank.questions[0].description)
    assert bank._fit_by_words()[0].tolist() == [1.0, 1.0, 0.0]  # identical words fit both


def test_relational_question_uses_a_landmark_when_that_tells_more(mugs, template, reground):
    from chatbot.clarify.questions import QuestionBank

    bank = QuestionBank([1, 2, 3], mugs, template, reground)
    red = bank.relational_question(3)
    assert bank.fit[5][0] < 0.1 and bank.fit[5][1] < 0.1  # whichever it chose, it singles out mug 3
    assert red.object_id == 3 and red.kind == "relational"


@pytest.mark.parametrize("probs, kept", [
    ([0.244, 0.244] + [0.057] * 9, 2),  # two legos clearly above the rest: the relevant cluster
    ([0.34, 0.33, 0.33], 3),  # no clear split
    ([0.6, 0.3, 0.1], 3),  # a lone 0.6 is not sure enough to end the question unasked
    ([0.95, 0.03, 0.02], 1),
    ([0.3, 0.3, 0.3, 0.05, 0.05], 3),
])
def test_relevant_cluster(probs, kept):
    from chatbot.clarify.belief import relevant_count

    assert relevant_count(probs) == kept


@pytest.fixture
def four_mugs() -> Scene:
    """Two red mugs and two blue, one small and one large of each (user in front)."""
    objects = (SceneObject(1, "mug", "red", (0.45, 0.2, 0.045), size="small"),
               SceneObject(2, "mug", "red", (0.45, -0.2, 0.045), size="large"),
               SceneObject(3, "mug", "blue", (0.6, 0.2, 0.045), size="small"),
               SceneObject(4, "mug", "blue", (0.6, -0.2, 0.045), size="large"))
    return Scene(objects, user="front")


def test_pomdp_weighs_questions_that_fit_a_group(four_mugs, template):
    # four mugs, no descriptions in the plan (equation 4): "the red mug?" halves the belief and
    # settles it in two questions, where asking about one mug at a time needs 2.25 on average
    reground = lambda text: template.ground(text, four_mugs).probabilities  # noqa: E731
    session = Clarifier("pomdp").start({i: 0.25 for i in range(1, 5)}, four_mugs, template, reground)
    texts = [q.text for q in session.bank.questions]
    assert "Do you mean the red mug?" in texts and "Do you mean the small mug?" in texts
    asked = session.next()
    assert asked.kind == "self" and not asked.pointing
    fits = session.bank.fit[[q.text for q in session.bank.questions].index(asked.text)]
    assert fits.sum() == 2
    session.answer("yes")
    assert sum(p > 0.4 for p in session.belief.values()) == 2
    follow = session.next()
    assert isinstance(follow, Ask) and follow.text != asked.text
    # the heuristic's bank has only the paper's two questions per candidate
    heuristic = Clarifier("heuristic").start({i: 0.25 for i in range(1, 5)}, four_mugs, template, reground)
    assert len(heuristic.bank.questions) == 8


def test_an_answered_question_is_not_planned_again_in_other_words(mugs, template, reground, uniform):
    # "the red mug?" answered: "the red mug in the middle?" fits the same mug and would get the same answer
    session = start("pomdp", mugs, template, reground, uniform)
    asked = session.next()
    session.answer("no")
    p_yes, fit = session.p_yes(), session.bank.fit
    same = (fit == fit[[q.text for q in session.bank.questions].index(asked.text)]).all(axis=1)
    assert same.sum() >= 2 and (p_yes[same] == 0.5).all()
    assert (p_yes[~same] != 0.5).all()


def test_a_bare_description_after_a_group_question_says_neither_yes_nor_no(four_mugs, template):
    # "the red mug?" -> "the large one": the large red mug ("yes, the large one") or the large
    # blue one ("no, the large one"); both stay, and the next question tells them apart
    reground = lambda text: template.ground(text, four_mugs).probabilities  # noqa: E731
    session = Clarifier("pomdp").start({i: 0.25 for i in range(1, 5)}, four_mugs, template, reground)
    assert session.next().text == "Do you mean the red mug?"
    session.answer("the large one")
    assert session.belief[2] == pytest.approx(session.belief[4]) and session.belief[2] > 0.45
    follow = session.next()
    assert isinstance(follow, Ask) and follow.object_id in (2, 4)
