"""Normalizing people's text (grounders/normalize.py) and finding labels (grounders/labels.py),
without a model: typos corrected against a vocabulary, ties reported, informal words and
fillers gone, every change noted; label mentions rewritten as the object's label token."""

import pytest

from grounders.discourse import command_only, repair
from grounders.labels import label_name, mark_labels, named_ids
from grounders.lexicon import symbol_vocabulary
from grounders.normalize import correct, normalize
from world.scene import Scene, SceneObject

VOCAB = symbol_vocabulary()


@pytest.mark.parametrize("typed, read", [
    ("pick up the blokc", "pick up the block"), ("the secnd block", "the second block"),
    ("grab the botle", "grab the bottle"), ("the litle cube", "the little cube"),
    ("the block on the rigth", "the block on the right"), ("the yelow mug", "the yellow mug"),
])
def test_typos_are_corrected_and_noted(typed, read):
    n = normalize(typed, VOCAB)
    assert n.text == read and not n.unsure
    assert any("(typo)" in note for note in n.notes)


@pytest.mark.parametrize("word", ["bit", "let", "logo", "long", "striped", "sits", "towards", "toward", "forwards",
                                  "backwards"])
def test_common_words_are_no_typos(word):
    assert normalize(f"the {word} block", VOCAB).text == f"the {word} block"


def test_a_tie_between_meanings_is_reported_not_guessed():
    fixed, tied = correct("blck", VOCAB)
    assert fixed is None and set(tied) == {"black", "block"}
    n = normalize("pick up the blck cube", VOCAB)
    assert n.text == "pick up the blck cube" and n.unsure == (("blck", tied),)
    assert "'blck'" in n.reason() and "'black'" in n.reason() and "'block'" in n.reason()


@pytest.mark.parametrize("typed, read", [
    ("hey robot pls grab the red block", "grab the red block"),
    ("could you maybe pick up the cube thx", "pick up the cube"),
    ("gimme the blue mug", "give me the blue mug"),
    ("yo get that red one", "get that red one"),
    ("Pick The Red Block Up!", "pick up the red block"),
    ("the cube that isn't blue", "the cube that is not blue"),
    ("take the red block and put it on top of the blue block", "put the red block on top of the blue block"),
    ("move the red block so it sits next to the mug", "move the red block next to the mug"),
])
def test_informal_phrasing(typed, read):
    n = normalize(typed, VOCAB)
    assert n.text == read and n.notes


def test_robot_stays_where_it_means_something():
    assert normalize("the block in front of the robot", VOCAB).text == "the block in front of the robot"


def _labelled():
    objs = [SceneObject(1, "block", "red", (0.5, -0.1, 0.025), label="6"),
            SceneObject(2, "block", "red", (0.5, 0.0, 0.025), label="adidas"),
            SceneObject(3, "block", "red", (0.5, 0.1, 0.025), label="12"),
            SceneObject(4, "block", "red", (0.6, 0.1, 0.025), label="A")]
    return Scene(objects=tuple(objs), user="front")


@pytest.mark.parametrize("said, oid", [
    ("pick up box 6", 1), ("grab the 6", 1), ("block number twelve", 3), ("the adidas block", 2),
    ("the addidas block", 2), ("the one with the adidas logo", 2), ("the block labelled a", 4),
    ("put it left of the 12", 3), ("the cube marked 6", 1),
])
def test_label_mentions(said, oid):
    marked = mark_labels(said, _labelled())
    assert marked.named == (oid,) and named_ids(marked.text.split()) == {oid}
    assert marked.notes


@pytest.mark.parametrize("said", ["pick up the 2 blocks", "pick up a block", "grab a red cube", "the red block", "pick up 6"])
def test_counts_and_articles_are_not_labels(said):
    assert mark_labels(said, _labelled()).named == ()


def test_label_names_for_questions():
    scene = _labelled()
    assert label_name(scene.by_id(1)) == "block 6"
    assert label_name(scene.by_id(2)) == "the adidas block"


# --- words that cannot change the referent (issue 13: over-asking) --------------------------------
# A grounder's vocabulary without the inflected forms and side nouns (as ADCG's tagger knows it).
PLAIN = VOCAB - {"bigger", "smaller", "tinier", "nearer", "farther", "side", "edge", "sides", "ends"}
@pytest.mark.parametrize("typed, read", [
    ("so pick up the green cube", "pick up the green cube"),
    ("well, the blue mug I guess", "the blue mug"),
    ("i mean the green cube", "the green cube"),
    ("no problem, lift the yellow bowl", "lift the yellow bowl"),
    ("um grab the sort of orange ball", "grab the orange ball"),
    ("go on then, fetch the pink duck", "fetch the pink duck"),
])
def test_discourse_markers_and_hedges_go(typed, read):
    assert normalize(typed, VOCAB).text == read


def test_so_keeps_its_meaning_after_the_start():
    # 'so' opening a sentence is discourse; 'so it sits' after a move is the destination.
    assert normalize("so move the cube so it sits next to the mug", VOCAB).text == "move the cube next to the mug"


@pytest.mark.parametrize("typed", ["pleaes grab the green cube", "grab the green cube plase", "grab the green cube thnaks",
                                   "jsut grab the green cube"])
def test_misspelt_politeness_is_corrected_then_dropped(typed):
    n = normalize(typed, VOCAB)
    assert n.text == "grab the green cube" and not n.unsure


@pytest.mark.parametrize("word", ["cold", "hot", "wooden", "shiny"])
def test_content_words_are_not_taken_for_politeness(word):
    assert normalize(f"the {word} mug", VOCAB).text == f"the {word} mug"


@pytest.mark.parametrize("typed, read", [
    ("the green cube on the desk", "the green cube"),
    ("the mug at the left of the board", "the mug at the left"),
    ("the bowl nearest the table edge", "the bowl nearest the edge"),
    ("put the cube on the table", "put the cube on the table"),  # a destination stays
    ("the cube that stands left of the mug", "the cube left of the mug"),
    ("the duck sitting behind the bowl", "the duck behind the bowl"),
])
def test_the_table_and_verbs_of_place_locate_nothing(typed, read):
    assert normalize(typed, VOCAB).text == read


@pytest.mark.parametrize("typed, read", [
    ("the smaller cube", "the smallest cube"), ("the tinier cube", "the tiny cube"), ("a bigger cube than that", "a big cube than that"),
    ("the cube nearer to me", "the cube nearest to me"), ("the nearer of the two balls", "the nearest ball"),
    ("the larger of both mugs", "the largest mug"), ("the cubes at the ends", "the cubes at the end"),
    ("the bowl farther from me", "the bowl farthest from me"),
])
def test_inflected_forms_read_as_the_known_word(typed, read):
    assert normalize(typed, PLAIN).text == read


def test_stemming_does_not_reach_into_other_words():
    assert normalize("the rowing duck", VOCAB).text == "the rowing duck"


@pytest.mark.parametrize("typed, read", [
    ("the ball on the right-hand side", "the ball on the right"),
    ("the cube at the far edge", "the cube at the back"),
    ("the mug on my side of the table", "the mug near me"),
    ("whichever bowl is nearest me", "the bowl that is nearest me"),
    ("grab whatevers left of the mug", "grab the one left of the mug"),
])
def test_sides_and_whichever(typed, read):
    assert normalize(typed, PLAIN).text == read


def test_a_swapped_pair_of_letters_wins_over_a_dropped_letter():
    # 'blakc' is 'black' with two letters swapped; 'back' would need a letter dropped and one changed
    assert normalize("the blakc mug", VOCAB).text == "the black mug"
    assert normalize("the balck mug", VOCAB).text == "the black mug"


@pytest.mark.parametrize("said, oid", [
    ("grab moms mug", 5), ("mom's mug", 5), ("the bottle of fanta", 6), ("the cube numbered thirty", 7),
    ("the block with the letter q on it", 8), ("cube number twenty one", 9),
])
def test_more_label_mentions(said, oid):
    objs = [SceneObject(5, "mug", "white", (0.5, -0.1, 0.045), label="mom"),
            SceneObject(6, "bottle", "orange", (0.5, 0.1, 0.1), label="fanta"),
            SceneObject(7, "block", "red", (0.6, 0.1, 0.025), label="30"),
            SceneObject(8, "block", "red", (0.6, -0.1, 0.025), label="Q"),
            SceneObject(9, "block", "red", (0.65, 0.0, 0.025), label="21")]
    assert mark_labels(normalize(said, VOCAB, ["mom", "fanta", "30", "Q", "21"]).text,
                       Scene(objects=tuple(objs), user="front")).named == (oid,)


@pytest.mark.parametrize("typed, read", [("grab me the pink cube", "grab the pink cube"),
                                         ("fetch me that mug", "fetch that mug"),
                                         ("give me the pink cube", "give me the pink cube")])
def test_a_beneficiary_after_a_pick_verb_goes(typed, read):
    assert normalize(typed, VOCAB).text == read


@pytest.mark.parametrize("said, read", [
    ("grab the fourth mug from the left - no, sorry, the fifth", "grab the fifth mug from the left"),
    ("put the cube left of the bowl — no wait, right of the bowl", "put the cube right of the bowl"),
    ("the green ball, no, the yellow one", "the yellow ball"),
    ("in the back row — oops, I mean the front row — take the pink cube", "in the front row, take the pink cube"),
    ("slide it three spaces left; no, actually two", "slide it two spaces left"),
])
def test_a_self_repair_replaces_what_it_corrects(said, read):
    assert repair(said)[0].rstrip(".") == read


@pytest.mark.parametrize("said", ["no, the yellow one", "the cube with no label", "not the green one, the pink one",
                                  "put it by the bowl, hmm, no, there is no room"])
def test_no_repair_without_a_correction(said):
    assert repair(said) == (said, None)


def test_the_repair_is_in_the_notes():
    n = normalize("take the fourth cube — no, sorry, the fifth", VOCAB)
    assert n.text == "take the fifth cube" and any("correction" in note for note in n.notes)


@pytest.mark.parametrize("said, read", [
    ("The cubes along the back make a word. Grab the Q.", "Grab the Q."),
    ("I'm over on your left. Take the pink cube nearest me.", "Take the pink cube nearest me."),
])
def test_scene_setting_sentences_before_a_command_go(said, read):
    assert command_only(said)[0] == read


@pytest.mark.parametrize("said", ["There's a tall stack on the left. Take its top cube.",
                                  "There are two bowls. Grab that bowl on the right.",
                                  "Grab the pink cube. It is the small one.", "the pink cube"])
def test_a_command_that_refers_back_keeps_its_context(said):
    assert command_only(said) == (said, None)


@pytest.mark.parametrize("typed, read", [
    ("of the two bowls, grab the one on my right", "grab the bowl on my right"),
    ("from the three yellow cubes take the one nearest me", "take the yellow cube nearest me"),
    ("of the two stacks, the tall one", "the tall stack"),
    ("the mug that is nearer to me", "the mug that is nearest to me"),
])
def test_a_choice_among_a_group_named_first(typed, read):
    assert normalize(typed, PLAIN).text == read


@pytest.mark.parametrize("typed, read", [
    ("grab the pink cube mate", "grab the pink cube"), ("can i get the pink cube", "the pink cube"),
    ("cud ya grab dat pink one thanx", "grab that pink one"),
    ("the lft cube", "the left cube"),  # 'lift' is a verb, and no verb stands here
])
def test_more_informal_words(typed, read):
    assert normalize(typed, VOCAB).text == read


def test_a_tie_with_a_verb_stays_where_a_verb_may_stand():
    assert normalize("lft the cube", VOCAB).unsure


@pytest.mark.parametrize("said, oid", [("grab 6 block", 1), ("the one marked with a 6", 1)])
def test_label_named_before_its_noun_or_after_two_cues(said, oid):
    assert mark_labels(said, _labelled()).named == (oid,)


@pytest.mark.parametrize("typed, read", [
    ("grab the bottom of the green stack", "grab the bottom one of the green stack"),
    ("middle of that row", "the middle one in that row"),
    ("the short towers top block", "the top block in the short tower"),
    ("put it on the top of the green stack", "put it on top of the green stack"),  # a destination, not a part
    ("the cube on top of the tower", "the cube on top of the tower"),
    ("the cube left of the row", "the cube left of the row"),
])
def test_a_part_of_a_structure_said_without_its_noun(typed, read):
    assert normalize(typed, PLAIN).text == read


@pytest.mark.parametrize("said, read", [
    ("the can on my right i mean my left", "the can on my left"),
    ("take the third one no wait the second", "take the second one"),
    ("the red one sorry the blue one", "the blue one"),
    ("put it on the green one no wait the blue one", "put it on the blue one"),
    ("grab the big mug i meant the small mug", "grab the small mug"),
])
def test_a_self_repair_said_without_punctuation(said, read):
    assert repair(said)[0] == read


@pytest.mark.parametrize("text", ["the block with no label", "pick the red block i mean it", "no the red one",
                                  "is there no blue block"])
def test_words_of_repair_that_repair_nothing_stay(text):
    assert repair(text) == (text, None)
