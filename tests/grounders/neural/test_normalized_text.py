"""The neural grounder reads text through grounders/normalize.py: typos and fillers are fixed
before its networks see the words, and each change is in the notes."""

import pytest

from grounders import GROUNDERS, NEURAL
from world.scene import Scene, SceneObject


@pytest.fixture(scope="module")
def neural():
    return GROUNDERS[NEURAL]()


def test_typos_and_fillers_before_the_networks(neural):
    scene = Scene((SceneObject(1, "mug", "red", (0.5, 0.1, 0.045)), SceneObject(2, "teddy", "brown", (0.6, -0.2, 0.06)),
                   SceneObject(3, "mug", "blue", (0.45, -0.2, 0.045)), SceneObject(4, "bottle", "green", (0.7, 0.2, 0.1))),
                  user="front")
    g = neural.ground("hey robot pls grab the gren botle thx", scene)
    assert g.referents == (4,) and g.text == "hey robot pls grab the gren botle thx"
    assert any("'botle' as 'bottle'" in n for n in g.notes) and any("'hey'" in n for n in g.notes)


def test_a_typo_is_no_unknown_word(neural):
    scene = Scene((SceneObject(1, "block", "red", (0.5, 0.1, 0.025)), SceneObject(2, "mug", "blue", (0.5, -0.1, 0.045))),
                  user="front")
    g = neural.ground("the blok", scene)  # once refused as "unknown words 'blok'"
    assert g.referents == (1,) and any("'blok' as 'block'" in n for n in g.notes)
