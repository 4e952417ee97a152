"""Counting from an end said as people say it: a count that stops ("count two from the right", "counting down
two from the top"), the way the count runs ("second one down from the top", "third up from the bottom", "2nd
along from the right"), a tower counted from the table, "next to last from the right" (the second from that
end) with or without its article, a line called a run or a course ("the six-block run", "the back course"),
and a line's direction said with the -ing form ("a column of yellow ones going away from me"). Read by
grounders/adcg/counting.py, grounders/phrasing.py (`line_nouns`, lexicon.LINE_NOUN_SYNONYMS) and
grounders/asides.py (`_RUNNING_LINE`); issue 13. Scenes and phrasings written here, for each place the person
stands."""

import pytest

from tests.grounders.adcg.as_seen import at
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")


def _b(i: int, color: str, xy: tuple[float, float], z: float = 0.025) -> SceneObject:
    return SceneObject(i, "block", color, (*xy, z))


def _row_column_tower(user: str) -> Scene:
    """As the person sees it: a row of five along the back (1..5 from their left), a column of four yellow
    blocks on their right (6 nearest .. 9 farthest), a five-high tower on their left (10 at the bottom .. 14)."""
    objs = [_b(1 + k, c, at(0.16 - 0.07 * k, -0.2, user)) for k, c in enumerate(["red", "blue", "green", "white", "red"])]
    objs += [_b(6 + k, "yellow", at(-0.24, 0.16 - 0.07 * k, user)) for k in range(4)]
    objs += [_b(10 + k, c, at(0.22, 0.12, user), 0.025 + 0.05 * k)
             for k, c in enumerate(["black", "red", "blue", "green", "white"])]
    return Scene(objects=tuple(objs), user=user)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("in the back row, count two from the right", 4),
    ("back row: count in three from the left end", 3),
    ("count down two from the top of the tower", 13),
    ("second one down from the top of the tower", 13),
    ("third up from the bottom in the tall stack", 12),
    ("in the stack, the 2nd up from the table", 11),
    ("the fourth block up from the table in the tower", 13),
    ("the 2nd block along from the right in the back row", 4),
    ("counting two from my left in the back row, that one", 2),
])
def test_a_count_that_stops_and_the_way_it_runs(grounder, user, text, gold):
    g = grounder.ground(text, _row_column_tower(user))
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("next to last from the right in the back row", 4),
    ("the next-to-last one from the right of the back row", 4),
    ("the penultimate block from my left in the back row", 2),
    ("grab second to last in the back row, from the left", 4),
    ("second-to-last from my right, back row", 4),
    ("in the yellow column, next to last from the far end", 8),
    ("the next to last block from the top of the tower", 13),
    ("pick next to last from the left in the back row", 2),
    # the end said apart from it: the last but one of that count
    ("take the next-to-last one in the back row, counting from my left", 4),
    ("the block before the last in the back row when i count from the right", 2),
])
def test_next_to_last_from_an_end(grounder, user, text, gold):
    g = grounder.ground(text, _row_column_tower(user))
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the back run, second from the left", 2),
    ("the third block of the run at the back, from the right", 3),
    ("in the five-block run, fourth from the left", 4),
    ("the long run - counting from my left, the fourth", 4),
    ("the run of five, the middle one", 3),
    ("the back course, the block on the right end", 5),
    ("grab the 2nd one from the right in that run at the back", 4),
    ("the run of blocks along the back, first on my left", 1),
])
def test_a_line_called_a_run_or_a_course(grounder, user, text, gold):
    g = grounder.ground(text, _row_column_tower(user))
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("there's a column of yellow ones going away from me - the second one from the far end", 8),
    ("the yellow column heading away from me, second from the near end", 7),
    ("the column of yellow blocks running toward me: the one at the far end", 9),
    ("the line of yellow ones stretching away from me, the third from the near end", 8),
    ("that yellow column, kind of heading away from me - the nearest one", 6),
    ("the back row running from left to right, the second", 2),
    ("the row going across the back, the one on the right end", 5),
    ("the yellow column pointing away from me, third from the far end", 7),
])
def test_how_a_line_runs_said_with_the_ing_form(grounder, user, text, gold):
    g = grounder.ground(text, _row_column_tower(user))
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text", [
    "the blocks run from left to right",
    "of course the white one",
    "the row that runs toward me",
    "it runs along the back",
    "they run across",
])
def test_run_and_course_said_otherwise_stay(text):
    from grounders.phrasing import line_nouns
    assert line_nouns(text) == (text, [])


def test_of_course_is_no_line(grounder):
    g = grounder.ground("of course, the white block in the back row", _row_column_tower("front"))
    assert g.referents == (4,) and not g.ambiguous, g


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the tower on my left get the top one", 14),
    ("the stack near me take its bottom block", 10),
    ("the back row grab the one on the right end", 5),
    ("the yellow column pick up the far end one", 9),
    ("the row at the back give me the second from the left", 2),
    ("that tall stack take the one second from the top", 13),
    ("the yellow column on my right hand me the nearest one", 6),
    ("the long row at the back please take the middle block", 3),
])
def test_a_structure_then_its_member_with_no_break(grounder, user, text, gold):
    g = grounder.ground(text, _row_column_tower(user))
    assert g.referents == (gold,) and not g.ambiguous, g
