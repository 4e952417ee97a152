"""Where "hand me X" / "give it to me" puts an object: a free spot at the person's edge of the arm's reach.

The search walks the band nearest the person, across its whole width and a few depths inward, so a
crowded middle of the edge does not make the hand-over fail while the rest of the person's side is
free. Spots come nearest-the-person first, then nearest the middle of that edge; on a crowded
edge, tighter spots the hand check of world/room.py passes come after; the sim still verifies the place.
"""

from __future__ import annotations

import math

from world import room, space
from world.frames import LEFT, NEAR
from world.scene import REACH_RADIUS, REACH_X, REACH_Y, Scene, SceneObject

DEPTHS = (0.0, 0.04, 0.08, 0.12, 0.16)  # metres in from the person's edge of the reach, tried in turn
ACROSS_STEP = 0.03  # metres between the spots tried along the edge
RADIUS_MARGIN = 0.02  # metres inside REACH_RADIUS: the far corners of the reach box are past the arm
MAX_SPOTS = 8


def spots(scene: Scene, obj: SceneObject, user: str) -> list[tuple[float, float]]:
    """Free robot-frame (x, y) spots at `user`'s edge of the reach for `obj`, best first (maybe none)."""
    near, left = NEAR[user], LEFT[user]
    inset = space.REACH_INSET  # the reach bounds the object's centre; is_free keeps it clear of the others
    # the edge's centre: the reach box's middle moved out to the person's side
    cx, cy = (REACH_X[0] + REACH_X[1]) / 2, (REACH_Y[0] + REACH_Y[1]) / 2
    half_near = (REACH_X[1] - REACH_X[0]) / 2 if near[0] else (REACH_Y[1] - REACH_Y[0]) / 2
    half_across = (REACH_Y[1] - REACH_Y[0]) / 2 if near[0] else (REACH_X[1] - REACH_X[0]) / 2
    out: list[tuple[float, float]] = []
    n_across = int((half_across - inset) / ACROSS_STEP)
    across = sorted((k * ACROSS_STEP for k in range(-n_across, n_across + 1)), key=abs)
    # a crowded edge: spots only TIGHT_CLEARANCE clear, where the grasp planner says the hand has room
    passes = [(space.CLEARANCE, None)] + [(space.TIGHT_CLEARANCE, fits) for fits in room.fits_tiers(scene, obj)]
    for clearance, fits in passes:
        for depth in DEPTHS:
            d = half_near - inset - depth
            for t in across:
                xy = (cx + near[0] * d + left[0] * t, cy + near[1] * d + left[1] * t)
                if xy in out or math.hypot(*xy) > REACH_RADIUS - RADIUS_MARGIN:
                    continue
                if space.is_free(scene, obj, xy, clearance) and (fits is None or fits(xy)):
                    out.append(xy)
                    if len(out) >= MAX_SPOTS:
                        return out
    return out


__all__ = ["spots"]
