"""Scene model: `SceneObject`, `Scene`, and the scene JSON v1 format (load, save, validate).

Frame (robot frame): robot base at the origin, x forward (metres), y to the robot's left,
z up, table top at z = 0. `position` is the object's centre.

Errors:
    SceneError            any scene that cannot be used; the message names the file,
                          the object and the field.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from world.body_sizes import BOWL_BASE, BOWL_WALL
from world.files import read_limited

KINDS = ("block", "mug", "can", "bottle", "bowl", "ball", "duck", "teddy", "lego")
COLORS = ("red", "green", "blue", "yellow", "orange", "purple", "white", "black", "brown", "pink")
SIZES = ("small", "medium", "large")
SIZE_RANK = {size: rank for rank, size in enumerate(SIZES)}  # small < medium < large
USER_POSITIONS = ("front", "behind", "left", "right")

# RGBA for rendering; kept here so the sim, the camera and the map agree.
COLOR_RGBA = {
    "red": (0.85, 0.1, 0.1, 1.0),
    "green": (0.1, 0.7, 0.2, 1.0),
    "blue": (0.1, 0.25, 0.9, 1.0),
    "yellow": (0.95, 0.85, 0.1, 1.0),
    "orange": (1.0, 0.5, 0.05, 1.0),
    "purple": (0.55, 0.15, 0.75, 1.0),
    "white": (0.95, 0.95, 0.95, 1.0),
    "black": (0.08, 0.08, 0.08, 1.0),
    "brown": (0.5, 0.3, 0.1, 1.0),
    "pink": (1.0, 0.5, 0.75, 1.0),
}

# Footprint radius and height (metres) of a medium object of each kind; small and large
# scale these. A small block is a 0.04 m cube, medium 0.05, large 0.06 (the design).
KIND_DIMENSIONS = {
    "block": (0.025, 0.05),
    "mug": (0.045, 0.09),
    "can": (0.03, 0.11),
    "bottle": (0.032, 0.20),
    "bowl": (0.07, 0.06),
    "ball": (0.03, 0.06),  # a large ball (7.2 cm) still fits the 8 cm gripper
    "duck": (0.045, 0.07),
    "teddy": (0.06, 0.12),
    "lego": (0.025, 0.03),
}
SIZE_SCALE = {"small": 0.8, "medium": 1.0, "large": 1.2}

TABLE_X = (0.2, 0.9)  # extent of the table top in the robot frame
TABLE_Y = (-0.5, 0.5)
REACH_X = (0.3, 0.75)  # where the arm picks and places reliably
REACH_Y = (-0.35, 0.35)
REACH_RADIUS = 0.78  # and within this distance of the base axis: the box's far corners are past the Panda's reach
# How far past the reach limits the sim still works: a valid scene may put an object exactly on
# a limit, and after settling in physics it sits a fraction of a millimetre past it.
REACH_SLACK = 0.002
MAX_SCENE_BYTES = 5_000_000  # 200 objects take about 30 kB; anything far larger is not a scene
# Rows, columns, groups and towers name at most this many members in all: 200 objects, each in a
# few structures, stay far below it, and the grounder builds a symbol for every one.
MAX_STRUCTURE_MEMBERS = 4000
MIN_GAP = 0.005  # the air the arm leaves between an object it places and its neighbours
# Scenes people write: surfaces may meet (a row of touching cubes), and footprints may cut into
# each other by this much (hand-measured positions) before the loader calls it interpenetration.
TOUCH_TOLERANCE = 0.002
SETTLE_REPORT = 0.005  # the loader reports an object it moved further than this while settling it


class SceneError(ValueError):
    """A scene file or object that cannot be used, with a message naming what and where."""


@dataclass(frozen=True)
class SceneObject:
    """One object on the table. `position` is its centre in the robot frame (metres)."""

    id: int
    kind: str
    color: str
    position: tuple[float, float, float]
    size: str = "medium"
    yaw: float = 0.0
    label: str | None = None

    @property
    def radius(self) -> float:
        return KIND_DIMENSIONS[self.kind][0] * SIZE_SCALE[self.size]

    @property
    def height(self) -> float:
        return KIND_DIMENSIONS[self.kind][1] * SIZE_SCALE[self.size]

    def describe(self) -> str:
        """'small red block': the words a person would use."""
        return f"{self.size} {self.color} {self.kind}"

    def moved(self, position: tuple[float, float, float], yaw: float | None = None) -> SceneObject:
        return replace(self, position=tuple(float(v) for v in position), yaw=self.yaw if yaw is None else yaw)


@dataclass(frozen=True)
class Scene:
    """A table of objects, where the user stands, and the structures a generator built.

    `structures` maps a structure type (row, column, tower, group) to lists of ids in
    order (a row left to right as the user sees it, a column near to far, a tower bottom
    to top). Hand-written scenes may leave it empty.
    """

    objects: tuple[SceneObject, ...]
    user: str = "front"
    structures: dict[str, list[list[int]]] = field(default_factory=dict)
    name: str = ""
    # What the loader noticed and fixed or could not fix (settled heights, out of reach): said to
    # the person at load, never written to the file.
    notes: tuple[str, ...] = field(default=(), compare=False)

    def by_id(self, object_id: int) -> SceneObject:
        for obj in self.objects:
            if obj.id == object_id:
                return obj
        raise KeyError(f"no object {object_id} in the scene")

    @property
    def ids(self) -> list[int]:
        return [o.id for o in self.objects]

    def with_user(self, user: str) -> Scene:
        if user not in USER_POSITIONS:
            raise SceneError(f"unknown user position {user!r}; choose one of {', '.join(USER_POSITIONS)}")
        return replace(self, user=user)

    def with_objects(self, objects: list[SceneObject] | tuple[SceneObject, ...]) -> Scene:
        return replace(self, objects=tuple(objects))

    def to_dict(self) -> dict[str, Any]:
        objs = []
        for o in self.objects:
            d = {"id": o.id, "kind": o.kind, "color": o.color, "size": o.size,
                 "position": list(o.position)}  # full precision: a recorded scene replays exactly
            if o.yaw:
                d["yaw"] = o.yaw
            if o.label is not None:
                d["label"] = o.label
            objs.append(d)
        out: dict[str, Any] = {"version": 1, "user": self.user, "objects": objs}
        if self.structures:
            out["structures"] = self.structures
        return out

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=1)

    def save(self, path: str | Path) -> None:
        Path(path).write_text(self.to_json() + "\n")


_OBJECT_KEYS = {"id", "kind", "color", "size", "position", "yaw", "label"}
_SCENE_KEYS = {"version", "user", "objects", "structures", "name"}


def _finite_number(value: Any) -> bool:
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:  # an int past float's range (1e309 written out as digits) is no position
        return False


def _parse_object(raw: Any, where: str, index: int) -> SceneObject:
    if not isinstance(raw, dict):
        raise SceneError(f"{where}: objects[{index}] must be an object, got {type(raw).__name__}")
    ident = raw.get("id", f"#{index}")
    here = f"{where}: object {ident}"
    unknown = sorted(set(raw) - _OBJECT_KEYS)
    if unknown:
        raise SceneError(f"{here}: unknown field(s) {', '.join(map(repr, unknown))}; known: {', '.join(sorted(_OBJECT_KEYS))}")
    for key in ("id", "kind", "color", "position"):
        if key not in raw:
            raise SceneError(f"{here}: missing field {key!r}")
    if not isinstance(raw["id"], int) or isinstance(raw["id"], bool) or not 0 <= raw["id"] < 10**6:
        raise SceneError(f"{here}: field 'id' must be a whole number 0..999999, got {raw['id']!r}")
    if raw["kind"] not in KINDS:
        raise SceneError(f"{here}: unknown kind {raw['kind']!r} in field 'kind'; known kinds: {', '.join(KINDS)}")
    if raw["color"] not in COLORS:
        raise SceneError(f"{here}: unknown colour {raw['color']!r} in field 'color'; known colours: {', '.join(COLORS)}")
    size = raw.get("size", "medium")
    if size not in SIZES:
        raise SceneError(f"{here}: unknown size {size!r} in field 'size'; known sizes: {', '.join(SIZES)}")
    pos = raw["position"]
    if not (isinstance(pos, list) and len(pos) in (2, 3) and all(_finite_number(v) for v in pos)):
        raise SceneError(f"{here}: field 'position' must be [x, y] or [x, y, z], finite numbers in metres, "
                         f"got {pos!r}")
    yaw = raw.get("yaw", 0.0)
    if not _finite_number(yaw) or abs(yaw) > 100:
        raise SceneError(f"{here}: field 'yaw' must be a finite angle in radians, got {yaw!r}")
    label = raw.get("label")
    if label is not None and (not isinstance(label, str) or len(label) > 40):
        raise SceneError(f"{here}: field 'label' must be text of at most 40 characters, got {label!r}")
    if len(pos) == 3 and not -0.01 <= pos[2] <= 1.0:
        raise SceneError(f"{here}: field 'position' has z {pos[2]}; the table top is z = 0 (or leave z out: "
                         "the object is put on the table or on what is below it)")
    # A missing z is NaN until settle_heights puts the object on whatever is below it.
    xyz = (float(pos[0]), float(pos[1]), float(pos[2]) if len(pos) == 3 else math.nan)
    return SceneObject(id=raw["id"], kind=raw["kind"], color=raw["color"], size=size,
                       position=xyz, yaw=float(yaw), label=label)


def footprints_cut(a: SceneObject, b: SceneObject) -> bool:
    """True when the footprints of `a` and `b` interpenetrate by more than TOUCH_TOLERANCE.

    Touching (surfaces that meet) is fine; so is a hand-measured position a millimetre or two in.
    """
    return math.dist(a.position[:2], b.position[:2]) < a.radius + b.radius - TOUCH_TOLERANCE


def fits_in_bowl(o: SceneObject, bowl: SceneObject) -> bool:
    """True when `o`'s footprint lies inside `bowl`'s walls (a ball dropped there lands on its floor)."""
    return (bowl.kind == "bowl" and o.id != bowl.id
            and math.dist(o.position[:2], bowl.position[:2]) + o.radius <= bowl.radius - BOWL_WALL + TOUCH_TOLERANCE)


def in_bowl(o: SceneObject, bowl: SceneObject) -> bool:
    """True when `o` stands inside `bowl`: within its walls, its bottom between the bowl's floor and rim."""
    floor, rim = bowl.position[2] - bowl.height / 2, bowl.position[2] + bowl.height / 2
    return fits_in_bowl(o, bowl) and floor - 0.005 < o.position[2] - o.height / 2 < rim


def settle_heights(objects: tuple[SceneObject, ...], where: str) -> tuple[tuple[SceneObject, ...], list[str]]:
    """Put each object at rest on the table or on the objects below it, as people expect a loader to.

    Objects are settled lowest first (by the bottom the z they were given puts them at; a missing
    z counts as the table, and ties keep the file's order, so `[x, y]` blocks listed bottom to top
    make a tower, and a ball listed after its bowl goes in it). An
    object whose footprint cuts into one settled before it rests on the highest such one when it
    was given no z or its bottom was given above the other's middle; otherwise both stay where
    they are and check_layout refuses the interpenetration. An object that fits inside a bowl's
    walls and was given no z, or a bottom below the bowl's rim, rests on the bowl's floor (a ball in
    a bowl). A z within 0.1 mm of its resting height is kept as written (recorded scenes stay bit-identical).

    Returns:
        The settled objects in the file's order, and one note per object moved by more than
        SETTLE_REPORT from the z it was given.
    """
    def bottom(o: SceneObject) -> float:
        return 0.0 if math.isnan(o.position[2]) else max(0.0, o.position[2] - o.height / 2)

    order = sorted(range(len(objects)), key=lambda i: (bottom(objects[i]), i))
    settled: dict[int, SceneObject] = {}
    notes = []
    for i in order:
        o = objects[i]
        given = o.position[2]
        # (the height it would rest at, how, on what): the floor of a bowl it was dropped into (no z,
        # or its bottom below the rim), else the tops of the objects it cuts into from above
        inside = [s for s in settled.values() if fits_in_bowl(o, s)
                  and (math.isnan(given) or given - o.height / 2 < s.position[2] + s.height / 2)]
        supports = [(s.position[2] - s.height / 2 + BOWL_BASE, "in", s) for s in inside]
        supports += [(s.position[2] + s.height / 2, "on", s) for s in settled.values() if footprints_cut(s, o)
                     and s not in inside and (math.isnan(given) or given - o.height / 2 > s.position[2])]
        top = max(supports, key=lambda t: t[0], default=None)
        rest = (top[0] if top else 0.0) + o.height / 2
        z = given if not math.isnan(given) and abs(given - rest) <= 1e-4 else rest
        if not math.isnan(given) and abs(given - rest) > SETTLE_REPORT + 1e-9:
            on = f"{top[1]} object {top[2].id}" if top else "on the table"
            notes.append(f"{where}: object {o.id}: z {given:g} moved to {rest:.3f} to rest {on}")
        settled[i] = replace(o, position=(o.position[0], o.position[1], z))
    return tuple(settled[i] for i in range(len(objects))), notes


def check_layout(objects: tuple[SceneObject, ...], where: str) -> None:
    """Raise SceneError for an object off the table or interpenetrating another.

    Objects resting on another (a tower) share a footprint when their heights stack, and a bowl
    shares its footprint with what stands in it; touching objects are legal (see footprints_cut).
    """
    for o in objects:
        x, y, z = o.position
        r = o.radius
        if not (TABLE_X[0] <= x <= TABLE_X[1] and TABLE_Y[0] <= y <= TABLE_Y[1]):
            raise SceneError(f"{where}: object {o.id}: field 'position' {list(o.position)} is off the table "
                             f"(x {TABLE_X[0]}..{TABLE_X[1]}, y {TABLE_Y[0]}..{TABLE_Y[1]})")
        if not (TABLE_X[0] + r <= x <= TABLE_X[1] - r and TABLE_Y[0] + r <= y <= TABLE_Y[1] - r):
            raise SceneError(f"{where}: object {o.id}: field 'position' {list(o.position)} hangs over the table's "
                             f"edge (its footprint is {r:.3f} m round; the table is x {TABLE_X[0]}..{TABLE_X[1]}, "
                             f"y {TABLE_Y[0]}..{TABLE_Y[1]})")
    for i, a in enumerate(objects):
        for b in objects[i + 1:]:
            if not footprints_cut(a, b) or in_bowl(a, b) or in_bowl(b, a):
                continue
            lo, hi = sorted((a, b), key=lambda o: o.position[2])
            stacked = hi.position[2] - lo.position[2] >= 0.5 * (lo.height + hi.height) - 0.01
            if not stacked:
                d = math.dist(a.position[:2], b.position[:2])
                raise SceneError(f"{where}: object {a.id} overlaps object {b.id} (centres {d:.3f} m apart, "
                                 f"need {a.radius + b.radius - TOUCH_TOLERANCE:.3f}); field 'position'")


def reach_notes(objects: tuple[SceneObject, ...], where: str) -> list[str]:
    """One note per object the arm cannot reach (it stays on the table, but picks of it will be refused)."""
    notes = []
    for o in objects:
        x, y, _ = o.position
        inside = (REACH_X[0] <= x <= REACH_X[1] and REACH_Y[0] <= y <= REACH_Y[1]
                  and math.hypot(x, y) <= REACH_RADIUS)
        if not inside:
            notes.append(f"{where}: object {o.id} ({o.describe()}) at [{x:g}, {y:g}] is out of the arm's reach "
                         f"(x {REACH_X[0]}..{REACH_X[1]}, y {REACH_Y[0]}..{REACH_Y[1]}); it cannot be picked")
    return notes


def _structures(structures: Any, ids: set[int], where: str) -> dict[str, list[list[int]]]:
    """`structures` checked: a type -> lists of existing ids, at most MAX_STRUCTURE_MEMBERS in all.

    The bound is counted while walking, so a 440k-row list (or a YAML alias bomb of one) stops at
    the first member past it instead of being checked, stored and searched in full."""
    shape = f"{where}: field 'structures' must map a type to lists of existing object ids"
    if not isinstance(structures, dict):
        raise SceneError(shape)
    n_members = 0
    for groups in structures.values():
        if not isinstance(groups, list):
            raise SceneError(shape)
        for group in groups:
            if not isinstance(group, list):
                raise SceneError(shape)
            n_members += max(1, len(group))  # an empty group still costs a symbol
            if n_members > MAX_STRUCTURE_MEMBERS:
                raise SceneError(f"{where}: field 'structures' has over {MAX_STRUCTURE_MEMBERS} members in all; "
                                 f"a table of at most 200 objects holds no more (each object in a few structures)")
            if not all(isinstance(i, int) and not isinstance(i, bool) and i in ids for i in group):
                raise SceneError(shape)
    return structures


def scene_from_dict(data: Any, where: str = "<scene>") -> Scene:
    """Build and validate a Scene from parsed JSON. Raises SceneError naming `where`."""
    if not isinstance(data, dict):
        raise SceneError(f"{where}: a scene must be a JSON object with 'version' and 'objects', got {type(data).__name__}")
    if "objects" not in data and "version" not in data:
        # Another program's JSON: its key names are its business, not something to echo back.
        raise SceneError(f"{where}: this JSON is not a robochat scene (it has no 'version' or 'objects' field); "
                         "a scene looks like {\"version\": 1, \"objects\": [...]}")
    unknown = sorted(set(data) - _SCENE_KEYS)
    if unknown:
        raise SceneError(f"{where}: unknown field(s) {', '.join(map(repr, unknown))}; known: {', '.join(sorted(_SCENE_KEYS))}")
    version = data.get("version", 1)
    if isinstance(version, bool) or version != 1:  # True == 1 in Python; a YAML-ish `true` is no version
        raise SceneError(f"{where}: field 'version' is {data.get('version')!r}; this robochat reads version 1")
    user = data.get("user", "front")
    if user not in USER_POSITIONS:
        raise SceneError(f"{where}: field 'user' is {user!r}; choose one of {', '.join(USER_POSITIONS)}")
    raw_objects = data.get("objects")
    if not isinstance(raw_objects, list):
        raise SceneError(f"{where}: field 'objects' must be a list of objects")
    if len(raw_objects) > 200:
        raise SceneError(f"{where}: field 'objects' has {len(raw_objects)} objects; at most 200 fit a table")
    objects = tuple(_parse_object(raw, where, i) for i, raw in enumerate(raw_objects))
    seen: set[int] = set()
    for o in objects:
        if o.id in seen:
            raise SceneError(f"{where}: duplicate id {o.id} in field 'id'; every object needs its own id")
        seen.add(o.id)
    objects, notes = settle_heights(objects, where)
    check_layout(objects, where)
    notes += reach_notes(objects, where)
    structures = _structures(data.get("structures", {}), seen, where)
    name = data.get("name", "")
    if not isinstance(name, str):
        raise SceneError(f"{where}: field 'name' must be text")
    return Scene(objects=objects, user=user, structures=structures, name=name, notes=tuple(notes))


def load_scene(path: str | Path) -> Scene:
    """Read and validate a scene JSON file. Raises SceneError (never a traceback) for a bad file."""
    path = Path(path)
    try:
        text = read_limited(path, MAX_SCENE_BYTES, "scene file")
    except FileNotFoundError:
        raise SceneError(f"{path}: no such scene file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(f"{path}: cannot read the scene file: {exc}") from None
    except ValueError as exc:
        raise SceneError(str(exc)) from None
    try:
        data = json.loads(text, parse_constant=float)  # NaN, Infinity: refused by name as non-finite
    except (json.JSONDecodeError, RecursionError) as exc:
        raise SceneError(f"{path}: bad JSON: {getattr(exc, 'msg', exc)} (line {getattr(exc, 'lineno', '?')})") from None
    except ValueError as exc:  # Python refuses to read an integer of more than 4300 digits
        raise SceneError(f"{path}: bad JSON: {str(exc).split(':')[0].lower()}; a number has at most "
                         "4300 digits (positions are metres, ids 0..999999)") from None
    scene = scene_from_dict(data, str(path))
    return replace(scene, name=scene.name or path.stem)


__all__ = ["KINDS", "COLORS", "SIZES", "SIZE_RANK", "USER_POSITIONS", "COLOR_RGBA", "KIND_DIMENSIONS", "SIZE_SCALE",
           "REACH_X", "REACH_Y", "REACH_RADIUS", "REACH_SLACK", "TABLE_X", "TABLE_Y", "SceneError", "SceneObject", "Scene", "scene_from_dict",
           "load_scene", "check_layout", "settle_heights", "footprints_cut", "fits_in_bowl", "in_bowl", "reach_notes", "TOUCH_TOLERANCE", "read_limited", "MAX_SCENE_BYTES",
           "MAX_STRUCTURE_MEMBERS"]
