"""Test helpers for the batch and evaluation tests: a tiny blocks scene and a grounder with fixed answers."""

from __future__ import annotations

import json
from pathlib import Path

from grounders.base import Grounding
from world.scene import Scene, SceneObject

OBJECTS = [
    {"id": 1, "kind": "block", "color": "red", "position": [0.5, 0.0, 0.025]},
    {"id": 2, "kind": "block", "color": "blue", "position": [0.5, 0.15, 0.025]},
    {"id": 3, "kind": "block", "color": "green", "position": [0.6, -0.1, 0.025]},
]


def write_scene(folder: Path, name: str = "s.json") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(json.dumps({"version": 1, "user": "front", "objects": OBJECTS}), encoding="utf-8")
    return path


class FixedGrounder:
    """Answers each text from a table (text -> Grounding keyword arguments); counts its calls; may raise."""

    def __init__(self, name: str, answers: dict[str, dict] | None = None, fail: bool = False):
        self.name = name
        self.answers = answers or {}
        self.fail = fail
        self.calls: list[str] = []

    def ground(self, text: str, scene: Scene) -> Grounding:
        self.calls.append(text)
        if self.fail:
            raise RuntimeError(f"{self.name} is broken")
        kwargs = {"confidence": 0.9, **self.answers.get(text, {})}
        return Grounding(text, self.name, **kwargs)

    def describe(self, obj: SceneObject, scene: Scene) -> str:
        return f"the {obj.color} {obj.kind}"

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        return self.describe(obj, scene)
