"""Where "next to the cup", "left of the block", "between the two mugs" or "on the left" puts an
object: a free spot.

Directions follow world/frames.py: the user's frame unless the words said "your" (the
robot's). A spot is free when it is inside the arm's reach and clear of every other
object by a margin, and the hand has room there (world/room.py: to let go, to pick it up
again, and not to box in a neighbour); the sim still verifies the place physically.
"""

from __future__ import annotations

from grounders.lexicon import PLACE_REGIONS, SIDE_RELATIONS
from world import room, space
from world.frames import LEFT, NEAR, ROBOT_LEFT, ROBOT_NEAR
from world.scene import Scene, SceneObject
from world.space import CLEARANCE, FAN_DEGREES, NEAR_MAX_RADIUS

MAX_TRIES = 6  # spots offered to the sim, nearest first; it checks the fingers' room itself
DIRECTION_OF = {rel: space.SIDE_OF[rel] for rel in SIDE_RELATIONS}
REGION_OF = {word: space.REGION_DIRECTIONS[region] for word, region in PLACE_REGIONS.items()}


def frame_axes(user: str, frame: str | None) -> tuple[tuple[float, float], tuple[float, float]]:
    """(left, near) unit vectors in the robot frame for the user's or the robot's frame."""
    if frame == "robot":
        return ROBOT_LEFT, ROBOT_NEAR
    return LEFT[user], NEAR[user]


def is_free(scene: Scene, obj: SceneObject, xy: tuple[float, float]) -> bool:
    """Inside the reach and clear of every other object by space.CLEARANCE."""
    return space.is_free(scene, obj, xy)


def beside(scene: Scene, obj: SceneObject, landmark: SceneObject, relation: str, user: str,
           frame: str | None) -> list[tuple[float, float]]:
    """Free spots `relation` ("left of", "next to", ...) `landmark`, nearest first (maybe none)."""
    return space.spots_beside(scene, obj, landmark, relation, user, frame, MAX_TRIES, room.fits_tiers(scene, obj))


def near(scene: Scene, obj: SceneObject, xy: tuple[float, float], max_radius: float = NEAR_MAX_RADIUS,
         exact_first: bool = False) -> list[tuple[float, float]]:
    """Free spots nearest `xy` on rings of growing radius (a deterministic order).

    `exact_first` offers `xy` itself even when it looks tight ("put it back" where it stood
    in a row 1 cm from its neighbours: the sim judges the fingers' room).
    """
    return space.spots_near(scene, obj, xy, MAX_TRIES, max_radius=max_radius, exact_first=exact_first,
                            fits=room.fits_tiers(scene, obj))


def between(scene: Scene, obj: SceneObject, first: SceneObject, second: SceneObject) -> list[tuple[float, float]]:
    """Free spots between two objects: their midpoint first, then the nearest free spots around it."""
    return space.spots_between(scene, obj, first, second, MAX_TRIES, room.fits_tiers(scene, obj))


def region(scene: Scene, obj: SceneObject, region: str, user: str, frame: str | None) -> list[tuple[float, float]]:
    """Free spots in a table region ("left", "middle", "back", ...) of the arm's reach."""
    return space.spots_in_region(scene, obj, PLACE_REGIONS.get(region, "middle"), user, frame, MAX_TRIES,
                                  room.fits_tiers(scene, obj))


__all__ = ["CLEARANCE", "FAN_DEGREES", "MAX_TRIES", "DIRECTION_OF", "REGION_OF", "frame_axes", "is_free", "beside",
           "near", "between", "region"]
