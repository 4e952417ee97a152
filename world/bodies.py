"""Build a Scene's bodies in a pybullet client: the table, each object (pybullet_data meshes
where one fits, primitives otherwise, sized and coloured from the scene), and the Panda arm.

Every body's origin is the object's centre (`SceneObject.position`), so a pose read back from
pybullet is a scene position. Sizes follow `SceneObject.radius` (footprint: every part of the
object lies within that distance of the centre) and `SceneObject.height`. The mesh URDFs in
pybullet_data carry unit inertias and odd masses (a 10 kg soccer ball), so the meshes they point
to are loaded here with `createMultiBody`, scaled per axis, with real masses.

`client` is a pybullet physics client id (`pybullet.connect(pybullet.DIRECT)`).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import pybullet
import pybullet_data

from world.body_sizes import (  # pybullet-free, so grasp.py needs no pybullet
    BOTTLE_PARTS,
    BOWL_BASE,
    BOWL_WALL,
)
from world.scene import COLOR_RGBA, TABLE_X, TABLE_Y, Scene, SceneObject

DATA = Path(pybullet_data.getDataPath())
TABLE_RGBA = (0.62, 0.6, 0.55, 1.0)  # mid grey-beige: apart from both the white and the black objects
TABLE_THICKNESS = 0.05
FRICTION = 1.0  # lateral friction of objects and table; the gripper's pads get more (world/sim.py)
ARM_URDF = "franka_panda/panda.urdf"

# Mass (kg) of a medium object of each kind; light enough for a friction grasp to hold.
KIND_MASS = {"block": 0.08, "mug": 0.12, "can": 0.12, "bottle": 0.12, "bowl": 0.08,
             "ball": 0.06, "duck": 0.06, "teddy": 0.08, "lego": 0.04}


@dataclass(frozen=True)
class MeshSpec:
    """A pybullet_data mesh and how to stand it up: `up_y` meshes are modelled Y-up."""

    visual: str
    collision: str | None  # None: a box of the mesh's bounds
    up_y: bool


MESHES = {
    "mug": MeshSpec("objects/mug.obj", "objects/mug_col.obj", up_y=False),
    "duck": MeshSpec("duck.obj", "duck_vhacd.obj", up_y=True),
    "teddy": MeshSpec("teddy2_VHACD_CHs.obj", "teddy2_VHACD_CHs.obj", up_y=True),
    "lego": MeshSpec("lego/lego.obj", None, up_y=True),
}

BOWL_SEGMENTS = 12  # createVisualShapeArray crashes past ~16 parts


def client_id(client) -> int:
    """`client` itself, checked to be a physics client id.

    Raises:
        TypeError: `client` is not an int (a BulletClient keeps its id private: pass the id
            from `pybullet.connect` instead).
    """
    if isinstance(client, bool) or not isinstance(client, int):
        raise TypeError(f"a pybullet physics client id (int) is needed, got {type(client).__name__}; "
                        "pass the id pybullet.connect returned")
    return client


@functools.cache
def mesh_bounds(path: str) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """(min, max) corner of the vertices of an .obj file under pybullet_data."""
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    with open(DATA / path) as f:
        for line in f:
            if line.startswith("v "):
                for i, v in enumerate(line.split()[1:4]):
                    lo[i], hi[i] = min(lo[i], float(v)), max(hi[i], float(v))
    return tuple(lo), tuple(hi)


def _upright(spec: MeshSpec):
    """Quaternion turning the mesh Z-up, and the mesh axes that become world (x, y, z)."""
    if spec.up_y:  # +90 deg about x: mesh y -> world z, mesh z -> world -y
        return pybullet.getQuaternionFromEuler((math.pi / 2, 0, 0)), (0, 2, 1)
    return (0.0, 0.0, 0.0, 1.0), (0, 1, 2)


def mesh_fit(kind: str, radius: float, height: float):
    """Per-axis mesh scale, frame offset and orientation that fit `kind`'s mesh to the size.

    The footprint's bounding box is scaled uniformly until its half-diagonal equals `radius`
    (so the whole object lies within the footprint circle) and the height independently.

    Returns:
        (mesh_scale, frame_position, frame_orientation, half_extents): half_extents are the
        world-axis half sizes of the fitted object (x, y, z).
    """
    spec = MESHES[kind]
    lo, hi = mesh_bounds(spec.visual)
    quat, axes = _upright(spec)
    ext = [hi[a] - lo[a] for a in axes]  # world x, y, z extents before scaling
    s_xy = 2 * radius / math.hypot(ext[0], ext[1])
    s_z = height / ext[2]
    scale = [0.0, 0.0, 0.0]
    scale[axes[0]], scale[axes[1]], scale[axes[2]] = s_xy, s_xy, s_z
    centre = [(hi[i] + lo[i]) / 2 * scale[i] for i in range(3)]  # mesh-frame centre after scaling
    rot = pybullet.getMatrixFromQuaternion(quat)
    world_centre = [sum(rot[3 * r + c] * centre[c] for c in range(3)) for r in range(3)]
    frame_pos = [-v for v in world_centre]
    half = (ext[0] * s_xy / 2, ext[1] * s_xy / 2, height / 2)
    return scale, frame_pos, quat, half


def _mesh_shapes(cid: int, obj: SceneObject, rgba):
    spec = MESHES[obj.kind]
    scale, pos, quat, half = mesh_fit(obj.kind, obj.radius, obj.height)
    vis = pybullet.createVisualShape(pybullet.GEOM_MESH, fileName=str(DATA / spec.visual), meshScale=scale,
                                     rgbaColor=rgba, visualFramePosition=pos, visualFrameOrientation=quat,
                                     physicsClientId=cid)
    if spec.collision is None:
        col = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half, physicsClientId=cid)
    else:
        # The hulls' undersides are rounded; a thin flat foot makes the object stand where it is put.
        foot = [half[0] * 0.6, half[1] * 0.6, 0.002]
        col = pybullet.createCollisionShapeArray(
            shapeTypes=[pybullet.GEOM_MESH, pybullet.GEOM_BOX], fileNames=[str(DATA / spec.collision), ""],
            meshScales=[scale, [1, 1, 1]], halfExtents=[[0, 0, 0], foot],
            collisionFramePositions=[pos, [0, 0, -half[2] + foot[2]]],
            collisionFrameOrientations=[quat, [0, 0, 0, 1]], physicsClientId=cid)
    return col, vis


def _cylinders(cid: int, parts, rgba):
    """A compound of vertical cylinders: parts are (radius, z_bottom, z_top) about the centre."""
    kw = dict(shapeTypes=[pybullet.GEOM_CYLINDER] * len(parts), radii=[p[0] for p in parts],
              lengths=[p[2] - p[1] for p in parts], physicsClientId=cid)
    frames = [[0, 0, (p[1] + p[2]) / 2] for p in parts]
    col = pybullet.createCollisionShapeArray(collisionFramePositions=frames, **kw)
    vis = pybullet.createVisualShapeArray(visualFramePositions=frames, rgbaColors=[rgba] * len(parts), **kw)
    return col, vis


def _bowl(cid: int, obj: SceneObject, rgba):
    """A flat base and BOWL_SEGMENTS wall boxes on a circle: a bowl the fingers can take by the rim."""
    r, h, n = obj.radius, obj.height, BOWL_SEGMENTS
    seg_len = 2 * r * math.tan(math.pi / n) + 0.002  # a little overlap closes the corners
    base = BOWL_BASE
    types = [pybullet.GEOM_CYLINDER] + [pybullet.GEOM_BOX] * n
    half = [[0, 0, 0]] + [[BOWL_WALL / 2, seg_len / 2, h / 2 - 0.001]] * n
    frames = [[0, 0, -h / 2 + base / 2]]
    quats = [[0, 0, 0, 1]]
    for i in range(n):
        a = 2 * math.pi * i / n
        rc = r * math.cos(math.pi / n) - BOWL_WALL / 2  # keep the box corners inside the footprint
        frames.append([rc * math.cos(a), rc * math.sin(a), 0.001])  # walls clear the table: the base alone touches it
        quats.append(pybullet.getQuaternionFromEuler((0, 0, a)))
    kw = dict(shapeTypes=types, halfExtents=half, radii=[r * 0.8] + [0] * n, lengths=[base] + [0] * n,
              physicsClientId=cid)
    col = pybullet.createCollisionShapeArray(collisionFramePositions=frames,
                                             collisionFrameOrientations=quats, **kw)
    vis = pybullet.createVisualShapeArray(visualFramePositions=frames, visualFrameOrientations=quats,
                                          rgbaColors=[rgba] * (n + 1), **kw)
    return col, vis


def object_shapes(cid: int, obj: SceneObject):
    """(collision, visual) shape ids for one object, sized and coloured."""
    rgba = COLOR_RGBA[obj.color]
    r, h = obj.radius, obj.height
    if obj.kind in MESHES:
        return _mesh_shapes(cid, obj, rgba)
    if obj.kind == "block":
        half = [r, r, h / 2]
        col = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half, physicsClientId=cid)
        vis = pybullet.createVisualShape(pybullet.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=cid)
        return col, vis
    if obj.kind == "can":
        return _cylinders(cid, [(r, -h / 2, h / 2)], rgba)
    if obj.kind == "bottle":
        return _cylinders(cid, [(f * r, -h / 2 + z0 * h, -h / 2 + z1 * h) for f, z0, z1 in BOTTLE_PARTS], rgba)
    if obj.kind == "bowl":
        return _bowl(cid, obj, rgba)
    if obj.kind == "ball":
        col = pybullet.createCollisionShape(pybullet.GEOM_SPHERE, radius=r, physicsClientId=cid)
        vis = pybullet.createVisualShape(pybullet.GEOM_MESH, fileName=str(DATA / "soccerball.obj"),
                                         meshScale=[2 * r] * 3, rgbaColor=rgba, physicsClientId=cid)
        return col, vis
    raise ValueError(f"object {obj.id}: no body for kind {obj.kind!r}")


def load_object(client, obj: SceneObject) -> int:
    """Create `obj` as a dynamic body at its pose; returns the body id."""
    cid = client_id(client)
    col, vis = object_shapes(cid, obj)
    mass = KIND_MASS[obj.kind] * {"small": 0.6, "medium": 1.0, "large": 1.5}[obj.size]
    body = pybullet.createMultiBody(baseMass=mass, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
                                    basePosition=obj.position,
                                    baseOrientation=pybullet.getQuaternionFromEuler((0, 0, obj.yaw)),
                                    physicsClientId=cid)
    # -1 drops a mesh's own texture (the duck's) so the scene colour shows in renders.
    pybullet.changeVisualShape(body, -1, textureUniqueId=-1, rgbaColor=COLOR_RGBA[obj.color], physicsClientId=cid)
    # Bullet multiplies two bodies' spinning frictions: with the pads' 0.5 this holds a bottle by its
    # neck without it swinging round the fingers' axis.
    pybullet.changeDynamics(body, -1, lateralFriction=FRICTION, spinningFriction=0.05, rollingFriction=0.0005,
                            physicsClientId=cid)
    return body


def load_table(client) -> int:
    """A static box whose top is z = 0 over TABLE_X x TABLE_Y, plus an invisible floor below it."""
    cid = client_id(client)
    half = [(TABLE_X[1] - TABLE_X[0]) / 2, (TABLE_Y[1] - TABLE_Y[0]) / 2, TABLE_THICKNESS / 2]
    centre = [(TABLE_X[1] + TABLE_X[0]) / 2, (TABLE_Y[1] + TABLE_Y[0]) / 2, -TABLE_THICKNESS / 2]
    col = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half, physicsClientId=cid)
    vis = pybullet.createVisualShape(pybullet.GEOM_BOX, halfExtents=half, rgbaColor=TABLE_RGBA, physicsClientId=cid)
    table = pybullet.createMultiBody(0, col, vis, centre, physicsClientId=cid)
    pybullet.changeDynamics(table, -1, lateralFriction=FRICTION, physicsClientId=cid)
    # The floor catches what falls off the table, so a knocked-off object comes to rest.
    floor = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=[3, 3, 0.05], physicsClientId=cid)
    pybullet.createMultiBody(0, floor, -1, [0, 0, -0.8], physicsClientId=cid)
    return table


def load_scene_bodies(client, scene: Scene) -> dict[int, int]:
    """Load every object of `scene`; returns object id -> body id."""
    return {obj.id: load_object(client, obj) for obj in scene.objects}


def load_arm(client) -> int:
    """The Franka Panda at the origin with a fixed base; returns its body id."""
    cid = client_id(client)
    return pybullet.loadURDF(str(DATA / ARM_URDF), [0, 0, 0], useFixedBase=True, physicsClientId=cid)


__all__ = ["load_table", "load_object", "load_scene_bodies", "load_arm", "object_shapes", "mesh_fit",
           "client_id", "TABLE_RGBA", "KIND_MASS"]
