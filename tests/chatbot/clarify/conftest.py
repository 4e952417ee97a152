"""A fixed ambiguous scene: three mugs (two blue, one red) and a green ball, the user in front."""

import pytest

from chatbot.clarify.template_describer import TemplateGrounder
from world.scene import Scene, SceneObject


@pytest.fixture
def mugs() -> Scene:
    objects = (SceneObject(1, "mug", "blue", (0.5, 0.2, 0.045)),   # the user's right (user in front)
               SceneObject(2, "mug", "blue", (0.5, -0.2, 0.045)),  # the user's left
               SceneObject(3, "mug", "red", (0.5, 0.0, 0.045)),
               SceneObject(4, "ball", "green", (0.65, 0.2, 0.04)))
    return Scene(objects, user="front")


@pytest.fixture
def template() -> TemplateGrounder:
    return TemplateGrounder()


@pytest.fixture
def reground(mugs, template):
    return lambda text: template.ground(text, mugs).probabilities


@pytest.fixture
def uniform():
    return {1: 1 / 3, 2: 1 / 3, 3: 1 / 3}
