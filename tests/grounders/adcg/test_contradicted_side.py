"""A stated side is never overridden (rule 5): "the red block on the left" where the only red block
stands plainly on the person's right asks rather than take it; a side the object does hold, a side
said of a table whose objects all stand to one side ("on the left" of those), and a side that only
ranks among several of the kind act as before. Scenes are written here."""

import pytest

from grounders.adcg.checks import contradicts_words
from world.scene import Scene, SceneObject

from .conftest import block


def _mug(i: int, color: str, x: float, y: float) -> SceneObject:
    return SceneObject(id=i, kind="mug", color=color, position=(x, y, 0.045))


@pytest.fixture(scope="module")
def spread() -> Scene:
    """User in front (their left is -y, near them is +x): a red block far on their right, a blue and a
    green block on their left, a white mug in the middle, a yellow block at the back."""
    return Scene(objects=(block(1, "red", 0.52, 0.22), block(2, "blue", 0.50, -0.20), block(3, "green", 0.62, -0.16),
                          _mug(4, "white", 0.50, 0.0), block(5, "yellow", 0.34, 0.05)), user="front")


@pytest.mark.parametrize("text", [
    "pick up the red block on the left",
    "grab the red one on my left",
    "red block on the left pls",
    "the red cube over on the left-hand side",
    "could you take the red block that's on the left",
    "get me the red block on your right",  # the robot's right is the person's left
    "lift the yellow block at the front",
    "the yellow block in the front please",
])
def test_a_side_the_only_fit_lacks_asks(grounder, spread, text):
    g = grounder.ground(text, spread)
    assert g.ambiguous, (text, g.referents, g.notes)
    assert contradicts_words(g.reason), g.reason


@pytest.mark.parametrize("text, gold", [
    ("pick up the red block on the right", 1),
    ("grab the red one on my right", 1),
    ("the blue block on the left", 2),
    ("take the green block on the left", 3),
    ("the red block", 1),
    ("the yellow block at the back", 5),
    ("the red block on your left", 1),  # the robot's left is the person's right
    ("the mug in the middle", 4),
])
def test_a_side_the_object_holds_acts(grounder, spread, text, gold):
    g = grounder.ground(text, spread)
    assert g.referents == (gold,) and not g.ambiguous, (text, g.referents, g.reason)


def test_a_side_said_of_what_stands_on_one_side_acts(grounder):
    """Every object stands on the person's right half: "the red block on the left" is the left-hand
    one of them, not a contradiction."""
    scene = Scene(objects=(block(1, "red", 0.50, 0.08), block(2, "blue", 0.50, 0.18), block(3, "green", 0.60, 0.28)),
                  user="front")
    for text in ("the red block on the left", "grab the red one on my left"):
        g = grounder.ground(text, scene)
        assert g.referents == (1,) and not g.ambiguous, (text, g.reason)


def test_the_side_user_sees_their_own_left(grounder):
    """The person at the robot's left side (their left is +x): a red block at large x is on their left."""
    scene = Scene(objects=(block(1, "red", 0.70, 0.0), block(2, "blue", 0.35, 0.05), _mug(3, "white", 0.50, -0.15)),
                  user="left")
    assert grounder.ground("the red block on my left", scene).referents == (1,)
    assert not grounder.ground("the red block on my left", scene).ambiguous
    assert grounder.ground("the red block on the right", scene).ambiguous


@pytest.fixture(scope="module")
def ducks_right() -> Scene:
    """User in front: two ducks on the robot's right half (-y), a purple block in a group of three on the
    person's right, a lone red can beside a bottle on the person's right."""
    duck = lambda i, y: SceneObject(id=i, kind="duck", color="yellow", position=(0.45, y, 0.035))  # noqa: E731
    return Scene(objects=(duck(1, -0.10), duck(2, -0.25),
                          block(3, "purple", 0.60, 0.18), block(4, "green", 0.60, 0.23), block(5, "orange", 0.65, 0.205),
                          SceneObject(id=6, kind="bottle", color="white", position=(0.40, 0.20, 0.1)),
                          SceneObject(id=7, kind="can", color="red", position=(0.40, 0.27, 0.055)),
                          block(8, "blue", 0.55, -0.20)), user="front")


@pytest.mark.parametrize("text, gold", [
    ("of the two ducks, the one on your left", 1),  # the side ranks within the set said first
    ("the duck on your left", 1),  # two ducks: the side ranks among them
    ("the purple cube on my left in that group of three", 3),  # a side within a structure
    ("the purple block on my left in the group on the right", 3),
    ("the red can next to the bottle, on its right", 7),  # a landmark's side, not the table's
])
def test_a_side_said_within_a_set_or_of_a_landmark_acts(grounder, ducks_right, text, gold):
    g = grounder.ground(text, ducks_right)
    assert not (g.ambiguous and contradicts_words(g.reason)), (text, g.reason)
    assert g.referents == (gold,), (text, g.referents, g.reason)
