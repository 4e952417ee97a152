"""evaluate_people: the metric arithmetic on a tiny hand-made set, the JSON shape, misses written for developers."""

import json

import pytest

from grounders.batch import Batch
from grounders.evaluate_people import evaluate, main
from tests.grounders.fixed import FixedGrounder, write_scene

LINES = {
    "one": [
        {"id": "a1", "scene": "scenes/s.json", "text": "the red block", "action": "pick", "gold_referents": [1],
         "gold_destination": None, "category": "tabletop", "style": "one", "why": "only red"},
        {"id": "a2", "scene": "scenes/s.json", "text": "put the red block on the blue block", "action": "place",
         "gold_referents": [1], "gold_destination": {"object": 2}, "category": "moves", "style": "one", "why": "on 2"},
    ],
    "two": [
        {"id": "b1", "scene": "scenes/s.json", "text": "move the green block left", "action": "place",
         "gold_referents": [3], "gold_destination": {"position": [0.6, 0.0]}, "category": "moves", "style": "two",
         "why": "one space left"},
    ],
}
ANSWERS = {
    "the red block": {"referents": (1,)},  # no action word: read as a pick
    # 0.03 m from object 2's centre in x-y: within one block
    "put the red block on the blue block": {"referents": (1,), "action": "place",
                                             "destination": {"position": [0.53, 0.15, 0.05]}},
    # the wrong block, asked about, and 0.08 m from the gold point: beyond one block
    "move the green block left": {"referents": (2,), "action": "place", "ambiguous": True,
                                  "destination": {"position": [0.6, 0.08, 0.025]}},
}


@pytest.fixture
def tiny_set(tmp_path):
    for style, lines in LINES.items():
        write_scene(tmp_path / style / "scenes")
        (tmp_path / style / "instructions.jsonl").write_text("\n".join(json.dumps(x) for x in lines) + "\n")
    return tmp_path


def test_metric_arithmetic_and_a_raising_grounder_counted_as_misses(tiny_set, capsys):
    adcg = FixedGrounder("adcg", ANSWERS)
    batch = Batch({"adcg": lambda: adcg, "neural": lambda: FixedGrounder("neural", fail=True)}, remember=True)
    result = evaluate(tiny_set, batch=batch)
    assert result["n"] == 3 and set(result) == {"n", "auto", "adcg", "neural"}
    got = result["adcg"]
    assert got["referent_accuracy"] == pytest.approx(2 / 3, abs=1e-4)
    assert got["over_asking_rate"] == pytest.approx(1 / 3, abs=1e-4)
    assert got["destination_within_1_block"] == 0.5 and got["n_destinations"] == 2
    assert got["action_accuracy"] == 1.0 and got["errors"] == 0
    assert got["categories"] == {"moves": {"n": 2, "referent_accuracy": 0.5},
                                 "tabletop": {"n": 1, "referent_accuracy": 1.0}}
    assert got["styles"] == {"one": {"n": 2, "referent_accuracy": 1.0}, "two": {"n": 1, "referent_accuracy": 0.0}}
    # a blocks-only scene routes to ADCG, which is sure here: auto gives ADCG's answers, asked once each
    assert result["auto"] == got
    assert len(adcg.calls) == 3
    neural = result["neural"]
    assert neural["errors"] == 3 and neural["referent_accuracy"] == 0.0 and neural["destination_within_1_block"] == 0.0
    assert "neural raised RuntimeError" in capsys.readouterr().err


def test_an_object_destination_counts_as_that_objects_place(tiny_set):
    on_blue = dict(ANSWERS, **{"put the red block on the blue block": {"referents": (1,), "action": "place",
                                                                        "destination": {"object": 2}},
                               "move the green block left": {"referents": (3,), "action": "place",
                                                             "destination": {"object": 1}}})
    batch = Batch({"adcg": lambda: FixedGrounder("adcg", on_blue)})
    got = evaluate(tiny_set, ("adcg",), batch=batch)["adcg"]
    # object 1 sits at (0.5, 0.0): 0.1 m from the gold point (0.6, 0.0)
    assert got["destination_within_1_block"] == 0.5 and got["referent_accuracy"] == 1.0


def test_main_on_real_adcg_prints_one_json_line_and_writes_misses(tiny_set, tmp_path, capsys):
    failures = tmp_path / "misses.jsonl"
    assert main(["--set", str(tiny_set), "--grounder", "adcg", "--json", "--failures", str(failures)]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    result = json.loads(lines[-1])
    assert set(result) == {"n", "adcg"} and result["n"] == 3
    assert {"referent_accuracy", "over_asking_rate", "destination_within_1_block", "action_accuracy",
            "categories", "styles"} <= set(result["adcg"])
    misses = [json.loads(x) for x in failures.read_text().splitlines()]
    assert all({"id", "text", "gold", "got", "reason", "failed"} <= set(m) for m in misses)
    assert all(m["failed"] for m in misses)


def test_a_folder_without_a_set_is_a_clear_error(tmp_path, capsys):
    assert main(["--set", str(tmp_path), "--json"]) == 2
    assert "no */instructions.jsonl" in capsys.readouterr().err
