"""The template describer / grounder: descriptions from attributes and user-frame geometry, read back."""

import pytest

from chatbot.clarify.belief import with_kind
from chatbot.clarify.similarity import meteor
from chatbot.clarify.template_describer import TemplateGrounder
from world.scene import Scene

G = TemplateGrounder()


def best(scene, text):
    probs = G.ground(text, scene).probabilities
    return max(probs, key=probs.get)


def test_describes_by_attributes_and_position(mugs):
    assert G.describe(mugs.by_id(3), mugs) == "the red mug"
    assert G.describe_relation(mugs.by_id(2), None, mugs) == "the blue mug on the left"  # user in front: -y
    assert G.describe_relation(mugs.by_id(1), None, mugs) == "the blue mug on the right"
    assert G.describe_relation(mugs.by_id(1), mugs.by_id(4), mugs) == "the blue mug behind the green ball"


@pytest.mark.parametrize("user, left_id", [("front", 2), ("behind", 1)])
def test_left_is_the_users_left(mugs, user, left_id):
    scene = mugs.with_user(user)
    assert best(scene, "the blue mug on the left") == left_id
    assert best(scene, "the blue mug on your left") == 1  # the robot's left is +y wherever the user stands


def test_reads_its_own_descriptions_back(mugs):
    for obj in mugs.objects:
        assert best(mugs, G.describe_relation(obj, None, mugs)) == obj.id


@pytest.mark.parametrize("text, expected", [
    ("pick up the red mug", 3), ("the mug in the middle", 3), ("the mug next to the green ball", 1),
    ("the green ball", 4), ("the cup on the left", 2),
])
def test_grounds_descriptions(mugs, text, expected):
    assert best(mugs, text) == expected


def test_ambiguous_and_empty(mugs):
    g = G.ground("pick up the mug", mugs)
    assert g.ambiguous and g.action == "pick" and sorted(g.probabilities, key=g.probabilities.get)[-3:] != [4]
    assert G.ground("", mugs).reason and G.ground("xyzzy", mugs).reason
    assert G.ground("the mug", Scene(())).reason


@pytest.mark.parametrize("description, out", [
    ("the red one", "the red mug"), ("left", "the mug on the left"), ("the left one", "the left mug"),
    ("on the right", "the mug on the right"), ("red", "red mug"), ("the red cup", "the red cup"),
    ("the one next to the yellow can", "the mug next to the yellow can"), ("next to the can", "the mug next to the can"),
    ("the cup next to the red block", "the cup next to the red block"),
])
def test_with_kind(description, out):
    assert with_kind(description, "mug") == out


def test_meteor_informativeness_threshold():
    assert meteor("the blue mug", "the red mug") < 0.5 < meteor("the blue mug", "the blue mug")
