"""People's words through the ADCG grounder (issue 13): typos and informal phrasing, negation,
chains, words it does not know, stated attributes, labels as names, and moves with
destinations. Every scene is written here; the user stands in front (their left is -y,
toward them is +x)."""

import pytest

from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025, size="medium", label=None):
    return SceneObject(i, "block", color, (x, y, z), size=size, label=label)


@pytest.fixture(scope="module")
def mixed() -> Scene:
    """A white mug in the middle; a blue block behind it (away from the user), a red block left
    of that one, a red block left of the mug, a big red block in front, a green bottle."""
    objs = (SceneObject(1, "mug", "white", (0.55, 0.0, 0.045)), block(2, "blue", 0.40, 0.0),
            block(3, "red", 0.40, -0.12), block(4, "red", 0.55, -0.12), block(5, "red", 0.70, 0.12, size="large"),
            SceneObject(6, "bottle", "green", (0.62, 0.22, 0.1)))
    return Scene(objects=objs, user="front")


@pytest.fixture(scope="module")
def labelled() -> Scene:
    """Six same-coloured blocks in a row, each with a digit or a brand printed on it."""
    labels = ["6", "7", "8", "adidas", "bmw", "12"]
    objs = tuple(block(i + 1, "yellow", 0.5, -0.2 + 0.08 * i, label=lab) for i, lab in enumerate(labels))
    return Scene(objects=objs, user="front")


# --- typos and informal phrasing ----------------------------------------------------------------
@pytest.mark.parametrize("text, gold, action", [
    ("pick up the blu blokc", 2, "pick"), ("grab the botle", 6, "pick"), ("gimme the grene bottle", 6, "pick"),
    ("hey robot pls grab the blue block thx", 2, "pick"), ("could you maybe pick the bottle up", 6, "pick"),
    ("yo get that blue one", 2, "pick"), ("blue block pls", 2, None), ("grab blue cube", 2, "pick"),
    ("pick up the blue cbue", 2, "pick"), ("the bottle on the rigth", 6, None),
])
def test_typos_and_informal(grounder, mixed, text, gold, action):
    g = grounder.ground(text, mixed)
    assert g.referents == (gold,) and g.action == action and not g.ambiguous, g
    assert g.text == text


def test_corrections_are_in_the_notes(grounder, mixed):
    notes = grounder.ground("pick up the blu blokc", mixed).to_dict()["notes"]
    assert any("'blokc' as 'block'" in n for n in notes)


def test_a_tied_typo_that_changes_the_meaning_asks(grounder):
    # 'blck' is 'black' or 'block': the black mug or the white block.
    scene = Scene(objects=(SceneObject(1, "mug", "black", (0.5, 0.1, 0.045)), block(2, "white", 0.5, -0.1)),
                  user="front")
    g = grounder.ground("pick up the blck one", scene)
    assert g.ambiguous and "'blck'" in g.reason and "'black'" in g.reason and "'block'" in g.reason


# --- negation and chains ------------------------------------------------------------------------
@pytest.mark.parametrize("text, gold", [
    ("the block that isn't red", 2), ("pick up the cube that is not red", 2),
    ("the red block except the big one", None), ("not the blue one", None),
])
def test_negation_singular(grounder, mixed, text, gold):
    g = grounder.ground(text, mixed)
    if gold is None:  # more than one object is left: ask, and never the excluded one
        assert g.ambiguous
    else:
        assert g.referents == (gold,) and not g.ambiguous, g
    excluded = {"the block that isn't red": {3, 4, 5}, "pick up the cube that is not red": {3, 4, 5},
                "the red block except the big one": {5, 2}, "not the blue one": {2}}[text]
    assert not set(g.referents) & excluded


def test_negation_leaves_one(grounder, mixed):
    g = grounder.ground("the red block except the big one that is left of the mug", mixed)
    assert 5 not in g.referents
    g = grounder.ground("the bottle but not the green one", mixed)
    assert not g.referents and g.reason


def test_any_but_picks_without_asking(grounder, mixed):
    g = grounder.ground("any block but the red ones", mixed)
    assert g.referents == (2,) and not g.ambiguous
    g = grounder.ground("grab any cube except the blue one", mixed)
    assert len(g.referents) == 1 and g.referents[0] in (3, 4, 5) and not g.ambiguous


def test_plural_negation(grounder, mixed):
    g = grounder.ground("pick up the blocks except the blue one", mixed)
    assert 2 not in g.referents and set(g.referents) <= {3, 4, 5}


@pytest.mark.parametrize("text", ["the cube left of the one behind the mug",
                                  "grab the cube to the left of the one behind the mug",
                                  "pick up the red cube left of the block behind the mug"])
def test_chains(grounder, mixed, text):
    assert grounder.ground(text, mixed).referents == (3,)


# --- never act on a word it ignored; never override a stated colour, kind or size ---------------
@pytest.mark.parametrize("text, word", [("pick up the striped block", "striped"),
                                        ("pick up the shiny red block left of the mug", "shiny")])
def test_unknown_modifier_asks(grounder, mixed, text, word):
    g = grounder.ground(text, mixed)
    assert g.ambiguous and f"'{word}'" in g.reason and "don't know" in g.reason


def test_unknown_modifier_of_the_only_one_is_noted(grounder, mixed):
    """The table's only mug: whatever 'shiny' means, it is that mug (grounders/adcg/checks.py)."""
    g = grounder.ground("put the blue block left of the shiny mug", mixed)
    assert not g.ambiguous and any("'shiny'" in n and "already names every object" in n for n in g.notes), g


def test_unknown_word_outside_a_description_is_noted(grounder, mixed):
    g = grounder.ground("pick up the blue block carefully", mixed)
    assert g.referents == (2,) and not g.ambiguous
    assert any("'carefully'" in n and "changes nothing" in n for n in g.notes)


@pytest.mark.parametrize("text, word", [("grab the purple block", "purple"), ("pick up the green block", "green"),
                                        ("the small red block in front", "small")])
def test_a_stated_attribute_is_never_overridden(grounder, mixed, text, word):
    g = grounder.ground(text, mixed)
    assert g.ambiguous and word in g.reason, g  # "small": the red block in front is the large one


# --- labels are names ---------------------------------------------------------------------------
@pytest.mark.parametrize("text, gold", [
    ("pick up box 6", 1), ("grab the 7", 2), ("block number twelve", 6), ("the adidas block", 4),
    ("pick up the addidas one", 4), ("the one with the bmw logo", 5), ("the block labelled 8", 3),
    ("gimme number seven", 2),
])
def test_labels_exact_and_fuzzy(grounder, labelled, text, gold):
    g = grounder.ground(text, labelled)
    assert g.referents == (gold,) and not g.ambiguous, g
    assert any("label" in n for n in g.to_dict()["notes"])


def test_label_as_landmark(grounder, labelled):
    g = grounder.ground("put the 7 on the 12", labelled)
    assert g.referents == (2,) and g.destination == {"object": 6}
    g = grounder.ground("put box 6 right of the 8", labelled)
    block_8_y = labelled.by_id(3).position[1]
    assert g.referents == (1,) and g.relation == "right of" and g.destination["position"][1] > block_8_y + 0.05


def test_label_and_contradicting_kind_asks(grounder, labelled):
    g = grounder.ground("the adidas mug", labelled)
    assert g.ambiguous and "mug" in g.reason
    assert "'adidas'" in g.reason and "label 4" not in g.reason  # people read the label, not its token
    assert not any("label_" in n for n in grounder.ground("put box 6 two spaces left of the 8", labelled).notes)


def test_questions_name_labels(grounder, labelled):
    assert grounder.describe(labelled.by_id(1), labelled) == "block 6"
    assert grounder.describe(labelled.by_id(4), labelled) == "the adidas block"


# --- moves with destinations --------------------------------------------------------------------
def test_move_by_spaces_from_a_landmark(grounder, mixed):
    g = grounder.ground("move the red block at the front so it sits two spaces right of the mug", mixed)
    assert g.referents == (5,) and g.action == "place" and g.relation == "right of"
    x, y, _ = g.destination["position"]
    # the second slot to the user's right (+y): the mug's half-width, the large block's, a 1 cm gap, then one more
    # of the block's widths
    assert abs(x - 0.55) < 0.01 and abs(y - (0.045 + 0.03 + 0.01 + 0.06)) < 0.01


def test_move_by_blocks_from_itself(grounder, mixed):
    g = grounder.ground("slide the blue block one block toward me", mixed)
    assert g.referents == (2,) and g.action == "place"
    x, y, _ = g.destination["position"]
    assert abs(x - 0.45) < 0.01 and abs(y) < 0.01  # one of its own widths (5 cm) toward the user (+x)
    g = grounder.ground("shift the blue cube 2 spaces to the left", mixed)
    assert g.destination["position"][1] == pytest.approx(-0.10, abs=0.01)  # two of its 5 cm widths


def test_move_it_by_a_distance_leaves_the_spot_to_the_dialog(grounder, mixed):
    g = grounder.ground("slide it one block toward me", mixed)
    assert g.action == "place" and g.destination is None and g.relation == "in front of"
    assert any("'it'" in n for n in g.notes)


@pytest.mark.parametrize("text, gold, dest", [
    ("take the blue block and put it on top of the big red block", 2, {"object": 5}),
    ("place the blue cube on top of the bottle", 2, {"object": 6}),
    ("move the blue block so it sits on the big red one", 2, {"object": 5}),
])
def test_moves_onto_objects(grounder, mixed, text, gold, dest):
    g = grounder.ground(text, mixed)
    assert g.referents == (gold,) and g.action == "place" and g.destination == dest, g


def test_move_to_a_table_region(grounder, mixed):
    g = grounder.ground("put the blue block on the left", mixed)
    assert g.referents == (2,) and g.action == "place" and g.destination["position"][1] < -0.05


@pytest.mark.parametrize("text, end_id", [("put the green block at the far end of the row", 1),
                                          ("put the green block at the right end of the row", 5),
                                          ("move the mug to the left end of the row", 1)])
def test_move_to_the_end_of_a_row(grounder, row_of_five, text, end_id):
    g = grounder.ground(text, row_of_five)
    assert g.action == "place" and len(g.referents) == 1
    end = row_of_five.by_id(end_id).position
    x, y, _ = g.destination["position"]
    assert abs(x - end[0]) < 0.02 and 0.04 < abs(y - end[1]) < 0.08  # one step past that end, along the row


def test_an_end_not_named_is_the_nearer_one(grounder, row_of_five):
    g = grounder.ground("put the green block at the end of the row", row_of_five)  # block 6 stands off end 5
    end = row_of_five.by_id(5).position
    assert not g.ambiguous and abs(g.destination["position"][1] - (end[1] + 0.08)) < 0.01  # one row spacing on


def test_an_end_not_named_asks_when_both_are_as_near(grounder, row_of_five):
    scene = row_of_five.with_objects(row_of_five.objects[:5] + (SceneObject(6, "block", "green", (0.62, 0.0, 0.025)),))
    g = grounder.ground("put the green block at the end of the row", scene)
    assert g.ambiguous and g.destination is None and "which end" in g.reason


def test_the_stated_colour_wins_over_a_structure(grounder):
    """Issue 13's example: 'the purple block in the middle of the long column' picked a yellow block."""
    colors = ["yellow", "yellow", "yellow", "yellow", "purple"]
    objs = tuple(block(i + 1, c, 0.30 + 0.08 * i, 0.1) for i, c in enumerate(colors)) + (block(6, "red", 0.5, -0.2),)
    scene = Scene(objects=objs, user="front")
    g = grounder.ground("the purple block in the middle of the long column", scene)
    assert g.ambiguous or g.referents == (5,), g
    assert g.ambiguous or scene.by_id(g.referents[0]).color == "purple"


def test_a_tied_typo_whose_readings_agree_does_not_ask(grounder):
    scene = Scene(objects=(block(1, "black", 0.5, 0.1), SceneObject(2, "mug", "white", (0.5, -0.1, 0.045))),
                  user="front")
    g = grounder.ground("pick up the blck", scene)  # 'the black' and 'the block' are both object 1
    assert g.referents == (1,) and not g.ambiguous
    assert any("means the same object" in n for n in g.notes)


@pytest.mark.parametrize("text, steps, direction, landmark", [
    ("move it a couple of spaces left", 2.0, "left", None),
    ("move the red block a few blocks to the right of the mug", 2.0, "right", "the mug"),
    ("slide the cube 3 spaces away from me", 3.0, "back", None),
])
def test_distance_phrases(text, steps, direction, landmark):
    from grounders.adcg.moves import split
    got = split(text)
    assert (got.steps, got.direction, got.landmark) == (steps, direction, landmark)


def test_negation_phrases():
    from grounders.adcg.negation import split
    assert split("any block but the green ones").excluded == "the green ones"
    assert split("the cube that is not blue").excluded == "the blue cube"
    assert split("put the block that is not blue on the mug").positive == "put the block on the mug"
    assert split("pick up the red block") is None


def test_function_words_the_model_never_saw_are_not_words_it_does_not_know():
    """'is', 'which', 'there', 'hmm' carry no attribute: an unknown one never makes the grounder ask."""
    from grounders import GROUNDERS
    from grounders.adcg.checks import unread_words  # noqa: F401 - the check under test
    from world.scene import scene_from_dict

    scene = scene_from_dict({"version": 1, "objects": [
        {"id": 1, "kind": "block", "color": "red", "position": [0.5, -0.1]},
        {"id": 2, "kind": "block", "color": "blue", "position": [0.5, 0.1]}]})
    grounder = GROUNDERS["adcg"]()
    for text in ("hmm the block which is red", "pick up the block that is red", "is there a red block",
                 "the block that is on the left"):
        g = grounder.ground(text, scene)
        assert g.referents == (1,) and not g.ambiguous, (text, g)
    assert grounder.ground("the block that is not red", scene).referents == (2,)
    assert grounder.ground("the block on the far right", scene).referents == (2,)  # the extreme right


def test_the_structure_named_first_and_the_member_after_it():
    """'the tall tower, the top block': the member of the structure, not the whole structure."""
    from grounders import GROUNDERS
    from grounders.adcg.grounder import structure_first
    from world.generate import generate

    assert structure_first("the tall tower, the top block") == "the top block in the tall tower"
    assert structure_first("stack them into a tower, then the red one") == "stack them into a tower, then the red one"
    assert structure_first("pick up the red block, then the blue one") == "pick up the red block, then the blue one"
    scene = generate("mixed", seed=3, n_objects=12)  # a row [11, 10, 5, 7, 2] and a tower [4, 12]
    grounder = GROUNDERS["adcg"]()
    assert grounder.ground("the tower, the top block", scene).referents == (12,)
    assert grounder.ground("that row, pick up the middle block", scene).referents == (5,)
    assert grounder.ground("in the row, the leftmost one", scene).referents == (11,)
