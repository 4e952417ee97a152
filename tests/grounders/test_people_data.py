"""The people-written sets (tests/data/people, tests/data/people_dev) are well-formed data.

They are measured, never trained on; a broken line there would silently become a "miss" in the
numbers the README reports, so every line must parse, name a scene that loads, and give gold
ids that exist in that scene. Nothing here reads the instructions' words.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from chatbot.transcripts.format import load_transcript
from grounders.evaluate_people import read_set
from world.scene import load_scene

DATA = Path(__file__).resolve().parent.parent / "data"
SETS = [DATA / "people", DATA / "people_dev"]
ACTIONS = {"pick", "place", "point"}
CATEGORIES = {"hand_structures", "counting_from_end", "board_words", "structure_size", "typos", "informal",
              "negation", "chains", "labels", "moves", "tabletop", "perspective"}


@pytest.mark.parametrize("root", SETS, ids=lambda p: p.name)
def test_every_instruction_names_a_loadable_scene_and_existing_gold(root):
    items = read_set(root)
    assert len(items) >= 400
    scenes = {}
    for item in items:
        if item.scene_path not in scenes:
            scenes[item.scene_path] = load_scene(item.scene_path)
        ids = {o.id for o in scenes[item.scene_path].objects}
        assert item.referents and item.referents <= ids, item.id
        assert item.action in ACTIONS, item.id
        assert item.category in CATEGORIES, item.id
        if item.destination is not None:
            assert item.action == "place", item.id
            target = item.destination.get("object")
            assert target is None or target in ids, item.id
    assert len({item.id for item in items}) == len(items)


def _ids_in(expect) -> set[int]:
    found: set[int] = set()
    for value in (expect.picks, expect.places, expect.after):
        stack = [value]
        while stack:
            v = stack.pop()
            if isinstance(v, bool) or v is None:
                continue
            if isinstance(v, int):
                found.add(v)
            elif isinstance(v, dict):
                stack.extend(v[k] for k in v if k not in ("near",))
            elif isinstance(v, (list, tuple)):
                stack.extend(v)
    return found


@pytest.mark.parametrize("root", SETS, ids=lambda p: p.name)
def test_every_written_dialog_loads_and_names_existing_objects(root):
    paths = sorted((root / "dialogs").glob("*/*.yaml"))
    assert paths
    for path in paths:
        transcript = load_transcript(path)
        ids = {o.id for o in transcript.scene.objects}
        for turn in transcript.turns:
            assert _ids_in(turn.expect) <= ids, f"{path.name}:{turn.line}"
