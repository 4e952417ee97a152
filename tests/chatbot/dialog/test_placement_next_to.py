"""placement.beside: "next to" tries the four sides of the landmark first, then its corners; "left of" fans out 30 degrees."""

import math

from chatbot.dialog import placement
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


def test_left_of_turns_a_little_when_straight_left_is_taken():
    """kitchen.json's "put the can to the left of the duck": the teddy bear stands where straight left
    is; a spot 30 degrees toward the front or back is still plainly left of the duck."""
    duck = SceneObject(1, "duck", "yellow", (0.55, 0.1, 0.035))
    can = SceneObject(9, "can", "green", (0.35, -0.3, 0.044), size="small")
    teddy = SceneObject(2, "teddy", "brown", (0.62, -0.07, 0.06))  # left of the duck (front: -y), a little nearer the user
    scene = Scene((duck, can, teddy), user="front")
    spots = placement.beside(scene, can, duck, "left of", "front", None)
    assert spots, "no spot left of the duck"
    dx, dy = spots[0][0] - 0.55, spots[0][1] - 0.1
    assert dy < 0 and abs(dx) <= math.tan(math.radians(placement.FAN_DEGREES)) * -dy + 1e-9  # left, within 30 degrees
