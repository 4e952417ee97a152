"""Commands said as the continuation of the one before, on scenes written for these tests: a verbless
place after "and" / "now" / "then" is a move ("and the cup on the tray"), several handed over with a
note on how they stand ("both cups side by side, close to me"), and a side said as "the far side of
X" while a question is open is a new command read as the plan reader reads it (behind X)."""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.steps import parse_plan
from chatbot.transcripts.replay import check_after
from world.scene import Scene, SceneObject


def read(text):
    steps = parse_plan(text)
    return None if steps is None else [(s.kind, s.target, s.command.relation, s.command.destination) for s in steps]


@pytest.mark.parametrize("text, target, relation, landmark", [
    ("and the green ball in the black bowl", "the green ball", "in", "the black bowl"),
    ("and then the cup on the tray", "the cup", "on", "the tray"),
    ("now the little duck next to the can", "the little duck", "next to", "the can"),
    ("then the red block behind the bottle", "the red block", "behind", "the bottle"),
    ("and the yellow one to the left of the mug", "the yellow one", "left of", "the mug"),
    ("next, the box in front of the teddy", "the box", "in front of", "the teddy"),
    ("and also the orange ball into the white bowl", "the orange ball", "in", "the white bowl"),
    ("now the blue can beside the big mug please", "the blue can", "next to", "the big mug"),
])
def test_a_verbless_place_after_a_command_is_a_move(text, target, relation, landmark):
    assert read(text) == [("move", target, relation, landmark)]


@pytest.mark.parametrize("text", ["and the red one", "now the duck", "and the mug on the left"])
def test_a_bare_name_after_a_command_is_not_made_a_move_to_a_landmark(text):
    got = read(text)
    assert not got or all(kind != "move" or landmark is None for kind, _, _, landmark in got)


@pytest.mark.parametrize("text, target, count", [
    ("now put both teddies side by side, close to me", "the teddies", 2),
    ("put the two mugs together near me", "the mugs", 2),
    ("move all the ducks next to each other, toward me", "the ducks", None),
    ("set both cans down side by side near me", "the cans", 2),
    ("put the three blocks beside one another close to me", "the blocks", 3),
    ("bring every ball over to me", "the balls", None),  # "every ball": the set, named as a plural (dlg10)
    ("put both cups down by me", "the cups", 2),
    ("place all the legos together on my side", "the legos", None),
])
def test_several_handed_over_with_a_note_on_how_they_stand(text, target, count):
    steps = parse_plan(text)
    assert steps and len(steps) == 1
    assert (steps[0].kind, steps[0].target, steps[0].plural, steps[0].count) == ("give", target, True, count)


# a person in front (their left is -y): two yellow ducks, so "the duck" asks; a ball and a mug apart
TABLE = Scene((SceneObject(1, "duck", "yellow", (0.45, -0.2, 0.035)), SceneObject(2, "duck", "yellow", (0.45, 0.2, 0.035)),
               SceneObject(3, "ball", "red", (0.62, -0.12, 0.03)), SceneObject(4, "mug", "blue", (0.5, 0.02, 0.045))),
              user="front", name="continuations")


@pytest.fixture(scope="module")
def shared():
    from grounders.adcg import AdcgGrounder

    dm = DialogManager(TABLE, grounders={"adcg": AdcgGrounder.load()}, grounder="adcg", transcript=False)
    dm.load_models()
    yield dm
    dm.close()


@pytest.mark.parametrize("side, relation", [
    ("on the far side of the mug", "behind"), ("to the far side of the blue mug", "behind"),
    ("on the near side of the mug", "in_front_of"), ("at the front side of the mug", "in_front_of"),
])
def test_a_side_of_an_object_said_during_a_question_is_that_side(shared, side, relation):
    shared.new_scene(TABLE)
    first = shared.handle("pick up the duck")
    assert "?" in first.text  # two ducks: it asks
    got = shared.handle(f"put the red ball {side}")
    assert "forget my question" in got.text
    problems = check_after({relation: [[3, 4]], "on_table": [3]}, shared.scene, None, {})
    assert not problems, (got.text, problems)


@pytest.mark.parametrize("text, got", [
    ("please you take the green cup and you put him near of the box", [("pick", "the green cup", None, None),
                                                                      ("move", None, "next to", "the box")]),
    ("you put the cup close of the bowl", [("move", "the cup", "next to", "the bowl")]),
    ("take the can, then you put it on the tray", [("pick", "the can", None, None), ("move", None, "on", "the tray")]),
    ("is good. the blue mug, put back in his place", [("put_back", "the blue mug", None, None)]),
    ("fine. the duck, put it in the bowl", [("move", "the duck", "in", "the bowl")]),
    ("ok Leo, bath time. robot, put every duck in the bowl", [("move", "the ducks", "in", "the bowl")]),
    ("you move the ball near of the mug", [("move", "the ball", "next to", "the mug")]),
    ("hmm okay. you stack the red blocks", [("stack", "the red blocks", None, None)]),
])
def test_a_learner_telling_the_robot_what_it_does(text, got):
    assert read(text) == got


@pytest.mark.parametrize("again", ["take it off again and put it back", "pick it up again and put it back",
                                   "lift it again, then put it back where it was"])
def test_taken_again_and_put_back_is_back_where_it_was_before(shared, again):
    shared.new_scene(TABLE)
    start = {o.id: o.position for o in shared.scene.objects}
    first = shared.handle("put the red ball in front of the blue mug")
    assert "I put" in first.text, first.text
    got = shared.handle(again)
    assert not check_after({"unmoved": [3], "on_table": [3]}, shared.scene, None, start), got.text


@pytest.mark.parametrize("text, labels, order", [
    ("put 2, 4 and 7 in a pile on 9, with 2 at the bottom", ["2", "4", "7", "9"], 3),
    ("build a tower of the grey, brown and white ones, grey at the bottom, white on top", [], 3),
    ("stack the cup, the can and the box, the box at the bottom and the cup on top", [], 3),
])
def test_every_listed_level_stays_in_a_stack_said_in_order(text, labels, order):
    (step,) = parse_plan(text, labels)
    assert step.kind == "stack" and len(step.order) == order, step.order
    if "on top" in text:
        assert step.order[-1].endswith(text.split(" on top")[0].split()[-1])
