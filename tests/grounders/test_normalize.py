"""Normalizing people's text (grounders/normalize.py) and finding labels (grounders/labels.py),
without a model: typos corrected against a vocabulary, ties reported, informal words and
fillers gone, every change noted; label mentions rewritten as the object's label token."""

import pytest

from grounders.labels import label_name, mark_labels, named_ids
from grounders.lexicon import symbol_vocabulary
from grounders.normalize import correct, normalize
from world.scene import Scene, SceneObject

VOCAB = symbol_vocabulary()


@pytest.mark.parametrize("typed, read", [
    ("pick up the blokc", "pick up the block"), ("the secnd block", "the second block"),
    ("grab the botle", "grab the bottle"), ("the litle cube", "the little cube"),
    ("the block on the rigth", "the block on the right"), ("the yelow mug", "the yellow mug"),
])
def test_typos_are_corrected_and_noted(typed, read):
    n = normalize(typed, VOCAB)
    assert n.text == read and not n.unsure
    assert any("(typo)" in note for note in n.notes)


@pytest.mark.parametrize("word", ["bit", "let", "logo", "long", "striped", "sits"])
def test_common_words_are_no_typos(word):
    assert normalize(f"the {word} block", VOCAB).text == f"the {word} block"


def test_a_tie_between_meanings_is_reported_not_guessed():
    fixed, tied = correct("blck", VOCAB)
    assert fixed is None and set(tied) == {"black", "block"}
    n = normalize("pick up the blck cube", VOCAB)
    assert n.text == "pick up the blck cube" and n.unsure == (("blck", tied),)
    assert "'blck'" in n.reason() and "'black'" in n.reason() and "'block'" in n.reason()


@pytest.mark.parametrize("typed, read", [
    ("hey robot pls grab the red block", "grab the red block"),
    ("could you maybe pick up the cube thx", "pick up the cube"),
    ("gimme the blue mug", "give me the blue mug"),
    ("yo get that red one", "get that red one"),
    ("Pick The Red Block Up!", "pick up the red block"),
    ("the cube that isn't blue", "the cube that is not blue"),
    ("take the red block and put it on top of the blue block", "put the red block on top of the blue block"),
    ("move the red block so it sits next to the mug", "move the red block next to the mug"),
])
def test_informal_phrasing(typed, read):
    n = normalize(typed, VOCAB)
    assert n.text == read and n.notes


def test_robot_stays_where_it_means_something():
    assert normalize("the block in front of the robot", VOCAB).text == "the block in front of the robot"


def _labelled():
    objs = [SceneObject(1, "block", "red", (0.5, -0.1, 0.025), label="6"),
            SceneObject(2, "block", "red", (0.5, 0.0, 0.025), label="adidas"),
            SceneObject(3, "block", "red", (0.5, 0.1, 0.025), label="12"),
            SceneObject(4, "block", "red", (0.6, 0.1, 0.025), label="A")]
    return Scene(objects=tuple(objs), user="front")


@pytest.mark.parametrize("said, oid", [
    ("pick up box 6", 1), ("grab the 6", 1), ("block number twelve", 3), ("the adidas block", 2),
    ("the addidas block", 2), ("the one with the adidas logo", 2), ("the block labelled a", 4),
    ("put it left of the 12", 3), ("the cube marked 6", 1),
])
def test_label_mentions(said, oid):
    marked = mark_labels(said, _labelled())
    assert marked.named == (oid,) and named_ids(marked.text.split()) == {oid}
    assert marked.notes


@pytest.mark.parametrize("said", ["pick up the 2 blocks", "pick up a block", "grab a red cube", "the red block", "pick up 6"])
def test_counts_and_articles_are_not_labels(said):
    assert mark_labels(said, _labelled()).named == ()


def test_label_names_for_questions():
    scene = _labelled()
    assert label_name(scene.by_id(1)) == "block 6"
    assert label_name(scene.by_id(2)) == "the adidas block"
