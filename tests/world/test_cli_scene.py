"""`robochat scene`: the map or the JSON of a generated or loaded scene, and clean errors."""

import json

from chatbot.app.cli import main
from world.scene import scene_from_dict


def test_scene_prints_a_map(capsys):
    assert main(["scene", "--generator", "mixed", "--seed", "3", "--objects", "12"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("+") and "^ you" in out and "legend (" in out
    assert sum(1 for line in out.splitlines() if line.startswith("  ") and " block " in line) == 12


def test_scene_json_is_a_valid_scene_and_repeats(capsys):
    assert main(["scene", "--generator", "row", "--seed", "4", "--objects", "9", "--json"]) == 0
    first = capsys.readouterr().out
    scene = scene_from_dict(json.loads(first))
    assert len(scene.objects) == 9 and scene.structures["row"]
    assert main(["scene", "--generator", "row", "--seed", "4", "--objects", "9", "--json"]) == 0
    assert capsys.readouterr().out == first


def test_scene_loads_a_file(capsys, data_dir):
    assert main(["scene", "--file", str(data_dir / "scenes" / "structures_front.json")]) == 0
    assert "b9^3" in capsys.readouterr().out


def test_bad_file_is_a_clear_error_not_a_traceback(capsys, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"version": 1, "objects": [{"id": 1, "kind": "blok", "color": "red", "position": [0.5, 0, 0.02]}]}')
    assert main(["scene", "--file", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "bad.json" in err and "'blok'" in err and "Traceback" not in err
    assert main(["scene", "--file", str(tmp_path / "missing.json")]) == 2
    assert "no such scene file" in capsys.readouterr().err


def test_impossible_object_count_is_a_clear_error(capsys):
    assert main(["scene", "--generator", "tabletop", "--objects", "50"]) == 2
    err = capsys.readouterr().err
    assert "2..20" in err and "n_objects=50" in err


def test_scene_command_says_what_the_loader_settled(tmp_path):
    import json
    import subprocess
    import sys

    path = tmp_path / "rough.json"
    path.write_text(json.dumps({"version": 1, "objects": [
        {"id": 4, "kind": "mug", "color": "white", "position": [0.62, 0.15, 0.06]}]}))
    out = subprocess.run([sys.executable, "-m", "chatbot.cli", "scene", "--file", str(path)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "object 4: z 0.06 moved to 0.045 to rest on the table" in out.stderr
