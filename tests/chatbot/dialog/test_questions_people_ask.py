"""Questions as people ask them, on scenes written for these tests (chatbot/dialog/scene_questions.py,
intent.py): how many towers there are, which container holds more, which one is closest to the
person, where something has got to, and what is at the very top of a pile; and the openings,
endings and spellings around commands that the reader dropped or tripped over."""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.dialog.intent import normalise, parse_command
from chatbot.dialog.scene_questions import answer
from chatbot.dialog.steps import parse_plan
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025, size="medium"):
    return SceneObject(i, "block", color, (x, y, z), size=size)


# two towers (3 and 2 high), a lone block; a person on the robot's left side
TOWERS = Scene((block(1, "red", 0.45, -0.15), block(2, "blue", 0.45, -0.15, 0.075), block(3, "white", 0.45, -0.15, 0.125),
                block(4, "green", 0.6, 0.12), block(5, "yellow", 0.6, 0.12, 0.075), block(6, "black", 0.38, 0.2)),
               user="left", name="two-towers")


@pytest.mark.parametrize("text, says", [
    ("how many towers are there", "Two"), ("how many towers are there now", "Two"),
    ("how many stacks are on the table", "Two"), ("how many piles do you see", "Two"),
    ("how many towers of blocks are there altogether", "Two"), ("are there any stacks", "Yes"),
    ("how many separate towers are there", "Two"), ("how many stacks are there at the moment", "Two"),
])
def test_towers_are_counted(text, says):
    got = answer(parse_command(text), TOWERS, None, ground=lambda phrase: [])
    assert got.startswith(says), got
    assert "2 high" in got and "3 high" in got


def test_no_tower_is_no_tower():
    flat = Scene((block(1, "red", 0.45, -0.15), block(2, "blue", 0.5, 0.1)), user="front", name="flat")
    assert answer(parse_command("how many towers are there"), flat, None, ground=lambda p: []).startswith("None")


def ball(i, color, x, y, z=0.03, size="medium"):
    return SceneObject(i, "ball", color, (x, y, z), size=size)


# a white bowl holding two balls, a green one holding one, a ball on the table; a person in front (across
# the table from the robot: nearer them is farther from the base)
BOWLS = Scene((SceneObject(1, "bowl", "white", (0.55, 0.15, 0.03)), SceneObject(2, "bowl", "green", (0.45, -0.17, 0.03)),
               ball(3, "red", 0.55, 0.12, 0.036), ball(4, "blue", 0.55, 0.18, 0.036), ball(5, "orange", 0.45, -0.17, 0.036),
               ball(6, "pink", 0.68, -0.05), SceneObject(7, "mug", "red", (0.4, 0.05, 0.045)),
               SceneObject(8, "mug", "blue", (0.7, 0.2, 0.045))), user="front", name="bowls")


@pytest.mark.parametrize("text, best", [
    ("which bowl has more balls in it", "white"), ("which bowl has the most balls", "white"),
    ("which bowl holds fewer balls", "green"), ("which bowl has the fewest balls in it now", "green"),
    ("which bowl contains more balls", "white"), ("which bowl has got more balls in it", "white"),
    ("Which bowl has less balls?", "green"), ("which bowl has the least balls in it", "green"),
])
def test_which_holds_more_compares_what_each_holds(text, best):
    shown: list[int] = []
    got = answer(parse_command(normalise(text)), BOWLS, None, ground=lambda p: [], shown=shown)
    assert got.lower().startswith(f"the medium {best} bowl"), got
    assert "has 2" in got and "has 1" in got


@pytest.mark.parametrize("text, nearest", [
    ("which mug is closest to me", 8), ("which mug's closest to me", 8), ("which mug is nearest to me", 8),
    ("which mug is farthest from me", 7), ("which ball is closest to me", 6), ("which bowl is nearest me", 1),
    ("which ball is furthest from me", 5), ("which mug is closest to you", 7),
])
def test_which_is_closest_to_the_person(text, nearest):
    shown: list[int] = []
    answer(parse_command(normalise(text)), BOWLS, None, ground=lambda p: [], shown=shown)
    assert shown == [nearest]


@pytest.mark.parametrize("text, obj", [
    ("Where has the yellow ball got to?", "the yellow ball"), ("where did the duck go", "the duck"),
    ("where's the red mug gone", "the red mug"), ("where did the small cup end up", "the small cup"),
    ("where has it gone", "it"), ("where is the cup", "the cup"), ("where have the balls gone to", "the balls"),
    ("where did the green block go?", "the green block"),
])
def test_where_something_has_got_to_is_where_it_is(text, obj):
    cmd = parse_command(text)
    assert cmd.kind == "point" and (cmd.target or cmd.pronoun) == obj


@pytest.mark.parametrize("text, plain", [
    ("put the cup on the tray, would you", "put the cup on the tray"),
    ("put the cup on the tray, if you don't mind", "put the cup on the tray"),
    ("move the duck left of the mug, could you please?", "move the duck left of the mug"),
    ("put the ball in the bowl period", "put the ball in the bowl"),
    ("put the ball in the bowl full stop", "put the ball in the bowl"),
    ("stack em on the box", "stack them on the box"),
    ("whats at the very top of the pile", "whats on top of the pile"),
    ("yo put the cup on the tray", "put the cup on the tray"),
])
def test_the_reader_drops_tags_and_dictated_punctuation(text, plain):
    assert normalise(text) == plain


@pytest.mark.parametrize("text, target, landmark", [
    ("ok Sam, clean-up time. robot, put every ball in the bowl", "the balls", "the bowl"),
    ("right, here we go - the cups go on the tray", "the cups", "the tray"),
    ("one more thing: put the duck in the bowl", "the duck", "the bowl"),
    ("and the two mugs: put the red one on the box", "the red one", "the box"),
    ("I'd like all three balls in the white bowl, please.", "the three balls", "the white bowl"),
    ("i'd love the duck next to the can", "the duck", "the can"),
    ("let's get the ball in the bowl", "the ball", "the bowl"),
    ("so, tidy-up time: both blocks go in the box", "the blocks", "the box"),
])
def test_a_remark_before_the_command_is_left_out(text, target, landmark):
    steps = parse_plan(text)
    assert steps and [(s.kind, s.target, s.command.destination) for s in steps] == [("move", target, landmark)]


def test_names_before_a_dash_are_kept_for_the_pronoun_after_it():
    assert [(s.target, s.pronoun) for s in parse_plan("the red block - put it on the mug")] != [(None, "it")]


@pytest.fixture(scope="module")
def shared():
    from grounders.adcg import AdcgGrounder

    dm = DialogManager(BOWLS, grounders={"adcg": AdcgGrounder.load()}, grounder="adcg", transcript=False)
    dm.load_models()
    yield dm
    dm.close()


@pytest.mark.parametrize("text", ["where has the orange ball got to?", "where did the orange ball go", "where is the orange ball"])
def test_where_a_ball_is_says_the_bowl_it_is_in(shared, text):
    shared.new_scene(BOWLS)
    got = shared.handle(text)
    assert "in the medium green bowl" in got.text, got.text
