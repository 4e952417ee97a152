"""Over-asking (issue 13): where the words pick one object out, the grounding acts; a word that
cannot change the referent is noted, not asked about; a content word that could change it still
asks (rule 5). Scenes are written here; the user stands in front (left is -y, toward them is +x)."""

import pytest

from grounders.adcg.lead import clear_lead
from grounders.adcg.ties import break_tie, corner_of, side_of
from grounders.lexicon import symbol_vocabulary
from grounders.normalize import normalize
from world.scene import Scene, SceneObject

from .conftest import block


@pytest.fixture(scope="module")
def two_rows() -> Scene:
    """A far row of four red blocks (1-4, left to right) and a near row of three blue ones (5-7)."""
    far = [block(i, "red", 0.40, -0.18 + 0.11 * (i - 1)) for i in range(1, 5)]
    near = [block(4 + i, "blue", 0.62, -0.12 + 0.12 * (i - 1)) for i in range(1, 4)]
    return Scene(objects=tuple(far + near), user="front")


@pytest.fixture(scope="module")
def spread() -> Scene:
    """Four blocks of four colours: the orange one far back, the teal one nearest the person."""
    return Scene(objects=(block(1, "orange", 0.35, 0.0), block(2, "green", 0.50, -0.2), block(3, "white", 0.52, 0.2),
                          block(4, "pink", 0.70, 0.0)), user="front")


@pytest.mark.parametrize("object_probs, chosen, lead", [
    ({1: 0.9998, 2: 0.71, 3: 0.71}, 1, True),  # one fits every word, the rest only some
    ({1: 0.9998, 2: 0.9995}, 1, False),  # two fit: "the red block" with two red blocks
    ({1: 0.6, 2: 0.2}, 1, False),  # a weak best is no lead
    ({1: 0.995}, 1, True),
    ({1: 0.2, 2: 0.999}, 1, False),  # the chosen one is not the best fit
])
def test_a_clear_lead_is_read_from_the_factor_itself(object_probs, chosen, lead):
    assert clear_lead(object_probs, chosen) is lead


@pytest.mark.parametrize("text, gold", [
    ("grab 2nd red from left in back row", 2), ("the third red block from the left in the far row", 3),
    ("gimme the middle blue in the near row", 6),
])
def test_a_member_picked_by_its_place_in_a_row_is_not_asked_about(grounder, two_rows, text, gold):
    g = grounder.ground(text, two_rows)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_two_objects_that_both_fit_still_ask(grounder, two_rows):
    g = grounder.ground("the blue block", two_rows)
    assert g.ambiguous, g


@pytest.mark.parametrize("said", ["and your left is my left too", "too"])
def test_a_function_word_is_never_a_typo(said):
    n = normalize(f"{said}, take the red block", symbol_vocabulary())
    assert not n.unsure and "too" in n.text.split(), n


@pytest.mark.parametrize("text", ["the block furthest away", "get the one that is farthest away",
                                  "the block furthest away from me"])
def test_furthest_away_is_the_far_side(grounder, spread, text):
    g = grounder.ground(text, spread)
    assert g.referents == (1,) and not g.ambiguous, g


def test_a_distance_unit_in_a_move_is_noted(grounder, spread):
    g = grounder.ground("move the pink block one space to the left", spread)
    assert g.referents == (4,) and not g.ambiguous and g.action == "place" and g.destination, g


def test_a_label_then_a_distance_is_read_as_both(grounder):
    """The label's number and the count sit side by side ("labelled 5 one space"): the label names
    the block and "one space to the left" is the move's distance, neither asked about."""
    labelled = Scene(objects=(SceneObject(1, "block", "red", (0.45, -0.1, 0.025), label="5"),
                              SceneObject(2, "block", "blue", (0.45, 0.1, 0.025), label="8")), user="front")
    g = grounder.ground("move the block labelled 5 one space to the left", labelled)
    assert g.referents == (1,) and not g.ambiguous and g.action == "place", g
    assert any("'one space to the left'" in note for note in g.notes), g.notes


def test_an_unknown_noun_in_a_description_still_asks(grounder, spread):
    g = grounder.ground("grab the block in the alcove", spread)
    assert g.ambiguous and "'alcove'" in (g.reason or ""), g


@pytest.mark.parametrize("text, gold", [("go and get the pink block", 4), ("come on, grab the white cube", 3)])
def test_a_verb_of_going_is_noted_not_asked(grounder, spread, text, gold):
    g = grounder.ground(text, spread)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_one_typed_as_a_digit(grounder, two_rows):
    g = grounder.ground("get the middle blue 1", two_rows)
    assert g.referents == (6,) and not g.ambiguous, g
    assert "read '1' as 'one'" in g.notes


def test_a_digit_that_is_a_label_stays_a_label():
    labelled = Scene(objects=(SceneObject(1, "block", "red", (0.5, -0.1, 0.025), label="1"),
                              SceneObject(2, "block", "red", (0.5, 0.1, 0.025), label="2")), user="front")
    n = normalize("take the red 1", symbol_vocabulary(), [o.label for o in labelled.objects])
    assert n.text.split()[-1] == "1", n


@pytest.mark.parametrize("text, gold", [
    ("the block most close to me", 4), ("take the block that is more close to you, robot", 1),
    ("the one most far from me", 1), ("the block which is most at my right", 3), ("the block more at left", 2),
    ("the block nearest my edge of the table", 4), ("the block toward the back", 1),
])
def test_superlatives_said_in_two_words(grounder, spread, text, gold):
    g = grounder.ground(text, spread)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, gold", [
    ("the white block again", 3), ("the pink one though", 4), ("sorry, the green block", 2),
    ("the orange block, a bit further back", 1),
])
def test_discourse_words_change_nothing(grounder, spread, text, gold):
    g = grounder.ground(text, spread)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_the_before_last_member(grounder, two_rows):
    g = grounder.ground("pick the before-last block of the far row, counting from my left", two_rows)
    assert g.referents == (3,) and not g.ambiguous, g


def test_a_verb_of_place_is_no_typo():
    n = normalize("the block standing in the back row", symbol_vocabulary())
    assert not n.unsure, n


@pytest.mark.parametrize("words, want", [
    ("the block in the far row on the left", ("left", "user")), ("the one at my right", ("right", "user")),
    ("the cube to your left", ("left", "robot")), ("the block on the left of the mug", None),
    ("the block on the left side of the bowl", None), ("the red block", None),
])
def test_a_side_said_of_the_referent(words, want):
    assert side_of(words.split()) == want


def test_a_side_breaks_a_tie_among_members_alike(two_rows):
    picked = break_tie("the block in the far row on the left".split(), [1, 2, 3, 4], two_rows)
    assert picked is not None and picked[0] == 1
    assert break_tie("the block on the left of the mug".split(), [1, 2, 3, 4], two_rows) is None


@pytest.mark.parametrize("words, want", [("the block of the row near me", ("front", "user")),
                                         ("the block of the column near to you", ("front", "robot")),
                                         ("the block near the mug", None)])
def test_near_the_person_said_of_the_referent(words, want):
    assert side_of(words.split()) == want


def test_into_is_in(grounder):
    scene = Scene(objects=(SceneObject(1, "block", "red", (0.45, -0.15, 0.025)),
                           SceneObject(2, "bowl", "yellow", (0.5, 0.15, 0.03), size="small"),
                           SceneObject(3, "bowl", "blue", (0.6, 0.0, 0.03))), user="front")
    g = grounder.ground("put the red block into the little yellow bowl", scene)
    assert g.referents == (1,) and not g.ambiguous and g.destination == {"object": 2} and g.relation == "in", g


@pytest.fixture(scope="module")
def shelf_of_three() -> Scene:
    """A row of three green blocks across the table (4-6), a lone yellow block behind the middle one (7),
    a white bowl (8) and a block with a printed logo (9)."""
    objs = (block(4, "green", 0.55, -0.12), block(5, "green", 0.55, 0.0), block(6, "green", 0.55, 0.12),
            block(7, "yellow", 0.38, 0.0), SceneObject(8, "bowl", "white", (0.6, 0.3, 0.03)),
            SceneObject(9, "block", "red", (0.7, -0.3, 0.025), label="bmw"))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("text, gold", [
    ("take the yellow block out of the row", 7), ("lift out the green block on the left", 4),
    ("the block straight behind the middle green block", 7), ("hey gimme the yellow guy", 7),
    ("a yellow something", 7), ("the red block with the bmw badge", 9),
    ("the green block on the left, since i am in front", 4),
])
def test_ways_of_saying_that_change_no_referent(grounder, shelf_of_three, text, gold):
    g = grounder.ground(text, shelf_of_three)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_pop_it_in_is_a_move(grounder, shelf_of_three):
    g = grounder.ground("take the yellow block and pop it into the white bowl", shelf_of_three)
    assert g.referents == (7,) and g.action == "place" and g.destination == {"object": 8} and not g.ambiguous, g


def test_out_of_the_way_is_not_in_the_way():
    n = normalize("move the yellow block out of the way", symbol_vocabulary())
    assert "in the way" not in n.text, n


def test_top_ranks_before_a_side_of_the_tower():
    tower = Scene(objects=(block(1, "red", 0.5, 0.1), block(2, "red", 0.5, 0.1, 0.075), block(3, "blue", 0.5, -0.15)),
                  user="front")
    picked = break_tie("the top block of the tower on your left".split(), [1, 2], tower)
    assert picked is not None and picked[0] == 2


@pytest.fixture(scope="module")
def two_near_mugs() -> Scene:
    """Two white mugs at the person's edge (1 on their left, 2 on their right) and a white mug far back (3)."""
    return Scene(objects=(SceneObject(1, "mug", "white", (0.66, -0.16, 0.05)),
                          SceneObject(2, "mug", "white", (0.66, 0.12, 0.05)),
                          SceneObject(3, "mug", "white", (0.32, 0.0, 0.05))), user="front")


def test_every_side_said_is_read_when_the_first_is_shared(two_near_mugs):
    """'near me' holds of both near mugs; 'on my left' tells them apart."""
    picked = break_tie("the mug near me on my left".split(), [1, 2], two_near_mugs)
    assert picked is not None and picked[0] == 1
    assert break_tie("the mug near me".split(), [1, 2], two_near_mugs) is None


def test_two_near_mugs_one_on_my_left_is_no_question(grounder, two_near_mugs):
    g = grounder.ground("of the mugs close to me, grab the one on my left", two_near_mugs)
    assert g.referents == (1,) and not g.ambiguous, g


@pytest.fixture(scope="module")
def far_pair() -> Scene:
    """Two green blocks at the back, 6 cm apart across the person's view (1 left), two red ones near them."""
    return Scene(objects=(block(1, "green", 0.34, -0.03), block(2, "green", 0.34, 0.03),
                          block(3, "red", 0.62, -0.15), block(4, "red", 0.62, 0.15)), user="front")


@pytest.mark.parametrize("words, want", [
    ("the top left block".split(), ("back", "left", "user")), ("the block at the front right".split(), ("front", "right", "user")),
    ("the block on the far left".split(), None), ("the block top left of the mug".split(), None),
])
def test_a_corner_said_of_the_referent(words, want):
    assert corner_of(words) == want


def test_a_corner_breaks_a_tie_by_both_axes(far_pair):
    picked = break_tie("the top left block".split(), [1, 2], far_pair)
    assert picked is not None and picked[0] == 1
    assert break_tie("the top right block".split(), [1, 2], far_pair)[0] == 2
    # 3 is further left, 1 further back: summed, the two lie alike far into the corner only if the lead is small
    assert break_tie("the bottom left block".split(), [3, 4], far_pair)[0] == 3


@pytest.mark.parametrize("text, gold", [
    ("the pink block, I believe", 4), ("the white cube, there's no other", 3), ("the green one, unless I've got it wrong", 2),
    ("the orange block is the one I'm after", 1), ("the white block, of course", 3),
    ("take the pink block after you've put the scoop out of the way", 4),
    ("grab the green block if you can get it out without bumping anything", 2),
])
def test_hedges_clitics_and_a_clause_about_the_doing_are_noted_not_asked(grounder, spread, text, gold):
    g = grounder.ground(text, spread)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, word", [
    ("take the striped block when you are ready", "striped"),  # said before the clause opens
    ("the block right after the glossy one", "glossy"), ("the block after the striped one", "striped"),
])
def test_a_content_word_outside_such_a_clause_still_asks(grounder, spread, text, word):
    g = grounder.ground(text, spread)
    assert g.ambiguous and f"'{word}'" in (g.reason or ""), g


@pytest.fixture(scope="module")
def two_sizes() -> Scene:
    """A small (1) and a large (2) blue bowl, a large (3) and a small (4) yellow block."""
    return Scene(objects=(SceneObject(1, "bowl", "blue", (0.45, -0.2, 0.03), size="small"),
                          SceneObject(2, "bowl", "blue", (0.45, 0.2, 0.04), size="large"),
                          SceneObject(3, "block", "yellow", (0.6, -0.1, 0.035), size="large"),
                          SceneObject(4, "block", "yellow", (0.6, 0.1, 0.02), size="small")), user="front")


@pytest.mark.parametrize("text, gold", [
    ("the blue bowl big", 2), ("give me the yellow block little please", 4), ("the bowl small", 1),
    ("put the small block in the bowl large", 4),
])
def test_a_size_said_after_its_noun_is_read(grounder, two_sizes, text, gold):
    g = grounder.ground(text, two_sizes)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_a_word_after_the_noun_that_is_no_size_is_left_alone():
    n = normalize("the block left of the bowl", symbol_vocabulary())
    assert n.text == "the block left of the bowl", n


@pytest.fixture(scope="module")
def no_large() -> Scene:
    """Two green cans, a medium (1) and a small (2) one, and a medium red can (3): nothing is large."""
    return Scene(objects=(SceneObject(1, "can", "green", (0.45, -0.15, 0.06), size="medium"),
                          SceneObject(2, "can", "green", (0.5, 0.15, 0.05), size="small"),
                          SceneObject(3, "can", "red", (0.65, 0.0, 0.06), size="medium")), user="front")


@pytest.mark.parametrize("words, gold", [("the big green can", 1), ("the little green can", 2), ("the bigger green can", 1)])
def test_a_size_is_relative_among_the_tied(no_large, words, gold):
    picked = break_tie(words.split(), [1, 2], no_large)
    assert picked is not None and picked[0] == gold


def test_a_size_that_ranks_nothing_apart_breaks_no_tie(no_large):
    assert break_tie("the big can".split(), [1, 3], no_large) is None  # both medium
    assert break_tie("the can left of the big can".split(), [1, 2], no_large) is None  # the landmark's size


def test_the_big_one_of_two_where_none_is_large(grounder, no_large):
    g = grounder.ground("grab the big green can", no_large)
    assert g.referents == (1,) and not g.ambiguous, g


@pytest.mark.parametrize("text", ["the white block between a couple of red ones", "the white block between a pair of red blocks"])
def test_between_a_couple_is_between_two(grounder, text):
    """A white block between two red ones (1, 3), and a white block off to the side (4)."""
    scene = Scene(objects=(block(1, "red", 0.5, -0.1), block(2, "white", 0.5, 0.0), block(3, "red", 0.5, 0.1),
                           block(4, "white", 0.7, 0.25)), user="front")
    g = grounder.ground(text, scene)
    assert g.referents == (2,) and not g.ambiguous, g


def test_a_couple_of_spaces_is_still_a_distance():
    n = normalize("move the red block a couple of spaces to the left", symbol_vocabulary())
    assert "couple" in n.text, n


def test_a_place_named_with_a_relative_size_is_no_question(grounder, no_large):
    g = grounder.ground("put the red can next to the big green can", no_large)
    assert g.referents == (3,) and not g.ambiguous and g.action == "place", g
    assert g.destination is not None and g.destination.get("object") in (None, 1), g
    g = grounder.ground("put the red can on the big green can", no_large)
    assert g.referents == (3,) and not g.ambiguous and g.destination == {"object": 1}, g


def test_a_place_with_an_unknown_word_still_asks(grounder, no_large):
    g = grounder.ground("put the red can next to the glossy green can", no_large)
    assert g.ambiguous, g


@pytest.fixture(scope="module")
def toward_me() -> Scene:
    """A column of three blue blocks running from the back (1) toward the person (3)."""
    return Scene(objects=(block(1, "blue", 0.35, 0.0), block(2, "blue", 0.45, 0.01), block(3, "blue", 0.55, 0.0)),
                 user="front")


@pytest.mark.parametrize("words, gold", [("the one at the near end of the column", 3),
                                         ("the one at the far end of the column", 1)])
def test_a_near_or_far_end_breaks_a_tie_between_the_ends(toward_me, words, gold):
    picked = break_tie(words.split(), [1, 3], toward_me)
    assert picked is not None and picked[0] == gold
