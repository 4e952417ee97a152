"""Whose view, said again as an aside in the same sentence ("the mug on your right - that's my left,
since I'm facing you -"): the scene says where the person stands, so the aside adds nothing and the
description around it is read as it is (grounders/viewpoint.py `_asides`; issue 13: "perspective",
mixed viewpoints in one sentence). Scenes written here."""

import pytest

from grounders.viewpoint import rephrase
from world.scene import Scene, SceneObject


def _mugs(user: str) -> Scene:
    """A red mug on the robot's right (-y), a blue mug on its left (+y), a green block between them."""
    return Scene(objects=(SceneObject(1, "mug", "red", (0.5, -0.16, 0.045)), SceneObject(2, "mug", "blue", (0.5, 0.16, 0.045)),
                          SceneObject(3, "block", "green", (0.5, 0.0, 0.025))), user=user)


@pytest.mark.parametrize("user, text, gold", [
    ("front", "the mug on your right - that's my left, since I'm facing you", 1),
    ("front", "grab the mug on your right, robot - since I'm opposite you that's my left -", 1),
    ("front", "your right-hand mug (that is my left, as I'm across the table from you)", 1),
    ("front", "take the mug that's furthest over to your right - which, since I'm facing you, is my left", 1),
    ("front", "the cup on the robot's right; as I'm standing opposite, that's my left", 1),
    ("front", "the mug on my left - since I am facing you that's your right", 1),
    ("front", "pick up the mug on my left, which is your right as I'm in front of you", 1),
    ("front", "the mug to your right (my left, since I'm facing you)", 1),
    ("behind", "the mug on your left - since I'm behind you that's my left too", 2),
    ("behind", "mug on my right, which since I'm behind you is your right as well", 1),
    ("left", "the mug on your left, robot - that's my right, because I'm standing at your side", 2),
])
def test_an_aside_on_whose_view_changes_nothing(grounder, user, text, gold):
    g = grounder.ground(text, _mugs(user))
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, kept", [
    ("the block on the left - as i'm behind you, pick it up", "pick it up"),  # a command is not an aside
    ("the mug on your right - the red one", "the red one"),
    ("the mug left of the bowl, which is red", "which is red"),
])
def test_what_is_not_an_aside_stays(text, kept):
    assert kept in rephrase(text)[0]
