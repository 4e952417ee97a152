"""A row beside landmarks: "line the mugs up behind the two cans", "put the legos in a row in front of the bowl".

`beside(scene, objs, landmarks, relation)` lays the objects in a line across the relation's side
of the landmarks (the person's frame), centred on them, as close as the objects' and the landmarks'
footprints allow, and steps further out until every spot is free and the arm can lay them (the
look-ahead hand check of chatbot/dialog/layouts.py: room to let go of each beside the landmarks and
the members laid before it). chatbot/dialog/plan_moves.py makes the spots its moves; the sim verifies
each place.
"""

from __future__ import annotations

from chatbot.dialog import layouts
from world import space
from world.frames import user_to_robot
from world.scene import Scene

OUT_STEPS = (0.02, 0.05, 0.08, 0.11, 0.14)  # metres further out from the landmarks (room for the fingers first)
ALONG_SHIFTS = (0.0, 0.015, -0.015, 0.03, -0.03, 0.045, -0.045, 0.06, -0.06, 0.075, -0.075, 0.09, -0.09)  # metres the whole row may slide along itself
ROW_CLOSE_GAP = 0.015  # metres between footprints in a row closed up beside crowded landmarks


def beside(scene: Scene, objs: list[int], landmarks: list[int], relation: str) -> list[tuple[int, tuple[float, float]]]:
    """(object id, robot-frame spot) for each of `objs`, in a row on `relation`'s side of `landmarks`,
    in the order to place them (the spots may be unreachable: the sim then says so)."""
    user = scene.user
    side = space.SIDE_OF.get(relation, space.SIDE_OF["behind"])  # (left, near) unit direction
    across = (side[1], side[0]) if side[0] == 0 else (0, 1)  # the row runs perpendicular to the side
    marks = [scene.by_id(k) for k in landmarks if k in scene.ids]
    members = [scene.by_id(k) for k in objs]
    if not marks or not members:
        return []
    cl = sum(space.coords(m, user)[0] for m in marks) / len(marks)
    cn = sum(space.coords(m, user)[1] for m in marks) / len(marks)
    reach_out = max(_extent(m, side, user, cl, cn) for m in marks)
    radius = max(o.radius for o in members)
    # the members' order along the row follows where they stand now, so no path crosses another
    order = sorted(members, key=lambda o: -(space.coords(o, user)[0] * across[0] + space.coords(o, user)[1] * across[1]))
    others = Scene(tuple(o for o in scene.objects if o.id not in objs), user=user)
    n = len(order)
    best, passes = None, []
    # the usual room between footprints first; a crowded side closes the row up, the hand check deciding
    for clearance, gap in ((space.CLEARANCE, 2 * radius + space.CLEARANCE),
                           (space.TIGHT_CLEARANCE, 2 * radius + space.CLEARANCE),
                           (space.TIGHT_CLEARANCE, 2 * radius + ROW_CLOSE_GAP)):
        free = []
        for out in OUT_STEPS:
            dist = reach_out + radius + space.CLEARANCE + out
            for shift in ALONG_SHIFTS:
                spots = []
                for j in range(n):
                    t = ((n - 1) / 2 - j) * gap + shift
                    left = cl + side[0] * dist + across[0] * t
                    near = cn + side[1] * dist + across[1] * t
                    spots.append(_robot_xy(user, left, near))
                best = best or spots
                if all(space.is_free(others, o, xy, clearance) for o, xy in zip(order, spots)):
                    free.append({o.id: xy for o, xy in zip(order, spots)})
        passes.append(free)
    # nearest the landmarks first; last (a crowded side) members may take one another's hand room
    for spare in (False, True):
        for free in passes:
            for spots in free:
                laid = layouts.lay_order(scene, spots, spare)
                if laid is not None:
                    return [(k, spots[k]) for k in laid]
    first = next((free[0] for free in passes if free), None)
    return [(o.id, xy) for o, xy in zip(order, first.values() if first else best)]


def _extent(mark, side: tuple[float, float], user: str, cl: float, cn: float) -> float:
    """How far the landmark's footprint reaches from the landmarks' centre toward `side`."""
    left, near = space.coords(mark, user)
    return (left - cl) * side[0] + (near - cn) * side[1] + mark.radius


def _robot_xy(user: str, left: float, near: float) -> tuple[float, float]:
    return user_to_robot(left, near, user)  # the person's axes are a rotation of the robot's


__all__ = ["beside"]
