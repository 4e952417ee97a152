"""grounders.batch: one object a line, an error object for each bad line, models and scenes loaded once."""

import json

import pytest

import grounders.batch as batch_module
from grounders.batch import Batch, run_batch
from tests.grounders.fixed import FixedGrounder, write_scene


@pytest.fixture
def counted_loads(monkeypatch):
    loads = []
    real = batch_module.load_scene

    def counting(path):
        loads.append(path)
        return real(path)

    monkeypatch.setattr(batch_module, "load_scene", counting)
    return loads


def _run(tmp_path, lines, batch, mode="adcg"):
    path = tmp_path / "batch.jsonl"
    path.write_text("\n".join(lines) + "\n")
    out = tmp_path / "out.jsonl"
    with out.open("w") as sink:
        assert run_batch(path, mode, out=sink, batch=batch) == 0
    return [json.loads(x) for x in out.read_text().splitlines()]


def test_good_and_bad_lines(tmp_path, counted_loads):
    write_scene(tmp_path / "scenes")
    builds = []

    def build(name, **kw):
        builds.append(name)
        return FixedGrounder(name, {"the red block": {"referents": (1,)}}, **kw)

    batch = Batch({"adcg": lambda: build("adcg"), "neural": lambda: build("neural", fail=True)})
    got = _run(tmp_path, [
        json.dumps({"id": "good", "scene": "scenes/s.json", "text": "the red block"}),
        '{"id": "broken", "scene": ',
        json.dumps({"id": "lost", "scene": "scenes/missing.json", "text": "the red block"}),
        json.dumps({"id": "mute", "scene": "scenes/s.json"}),
        "",
        json.dumps({"id": "other", "scene": "scenes/s.json", "text": "the red block", "grounder": "neural"}),
        json.dumps({"id": "odd", "scene": "scenes/s.json", "text": "the red block", "grounder": "psychic"}),
        json.dumps({"scene": "scenes/s.json", "text": "the red block", "grounder": "auto"}),
        json.dumps({"id": "again", "scene": "scenes/missing.json", "text": "the red block"}),
    ], batch)
    assert [r["line"] for r in got] == [1, 2, 3, 4, 6, 7, 8, 9]  # the blank line 5 is skipped
    good = got[0]
    assert good["id"] == "good" and good["referents"] == [1] and good["grounder"] == "adcg" and "error" not in good
    assert {"text", "grounder", "action", "referents", "probabilities", "destination", "ambiguous"} <= set(good)
    assert got[1]["id"] is None and got[1]["error"].startswith("bad JSON")
    assert got[2]["id"] == "lost" and "missing.json" in got[2]["error"]
    assert got[3]["id"] == "mute" and "missing field 'text'" in got[3]["error"]
    assert got[4]["id"] == "other" and "neural is broken" in got[4]["error"]
    assert got[5]["id"] == "odd" and "unknown grounder 'psychic'" in got[5]["error"]
    assert got[6]["id"] is None and got[6]["grounder"] == "adcg" and got[6]["referents"] == [1]
    assert "missing.json" in got[7]["error"]
    assert sorted(builds) == ["adcg", "neural"]  # each model built once across modes
    assert len(counted_loads) == 2  # s.json once, missing.json once (its failure is remembered)


def test_an_unreadable_batch_file_exits_2(tmp_path, capsys):
    assert run_batch(tmp_path / "nope.jsonl", batch=Batch({})) == 2
    assert "nope.jsonl" in capsys.readouterr().err


@pytest.mark.slow
def test_batch_bench_prints_its_json_line(capsys):
    from grounders.batch_bench import TEXTS, main

    assert main(["--scenes", "1", "--json"]) == 0
    got = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert got["bench"] == "ground_batch" and got["instructions"] == len(TEXTS) and got["errors"] == 0
    assert got["per_second"] > 0
