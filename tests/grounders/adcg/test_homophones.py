"""Dictated instructions (grounders/homophones.py): what speech-to-text writes for a word said is
read as that word where the written one cannot stand, and left alone where it can. The scenes and
phrasings are written here."""

import pytest

from grounders.lexicon import symbol_vocabulary
from grounders.normalize import normalize
from world.scene import Scene, SceneObject

VOCAB = symbol_vocabulary()


def _table() -> Scene:
    """A person in front (their left is -y): a red, a blue and a white block in a row near them,
    a red mug and a white mug behind, and a back row of blocks printed 2, 4 and 8 (left to right)."""
    near = [SceneObject(1, "block", "red", (0.62, -0.12, 0.025)), SceneObject(2, "block", "blue", (0.62, 0.0, 0.025)),
            SceneObject(3, "block", "white", (0.62, 0.12, 0.025))]
    mugs = [SceneObject(4, "mug", "red", (0.5, -0.22, 0.045)), SceneObject(5, "mug", "white", (0.5, 0.22, 0.045))]
    printed = [SceneObject(6 + k, "block", "yellow", (0.38, -0.1 + 0.1 * k, 0.025), label=lab)
               for k, lab in enumerate(("2", "4", "8"))]
    return Scene(objects=tuple(near + mugs + printed), user="front")


@pytest.mark.parametrize("said, oids", [
    ("pick up the read block", [1]),
    ("grab the read mug", [4]),
    ("um the the read one in the front row", [1]),
    ("take the blew block", [2]),
    ("the block on the write end of the front row", [3]),
    ("hand me the mug on my write", [5]),
    ("get the white block on the write", [3]),
    ("the one that says for", [7]),
    ("pick up block ate", [8]),
    ("grab the second block from the write in the front row", [2]),
    ("read block in the front row", [1]),  # a noun follows: not the verb
    ("the mug on my write i mean my left", [4]),  # a spoken self-repair, no punctuation
    ("take the blew block no wait the white one", [3]),
    ("the one with the for on it sorry the ate", [8]),
])
def test_a_dictated_word_is_read_as_the_word_said(grounder, said, oids):
    g = grounder.ground(said, _table())
    assert sorted(g.referents) == oids, (said, g.notes)
    assert not g.ambiguous, (said, g.notes)


@pytest.mark.parametrize("typed, read", [
    ("read the label on the red block", "read the label on the red block"),  # a verb where the command's verb goes
    ("move it next to the white mug", "move it next to the white mug"),  # "to" a preposition
    ("put it to the left of the mug", "put it to the left of the mug"),
    ("look for the blue block", "look for the blue block"),
    ("the read block for me please", "the red block"),  # "for me" a filler, as typed
    ("the forth one from the left", "the fourth one from the left"),
    ("and then read it", "and then read it"),
])
def test_a_word_that_can_stand_stays(typed, read):
    labels = [o.label for o in _table().objects if o.label]
    assert normalize(typed, VOCAB, labels).text == read


def test_number_words_name_labels_only_where_the_scene_prints_them():
    assert normalize("put the to between the for and the 8", VOCAB, ["2", "4", "8"]).text == \
        "put the 2 between the 4 and the 8"
    assert normalize("put the to between the for and the 8", VOCAB, ["8"]).text == \
        "put the to between the for and the 8"  # no block printed 2 or 4: the words stay
    assert "legos" in normalize("the row of logos", VOCAB, []).text  # nothing printed: the toy bricks
    assert "logo" in normalize("the block with the adidas logos", VOCAB, ["adidas"]).text


@pytest.mark.parametrize("said, read", [
    ("the one with the b m w on it", "the one with the bmw on it"),
    ("grab a b c", "grab abc"),
    ("the block marked x y", "the block marked x y"),  # nothing printed "xy": the letters stay
])
def test_a_label_said_letter_by_letter_is_the_label(said, read):
    assert normalize(said, VOCAB, ["bmw", "abc", "7"]).text.startswith(read.replace(" on it", ""))
