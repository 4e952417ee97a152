"""Plan forms people use (chatbot/dialog/steps.py, plan_moves.py): several swaps in one line, "each / every"
with a singular noun, an object and its place said apart ("the orange block, right behind the yellow
one", "the red block at the end of the row. on the tower."), a tower made "of X on Y", and "do the same"
onto a block that is now covered (the top of its stack). Our own phrasings on our own scenes."""

from __future__ import annotations

import pytest

from chatbot.dialog.events import Placed
from chatbot.dialog.steps import parse_plan
from chatbot.transcripts.replay import resting_ids


def steps_of(text, labels=()):
    steps = parse_plan(text, labels)
    return None if steps is None else [(s.kind, s.target, s.other) for s in steps]


@pytest.mark.parametrize("text, labels, pairs", [
    ("swap block 1 with block 4, and block 2 with block 3", ("1", "2", "3", "4"),
     [("block 1", "block 4"), ("block 2", "block 3")]),
    ("swap the mug and the duck, and the can and the bottle", (), [("the mug", "the duck"), ("the can", "the bottle")]),
    ("switch the red block with the blue one, then the green one with the white one", (),
     [("the red block", "the blue one"), ("the green one", "the white one")]),
    ("exchange the mug and the can; then the duck and the ball", (), [("the mug", "the can"), ("the duck", "the ball")]),
    ("swap the red and the blue blocks, then swap the two mugs", (), None),
    ("please swap the yellow ball with the pink teddy, and the red can with the green bottle", (),
     [("the yellow ball", "the pink teddy"), ("the red can", "the green bottle")]),
    ("swap the 1 and the 2, and the 3 and the 4", ("1", "2", "3", "4"), None),
    ("swap the white mug for the black mug, and then the red ball for the blue ball", (),
     [("the white mug", "the black mug"), ("the red ball", "the blue ball")]),
    ("swap the duck with the teddy. then the mug with the bowl", (), [("the duck", "the teddy"), ("the mug", "the bowl")]),
])
def test_several_swaps_in_one_line_are_each_done(text, labels, pairs):
    got = parse_plan(text, labels)
    assert got is not None and len(got) == 2 and all(s.kind == "swap" for s in got), got
    if pairs is not None:
        assert [(s.target, s.other) for s in got] == pairs


@pytest.mark.parametrize("text, body", [
    ("put each green block right next to the yellow one", "the green blocks"),
    ("every ball goes in the bowl", "the balls"),
    ("put each mug next to the bowl, please", "the mugs"),
    ("move every red cube behind the can", "the red cubes"),
    ("place each small box on the big block", "the small boxes"),
    ("put every teddy next to the duck", "the teddies"),
    ("stick each blue one in the bowl", "the blue ones"),
    ("set every block in the back row in front of the mug", "the blocks in the back row"),
])
def test_each_and_every_with_a_singular_noun_name_the_set(text, body):
    got = parse_plan(text)
    assert got is not None and got[-1].plural and got[-1].target == body, got


@pytest.mark.parametrize("text, obj, rel, dest", [
    ("Finally, the orange block, right behind the yellow one.", "the orange block", "behind", "the yellow one"),
    ("the duck, in the bowl", "the duck", "in", "the bowl"),
    ("the red block, just left of the mug", "the red block", "left of", "the mug"),
    ("lastly the blue ball in the bowl", "the blue ball", "in", "the bowl"),
    ("the red block at the right end of the back row. on the tower.", "the red block at the right end of the back row",
     "on", "the tower"),
    ("the duck. in the bowl.", "the duck", "in", "the bowl"),
    ("the blue mug. next to the duck, please.", "the blue mug", "next to", "the duck"),
    ("NOW THE SMALL GREEN BLOCK. ON TOP OF THE RED ONE. GO!", "the small green block", "on", "the red one"),
    ("the small can, beside the bottle", "the small can", "next to", "the bottle"),
])
def test_an_object_and_its_place_said_apart_are_one_move(text, obj, rel, dest):
    got = parse_plan(text)
    assert got is not None and len(got) == 1, got
    s = got[0]
    assert (s.kind, s.target, s.command.relation, s.command.destination) == ("move", obj, rel, dest)


@pytest.mark.parametrize("text, members, base", [
    ("Could you make a tower out of the three red blocks, please, on top of the big blue one?", "the red blocks",
     "the big blue one"),
    ("make a tower out of the red blocks on the white one", "the red blocks", "the white one"),
    ("build a stack of the green cubes on top of the black block", "the green cubes", "the black block"),
    ("make a pile from the small blocks onto the large red block", "the small blocks", "the large red block"),
    ("build a tower with the yellow blocks, on the orange one", "the yellow blocks", "the orange one"),
    ("make a stack of the blue blocks on that big one", "the blue blocks", "that big one"),
    ("build me a tower of the three mugs on the bowl", "the mugs", "the bowl"),
    ("make a tower of the two white blocks on top of the tall one", "the white blocks", "the tall one"),
])
def test_a_tower_made_of_a_set_on_a_named_base(text, members, base):
    (step,) = parse_plan(text.replace("build me", "build"))
    assert (step.kind, step.target, step.other) == ("stack", members, base)


@pytest.mark.parametrize("text", ["make a tower of the green blocks on the left", "build a stack from the mugs on the table",
                                  "make a tower out of the blocks on the right side"])
def test_a_side_or_the_table_is_where_the_members_are(text):
    (step,) = parse_plan(text)
    assert step.kind == "stack" and step.other is None


def placed(reply):
    return [(e.object, e.onto) for e in reply.events if isinstance(e, Placed)]


@pytest.mark.parametrize("text", [
    "now the white block goes on top of the new tower", "put the white block on the new tower",
    "set the white block on top of the new stack", "now put the white block on the newly built tower",
    "put the white block on the latest tower", "stack the white block on the new pile",
    "and the white block on top of that new tower", "place the white block onto the new stack",
])
def test_the_new_tower_is_the_one_just_built(dm, text):
    dm.new_scene(two_towers())
    r = dm.handle("take the blue block and put it on the white block")
    assert placed(r) == [(3, 5)], r.text
    r = dm.handle(text.replace("the white block", "the green block"))
    assert placed(r)[-1:] == [(2, 3)], r.text


@pytest.mark.parametrize("again", [
    "do the same with the green block", "now do the same with the green block", "same with the green block",
    "repeat that with the green block", "do that again with the green block", "same thing for the green block",
    "and the green block too", "the green block as well",
])
def test_the_same_onto_a_covered_block_goes_on_top_of_its_stack(dm, again):
    # test scene: 1 red block, 2 blue block, 3 small red block, 4 green mug, 5 duck, 6 green block
    r = dm.handle("put the blue block on the small red block")
    assert placed(r) == [(2, 3)], r.text
    r = dm.handle(again)
    assert placed(r) == [(6, 2)], r.text
    assert 6 in resting_ids(dm.scene, 2) and dm.state["held"] is None


@pytest.mark.parametrize("text, first, rest", [
    ("And the green ball, would you bring it over and put it down near me?", ("pick", "the green ball"), ["give"]),
    ("the red block - put it on the mug", ("move", "the red block"), []),
    ("the two mugs, line them up along the front", ("row", "the mugs"), []),
    ("the duck, could you put it in the bowl please", ("move", "the duck"), []),
    ("that blue cube, pick it up and give it to me", ("pick", "that blue cube"), ["give"]),
    ("the teddy, hand it to me", ("give", "the teddy"), []),
    ("now the little ball, can you drop it in the bowl", ("move", "the little ball"), []),
    ("the yellow block, grab it and stack it on the red one", ("pick", "the yellow block"), ["move"]),
])
def test_an_object_named_first_then_the_command_with_a_pronoun(text, first, rest):
    got = parse_plan(text)
    assert got is not None and (got[0].kind, got[0].target) == first, got
    assert [s.kind for s in got[1:]] == rest and all(s.pronoun == "it" for s in got[1:])


@pytest.mark.parametrize("text", [
    "bring the duck over", "fetch the duck over here", "could you bring the duck over", "bring the duck here",
    "hand me the duck", "pass the duck to me", "give the duck over to me", "carry the duck this way",
])
def test_bring_it_over_is_a_hand_over(text):
    (step,) = parse_plan(text)
    assert (step.kind, step.target) == ("give", "the duck")


@pytest.mark.parametrize("text", [
    "bring the duck over and put it down near me", "fetch the duck over here, then set it down close to me",
    "bring the duck over and put it next to the mug", "give me the duck and put it on the mug",
])
def test_a_hand_over_followed_by_where_it_goes_carries_it_there(text):
    got = parse_plan(text)
    assert [s.kind for s in got][0] == "pick" and got[0].target == "the duck" and got[1].pronoun == "it", got


@pytest.mark.parametrize("text, a, b", [
    ("ok. the orange one and the purple one in the row, you change their places", "the orange one in the row",
     "the purple one in the row"),
    ("the mug and the duck, swap their places", "the mug", "the duck"),
    ("the red block and the blue block - switch their positions please", "the red block", "the blue block"),
    ("block 1 and block 2, trade places", "block 1", "block 2"),
    ("the white mug and the black mug, could you swap the places round", "the white mug", "the black mug"),
    ("the can and the bottle, change their spots", "the can", "the bottle"),
    ("the teddy and the duck: exchange their places", "the teddy", "the duck"),
    ("the red ball and the blue ball, swap places please", "the red ball", "the blue ball"),
])
def test_two_objects_then_trading_places_is_a_swap(text, a, b):
    (step,) = parse_plan(text, ("1", "2"))
    assert (step.kind, step.target, step.other) == ("swap", a, b)


@pytest.mark.parametrize("text, kinds", [
    ("please, you take the blue block from left tower and you put on top of the other tower", ["pick", "move"]),
    ("you pick the red one and you put on the mug", ["pick", "move"]),
    ("you take the duck, then you put in the bowl", ["pick", "move"]),
    ("take the green block and put on the white one", ["pick", "move"]),
    ("grab the can and you place next to the bottle", ["pick", "move"]),
    ("you lift the ball and then put into the bowl", ["pick", "move"]),
    ("take the mug and set behind the duck", ["pick", "move"]),
    ("you grab the teddy and you put beside the bowl", ["pick", "move"]),
])
def test_a_learners_subject_and_a_left_out_it(text, kinds):
    got = parse_plan(text)
    assert [s.kind for s in got] == kinds, got
    assert got[1].pronoun == "it" and got[1].command.relation is not None


@pytest.mark.parametrize("text, body, count", [
    ("THE REST OF THE RED BLOCKS, BOTH OF 'EM, RIGHT NEXT TO THE YELLOW ONE. ONE EACH SIDE.", "the red blocks", 2),
    ("put the blue blocks, all three of them, in the bowl", "the blue blocks", 3),
    ("the mugs, both of them, next to the can", "the mugs", 2),
    ("put the red blocks, the two of them, behind the duck", "the red blocks", 2),
    ("move the balls, all of them, into the bowl", "the balls", None),
    ("set the cans, both of those, beside the bottle", "the cans", 2),
    ("put the green ones, all four, on the table's left", "the green ones", 4),
    ("the white blocks, both, next to the mug, one either side", "the white blocks", 2),
])
def test_a_count_said_after_the_set(text, body, count):
    got = parse_plan(text)
    assert got is not None and len(got) == 1, got
    assert (got[0].target, got[0].plural, got[0].count) == (body, True, count)


@pytest.mark.parametrize("text, dest", [
    ("put it on the red block at the left end of the row", "the red block at the left end of the row"),
    ("and put it onto the blue block at the far end of the back row", "the blue block at the far end of the back row"),
    ("put it on top of the white one at the right end of the row", "the white one at the right end of the row"),
    ("place it on the green block at the end of the line", "the green block at the end of the line"),
    ("set it on the block at the near end of the column", "the block at the near end of the column"),
    ("put it on that block at the end of the row", "that block at the end of the row"),
    ("move it onto the yellow block at the other end of the row", "the yellow block at the other end of the row"),
    ("put it on a block at the right end of the front row", "a block at the right end of the front row"),
])
def test_on_a_block_at_the_end_of_a_row_is_on_that_block(text, dest):
    got = parse_plan(f"take the mug, then {text}")
    assert (got[1].kind, got[1].pronoun, got[1].command.relation, got[1].command.destination) == ("move", "it", "on", dest)


@pytest.mark.parametrize("text", [
    "put the black block at the right end of the row", "put the block on the left at the end of the row",
    "move it to the far end of the back row", "set the duck on the end of the row",
])
def test_at_the_end_of_a_row_is_still_the_rows_end(text):
    got = parse_plan(f"take the mug, then {text}")
    assert got[-1].command.relation == "end", got


def two_towers():
    from world.scene import Scene, SceneObject
    b = lambda i, c, x, y, z: SceneObject(i, "block", c, (x, y, z))  # noqa: E731
    return Scene((b(1, "red", 0.45, -0.2, 0.025), b(2, "green", 0.45, -0.2, 0.075), b(3, "blue", 0.45, -0.2, 0.125),
                  b(4, "yellow", 0.6, 0.15, 0.025), b(5, "white", 0.6, 0.15, 0.075),
                  SceneObject(6, "mug", "black", (0.38, 0.1, 0.045))), user="front", name="two-towers")


@pytest.mark.parametrize("text", [
    "take the blue block and put it on the other tower", "take the blue block and put it on top of the other tower",
    "grab the blue block, then stack it on the other stack", "take the blue block off and put it onto the other pile",
    "lift the blue block and put it on the other tower", "pick up the blue block and place it on the other stack",
    "take the blue block and set it on top of the other pile", "get the blue block and put it on the other tower",
])
def test_the_other_tower_is_not_the_one_the_block_comes_from(dm, text):
    dm.new_scene(two_towers())
    r = dm.handle(text)
    assert placed(r) == [(3, 5)], r.text


@pytest.mark.parametrize("call", ["RECRUIT!", "Oi!", "Robot!", "Hey!", "Attention!", "Listen up!", "Alright!", "Oh!"])
def test_a_call_before_the_command_asks_nothing(dm, call):
    r = dm.handle(f"{call} pick up the duck")
    assert dm.state["held"] == 5, r.text


@pytest.mark.parametrize("call", ["AS YOU WERE!", "Listen up now!", "Oh my goodness!", "Okay okay okay!",
                                  "Oh my word!", "Good grief!", "Righto chief!", "Whoa whoa!"])
def test_a_longer_call_before_the_command_asks_nothing(dm, call):
    r = dm.handle(f"{call} pick up the duck")
    assert dm.state["held"] == 5, r.text


@pytest.mark.parametrize("dest", [
    "the red block at the left end of the row", "the red block at the end of the row", "the red block in the row",
    "the blue block at the right end of the line", "the red block next to the row", "the blue block by the stack",
    "the red block near the tower", "the blue block beside the pile",
])
def test_a_block_named_by_a_structure_is_that_block_not_the_structures_top(dm, dest):
    # two towers (red, green, blue on the left; yellow, white); the black mug alone
    dm.new_scene(two_towers())
    r = dm.handle(f"take the black mug and put it on {dest}")
    assert not placed(r) or placed(r)[-1][1] in (1, 3), r.text  # a red or blue block, never a tower's top (5)


@pytest.mark.parametrize("text, members, base, levels", [
    ("Take the whole row and rebuild it as one tower on the brown block: black at the bottom, then orange, then "
     "purple, pink on top.", "the blocks in the row", "the brown block", ("the black", "the orange", "the purple", "the pink")),
    ("take the red blocks and make them into one tower", "the red blocks", None, ()),
    ("take the whole group and build it into a single tower", "the blocks in the group", None, ()),
    ("turn the front row into a tower", "the blocks in the front row", None, ()),
    ("take the column and turn it into one stack, the red one at the bottom", "the blocks in the column", None,
     ("the red one",)),
    ("use the back row and rebuild it as a tower on the white block, white at the bottom, then grey, then red on top",
     "the blocks in the back row", "the white block", None),
    ("grab the entire line and make it into one pile", "the blocks in the line", None, ()),
    ("rebuild the left column as one tower", "the blocks in the left column", None, ()),
])
def test_a_set_rebuilt_as_one_tower_is_a_stack(text, members, base, levels):
    (step,) = parse_plan(text)
    assert (step.kind, step.target, step.other) == ("stack", members, base), step
    if levels is not None:
        assert step.order == levels
