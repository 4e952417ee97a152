"""Reading (chatbot/dialog/intent.py, steps.py, plan_slots.py), in words written for these tests: an undo
after a remark ("nope, undo", "sorry, that was wrong. please undo it"), a swap of a counted or paired
plural ("swap the 2 mugs", "switch both cans round"), and "the green ones" read as one phrase."""

from __future__ import annotations

import pytest

from chatbot.dialog.events import Placed
from chatbot.dialog.intent import parse_command
from chatbot.dialog.plan_slots import fill_kind
from chatbot.dialog.steps import parse_plan


@pytest.mark.parametrize("text", [
    "nope, undo",
    "oops, wrong one. undo",
    "sorry, I think that was a mistake. Please undo that.",
    "ugh, that's wrong, undo it",
    "my bad, can you undo the last move",
    "actually, undo the swap",
    "whoops! please undo that",
    "hmm no, just undo that",
])
def test_an_undo_after_a_remark_is_an_undo(text):
    assert parse_command(text).kind == "undo"


@pytest.mark.parametrize("text", ["no, put it on the mug", "sorry, put the duck back", "oops, the other one",
                                  "wait, what did you undo?"])
def test_a_remark_before_another_command_is_not_an_undo(text):
    assert parse_command(text).kind != "undo"


@pytest.mark.parametrize("text,noun", [
    ("swap the 2 bottles", "bottles"), ("swap the two mugs", "mugs"), ("switch the two cans around", "cans"),
    ("swap both blocks over", "blocks"), ("exchange the places of the two balls", "balls"),
    ("switch round the 2 ducks", "ducks"), ("swap these two legos", "legos"), ("swap both of the teddies", "teddies"),
])
def test_a_counted_pair_is_one_swap_of_two(text, noun):
    plan = parse_plan(text)
    assert plan is not None and len(plan) == 1 and plan[0].kind == "swap"
    assert plan[0].count == 2 and plan[0].target is not None and noun in plan[0].target


def test_a_counted_swap_swaps_the_pair(dm):
    before = {o.id: o.position for o in dm.scene.objects}
    r = dm.handle("swap the 2 red blocks")
    assert [e.object for e in r.events if isinstance(e, Placed)][-2:] in ([3, 1], [1, 3]), r.text
    now = dm.scene
    assert abs(now.by_id(1).position[1] - before[3][1]) < 0.03 and abs(now.by_id(3).position[1] - before[1][1]) < 0.03


@pytest.mark.parametrize("phrase,want", [
    ("the green ones", "the green ones"), ("green", "the green one"), ("the big red", "the big red one"),
    ("small blue ones", "the small blue ones"), ("the blue one", "the blue one"),
])
def test_fill_kind_leaves_ones_alone(phrase, want):
    assert fill_kind(phrase) == want
