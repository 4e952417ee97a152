"""Counting said aloud, structures named by a size rank, and a line's ends excluded (issue 13), on
tables of our own, from several sides, laid out by hand (uneven spacing, a slight skew):

- counting aloud: "count from my left: one, two, three - that one", "let's count together from the
  right ... that's the one", "start at the left end and count", "count up the tower from the table":
  the last number counted is the ordinal where no ordinal is said, and the end and structure stay;
- a size rank: "the medium tower", "the second tallest stack", "the tower of medium height", "the
  row that's neither the longest nor the shortest": named by its count when the scene makes it one;
- a line's ends: "the blue block in the back row that isn't on an end" is not at an end of the row
  (the blue ones' own extremes are not the ends people mean), "not an end block", "at either end of
  the column"; "not the red mug, the other one"; "... and is green"; "the biggest group's yellow block".

Scene A, in the person's view: a back row of six (1..6, left to right: red blue green yellow white
red), a column of four on the right (7..10, far to near: blue green blue blue), a tower of three on
the left front (11 red, 12 green, 13 yellow, bottom up), a tower of two in the middle front (14
blue, 15 white), a red mug (16) in the middle and a blue mug (17) at the front right.
Scene B: three towers, left to right, four (1..4), two (5, 6) and three (7..9) high; a front row of
five (10..14), a back row of three (15..17) and a row of four on the right (18..21).
"""

import pytest

from grounders import GROUNDERS
from grounders.adcg import exclusions, framing, ranked
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "left", "behind", "right")
Z = {"block": 0.025, "mug": 0.045}


def thing(i: int, kind: str, color: str, user: str, left: float, near: float, z: float | None = None) -> SceneObject:
    """Object `i` `left` m to the person's left of the table centre and `near` m toward them."""
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, kind, color, (0.5 + dx, dy, Z[kind] if z is None else z))


def scene_a(user: str) -> Scene:
    colors = ("red", "blue", "green", "yellow", "white", "red")
    gaps = (0.0, 0.062, 0.128, 0.19, 0.258, 0.322)  # uneven, as laid by hand
    objs = [thing(1 + k, "block", c, user, 0.20 - g, -0.18 + 0.01 * k) for k, (c, g) in enumerate(zip(colors, gaps))]
    objs += [thing(7 + k, "block", c, user, -0.25 + 0.004 * k, -0.06 + 0.066 * k)
             for k, c in enumerate(("blue", "green", "blue", "blue"))]
    objs += [thing(11 + k, "block", c, user, 0.22, 0.12, 0.025 + 0.05 * k) for k, c in enumerate(("red", "green", "yellow"))]
    objs += [thing(14 + k, "block", c, user, 0.05, 0.14, 0.025 + 0.05 * k) for k, c in enumerate(("blue", "white"))]
    objs += [thing(16, "mug", "red", user, -0.08, 0.02), thing(17, "mug", "blue", user, -0.14, 0.27)]
    return Scene(objects=tuple(objs), user=user)


def scene_b(user: str) -> Scene:
    objs, i = [], 1
    for left, colors in ((0.2, ("red", "blue", "green", "white")), (0.0, ("yellow", "red")),
                         (-0.2, ("green", "white", "blue"))):
        for k, c in enumerate(colors):
            objs.append(thing(i, "block", c, user, left, -0.02, 0.025 + 0.05 * k))
            i += 1
    for k in range(5):
        objs.append(thing(i, "block", "blue", user, 0.25 - 0.06 * k, 0.22 + 0.005 * k))
        i += 1
    for k in range(3):
        objs.append(thing(i, "block", "red", user, 0.22 - 0.065 * k, -0.22))
        i += 1
    for k in range(4):
        objs.append(thing(i, "block", "yellow", user, -0.12 - 0.06 * k, -0.22 + 0.004 * k))
        i += 1
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


def _check(adcg, scene, cases):
    for text, gold in cases:
        g = adcg.ground(text, scene)
        assert sorted(g.referents) == gold and not g.ambiguous, (scene.user, text, g.referents, g.reason, g.notes)


# --- counting said aloud: the last number is the ordinal where none is said -------------------------
ALOUD = [
    ("in the back row count from my left: one, two, three - that third one", [3]),
    ("back row, count from the right... one, two, and give me the second", [5]),
    ("let's count from the left end of the back row: one, two - the second one please", [2]),
    ("now let us count together from my right along the back row, one, two, three, that's the one", [4]),
    ("count them in the back row from the left, one two three four, the fourth", [4]),
    ("the back row - counting from my right, one, two - grab that second one", [5]),
    ("start at the left end of the back row and count: one, two, three. take that one", [3]),
    ("count down the tall tower from the top: one, two - that second block", [12]),
    ("count up the tall tower from the table, one, two, the second block for me", [12]),
    ("in the column, count from my end: one, two, and stop there. that block", [9]),
    ("the column, from the far end: one, two, three, pick the third", [9]),
    ("from my left in the back row, one, two, three, four, five - the fifth, please", [5]),
]


@pytest.mark.parametrize("user", USERS)
def test_counting_aloud_names_the_one_the_count_stops_on(adcg, user):
    _check(adcg, scene_a(user), ALOUD)


@pytest.mark.parametrize("said, read", [
    ("count from my left: one, two, three, that's the one", "the third one from my left"),
    ("start at the far end of the column and count: one, two. that one", "in the column, the second one from the far end"),
    ("let's count together from my right: one, two - the second block", "the second block from my right"),
    ("count up the short tower from the table, one, two", "the short tower, the second one from the bottom"),
])
def test_counting_aloud_reads_as_an_ordinal(said, read):
    assert framing.reframe(said) == read


def test_a_count_after_its_ordinal_only_confirms_it():
    assert framing.reframe("second from my left in the back row - count them, one, two, that's the one") == \
        "second from my left in the back row"


# --- a structure named by its size rank ----------------------------------------------------------
RANKS = [
    ("the medium tower's top block", [9]),
    ("the top of the middle-sized stack", [9]),
    ("the medium-height tower, its top block", [9]),
    ("the top block of the second tallest tower", [9]),
    ("the second-highest stack, top cube", [9]),
    ("the middle block of the tower of medium height", [8]),
    ("the top block of the tower that is neither the tallest nor the shortest", [9]),
    ("grab the bottom block of the 2nd biggest pile", [7]),
    ("the second shortest tower's top", [9]),
    ("the rightmost block of the medium-length row", [21]),
    ("the second longest row, its leftmost block", [18]),
    ("from the row of medium length take the block at the left end", [18]),
]


@pytest.mark.parametrize("user", USERS)
def test_a_size_rank_names_the_structure_by_its_count(adcg, user):
    _check(adcg, scene_b(user), RANKS)


def test_a_size_rank_the_scene_does_not_settle_is_left_as_said():
    scene = scene_a("front")  # two towers: no medium one
    assert ranked.rewrite("the medium tower's top block", scene) == ("the medium tower's top block", [])
    assert ranked.rewrite("the block in the middle row", scene_b("front"))[0] == "the block in the middle row"
    assert ranked.rewrite("the second tallest tower", scene_b("front"))[0] == "the tower of 3"


# --- a line's ends, the other one, and what is said after the exclusion ---------------------------
ENDS = [
    ("a blue block in the column that is not on an end", [9]),
    ("in the column, a blue one not at an end", [9]),
    ("blue block from the column, not an end block", [9]),
    ("the column's blue block that isn't at the end", [9]),
    ("the blue cube of the column which isn't at either end of it", [9]),
    ("in the back row a block that isn't at either end and is green", [3]),
    ("the red block in the back row that's not on an end", []),
    ("a red one in the back row, not the left one, the other red", [6]),
    ("not the red mug, the other one", [17]),
    ("the block that is not in a tower and is yellow", [4]),
    ("the biggest group's yellow block", [4]),
    ("the column's green one", [8]),
]


@pytest.mark.parametrize("user", USERS)
def test_a_lines_ends_the_other_one_and_what_follows(adcg, user):
    scene = scene_a(user)
    for text, gold in ENDS:
        g = adcg.ground(text, scene)
        if gold:
            assert sorted(g.referents) == gold and not g.ambiguous, (user, text, g.referents, g.reason, g.notes)
        else:  # both reds stand at the row's ends: nothing is left, and it says so
            assert not g.referents or g.ambiguous or g.reason, (user, text, g.referents, g.notes)


def test_candidates_in_one_line_lose_that_lines_ends():
    scene = scene_a("front")
    assert exclusions._ends([7, 9, 10], scene) == {7, 10}
    assert exclusions._ends([2, 6], scene) == {6}  # the blue and the red one: the red stands at the row's end


# --- a structure picked by size among those just introduced, its noun left out ---------------------
ELIDED = [
    ("two towers here; the taller of the two, the top block of it", [13]),
    ("there are two stacks. take the shorter one, and from that the bottom block", [14]),
    ("I see two towers, a tall one and a short one - the shorter of them, its top", [15]),
    ("two stacks, one big and one small; the bigger one, give me the middle block", [12]),
    ("there's two towers: the smaller of those, the block on top", [15]),
    ("two towers - grab the taller one, then from it the top cube", [13]),
    ("you've got two stacks there, the shorter of the two, bottom block please", [14]),
    ("a couple of towers, the tallest of them, the middle one", [12]),
]


@pytest.mark.parametrize("user", USERS)
def test_the_taller_of_the_two_names_the_structures_just_introduced(adcg, user):
    _check(adcg, scene_a(user), ELIDED)


def test_the_introduction_goes_and_its_words_stay():
    assert framing.reframe("two green stacks, one tall and one stubby; the taller of the two, the top block of it") == \
        "the taller green stack, the top block of it"
    assert framing.reframe("there are two lines of red blocks, take the longer one, and from that the first block") == \
        "the longer line of red blocks, take the first block"


# --- the verb said last; an ordinal "on the left of" a row -----------------------------------------
VERB_LAST = [
    ("2nd from the right in the back row, grab it", [5]),
    ("the third from my left in the back row - pick it up please", [3]),
    ("second block from the left of the back row, take that one", [2]),
    ("the top block of the tall tower, lift it", [13]),
    ("the green one in the column, get it for me", [8]),
    ("the back row's fourth block from the left, grab that", [4]),
    ("leftmost cube in the back row... take it then", [1]),
    ("the bottom block of the short tower - pick that one up", [14]),
]
ON_THE_SIDE = [
    ("last one on the left of the back row", [1]),
    ("the first block on the right of the back row", [6]),
    ("the second one on the left side of the back row", [2]),
    ("the last cube on the right end of the back row", [6]),
    ("in the back row, the third block on my right", [4]),
    ("the 2nd cube on the left in the back row", [2]),
    ("the back row, second one to the right", [5]),
    ("the fourth block on the left of the back row", [4]),
]


@pytest.mark.parametrize("user", USERS)
def test_a_verb_said_last_is_the_command(adcg, user):
    scene = scene_a(user)
    _check(adcg, scene, VERB_LAST)
    for text, _ in VERB_LAST:
        assert adcg.ground(text, scene).action == "pick", text


@pytest.mark.parametrize("user", USERS)
def test_an_ordinal_on_a_side_of_a_row_counts_from_that_side(adcg, user):
    _check(adcg, scene_a(user), ON_THE_SIDE)


# --- next to the top, steps down from the top, a filler inside the clause, terse structure first ----
NEXT_TO_TOP = [
    ("the tall tower, the next-to-top one", [12]),
    ("the next to top block of the tall stack", [12]),
    ("in the tall tower the block just below the top", [12]),
    ("the cube right under the top one in the tall tower", [12]),
    ("the block one down from the top of the tall tower", [12]),
    ("grab the one that's, like, one up from the bottom of the tall stack", [12]),
    ("the tall tower's next-to-bottom block", [12]),
    ("on the tall tower, the one above the bottom one", [12]),
]
HESITANT_AND_TERSE = [
    ("the block that's, um, second from my left in the back row", [2]),
    ("the one that is, like, third from the right in the back row", [4]),
    ("back row the green one", [3]),
    ("short tower the top of it", [15]),
    ("column the block at the far end", [7]),
    ("the next to last one on the right end of the back row", [5]),
]


@pytest.mark.parametrize("user", USERS)
def test_next_to_the_top_and_steps_from_an_end(adcg, user):
    _check(adcg, scene_a(user), NEXT_TO_TOP)


@pytest.mark.parametrize("user", USERS)
def test_a_filler_inside_a_clause_and_a_terse_structure_first(adcg, user):
    _check(adcg, scene_a(user), HESITANT_AND_TERSE)


def test_steps_from_an_end_count_one_more():
    from grounders.adcg import counting
    assert counting.rewrite("the block two down from the top of the tower")[0] == "the third block from the top of the tower"
    assert counting.rewrite("the next-to-top one")[0] == "the second one from the top"


# --- a structure said by its size with its noun left out ("the tall one") -------------------------
SIZED_ONE = [
    ("3rd from the top of the tall one", [11]),
    ("the 2nd from the top of the taller one", [12]),
    ("second from the bottom of the short one", [15]),
    ("the top one of the tall one", [13]),
    ("fourth from my left in the long one", [4]),
    ("the 2nd one from the right in the long crooked one", [5]),
    ("third from the left of the longer one", [3]),
    ("the block second from my right in the long one", [5]),
]


@pytest.mark.parametrize("user", USERS)
def test_the_tall_one_is_a_tower_and_the_long_one_a_line_when_counted(adcg, user):
    _check(adcg, scene_a(user), SIZED_ONE)


def test_a_sized_one_not_counted_is_left_alone():
    from grounders.adcg import counting
    assert counting.rewrite("the mug next to the tall one")[0] == "the mug next to the tall one"
    assert counting.rewrite("the block in the long one")[0] == "the block in the long one"
