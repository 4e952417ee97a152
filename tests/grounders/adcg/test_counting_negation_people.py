"""Counting, negation and board words as people say them (issue 13), on tables of our own laid out
in the person's view from several sides: a neighbour in the counting order ("the block after the
blue one"), an end named by what stands there ("second from the teddy end"), a structure named by
a relation ("the second block in the row behind the mug"), ordinals said after their noun or on a
structure's possessive, "non-red", a negated set named first ("of the blocks that aren't red, the
leftmost"), corrections that say what is not meant ("no, sorry, not the red one, the green one"),
and a corner said with the place first.

The scene: a back row of five blocks (1..5, left to right: red, blue, green, yellow, white) behind
a white mug (11); a front row of five (6..10, left to right, red but 8 blue) between the mug and
the person; a brown teddy (12) just past the back row's right end; mugs along the front edge, left
to right: blue 13, green 14, red 15."""

import pytest

from grounders import GROUNDERS
from grounders.adcg import counting, framing, landmark_ends, negation
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "left", "behind")
Z = {"block": 0.025, "mug": 0.045, "teddy": 0.06}


def thing(i: int, kind: str, color: str, user: str, left: float, near: float) -> SceneObject:
    """Object `i` `left` m to the person's left of the table centre and `near` m toward them."""
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, kind, color, (0.5 + dx, dy, Z[kind]))


def rows_mug_teddy(user: str) -> Scene:
    colors = ("red", "blue", "green", "yellow", "white")
    objs = [thing(1 + k, "block", c, user, 0.16 - 0.07 * k, -0.15) for k, c in enumerate(colors)]
    objs += [thing(6 + k, "block", "blue" if k == 2 else "red", user, 0.14 - 0.07 * k, 0.05) for k in range(5)]
    objs += [thing(11, "mug", "white", user, 0.0, -0.03), thing(12, "teddy", "brown", user, -0.27, -0.15)]
    objs += [thing(13 + k, "mug", c, user, lft, 0.2) for k, (c, lft) in enumerate(
        (("blue", 0.22), ("green", -0.05), ("red", -0.22)))]
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


def _check(adcg, cases, user):
    scene = rows_mug_teddy(user)
    for text, gold in cases:
        g = adcg.ground(text, scene)
        assert list(g.referents) == gold and not g.ambiguous, (user, text, g.referents, g.reason, g.notes)


# --- the one after / before another: its neighbour in the counting order ------------------------
AFTER = [
    ("the block after the blue one in the back row", [3]),
    ("the one after the red one in the back row", [2]),
    ("the block right after the green one in the back row", [4]),
    ("the one before the white one in the back row", [4]),
    ("the block following the yellow one in the back row", [5]),
    ("in the back row, counting from the right, the block after the yellow one", [3]),
    ("the cube just before the green one in the back row", [2]),
    ("the block that comes after the blue one in the back row", [3]),
    ("counting from my right, take the block that comes after the white one in the back row", [4]),
    ("in the front row, the block before the blue one, counting from the right", [9]),
]


@pytest.mark.parametrize("user", USERS)
def test_the_one_after_another_is_its_neighbour_in_the_counting_order(adcg, user):
    _check(adcg, AFTER, user)


def test_after_runs_away_from_the_end_counted_from():
    assert counting.rewrite("the block after the blue one in the row")[0] == "the block right of the blue one in the row"
    assert counting.rewrite("the block after the red one from the right in the row")[0] == \
        "the block left of the red one in the row"
    assert counting.rewrite("the block after the red one in the tower")[0] == "the block on the red one in the tower"
    assert counting.rewrite("the block before the red one in the column")[0] == \
        "the block in front of the red one in the column"
    assert counting.rewrite("the one after the first")[0] == "the second one"  # an ordinal, not a neighbour


# --- an end named by what stands at it -----------------------------------------------------------
LANDMARK_ENDS = [
    ("the second block from the teddy end of the back row", [4]),
    ("counting from the teddy end, the second block in the back row", [4]),
    ("in the back row, second from the end by the teddy", [4]),
    ("the third block from the end nearest the teddy in the back row", [3]),
    ("second block of the back row counting from the teddy", [4]),
    ("in the back row, starting at the teddy, take the third block", [3]),
    ("back row, 2nd from the bears end", [4]),
    ("the second block from the end where the teddy is in the back row", [4]),
    ("the second block in the back row counting from the end closest to the teddy", [4]),
    ("the block at the teddy end of the back row", [5]),
]


@pytest.mark.parametrize("user", USERS)
def test_counting_from_an_end_a_landmark_names(adcg, user):
    _check(adcg, LANDMARK_ENDS, user)


def test_landmark_end_split_reads_each_end():
    s = landmark_ends.split("the second block from the teddy end of the row")
    assert s is not None and s.landmark == "the teddy"
    assert s.variants[0] == "the second block from the left in the row"
    assert landmark_ends.split("the second block from the left end of the row") is None  # a side, not a landmark
    assert landmark_ends.split("the block furthest from the teddy") is None  # a superlative, not a count


# --- a structure named by a relation; ordinals said after the noun or on a possessive -----------
STRUCTURE_BY_RELATION = [
    ("the second block from the left in the row behind the white mug", [2]),
    ("the second block from the left in the row in front of the white mug", [7]),
    ("the leftmost block in the row behind the white mug", [1]),
    ("the middle block in the row in front of the white mug", [8]),
    ("the last block on the right in the row behind the white mug", [5]),
    ("the rightmost cube of the line in front of the white mug", [10]),
    ("in the row behind the white mug, the fourth block from the left", [4]),
    ("in the row that is behind the white mug take the third block", [3]),
    ("the third block of the row behind the mug", [3]),
]


@pytest.mark.parametrize("user", USERS)
def test_counting_in_a_structure_named_by_a_relation(adcg, user):
    _check(adcg, STRUCTURE_BY_RELATION, user)


ORDINALS_SAID_LATE = [
    ("the one next to last in the back row", [4]),
    ("the back row's next to last block", [4]),
    ("the block before last in the front row", [9]),
    ("the last but one block in the back row", [4]),
    ("the penultimate block of the back row", [4]),
    ("the mug that's second from the right", [14]),
    ("second mug from left", [11]),
    ("counting from my right, the second mug", [14]),
    ("all but the first two blocks in the back row", [3, 4, 5]),
]


@pytest.mark.parametrize("user", USERS)
def test_ordinals_said_after_the_noun_over_kinds_and_all_but(adcg, user):
    _check(adcg, ORDINALS_SAID_LATE, user)


# --- negation: "non-", a negated set named first, corrections that say what is not meant ---------
NEGATED = [
    ("the leftmost non-red block", [2]),
    ("the leftmost non red block", [2]),
    ("any non-red block in the front row", [8]),
    ("of the blocks that aren't red, the leftmost", [2]),
    ("out of the blocks that are not red, the second from the left", [3]),
    ("of the mugs that aren't blue, the one on the right", [15]),
    ("among the blocks that are not red, take the leftmost one", [2]),
    ("a non-blue mug on the right", [15]),
]


@pytest.mark.parametrize("user", USERS)
def test_negation_said_before_the_noun_or_on_a_set_named_first(adcg, user):
    _check(adcg, NEGATED, user)


CORRECTED = [
    ("take the red mug - no, sorry, not the red one, the green one", [14]),
    ("the blue mug - no wait, the green one", [14]),
    ("grab the red mug \u2014 sorry, not that one; the green one", [14]),
    ("the white block in the back row - no, not white, the yellow one", [4]),
    ("either blue block would do - well, no, actually not the one in the front row; the other blue one", [2]),
    ("a red block from the front row - um, no, not the one on the left end - the next one", [7]),
    ("the green mug - no, actually, not that one, the red one", [15]),
    ("any mug is fine - oh, no, not the blue one, not the white one, and not the red one", [14]),
]


@pytest.mark.parametrize("user", USERS)
def test_corrections_that_say_what_is_not_meant(adcg, user):
    _check(adcg, CORRECTED, user)


def test_non_reads_as_a_negated_clause():
    assert negation.split("the leftmost non red block").positive == "the leftmost block"
    assert negation.split("put the non-red block on the mug").positive.startswith("put the block")
    kind = negation.split("the red non-block thing")
    assert kind is not None and kind.parts[0].kinds == ("block",)


def test_a_correction_naming_what_is_not_meant():
    assert framing.reframe("take the red mug - no, sorry, not the red one, the green one") == "take the green mug"
    assert framing.reframe("either mug would do - well, no, actually not the blue one") == \
        "either mug would do, not the blue one"


# --- board words: a corner with "next to", the place said first -------------------------------
CORNERS = [
    ("which thing is nearest to the bottom-left corner", [13]),
    ("down in the bottom-left corner there's a mug - that's the one i want", [13]),
    ("in the top right corner there is a teddy, that one", [12]),
    ("take whatever is sitting in the lower-right corner of the table", [15]),
    ("the thing in the bottom right corner", [15]),
    ("the object in the top right corner", [12]),
    ("the mug in the lower left corner", [13]),
    ("the block in the top left corner", [1]),
]


@pytest.mark.parametrize("user", USERS)
def test_corners_said_many_ways(adcg, user):
    _check(adcg, CORNERS, user)


# --- a count said with the colour the person believes it has, hedged --------------------------
def towers_and_rows(user: str) -> Scene:
    """A tall tower at the person's left (1..4 bottom to top: yellow, red, blue, yellow), a short one
    at their right (green 5 under white 6), a long row along the back (7..12, left to right, blue and
    white in turn) and a short orange row at the front (13..15, left to right)."""
    def block(i, color, left, near, z=0.025):
        dx, dy = user_to_robot(left, near, user)
        return SceneObject(i, "block", color, (0.5 + dx, dy, z))
    objs = [block(1 + k, c, 0.2, 0.0, 0.025 + 0.05 * k) for k, c in enumerate(("yellow", "red", "blue", "yellow"))]
    objs += [block(5, "green", -0.2, 0.0), block(6, "white", -0.2, 0.0, 0.075)]
    objs += [block(7 + k, "blue" if k % 2 == 0 else "white", 0.18 - 0.07 * k, -0.2) for k in range(6)]
    objs += [block(13 + k, "orange", 0.07 - 0.07 * k, 0.18) for k in range(3)]
    return Scene(objects=tuple(objs), user=user)


HEDGED = [
    ("on the tall tower, second block from the top - the blue one, if i'm right", [3]),
    ("on the big tower, the second block down from the top - blue, i think", [3]),
    ("second one from my left in that long row, please - i think it's white", [8]),
    ("the second block from the top of the tall tower - it should be blue", [3]),
    ("in the long row the second from my left, white i believe", [8]),
    ("the third block up from the bottom of the tall tower, i think it's blue", [3]),
    ("the top block of the short tower (the white one, if i am right)", [6]),
    ("the block after the red one in the tall tower", [3]),
    ("the long row's third block from the left", [9]),
]


@pytest.mark.parametrize("user", USERS)
def test_a_count_said_with_a_hedged_colour(adcg, user):
    scene = towers_and_rows(user)
    for text, gold in HEDGED:
        g = adcg.ground(text, scene)
        assert list(g.referents) == gold and not g.ambiguous, (user, text, g.referents, g.reason, g.notes)


def test_a_hedged_colour_that_does_not_fit_asks(adcg):
    g = adcg.ground("the second block from the top of the tall tower - the red one, i think", towers_and_rows("front"))
    assert g.ambiguous and "blue" in g.reason and "red" in g.reason
    assert framing.hedged("the blue block, not the red one") == ("the blue block, not the red one", None)


NEGATED_IN_STRUCTURES = [
    ("a yellow block from the tall tower - not the bottom one, the other yellow", [4]),
    ("the yellow block in the tall tower that is not the one at the bottom", [4]),
    ("i'd like the yellow block in the tall stack that is not the one at the bottom - the other yellow, higher up", [4]),
    ("any orange block except the two on the left", [15]),
    ("a white block from the long row, not the left one and not the right one", [10]),
    ("from the long row - not any of the white ones - take the one on the right", [11]),
    ("in the long row, not the white ones, grab the rightmost", [11]),
    ("any block from the long row except the two that are furthest to my left", [9]),
    ("a blue block from the long row, but not either of the two on my left", [11]),
    ("from the short tower, not the green one, take the top", [6]),
]


@pytest.mark.parametrize("user", USERS)
def test_negation_inside_a_structure_and_before_the_command(adcg, user):
    scene = towers_and_rows(user)
    for text, gold in NEGATED_IN_STRUCTURES:
        g = adcg.ground(text, scene)
        assert list(g.referents) == gold and not g.ambiguous, (user, text, g.referents, g.reason, g.notes)


def test_either_of_the_two_excludes_both():
    part = negation.split("a blue block in the row but not either of the two on my left").parts[0]
    assert part.phrase == "the two blocks on my left"


COUNTED_AGAIN = [  # the same structure again, counted from the other end "this time"
    ("now the long row, but counting from the right this time - one, two - the second one", [11]),
    ("the long row again, but this time count from my right: the third one", [10]),
    ("and now the long row, counting from the right this time, the second block", [11]),
    ("so, the long row, but start from the right this time, the fourth block", [9]),
    ("this time count from the right in the long row and take the second block", [11]),
    ("same long row, but from the right end this time: the second block", [11]),
    ("but counting from the right this time, the second block of the long row", [11]),
    ("now the short row, counting from my left this time, the second one", [14]),
]


@pytest.mark.parametrize("user", USERS)
def test_counting_again_from_the_other_end(adcg, user):
    scene = towers_and_rows(user)
    for text, gold in COUNTED_AGAIN:
        g = adcg.ground(text, scene)
        assert list(g.referents) == gold and not g.ambiguous, (user, text, g.referents, g.reason, g.notes)


def labelled_stack(user: str) -> Scene:
    """A stack at the centre, bottom to top: orange 1 (label '4'), white 2 ('2'), orange 3 ('3');
    blue block 4, labelled '1', alone at the person's right."""
    def block(i, color, label, left, z):
        dx, dy = user_to_robot(left, 0.0, user)
        return SceneObject(i, "block", color, (0.5 + dx, dy, z), label=label)
    return Scene(objects=(block(1, "orange", "4", 0.0, 0.025), block(2, "white", "2", 0.0, 0.075),
                          block(3, "orange", "3", 0.0, 0.125), block(4, "blue", "1", -0.2, 0.025)), user=user)


ONE_AS_A_PRONOUN = [  # "the one" is a pronoun; the block labelled 1 takes a cue ("block one", "the 1")
    ("the orange block in the stack that is not the one at the bottom", [3]),
    ("take the one on top of the stack", [3]),
    ("the one at the bottom of the stack", [1]),
    ("the one block that is blue", [4]),
    ("the orange one that isn't the one at the bottom", [3]),
    ("block one", [4]),
    ("the 1", [4]),
    ("number one", [4]),
]


@pytest.mark.parametrize("user", ("front", "right"))
def test_the_one_is_a_pronoun_not_the_label_1(adcg, user):
    scene = labelled_stack(user)
    for text, gold in ONE_AS_A_PRONOUN:
        g = adcg.ground(text, scene)
        assert list(g.referents) == gold and not g.ambiguous, (user, text, g.referents, g.reason, g.notes)


def two_blue_mugs(user: str) -> Scene:
    """A medium blue mug 1 at the person's left, a small blue mug 2 at their right, a medium red mug 3 behind."""
    def mug(i, color, size, left, near):
        dx, dy = user_to_robot(left, near, user)
        return SceneObject(i, "mug", color, (0.5 + dx, dy, 0.045), size=size)
    return Scene(objects=(mug(1, "blue", "medium", 0.15, 0.05), mug(2, "blue", "small", -0.15, 0.05),
                          mug(3, "red", "medium", 0.0, -0.15)), user=user)


SIZES_BETWEEN_THEM = [  # neither mug is large nor... the size word is said between the two
    ("either blue mug is fine, except the big one", [2]),
    ("a blue mug, but not the bigger one", [2]),
    ("the blue mug that isn't the large one", [2]),
    ("blue mug, not the big one", [2]),
    ("any blue mug except the little one", [1]),
    ("a blue mug but not the tiny one", [1]),
    ("take a blue mug - not the smaller one", [1]),
    ("either blue mug would do - oh, except the big one. so the other one", [2]),
]


@pytest.mark.parametrize("user", ("front", "behind"))
def test_a_size_excluded_between_two(adcg, user):
    scene = two_blue_mugs(user)
    for text, gold in SIZES_BETWEEN_THEM:
        g = adcg.ground(text, scene)
        assert list(g.referents) == gold and not g.ambiguous, (user, text, g.referents, g.reason, g.notes)
