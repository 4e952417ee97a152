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


@pytest.fixture(scope="module")
def two_rows() -> Scene:
    """Two rows across the user's view, three blocks each: the far one (x 0.42; a user in front has
    "near" at +x) black, white, black; the near one white, white, white. One lone white block off to the user's right. A red and a green mug."""
    def b(i, c, x, y):
        return SceneObject(i, "block", c, (x, y, 0.025))

    objs = (b(1, "black", 0.42, -0.1), b(2, "white", 0.42, -0.05), b(3, "black", 0.42, 0.0),
            b(4, "white", 0.62, -0.1), b(5, "white", 0.62, -0.05), b(6, "white", 0.62, 0.0),
            SceneObject(7, "mug", "red", (0.5, 0.25, 0.045)), SceneObject(8, "mug", "green", (0.4, 0.28, 0.045)))
    return Scene(objects=objs, user="front")


def test_an_end_is_an_end_of_the_line_each_is_in(grounder, two_rows):
    """The whites lie in two rows: the far white is in its row's middle, so it is not "at an end"."""
    g = grounder.ground("the white block that is not at an end and not in the near row", two_rows)
    assert set(g.referents) == {2} and not g.ambiguous, g


def test_an_aside_after_the_excluded_words_ends_them(grounder, two_rows):
    g = grounder.ground("a mug that is not red - there is just the one, i believe", two_rows)
    assert set(g.referents) == {8} and not g.ambiguous, g
    neg = split("a mug that is not red i think")
    assert neg is not None and [e.colors for e in neg.parts] == [("red",)]


def test_not_in_a_named_structure_excludes_all_its_members(grounder, two_rows):
    """"not in the near row": every member of that row is out, not just the one it would pick."""
    neg = split("the white block that is not in the near row")
    assert neg is not None and neg.parts[0].whole and neg.parts[0].phrase == "the near row"
    g = grounder.ground("the white block that is not in the near row", two_rows)
    assert set(g.referents) == {2} and not g.ambiguous, g
