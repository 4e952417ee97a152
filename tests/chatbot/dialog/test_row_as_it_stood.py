""""The end of the row" after members of the row have left it (chatbot/dialog/plan_slots.py): what is
left of the row as it stood at the start is still the row, and the object goes on at the end the words
name. On the real sim with the shipped ADCG grounder; scenes and sentences written for these tests."""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from chatbot.transcripts.replay import on_table
from world import space
from world.scene import Scene, SceneObject


def block(i, color, x, y):
    return SceneObject(i, "block", color, (x, y, 0.025))


# a person in front: a row of five blocks 10 cm apart across the table, a black block, a yellow block and
# a duck off the row
ROW = Scene((block(1, "red", 0.5, -0.2), block(2, "blue", 0.5, -0.1), block(3, "green", 0.5, 0.0),
             block(4, "white", 0.5, 0.1), block(5, "orange", 0.5, 0.2), block(6, "black", 0.68, -0.22),
             block(7, "yellow", 0.36, 0.16), SceneObject(8, "duck", "yellow", (0.68, 0.12, 0.035))),
            user="front", name="thinned-row")
LEFT_IN_ROW = (1, 3, 5)


@pytest.fixture(scope="module")
def shared():
    from grounders.adcg import AdcgGrounder

    dm = DialogManager(ROW, grounders={"adcg": AdcgGrounder.load()}, grounder="adcg", transcript=False)
    dm.load_models()
    yield dm
    dm.close()


@pytest.mark.parametrize("text,mover,side", [
    ("put the duck at the left end of the row", 8, "left"),
    ("move the yellow block to the right end of the row", 7, "right"),
    ("add the duck to the end of the row", 8, None),
    ("place the yellow block on the left end of the row", 7, "left"),
    ("put the duck onto the end of the row", 8, None),
    ("take the duck and put it at the right end of the row", 8, "right"),
    ("the yellow block at the left end of the row please", 7, "left"),
    ("now put the yellow block at the right end of the row", 7, "right"),
])
def test_the_end_of_a_thinned_row(shared, text, mover, side):
    shared.new_scene(ROW)
    shared.handle("put the blue block on the black block, then the white block on the blue block")
    r = shared.handle(text)
    scene = shared.scene
    moved = scene.by_id(mover)
    assert on_table(moved) and abs(moved.position[0] - 0.5) < 0.03, r.text  # in line with the row
    lead = [space.axis_value(moved, d, "front") - max(space.axis_value(scene.by_id(k), d, "front") for k in LEFT_IN_ROW)
            for d in ("left", "right")]
    if side is None:
        assert max(lead) > 0, r.text  # past one end or the other
    else:
        assert lead[0 if side == "left" else 1] > 0, r.text
