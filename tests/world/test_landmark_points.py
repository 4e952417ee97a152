"""Where a grounder reports "next to", "left of" a landmark (world/landmark_points.py): touching plus a
centimetre on the named side; for "next to", the free side nearest the moved object; for a structure,
the member farthest toward the named side. The user stands in front (their left is -y)."""

import pytest

from world import space
from world.landmark_points import anchor, beside_point
from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z))


def test_a_side_is_touching_plus_a_centimetre():
    scene = Scene(objects=(block(1, "red", 0.5, 0.0), SceneObject(2, "mug", "blue", (0.5, 0.2, 0.045))), user="front")
    assert beside_point(scene, (2,), space.LEFT_OF, scene.by_id(1)) == pytest.approx([0.5, 0.2 - 0.08, 0.0])
    assert beside_point(scene, (2,), space.BEHIND, scene.by_id(1)) == pytest.approx([0.42, 0.2, 0.0])


def test_next_to_takes_the_free_side_nearest_the_moved_object():
    objs = (block(1, "red", 0.40, 0.0), block(2, "blue", 0.55, 0.0), block(3, "green", 0.49, 0.0))
    scene = Scene(objects=objs, user="front")
    # block 3 stands on the blue block's far side (toward block 1), so the nearest free side is another
    xy = beside_point(scene, (2,), space.NEXT_TO, scene.by_id(1))
    assert xy[:2] != pytest.approx([0.49, 0.0]) and abs(xy[1]) == pytest.approx(0.06)


def test_left_of_a_row_is_past_its_leftmost_member():
    row = tuple(block(i + 1, "red", 0.5, -0.1 + 0.06 * i) for i in range(4))
    scene = Scene(objects=row + (block(9, "blue", 0.7, 0.2),), user="front")
    assert anchor(scene, (1, 2, 3, 4), "left", None).id == 1
    assert beside_point(scene, (1, 2, 3, 4), space.LEFT_OF, scene.by_id(9)) == pytest.approx([0.5, -0.16, 0.0])


def test_a_stack_is_measured_from_its_column():
    scene = Scene(objects=(block(1, "red", 0.5, 0.0), block(2, "red", 0.5, 0.0, 0.075), block(3, "blue", 0.4, 0.2)),
                  user="front")
    assert beside_point(scene, (1, 2), space.RIGHT_OF, scene.by_id(3)) == pytest.approx([0.5, 0.06, 0.0])
