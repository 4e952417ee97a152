"""The point a grounder reports for a place beside a landmark ("next to the mug", "left of the row"):
touching plus space.BESIDE_GAP on the named side, as a careful person sets it down; for "next to",
the free side nearest the moved object. Both grounders use it, so they agree on where "next to" is.
A line's end, as a destination, is where the person sees it end (`continued`): a hand-laid row with
one wider gap is still one row to the person who says "at the end of the row".
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from world import space
from world.scene import KIND_DIMENSIONS, Scene, SceneObject

DEFAULT_RADIUS = KIND_DIMENSIONS["block"][0]  # the moved object's half-width when the words leave it to the dialog ('it')


def _radius(moved: SceneObject | None) -> float:
    return moved.radius if moved is not None else DEFAULT_RADIUS


def clearance(scene: Scene, xy: Sequence[float], radius: float, skip: set[int]) -> float:
    """The least gap (metres, negative when cutting in) from a footprint at `xy` to any object not in `skip`."""
    return min((math.dist(xy[:2], o.position[:2]) - o.radius - radius for o in scene.objects if o.id not in skip),
               default=1.0)


def anchor(scene: Scene, ids: Sequence[int], direction: str | None, moved: SceneObject | None) -> SceneObject:
    """The object of a landmark's ids a destination is measured from: the only one; a stack's widest;
    a line's or group's member farthest toward `direction` (the middle of three or more level that way), else the member nearest the moved object."""
    objs = [scene.by_id(i) for i in ids]
    if len(objs) == 1 or all(space.distance(o, objs[0]) < space.ON_XY_MAX for o in objs):
        return max(objs, key=lambda o: (o.radius, -o.position[2]))
    if direction is not None:
        lead = max(space.axis_value(o, direction, scene.user) for o in objs)
        front = [o for o in objs if lead - space.axis_value(o, direction, scene.user) <= space.EXTREME_TIE]
        if len(front) > 2:  # "in front of the row": a row's side is its middle, not whichever end comes first
            mid = space.midpoint([o.position[:2] for o in front])
            return min(front, key=lambda o: math.dist(o.position[:2], mid))
        return max(front, key=lambda o: space.axis_value(o, direction, scene.user))
    if moved is not None:
        return min(objs, key=lambda o: space.distance(o, moved))
    return objs[0]


def beside_point(scene: Scene, ids: Sequence[int], relation: str, moved: SceneObject | None) -> list[float]:
    """A spot BESIDE_GAP from the landmark's side: `relation` a side (the member farthest that way, for a
    structure) or NEXT_TO (the free side nearest the moved object, else the freest)."""
    r = _radius(moved)
    side = relation if relation in space.SIDE_OF else None
    members = [anchor(scene, ids, _direction(side), moved)] if side else [scene.by_id(i) for i in ids]
    dirs = [space.SIDE_OF[side]] if side else list(space.SIDE_OF.values())
    skip = {moved.id} if moved is not None else set()
    spots = []
    for lm in members:
        stack = {o.id for o in scene.objects if space.distance(o, lm) < space.ON_XY_MAX}
        for dl, dn in dirs:
            xy = space.toward(lm.position, dl, dn, space.beside_distance(lm.radius, r), scene.user)
            spots.append((xy, clearance(scene, xy, r, skip | stack)))
    free = [s for s in spots if s[1] >= 0.0]
    if free and moved is not None:
        xy = min(free, key=lambda s: math.dist(s[0], moved.position[:2]))[0]
    else:
        xy = max(spots, key=lambda s: s[1])[0]
    return space.clamp_to_reach(*xy)


LINE_CONTINUES = 2.2  # a like object this many of a line's own spacings past its end still carries it on
# (by hand one gap comes out up to 2x the rest); structures' own splits (symbols.py) cut there
LINE_OFF_AXIS = 0.5  # ...and lies at most this many spacings off the line's axis (a quarter's jitter, skew)


def continued(scene: Scene, ids: Sequence[int], alike: Sequence[int]) -> list[int]:
    """The line `ids` (two or more objects standing on the table) carried on past either end by objects of
    `alike` that continue it: each next one along the line's axis, past the end within LINE_CONTINUES of
    the line's median spacing and within LINE_OFF_AXIS of it across; `ids` alone when none does."""
    line = [scene.by_id(i) for i in ids]
    if len(line) < 2:
        return list(ids)
    a, b = max(((p, q) for k, p in enumerate(line) for q in line[k + 1:]), key=lambda pq: space.distance(*pq))
    length = space.distance(a, b)
    if length < 1e-6:
        return list(ids)
    ux, uy = (b.position[0] - a.position[0]) / length, (b.position[1] - a.position[1]) / length

    def along(o: SceneObject) -> float:
        return (o.position[0] - a.position[0]) * ux + (o.position[1] - a.position[1]) * uy

    def across(o: SceneObject) -> float:
        return abs(-(o.position[0] - a.position[0]) * uy + (o.position[1] - a.position[1]) * ux)

    steps = sorted(along(o) for o in line)
    spacing = sorted(q - p for p, q in zip(steps, steps[1:]))[(len(steps) - 1) // 2]
    members = {o.id for o in line}
    pool = [scene.by_id(i) for i in alike if i not in members and scene.by_id(i).position[2] < space.ON_TABLE_Z]
    grew = True
    while grew:
        grew = False
        lo, hi = min(along(scene.by_id(i)) for i in members), max(along(scene.by_id(i)) for i in members)
        for o in sorted(pool, key=lambda o: min(abs(along(o) - lo), abs(along(o) - hi))):
            past = max(lo - along(o), along(o) - hi)
            if o.id not in members and 0 < past <= LINE_CONTINUES * spacing and across(o) <= LINE_OFF_AXIS * spacing:
                members.add(o.id)
                grew = True
                break
    return [i for i in ids] + [i for i in members if i not in ids]


def _direction(side: str | None) -> str | None:
    return {space.LEFT_OF: "left", space.RIGHT_OF: "right", space.IN_FRONT_OF: "front", space.BEHIND: "back"}.get(side)


__all__ = ["DEFAULT_RADIUS", "LINE_CONTINUES", "LINE_OFF_AXIS", "clearance", "anchor", "beside_point", "continued"]
