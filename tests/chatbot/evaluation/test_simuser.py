"""The simulated user: truthful answers from the scene, corrections that single out the target, seeded."""

from chatbot.clarify import Ask
from chatbot.evaluation.simuser import SimUser, SimUserConfig
from world.scene import Scene, SceneObject

HONEST = SimUserConfig(truthful=1.0, p_describe=1.0, p_bare=0.0)


def mugs() -> Scene:
    objects = (SceneObject(1, "mug", "blue", (0.5, 0.2, 0.045)),   # the user's right (user in front)
               SceneObject(2, "mug", "blue", (0.5, -0.2, 0.045)),  # the user's left
               SceneObject(3, "mug", "red", (0.5, 0.0, 0.045)),
               SceneObject(4, "ball", "green", (0.65, 0.2, 0.04)))
    return Scene(objects, user="front")


def test_pointing_questions_are_judged_by_the_object_pointed_at():
    user = SimUser(mugs(), 2, config=HONEST)
    assert user.answer(Ask("Do you mean this one?", 2, "generic", pointing=True)) in ("yes", "yeah", "yep", "that's it")
    assert user.answer(Ask("Do you mean this one?", 1, "generic", pointing=True)) in ("no", "nope", "no, not that one")


def test_verbal_questions_are_judged_by_their_description():
    user = SimUser(mugs(), 2, config=SimUserConfig(truthful=1.0, p_describe=0.0))
    assert user.answer(Ask("Do you mean the blue mug on the left?", 1, "relational")).startswith(("y", "that"))
    assert user.answer(Ask("Do you mean the blue mug on the right?", 1, "relational")).startswith("n")
    assert user.answer(Ask("Do you mean the red mug?", 3, "self")).startswith("n")
    assert user.answer(Ask("Do you mean the blue mug?", 1, "self")).startswith(("y", "that"))  # fits both blue ones


def test_corrections_single_out_the_target():
    user = SimUser(mugs(), 3, config=HONEST)
    answer = user.answer(Ask("Do you mean the blue mug on the left?", 2, "relational"))
    assert answer in ("no, the red one", "no, the one in the middle")


def test_ambiguous_yes_adds_what_tells_them_apart():
    user = SimUser(mugs(), 2, config=HONEST)
    assert user.answer(Ask("Do you mean the blue mug?", 1, "self")).endswith(", the one on the left")


def test_generic_gets_yes_or_no_only():
    user = SimUser(mugs(), 3, config=HONEST)
    assert user.answer(Ask("Do you mean this one?", 1, "generic", pointing=True)) in ("no", "nope", "no, not that one")


def test_the_other_one_once_all_others_are_ruled_out():
    scene = mugs().with_objects(mugs().objects[1:])  # one blue mug (2) and the red one (3)
    answers = {SimUser(scene, 3, seed=s, config=HONEST).answer(Ask("Do you mean this one?", 2, "self", pointing=True))
               for s in range(30)}
    assert "no, the other one" in answers and "no, the red one" in answers


def test_same_seed_same_answers_and_lies_at_the_stated_rate():
    questions = [Ask("Do you mean this one?", i % 3 + 1, "self", pointing=True) for i in range(400)]
    a = [SimUser(mugs(), 3, seed=5).answer(q) for q in questions]
    b = [SimUser(mugs(), 3, seed=5).answer(q) for q in questions]
    assert a == b
    liar = SimUser(mugs(), 3, seed=5, config=SimUserConfig(truthful=0.9))
    wrong = sum(liar.answer(q).startswith(("y", "that")) != (q.object_id == 3) for q in questions)
    assert 20 <= wrong <= 65  # about 10% of 400


def test_unreadable_question_falls_back_to_the_object_asked_about():
    user = SimUser(mugs(), 3, config=SimUserConfig(truthful=1.0, p_describe=0.0))
    assert user.answer(Ask("Do you mean the thingamajig?", 3, "self")).startswith(("y", "that"))
    assert user.n_unclear == 1
