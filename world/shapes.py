"""What a neighbour occupies, for the hand model: its footprint circle, its collision mesh's convex
parts, how far it reaches from its axis above a given height (a teddy's head, a bottle's neck) and
toward a given direction (a block's square). Pure geometry, cached per kind and size."""

from __future__ import annotations

import functools
import math

import numpy as np

from world.body_sizes import BOTTLE_PARTS
from world.scene import SceneObject


def footprint_radius(obj: SceneObject) -> float:
    """Radius of a circle around the centre that holds the whole footprint (a block's corners too)."""
    return footprint_radius_of(obj.kind, obj.radius)



@functools.cache
def _mesh_parts(kind: str, radius: float, height: float) -> tuple[np.ndarray, ...]:
    """Convex parts of `kind`'s collision mesh as vertex arrays in the object frame (metres)."""
    from world.bodies import DATA, MESHES, mesh_fit  # pybullet only where a mesh is read

    spec = MESHES[kind]
    scale, frame_pos, quat, half = mesh_fit(kind, radius, height)
    if spec.collision is None:  # a box
        hx, hy, hz = half
        return (np.array([[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]),)
    parts, current = [], []
    with open(DATA / spec.collision) as f:
        for line in f:
            if line.startswith("o ") and current:
                parts.append(current)
                current = []
            elif line.startswith("v "):
                current.append([float(v) for v in line.split()[1:4]])
    parts.append(current)
    rot = np.array(_matrix(quat))
    return tuple((np.array(p) * scale) @ rot.T + np.array(frame_pos) for p in parts if p)


def _matrix(quat) -> list[list[float]]:
    x, y, z, w = quat
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def mesh_extent(obj: SceneObject, axis: float, z_from: float) -> tuple[float, float]:
    """(lo, hi) of a mesh object along object-frame direction `axis`, over the parts reaching above `z_from`
    (object frame, centre at 0): what must pass between the fingers as they come down."""
    return _extent(obj.kind, obj.radius, obj.height, axis, z_from)


@functools.lru_cache(maxsize=4096)  # a spot search asks the same few axes of the same objects many times
def _extent(kind: str, radius: float, height: float, axis: float, z_from: float) -> tuple[float, float]:
    d = np.array([math.cos(axis), math.sin(axis), 0.0])
    lo, hi = math.inf, -math.inf
    for part in _mesh_parts(kind, radius, height):
        if part[:, 2].max() > z_from:
            proj = part @ d
            lo, hi = min(lo, float(proj.min())), max(hi, float(proj.max()))
    return lo, hi


@functools.lru_cache(maxsize=8192)
def _radius_above(kind: str, radius: float, height: float, level_mm: int) -> float:
    """How far from its axis an object reaches at or above `level_mm` millimetres over its centre:
    the exact cross-section of its collision parts there (each part's hull cut by that plane), or a
    bottle's neck and shoulder. A teddy's head or a duck's is much narrower than its footprint,
    so a wrist that passes high over it need not keep clear of the whole footprint circle."""
    level = level_mm / 1000.0
    if kind == "bottle":
        return max((f * radius for f, _, z1 in BOTTLE_PARTS if (z1 - 0.5) * height > level), default=0.0)
    from world.bodies import MESHES

    if kind not in MESHES:
        return radius * math.sqrt(2) if kind == "block" else radius
    best = 0.0
    for part in _mesh_parts(kind, radius, height):
        z = part[:, 2]
        above, below = part[z >= level], part[z < level]
        if not len(above):
            continue
        points = [above[:, :2]]
        if len(below):  # where the hull's edges between the two sides cross the plane
            t = ((level - below[:, 2])[:, None] / (above[:, 2][None, :] - below[:, 2][:, None]))[..., None]
            points.append((below[:, None, :2] + t * (above[None, :, :2] - below[:, None, :2])).reshape(-1, 2))
        best = max(best, float(max(np.hypot(p[:, 0], p[:, 1]).max() for p in points)))
    return min(best, footprint_radius_of(kind, radius))


def footprint_radius_of(kind: str, radius: float) -> float:
    return radius * math.sqrt(2) if kind == "block" else radius


def reach_above(obj: SceneObject, centre_z: float, level: float) -> float:
    """`_radius_above` for `obj` standing with its centre at `centre_z`, at world height `level`."""
    return _radius_above(obj.kind, obj.radius, obj.height, int(math.floor((level - centre_z) * 1000)))


_TURN_STEPS = 64  # directions a mesh neighbour's reach is tabled for


def reach_toward(obj: SceneObject, pos, yaw: float, level: float, direction: float) -> float:
    """How far `obj` (centre at `pos`, turned `yaw`) reaches from its axis toward world angle
    `direction`, over its parts that rise above world height `level`: a block's square, a mesh's
    convex parts (never more than `reach_above`), a round object's radius there."""
    if obj.kind == "block":
        a = direction - yaw
        return obj.radius * (abs(math.cos(a)) + abs(math.sin(a)))
    around = reach_above(obj, pos[2], level)
    from world.bodies import MESHES

    if obj.kind not in MESHES:
        return around
    step = 2 * math.pi / _TURN_STEPS
    k = math.floor((direction - yaw) / step)
    z_from = round(level - pos[2], 3)
    far = max(_extent(obj.kind, obj.radius, obj.height, (i % _TURN_STEPS) * step, z_from)[1] for i in (k, k + 1))
    # the two tabled directions either side bound it within r (1 - cos(step / 2)), under 0.1 mm
    return min(around, far + 0.0005)



__all__ = ["footprint_radius", "footprint_radius_of", "mesh_extent", "reach_above", "reach_toward"]
