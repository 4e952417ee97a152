"""The physical side of robochat: scenes, generators, the pybullet arm, cameras, ASCII maps.

Knows nothing of language or dialog; nothing here imports `grounders` or `chatbot`.

The scene records and the operation outcome are imported at once. The names that need pybullet
(`Sim`, `SimConfig`, `GRASP_MODES`, `Handles`) load on first use: pybullet
prints a banner on import and takes a while, and the grounders (which read scenes only) and the
JSON-printing commands must not pay for it or print it. (Scene generation is not re-exported:
`world.generate` is the module's own name; import `generate` from it.)
"""

from __future__ import annotations

import importlib

from world.outcome import ActionResult, Reason, fail
from world.scene import (
    COLORS,
    KINDS,
    SIZES,
    USER_POSITIONS,
    Scene,
    SceneError,
    SceneObject,
    load_scene,
    scene_from_dict,
)

_LAZY = {  # public name -> the module that defines it
    "GRASP_MODES": "world.config",
    "SimConfig": "world.config",
    "Sim": "world.sim",
    "Handles": "world.handles",
}


def __getattr__(attr: str):
    if attr in _LAZY:
        value = getattr(importlib.import_module(_LAZY[attr]), attr)
        globals()[attr] = value
        return value
    raise AttributeError(f"module 'world' has no attribute {attr!r}")


__all__ = ["COLORS", "KINDS", "SIZES", "USER_POSITIONS", "Scene", "SceneError", "SceneObject", "load_scene",
           "scene_from_dict", "ActionResult", "Reason", "fail", "GRASP_MODES", "SimConfig", "Sim", "Handles"]
