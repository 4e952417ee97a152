"""Compound commands as people phrase them (issue 14, dialog side): "the top two off the tower and put
them both on X", "the rest of that group" after a named one, a swap's "the blue one", "put X back and
Y right next to it", a row or tower said once for both objects of a swap, bare number labels, order
notes after a destination, "undo the swap", and acknowledgements ("good.", "cool,") never read as typos."""

from __future__ import annotations

import pytest

from chatbot.dialog.events import Placed
from chatbot.dialog.intent import parse_command
from chatbot.dialog.steps import parse_plan
from chatbot.dialog.wording import tidy
from chatbot.transcripts.replay import check_after, resting_ids
from world.scene import Scene, SceneObject

# a tower of three on the right (large red, medium blue, small green), two loose blocks and a mug
TOWER = Scene((
    SceneObject(1, "block", "red", (0.5, -0.15, 0.03), size="large"),
    SceneObject(2, "block", "blue", (0.5, -0.15, 0.085)),
    SceneObject(3, "block", "green", (0.5, -0.15, 0.13), size="small"),
    SceneObject(4, "block", "yellow", (0.5, 0.15, 0.025)),
    SceneObject(5, "block", "white", (0.62, 0.0, 0.025)),
    SceneObject(6, "mug", "black", (0.38, 0.05, 0.045)),
), user="front", name="plan-phrasings")


def steps_of(text, labels=()):
    steps = parse_plan(text, labels)
    return None if steps is None else [(s.kind, s.target, s.command.relation, s.command.destination) for s in steps]


def placed(reply):
    return [(e.object, e.onto) for e in reply.events if isinstance(e, Placed)]


def test_the_top_n_off_a_tower_is_a_set_taken_from_the_top():
    (take, put) = parse_plan("lift the top three blocks off the blue stack and set them all on the mug")
    assert (take.kind, take.target, take.top_n, take.count) == ("pick", "the blue stack", 3, 3)
    assert put.plural and put.target is None and put.command.destination == "the mug"
    (take, put) = parse_plan("take the top 2 off, then put them both next to the duck")
    assert take.top_n == 2 and take.target is None  # the tower just built
    assert put.plural and put.count == 2 and put.target is None


def test_an_order_note_after_a_destination_is_not_part_of_it():
    got = steps_of("lift the top two off and put them on the box, with the pink one ending up below the grey one")
    assert got[1][2:] == ("on", "the box")
    got = steps_of("take the top two off the stack, then put them on the box with the grey one lowest")
    assert got[1][2:] == ("on", "the box")


def test_taking_one_thing_off_another_keeps_the_landmark_for_finding_it():
    (take, put) = parse_plan("take the cube off the bowl and put it next to the can")
    assert (take.target, take.other) == ("the cube", "the bowl")
    (take, _) = parse_plan("take it off the table and put it on the box")
    assert take.other is None


def test_the_landmark_a_thing_is_taken_off_tells_which_one(dm):
    dm.handle("put the small red block on the blue block")
    r = dm.handle("take the red block off the blue block and put it next to the duck")
    assert [o for o, _ in placed(r)] == [3], r.text  # two red blocks: the one standing on the blue block
    dm.new_scene(TOWER)
    r = dm.handle("take the green block off the tower and put it next to the mug")
    assert [o for o, _ in placed(r)] == [3], r.text  # one green block: found by its own words


def test_the_rest_of_that_group():
    (_, rest) = parse_plan("put the small one in the box and the rest of that pile beside the can")
    assert rest.rest and rest.plural and rest.target == "the pile"


def test_a_swap_reads_its_and_as_the_pair_and_shares_a_trailing_row():
    assert steps_of("swap the pink cube and the grey cube in the far row") == [
        ("swap", "the pink cube in the far row", None, None)]
    (swap,) = parse_plan("switch the mug on the box and the can in the row")
    assert (swap.kind, swap.target, swap.other) == ("swap", "the mug on the box", "the can in the row")
    (swap,) = parse_plan("swap the duck with the cube at the end of the row")
    assert swap.target == "the duck"  # a landmark of a different noun stays with its own object


def test_put_back_then_a_move_beside_it():
    assert steps_of("put the can back where it was and the cup just next to it") == [
        ("put_back", "the can", None, None), ("move", "the cup", "next to", "it")]


@pytest.mark.parametrize("text, target, relation", [
    ("put the cup right next to the can", "the cup", "next to"),
    ("set the ball just behind the box", "the ball", "behind"),
    ("put the cube directly on the bowl", "the cube", "on"),
    ("put the one on the right next to the can", "the one on the right", "next to"),  # the side, not "right next to"
])
def test_intensifiers_before_a_relation(text, target, relation):
    cmd = parse_command(text)
    assert (cmd.target, cmd.relation) == (target, relation)


@pytest.mark.parametrize("text", ["undo the swap", "undo this stack", "undo that row"])
def test_undo_names_the_command(text):
    assert parse_command(text).kind == "undo"


def test_bare_number_labels_are_names_not_counts():
    labels = ["7", "8", "9"]
    assert steps_of("set 8 and then 9 on the grey one", labels) == [
        ("move", "number 8", "on", "the grey one"), ("move", "number 9", "on", "the grey one")]
    assert parse_plan("put 2 cubes on the box", labels)[0].count == 2  # before a plural noun it counts
    assert steps_of("swap 7 and 9", labels) == [("swap", "number 7", None, None)]


@pytest.mark.parametrize("typed", ["Good. Now put the cube on the box", "cool, swap the cup and the can",
                                   "Great, put it down", "nice. now the mug"])
def test_acknowledgements_are_not_typos(typed):
    known = {"gold", "col", "grey", "cube", "box", "cup", "can", "mug", "nine"}
    assert tidy(typed, known).split()[0].strip(".,").lower() == typed.split()[0].strip(".,").lower()


def test_top_two_off_the_tower_onto_a_block(dm):
    dm.new_scene(TOWER)
    r = dm.handle("take the top two blocks off the tower and put them on the yellow block")
    assert placed(r) == [(3, 4), (2, 3)]  # the top one comes off first and ends lowest
    assert resting_ids(dm.scene, 1) == [] and dm.state["held"] is None


def test_the_rest_leaves_out_what_this_command_already_moved(dm):
    r = dm.handle("put the blue block on the mug and the rest of the blocks next to the duck")
    moved = [o for o, _ in placed(r)]
    assert moved[0] == 2 and 2 not in moved[1:] and set(moved[1:]) <= {1, 3, 6}
    assert "I'll make 4 moves" in r.text


def test_a_swaps_one_borrows_the_first_objects_kind(dm):
    start = {o.id: o.position for o in dm.scene.objects}
    r = dm.handle("swap the blue block with the green one")  # a green block and a green mug stand there
    assert "Do you mean" not in r.text
    assert check_after({"moved": (2, 6), "unmoved": (4,)}, dm.scene, None, start) == []
    r = dm.handle("undo the swap")
    assert check_after({"unmoved": (2, 6)}, dm.scene, None, start) == []


def test_put_back_and_a_second_object_beside_it(dm):
    start = {o.id: o.position for o in dm.scene.objects}
    dm.handle("put the duck next to the mug")
    r = dm.handle("put the duck back where it was and the blue block right next to it")
    assert check_after({"unmoved": (5,), "next_to": ((2, 5),)}, dm.scene, None, start) == [], r.text


def test_a_stack_built_in_a_sweep_starts_from_the_side_said():
    (step,) = parse_plan("pile the back line onto the grey cube, working from the right to the left - rightmost first")
    assert (step.kind, step.target, step.other, step.sweep) == ("stack", "the back line", "the grey cube", "right")
    (step,) = parse_plan("stack the cubes from front to back")
    assert (step.kind, step.sweep, step.other) == ("stack", "front", None)


def test_a_sweep_stack_on_the_sim(dm):
    r = dm.handle("stack the blue block and the green block from left to right")
    # the person in front: the green block (robot y -0.26) is further to their left than the blue one (y -0.15)
    assert placed(r) == [(2, 6)]


def test_a_list_of_numbered_blocks_and_a_flat_note():
    labels = ["1", "2", "3"]
    assert steps_of("shift cubes 1, 2 and 3 over to the left of the bowl, all flat on the table", labels) == [
        ("move", "number 1", "left of", "the bowl"), ("move", "number 2", "left of", "the bowl"),
        ("move", "number 3", "left of", "the bowl")]
    assert steps_of("put it next to the bowl standing on the table")[0][2:] == ("next to", "the bowl")


def test_verbless_clauses_in_a_sequence():
    assert steps_of("the cup in the bowl, then the ball beside it") == [
        ("move", "the cup", "in", "the bowl"), ("move", "the ball", "next to", "it")]
    assert steps_of("lift the can and then onto the box") == [("pick", "the can", None, None), ("move", None, "on", "the box")]
    assert steps_of("the red one, then the blue one") == []  # names alone say no move


def test_both_alone_is_the_ones_just_named():
    (step,) = parse_plan("set both on the box")
    assert step.plural and step.count == 2 and step.target is None


def test_do_the_same_after_a_place_that_failed(dm):
    first = dm.handle("put the blue block on the duck")
    assert not placed(first)
    r = dm.handle("do the same with the green block")
    assert "Do the same as what" not in r.text and "duck" in r.text


# two rows of two: red at the back (far from the person in front), yellow at the front
ROWS = Scene((
    SceneObject(1, "block", "red", (0.42, 0.1, 0.025)),
    SceneObject(2, "block", "red", (0.42, -0.1, 0.025)),
    SceneObject(3, "block", "yellow", (0.58, 0.1, 0.025)),
    SceneObject(4, "block", "yellow", (0.58, -0.1, 0.025)),
), user="front", name="two-rows")


def test_each_member_on_its_own_landmark():
    (step,) = parse_plan("put every cube in the near row on top of the cube just behind it")
    assert step.plural and step.each_on == ("cube", "behind") and step.target == "the cubes in the near row"
    (step,) = parse_plan("set each mug onto the box to the left of it")
    assert step.each_on == ("box", "left of")


def test_each_member_on_the_block_behind_it_on_the_sim(dm):
    dm.new_scene(ROWS)
    r = dm.handle("put each yellow block on top of the block right behind it")
    assert sorted(placed(r)) == [(3, 1), (4, 2)], r.text


def test_over_there_is_where_the_last_move_went(dm):
    r = dm.handle("pick up the duck")
    r = dm.handle("put it over there")
    assert "Where is 'there'" in r.text and dm.state["held"] == 5  # nothing put anywhere yet: ask
    dm.handle("put it next to the mug")
    r = dm.handle("put the blue block over there")
    assert [o for o, _ in placed(r)] == [2]
    assert check_after({"next_to": ((2, 4),)}, dm.scene, None, {}) == []


def test_a_bare_rest_is_of_the_kind_just_moved_and_not_the_landmark(dm):
    dm.handle("put both red blocks next to the mug")
    r = dm.handle("put the rest next to the duck")
    assert sorted(o for o, _ in placed(r)) == [2, 6]  # the other blocks, not the mug or the duck


def test_a_question_about_a_block_in_a_row_is_about_that_block(dm):
    dm.new_scene(ROWS)
    r = dm.handle("put the left yellow block on the left red block")
    assert placed(r) == [(4, 2)], r.text
    text = dm.handle("what's on top of the left red block in the back row?").text
    assert "yellow block (4)" in text, text  # not the red block itself, as "what's in the back row" would be


def test_that_red_one_is_the_red_one_just_named(dm):
    r = dm.handle("put the small red block on the blue block")
    assert placed(r) == [(3, 2)]
    assert "small red block (3)" in dm.handle("what's on the blue block?").text
    dm.handle("put the duck next to the mug")  # the last one moved is now the duck
    r = dm.handle("put that red one next to the green block")
    assert [o for o, _ in placed(r)] == [3], r.text  # two red blocks stand there; the answer named this one
