"""Reading compound commands as people type them (issue 14): typos and hesitations tidied before the
steps are split (chatbot/dialog/wording.py), labels as names, "the near X", rows as destinations,
"do that again with X", "pick up both" with one hand, answers that carry a command, a plan's undo,
and the map mark for a relation question's answer."""

from __future__ import annotations

import pytest

from chatbot.clarify.answers import parse_answer
from chatbot.dialog.events import Picked, Placed
from chatbot.dialog.intent import parse_command
from chatbot.dialog.state import UNDO_STEPS, DialogState
from chatbot.dialog.steps import parse_plan
from chatbot.dialog.wording import tidy
from grounders.router import symbolic_words

KNOWN = symbolic_words()


def steps_of(text, labels=()):
    steps = parse_plan(text, labels)
    return None if steps is None else [(s.kind, s.target, s.command.relation, s.command.destination) for s in steps]


@pytest.mark.parametrize("typed, read", [
    ("pikc up the cube adn thne put it nxet to the bowl", "pick up the cube and then put it next to the bowl"),
    ("plcae the ball in fornt of the duck", "place the ball in front of the duck"),
    ("um, move the mug, uh, to the left", "move the mug, to the left"),
    ("could you like grab the teddy", "could you grab the teddy"),
    ("I would like the red one", "I would like the red one"),  # "like" before no verb is meant
    ("give me the arm", "give me the arm"),  # never corrected to a function word ("are")
    ("put the gren block on the rde one, thne the bleu one", "put the green block on the red one, then the blue one"),
])
def test_command_word_typos_and_hesitations(typed, read):
    assert tidy(typed, KNOWN) == read


def test_labels_are_kept_and_given_their_cue():
    labels = {"A": "block", "B": "block", "gran": "mug", "zest": "can"}
    assert tidy("put A on B", KNOWN, labels) == "put block A on block B"
    assert tidy("A red block on B", KNOWN, labels) == "A red block on block B"  # the article stays
    assert tidy("swap gran's mug and the zest", KNOWN, labels) == "swap the gran mug and the zest"
    assert tidy("put the block labelled A on the zest", KNOWN, labels) == "put the block labelled A on the zest"


def test_a_digit_label_is_a_name_not_a_count():
    assert steps_of("put the 4 on the 3") is not None  # no labels: "the 4" still reads as a count
    assert steps_of("put the 4 on the 3", ["4", "3"]) is None  # one plain command (intent.py reads it)
    assert steps_of("put the 2 red blocks next to the 7, then the 3 on the 7", ["7", "3", "2"]) == [
        ("move", "the red blocks", "next to", "number 7"), ("move", "number 3", "on", "number 7")]


def test_near_and_far_after_the_are_adjectives():
    cmd = parse_command("put the green block on the near red block")
    assert (cmd.target, cmd.relation, cmd.destination) == ("the green block", "on", "the near red block")
    assert parse_command("put it near the duck").relation == "next to"
    assert steps_of("put the green block on the near red block and then put the far blue block in the bowl") == [
        ("move", "the green block", "on", "the near red block"), ("move", "the far blue block", "in", "the bowl")]


@pytest.mark.parametrize("text, row", [
    ("move the duck to the back row", "the back row"),
    ("put the ball in the front row", "the front row"),
    ("add the cube to the row of blue blocks", "the row of blue blocks"),
])
def test_a_row_as_destination_is_its_end(text, row):
    (step,) = steps_of(text)
    assert step[2:] == ("end", row)


def test_an_object_in_a_row_is_no_row_destination():
    assert steps_of("put it on the block in the row") is None
    assert steps_of("put the duck next to the back row") is None


@pytest.mark.parametrize("text", ["do that again with the duck", "same again with the duck", "repeat that with the duck",
                                  "do it again but with the duck", "and the duck", "now the duck", "the duck as well",
                                  "now the duck too", "and now the same thing with the duck", "same with the duck please"])
def test_the_last_command_again(text):
    assert steps_of(text) == [("same", "the duck", None, None)]


def test_the_same_with_two_objects_is_a_step_each():
    assert steps_of("do the same with the duck and the ball") == [("same", "the duck", None, None),
                                                                   ("same", "the ball", None, None)]


def test_an_answer_naming_two_means_both():
    got = parse_answer("the two in front")
    assert (got.kind, got.description) == ("all", "in front")


def test_undo_keeps_only_instructions_whose_steps_fit_the_sim():
    st = DialogState()
    st.remember(2, False)
    st.remember(2, False)
    st.plan_steps[len(st.groups)] = 1
    st.remember(UNDO_STEPS - 2, False)  # a long plan: the oldest instruction no longer fits
    assert [n for n, _ in st.groups] == [2, UNDO_STEPS - 2]
    assert st.plan_steps == {1: 1}  # the plan's key moved with the dropped instruction


def placed(reply):
    return [e.object for e in reply.events if isinstance(e, Placed)]


def test_pick_up_both_with_one_hand_asks_where_and_moves_nothing(dm):
    reply = dm.handle("pick up both red blocks")
    assert "one thing at a time" in reply.text and "Where should I put them" in reply.text
    assert not any(isinstance(e, (Picked, Placed)) for e in reply.events) and dm.state["held"] is None
    reply = dm.handle("next to the duck")
    assert sorted(placed(reply)) == [1, 3] and dm.state["held"] is None


def test_pick_then_put_them_moves_each(dm):
    reply = dm.handle("pick up the red blocks and put them next to the duck")
    assert sorted(placed(reply)) == [1, 3] and dm.state["held"] is None


def test_a_destination_pronoun_after_an_answer_is_the_answered_object(dm):
    assert "?" in dm.handle("put the red block on the green block").text
    reply = dm.handle("the small one, and then put the blue block on it")
    events = [(e.object, e.onto) for e in reply.events if isinstance(e, Placed)]
    assert events == [(3, 6), (2, 3)]


def test_a_relation_answer_is_marked_on_the_map(dm):
    reply = dm.handle("which mug is closest to the duck?")
    assert "green mug (4)" in reply.text and reply.highlight == 4
    assert dm.handle("how many ducks are there?").highlight is None


@pytest.mark.parametrize("text", ["undo everything", "actually undo that", "oops, take that back", "no wait, undo",
                                  "undo that last move", "undo the whole thing", "undo all of that"])
def test_undo_said_many_ways(text):
    assert parse_command(text).kind == "undo"


def test_a_kind_possessive_side_and_a_leading_first():
    assert tidy("put the duck on the teddy's left", KNOWN) == "put the duck to the left of the teddy"
    assert steps_of("first put the small duck in the bowl, then the big duck next to the bottle") == [
        ("move", "the small duck", "in", "the bowl"), ("move", "the big duck", "next to", "the bottle")]


def test_one_and_the_other_one_take_the_kind_said_before(dm):
    reply = dm.handle("put the small red block next to the duck, then put the other one next to the mug")
    assert placed(reply) == [3, 1]
    dm.handle("reset")
    reply = dm.handle("put the small red block next to the duck and then put the big red one next to the mug")
    assert placed(reply) == [3, 1]


@pytest.mark.parametrize("text", ["make a tower of the red blocks and put the duck on the top",
                                  "stack the red blocks, then the duck on top of the stack",
                                  "stack the red blocks and put the duck on top of it"])
def test_on_the_top_after_a_stack_is_the_new_tower(dm, text):
    reply = dm.handle(text)
    assert [(e.object, e.onto) for e in reply.events if isinstance(e, Placed)] == [(3, 1), (5, 3)]


def test_wants_and_goes_are_places():
    assert steps_of("I want the big duck next to the bottle and the little one in the bowl") == [
        ("move", "the big duck", "next to", "the bottle"), ("move", "the little one", "in", "the bowl")]
    assert steps_of("grab the duck and drop it in the bowl, then the ball goes next to the mug") == [
        ("pick", "the duck", None, None), ("move", None, "in", "the bowl"), ("move", "the ball", "next to", "the mug")]
    assert parse_command("I want the red ball").kind == "pick"


def test_there_is_the_last_destination(dm):
    reply = dm.handle("put the small red block next to the duck, and after that put the blue block near there too")
    assert placed(reply) == [3, 2]
