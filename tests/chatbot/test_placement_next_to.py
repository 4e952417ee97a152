"""placement.beside for "next to": the four sides of the landmark first, then its corners."""

import math

from chatbot import placement
from world.scene import Scene, SceneObject


def test_next_to_takes_a_corner_when_every_side_is_taken():
    duck = SceneObject(1, "duck", "yellow", (0.55, 0.0, 0.035))
    mug = SceneObject(9, "mug", "blue", (0.35, -0.3, 0.045))
    # a block on each side of the duck, 12 cm off: every side spot for the mug overlaps one
    sides = [SceneObject(2 + k, "block", "red", (0.55 + dx, dy, 0.025))
             for k, (dx, dy) in enumerate([(0.12, 0), (-0.12, 0), (0, 0.12), (0, -0.12)])]
    scene = Scene((duck, mug, *sides), user="front")
    spots = placement.beside(scene, mug, duck, "next to", "front", None)
    assert spots, "no spot next to the duck"
    dx, dy = spots[0][0] - 0.55, spots[0][1]
    assert abs(abs(dx) - abs(dy)) < 1e-9  # a corner: as far along x as along y
    gap = mug.radius + duck.radius + placement.CLEARANCE
    assert math.hypot(dx, dy) < 2 * gap  # still next to it


def test_next_to_prefers_a_side():
    duck = SceneObject(1, "duck", "yellow", (0.55, 0.0, 0.035))
    mug = SceneObject(9, "mug", "blue", (0.35, -0.3, 0.045))
    scene = Scene((duck, mug), user="front")
    x, y = placement.beside(scene, mug, duck, "next to", "front", None)[0]
    assert abs(x - 0.55) < 1e-9 or abs(y) < 1e-9
