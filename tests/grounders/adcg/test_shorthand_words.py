"""Grounding people's shorthand and asides (issue 13): "blk", "col", "grn", "L"/"R", endearments and
manner asides reach the right object without a question, while a word that could change the
referent still asks (rule 5) and a stated colour still holds. Scenes are written here; the user
stands in front (their left is -y, toward them is +x)."""

import pytest

from world.scene import Scene

from .conftest import block


@pytest.fixture(scope="module")
def yard() -> Scene:
    """A far row of four (1 red, 2 green, 3 blue, 4 white; left to right), a column of three yellow
    blocks on the person's right (5 far, 6 middle, 7 near) and a black cube (8) near the left."""
    far = [block(i + 1, c, 0.38, -0.21 + 0.1 * i) for i, c in enumerate(["red", "green", "blue", "white"])]
    column = [block(5 + i, "yellow", 0.45 + 0.09 * i, 0.25) for i in range(3)]
    return Scene(objects=tuple(far + column + [block(8, "black", 0.66, -0.2)]), user="front")


@pytest.mark.parametrize("text, expected", [
    ("grn blk in the far row", 2),
    ("far row, 2nd from the L", 2),
    ("the blk at the R end of the far row", 4),
    ("wht blk in the back row", 4),
    ("the blk cube", 8),
    ("the near one of the col on the R", 7),
    ("3rd from the L in the far row", 3),
    ("the red blk, dear", 1),
    ("pick up the blue block gently now, hon", 3),
    ("take hold of the white one, careful", 4),
    ("sweetheart, be a dear and grab the black cube", 8),
    ("the green one, bless it", 2),
])
def test_shorthand_and_asides_reach_the_object(grounder, yard, text, expected):
    g = grounder.ground(text, yard)
    assert g.referents == (expected,) and not g.ambiguous, (g.referents, g.reason, g.notes)


@pytest.mark.parametrize("text, word", [
    ("the grn blk by the fence", "fence"),
    ("the blk next to its neighbour", "neighbour"),
    ("the striped blk in the far row", "striped"),
    ("dear, the shiny one in the col", "shiny"),
    ("the red block, not the neighbour", "neighbour"),
    ("the cube w/o a dent", "dent"),  # "w/o a sticker" is now read: no label (tests/grounders/adcg/test_loners_toward_plain.py)
])
def test_a_word_that_could_change_the_referent_still_asks(grounder, yard, text, word):
    g = grounder.ground(text, yard)
    assert g.ambiguous and word in (g.reason or ""), (g.referents, g.reason)


@pytest.mark.parametrize("text", ["the grn blk in the col", "the blu cube gently now", "the wht one at the L end of the col"])
def test_a_stated_colour_is_never_overridden(grounder, yard, text):
    g = grounder.ground(text, yard)
    colour = {"grn": "green", "blu": "blue", "wht": "white"}[text.split()[1]]
    assert g.ambiguous or all(yard.by_id(i).color == colour for i in g.referents), (g.referents, g.reason)
