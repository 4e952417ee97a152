"""Where "next to the cup", "left of the block", "between the two mugs" or "on the left" puts an
object: a free spot.

Directions follow world/frames.py: the user's frame unless the words said "your" (the
robot's). A spot is free when it is inside the arm's reach and clear of every other
object by a margin; the sim still verifies the place physically.
"""

from __future__ import annotations

import math

from world.frames import LEFT, NEAR, ROBOT_LEFT, ROBOT_NEAR
from world.scene import REACH_X, REACH_Y, Scene, SceneObject

CLEARANCE = 0.045  # metres between footprints: room for the fingers to let go now and to grasp it again later
MAX_TRIES = 6  # spots offered to the sim, nearest first; it checks the fingers' room itself
DIRECTION_OF = {"left of": (1, 0), "right of": (-1, 0), "in front of": (0, 1), "behind": (0, -1)}
FAN_DEGREES = 30.0  # "left of" may also be a little in front or behind when straight left is taken
# "next to": the four sides first, then the four corners (at the same distance) when the sides are taken.
NEXT_TO_DIRECTIONS = [(1, 0), (-1, 0), (0, 1), (0, -1)] + [(a * math.sqrt(0.5), b * math.sqrt(0.5))
                                                          for a in (1, -1) for b in (1, -1)]
REGION_OF = {"left": (1, 0), "right": (-1, 0), "front": (0, 1), "near side": (0, 1), "back": (0, -1),
             "far side": (0, -1), "middle": (0, 0), "centre": (0, 0), "center": (0, 0)}


def frame_axes(user: str, frame: str | None) -> tuple[tuple[float, float], tuple[float, float]]:
    """(left, near) unit vectors in the robot frame for the user's or the robot's frame."""
    if frame == "robot":
        return ROBOT_LEFT, ROBOT_NEAR
    return LEFT[user], NEAR[user]


def offset(user: str, frame: str | None, leftness: float, nearness: float) -> tuple[float, float]:
    (lx, ly), (nx, ny) = frame_axes(user, frame)
    return leftness * lx + nearness * nx, leftness * ly + nearness * ny


def is_free(scene: Scene, obj: SceneObject, xy: tuple[float, float]) -> bool:
    """Inside the reach and clear of every object except `obj` itself."""
    x, y = xy
    if not (REACH_X[0] <= x <= REACH_X[1] and REACH_Y[0] <= y <= REACH_Y[1]):
        return False
    for other in scene.objects:
        if other.id == obj.id:
            continue
        if math.dist(xy, other.position[:2]) < obj.radius + other.radius + CLEARANCE:
            return False
    return True


def beside(scene: Scene, obj: SceneObject, landmark: SceneObject, relation: str, user: str,
           frame: str | None) -> list[tuple[float, float]]:
    """Free spots `relation` ("left of", "next to", ...) `landmark`, nearest first (maybe none)."""
    dirs = _fanned(DIRECTION_OF[relation]) if relation in DIRECTION_OF else NEXT_TO_DIRECTIONS
    gap = obj.radius + landmark.radius + CLEARANCE
    spots = []
    for scale in (1.0, 1.25, 1.5, 1.8):
        for dl, dn in dirs:
            dx, dy = offset(user, frame, dl * gap * scale, dn * gap * scale)
            xy = (landmark.position[0] + dx, landmark.position[1] + dy)
            if is_free(scene, obj, xy):
                spots.append(xy)
    return spots[:MAX_TRIES]


def _fanned(direction: tuple[float, float], degrees: float = FAN_DEGREES) -> list[tuple[float, float]]:
    """`direction`, then turned either way by `degrees`: still plainly on that side of the landmark."""
    out = [direction]
    for sign in (1, -1):
        a = math.radians(sign * degrees)
        out.append((direction[0] * math.cos(a) - direction[1] * math.sin(a),
                    direction[0] * math.sin(a) + direction[1] * math.cos(a)))
    return out


def near(scene: Scene, obj: SceneObject, xy: tuple[float, float], max_radius: float = 0.25,
         exact_first: bool = False) -> list[tuple[float, float]]:
    """Free spots nearest `xy` on rings of growing radius (a deterministic order).

    `exact_first` offers `xy` itself even when it looks tight ("put it back" where it stood
    in a row 1 cm from its neighbours: the sim judges the fingers' room).
    """
    spots = [xy] if exact_first or is_free(scene, obj, xy) else []
    step = 0.02
    for ring in range(1, int(max_radius / step) + 1):
        r = ring * step
        n = 8 * ring
        for k in range(n):
            a = 2 * math.pi * k / n
            cand = (xy[0] + r * math.cos(a), xy[1] + r * math.sin(a))
            if is_free(scene, obj, cand):
                spots.append(cand)
                if len(spots) >= MAX_TRIES:
                    return spots
    return spots


def between(scene: Scene, obj: SceneObject, first: SceneObject, second: SceneObject) -> list[tuple[float, float]]:
    """Free spots between two objects: their midpoint first, then the nearest free spots around
    it, no farther from it than a third of their spacing (beyond that it is no longer between)."""
    mid = ((first.position[0] + second.position[0]) / 2, (first.position[1] + second.position[1]) / 2)
    spacing = math.dist(first.position[:2], second.position[:2])
    return near(scene, obj, mid, max_radius=max(0.02, spacing / 3))


def region(scene: Scene, obj: SceneObject, region: str, user: str, frame: str | None) -> list[tuple[float, float]]:
    """Free spots in a table region ("left", "middle", "back", ...) of the arm's reach."""
    cx, cy = (REACH_X[0] + REACH_X[1]) / 2, (REACH_Y[0] + REACH_Y[1]) / 2
    dl, dn = REGION_OF.get(region, (0, 0))
    dx, dy = offset(user, frame, dl * 0.22, dn * 0.15)
    return near(scene, obj, (cx + dx, cy + dy), max_radius=0.15)


__all__ = ["CLEARANCE", "MAX_TRIES", "DIRECTION_OF", "REGION_OF", "frame_axes", "is_free", "beside", "near", "between",
           "region"]
