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


@pytest.fixture(scope="module")
def fan() -> Scene:
    """Seen from the robot's base: a green block straight ahead at 0.44 m, a red one 0.42 m out but
    0.25 m to the side (0.49 m from the base), and a green tower of two off to the other side."""
    objs = (block(1, "green", 0.44, 0.0), block(2, "red", 0.42, 0.25),
            block(3, "green", 0.43, -0.26), block(4, "green", 0.431, -0.259, 0.075))
    return Scene(objects=objs, user="front")


@pytest.mark.parametrize("text,gold", [
    ("the block closest to you", {1}),
    ("the green block nearest to the robot", {1}),
])
def test_closest_to_the_robot_is_nearest_its_base(grounder, fan, text, gold):
    g = grounder.ground(text, fan)
    assert set(g.referents) == gold and not g.ambiguous, (text, g)


def test_the_robot_addressed_as_the_subject(grounder, fan):
    """"robot, you take ...": 'you' is who acts, not a landmark to be near."""
    g = grounder.ground("robot, you take the red block", fan)
    assert set(g.referents) == {2} and not g.ambiguous, g
    g = grounder.ground("you can grab the block that is not green", fan)
    assert set(g.referents) == {2} and not g.ambiguous, g
