"""Which structure is nearest a person: "the tower closest to you" picks a tower in that person's
frame, and a member word on the head ("the top block of the tower closest to you") leaves the
superlative to the structure, on a scene written here.

Frames (world/frames.py): the user stands at the robot's right (-y), so their "near" is -y; the
robot's base is at the origin, so "closest to you" is the smaller x.
"""

import pytest

from world.scene import Scene, SceneObject


def block(i, color, x, y, z=0.025):
    return SceneObject(i, "block", color, (x, y, z))


@pytest.fixture(scope="module")
def towers() -> Scene:
    """Two towers side by side for the user: a short one near the robot (red under yellow) and a
    tall one far from it (blue, white, black), both the same distance from the user."""
    objs = (block(1, "red", 0.38, 0.1), block(2, "yellow", 0.382, 0.101, 0.075),
            block(3, "blue", 0.64, 0.1), block(4, "white", 0.641, 0.102, 0.075), block(5, "black", 0.64, 0.099, 0.125))
    return Scene(objects=objs, user="right")


@pytest.mark.parametrize("text,gold", [
    ("the tower closest to you", {1, 2}),
    ("the tower farthest from you", {3, 4, 5}),
    ("the tower nearest to the robot", {1, 2}),
    ("take the top block of the tower closest to you", {2}),
    ("the bottom block of the tower farthest from you", {3}),
    ("grab the top block from the tower nearest to you", {2}),
])
def test_structure_nearest_a_person(grounder, towers, text, gold):
    g = grounder.ground(text, towers)
    assert set(g.referents) == gold and not g.ambiguous, (text, g)
