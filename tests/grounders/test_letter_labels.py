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


def _numbered() -> Scene:
    return Scene(objects=tuple(SceneObject(i, "block", "black", (0.4 + 0.06 * (i % 4), -0.15 + 0.1 * (i // 4), 0.025),
                                           label=str(i)) for i in range(1, 9)), user="front")


@pytest.mark.parametrize("text", [
    "the top one of the four high stack", "second from the top in the four-high black tower",
    "the end block of the three long row", "the tall one, the tower that is five high", "of the two of them, the left one",
    "in the 3 tall stack the bottom block", "the row that's four wide, its left end", "the stack two storeys tall",
])
def test_a_number_before_a_height_or_length_is_a_count(text):
    # numbered blocks: "four high" counts the tower's blocks, it names no block 4
    assert not mark_labels(text, _numbered()).named, mark_labels(text, _numbered())


@pytest.mark.parametrize("text, oid", [("the 4 in the tower", 4), ("put the 3 on the 5", 3), ("the four on the left", 4)])
def test_a_number_before_other_words_still_names_its_label(text, oid):
    assert oid in mark_labels(text, _numbered()).named
