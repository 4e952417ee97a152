"""The geometry of spatial relations: the one home of "next to", "left of", "on", the table's
regions and centre, and every distance threshold the grounders, the placer and the question
writers use. Knows no language: relations are named by the identifiers in `RELATIONS`, and
the words that name them live in grounders/lexicon.py.

Frames follow world/frames.py: (leftness, nearness) in the user's frame unless `frame` is
"robot". Each relation has one yes/no test (`relation_holds`) and one graded score
(`relation_score`, in [0, 1]) that agree: the relation holds exactly when its score is above
`HOLD_SCORE`. Where a use needs a stricter or looser cut than "a person agrees" (the
describer says "next to" only when it is plain, the ADCG feature decays on the gap between
footprints), that is a separate named constant below, with the reason beside it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from world.frames import frame_coords, user_to_robot
from world.scene import REACH_RADIUS, REACH_X, REACH_Y, Scene, SceneObject, in_bowl

# --- the table ------------------------------------------------------------------------------
TABLE_CENTRE = ((REACH_X[0] + REACH_X[1]) / 2, (REACH_Y[0] + REACH_Y[1]) / 2)  # robot frame: the middle of the reach
REACH_INSET = 0.03  # metres: a grounder's reported point stays this far inside the reach
MIDDLE_HALF_WIDTH = 0.08  # metres: "in the middle of the table" is within this of the centre both ways
REGION_SAY_MARGIN = 0.05  # metres off the centre line before the describer calls a place "on the left"
REGION_DIRECTIONS = {"left": (1, 0), "right": (-1, 0), "front": (0, 1), "back": (0, -1), "middle": (0, 0)}
# Where a region's spot is, as (leftness, nearness) offsets from the centre per unit direction:
REGION_PLACE_OFFSET = (0.22, 0.15)  # placement: where it puts an object "on the left" (then searches round it)
REGION_PLACE_RADIUS = 0.15  # metres: how far from that spot placement looks for room
REGION_POINT_OFFSET = (0.25, 0.15)  # the ADCG grounder's reported destination point (ground --json)
ON_TABLE_Z = 0.045  # metres: a centre below this stands on the table, not on another object

# --- pair relations ---------------------------------------------------------------------------
NEXT_TO, LEFT_OF, RIGHT_OF, IN_FRONT_OF, BEHIND, ON, UNDER, BETWEEN = (
    "next to", "left of", "right of", "in front of", "behind", "on", "under", "between")
RELATIONS = (NEXT_TO, LEFT_OF, RIGHT_OF, IN_FRONT_OF, BEHIND, ON, UNDER)
SIDE_OF = {LEFT_OF: (1, 0), RIGHT_OF: (-1, 0), IN_FRONT_OF: (0, 1), BEHIND: (0, -1)}  # (left, near) direction
HOLD_SCORE = 0.5  # every relation_score is above this exactly when relation_holds

NEXT_TO_MAX = 0.2  # metres between centres: a person agrees two objects are "next to" each other
NEXT_TO_DECAY = NEXT_TO_MAX / math.log(1 / HOLD_SCORE)
# metres: a "next to" spot is chosen this far inside NEXT_TO_MAX, since a placed object lands up to
# about 1.5 cm from its spot (world/placing.py) and should still be next to the landmark where it lands
NEXT_TO_PLACE_MAX = NEXT_TO_MAX - 0.015  # graded "next to" falls to HOLD_SCORE at NEXT_TO_MAX
NEXT_TO_CLOSE = 0.12  # metres between centres: plainly next to, so a describer says "next to" rather than a side
SIDE_DECAY = 0.02  # metres of lead where graded "left of" has gone from 0.5 to 0.73
SIDE_MIN_LEAD = 0.03  # metres: ADCG's "left of L" candidates lie at least this far to that side of L
# "behind the mug" is first what stands straight behind it: an object offset sideways by more than its lead
# (outside a 45-degree cone) is more "left of" it than "behind" it, so it ranks after every object inside.
SIDE_CONE = 1.0  # sideways offset over lead toward the side
AXIS_MIN = 0.03  # metres: an offset below this is too small to name (the neural corpus's relations)
ON_XY_MAX = 0.03  # metres between centres across the table: still "on" / "under" one another
STACK_XY = 0.015  # metres: centres this close across the table are one stack (a tower, "on the block")
STACK_XY_CAMERA = 0.035  # metres: the same from depth-image centroids, which wobble more
BESIDE_OFFSET = 0.09  # metres from the landmark's centre to the ADCG grounder's reported "next to" point

# Graded closeness as each consumer was trained or tuned on (decay lengths, metres):
GAP_DECAY = 0.05  # ADCG "o:near_close": exp(-footprint gap / this); the shipped weights were fitted on it
PEER_DECAY = 0.03  # template describer: exp(-(d - nearest peer's d) / this) for "next to"
SIDE_PEER_DECAY = 0.1  # template describer: the same for a side relation, which also tests the side
LANDMARK_MAX = 0.15  # metres: the simulated user names a landmark only this close to its target
LANDMARK_LEAD = 0.05  # metres: ...and only when every look-alike of the target is this much farther from it

# --- extremes among peers ("the leftmost", "the one on the left") ----------------------------
EXTREME_SAY = 0.04  # metres: a describer calls an object "the one on the left" only when it leads by this
EXTREME_SAY_ADCG = 0.03  # metres: ADCG's own describer, tuned with its corpus (which asks past 2-3 cm)
EXTREME_TIE = 0.015  # metres: a person still accepts "on the left" for a near tie; also the graded softness
DIR_TIE = 0.01  # metres: ADCG ranks objects this close along a direction alike
# What the ADCG corpus asks for before it names an object by its place (metres): clear cases only.
CORPUS_LEAD = 0.03  # "the leftmost", "the two on the left": this far clear of the next one
CORPUS_HEIGHT_LEAD = 0.02  # "the top one": this much higher than the next
CORPUS_NEAREST_LEAD = 0.04  # "the mug next to the ball": this much nearer than the next such mug
CORPUS_CONTAINER_LEAD = 0.05  # "the row on the left": its centre this far clear of the next row's
MIDDLE_TIE = 0.02  # metres: two objects this close to the centre of a spread are both "the middle one"

# --- containers (rows, columns, groups, towers) -----------------------------------------------
LINE_TOLERANCE = 0.02  # metres: a row's members line up across it within this
LINK_GAP = 0.032  # metres between bounding circles that links members of one container
LINE_LINK_GAP = 0.07  # rows and columns must also line up, so they may link across a wider gap
WIDE_GAP_SLACK = 0.025  # metres: a face-to-face gap wider than this plus WIDE_GAP_FACTOR x a line's typical
WIDE_GAP_FACTOR = 1.75  # one starts another line. Face gaps, not bounding-circle ones: a touching row's typical
#   gap is 0. A hand varies 1..3 cm gaps up to 2x (and touching rows by a few cm) and it stays one line, while
#   two generated rows 5+ cm apart end to end stay two.
# Lines laid by hand (issue 13): skewed or bent up to 25 degrees, blocks off the line by up to a quarter of
# their spacing. Rows and columns link chain neighbours (each object's nearest on either side, mutually)
# whose offset points within LINE_LINK_ANGLE of the line's axis in the person's view, so a row and a
# column never share a link; the chain is then fitted with a line (PCA) and tested in the person's frame.
LINE_LINK_ANGLE = 38.0  # degrees off the axis a neighbour may lie: 25 of skew or bend plus some of a quarter-spacing jitter
LINE_MAX_SKEW = 32.0  # degrees: a fitted line this far off across (row) or toward-away (column) is still that line
LINE_SKEW_JITTER = 0.5  # plus atan(this / (members - 1)): two neighbours a quarter spacing off either way turn a
#   short line's fit most (3 blocks: 14 degrees, 7: 5), on top of the hand's 25 (so 25 + 14 for three)
LINE_EXTEND_ANGLE = 52.0  # degrees off the axis a line's end may link on to the next one that continues the
#   fitted line (25 of skew plus two quarter-spacing offsets the opposite way); a lone pair never links this far
LINE_RESIDUAL = 0.35  # a member's distance off the fitted line, over the typical spacing: a quarter plus a bend
LINE_BREAK_GAP = 0.05  # metres between faces: a person sets two structures a block's width apart or more,
LINE_BREAK_FACTOR = 1.5  # and that room is wider than this times any gap inside either (a hand varies them 2x)
LINE_PAIR_GAP = 0.065  # metres between faces: two blocks farther apart are strays, not "the short row" of two
TOUCH_GAP = 0.006  # metres between faces: blocks laid by hand this close are "touching" ("the two that touch")
PAIR_UNIT_MARGIN = 0.006  # metres: two touching neighbours in a line are "a pair" when both gaps beside them are this much wider
PAIR_UNIT_SPREAD = 0.02  # metres: two that do not touch, when both gaps beside them are this much wider (past a hand's jitter)
SPACING_TIE = 0.005  # metres: two structures whose typical face gaps differ by less are spaced alike ("the tight row")
# Towers stacked by hand: a block may sit off the one below by up to a third of a block.
TOWER_OFFSET = 0.4  # centres closer than this many footprint widths (the narrower object's) are one stack
BOARD_FLAT_Z = 0.02  # metres: candidates whose heights differ less than this lie flat, so "top" means far
SPREAD_FLOOR = 0.05  # metres: the least half-spread a scene's direction scores are divided by

# --- "between" --------------------------------------------------------------------------------
BETWEEN_INSIDE = (0.1, 0.9)  # the projection on the segment, as a fraction of its length
BETWEEN_SCALE = 0.25  # distance to the segment, in units of the pair's spacing, where closeness falls to 1/e
BETWEEN_TIE = 0.01  # metres: candidates this close to the best one's distance are as good (ambiguous)
BETWEEN_NEAR = 0.5  # distance over spacing below which an inside object satisfies the relation
BETWEEN_MAX_RATIO = 0.35  # corpus: the target's distance to the segment over the pair's spacing, at most
BETWEEN_MIN_SPACING = 0.07  # metres between the pair's centres: room for something between them
BETWEEN_PLACE_SPACING = 0.12  # for a place: room for the object itself
BETWEEN_RADIUS_DIVISOR = 3  # placement looks no farther from the midpoint than the spacing over this
BETWEEN_MIN_RADIUS = 0.02  # metres: ...but at least this far

# --- free spots (placement) -------------------------------------------------------------------
CLEARANCE = 0.045  # metres between footprints: room for the fingers to let go now and to grasp it again later
# With a hand check (`fits`, world/room.py) a crowded place may also offer spots this tight: the
# grasp planner, not the margin, then says whether the fingers have room.
TIGHT_CLEARANCE = 0.012
BESIDE_SCALES = (1.0, 1.25, 1.5, 1.8)  # "next to": spots at these multiples of the touching distance plus CLEARANCE
FAN_DEGREES = 30.0  # "left of" may also be a little in front or behind when straight left is taken
NEAR_MAX_RADIUS = 0.25  # metres: how far round a point placement looks for a free spot
RING_STEP = 0.02  # metres between the rings it tries
MOVED_TOLERANCE = 0.02  # metres: an object put back within this of where it stood is back where it was
PLACE_CHECK_TOLERANCE = 0.03  # metres: a transcript's `places: {near: [x, y, z]}` holds within this (DESIGN.md)


def coords(obj: SceneObject, user: str, frame: str = "user") -> tuple[float, float]:
    """(leftness, nearness) of `obj` in the user's (or the robot's) frame."""
    return frame_coords(obj.position, frame, user)


def axis_value(obj: SceneObject, direction: str, user: str, frame: str = "user") -> float:
    """How far `obj` lies toward `direction` (left / right / front / back): bigger is more so."""
    left, near = coords(obj, user, frame)
    return {"left": left, "right": -left, "front": near, "back": -near}[direction]


def table_centre(user: str, frame: str = "user") -> tuple[float, float]:
    """The table centre's (leftness, nearness) in `frame`."""
    return frame_coords((*TABLE_CENTRE, 0.0), frame, user)


def offset(user: str, frame: str | None, leftness: float, nearness: float) -> tuple[float, float]:
    """A robot-frame (dx, dy) for (leftness, nearness) offsets in the user's or the robot's frame."""
    if frame == "robot":
        return -nearness, leftness
    return user_to_robot(leftness, nearness, user)


def distance(a: SceneObject, b: SceneObject) -> float:
    """Centre to centre across the table (metres)."""
    return math.dist(a.position[:2], b.position[:2])


def closeness(d: float, decay: float) -> float:
    """exp(-max(0, d) / decay): 1 at touching, 1/e at `decay` metres. Every graded "near" uses it."""
    return math.exp(-max(0.0, d) / decay)


def side_lead(a: SceneObject, b: SceneObject, relation: str, user: str, frame: str = "user") -> float:
    """How far (metres) `a` lies beyond `b` toward `relation`'s side ("left of", ...)."""
    (al, an), (bl, bn) = coords(a, user, frame), coords(b, user, frame)
    dl, dn = SIDE_OF[relation]
    return dl * (al - bl) + dn * (an - bn)


def in_side_cone(lead: float, sideways: float) -> bool:
    """Whether an object `lead` metres toward a side of a landmark and `sideways` metres off that
    side's axis stands in that side's cone (SIDE_CONE): "straight behind it" rather than "behind and left"."""
    return lead > 0.0 and abs(sideways) <= SIDE_CONE * lead


def on_top(a: SceneObject, b: SceneObject, xy_max: float = STACK_XY) -> bool:
    """Whether `a` stands on `b`: centres within `xy_max` across the table and `a` higher; or `b` is
    a bowl and `a` stands in it (a small ball's centre sits as low as the bowl's)."""
    return in_bowl(a, b) or distance(a, b) < xy_max and a.position[2] > b.position[2]


def relation_score(relation: str, a: SceneObject, b: SceneObject, user: str, frame: str = "user") -> float:
    """How well `a` stands in `relation` to landmark `b`, in [0, 1]; above HOLD_SCORE iff it holds.

    next to: closeness of the centres, HOLD_SCORE at NEXT_TO_MAX. Sides: a logistic in the
    lead toward that side (0.5 at level). on / under: closeness across the table, zero when
    the heights are the wrong way round.
    Raises:
        ValueError: for a relation not in RELATIONS.
    """
    if relation == NEXT_TO:
        return closeness(distance(a, b), NEXT_TO_DECAY)
    if relation in SIDE_OF:
        lead = side_lead(a, b, relation, user, frame)
        return 1.0 / (1.0 + math.exp(-max(-50.0, min(50.0, lead / SIDE_DECAY))))
    if relation in (ON, UNDER):
        upper, lower = (a, b) if relation == ON else (b, a)
        if in_bowl(upper, lower):
            return 1.0
        if upper.position[2] <= lower.position[2]:
            return 0.0
        return closeness(distance(a, b), ON_XY_MAX / math.log(1 / HOLD_SCORE))
    raise ValueError(f"unknown relation {relation!r}; expected one of {', '.join(RELATIONS)}")


def relation_holds(relation: str, a: SceneObject, b: SceneObject, user: str, frame: str = "user") -> bool:
    """Whether a person would agree that `a` is `relation` `b`.

    next to: centres closer than NEXT_TO_MAX. Sides: any lead that way. on / under: centres
    within ON_XY_MAX across the table, the right one higher.
    """
    if relation == NEXT_TO:
        return distance(a, b) < NEXT_TO_MAX
    if relation in SIDE_OF:
        return side_lead(a, b, relation, user, frame) > 0.0
    if relation in (ON, UNDER):
        return on_top(a, b, ON_XY_MAX) if relation == ON else on_top(b, a, ON_XY_MAX)
    raise ValueError(f"unknown relation {relation!r}; expected one of {', '.join(RELATIONS)}")


def plain_relation(a: SceneObject, b: SceneObject, user: str) -> str:
    """The relation a describer names for `a` against `b` (user frame): NEXT_TO when the centres
    are plainly close (NEXT_TO_CLOSE), else the side along the larger offset."""
    (al, an), (bl, bn) = coords(a, user), coords(b, user)
    dl, dn = al - bl, an - bn
    if math.hypot(dl, dn) < NEXT_TO_CLOSE:
        return NEXT_TO
    if abs(dl) >= abs(dn):
        return LEFT_OF if dl > 0 else RIGHT_OF
    return IN_FRONT_OF if dn > 0 else BEHIND


def region_margin(obj: SceneObject, region: str, user: str, frame: str = "user") -> float:
    """How far (metres) `obj` is into the table region (left / right / front / back / middle).

    Left means left of the table's centre line; middle, within MIDDLE_HALF_WIDTH of the centre
    both ways. Negative when outside.
    """
    left, near = coords(obj, user, frame)
    c_left, c_near = table_centre(user, frame)
    d_left, d_near = left - c_left, near - c_near
    if region == "middle":
        return MIDDLE_HALF_WIDTH - max(abs(d_left), abs(d_near))
    dl, dn = REGION_DIRECTIONS[region]
    return dl * d_left + dn * d_near


def in_region(obj: SceneObject, region: str, user: str, frame: str = "user") -> bool:
    """Whether `obj` stands in the table region; the yes/no of `region_margin`."""
    return region_margin(obj, region, user, frame) >= 0.0


def table_place(obj: SceneObject, user: str) -> tuple[str, str]:
    """(depth, side) of `obj` on the table as the describer says it: ('front'|'back'|'', 'left'|'right'|'')."""
    left, near = coords(obj, user)
    c_left, c_near = table_centre(user)
    side = "left" if left > c_left + REGION_SAY_MARGIN else "right" if left < c_left - REGION_SAY_MARGIN else ""
    depth = "front" if near > c_near + REGION_SAY_MARGIN else "back" if near < c_near - REGION_SAY_MARGIN else ""
    return depth, side


def clamp_to_reach(x: float, y: float) -> list[float]:
    """A robot-frame [x, y, 0] kept REACH_INSET inside the reach, rounded to the millimetre."""
    return [round(min(max(x, REACH_X[0] + REACH_INSET), REACH_X[1] - REACH_INSET), 3),
            round(min(max(y, REACH_Y[0] + REACH_INSET), REACH_Y[1] - REACH_INSET), 3), 0.0]


def region_point(region: str, user: str, frame: str = "user",
                 spread: tuple[float, float] = REGION_POINT_OFFSET) -> tuple[float, float]:
    """The robot-frame (x, y) of a table region's spot: the centre moved by `spread` that way."""
    dl, dn = REGION_DIRECTIONS.get(region, (0, 0))
    dx, dy = offset(user, frame, dl * spread[0], dn * spread[1])
    return TABLE_CENTRE[0] + dx, TABLE_CENTRE[1] + dy


def beside_points(landmark: SceneObject, relation: str, user: str,
                  distance_m: float = BESIDE_OFFSET) -> list[tuple[float, float]]:
    """Robot-frame points `distance_m` from the landmark: on `relation`'s side, or the four sides for next to."""
    sides = [SIDE_OF[relation]] if relation in SIDE_OF else list(SIDE_OF.values())
    out = []
    for dl, dn in sides:
        dx, dy = user_to_robot(dl * distance_m, dn * distance_m, user)
        out.append((landmark.position[0] + dx, landmark.position[1] + dy))
    return out


MOVE_STEP = 0.06  # metres: one "space" or "block" of a move's distance: a block's length plus a finger's gap


def stepped_point(origin: Sequence[float], direction: str, steps: float, user: str,
                  frame: str = "user") -> tuple[float, float]:
    """Robot-frame (x, y) `steps` MOVE_STEPs from `origin` toward `direction` (left/right/front/back)."""
    dl, dn = REGION_DIRECTIONS.get(direction, (0, 0))
    dx, dy = offset(user, frame, dl * steps * MOVE_STEP, dn * steps * MOVE_STEP)
    return origin[0] + dx, origin[1] + dy


BESIDE_GAP = 0.01  # metres between surfaces where a careful person sets an object beside another (a grounder's point)
CORNER_POINT_OFFSET = (0.30, 0.175)  # (leftness, nearness) off the centre: a table corner's spot, 5 cm inside the reach


def beside_distance(landmark_radius: float, obj_radius: float, gap: float = BESIDE_GAP) -> float:
    """Centre to centre (metres) for an object set `gap` from a landmark's side: touching plus the gap."""
    return landmark_radius + obj_radius + gap


def toward(origin: Sequence[float], leftness: float, nearness: float, metres: float, user: str,
           frame: str = "user") -> tuple[float, float]:
    """Robot-frame (x, y) `metres` from `origin` along the (leftness, nearness) direction in `frame` (normalized)."""
    norm = math.hypot(leftness, nearness) or 1.0
    dx, dy = offset(user, frame, leftness / norm * metres, nearness / norm * metres)
    return origin[0] + dx, origin[1] + dy


def corner_point(depth: str, side: str, user: str, frame: str = "user") -> tuple[float, float]:
    """The robot-frame (x, y) of a table corner's spot: `depth` front/back and `side` left/right (CORNER_POINT_OFFSET)."""
    dl, dn = REGION_DIRECTIONS[side][0], REGION_DIRECTIONS[depth][1]
    dx, dy = offset(user, frame, dl * CORNER_POINT_OFFSET[0], dn * CORNER_POINT_OFFSET[1])
    return TABLE_CENTRE[0] + dx, TABLE_CENTRE[1] + dy


def past_end(end: Sequence[float], before: Sequence[float], steps: float = 1.0) -> tuple[float, float]:
    """Robot-frame (x, y) `steps` MOVE_STEPs past a line's `end`, away from its neighbour `before`."""
    dx, dy = end[0] - before[0], end[1] - before[1]
    norm = math.hypot(dx, dy) or 1.0
    return end[0] + dx / norm * steps * MOVE_STEP, end[1] + dy / norm * steps * MOVE_STEP


def midpoint(points: Sequence[Sequence[float]]) -> tuple[float, float] | None:
    """The midpoint of the two points farthest apart; None for fewer than two."""
    if len(points) < 2:
        return None
    a, b = max(((p, q) for k, p in enumerate(points) for q in points[k + 1:]),
               key=lambda pq: math.dist(pq[0][:2], pq[1][:2]))
    return (a[0] + b[0]) / 2, (a[1] + b[1]) / 2


# --- free spots ---------------------------------------------------------------------------------
def is_free(scene: Scene, obj: SceneObject, xy: tuple[float, float], clearance: float = CLEARANCE) -> bool:
    """Inside the reach (the box and REACH_RADIUS from the base) and `clearance` clear of every
    object except `obj` itself."""
    x, y = xy
    if not (REACH_X[0] <= x <= REACH_X[1] and REACH_Y[0] <= y <= REACH_Y[1]) or math.hypot(x, y) > REACH_RADIUS:
        return False
    return all(math.dist(xy, other.position[:2]) >= obj.radius + other.radius + clearance
               for other in scene.objects if other.id != obj.id)


Fits = Callable[[tuple[float, float]], bool]  # a hand check on a free spot (world/room.py's fits_for)


def _tiers(fits: Fits | Sequence[Fits] | None) -> list[Fits | None]:
    """Hand checks strictest first: spots passing one come before those passing only the next."""
    if fits is None or callable(fits):
        return [fits]
    return list(fits)


def _usable(scene: Scene, obj: SceneObject, xy: tuple[float, float], fits: Fits | None,
            clearance: float = CLEARANCE) -> bool:
    return is_free(scene, obj, xy, clearance) and (fits is None or fits(xy))


def _fanned(direction: tuple[float, float], degrees: float = FAN_DEGREES) -> list[tuple[float, float]]:
    """`direction`, then turned either way by `degrees`: still plainly on that side of the landmark."""
    out = [direction]
    for sign in (1, -1):
        a = math.radians(sign * degrees)
        out.append((direction[0] * math.cos(a) - direction[1] * math.sin(a),
                    direction[0] * math.sin(a) + direction[1] * math.cos(a)))
    return out


# "next to": the four sides first, then the four corners (at the same distance) when the sides are taken.
NEXT_TO_DIRECTIONS = [(1, 0), (-1, 0), (0, 1), (0, -1)] + [(a * math.sqrt(0.5), b * math.sqrt(0.5))
                                                          for a in (1, -1) for b in (1, -1)]


def spots_beside(scene: Scene, obj: SceneObject, landmark: SceneObject, relation: str, user: str,
                 frame: str | None, max_tries: int, fits: Fits | Sequence[Fits] | None = None) -> list[tuple[float, float]]:
    """Free spots for `obj` `relation` (a side or NEXT_TO) `landmark`, nearest first (maybe none).

    Tries BESIDE_SCALES multiples of the touching distance plus CLEARANCE: straight to the
    side and fanned by FAN_DEGREES for a side, the sides then the corners for next to. With a
    hand check `fits` (or several, strictest first), every spot must pass it, and a crowded
    landmark also gets the same spots at TIGHT_CLEARANCE (and, for next to, any such spot
    within NEXT_TO_MAX).
    """
    dirs = _fanned(SIDE_OF[relation]) if relation in SIDE_OF else NEXT_TO_DIRECTIONS
    gap = obj.radius + landmark.radius + CLEARANCE
    spots: list[tuple[float, float]] = []
    checks = _tiers(fits)
    for check in checks:
        for clearance in (CLEARANCE, TIGHT_CLEARANCE) if check is not None else (CLEARANCE,):
            if len(spots) >= max_tries:
                break
            for scale in BESIDE_SCALES:
                for dl, dn in dirs:
                    dx, dy = offset(user, frame, dl * gap * scale, dn * gap * scale)
                    xy = (landmark.position[0] + dx, landmark.position[1] + dy)
                    if relation == NEXT_TO and math.dist(xy, landmark.position[:2]) >= NEXT_TO_PLACE_MAX:
                        continue  # a spot a person would not call "next to" it (relation_holds)
                    if xy not in spots and _usable(scene, obj, xy, check, clearance):
                        spots.append(xy)
            if relation == NEXT_TO and len(spots) < max_tries:  # crowded round it: any free spot still next to it
                ring = spots_near(scene, obj, tuple(landmark.position[:2]), 8 * max_tries, max_radius=NEXT_TO_MAX,
                                  fits=check, clearance=clearance)
                spots += [xy for xy in ring if xy not in spots and math.dist(xy, landmark.position[:2]) < NEXT_TO_PLACE_MAX]
    return spots[:max_tries]


def spots_near(scene: Scene, obj: SceneObject, xy: tuple[float, float], max_tries: int,
               max_radius: float = NEAR_MAX_RADIUS, exact_first: bool = False,
               fits: Fits | Sequence[Fits] | None = None, clearance: float = CLEARANCE,
               tight: bool = False) -> list[tuple[float, float]]:
    """Free spots nearest `xy` on rings RING_STEP apart out to `max_radius` (a deterministic order),
    each passing the hand check `fits` when one is given (several: strictest first, and spots
    that pass only a later one come after).

    `exact_first` offers `xy` itself even when it looks tight. `tight` (with a hand check): when
    too few spots are `clearance` clear, spots TIGHT_CLEARANCE clear that pass the check come
    after them (a crowded table, where the grasp planner, not the margin, says there is room).
    """
    spots = [xy] if exact_first else []
    passes = [(check, clearance) for check in _tiers(fits)]
    if tight and fits is not None and clearance > TIGHT_CLEARANCE:
        passes += [(check, TIGHT_CLEARANCE) for check in _tiers(fits)]
    for check, margin in passes:
        if len(spots) >= max_tries:
            break
        if xy not in spots and _usable(scene, obj, xy, check, margin):
            spots.append(xy)
        for ring in range(1, int(max_radius / RING_STEP) + 1):
            r = ring * RING_STEP
            n = 8 * ring
            for k in range(n):
                a = 2 * math.pi * k / n
                cand = (xy[0] + r * math.cos(a), xy[1] + r * math.sin(a))
                if cand not in spots and _usable(scene, obj, cand, check, margin):
                    spots.append(cand)
                    if len(spots) >= max_tries:
                        return spots
    return spots


BACK_NUDGE = 0.006  # metres: how far "put it back" shifts a spot a hand-set scene had closer than the arm sets one


def nudged_clear(scene: Scene, obj: SceneObject, xy: tuple[float, float], gap: float,
                 max_shift: float = BACK_NUDGE) -> tuple[float, float] | None:
    """`xy` pushed straight away from each neighbour closer than `gap` between footprints (a mug a
    person stood 3 mm from a bottle, where the arm leaves 5 mm), by what each lacks; None when no
    spot within `max_shift` of `xy` is that clear (or it leaves the reach)."""
    x, y = xy
    for _ in range(12):
        push, lacking = [0.0, 0.0], False
        for other in scene.objects:
            if other.id == obj.id or other.position[2] - other.height / 2 > ON_TABLE_Z:
                continue
            dx, dy = x - other.position[0], y - other.position[1]
            d = math.hypot(dx, dy)
            lack = obj.radius + other.radius + gap - d
            if lack > 0:
                lacking = True
                if d > 1e-6:
                    push[0] += dx / d * (lack + 0.0005)
                    push[1] += dy / d * (lack + 0.0005)
        if lacking and math.hypot(*push) < 1e-4:  # pinched between neighbours on opposite sides
            return None
        if not lacking:
            inside = is_free(scene.with_objects(()), obj, (x, y))
            return (x, y) if inside and math.dist((x, y), xy) <= max_shift else None
        x, y = x + push[0], y + push[1]
        if math.dist((x, y), xy) > max_shift:
            return None
    return None


def spots_between(scene: Scene, obj: SceneObject, first: SceneObject, second: SceneObject,
                  max_tries: int, fits: Fits | Sequence[Fits] | None = None) -> list[tuple[float, float]]:
    """Free spots between two objects: their midpoint first, then the nearest around it, no
    farther than their spacing over BETWEEN_RADIUS_DIVISOR (beyond that it is no longer between)."""
    mid = ((first.position[0] + second.position[0]) / 2, (first.position[1] + second.position[1]) / 2)
    radius = max(BETWEEN_MIN_RADIUS, distance(first, second) / BETWEEN_RADIUS_DIVISOR)
    # the gap between two objects is often crowded: spots closer than CLEARANCE that the hand
    # check accepts come after the roomy ones, as everywhere else a spot is searched
    return spots_near(scene, obj, mid, max_tries, max_radius=radius, fits=fits, tight=True)


def spots_in_region(scene: Scene, obj: SceneObject, region: str, user: str, frame: str | None,
                    max_tries: int, fits: Fits | Sequence[Fits] | None = None) -> list[tuple[float, float]]:
    """Free spots in a table region: round the REGION_PLACE_OFFSET spot, within REGION_PLACE_RADIUS."""
    spot = region_point(region, user, frame, REGION_PLACE_OFFSET)
    return spots_near(scene, obj, spot, max_tries, max_radius=REGION_PLACE_RADIUS, fits=fits, tight=True)


__all__ = [
    "TABLE_CENTRE", "REACH_INSET", "MIDDLE_HALF_WIDTH", "REGION_SAY_MARGIN", "REGION_DIRECTIONS",
    "REGION_PLACE_OFFSET", "REGION_PLACE_RADIUS", "REGION_POINT_OFFSET", "ON_TABLE_Z",
    "NEXT_TO", "LEFT_OF", "RIGHT_OF", "IN_FRONT_OF", "BEHIND", "ON", "UNDER", "BETWEEN", "RELATIONS", "SIDE_OF",
    "HOLD_SCORE", "NEXT_TO_MAX", "NEXT_TO_PLACE_MAX", "NEXT_TO_DECAY", "NEXT_TO_CLOSE", "SIDE_DECAY", "SIDE_MIN_LEAD", "SIDE_CONE", "AXIS_MIN",
    "ON_XY_MAX", "STACK_XY", "STACK_XY_CAMERA", "BESIDE_OFFSET", "GAP_DECAY", "PEER_DECAY", "SIDE_PEER_DECAY", "LANDMARK_MAX", "LANDMARK_LEAD",
    "EXTREME_SAY", "EXTREME_SAY_ADCG", "EXTREME_TIE", "DIR_TIE", "MIDDLE_TIE", "CORPUS_LEAD",
    "CORPUS_HEIGHT_LEAD", "CORPUS_NEAREST_LEAD", "CORPUS_CONTAINER_LEAD",
    "LINE_TOLERANCE", "LINK_GAP", "LINE_LINK_GAP", "WIDE_GAP_SLACK", "WIDE_GAP_FACTOR", "LINE_LINK_ANGLE", "LINE_MAX_SKEW", "LINE_SKEW_JITTER", "LINE_EXTEND_ANGLE", "LINE_BREAK_GAP", "LINE_BREAK_FACTOR",
    "LINE_RESIDUAL", "LINE_PAIR_GAP", "PAIR_UNIT_MARGIN", "PAIR_UNIT_SPREAD", "SPACING_TIE", "TOUCH_GAP", "TOWER_OFFSET", "BOARD_FLAT_Z", "SPREAD_FLOOR",
    "BETWEEN_INSIDE", "BETWEEN_SCALE", "BETWEEN_TIE", "BETWEEN_NEAR", "BETWEEN_MAX_RATIO", "BETWEEN_MIN_SPACING",
    "BETWEEN_PLACE_SPACING", "BETWEEN_RADIUS_DIVISOR", "BETWEEN_MIN_RADIUS",
    "CLEARANCE", "TIGHT_CLEARANCE", "Fits", "BESIDE_SCALES", "FAN_DEGREES", "NEAR_MAX_RADIUS", "RING_STEP", "MOVED_TOLERANCE", "PLACE_CHECK_TOLERANCE", "BACK_NUDGE", "nudged_clear",
    "MOVE_STEP", "stepped_point", "past_end", "BESIDE_GAP", "CORNER_POINT_OFFSET", "beside_distance", "toward",
    "corner_point",
    "coords", "axis_value", "table_centre", "offset", "distance", "closeness", "side_lead", "in_side_cone", "on_top", "relation_score",
    "relation_holds", "plain_relation", "region_margin", "in_region", "table_place", "clamp_to_reach",
    "region_point", "beside_points", "midpoint", "is_free", "NEXT_TO_DIRECTIONS", "spots_beside", "spots_near",
    "spots_between", "spots_in_region",
]
