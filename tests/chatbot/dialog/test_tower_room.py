"""A tower growing beside the members still waiting in a tight row (chatbot/dialog/tower_room.py): the
member it would box in goes aside first, and the tower is built as said. Scenes written for these tests."""

from __future__ import annotations

import math

import pytest

from chatbot.dialog import tower_room
from chatbot.dialog.events import Placed
from chatbot.transcripts.replay import resting_ids
from world.scene import Scene, SceneObject


def _row(colours, y0, step, x=0.47):
    return tuple(SceneObject(i + 1, "block", c, (x, y0 + i * step, 0.025)) for i, c in enumerate(colours))


# a row of six blocks 8 cm apart across the person's view; the white one stands beside the orange end
ROW = Scene(_row(("purple", "brown", "green", "yellow", "white", "orange"), -0.2, 0.08)
            + (SceneObject(7, "duck", "yellow", (0.66, -0.15, 0.035)),), user="front", name="tight-row")
# the same kind of row the other way round, seen by a person at the robot's left
ROW_LEFT = Scene(_row(("orange", "white", "blue", "red", "green"), -0.16, 0.08, x=0.5), user="left", name="tight-row-left")


def test_boxed_in_names_the_member_beside_the_growing_tower():
    assert tower_room.boxed_in(ROW, 6, [1, 3, 5]) == [5]  # white, next to the orange base, once 2 stand on it
    assert tower_room.boxed_in(ROW, 6, [5]) == []  # the first member goes on before anything grows
    open_table = Scene(tuple(o.moved((o.position[0] + 0.1 * (i % 2), o.position[1] * 1.6, o.position[2]))
                             for i, o in enumerate(ROW.objects)), user="front")
    assert tower_room.boxed_in(open_table, 6, [1, 3, 5]) == []


@pytest.mark.parametrize("scene,text,levels,base", [
    (ROW, "put the purple, green and white blocks in a stack on the orange block, purple at the bottom", (1, 3, 5), 6),
    (ROW, "stack the purple block, the green block and the white block on top of the orange one, with the purple "
          "one lowest", (1, 3, 5), 6),
    (ROW, "build a tower on the orange block from the brown, the green and the white block, brown at the bottom",
     (2, 3, 5), 6),
    (ROW_LEFT, "stack the green, red and white blocks on the orange block with the green one at the bottom", (5, 4, 2), 1),
])
def test_the_boxed_in_member_goes_aside_first_and_the_tower_is_built(shared_dm, scene, text, levels, base):
    shared_dm.new_scene(scene)
    r = shared_dm.handle(text)
    placed = [(e.object, e.onto) for e in r.events if isinstance(e, Placed)]
    want = [(levels[0], base), (levels[1], levels[0]), (levels[2], levels[1])]
    assert [p for p in placed if p[1] is not None] == want, r.text
    assert "out of the growing tower's way" in r.text
    for above, below in want:
        assert above in resting_ids(shared_dm.scene, below)
    r = shared_dm.handle("undo")
    assert all(abs(a - b) < 0.01 for o in scene.objects for a, b in zip(o.position, shared_dm.scene.by_id(o.id).position))


def _small(i, colour, x, y):
    return SceneObject(i, "block", colour, (x, y, 0.02), size="small")


# a person at the robot's right: three small blocks in a loose group in the middle, a short tower (a
# large white block under a purple one) 20 cm away toward the base's left; a duck and a mug
GROUP = Scene((_small(1, "red", 0.52, 0.08), _small(2, "blue", 0.58, 0.13), _small(3, "green", 0.51, 0.17),
               SceneObject(4, "block", "white", (0.4, 0.24, 0.03), size="large"),
               SceneObject(5, "block", "purple", (0.4, 0.24, 0.085)),
               SceneObject(6, "duck", "yellow", (0.68, 0.2, 0.035)), SceneObject(7, "mug", "black", (0.66, -0.15, 0.045))),
              user="right", name="group-and-tower")


@pytest.mark.parametrize("order", [[1, 2, 3], [3, 1, 2], [2, 3, 1]])
def test_a_member_set_aside_can_be_picked_wherever_round_its_spot_it_lands(order):
    from world.grasp import can_grasp

    boxed = tower_room.boxed_in(GROUP, 5, order)
    assert boxed  # the tall tower leaves the last member no room beside the arm's path
    for k in boxed:
        before = order[:order.index(k)]
        grown = tower_room._stacked(GROUP, 5, before)
        others = [(o, o.position) for o in grown.objects if o.id != k]
        spots = tower_room.clear_spots(GROUP, k, 5, before, 8)
        assert spots
        for x, y in spots:  # a block lands a few millimetres off its spot
            for a in range(8):
                at = (x + 0.006 * math.cos(a * math.pi / 4), y + 0.006 * math.sin(a * math.pi / 4), 0.02)
                assert can_grasp(grown.by_id(k), at, 0.0, others), (k, (x, y), a)


@pytest.mark.parametrize("text,levels", [
    ("stack the little blocks on the purple block - red first, then blue, then green", (1, 2, 3)),
    ("put the small blocks on top of the purple one, green at the bottom, then red, then blue", (3, 1, 2)),
    ("build a tower on the purple block from the blue, green and red blocks, blue at the bottom", (2, 3, 1)),
    ("stack the red, blue and green blocks on the purple block with the red one at the bottom", (1, 2, 3)),
    ("pile the three small blocks onto the purple block: green first, then red, then blue", (3, 1, 2)),
    ("put the blue, the green and the red block on the purple one in a stack, blue lowest", (2, 3, 1)),
    ("make a tower of the red, the blue and the green block on the purple block, the red one first", (1, 2, 3)),
    ("stack the small ones on top of the purple block - green first, then red, then blue", (3, 1, 2)),
])
def test_a_group_stacked_onto_a_far_tower_is_finished(shared_dm, text, levels):
    shared_dm.new_scene(GROUP)
    r = shared_dm.handle(text)
    below = 5
    for k in levels:
        assert k in resting_ids(shared_dm.scene, below), r.text
        below = k
