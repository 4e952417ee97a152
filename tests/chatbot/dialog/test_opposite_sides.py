"""'it' said as the landmark of the side opposite the one the step before used is that step's landmark
(chatbot/dialog/plan_slots.py), and a side said with a possessive ("on the bottle's left", "on its right",
chatbot/dialog/step_forms.py). Our own phrasings on our own scene."""

from __future__ import annotations

import pytest

from chatbot.dialog.events import Placed
from chatbot.dialog.steps import parse_plan
from world.scene import Scene, SceneObject

# a large green block in the middle, a red and a yellow block and a mug around the table; the person in front
TABLE = Scene((SceneObject(1, "block", "green", (0.55, 0.0, 0.03), size="large"),
               SceneObject(2, "block", "red", (0.4, 0.25, 0.025)), SceneObject(3, "block", "yellow", (0.42, -0.25, 0.025)),
               SceneObject(4, "mug", "white", (0.68, 0.25, 0.045))), user="front", name="block-in-the-middle")


@pytest.mark.parametrize("text, rel", [
    ("the red block on the green block's left and the yellow block on its right", ("left of", "right of")),
    ("put the red block on the green block's right, then the yellow block on its left", ("right of", "left of")),
    ("the red block goes on the left of the green block, the yellow block on the right of it", ("left of", "right of")),
    ("put the red block to the left of the green block and the yellow block to the right of it", ("left of", "right of")),
    ("set the red block behind the green block, then the yellow block in front of it", ("behind", "in front of")),
    ("the red block on the green block's left hand side, and the yellow block on its right", ("left of", "right of")),
    ("put the red block in front of the green block and then put the yellow block behind it", ("in front of", "behind")),
    ("move the red block to the right of the green block, and the yellow block to the left of it", ("right of", "left of")),
])
def test_opposite_sides_of_one_landmark(dm, text, rel):
    steps = parse_plan(text)
    assert [s.command.relation for s in steps] == list(rel), steps
    dm.new_scene(TABLE)
    r = dm.handle(text)
    placed = [e for e in r.events if isinstance(e, Placed)]
    assert [e.object for e in placed] == [2, 3], r.text
    assert "green block" in r.text.split("I put")[-1], r.text  # the yellow block went beside the green block, not the red block


def test_the_same_side_again_is_beside_the_one_just_moved():
    steps = parse_plan("put the red block left of the green block, then the yellow block left of it")
    assert [s.command.relation for s in steps] == ["left of", "left of"]
