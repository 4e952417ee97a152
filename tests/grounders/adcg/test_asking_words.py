"""Over-asking from words that pick nothing out (issue 13): chat slang and polite frames, a self-repair
opened by "wait", a row or column named "rank", "file" or "lane", a dropped g ("sittin'"), a slip in
"would", a scene-setting "taking X, ...", "around" a landmark, an unknown modifier of the only object of its
colour and kind, a member picked by its place in "the row closest to me", a size said in a relative
clause ("the cup that's smaller"). Each class is said in several ways of the test's own, on tables
laid here as the person sees them (from the front, their left side and behind, rows not quite even);
the versions where the words fit more than one object, or hold a word no reader knows, still ask."""

from dataclasses import replace

import pytest

from grounders.discourse import repair
from grounders.lexicon import symbol_vocabulary
from grounders.normalize import normalize
from world.scene import Scene

from . import as_seen

USERS = ("front", "left", "behind")


def obj(i, kind, colour, right, toward, user, z=0.025):
    """An object `right` m to the person's right of the table centre and `toward` m toward them."""
    return as_seen.obj(i, kind, colour, -right, toward, user, z=z)


def _table(user: str) -> Scene:
    """A far rank of four red blocks (1-4, the person's left to right, a little uneven), a near rank of three
    blue ones (5-7), a lone green block (8) on their right and a yellow mug (9) on their left."""
    far = [obj(i + 1, "block", "red", lx, -0.12 + dz, user) for i, (lx, dz) in
           enumerate(((-0.16, 0.0), (-0.07, 0.008), (0.03, -0.006), (0.14, 0.004)))]
    near = [obj(5 + i, "block", "blue", lx, 0.10 + dz, user) for i, (lx, dz) in
            enumerate(((-0.11, 0.0), (0.0, -0.007), (0.12, 0.005)))]
    return Scene(objects=(*far, *near, obj(8, "block", "green", 0.31, 0.0, user),
                          obj(9, "mug", "yellow", -0.31, 0.02, user, z=0.045)), user=user)


@pytest.fixture(scope="module", params=USERS)
def table(request) -> Scene:
    return _table(request.param)


def _acts(grounder, text, scene, gold):
    g = grounder.ground(text, scene)
    assert g.referents == gold and not g.ambiguous, g


def _asks(grounder, text, scene):
    g = grounder.ground(text, scene)
    assert g.ambiguous, g
    return g


# --- chat slang and hedges ------------------------------------------------------------------------

@pytest.mark.parametrize("text, gold", [
    ("ngl grab the green block", (8,)), ("lowkey want the yellow mug", (9,)), ("get the green one gg", (8,)),
    ("tbh the yellow mug pls", (9,)), ("bruh just take the green cube", (8,)), ("the green block fr", (8,)),
    ("btw pick up the yellow mug lol", (9,)), ("omg the leftmost red block, imo", (1,)),
    ("highkey need the rightmost blue one smh", (7,)),
])
def test_chat_slang_picks_nothing_out(grounder, table, text, gold):
    _acts(grounder, text, table, gold)


@pytest.mark.parametrize("text", ["ngl grab the blue block", "lowkey want a red one tbh", "the blue cube gg"])
def test_slang_around_a_description_of_several_still_asks(grounder, table, text):
    _asks(grounder, text, table)


def test_slang_next_to_an_unknown_word_still_asks_about_it(grounder, table):
    g = _asks(grounder, "ngl grab the striped block", table)
    assert "'striped'" in (g.reason or ""), g


# --- polite frames --------------------------------------------------------------------------------

@pytest.mark.parametrize("text, gold", [
    ("Be good enough to take the green block.", (8,)), ("be so good as to lift the yellow mug", (9,)),
    ("Would you be so kind as to pick up the green block?", (8,)), ("good enough to grab the yellow mug, thanks", (9,)),
    ("be kind enough to take the green cube", (8,)), ("Be so kind as to fetch the mug.", (9,)),
    ("be good enough to get me the leftmost red block", (1,)),
    ("Be good enough to take the rightmost blue block.", (7,)),
])
def test_polite_frames_pick_nothing_out(grounder, table, text, gold):
    _acts(grounder, text, table, gold)


@pytest.mark.parametrize("said", ["be good enough to take the cube", "the good one", "good, now the block"])
def test_good_is_never_a_slip_of_gold(said):
    n = normalize(said, symbol_vocabulary())
    assert "gold" not in n.text.split() and not n.unsure, n


def test_a_polite_frame_around_two_that_fit_still_asks(grounder, table):
    _asks(grounder, "Be good enough to take the red block.", table)


# --- "wait" opening a self-repair -------------------------------------------------------------------

@pytest.mark.parametrize("text, gold", [
    ("grab the 3rd red from the left wait no the 2nd", (2,)), ("the red block, wait, the green block", (8,)),
    ("take the green block wait no the yellow mug", (9,)), ("the leftmost red one... wait, the rightmost", (4,)),
    ("pick the second red block wait sorry the third", (3,)), ("the yellow mug - wait - the green block", (8,)),
    ("the leftmost blue wait no the rightmost blue", (7,)), ("get the 4th red wait the first", (1,)),
])
def test_wait_opens_a_self_repair(grounder, table, text, gold):
    _acts(grounder, text, table, gold)


def test_a_repair_to_a_description_of_several_still_asks(grounder, table):
    _asks(grounder, "the green block wait no the blue block", table)


@pytest.mark.parametrize("text", ["wait for it, the red mug", "the red mug", "wait here"])
def test_wait_without_a_correction_repairs_nothing(text):
    assert repair(text) == (text, None)


# --- rank, file and lane: a row, a column, a line --------------------------------------------------

@pytest.mark.parametrize("text, gold", [
    ("the leftmost block of the far rank", (1,)), ("second from my left in the back rank", (2,)),
    ("in the near rank, the middle one", (6,)), ("Along the front rank, the rightmost block.", (7,)),
    ("the block at the right end of the far rank", (4,)), ("the third block of the back lane from the left", (3,)),
    ("the middle of the near lane", (6,)), ("the leftmost block in the rank closest to me", (5,)),
    ("Set the leftmost block of the near rank on the green block.", (5,)),
])
def test_a_rank_or_a_lane_is_a_row(grounder, table, text, gold):
    _acts(grounder, text, table, gold)


@pytest.mark.parametrize("text", ["the blue block in the near rank", "a red one of the back lane",
                                  "the red block from the far rank"])
def test_several_in_a_rank_still_ask(grounder, table, text):
    _asks(grounder, text, table)


@pytest.fixture(scope="module", params=USERS)
def files(request) -> Scene:
    """Two files running away from the person: green blocks (1-3, near to far) on their right, white ones
    (4-6) on their left, the left file a little skewed."""
    user = request.param
    right = [obj(1 + i, "block", "green", 0.18, 0.12 - 0.1 * i, user) for i in range(3)]
    left = [obj(4 + i, "block", "white", -0.16 - 0.012 * i, 0.12 - 0.11 * i, user) for i in range(3)]
    return Scene(objects=(*right, *left), user=user)


@pytest.mark.parametrize("text, gold", [
    ("the nearest block of the right file", (1,)), ("in the file on my left, the farthest one", (6,)),
    ("the middle one of the green file", (2,)), ("take the back block of the white file", (6,)),
])
def test_a_file_is_a_column(grounder, files, text, gold):
    _acts(grounder, text, files, gold)


def test_several_in_a_file_still_ask(grounder, files):
    _asks(grounder, "the green block of the right file", files)


# --- a dropped g, a slip in "would", "theres" -----------------------------------------------------------

@pytest.mark.parametrize("typed, meant", [
    ("sittin", "sitting"), ("standin", "standing"), ("restin", "resting"), ("lyin", "lying"),
    ("touchin", "touching"), ("leanin", "leaning"), ("slantin", "slanting"), ("stayin", "staying"),
])
def test_a_dropped_g_is_read_as_ing(typed, meant):
    n = normalize(f"the red one {typed} on the tower", symbol_vocabulary())
    assert f"read '{typed}' as '{meant}'" in n.notes and typed not in n.text.split() and not n.unsure, n


def test_an_unknown_in_word_is_left_as_typed():
    n = normalize("the boltin block", symbol_vocabulary())
    assert "boltin" in n.text.split(), n


@pytest.mark.parametrize("text, gold", [
    ("Wuold you pick up the green block?", (8,)), ("cuold you grab the yellow mug", (9,)),
    ("woudl you take the green cube please", (8,)), ("coudl you lift the yellow mug", (9,)),
    ("the green one sittin on its own", (8,)), ("grab me the yellow mug standin on my left", (9,)),
    ("theres a yellow mug, grab it", (9,)), ("the blue block restin at the right end of the near rank", (7,)),
])
def test_slips_in_words_that_pick_nothing_out(grounder, table, text, gold):
    _acts(grounder, text, table, gold)


def test_a_slip_around_two_that_fit_still_asks(grounder, table):
    _asks(grounder, "wuold you pick up the red block", table)


# --- "taking X, ..." and "counting inward" -----------------------------------------------------------

@pytest.mark.parametrize("text, gold", [
    ("Taking the far rank, the second from my left.", (2,)), ("taking the near rank, the rightmost block", (7,)),
    ("Looking along the back rank, the third from the left.", (3,)),
    ("Counting inward from the left end of the far rank, take the second block.", (2,)),
    ("counting inwards from the right-hand end of the near rank, the first one", (7,)),
])
def test_a_scene_setting_lead_in_is_a_part_of_its_own(grounder, table, text, gold):
    _acts(grounder, text, table, gold)


def test_a_lead_in_to_several_still_asks(grounder, table):
    _asks(grounder, "Taking the far rank, a red one.", table)


# --- "around" and "round": about a landmark, so near it -----------------------------------------------

@pytest.fixture(scope="module", params=USERS)
def about_a_mug(request) -> Scene:
    """A red mug (1) with a blue (2), a green (3) and a yellow (4) block close round it; a blue block (5), a
    white mug (6) and a green block (7) well away."""
    user = request.param
    return Scene(objects=(obj(1, "mug", "red", 0.0, 0.0, user, z=0.045), obj(2, "block", "blue", 0.07, 0.0, user),
                          obj(3, "block", "green", -0.065, 0.02, user), obj(4, "block", "yellow", 0.01, -0.075, user),
                          obj(5, "block", "blue", 0.3, 0.12, user), obj(6, "mug", "white", -0.3, -0.1, user, z=0.045),
                          obj(7, "block", "green", -0.26, 0.13, user)), user=user)


@pytest.mark.parametrize("text, gold", [
    ("the blue block around the red mug", (2,)), ("of the blocks around the mug, the green one", (3,)),
    ("the green block round the red mug", (3,)), ("grab the yellow one around the red mug", (4,)),
    ("from the blocks round the red mug, take the blue one", (2,)), ("the green cube that sits around the red mug", (3,)),
    ("blue block around red mug pls", (2,)), ("Of the blocks gathered around the mug, the green one.", (3,)),
])
def test_around_a_landmark_is_near_it(grounder, about_a_mug, text, gold):
    _acts(grounder, text, about_a_mug, gold)


@pytest.mark.parametrize("text", ["the block around the red mug", "a green one around the white mug",
                                  "the blue block around the mug", "the blocks round the red mug"])
def test_around_reads_as_next_to(grounder, about_a_mug, text):
    g, near = grounder.ground(text, about_a_mug), grounder.ground(text.replace(" around ", " next to ")
                                                                  .replace(" round ", " next to "), about_a_mug)
    assert (g.referents, g.ambiguous) == (near.referents, near.ambiguous), (g, near)


@pytest.mark.parametrize("text", ["the blue block around the striped mug", "the block round the shiny one"])
def test_around_a_landmark_that_is_not_clear_still_asks(grounder, about_a_mug, text):
    _asks(grounder, text, about_a_mug)


def test_round_to_a_side_is_the_move_s_side(grounder, about_a_mug):
    g = grounder.ground("move the yellow block round to the left of the white mug", about_a_mug)
    assert g.referents == (4,) and not g.ambiguous and g.relation == "left of" and g.destination, g


@pytest.mark.parametrize("said", ["at the usual spacing", "the same spacing as the others", "leave the gap", "spaced out"])
def test_words_of_spacing_are_no_typos(said):
    n = normalize(said, symbol_vocabulary())
    assert not any("(typo)" in note for note in n.notes), n


# --- an unknown modifier of the one object its other words name ------------------------------------------

@pytest.mark.parametrize("text, gold", [
    ("the fluffy white mug", (6,)), ("grab the shiny yellow block", (4,)), ("the yellow glossy cube please", (4,)),
    ("could you pick up the chipped white mug", (6,)), ("the battered white mug, please", (6,)),
    ("take the wooden yellow one", (4,)), ("the faded white cup", (6,)), ("fetch me the polished yellow block", (4,)),
])
def test_an_unknown_modifier_of_the_only_one_changes_nothing(grounder, about_a_mug, text, gold):
    g = grounder.ground(text, about_a_mug)
    assert g.referents == gold and not g.ambiguous, g
    assert any("already names every object" in n for n in g.notes), g.notes


@pytest.mark.parametrize("text", [
    "the shiny mug",  # two mugs: 'shiny' may be what tells them apart
    "the striped blue block",  # two blue blocks
    "the fluffy block",  # many blocks
    "the green thingamajig",  # an unknown head may name another kind
    "the white mug's handle",  # ... or a part of it
    "the big fluffy white mug",  # a stated size is relative: not so judged
])
def test_an_unknown_word_that_could_pick_another_still_asks(grounder, about_a_mug, text):
    _asks(grounder, text, about_a_mug)


# --- a member picked by its place, in "the row closest to me": the row is the near one ------------------

@pytest.mark.parametrize("text, gold", [
    ("2nd one from the left in the row closest to me", (6,)), ("the second block from the left in the row nearest me", (6,)),
    ("the rightmost block in the row farthest from me", (4,)), ("leftmost one of the rank that's closest to me", (5,)),
    ("the middle block of the rank nearest to me", (6,)), ("third from the left in the row furthest from me", (3,)),
    ("the block at the left end of the row closest to you, robot", (1,)), ("last one on the right in the row nearest us", (7,)),
])
def test_a_place_in_the_row_nearest_me_names_the_front_row(grounder, table, text, gold):
    _acts(grounder, text, table, gold)


@pytest.mark.parametrize("text", ["the red block in the row closest to me", "a block in the row farthest from me"])
def test_a_member_not_picked_by_its_place_still_asks(grounder, table, text):
    _asks(grounder, text, table)


# --- a size said in a relative clause -----------------------------------------------------------------

@pytest.fixture(scope="module", params=USERS)
def two_sizes(request) -> Scene:
    """Two red mugs, a large (1) and a small (2); a large blue bowl (3) and a small and a large green block (4, 5)."""
    user = request.param
    mug = lambda i, size, right: replace(obj(i, "mug", "red", right, 0.0, user, z=0.045), size=size)  # noqa: E731
    return Scene(objects=(mug(1, "large", -0.2), mug(2, "small", 0.0), replace(obj(3, "bowl", "blue", 0.2, 0.05, user), size="large"),
                          replace(obj(4, "block", "green", -0.1, -0.15, user), size="small"),
                          replace(obj(5, "block", "green", 0.1, -0.15, user), size="large")), user=user)


@pytest.mark.parametrize("text, gold", [
    ("the red cup thats smaller", (2,)), ("the red mug that is bigger", (1,)), ("the green block which is smaller", (4,)),
    ("grab the mug that's the smaller one", (2,)), ("the red cup which is smallest", (2,)),
    ("the green block that is larger", (5,)), ("pick up the cube that's bigger", (5,)), ("the mug which is larger", (1,)),
])
def test_a_size_in_a_relative_clause_is_the_size(grounder, two_sizes, text, gold):
    _acts(grounder, text, two_sizes, gold)


def test_a_size_in_a_clause_of_a_kind_with_one_size_still_asks(grounder, two_sizes):
    _asks(grounder, "the red mug that is green", two_sizes)


# --- the line's spacing said in a move: how to set it down, not a place --------------------------------

@pytest.mark.parametrize("text", [
    "move the green block to the left end of the near rank, keeping the spacing",
    "put the green block at the left end of the front row at the usual spacing",
    "Set the green cube at the left end of the near row, at its spacing.",
    "move the green block to the left end of the front row keeping the same spacing",
    "put the green one at the left end of the near rank at the same sort of spacing",
    "slide the green block to the left end of the front row, at their normal spacing",
    "place the green block at the left end of the near row with the same spacing as the others",
    "move the green block to the left end of the front rank using the regular spacing",
])
def test_a_spacing_remark_in_a_move_is_no_place(grounder, table, text):
    g = grounder.ground(text, table)
    assert g.referents == (8,) and not g.ambiguous and g.action == "place" and g.destination, g


def test_a_spacing_remark_with_an_unclear_object_still_asks(grounder, table):
    _asks(grounder, "move the blue block to the left end of the far rank, keeping the spacing", table)
