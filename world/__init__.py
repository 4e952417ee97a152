"""The physical side of robochat: scenes, generators, the pybullet arm, cameras, ASCII maps.

Knows nothing of language or dialog; nothing here imports `grounders` or `chatbot`.
"""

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

__all__ = ["COLORS", "KINDS", "SIZES", "USER_POSITIONS", "Scene", "SceneError", "SceneObject", "load_scene",
           "scene_from_dict"]
