"""A command read as a plan (chatbot/dialog/steps.py): sequences, quantifiers, collective goals."""

import pytest

from chatbot.dialog.steps import parse_plan


def kinds(text):
    steps = parse_plan(text)
    return None if steps is None else [(s.kind, s.target, s.command.relation, s.command.destination) for s in steps]


@pytest.mark.parametrize("text", ["pick up the red block", "put it on the blue mug", "put the yellow block between the "
                                  "red block and the blue block", "grab the cube in between the big red block and the "
                                  "blue one", "pick up the block between the two green blocks", "put it back",
                                  "put the teddy next to the white mug", "how many blocks are there", "undo"])
def test_plain_commands_are_no_plan(text):
    assert parse_plan(text) is None


def test_sequences():
    assert kinds("pick up the teddy and put it next to the white mug") == [
        ("pick", "the teddy", None, None), ("move", None, "next to", "the white mug")]
    assert kinds("put the green block on the red block then put the blue block on the green block") == [
        ("move", "the green block", "on", "the red block"), ("move", "the blue block", "on", "the green block")]
    assert kinds("put the white mug next to the red mug and the duck next to the blue mug") == [
        ("move", "the white mug", "next to", "the red mug"), ("move", "the duck", "next to", "the blue mug")]
    assert kinds("orange on purple, then red on orange") == [("move", "orange", "on", "purple"),
                                                              ("move", "red", "on", "orange")]
    assert kinds("put the purple one and then the orange one on the other tower") == [
        ("move", "the purple one", "on", "the other tower"), ("move", "the orange one", "on", "the other tower")]


def test_object_conjunction_shares_the_destination():
    assert kinds("put the orange ball and the green ball in the bowl") == [
        ("move", "the orange ball", "in", "the bowl"), ("move", "the green ball", "in", "the bowl")]


def test_quantifiers():
    (step,) = parse_plan("move all the red blocks to the left")
    assert step.plural and step.target == "the red blocks" and step.command.region == "left"
    (step,) = parse_plan("hi! could you put both balls in the blue bowl?")
    assert step.plural and step.count == 2 and step.command.destination == "the blue bowl"
    (step,) = parse_plan("put every ball in the bowl")
    assert step.plural and step.target == "the balls"  # "every ball": the set, named as a plural for the grounder
    (step,) = parse_plan("other 2 reds on top of each other, large at bottom")
    assert (step.kind, step.count, step.rest) == ("stack", 2, True)


def test_collective_goals_and_special_verbs():
    assert parse_plan("stack the red blocks")[0].kind == "stack"
    (tower,) = parse_plan("make a tower of the red blocks: the one nearest me at the bottom, then the middle one, "
                          "then the far one")
    assert tower.kind == "stack" and tower.order == ("the one nearest me", "the middle one", "the far one")
    row = parse_plan("put the blocks in a row along the front")[0]
    assert (row.kind, row.region) == ("row", "front")
    assert parse_plan("line up the mugs")[0].kind == "row"
    swap = parse_plan("swap the mug and the duck")[0]
    assert (swap.kind, swap.target, swap.other) == ("swap", "the mug", "the duck")
    assert parse_plan("thanks :) now swap the two ducks please")[0].count == 2
    assert (parse_plan("do the same with the blue one")[0].kind, parse_plan("and the ball too")[0].kind) == ("same", "same")
    assert parse_plan("hand me the sprite")[0].kind == "give"
    assert parse_plan("put the pink ball down near me")[0].kind == "give"
    assert parse_plan("give it to me")[0].pronoun == "it"
    where = parse_plan("now put the milk where the coke was at the start")[0]
    assert (where.command.relation, where.other, where.rest) == ("where", "the coke", True)
