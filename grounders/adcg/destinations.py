"""Where a move's destination words put the object: a robot-frame point [x, y, 0] kept inside the reach.

A careful person sets an object touching or about a centimetre (space.BESIDE_GAP) from the named
side of a landmark, not ten centimetres off. "One space right of X" is that first slot; each further
space is one more of the moved object's widths, and "two spaces left" from where it stands moves it
two of its widths (the pitch of a row of touching blocks). A measured distance ("5 cm left of the
mug") is laid from the landmark's side. The next slot past a line's end is one of the line's own
spacings on. The records come from grounders/adcg/moves.py; every length and direction is
world/space.py's.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from grounders.adcg.line_gaps import GAP_FACTOR, GAP_LEAD, GAP_MIN
from grounders.adcg.moves import Diagonal, Region, Stepped
from world import space
from world.frames import frame_coords
from world.landmark_points import DEFAULT_RADIUS, clearance
from world.scene import Scene, SceneObject


def _radius(moved: SceneObject | None) -> float:
    return moved.radius if moved is not None else DEFAULT_RADIUS


def _lean(scene: Scene, frm: Sequence[float], to: Sequence[float]) -> tuple[float, float]:
    """(leftness, nearness) from `frm` to `to` in the user's frame."""
    (al, an), (bl, bn) = frame_coords(frm, "user", scene.user), frame_coords(to, "user", scene.user)
    return bl - al, bn - an


def stepped(scene: Scene, step: Stepped, landmark: SceneObject | None, moved: SceneObject | None) -> list[float]:
    """A distance from `landmark` (or, when None, from `moved` itself) toward the step's direction."""
    user, r = scene.user, _radius(moved)
    if step.direction is not None:
        dl, dn = space.REGION_DIRECTIONS[step.direction]
    if landmark is None:
        assert moved is not None and step.direction is not None
        metres = step.metres if step.metres is not None else step.steps * (step.pitch or 2 * r)  # a space: its own width
        return space.clamp_to_reach(*space.toward(moved.position, dl, dn, metres, user))
    if step.direction is None:  # "a block's width from the mug": on the side the moved object is now
        dl, dn = _lean(scene, landmark.position, moved.position) if moved is not None else (0.0, 1.0)
        if math.hypot(dl, dn) < 1e-6:
            dl, dn = 0.0, 1.0
    if step.metres is not None:
        metres = max(landmark.radius + step.metres, space.beside_distance(landmark.radius, r, space.BESIDE_GAP / 2))
    elif step.steps >= 1:
        metres = space.beside_distance(landmark.radius, r) + (step.steps - 1) * (step.pitch or 2 * r)
    else:  # "half a block left of the mug": that much of a block between them
        metres = landmark.radius + r + step.steps * 2 * DEFAULT_RADIUS
    return space.clamp_to_reach(*space.toward(landmark.position, dl, dn, metres, user))


def diagonal(scene: Scene, d: Diagonal, landmark: SceneObject, moved: SceneObject | None) -> list[float]:
    """Off one of the landmark's corners, corner to corner ("corners touching") or a gap apart.

    An unnamed depth or side is the one the moved object is on now; where it is level with the
    landmark, the freer of the two."""
    r = _radius(moved)
    now = _lean(scene, landmark.position, moved.position) if moved is not None else (0.0, 0.0)
    each = landmark.radius + r + (0.0 if d.touching else space.BESIDE_GAP)
    depths = [space.REGION_DIRECTIONS[d.depth][1]] if d.depth else [1 if now[1] > 0 else -1] if abs(now[1]) > space.DIR_TIE \
        else [1, -1]
    sides = [space.REGION_DIRECTIONS[d.side][0]] if d.side else [1 if now[0] > 0 else -1] if abs(now[0]) > space.DIR_TIE \
        else [1, -1]
    skip = {landmark.id} | ({moved.id} if moved is not None else set())
    skip |= {o.id for o in scene.objects if space.distance(o, landmark) < space.ON_XY_MAX}  # the rest of its stack
    spots = [space.toward(landmark.position, dl * each, dn * each, math.hypot(each, each), scene.user)
             for dn in depths for dl in sides]
    best = max(spots, key=lambda xy: clearance(scene, xy, r, skip))
    return space.clamp_to_reach(*best)


def region(scene: Scene, reg: Region, moved: SceneObject | None) -> list[float]:
    """A table corner, side, the middle, or "toward me" (the object keeps its left-right place)."""
    user = scene.user
    if reg.keep_side and moved is not None and reg.depth is not None:
        spot = space.region_point(reg.depth, user)
        dn = space.REGION_DIRECTIONS[reg.depth][1]
        gap = dn * _lean(scene, moved.position, (*spot, 0.0))[1]
        return space.clamp_to_reach(*space.toward(moved.position, 0.0, dn, max(gap, space.MOVE_STEP), user))
    if reg.depth and reg.side:
        return space.clamp_to_reach(*space.corner_point(reg.depth, reg.side, user))
    if reg.depth or reg.side:
        return space.clamp_to_reach(*space.region_point(reg.depth or reg.side, user))
    return space.clamp_to_reach(*space.TABLE_CENTRE)


def line_end(end: SceneObject, before: SceneObject, spacing: float | None = None) -> list[float]:
    """The next slot past a line's `end`, away from `before`: one of the line's own spacings further on
    (`spacing`, its typical one, else end to `before`)."""
    step = spacing if spacing is not None else space.distance(end, before)
    return space.clamp_to_reach(*space.past_end(end.position, before.position, step / space.MOVE_STEP))


def gap_point(scene: Scene, members: Sequence[int]) -> list[float] | None:
    """The middle of the one clear gap along a line (its widest face gap, as grounders/adcg/line_gaps.py
    tells a gap from a line spread unevenly), between the centres either side of it; None when it has none."""
    objs = [scene.by_id(i) for i in members]
    if len(objs) < 3:
        return None
    a, b = max(((p, q) for k, p in enumerate(objs) for q in objs[k + 1:]),
               key=lambda pq: math.dist(pq[0].position[:2], pq[1].position[:2]))
    ax, ay = b.position[0] - a.position[0], b.position[1] - a.position[1]
    ordered = sorted(objs, key=lambda o: (o.position[0] - a.position[0]) * ax + (o.position[1] - a.position[1]) * ay)
    gaps = [math.dist(p.position[:2], q.position[:2]) - p.radius - q.radius for p, q in zip(ordered, ordered[1:])]
    k = max(range(len(gaps)), key=gaps.__getitem__)
    rest = max(gaps[:k] + gaps[k + 1:], default=0.0)
    if gaps[k] < GAP_MIN or gaps[k] < GAP_FACTOR * rest or gaps[k] - rest < GAP_LEAD:
        return None
    p, q = ordered[k], ordered[k + 1]
    return space.clamp_to_reach((p.position[0] + q.position[0]) / 2, (p.position[1] + q.position[1]) / 2)


__all__ = ["DEFAULT_RADIUS", "stepped", "diagonal", "region", "line_end", "gap_point"]
