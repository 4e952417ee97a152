"""Hurried and non-native phrasings read as plans (chatbot/dialog/step_forms.py via steps.py)."""

import pytest

from chatbot.dialog.step_forms import ordered_stack, reword, shared_noun
from chatbot.dialog.steps import parse_plan


def read(text):
    steps = parse_plan(text)
    return None if steps is None else [(s.kind, s.target, s.command.relation, s.command.destination) for s in steps]


@pytest.mark.parametrize("text,plain", [
    ("the mug, put it next to the tray", "put the mug next to the tray"),
    ("the small cup put on the box", "put the small cup on the box"),
    ("then the box, give it to me", "then give the box to me"),
    ("the pen take out of the bowl", "take the pen off the bowl"),
    ("put the cup next of the bowl", "put the cup next to the bowl"),
    ("set the duck behind of the lamp", "set the duck behind the lamp"),
    ("put the cup back on its own place", "put the cup back"),
    ("put them back how they were", "put them back where they were"),
    ("return the cups to where they started", "put the cups back where they were"),
])
def test_reword_puts_the_verb_first_and_fixes_the_small_words(text, plain):
    assert reword(text) == plain


@pytest.mark.parametrize("text", ["pick up the teddy and put it next to the mug", "put the red block on the blue one",
                                  "the red one, and put it in the bowl", "the one on the left"])
def test_reword_leaves_ordinary_orders_alone(text):
    assert reword(text) == text


def test_object_first_clauses_become_steps():
    assert read("the lamp, move it next to the tray, and the pen put behind of the cup") == [
        ("move", "the lamp", "next to", "the tray"), ("move", "the pen", "behind", "the cup")]
    assert read("the pen take out of the bowl and put it on the box") == [
        ("pick", "the pen", None, None), ("move", None, "on", "the box")]


def test_put_back_phrasings():
    (step,) = parse_plan("put both of them back where they were")
    assert (step.kind, step.target, step.plural, step.count) == ("put_back", None, True, 2)
    (step,) = parse_plan("nope, put them back how they were")
    assert (step.kind, step.plural) == ("put_back", True)
    steps = parse_plan("the cup put on the box, then the pen back where it was before")
    assert [(s.kind, s.target) for s in steps] == [("move", "the cup"), ("put_back", "the pen")]


def test_give_me_hands_each_over_one_or_several():
    assert read("give me the pen and the cup") == [("give", "the pen", None, None), ("give", "the cup", None, None)]
    (step,) = parse_plan("could you give me both cups")
    assert (step.kind, step.target, step.plural, step.count) == ("give", "the cups", True, 2)
    (step,) = parse_plan("give me the pen")  # handed over, like "hand me the pen"
    assert step.kind == "give" and step.target == "the pen"


@pytest.mark.parametrize("text,members,levels,base", [
    ("stack the cubes with the white one at the bottom, then the red one, then the green one on top",
     "the cubes", ("the white one", "the red one", "the green one"), None),
    ("build a tower of x, y and z. x is at the bottom, y on x, and z at the top", "x, y and z",
     ("the x", "the y", "the z"), None),
    ("stack the little ones on top of the big box - green first, then red", "the little ones",
     ("the green", "the red"), "the big box"),
    ("move the two cubes onto the tall tower, red first and then the white one", "the two cubes",
     ("the red", "the white one"), "the tall tower"),
])
def test_ordered_towers(text, members, levels, base):
    assert ordered_stack(text) == (members, levels, base)


@pytest.mark.parametrize("text", ["stack the red blocks", "put the cup on the box", "put the cup on the box, red first"])
def test_no_order_said_is_no_ordered_tower(text):
    assert ordered_stack(text) is None or parse_plan(text) is None or parse_plan(text)[0].order == ()


def test_a_listed_tower_grounds_each_level():
    (step,) = parse_plan("make a tower from the cup, the box and the tin, the box at the bottom")
    assert (step.kind, step.target, step.order) == ("stack", None, ("the box", "the cup", "the tin"))


def test_a_noun_said_once_serves_the_list():
    assert shared_noun(["the red", "the blue mug"]) == ["the red mug", "the blue mug"]
    assert shared_noun(["the duck", "the red one"]) == ["the duck", "the red one"]
    assert read("put the small and the big cup back") == [("put_back", "the small cup", None, None),
                                                          ("put_back", "the big cup", None, None)]


def test_a_row_beside_landmarks():
    (step,) = parse_plan("line the tins up in front of the two boxes")
    assert (step.kind, step.target, step.other, step.command.relation) == ("row", "the tins", "the two boxes",
                                                                           "in front of")


def test_an_unknown_verb_does_not_borrow_the_one_before():
    steps = parse_plan("put the cup on the box and then wobble the pen")
    assert steps[-1].kind == "unknown"


def test_and_x_as_well_repeats_the_whole_step():
    assert [(s.kind, s.target) for s in parse_plan("put the cups back where they were, and the tin as well")] == [
        ("put_back", "the cups"), ("put_back", "the tin")]
    assert read("move the tin next to the box, and the pen too") == [("move", "the tin", "next to", "the box"),
                                                                     ("move", "the pen", "next to", "the box")]
