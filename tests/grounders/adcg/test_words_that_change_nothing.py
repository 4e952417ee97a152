"""Over-asking (issue 13): words that change nothing are one table (lexicon.NO_REFERENT_CLASSES), read
alike by ADCG's unread-word check, the router and the typo matcher. Each class below is said in many
ways on scenes written here; beside each, a word that could change the referent still asks (rule 5).

Scenes: the person stands at the robot's left in `table` (toward them is +y, their left is +x), in
front in `hand_laid` (toward them is +x, their left is -y)."""

import pytest

from grounders import lexicon as lx
from grounders.base import NEURAL
from grounders.normalize import normalize
from grounders.router import rule_for, symbolic_words
from world.scene import Scene, SceneObject

from .conftest import block


def _obj(i: int, kind: str, color: str, x: float, y: float, z: float = 0.04) -> SceneObject:
    return SceneObject(id=i, kind=kind, color=color, position=(x, y, z))


@pytest.fixture(scope="module")
def table() -> Scene:
    """A mixed table, no two objects alike: red mug 1, blue mug 2, green bottle 3, yellow duck 4, white can 5."""
    return Scene(objects=(_obj(1, "mug", "red", 0.45, -0.2), _obj(2, "mug", "blue", 0.45, 0.05),
                          _obj(3, "bottle", "green", 0.6, 0.2, 0.08), _obj(4, "duck", "yellow", 0.65, -0.1),
                          _obj(5, "can", "white", 0.38, 0.22, 0.06)), user="left")


@pytest.fixture(scope="module")
def hand_laid() -> Scene:
    """A back row of five laid by hand that bends away from the person at its right end (red 1, blue 2,
    yellow 3, green 4, white 5, left to right), a column on their left that drifts right as it comes
    toward them (orange 6 far, purple 7, pink 8, orange 9 near), and a loose blue block 10."""
    row = [block(1, "red", 0.40, -0.10), block(2, "blue", 0.405, -0.04), block(3, "yellow", 0.398, 0.02),
           block(4, "green", 0.385, 0.08), block(5, "white", 0.36, 0.135)]
    column = [block(6, "orange", 0.52, -0.30), block(7, "purple", 0.58, -0.305), block(8, "pink", 0.64, -0.29),
              block(9, "orange", 0.70, -0.27)]
    return Scene(objects=(*row, *column, block(10, "blue", 0.66, 0.15)), user="front")


def test_the_table_holds_every_class_and_the_old_names_stay_in_it():
    for name in ("FUNCTION_WORDS", "DISCOURSE_OPENERS", "SETTING_NOUNS", "POSTURE_VERBS", "MOTION_VERBS",
                 "HAND_SHAPE_WORDS", "HAND_SHAPE_VERBS", "CLITICS", "HEDGE_WORDS", "REMARK_WORDS"):
        assert getattr(lx, name) <= lx.NO_REFERENT_WORDS, name
    # "can" is the modal and the kind: a known word, so never one the unread-word check looks at
    assert lx.NO_REFERENT_WORDS & (set(lx.COLOR_WORDS) | set(lx.KIND_WORDS) | set(lx.SIZE_WORDS)) <= {"can"}


# --- the router: a word that changes nothing is no open vocabulary -------------------------------

@pytest.mark.parametrize("text", [
    "I think I'll have the yellow duck",
    "let's have the green bottle, sorry",
    "it's the white can, goodness",
    "thanks, I'll have the red mug",
    "the blue mug - don't worry, I'll wait",
    "I'd say the green bottle",
    "we'd call that the duck, the yellow one",
    "hmm, there's the red mug, isn't there, that one",
    "gosh, bring me the white can",
])
def test_words_that_change_nothing_do_not_send_the_line_to_the_caption_scorer(table, text):
    choice, reason = rule_for(text, table)
    assert choice != NEURAL, reason


@pytest.mark.parametrize("text", ["the striped mug", "the shiny bottle on my left", "grab the rubber duck"])
def test_a_word_no_symbol_covers_still_goes_to_the_caption_scorer(table, text):
    assert rule_for(text, table)[0] == NEURAL


# --- ADCG: the speaker's framings, interjections and remarks are noted, and it acts ----------------

@pytest.mark.parametrize("text, gold", [
    ("I think I'll have the yellow duck", 4),
    ("let's have the green bottle, sorry", 3),
    ("goodness, the blue mug please", 2),
    ("gosh, bring me the white can", 5),
    ("I'll take the blue mug, I reckon", 2),
    ("it's the green bottle I'm after", 3),
    ("it is the yellow duck", 4),
    ("the white can - silly me, I forgot to say it", 5),
    ("blimey, the red mug", 1),
])
def test_the_speakers_framing_and_remarks_change_nothing(grounder, table, text, gold):
    g = grounder.ground(text, table)
    assert g.referents == (gold,) and not g.ambiguous and g.reason is None, g


@pytest.mark.parametrize("text", ["the red mug, close enough to the edge", "the mug with the chipped handle",
                                  "the duck sitting in the puddle"])
def test_a_content_word_beside_a_remark_still_asks(grounder, table, text):
    g = grounder.ground(text, table)
    assert g.ambiguous and g.reason and "know the word" in g.reason, g


# --- a bare verb on "it" after the object: how to do it, not which -------------------------------

@pytest.mark.parametrize("text, gold", [
    ("put the blue mug on the white can, balance it on top", 2),
    ("pick up the yellow duck, wiggle it free", 4),
    ("grab the green bottle and tilt it a bit", 3),
    ("the red mug, jiggle it loose first", 1),
    ("take the white can, nudge it gently", 5),
    ("lift the blue mug, then twist it round", 2),
    ("the yellow duck: cradle it in your hand", 4),
    ("fetch the green bottle, hug it close", 3),
])
def test_a_bare_verb_on_it_after_the_object_says_how(grounder, table, text, gold):
    g = grounder.ground(text, table)
    assert g.referents == (gold,) and not g.ambiguous and g.reason is None, g


def test_a_clause_about_the_doing_that_names_a_count_is_still_read(grounder, table):
    g = grounder.ground("put the blue mug on the white can, make it two", table)
    assert g.ambiguous and "know the word" in g.reason, g


@pytest.mark.parametrize("text", ["the mug that cradles it", "the bottle that props it up", "the can which shields it"])
def test_a_relative_clause_on_it_still_describes(grounder, table, text):
    g = grounder.ground(text, table)
    assert g.ambiguous and "know the word" in g.reason, g


# --- how a hand-laid line runs: the clause goes, its places are not read as the object's ------------

@pytest.mark.parametrize("text, gold", [
    ("the row that bends away from me at the right end, its middle block", 3),
    ("in the back row, which curves off at the far end, take the yellow block", 3),
    ("the column on my left that drifts a bit to the right as it comes toward me, the purple one in it", 7),
    ("grab the blue block from the line that climbs away on the right", 2),
    ("the far row - it wanders a little - the leftmost block", 1),
    ("from the column that veers right, the nearest block", 9),
    ("the back line, it sags at the end, pick the green one", 4),
    ("the column that wobbles, the pink block", 8),
    ("the back row, which is slightly bent, the block at its left end", 1),
    ("the back row - curving away at the right end - the second block from my left", 2),
    ("The column on my left, drifting toward the right as it comes to me, the pink block", 8),
])
def test_a_clause_on_how_a_line_runs_changes_nothing(grounder, hand_laid, text, gold):
    g = grounder.ground(text, hand_laid)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_the_clause_is_noted():
    n = normalize("the row that bends away at its right end, its middle block", symbolic_words())
    assert "bends" not in n.text and "right end" not in n.text
    assert any("hand-laid line" in note for note in n.notes), n.notes


@pytest.mark.parametrize("typed", ["lined", "straight", "bends", "worry", "goodness"])
def test_the_typo_matcher_never_corrects_a_word_of_the_table(typed):
    n = normalize(f"the red block {typed}", symbolic_words())
    assert typed in n.text.split() or not any("typo" in note for note in n.notes), n


# --- "the one ..., the red mug": the noun group said after "the one" restates it --------------------
# Left to the flat parse, it was a landmark with no preposition ("the one next to the red mug"), and
# the stated kind and colour were overridden.

@pytest.mark.parametrize("text, gold", [
    ("the one, the blue mug", 2),
    ("that's the one I want, the blue mug", 2),
    ("the one I mean - the yellow duck", 4),
    ("the one on the right, the red mug", 1),  # x 0.45: right of the table's centre line as they see it
    ("the one near me, the white can", 5),
    ("that one by the duck - the red mug", 1),
    ("this one here, green bottle", 3),
    ("the thing, yellow duck", 4),
])
def test_a_noun_group_after_the_one_restates_it(grounder, table, text, gold):
    g = grounder.ground(text, table)
    assert g.referents == (gold,) and not g.ambiguous, g


# --- "don't move it", "don't worry about that": how to do it, not an exclusion ----------------------

@pytest.mark.parametrize("text, gold", [
    ("just show me the blue mug, don't move it", 2),
    ("the red mug - but don't worry if it's wet", 1),
    ("grab the yellow duck, don't drop it", 4),
    ("the green bottle please, do not knock the others over", 3),
    ("the white can, and don't rush", 5),
    ("never mind the mess, the blue mug", 2),
    ("pick up the white can, don't squeeze it too hard", 5),
    ("the green bottle: don't tip it", 3),
])
def test_a_piece_on_how_not_to_do_it_is_no_exclusion(grounder, table, text, gold):
    g = grounder.ground(text, table)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text", ["not the red mug, the other mug", "the other mug, not the red one"])
def test_a_negated_verb_of_choosing_still_excludes(grounder, table, text):
    g = grounder.ground(text, table)
    assert 1 not in g.referents, g


# --- height said of an object is its size; "the ..., the small one" restates it ---------------------
# "short" / "tall" of a bottle or a can asked "I read 'short' only of a row, column, tower or group";
# and "the green bottle, the short one" read the second noun group as a landmark ("next to the small one").

@pytest.fixture(scope="module")
def bottles_and_cans() -> Scene:
    """The person at the robot's right: a small green bottle 1, a large green bottle 2, a small red can 3,
    a large red can 4, a blue mug 5."""
    def sized(i, kind, color, x, y, z, size):
        return SceneObject(id=i, kind=kind, color=color, position=(x, y, z), size=size)
    return Scene(objects=(sized(1, "bottle", "green", 0.45, -0.15, 0.08, "small"),
                          sized(2, "bottle", "green", 0.60, 0.12, 0.1, "large"),
                          sized(3, "can", "red", 0.40, 0.18, 0.05, "small"), sized(4, "can", "red", 0.62, -0.2, 0.07, "large"),
                          sized(5, "mug", "blue", 0.52, 0.0, 0.04, "medium")), user="right")


@pytest.mark.parametrize("text, gold", [
    ("the short bottle", 1),
    ("grab the taller of the two cans", 4),
    ("the tallest bottle please", 2),
    ("the green bottle, the short one", 1),
    ("hand me the shorter can", 3),
    ("pick up the tall red can", 4),
    ("which bottle is the tall one", 2),
    ("tall can", 4),
])
def test_a_height_said_of_an_object_is_its_size(grounder, bottles_and_cans, text, gold):
    g = grounder.ground(text, bottles_and_cans)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, gold", [
    ("the green bottle, the small one", 1),
    ("the red can - the big one - please", 4),
    ("that bottle, the little one", 1),
    ("get the can, the large one, for me", 4),
    ("the bottle, the big green one", 2),
    ("the mug, the blue one", 5),
    ("the can, um, the small one", 3),
    ("bottle... the large one", 2),
])
def test_the_one_said_again_with_its_adjectives_restates_the_object(grounder, bottles_and_cans, text, gold):
    g = grounder.ground(text, bottles_and_cans)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("words", [["the", "short", "tower"], ["the", "short", "block"], ["the", "tall", "one"],
                                   ["the", "short", "row", "of", "bottles"]])
def test_a_height_of_a_block_a_structure_or_nothing_named_stays(words):
    from grounders.phrasing import heights_as_sizes

    assert heights_as_sizes(list(words), []) == words


# --- a verb of where a thing is, never a typo ("stuck" is not "stack" or "stick") -------------------

@pytest.mark.parametrize("text, gold", [
    ("the block stuck between the blue one and the green one in the back row", 3),
    ("the purple one, wedged in the column on my left", 7),
    ("the orange block perched at the far end of the column", 6),
    ("the green block nestled right of the yellow", 4),
    ("the white block stuck at the end of the back row", 5),
    ("the red one stuck at the left end of the back row", 1),
    ("the pink block that's wedged in the column", 8),
    ("the blue cube perched on its own over on the right", 10),
])
def test_a_verb_of_where_a_thing_is_changes_nothing(grounder, hand_laid, text, gold):
    g = grounder.ground(text, hand_laid)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_a_conjunct_is_never_read_as_a_restatement():
    """"between the blue one and the small red one": the noun group after "and" is the second landmark;
    without the "and" ("the mug, the small one") it restates the mug."""
    from grounders.adcg.grammar import fallback_tree

    conj = fallback_tree("the ball between the blue one and the small red one".split(),
                         "DT NN IN DT JJ NN CC DT JJ JJ NN".split())
    assert ["the", "small", "red", "one"] in [t.leaves() for t in conj.subtrees(lambda t: t.label() == "NP")]
    again = fallback_tree("the mug the small one".split(), "DT NN DT JJ NN".split())
    assert again[0].leaves() == ["the", "small", "mug"], again


# --- an endearment is no typo: "love" was corrected to "lone" ("the left one of those, love" then meant
# a block standing alone) -------------------------------------------------------------------------

@pytest.mark.parametrize("text, gold", [
    ("hand me the yellow duck, love", 4),
    ("the red mug, love", 1),
    ("love, could you grab the green bottle", 3),
    ("pass the white can over, there's a love", 5),
    ("the blue mug please love", 2),
    ("and now the duck, love, the yellow one", 4),
    ("thanks love, now the red mug", 1),
    ("get the bottle for me love", 3),
])
def test_love_said_to_the_robot_changes_nothing(grounder, table, text, gold):
    assert "lone" not in normalize(text, symbolic_words()).text.split()
    g = grounder.ground(text, table)
    assert g.referents == (gold,) and not g.ambiguous, (text, g.referents, g.reason)
