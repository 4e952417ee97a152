"""A tiny evaluation run: the JSON contract, the scenarios' shape, the same scenarios for every policy."""

import json

import pytest

from chatbot.evaluation import evaluate


def test_scenarios_are_ambiguous_and_repeatable():
    for i in range(6):
        scene, kind, target = evaluate.scenario(i)
        same = [o for o in scene.objects if o.kind == kind]
        assert 6 <= len(scene.objects) <= 12 and 2 <= len(same) <= 4 and len(same) == 2 + i % 3
        assert target in [o.id for o in same]
        again = evaluate.scenario(i)
        assert again[0].to_dict() == scene.to_dict() and again[1:] == (kind, target)


def test_tiny_run_prints_the_summary_line(capsys):
    assert evaluate.main(["--json", "--scenarios", "4", "--grounder", "template", "--no-crowded"]) == 0
    out = capsys.readouterr()
    summary = json.loads(out.out.strip().splitlines()[-1])
    assert summary["scenarios"] == 4 and summary["grounder"] == "template"
    for policy in ("generic", "heuristic", "pomdp"):
        assert set(summary[policy]) >= {"questions", "success", "plan_seconds"}
        assert summary[policy]["questions"] >= 1.0 and 0.0 <= summary[policy]["success"] <= 1.0
    assert summary["pomdp"]["plan_seconds_6"] > 0 and summary["pomdp"]["plan_seconds_6_distinct"] > 0
    assert "[evaluate] 4/4" in out.err


def test_bad_scenario_count_is_refused(capsys):
    with pytest.raises(SystemExit) as exc:
        evaluate.main(["--scenarios", "0"])
    assert exc.value.code == 2
    assert "--scenarios must be at least 1" in capsys.readouterr().err


def test_real_grounder_smoke(capsys):
    assert evaluate.main(["--json", "--scenarios", "2", "--no-crowded"]) == 0  # the default: ADCG
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["grounder"] == "adcg" and summary["pomdp"]["questions"] >= 1.0


def test_p_describe_sets_the_simulated_users_descriptions(capsys):
    assert evaluate.main(["--json", "--scenarios", "3", "--grounder", "template", "--p-describe", "0",
                          "--no-crowded"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["p_describe"] == 0.0
    with pytest.raises(SystemExit) as exc:
        evaluate.main(["--p-describe", "1.5"])
    assert exc.value.code == 2
    assert "--p-describe must be a probability 0..1, got 1.5" in capsys.readouterr().err


def test_yes_no_users_answer_without_descriptions():
    from chatbot.clarify import Ask
    from chatbot.evaluation.simuser import SimUser, SimUserConfig

    scene, kind, target = evaluate.scenario(1)
    user = SimUser(scene, target, seed=3, config=SimUserConfig(p_describe=0.0))
    others = [o.id for o in scene.objects if o.kind == kind and o.id != target]
    answers = {user.answer(Ask(f"Do you mean the {kind}?", i, "self")) for i in others * 20}
    assert answers <= {"yes", "yeah", "yep", "that's it", "this one", "yes, that one", "no", "nope", "no, not that one"}


def test_dialogs_file_holds_every_policys_turns(tmp_path, capsys):
    path = tmp_path / "dialogs.jsonl"
    assert evaluate.main(["--json", "--scenarios", "2", "--grounder", "template", "--no-crowded", "--dialogs", str(path)]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    assert [d["scenario"] for d in lines] == [0, 1]
    for policy in ("generic", "heuristic", "pomdp"):
        assert sum(len(d[policy]["turns"]) for d in lines) == 2 * summary[policy]["questions"]
        turn = lines[0][policy]["turns"][0]
        assert turn["asked"].startswith("Do you mean") and turn["answer"] and turn["read_as"]


def test_paired_differences_are_per_scenario():
    results = {"pomdp": [{"questions": 1}, {"questions": 2}, {"questions": 1}],
               "heuristic": [{"questions": 1}, {"questions": 3}, {"questions": 2}],
               "generic": [{"questions": 2}, {"questions": 3}, {"questions": 2}]}
    d = evaluate.paired_differences(results)
    assert d["pomdp-heuristic"] == {"questions": pytest.approx(-2 / 3, abs=1e-3), "se": pytest.approx(0.333, abs=1e-3)}
    assert d["heuristic-generic"]["questions"] == pytest.approx(-1 / 3, abs=1e-3)


def test_dialog_reward_is_the_papers_return():
    from chatbot.evaluation.evaluate import dialog_reward

    assert dialog_reward({"success": True, "questions": 2}) == 8.0
    assert dialog_reward({"success": False, "questions": 1}) == -11.0
