"""Where a plan's several moves put things: a row along a table region, and the spot a swap
parks its first object on while the second takes its place.

Both look ahead over the moves: a spot is checked against the table as it will be when that
move runs (earlier members already moved, later ones still where they stand), with the hand
check of world/room.py, so a row is one the arm can actually lay and a parked object blocks
neither of the swap's places. The sim still checks and verifies every place itself.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from world import room, space
from world.grasp import Grasp, footprint_radius, plan_grasp
from world.scene import REACH_X, REACH_Y, Scene, SceneObject

ROW_MIN_GAP = 0.02  # metres between footprints in a row closed up to fit the reach (the sim checks the fingers)
ROW_ACROSS = (0.0, -0.04, -0.08, 0.04, -0.12, 0.08, -0.16)  # metres toward the table's middle (-) or edge (+)
ROW_SHIFTS = (0.0, 0.04, -0.04, 0.08, -0.08, 0.12, -0.12)  # metres along the row
ROW_REGION_MARGIN = 0.02  # metres inside the region: a landing a little off the spot still stands in it
ROW_WIDE_EXTRA = 0.06  # metres more between members that the wider spacing tries (a wrist's width beside a bottle)
ROW_FINE_STEP = 0.02  # metres: the finer grid a crowded table is searched on
PARK_RADIUS = 0.3  # metres round the swap's objects where a parked one may stand
PARK_HAND_REACH = 0.2  # metres of air beyond both footprints past which a parked object cannot touch the hand


def _moved(scene: Scene, obj_id: int, xy: tuple[float, float]) -> Scene:
    objs = tuple(o.moved((xy[0], xy[1], o.height / 2)) if o.id == obj_id else o for o in scene.objects)
    return scene.with_objects(objs)


def _without(scene: Scene, obj_id: int) -> Scene:
    return scene.with_objects(tuple(o for o in scene.objects if o.id != obj_id))


def _toward(xy: tuple[float, float], to: tuple[float, float], metres: float) -> tuple[float, float]:
    d = math.dist(xy, to) or 1.0
    return (xy[0] + (to[0] - xy[0]) * metres / d, xy[1] + (to[1] - xy[1]) * metres / d)


def _grasp(scene: Scene, obj: SceneObject) -> Grasp | None:
    """The grasp a pick of `obj` where it stands now would use, or None when it cannot be picked."""
    others = [(o, o.position) for o in scene.objects if o.id != obj.id]
    got = plan_grasp(obj, obj.position, obj.yaw, others)
    return got if isinstance(got, Grasp) else None


def lay_order(scene: Scene, spots: dict[int, tuple[float, float]], spare_members: bool = False) -> list[int] | None:
    """An order in which every object can be picked where it stands and set down on its spot, each on
    the table as the earlier moves left it; None when some object never can. `spare_members`: a
    member may take the hand's room beside another member (world/room.py's `spare`), never beside
    an object outside the row."""
    left, order = list(spots), []
    spare = tuple(spots) if spare_members else ()
    while left:
        for k in left:
            obj = scene.by_id(k)
            grasp = _grasp(scene, obj)
            if grasp is None:
                continue
            if space.is_free(scene, obj, spots[k], space.TIGHT_CLEARANCE) and room.spot_fits(scene, obj, spots[k],
                                                                                           grasp=grasp, spare=spare):
                scene = _moved(scene, k, spots[k])
                order.append(k)
                left.remove(k)
                break
        else:
            return None
    return order


def _line(scene: Scene, order: list[int], region: str, along: str, width: float) -> list[tuple[float, float]]:
    """Spots `width` apart along a line through the region's spot, slid back inside the reach."""
    user = scene.user
    cx, cy = space.region_point(region, user, "user", (0.2, 0.14))
    n = len(order)
    spots = []
    for j in range(n):
        t = ((n - 1) / 2 - j) * width
        dx, dy = space.offset(user, "user", t, 0.0) if along == "left" else space.offset(user, "user", 0.0, t)
        spots.append((cx + dx, cy + dy))
    lo_x, hi_x = REACH_X[0] + space.REACH_INSET, REACH_X[1] - space.REACH_INSET
    lo_y, hi_y = REACH_Y[0] + space.REACH_INSET, REACH_Y[1] - space.REACH_INSET
    xs, ys = [x for x, _ in spots], [y for _, y in spots]
    sx = (lo_x - min(xs)) if min(xs) < lo_x else (hi_x - max(xs)) if max(xs) > hi_x else 0.0
    sy = (lo_y - min(ys)) if min(ys) < lo_y else (hi_y - max(ys)) if max(ys) > hi_y else 0.0
    return [(x + sx, y + sy) for x, y in spots]


def _offsets(fine: bool) -> list[tuple[float, float]]:
    """(across, shift) moves of the line to try, nearest the region's own spot first."""
    if not fine:
        return [(a, s) for a in ROW_ACROSS for s in ROW_SHIFTS]
    grid = [(round(a * ROW_FINE_STEP, 3), round(s * ROW_FINE_STEP, 3)) for a in range(-8, 5) for s in range(-14, 15)]
    return sorted(grid, key=lambda p: (abs(p[0]) + abs(p[1]), abs(p[0])))


def row_spots(scene: Scene, objs: Sequence[int], region: str) -> list[tuple[int, tuple[float, float]]]:
    """(object, spot) for a row along a table region (the user's frame), in the order the objects stand
    across it, and in an order the arm can lay them: the nearest line to that side that works
    (first with the usual room between footprints and spacing, then spaced wider, then, on a
    crowded table, with the hand check alone deciding and the row closed up, and last with the
    members free to take one another's hand room), or the plain line when none does (the sim then
    says which spot it refuses)."""
    region = {"near side": "front", "far side": "back"}.get(region, region)
    user = scene.user
    along = "left" if region in ("front", "back", "middle") else "front"
    order = sorted(objs, key=lambda k: -space.axis_value(scene.by_id(k), along, user))
    footprint = max(footprint_radius(scene.by_id(k)) for k in objs) * 2
    room_m = (REACH_X[1] - REACH_X[0] if along == "front" and user in ("front", "behind") or
              along == "left" and user in ("left", "right") else REACH_Y[1] - REACH_Y[0]) - 2 * space.REACH_INSET - footprint
    width = footprint + space.CLEARANCE
    if len(objs) > 1:  # a long row closes up to fit the reach, down to ROW_MIN_GAP between footprints
        width = max(footprint + ROW_MIN_GAP, min(width, room_m / (len(objs) - 1)))
    plain = _line(scene, order, region, along, width)
    others = Scene(tuple(o for o in scene.objects if o.id not in objs), user=user)
    # Tall members crowd one another's hand room at the usual spacing: a wider one (where the reach
    # allows) comes before closing up; a crowded table last lets members box one another in.
    wide = min(width + ROW_WIDE_EXTRA, room_m / (len(objs) - 1)) if len(objs) > 1 else width
    passes = [(space.CLEARANCE, width, False, False)]
    if wide > width + 0.01:
        passes.append((space.CLEARANCE, wide, False, False))
    passes += [(space.TIGHT_CLEARANCE, width, True, False), (space.TIGHT_CLEARANCE, footprint + ROW_MIN_GAP, True, False),
               (space.TIGHT_CLEARANCE, width, True, True), (space.TIGHT_CLEARANCE, footprint + ROW_MIN_GAP, True, True)]
    for clearance, gap, fine, spare in passes:
        spots = _line(scene, order, region, along, gap)
        for across, shift in _offsets(fine):
            dl, dn = (shift, across) if along == "left" else (across, shift)
            if region in ("back", "right"):  # across is toward the table's middle (-) on every side
                dl, dn = (dl, -dn) if along == "left" else (-dl, dn)
            ox, oy = space.offset(user, "user", dl, dn)
            moved = {k: (x + ox, y + oy) for k, (x, y) in zip(order, spots)}
            if not all(space.is_free(others, scene.by_id(k), xy, clearance) for k, xy in moved.items()):
                continue
            if not all(space.region_margin(scene.by_id(k).moved((*xy, 0.0)), region, user) >= ROW_REGION_MARGIN
                       for k, xy in moved.items()):
                continue
            laid = lay_order(scene, moved, spare)
            if laid is not None:
                return [(k, moved[k]) for k in laid]
    return list(zip(order, plain))


def park_spots(scene: Scene, first: int, second: int, max_tries: int) -> list[tuple[float, float]]:
    """Spots to park `first` on while `second` goes where `first` stands and `first` then goes where
    `second` stood: free for the hand, nearest first, far enough from both places for the other
    object to go there, and (where the table allows it) leaving the hand room at both."""
    a, b = scene.by_id(first), scene.by_id(second)
    a_xy, b_xy = tuple(a.position[:2]), tuple(b.position[:2])
    lifted = _without(scene, first)
    apart = a.radius + b.radius + space.TIGHT_CLEARANCE
    fits = room.fits_for(lifted, a)
    ring = [xy for xy in space.spots_near(lifted, a, a_xy, 1000, max_radius=PARK_RADIUS)
            if math.dist(xy, a_xy) >= apart and math.dist(xy, b_xy) >= 2 * a.radius + space.TIGHT_CLEARANCE]
    # Where the second object goes in does not depend on the parked one unless it stands within a
    # hand's reach of it; where the first goes back does not depend on it at all (and the sim judges
    # that exact spot itself). When the table leaves no spot that keeps the second's way in free,
    # the parked object should at least stay pickable once the second stands in its place.
    in_fits_far = room.spot_fits(_without(lifted, second), b, a_xy)
    good, pickable, usable = [], [], []
    for xy in ring:
        if not fits(xy):
            continue
        usable.append(xy)
        parked = _moved(scene, first, xy)
        if math.dist(xy, a_xy) >= a.radius + b.radius + PARK_HAND_REACH:
            if in_fits_far:
                good.append(xy)
            pickable.append(xy)
        else:
            # a parked object lands up to a few millimetres off its spot: judge the way in with it
            # that much nearer, or a spot at the edge of fitting leaves the second no room
            if room.spot_fits(_without(_moved(scene, first, _toward(xy, a_xy, room.LANDING_MARGIN)), second), b, a_xy):
                good.append(xy)
            after = _moved(parked, second, a_xy)
            if _grasp(after, after.by_id(first)) is not None:
                pickable.append(xy)
        if len(good) >= max_tries:
            break
    return good or pickable[:max_tries] or usable[:max_tries]


__all__ = ["ROW_MIN_GAP", "lay_order", "row_spots", "park_spots"]
