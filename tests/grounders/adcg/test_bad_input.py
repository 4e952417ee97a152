"""Bad input comes back as a Grounding with a reason, never an exception."""

import pytest

from grounders.adcg import AdcgGrounder
from grounders.base import GrounderError
from world.scene import Scene


@pytest.mark.parametrize("text", ["", "   ", "!!!", None, "zorp blip frumple", "\x00\x01\x02", "block " * 2000,
                                  "x" * 10_000, "the the the of of", "pick up", "put it"])
def test_bad_text_never_raises(grounder, row_of_five, text):
    g = grounder.ground(text, row_of_five)
    assert g.grounder == "adcg"
    if not g.referents:
        assert g.reason or g.action == "place"


def test_only_unknown_words_is_a_reason(grounder, row_of_five):
    g = grounder.ground("zorp blip frumple", row_of_five)
    assert g.referents == () and "zorp" in g.reason and g.ambiguous


def test_no_verb_still_grounds(grounder, row_of_five):
    g = grounder.ground("red block on the left", row_of_five)
    assert g.action is None and g.referents == (1,)


def test_empty_scene_has_a_reason(grounder):
    g = grounder.ground("pick up the red block", Scene(objects=()))
    assert g.referents == () and "empty" in g.reason


def test_scene_without_blocks(grounder):
    from world.scene import SceneObject
    scene = Scene(objects=(SceneObject(1, "mug", "red", (0.5, 0.0, 0.045)),))
    g = grounder.ground("the middle block in the row", scene)
    assert isinstance(g.referents, tuple)


def test_missing_weights_name_the_training_command(tmp_path):
    with pytest.raises(GrounderError, match="grounders.adcg.train"):
        AdcgGrounder.load(tmp_path)
    (tmp_path / "factors.json").write_text("{not json")
    with pytest.raises(GrounderError, match="grounders.adcg.train"):
        AdcgGrounder.load(tmp_path)
