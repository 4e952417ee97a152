"""When ADCG asks and when it acts (issue 13, over-asking): a word that cannot change the referent
(discourse, politeness misspelt, the table, a verb of place, the verb opening a command, an
inflected known word) is noted and the grounding acts; a content word it cannot read still asks.
Scenes are written here; the user stands in front (their left is -y, toward them is +x)."""

import pytest

from world.scene import Scene, SceneObject


@pytest.fixture(scope="module")
def shelf() -> Scene:
    """Five blocks of five colours; the blue one large, the green one small; the white one labelled 'Q'."""
    objs = (SceneObject(1, "block", "orange", (0.45, -0.15, 0.025)), SceneObject(2, "block", "white", (0.45, -0.05, 0.025), label="Q"),
            SceneObject(3, "block", "blue", (0.45, 0.05, 0.03), size="large"),
            SceneObject(4, "block", "green", (0.60, 0.0, 0.02), size="small"),
            SceneObject(5, "block", "pink", (0.62, 0.18, 0.025)))
    return Scene(objects=objs, user="front")


@pytest.fixture(scope="module")
def kitchen() -> Scene:
    """Two brown mugs (one small), two orange bowls, a can labelled 'fanta'."""
    objs = (SceneObject(1, "mug", "brown", (0.45, -0.2, 0.045)), SceneObject(2, "mug", "brown", (0.5, 0.2, 0.04), size="small"),
            SceneObject(3, "bowl", "orange", (0.6, -0.05, 0.03)), SceneObject(4, "bowl", "orange", (0.62, 0.1, 0.03), size="large"),
            SceneObject(5, "can", "red", (0.7, 0.0, 0.06), label="fanta"))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("text, gold", [
    ("so, grab the pink block", 5), ("well pick up the orange cube", 1), ("i mean the pink one", 5),
    ("no problem, get the orange block", 1), ("pleaes lift the pink block", 5), ("the orange block thnaks", 1),
    ("jsut the pink cube", 5), ("the pink block on the table", 5), ("the orange cube on the board", 1),
    ("the block that sits at the far right", 5), ("use the orange block", 1), ("employ the pink block", 5),
    ("the bigger block", 3), ("the block whcih is pink", 5),
])
def test_words_that_change_nothing_do_not_ask(grounder, shelf, text, gold):
    g = grounder.ground(text, shelf)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, word", [("grab the speckled block", "speckled"), ("the glossy cube on the table", "glossy"),
                                        ("use the wooden block", "wooden"), ("so the chalky one", "chalky")])
def test_a_content_word_it_cannot_read_still_asks(grounder, shelf, text, word):
    g = grounder.ground(text, shelf)
    assert g.ambiguous and f"'{word}'" in g.reason and "don't know" in g.reason, g


def test_what_was_left_out_is_in_the_notes(grounder, shelf):
    notes = " ".join(grounder.ground("use the orange block on the table", shelf).notes)
    assert "table" in notes and "'use'" in notes


@pytest.mark.parametrize("text, gold", [
    ("the smaller of the two mugs", 2), ("the bigger of both bowls", 4), ("the larger mug", 1),
    ("grab the fanta", 5), ("the can of fanta", 5), ("the block lettered q", 2), ("the one with the letter q on it", 2),
])
def test_comparisons_and_labels(grounder, kitchen, shelf, text, gold):
    scene = shelf if " q" in text else kitchen
    g = grounder.ground(text, scene)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_a_stated_colour_still_wins_over_a_comparison(grounder, kitchen):
    g = grounder.ground("the smaller of the two green mugs", kitchen)
    assert g.ambiguous and "green" in (g.reason or ""), g
