"""All 19 convention cases (tests/data/conventions.jsonl) with the shipped weights."""

import json
from pathlib import Path

import pytest

from world.scene import load_scene

DATA = Path(__file__).resolve().parents[2] / "data"
CASES = [json.loads(line) for line in (DATA / "conventions.jsonl").read_text().splitlines() if line.strip()]


def test_there_are_nineteen_cases():
    assert len(CASES) == 19


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_convention(grounder, case):
    scene = load_scene(DATA / case["scene"])
    g = grounder.ground(case["text"], scene)
    assert sorted(g.referents) == sorted(case["gold_referents"]), case["why"]
