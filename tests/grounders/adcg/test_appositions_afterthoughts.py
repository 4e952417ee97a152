"""A structure named, then its member after a comma or dash ("the tallest tower, the block at its very
top"; "the taller tower - the four-high one"), and afterthoughts that hedge or restate what was said
("..., I'm fairly sure"; "- I mean my left"; "- you know, the one by the bear"). Read by
grounders/adcg/framing.py (`hedged`, `_correct`, `_size_again`, `_end_that`) and structure_words.py
(`_member_at`, `_SIZED_ONE`, `_SIZED_BEFORE`); issue 13. Scenes and phrasings written here."""

import pytest

from world.scene import Scene, SceneObject


def _b(i: int, color: str, x: float, y: float, z: float = 0.025) -> SceneObject:
    return SceneObject(i, "block", color, (x, y, z))


def _towers_and_row() -> Scene:
    """A tower of four on the person's left (1 red at the bottom .. 4 yellow on top), a tower of two on
    their right (5 blue under 6 red), a row of five behind (7..11, left to right), a white mug in front."""
    objs = [_b(1 + n, c, 0.45, -0.22, 0.025 + 0.05 * n) for n, c in enumerate(["red", "blue", "green", "yellow"])]
    objs += [_b(5 + n, c, 0.45, 0.22, 0.025 + 0.05 * n) for n, c in enumerate(["blue", "red"])]
    objs += [_b(7 + n, c, 0.65, -0.16 + 0.08 * n) for n, c in enumerate(["green", "red", "yellow", "blue", "green"])]
    objs.append(SceneObject(12, "mug", "white", (0.35, 0.0, 0.045)))
    return Scene(objects=tuple(objs), user="front")


def _row_off_centre() -> Scene:
    """A row of four well off to the robot's left (+y), so its ends are at different distances from
    the robot: 1 nearest it, 4 farthest; a lone red block apart."""
    objs = [_b(1 + n, c, 0.5, 0.06 + 0.09 * n) for n, c in enumerate(["green", "blue", "yellow", "white"])]
    objs.append(_b(5, "red", 0.4, -0.25))
    return Scene(objects=tuple(objs), user="front")


def _mugs_and_bear() -> Scene:
    """A red mug on the person's left (-y), a blue mug on their right, a yellow block beside a teddy
    bear and another yellow block far from it, a green block in the middle."""
    return Scene(objects=(
        SceneObject(1, "mug", "red", (0.5, -0.2, 0.045)), SceneObject(2, "mug", "blue", (0.5, 0.2, 0.045)),
        _b(3, "green", 0.55, 0.0), _b(4, "yellow", 0.68, 0.1), SceneObject(5, "teddy", "brown", (0.68, 0.2, 0.06)),
        _b(6, "yellow", 0.4, -0.05)), user="front")


@pytest.mark.parametrize("text, gold", [
    ("the tallest tower, the block at its very top", 4),
    ("the block right at the very top of the tall tower", 4),
    ("grab the one at the top of the short stack", 6),
    ("the short tower - the block at the bottom", 5),
    ("bottom block of the taller tower - the four-high one", 1),
    ("the top cube of the smaller stack, the two-high one", 6),
    ("take hold of the tall tower, the block at its top", 4),
    ("the two-high tower, the bottom one", 5),
    ("the short stack, the bottom one of it - only two high, that one", 5),
    ("in the tall tower, the one second from the top - four high it is", 3),
    ("the long row, only five in it, the middle block of it", 9),
    ("pick up the block at the tippy top of the tallest stack", 4),
])
def test_a_structure_then_its_member(grounder, text, gold):
    g = grounder.ground(text, _towers_and_row())
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, gold", [
    ("the row, end that's furthest from you", 4),
    ("row - the end which is farthest from you, robot", 4),
    ("row, end thats closest to you", 1),
    ("the line of blocks, the end nearest to you", 1),
])
def test_which_end_said_after_the_structure(grounder, text, gold):
    g = grounder.ground(text, _row_off_centre())
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text", [
    "the short tower - three high - the bottom one",
    "the tall stack, the five-high one, its top block",
])
def test_a_restated_size_that_fits_no_structure_is_not_overridden(grounder, text):
    g = grounder.ground(text, _towers_and_row())
    assert g.ambiguous or g.reason or not g.referents, g


@pytest.mark.parametrize("text, gold", [
    ("the red mug, I'm fairly sure", 1),
    ("pick up the mug on the right, I believe", 2),
    ("the block by the teddy, if I remember right", 4),
    ("grab the mug on the left - I mean my left", 1),
    ("the mug on the left, i mean your left, not mine", 2),
    ("the yellow block - you know, the one by the teddy", 4),
    ("that yellow block, you know the one next to the bear", 4),
    ("the mug on the right, I'd say", 2),
    ("the mug on your left (I'm almost certain)", 2),
    ("the mug on the right - the blue one, I'm pretty sure", 2),
])
def test_a_hedged_or_restating_afterthought(grounder, text, gold):
    g = grounder.ground(text, _mugs_and_bear())
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text", [
    "the mug on the left - the blue one, I'm fairly sure",  # the left mug is red: the stated colour asks
    "the yellow block, I think",  # two yellow blocks: the hedge picks neither
])
def test_a_hedge_never_settles_what_the_words_leave_open(grounder, text):
    g = grounder.ground(text, _mugs_and_bear())
    assert g.ambiguous, g


@pytest.mark.parametrize("said", [
    "the block left of the 4 in the front row - the 7, i'd guess",
    "in the far line, the one after the 2, the 3",
])
def test_a_number_said_alone_after_a_structure_is_a_label_not_its_size(said):
    from grounders.adcg.framing import reframe
    assert " of 7" not in reframe(said) and " of 3" not in reframe(said)
