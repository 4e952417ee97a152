"""placement.between: a free spot between two objects, the midpoint first, never far off it."""

import math

from chatbot.dialog import placement
from world.scene import Scene, SceneObject


def _scene(*extra: SceneObject) -> Scene:
    objs = (SceneObject(1, "block", "red", (0.5, 0.15, 0.025)), SceneObject(2, "block", "blue", (0.5, -0.15, 0.025)),
            SceneObject(3, "block", "yellow", (0.65, 0.2, 0.025))) + extra
    return Scene(objects=objs, user="front")


def test_the_midpoint_comes_first_when_free():
    scene = _scene()
    spots = placement.between(scene, scene.by_id(3), scene.by_id(1), scene.by_id(2))
    assert spots[0] == (0.5, 0.0)


def test_a_taken_midpoint_gives_spots_still_between():
    scene = Scene(objects=(SceneObject(1, "block", "red", (0.5, 0.25, 0.025)),
                           SceneObject(2, "block", "blue", (0.5, -0.25, 0.025)),
                           SceneObject(3, "block", "yellow", (0.7, 0.25, 0.025)),
                           SceneObject(4, "block", "green", (0.5, 0.0, 0.025))), user="front")
    spots = placement.between(scene, scene.by_id(3), scene.by_id(1), scene.by_id(2))
    assert spots and (0.5, 0.0) not in spots
    assert all(math.dist(s, (0.5, 0.0)) <= 0.5 / 3 + 1e-9 for s in spots)  # a third of the 50 cm spacing
    assert all(placement.is_free(scene, scene.by_id(3), s) for s in spots)


def test_no_room_between_two_neighbours():
    scene = Scene(objects=(SceneObject(1, "block", "red", (0.5, 0.03, 0.025)),
                           SceneObject(2, "block", "blue", (0.5, -0.03, 0.025)),
                           SceneObject(3, "block", "yellow", (0.65, 0.2, 0.025))), user="front")
    assert placement.between(scene, scene.by_id(3), scene.by_id(1), scene.by_id(2)) == []
