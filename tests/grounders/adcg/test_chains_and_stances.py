"""Chains of relations and stance sentences as people write them, through the ADCG grounder, on
scenes written here (issue 13: "chains" and "perspective").

Each class has its own test: a chain of relations between objects nests under its landmark ("the
cube left of the block behind the mug" is left of the block that is behind the mug), with its
superlative; "beyond" / "past" mean behind, in the person's view; a stance sentence takes the
statement said with it ("I'm at your left, so the tower is in front of me."), and the command's
"its" then means that statement's subject; "most close", "more at my right" compare in one word;
"the block of the row which is closest to you" with a single row is the block's superlative.
"""

import pytest

from grounders.adcg.phrases import Phrase, Token, repair_attachment
from grounders.viewpoint import member_superlative, rephrase, stance
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z), size="medium")


@pytest.fixture(scope="module")
def street() -> Scene:
    """The user in front (their left is -y, behind is toward the robot, -x). A red mug at the front;
    behind it a blue block with a green block on each side; behind each green block a yellow one;
    a white bowl at the front right and a red block at the front left."""
    objs = (SceneObject(1, "mug", "red", (0.60, 0.0, 0.045)), block(2, "blue", 0.45, 0.0),
            block(3, "green", 0.45, -0.12), block(4, "green", 0.45, 0.12), block(5, "yellow", 0.33, -0.12),
            block(6, "yellow", 0.33, 0.12), SceneObject(7, "bowl", "white", (0.62, 0.24, 0.03)),
            block(8, "red", 0.64, -0.22))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("text, gold", [
    ("the cube to the left of the block behind the mug", 3),
    ("pick up the cube left of the block that's behind the mug", 3),
    ("grab the block that's sitting right of the one that is behind the mug", 4),
    ("the block behind the one left of the one behind the mug", 5),  # three deep
    ("take the cube behind the block that's just left of the block that's behind the mug", 5),
    ("the yellow block behind the green block right of the blue one", 6),
    ("the block behind the block next to the bowl", 6),
    ("the block left of the one next to the bowl", 2),
])
def test_a_chain_nests_under_its_landmark(grounder, street, text, gold):
    g = grounder.ground(text, street)
    assert g.referents == (gold,) and not g.ambiguous, g


def _np(words, start, *children):
    return Phrase("NP", tuple(Token(start + k, w, "NN" if w in ("mug", "bowl", "left", "row") else "DT")
                              for k, w in enumerate(words)), children)


def _pp(prep, start, landmark):
    return Phrase("PP", (Token(start, prep, "IN"),), (landmark,))


@pytest.mark.parametrize("second, nested", [
    (("behind", "bowl"), True),   # a relation to an object: the mug's
    (("on", "left"), False),      # a region: where the block itself is
    (("in", "row"), False),       # membership: the block's
])
def test_which_modifier_nests_under_a_landmark(second, nested):
    # the block [left_of the mug] [PREP the NOUN]
    prep, noun = second
    root = _np(["the", "block"], 0, _pp("left_of", 2, _np(["the", "mug"], 3)), _pp(prep, 5, _np(["the", noun], 6)))
    got, note = repair_attachment(root)
    mug = got.children[0].children[0]
    assert (len(got.children), bool(mug.children), note is not None) == ((1, True, True) if nested else (2, False, False))


@pytest.mark.parametrize("text, gold", [
    ("the block beyond the mug", 2), ("the block just past the mug", 2),
    ("the cube beyond the block that's left of the blue block", 5),
    ("find the red mug, then take the block just beyond it", 2),
])
def test_beyond_and_past_are_behind(grounder, street, text, gold):
    g = grounder.ground(text, street)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.fixture(scope="module")
def porch() -> Scene:
    """The user at the robot's left side (+y): their left is +x, their near side +y. Red blocks far
    (1) and near the base (2); blue mugs at the user's edge (3) and across (4); a two-block tower
    (5 under 6); a row of three purple blocks across the far side from the user, the last nearest the base."""
    objs = (block(1, "red", 0.70, 0.05), block(2, "red", 0.35, 0.05), SceneObject(3, "mug", "blue", (0.52, 0.25, 0.045)),
            SceneObject(4, "mug", "blue", (0.52, -0.22, 0.045)), block(5, "green", 0.55, -0.05),
            block(6, "green", 0.55, -0.05, 0.075), block(7, "purple", 0.68, -0.3), block(8, "purple", 0.56, -0.3),
            block(9, "purple", 0.44, -0.3))
    return Scene(objects=objs, user="left")


@pytest.mark.parametrize("text, gold", [
    ("I'm at your left, so the tower is just in front of me. Take its top block.", 6),
    ("i am over at the robot's left, robot, so my right is nearer your base. grab the red block on my right", 2),
    ("I'm standing on your left side, so the mugs are on my left and right. Take the red block on my left.", 1),
    ("I'm standing at your left side, robot, so the row is on the far side. Take its block closest to you.", 9),
])
def test_a_stance_takes_its_statement_along(grounder, porch, text, gold):
    g = grounder.ground(text, porch)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, gold", [
    ("take the red block most close to you, robot", 2), ("the mug which is more near to me", 3),
    ("the red block which is more at my left", 1), ("the mug most far from me", 4),
    ("the block of the row which is the most close to you, robot", 9),
    ("pick the block of the row most far from you", 7),
])
def test_comparisons_in_two_words_and_a_members_superlative(grounder, porch, text, gold):
    g = grounder.ground(text, porch)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, want", [
    ("i'm at your left side, so the bowl is on my right. take the cup", "take the cup"),
    ("i'm behind you, robot, so your left is my left too. take the cup on your left", "take the cup on your left"),
    ("from where i stand at your right, the grid is on my left. from its right-hand column, take the top block",
     "from the right-hand column of the grid, take the top block"),
    ("i'm at your left, so take the cup", "take the cup"),
    # no stance: nothing goes
    ("the tower is on my right. take its top block", "the tower is on my right. take its top block"),
    # the statement is a command: it stays
    ("i'm at your left, so pick the bowl. then the cup", "pick the bowl. then the cup"),
])
def test_stance_sentences(text, want):
    assert stance(text)[0] == want


@pytest.mark.parametrize("text, gold", [
    ("the block behind the green tower - behind meaning further away from me", 8),
    ("the purple block just beyond the tower, behind as in further from where I stand", 8),
    ("of the two red blocks, the one that's closer to you, robot - not to me", 2),
    ("the nearest red block to you, robot", 2),
])
def test_glosses_and_whose_view_said_twice(grounder, porch, text, gold):
    g = grounder.ground(text, porch)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_member_superlative_is_offered_only_after_a_structure():
    assert member_superlative("the block of the row which is closest to you") == "the block closest to you in the row"
    assert member_superlative("the cube in the column that's farthest from me now") == \
        "the cube farthest from me in the column now"
    assert member_superlative("the block closest to you") is None
    assert member_superlative("the blocks of the row closest to me") is None  # a plural is a set, not a member


@pytest.mark.parametrize("text, want", [
    ("the cup just beyond the bowl", "the cup behind the bowl"),
    ("the one past it", "the one behind it"),
    ("the can most close to you", "the can closest to you"),
    ("the can more far from me", "the can farthest from me"),
    ("the closest tower to you", "the tower closest to you"),
    ("the cup behind the bowl - behind meaning further away from me", "the cup behind the bowl"),
    ("the cup closest to you - to you, robot, i mean, not closest to me.", "the cup closest to you ."),
    ("the cup nearer to me", "the cup nearest to me"),  # a comparison alone is a description, not a gloss
])
def test_phrasing_of_chains_and_comparisons(text, want):
    assert rephrase(text)[0] == want
