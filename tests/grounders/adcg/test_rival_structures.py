"""A structure named where the table has two of its kind that fit the words alike ("the row" over two
rows) is a question, not a guess: ADCG marks the grounding ambiguous (grounders/adcg/grounder.py,
`_rival_structure`); words that tell the two apart (colour, place, size) leave it sure."""

import pytest

from grounders import GROUNDERS
from world.scene import Scene, SceneObject


def _block(i, x, y, color, z=0.025):
    return SceneObject(id=i, kind="block", color=color, size="medium", position=(x, y, z))


# Two rows of three for a person in front: red at the back (x 0.45), blue nearest them (x 0.62).
ROWS = Scene(objects=tuple([_block(i + 1, 0.45, -0.10 + 0.10 * i, "red") for i in range(3)]
                           + [_block(i + 4, 0.62, -0.10 + 0.10 * i, "blue") for i in range(3)]), user="front")
# Two towers: green three high on the person's left (-y), yellow two high on their right.
TOWERS = Scene(objects=tuple([_block(i + 1, 0.55, -0.15, "green", 0.025 + 0.05 * i) for i in range(3)]
                             + [_block(i + 4, 0.55, 0.15, "yellow", 0.025 + 0.05 * i) for i in range(2)]), user="front")


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


@pytest.mark.parametrize("text", ["the row", "point at the row", "show me the line", "the row of three",
                                  "that row", "the row of blocks", "the line of cubes", "the long row"])
def test_two_rows_alike_make_it_ask(adcg, text):
    g = adcg.ground(text, ROWS)
    assert g.ambiguous, (text, g.referents, g.notes)


@pytest.mark.parametrize("text, gold", [
    ("the red row", {1, 2, 3}), ("the blue row", {4, 5, 6}), ("the row at the back", {1, 2, 3}),
    ("the back row", {1, 2, 3}), ("the row closest to me", {4, 5, 6}), ("the front row", {4, 5, 6}),
    ("the line of red blocks", {1, 2, 3}), ("point at the blue line", {4, 5, 6}),
])
def test_words_that_tell_the_rows_apart_leave_it_sure(adcg, text, gold):
    g = adcg.ground(text, ROWS)
    assert set(g.referents) == gold and not g.ambiguous, (text, g.referents, g.notes)


def test_a_member_of_a_named_row_is_still_found(adcg):
    g = adcg.ground("the middle block of the row nearest me", ROWS)
    assert g.referents == (5,) and not g.ambiguous, g.notes


@pytest.mark.parametrize("text, ask", [("the tower", True), ("point at the stack", True),
                                       ("the green tower", False), ("the tower on my right", False)])
def test_two_towers(adcg, text, ask):
    g = adcg.ground(text, TOWERS)
    assert bool(g.ambiguous) == ask, (text, g.referents, g.notes)
