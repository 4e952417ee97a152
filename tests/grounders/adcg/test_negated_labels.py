"""Negation that names objects by their labels ("any block but the 3 and the 9", "not the ones with
a P or a Q on them") and that repeats "also" between its parts, on a scene written here."""

import pytest

from grounders.adcg.negation import split
from world.scene import Scene, SceneObject


def labelled(i, color, x, y, label):
    return SceneObject(i, "block", color, (x, y, 0.025), label=label)


@pytest.fixture(scope="module")
def shelf() -> Scene:
    """Five blocks across the user's view: three yellow ones numbered 3, 9 and 4, and two blue
    ones lettered P and Q, with a white unlettered block between the blues."""
    objs = (labelled(1, "yellow", 0.5, -0.2, "3"), labelled(2, "yellow", 0.5, -0.1, "9"),
            labelled(3, "yellow", 0.5, 0.0, "4"), labelled(4, "blue", 0.6, 0.05, "P"),
            SceneObject(5, "block", "white", (0.6, 0.12, 0.025)), labelled(6, "blue", 0.6, 0.2, "Q"))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("text,gold", [
    ("any yellow block but the 3 and the 9", {3}),
    ("pick a yellow block except number 4 or number 9", {1}),
    ("take one of the back blocks, but not the ones with a P or a Q on them", {5}),
])
def test_labels_name_what_is_excluded(grounder, shelf, text, gold):
    g = grounder.ground(text, shelf)
    assert set(g.referents) == gold and not g.ambiguous, (text, g)


def test_also_between_negated_parts():
    neg = split("the block that is not red and also not blue")
    assert neg is not None and [(e.kind, e.colors) for e in neg.parts] == [("attributes", ("red",)),
                                                                             ("attributes", ("blue",))]


def test_also_not_leaves_the_survivor(grounder, shelf):
    g = grounder.ground("grab the block which is not yellow and also not blue", shelf)
    assert set(g.referents) == {5} and not g.ambiguous, g
