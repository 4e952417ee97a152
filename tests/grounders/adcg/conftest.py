"""Fixtures for the ADCG tests: the shipped grounder (loaded once) and hand-made scenes."""

from pathlib import Path

import pytest

from grounders.adcg import AdcgGrounder
from world.scene import Scene, SceneObject, load_scene

DATA = Path(__file__).resolve().parents[2] / "data"


@pytest.fixture(scope="session")
def grounder() -> AdcgGrounder:
    return AdcgGrounder.load()


@pytest.fixture(scope="session")
def structures() -> Scene:
    return load_scene(DATA / "scenes" / "structures_front.json")


@pytest.fixture(scope="session")
def four_front() -> Scene:
    return load_scene(DATA / "scenes" / "four_front.json")


def block(i: int, color: str, x: float, y: float, z: float = 0.025) -> SceneObject:
    return SceneObject(id=i, kind="block", color=color, position=(x, y, z))


@pytest.fixture(scope="session")
def row_of_five() -> Scene:
    """Five blocks in a row across the user's view (user in front: their left is -y), plus a
    green block and a blue mug behind it."""
    colors = ["red", "blue", "yellow", "red", "blue"]
    objs = [block(i + 1, c, 0.45, -0.16 + 0.08 * i) for i, c in enumerate(colors)]
    objs.append(block(6, "green", 0.65, 0.2))
    objs.append(SceneObject(id=7, kind="mug", color="blue", position=(0.65, -0.2, 0.045)))
    return Scene(objects=tuple(objs), user="front")
