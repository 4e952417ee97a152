"""The neural grounder with the shipped weights: ranking, the contract, bad input, figures."""

import json

import pytest

from grounders.base import GrounderError
from grounders.neural import NeuralConfig, NeuralGrounder
from grounders.neural.grounder import WEIGHTS
from world.scene import Scene, SceneObject, load_scene


@pytest.fixture(scope="module")
def grounder():
    return NeuralGrounder.load()


@pytest.fixture(scope="module")
def table():
    """Distinct kinds and colours, with two red mugs that only a direction tells apart."""
    objects = (
        SceneObject(1, "mug", "red", (0.5, 0.2, 0.045)),
        SceneObject(2, "mug", "red", (0.5, -0.2, 0.045)),
        SceneObject(3, "teddy", "brown", (0.62, 0.0, 0.06)),
        SceneObject(4, "block", "blue", (0.4, 0.0, 0.025)),
        SceneObject(5, "bowl", "green", (0.65, -0.25, 0.03)),
    )
    return Scene(objects=objects, user="behind")


def test_the_loss_ranks_the_right_region_first(grounder, table):
    for text, target in [("the blue block", 4), ("the brown teddy bear", 3), ("the green bowl", 5)]:
        g = grounder.ground(text, table)
        assert g.referents == (target,), (text, g.to_dict())
        assert g.ranked()[0][0] == target


def test_a_bare_kind_with_twins_is_ambiguous(grounder, table):
    g = grounder.ground("the red mug", table)
    assert set(g.probabilities) >= {1, 2} and g.ambiguous
    assert g.referents[0] in (1, 2)


def test_a_bare_kind_keeps_a_mug_captioned_as_a_cup():
    """kitchen.json's blue mug is a colour x kind pair held out of training: S-LSTM calls it "the medium
    cup". METEOR must count cup as mug (WordNet or the dataset's synonyms) or "the mug" means the red one."""
    from pathlib import Path

    scene = load_scene(Path(__file__).parents[3] / "transcripts" / "scenes" / "kitchen.json")
    g = NeuralGrounder.load().ground("the mug", scene)
    assert g.ambiguous and set(g.probabilities) >= {1, 2}, g.to_dict()


def test_unread_words_lower_the_routing_confidence(grounder, table):
    """A posterior over what the networks read says nothing about the words they skipped."""
    plain, padded = grounder.ground("the blue block", table), grounder.ground("the shiny blue block", table)
    assert plain.referents == padded.referents == (4,)
    assert "shiny" in " ".join(padded.notes)
    assert padded.confidence == pytest.approx(plain.confidence * 2 / 3, rel=0.05)


def test_a_direction_tells_the_twins_apart_in_the_users_frame(grounder, table):
    # The user stands behind the robot: their left is the robot's left, +y: object 1.
    assert grounder.ground("the red mug on the left", table).referents == (1,)
    assert grounder.ground("the red mug on the right", table).referents == (2,)
    front = table.with_user("front")  # across the table their left is -y: object 2
    assert grounder.ground("the red mug on the left", front).referents == (2,)


def test_actions_and_destinations(grounder, table):
    g = grounder.ground("put the blue block on the green bowl", table)
    assert g.action == "place" and g.referents == (4,) and g.destination == {"object": 5} and g.relation == "on"
    assert grounder.ground("pick up the teddy", table).action == "pick"
    assert json.loads(g.to_json())["grounder"] == "neural"


def test_a_side_destination_is_a_spot_beside_not_on(grounder, table):
    """'in front of the teddy' is where a careful person sets it: touching plus a centimetre toward the
    user (the user stands behind the robot, so toward them is -x), not on the teddy (issue 13)."""
    g = grounder.ground("put the blue block in front of the brown teddy bear", table)
    assert g.relation == "in front of" and g.referents == (4,), g.to_dict()
    assert g.destination["position"][:2] == pytest.approx([0.62 - (0.06 + 0.025 + 0.01), 0.0], abs=0.005)
    g = grounder.ground("put the blue block next to the brown teddy bear on its left", table)
    assert g.destination["position"][:2] == pytest.approx([0.62, 0.095], abs=0.005)


@pytest.mark.parametrize("text, words", [
    ("", "empty text"), ("   ", "empty text"), ("x" * 10240, "too long"),
    ("glorp pyramd", "unknown words 'glorp', 'pyramd'"), ("!!!", "names no object"),
])
def test_bad_input_comes_back_with_a_reason(grounder, table, text, words):
    g = grounder.ground(text, table)
    assert g.referents == () and words in g.reason


def test_no_proposals_is_a_reason(grounder, table):
    g = grounder.ground("the red mug", table.with_objects([]))
    assert g.referents == () and "no objects" in g.reason


def test_describe_and_describe_relation_give_words(grounder, table):
    assert "blue" in grounder.describe(table.by_id(4), table)
    text = grounder.describe_relation(table.by_id(1), None, table)
    assert text.startswith("the ") and any(w in text.split() for w in ("red", "cup", "mug"))
    assert grounder.describe_relation(table.by_id(1), table.by_id(3), table).startswith("the ")


def test_rgb_proposals_setting(table):
    g = NeuralGrounder.load(config=NeuralConfig(proposals="rgb")).ground("the blue block", table)
    assert g.referents == (4,)


def test_save_image_writes_a_png(grounder, table, tmp_path):
    path = tmp_path / "g.png"
    grounder.save_image(table, grounder.ground("the red mug", table), path)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_missing_and_corrupt_weights_name_the_command(tmp_path):
    with pytest.raises(GrounderError, match="python -m grounders.neural.train"):
        NeuralGrounder.load(tmp_path / "none.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a torch file")
    with pytest.raises(GrounderError, match="damaged.*python -m grounders.neural.train"):
        NeuralGrounder.load(bad)


def test_shipped_manifest_matches_the_weights():
    import hashlib

    manifest = json.loads((WEIGHTS.parent / "manifest.json").read_text())
    entry = manifest["files"]["neural.pt"]
    assert hashlib.sha256(WEIGHTS.read_bytes()).hexdigest() == entry["sha256"]
    assert manifest["command"].startswith("python -m grounders.neural.train")
    assert sum(p.stat().st_size for p in WEIGHTS.parent.iterdir()) <= 20 * 2**20


def test_conventions_direction_cases(grounder, data_dir):
    """Every direction case of the conventions file (c01-c14): the user in front, behind and at either side.

    c15-c19 name rows, columns and towers, which are ADCG's (the router sends them there).
    """
    cases = [json.loads(line) for line in (data_dir / "conventions.jsonl").read_text().splitlines()]
    for case in cases:
        if case["id"] not in {f"c{i:02d}" for i in range(1, 15)}:
            continue
        scene = load_scene(data_dir / case["scene"])
        assert list(grounder.ground(case["text"], scene).referents) == case["gold_referents"], case
