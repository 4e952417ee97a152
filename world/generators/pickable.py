"""Which objects of a scene the arm could not take right now: free on top, yet no grasp clears
the neighbours (world/grasp.py's planner, the one the sim uses, with the hand model the generators
were tuned with, SCENE_HAND, so that seeded scenes stay the same). Generators prefer layouts
where this list is empty.
"""

from __future__ import annotations

import math

from world.grasp import SCENE_HAND, NoGrasp, plan_grasp
from world.scene import SceneObject

# No neighbour whose centre is farther than this from an object's centre can meet the hand
# taking it: grasp point off centre <= 0.08 (a bowl's rim), palm corner 0.112 beyond it,
# neighbour radius <= 0.084 (a large bowl).
REACH_OF_HAND = 0.28


def covered(obj: SceneObject, objects) -> bool:
    """True when another object rests on `obj` (shares its footprint, higher up)."""
    return any(o is not obj and o.position[2] > obj.position[2]
               and math.dist(o.position[:2], obj.position[:2]) < 0.5 * (o.radius + obj.radius)
               for o in objects)


def blocked_by(objects, only: set[int] | None = None) -> dict[int, tuple[int, ...]]:
    """Object id -> the neighbours in its way, for each object with nothing on top whose every
    grasp hits a neighbour. Objects too wide for the open gripper along every axis are left out:
    no layout helps them. `only`: look at these ids alone (the rest are known)."""
    objects = list(objects)
    out = {}
    for obj in objects:
        if only is not None and obj.id not in only or covered(obj, objects):
            continue
        neighbours = [(o, o.position) for o in objects
                      if o is not obj and math.dist(o.position[:2], obj.position[:2]) < REACH_OF_HAND]
        grasp = plan_grasp(obj, obj.position, obj.yaw, neighbours, SCENE_HAND)
        if isinstance(grasp, NoGrasp) and grasp.why == "blocked":
            out[obj.id] = grasp.by
    return out


def blocked(objects) -> list[int]:
    """Ids of the objects free on top that no grasp can take without hitting a neighbour."""
    return sorted(blocked_by(objects))
