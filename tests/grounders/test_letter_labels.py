"""One letter names its label without a cue (grounders/labels.py), except the words "a" and "i";
digits still need one ("the 2 blocks" is a count). Scenes are written here."""

import pytest

from grounders.labels import mark_labels
from world.scene import Scene, SceneObject


def _lettered() -> Scene:
    letters = "ABEFGIKX"
    return Scene(objects=tuple(SceneObject(i + 1, "block", "white", (0.4 + 0.06 * (i % 4), -0.15 + 0.1 * (i // 4), 0.025),
                                           label=c) for i, c in enumerate(letters)) + (
        SceneObject(9, "block", "red", (0.7, 0.2, 0.025), label="2"),), user="front")


@pytest.mark.parametrize("text, oid", [
    ("grab e", 3), ("left of the one behind b", 2), ("pick up f please", 4), ("the block right of g", 5),
    ("every block except k and x", 7), ("take x", 8), ("point at f then", 4), ("lift k up", 7),
])
def test_a_letter_names_its_label(text, oid):
    assert f"label_{oid}" in mark_labels(text, _lettered()).text.split()


@pytest.mark.parametrize("text", ["grab a block", "the one i want", "take 2 blocks", "not g or i", "the block i mean"])
def test_words_and_digits_without_a_cue_stay(text):
    marked = mark_labels(text, _lettered()).text.split()
    assert "label_1" not in marked and "label_6" not in marked and "label_9" not in marked


def test_on_the_side_follows_a_label():
    scene = Scene(objects=(SceneObject(1, "mug", "white", (0.5, -0.1, 0.045), label="dad"),
                           SceneObject(2, "mug", "white", (0.5, 0.1, 0.045), label="mum")), user="front")
    for text in ("the mug that says dad on the side", "the one marked mum on its side"):
        marked = mark_labels(text, scene).text
        assert "label_" in marked and "side" not in marked.split()
