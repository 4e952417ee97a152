"""`robochat ground`: --grounder auto through the router, and --batch on a JSONL file with the real ADCG."""

import json

from chatbot.cli import main
from tests.grounders.fixed import write_scene


def test_ground_auto_routes_and_prints_the_json_object(tmp_path, capsys):
    scene = write_scene(tmp_path)
    assert main(["ground", "--scene", str(scene), "--text", "pick up the red block", "--grounder", "auto", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    # a scene of blocks only goes to ADCG, which finds the one red block
    assert got["grounder"] == "adcg" and got["referents"] == [1] and got["action"] == "pick"


def test_ground_needs_text_or_batch(capsys):
    assert main(["ground", "--generator", "row"]) == 2
    assert "--batch" in capsys.readouterr().err


def test_ground_batch_prints_one_object_a_line(tmp_path, capsys):
    write_scene(tmp_path / "scenes")
    path = tmp_path / "in.jsonl"
    path.write_text("\n".join([
        json.dumps({"id": "r", "scene": "scenes/s.json", "text": "pick up the red block"}),
        "not json",
        json.dumps({"id": "m", "scene": "scenes/none.json", "text": "the blue block"}),
        json.dumps({"id": "b", "scene": "scenes/s.json", "text": "pick up the blue block", "grounder": "auto"}),
    ]) + "\n")
    assert main(["ground", "--batch", str(path)]) == 0
    got = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert [g["id"] for g in got] == ["r", None, "m", "b"]
    assert got[0]["referents"] == [1] and got[0]["grounder"] == "adcg"
    assert "error" in got[1] and got[1]["line"] == 2
    assert "none.json" in got[2]["error"]
    assert got[3]["referents"] == [2] and "error" not in got[3]
    assert main(["ground", "--batch", str(tmp_path / "absent.jsonl")]) == 2
