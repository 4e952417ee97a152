"""A tower growing beside the members still waiting in a tight row (chatbot/dialog/tower_room.py): the
member it would box in goes aside first, and the tower is built as said. Scenes written for these tests."""

from __future__ import annotations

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
