"""The pre-registered crowded set: its shape, its user, and the crowded / calibration parts of the summary."""

from collections import Counter

from chatbot.clarify import Ask
from chatbot.evaluation import evaluate
from chatbot.evaluation.crowded import crowded_scenario
from chatbot.evaluation.simuser import SimUser


def test_crowded_scenarios_split_only_partly_and_repeat():
    for i in range(10):
        c = crowded_scenario(i)
        alike = [o for o in c.scene.objects if o.kind == c.kind]
        assert len(alike) == 4 + i % 5 and c.target in [o.id for o in alike]
        # no single colour or size names one object
        assert min(Counter(o.color for o in alike).values()) >= 2
        assert min(Counter(o.size for o in alike).values()) >= 2
        assert sum(1 for o in alike if c.instruction.split()[-2] in (o.color, "the")) >= 2  # still ambiguous
        assert crowded_scenario(i).scene.to_dict() == c.scene.to_dict()


def test_crowded_user_gives_partial_corrections():
    c = crowded_scenario(7)
    user = SimUser(c.scene, c.target, seed=1, config=evaluate.CROWDED_USER)
    target = c.scene.by_id(c.target)
    for option in user.partial_corrections():
        if option.startswith(f"the {target.color}") or option.startswith(f"the {target.size}"):
            word = option.split()[1]
            alike = [o for o in c.scene.objects if o.kind == c.kind and word in (o.color, o.size)]
            assert len(alike) >= 2, option  # shared with another candidate: narrows, never settles
    other = next(o for o in c.scene.objects if o.kind == c.kind and o.id != c.target)
    answers = {user.answer(Ask("Do you mean this one?", other.id, "generic", pointing=True)) for _ in range(40)}
    assert answers <= {"yes", "yeah", "yep", "that's it", "this one", "yes, that one", "no", "nope",
                       "no, not that one"}  # the baseline gets yes / no only; some are the 10% wrong ones
    assert any(a.startswith("y") or a.startswith("th") for a in answers)


def test_crowded_and_calibration_summaries_have_the_reported_shape():
    grounder = evaluate.load_grounder("template")
    crowded = evaluate.evaluate_crowded(3, grounder)
    for policy in ("generic", "heuristic", "pomdp"):
        assert set(crowded[policy]) == {"questions", "success", "reward"}
    assert set(crowded["differences"]["pomdp-heuristic"]) == {"questions", "se"}
    rows = evaluate.calibration(2, grounder, targets=(0.9, 0.99))
    assert [(r["set"], r["target"]) for r in rows] == [("default", 0.9), ("default", 0.99), ("crowded", 0.9),
                                                       ("crowded", 0.99)]
    assert all(set(r) == {"set", "target", "success", "questions", "asked_unambiguous"} for r in rows)
