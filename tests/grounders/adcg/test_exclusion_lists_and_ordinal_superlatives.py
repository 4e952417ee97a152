"""Negation and counting as people say them (issue 13), each meaning in many realisations of our own,
on tables of our own seen from several sides: several denials said with their verb again ("isn't
red and isn't at an end"), the speaker's remark after the excluded words ("not green - well, I've
had my fill of green"), letters said as names ("not A or I"), the places next to an end ("not at an
end and not next to one", "not the one beside the right end"), "side by side" among the candidates,
"one of the red ones", an ordinal on a superlative ("the second nearest", "2nd-leftmost") and an
ordinal said after its structure ("the block in the left row that's second from the right").

The table, in the person's view (left to right, near to far): a back row of six blocks 1..6 (red,
blue, red, green, red, blue), every one with a letter (A, I, K, O, T, Z); a front row of five blocks
7..11 (green, yellow, green, green, white) where 9 and 10 stand side by side and 7, 8, 9 keep a wider
spacing; a column of four blocks 12..15 on the right (yellow, yellow, white, yellow from near to
far); a mug (16) on the far left."""

import pytest

from grounders import GROUNDERS
from grounders.adcg import counting, negation
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "left", "behind", "right")
LETTERS = ("A", "I", "K", "O", "T", "Z")


def thing(i: int, kind: str, color: str, user: str, left: float, near: float, label: str | None = None) -> SceneObject:
    """Object `i` `left` m to the person's left of the table centre and `near` m toward them."""
    dx, dy = user_to_robot(left, near, user)
    return SceneObject(i, kind, color, (0.5 + dx, dy, 0.045 if kind == "mug" else 0.025), label=label)


def table(user: str) -> Scene:
    back = ("red", "blue", "red", "green", "red", "blue")
    objs = [thing(1 + k, "block", c, user, 0.2 - 0.075 * k + (0.004 if k % 2 else -0.003), -0.14 + 0.006 * k, LETTERS[k])
            for k, c in enumerate(back)]
    front = (("green", 0.21), ("yellow", 0.12), ("green", 0.03), ("green", -0.025), ("white", -0.11))
    objs += [thing(7 + k, "block", c, user, lft, 0.1 + 0.004 * k) for k, (c, lft) in enumerate(front)]
    col = ("yellow", "yellow", "white", "yellow")
    objs += [thing(12 + k, "block", c, user, -0.3 + 0.003 * k, 0.16 - 0.08 * k) for k, c in enumerate(col)]
    objs.append(thing(16, "mug", "red", user, 0.33, 0.02))
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


def _check(adcg, cases, user):
    scene = table(user)
    wrong = []
    for text, gold in cases:
        g = adcg.ground(text, scene)
        if sorted(g.referents) != sorted(gold) or g.ambiguous:
            wrong.append((text, gold, list(g.referents), g.ambiguous, g.reason))
    assert not wrong, (user, wrong)


# --- several denials, each with its verb again; a remark after them -------------------------------
DENIALS = [
    ("the block in the front row that isn't green and isn't at an end", [8]),
    ("a block from the front row which is not green and is not yellow", [11]),
    ("in the back row, the block that's not red and that's not blue", [4]),
    ("pick up the back row block that is not red, is not green and is not next to the left end", [6]),
    ("the front row block that isn't green, isn't white", [8]),
    ("grab a block in the back row that's neither red nor blue", [4]),
    ("the block in the back row that isn't red or blue - well, there's just the one", [4]),
    ("a block in the front row but not a green one, I've had my fill of green", [8, 11]),
    ("any block in the back row except the red ones and except the blue ones", [4]),
    ("a cube of the back row that is not red, not blue, just the one", [4]),
]


@pytest.mark.parametrize("user", USERS)
def test_several_denials_and_remarks(adcg, user):
    cases = [(t, g) for t, g in DENIALS if len(g) == 1]
    _check(adcg, cases, user)
    scene = table(user)
    for text, gold in DENIALS:
        if len(gold) > 1:  # any of them will do
            g = adcg.ground(text, scene)
            assert len(g.referents) == 1 and g.referents[0] in gold and not g.ambiguous, (user, text, g.referents)


def test_a_remark_after_the_excluded_words_is_no_part_of_them():
    for text, colors in [("the block that is not green well i have had enough green", ("green",)),
                         ("a mug but not a red one i really hate red", ("red",)),
                         ("the cube that is not blue please", ("blue",)),
                         ("the cube that is not yellow thanks", ("yellow",)),
                         ("the block that is not white just the one", ("white",))]:
        n = negation.split(text)
        assert [p.kind for p in n.parts] == ["attributes"] and n.parts[0].colors == colors, (text, n)
    n = negation.split("the block that is not touching one as well")  # "as well" is said of the exclusion
    assert [p.kind for p in n.parts] == ["predicate"]


# --- letters said as names ------------------------------------------------------------------------
LETTER_CASES = [
    ("a red block in the back row but not A or K", [5]),
    ("the blue one in the back row that isn't I", [6]),
    ("one of the blue ones in the back row, not Z", [2]),
    ("the back row red block that's not an A and not a T", [3]),
    ("a block from the back row thats not I, K, O, T or A", [6]),  # "A, I": "a" before a letter is an article
    ("any back row block except A and Z and I and K and T", [4]),
    ("the red one in the back row which is not a K nor an A", [5]),
    ("a blue block of the back row, but not the I", [6]),
]


@pytest.mark.parametrize("user", USERS)
def test_letters_as_names(adcg, user):
    _check(adcg, LETTER_CASES, user)


def test_letters_are_names_only_where_alone():
    assert negation.exclusion("a or z", "block").names == ("a", "z")
    assert negation.exclusion("an o", "block").names == ("o",)
    assert negation.exclusion("a red one", "block").kind == "attributes"


# --- next to an end, one end said -----------------------------------------------------------------
ENDS = [
    ("the back row block that's not at an end and not next to one", [3, 4]),
    ("a block in the back row that isn't on either end and isn't beside an end", [3, 4]),
    ("any block of the back row except the ends and the ones next to the ends", [3, 4]),
    ("a red block in the back row, not at the left end", [3, 5]),
    ("the red block in the back row that is not at the left end and not next to the right end", [3]),
    ("in the back row, not an end block and not the one next to the right end, the red one", [3]),
    ("the blue one in the back row that's not at the right end", [2]),
    ("a back row block not one in from the end and not at an end, the green one", [4]),
    ("the red back row block that isn't next to either end", [1, 5]),
]


@pytest.mark.parametrize("user", USERS)
def test_next_to_an_end(adcg, user):
    scene = table(user)
    for text, gold in ENDS:
        g = adcg.ground(text, scene)
        if len(gold) == 1:
            assert list(g.referents) == gold and not g.ambiguous, (user, text, g.referents, g.reason, g.notes)
        else:  # several are left: any of them, or asked among them
            assert set(g.referents) <= set(gold) and g.referents, (user, text, g.referents, g.notes)


def test_end_sides_and_depths():
    e = negation.exclusion("the one next to the right end", "block")
    assert (e.kind, e.side, e.depth) == ("ends", "right", (2,))
    e = negation.exclusion("at my end", "block")
    assert (e.kind, e.side) == ("ends", "near")
    n = negation.split("the block that is not at an end and not next to one")
    assert [(p.kind, p.depth) for p in n.parts] == [("ends", (1,)), ("ends", (2,))]


# --- side by side among the candidates; one of a set ----------------------------------------------
SIDE_BY_SIDE = [
    ("a green block in the front row but not either of the two that sit side by side", [7]),
    ("one of the green ones in the front row - not the two side by side, the other green", [7]),
    ("the green one in the front row that is not one of the ones side by side", [7]),
    ("the front row green block, not the side by side ones", [7]),
    ("of the front row greens, not the pair side by side", [7]),
    ("the front row green which isn't side by side with another green", [7]),
    ("a green one from the front row, except the two standing side by side", [7]),
    ("one of the greens in the front row, but not the two lying side by side", [7]),
]


@pytest.mark.parametrize("user", USERS)
def test_side_by_side_among_the_candidates(adcg, user):
    _check(adcg, SIDE_BY_SIDE, user)


ONE_OF = [
    ("one of the yellow ones in the column", [12, 13, 15]),
    ("pick up one of the yellow blocks in the column", [12, 13, 15]),
    ("grab any of the green blocks in the front row", [7, 9, 10]),
    ("one of the blue cubes in the back row", [2, 6]),
    ("either of the blue ones in the back row", [2, 6]),
    ("take one of the red blocks from the back row", [1, 3, 5]),
    ("pick me up one of the white ones in the column", [14]),
    ("pick me up the white block in the front row", [11]),
]


@pytest.mark.parametrize("user", USERS)
def test_one_of_a_set(adcg, user):
    scene = table(user)
    for text, gold in ONE_OF:
        g = adcg.ground(text, scene)
        assert g.referents and set(g.referents) <= set(gold), (user, text, g.referents, g.notes)


# --- an ordinal on a superlative; an ordinal after its structure -----------------------------------
SUPERLATIVES = [
    ("the second nearest block in the column", [13]),
    ("2nd-closest of the four in the column", [13]),
    ("the second farthest block in the column", [14]),
    ("the 2nd furthest of the 4 in the column", [14]),
    ("the third nearest one in the column", [14]),
    ("the second leftmost block in the back row", [2]),
    ("the 2nd-rightmost block of the back row", [5]),
    ("the third leftmost in the back row", [3]),
    ("the second closest to me in the column", [13]),
    ("the 3rd rightmost block in the back row", [4]),
]


@pytest.mark.parametrize("user", USERS)
def test_ordinal_on_a_superlative(adcg, user):
    _check(adcg, SUPERLATIVES, user)


AFTER_STRUCTURE = [
    ("the block in the back row that's second from the right", [5]),
    ("the block in the column that is second from the far end", [14]),
    ("the cube in the back row which is third from the left", [3]),
    ("the block in the back row that's, um, like second from my left", [2]),
    ("the one in the column that is, uh, second from the near end", [13]),
    ("the blue block that's maybe second from my left in the back row", [6]),
    ("the yellow block that is like second from the far end in the column", [13]),
    ("the block of the back row that's kind of third from the right", [4]),
]


@pytest.mark.parametrize("user", USERS)
def test_ordinal_after_its_structure(adcg, user):
    _check(adcg, AFTER_STRUCTURE, user)


def test_the_rewrites_leave_a_landmark_ranking_alone():
    assert counting.rewrite("the 2nd closest cube to the bowl")[0] == "the 2nd closest cube to the bowl"
    assert counting.rewrite("the second nearest mug")[0] == "the nearest but one mug"
    assert counting.rewrite("the third leftmost block in the row")[0] == "the third block from the left in the row"


# --- an ordinal counted over a set said with "of" -------------------------------------------------
OF_A_SET = [
    ("the third of the reds in the back row counting from the left", [5]),
    ("the second of the blue ones in the back row from my right", [2]),
    ("of the reds in the back row, the second from the left", [3]),
    ("the last of the yellow blocks in the column from the near end", [15]),
    ("the first of the greens in the front row from the right", [10]),
    ("of the red ones in the back row take the last one from the left", [5]),
    ("the second of the green blocks in the front row from my left", [9]),
    ("among the yellows in the column, the second from the near end", [13]),
    ("the 2nd of the reds along the back row, counting from the right", [3]),
]


@pytest.mark.parametrize("user", USERS)
def test_ordinal_of_a_set(adcg, user):
    _check(adcg, OF_A_SET, user)


# --- counting from the end a landmark names: the landmark itself is never counted ------------------
LANDMARK_END = [
    ("second from the mug end of the front row", [8]),
    ("the second block from the mug end of the front row", [8]),
    ("in the front row, the second one counting from the mug", [8]),
    ("the third one from the end by the mug in the front row", [9]),
    ("counting from the mug, the second in the front row", [8]),
    ("the first one from the mug end of the front row", [7]),
    ("the second one starting at the mug in the front row", [8]),
    ("the third one in the front row counting from the end where the mug is", [9]),
]


@pytest.mark.parametrize("user", USERS)
def test_landmark_end_is_not_counted(adcg, user):
    _check(adcg, LANDMARK_END, user)


def test_ordinal_of_a_set_rewrites():
    assert counting.rewrite("the third of the red in the row")[0] == "the third red one in the row"
    assert counting.rewrite("the last of the yellow blocks in the column")[0] == "the last yellow block in the column"
    assert counting.rewrite("the middle of the row")[0] == "the middle of the row"  # a place, not a count
    # a colour before a structure's noun names the structure, not a set
    assert counting.rewrite("the block in the middle of the blue stack")[0] == "the block in the middle of the blue stack"


# --- a set excluded by its place ------------------------------------------------------------------
RELATED = [
    ("a block in the front row, but not the ones near the mug", [8, 9, 10, 11]),
    ("any front row block except the blocks next to the mug", [8, 9, 10, 11]),
    ("a green block in the front row but not the green ones by the mug", [9, 10]),
    ("a block of the column that isn't one of the yellow blocks in front of the white one in the column", [14, 15]),
    ("the front row white block, not the ones beside the mug", [11]),
    ("a front row block, excluding the ones that are close to the mug", [8, 9, 10, 11]),
    ("a column block except the ones behind the white block in the column", [12, 13, 14]),
    ("pick any yellow block in the column apart from the yellow ones behind the column's white one", [12, 13]),
]


@pytest.mark.parametrize("user", USERS)
def test_a_set_excluded_by_its_place(adcg, user):
    scene = table(user)
    for text, gold in RELATED:
        g = adcg.ground(text, scene)
        assert len(g.referents) == 1 and g.referents[0] in gold and not g.ambiguous, (user, text, g.referents, g.notes)


# --- what is meant said after the exclusions ("..., the other mug") --------------------------------
def mugs(user: str) -> Scene:
    """Three mugs in a loose line across the person's view, left to right: a big red one (1), a small
    green one (2), a medium blue one (3); a red block (4) and a green bowl (5) behind them."""
    objs = [SceneObject(1, "mug", "red", (0.0, 0.0, 0.05), size="large"),
            SceneObject(2, "mug", "green", (0.0, 0.0, 0.04), size="small"),
            SceneObject(3, "mug", "blue", (0.0, 0.0, 0.045), size="medium")]
    placed = []
    for o, (lft, near) in zip(objs, ((0.18, 0.1), (0.0, 0.12), (-0.19, 0.09))):
        dx, dy = user_to_robot(lft, near, user)
        placed.append(SceneObject(o.id, o.kind, o.color, (0.5 + dx, dy, o.position[2]), size=o.size))
    for i, kind, color, (lft, near) in ((4, "block", "red", (0.1, -0.15)), (5, "bowl", "green", (-0.12, -0.16))):
        dx, dy = user_to_robot(lft, near, user)
        placed.append(SceneObject(i, kind, color, (0.5 + dx, dy, 0.025 if kind == "block" else 0.03)))
    return Scene(objects=tuple(placed), user=user)


THE_OTHER = [
    ("not the big mug and not the little one, the other mug", [3]),
    ("not the red mug, not the green one - the other mug", [3]),
    ("don't take the red mug, take the other mug that isn't green", [3]),
    ("not the red one, the blue mug", [3]),
    ("not the large mug nor the small one; the remaining mug", [3]),
    ("the mug - not the red one, not the green one, the other", [3]),
    ("a mug, but not the big one and not the tiny one", [3]),
    ("not the blue mug and not the red one, the other mug", [2]),
    ("pick up the mug that isn't big and isn't small", [3]),
]


@pytest.mark.parametrize("user", USERS)
def test_the_other_after_the_exclusions(adcg, user):
    scene = mugs(user)
    wrong = []
    for text, gold in THE_OTHER:
        g = adcg.ground(text, scene)
        if list(g.referents) != gold or g.ambiguous:
            wrong.append((text, gold, list(g.referents), g.ambiguous, g.reason))
    assert not wrong, (user, wrong)
