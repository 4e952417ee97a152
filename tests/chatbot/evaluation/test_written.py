"""`python -m chatbot.evaluation.written`: per-folder counts of green files and turns."""

import json

from chatbot.evaluation.written import main

SCENE = "scene: {objects: [{id: 1, kind: block, color: red, position: [0.5, 0.1, 0.025]}, " \
        "{id: 2, kind: block, color: blue, position: [0.5, -0.1, 0.025]}]}"


def test_counts_green_files_and_turns(tmp_path, capsys):
    for folder in ("compound", "clarify"):
        (tmp_path / folder).mkdir()
    (tmp_path / "compound" / "a.yaml").write_text(
        f"version: 1\n{SCENE}\ngrounder: adcg\nturns:\n"
        "  - user: put the red block on the blue block\n    expect: {after: {rests_on: [[1, 2]], held: null}}\n"
        "  - user: how many blocks are there\n    expect: {says: 'nine'}\n")
    (tmp_path / "clarify" / "b.yaml").write_text(
        f"version: 1\n{SCENE}\ngrounder: adcg\nturns:\n  - user: pick up the blue block\n    expect: {{picks: 2}}\n")
    assert main(["--json", "--root", str(tmp_path)]) == 0
    got = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert got == {"compound": {"files": 1, "files_green": 0, "turns": 2, "turns_green": 1},
                   "clarify": {"files": 1, "files_green": 1, "turns": 1, "turns_green": 1}}
