"""RGB, depth and segmentation renders of a scene, and region proposals found in them.

Two cameras: `head`, placed like a robot's head camera behind the arm's base looking over
the table (image-left is the robot's left, +y; the bottom of the image is nearest the
robot), and `top`, straight down with the far edge of the table at the top of the image
(image-left again the robot's left). Renders use pybullet's TinyRenderer in one cached
DIRECT client per process, with the bodies of world/bodies.py, so the camera sees what the
simulator holds; the arm is left out unless asked for.

Proposals:
    proposals_rgb(render)   found in the RGB image with OpenCV: pixels unlike the table's
                            colour, split along Canny edges, one box per connected region;
                            then mapped to an object id by overlap with the mask.
    proposals_seg(render)   the "ground-truth proposals": one box per object in the mask.
Each proposal carries a 3-D centroid (robot frame) from the depth image.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import cv2
import numpy as np
import pybullet

from world.bodies import load_arm, load_scene_bodies, load_table
from world.scene import Scene

NEAR_PLANE, FAR_PLANE = 0.05, 3.0


@dataclass(frozen=True)
class CameraSpec:
    """Where a camera sits (robot frame, metres) and how wide it sees."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float]
    fov_deg: float


CAMERAS = {
    # Behind and above the arm's base, like a head camera looking down over the workspace.
    "head": CameraSpec(eye=(0.0, 0.0, 0.52), target=(0.55, 0.0, 0.0), up=(0.0, 0.0, 1.0), fov_deg=55.0),
    # Straight down; `up` = +x puts the far edge of the table at the top of the image.
    "top": CameraSpec(eye=(0.53, 0.0, 0.95), target=(0.53, 0.0, 0.0), up=(1.0, 0.0, 0.0), fov_deg=45.0),
}

# RGB proposals: how unlike the table a pixel must be (Lab distance), and region size limits.
COLOUR_THRESHOLD = 18.0
MIN_AREA_PX = 20
DEPTH_STEP_M = 0.006  # a jump this large between neighbouring pixels separates two surfaces
SPLIT_SOLIDITY = 0.7  # pieces of a region cut at depth steps must be this convex to be kept apart
MIN_OVERLAP = 0.3  # share of a proposal's pixels that must lie on one object to name it


@dataclass(frozen=True)
class Render:
    """One rendered view: images plus the matrices that made them (column-major, as pybullet)."""

    rgb: np.ndarray  # (H, W, 3) uint8
    depth: np.ndarray  # (H, W) float32 metres along the optical axis
    seg: np.ndarray  # (H, W) int32 object id, -1 for table, arm and background
    view_matrix: tuple[float, ...]
    projection_matrix: tuple[float, ...]
    width: int
    height: int
    camera: str


@dataclass(frozen=True)
class Proposal:
    """A region of the image that may hold an object."""

    box: tuple[int, int, int, int]  # (x1, y1, x2, y2) pixels, x2/y2 exclusive
    object_id: int | None  # the object under most of its pixels, None if none covers enough
    centroid: tuple[float, float, float] | None  # robot frame, from depth
    score: float  # how object-like the region is, 0..1
    mask: np.ndarray | None = field(default=None, compare=False, repr=False)  # (H, W) bool pixels


class _Client:
    """A DIRECT pybullet client that holds the last scene's bodies, reloaded only on change."""

    def __init__(self) -> None:
        self.cid = pybullet.connect(pybullet.DIRECT)
        self.key: tuple | None = None
        self.bodies: dict[int, int] = {}
        self.arm: int | None = None

    def show(self, scene: Scene, with_arm: bool) -> dict[int, int]:
        key = (scene.to_json(), with_arm)
        if key != self.key:
            pybullet.resetSimulation(physicsClientId=self.cid)
            load_table(self.cid)
            self.bodies = load_scene_bodies(self.cid, scene)
            self.arm = load_arm(self.cid) if with_arm else None
            self.key = key
        return self.bodies


@functools.cache
def _client() -> _Client:
    return _Client()


def render(scene: Scene, view: str = "head", width: int = 320, height: int = 240, hide_arm: bool = True) -> Render:
    """Render `scene` from the `head` or `top` camera.

    Args:
        scene: what to show; the bodies are built as world/bodies.py builds them for the sim.
        view: "head" or "top".
        width, height: image size in pixels (small keeps the TUI responsive).
        hide_arm: leave the Panda out for a clean view of the table.

    Raises:
        ValueError: an unknown view or an image size outside 16..2048.
    """
    if view not in CAMERAS:
        raise ValueError(f"unknown camera view {view!r}; choose one of {', '.join(CAMERAS)}")
    if not (16 <= width <= 2048 and 16 <= height <= 2048):
        raise ValueError(f"image size {width}x{height} is outside 16..2048 pixels")
    spec = CAMERAS[view]
    client = _client()
    bodies = client.show(scene, with_arm=not hide_arm)
    view_m = pybullet.computeViewMatrix(spec.eye, spec.target, spec.up, physicsClientId=client.cid)
    proj_m = pybullet.computeProjectionMatrixFOV(spec.fov_deg, width / height, NEAR_PLANE, FAR_PLANE,
                                                physicsClientId=client.cid)
    _, _, rgba, depth_buf, seg_raw = pybullet.getCameraImage(
        width, height, view_m, proj_m, renderer=pybullet.ER_TINY_RENDERER, physicsClientId=client.cid)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3].copy()
    buf = np.asarray(depth_buf, dtype=np.float32).reshape(height, width)
    # pybullet's depth buffer is non-linear in [0, 1]; this is its documented inverse.
    depth = (FAR_PLANE * NEAR_PLANE / (FAR_PLANE - (FAR_PLANE - NEAR_PLANE) * buf)).astype(np.float32)
    seg_body = np.asarray(seg_raw, dtype=np.int32).reshape(height, width)
    seg = np.full_like(seg_body, -1)
    for object_id, body in bodies.items():
        seg[seg_body == body] = object_id
    return Render(rgb=rgb, depth=depth, seg=seg, view_matrix=tuple(view_m), projection_matrix=tuple(proj_m),
                  width=width, height=height, camera=view)


def pixels_to_points(r: Render, ys: np.ndarray, xs: np.ndarray) -> np.ndarray:
    """Robot-frame 3-D points (N, 3) of pixels (row ys, column xs) from the depth image."""
    proj = np.asarray(r.projection_matrix, dtype=np.float64).reshape(4, 4).T
    view = np.asarray(r.view_matrix, dtype=np.float64).reshape(4, 4).T
    ndc_x = (2.0 * (xs + 0.5) / r.width) - 1.0
    ndc_y = 1.0 - (2.0 * (ys + 0.5) / r.height)
    z_eye = -r.depth[ys, xs].astype(np.float64)  # camera looks down -z in eye space
    x_eye = -ndc_x * z_eye / proj[0, 0]
    y_eye = -ndc_y * z_eye / proj[1, 1]
    eye_pts = np.stack([x_eye, y_eye, z_eye, np.ones_like(z_eye)], axis=0)  # (4, N)
    world = np.linalg.inv(view) @ eye_pts
    return world[:3].T


def _centroid(r: Render, mask: np.ndarray) -> tuple[float, float, float] | None:
    ys, xs = np.nonzero(mask & (r.depth < FAR_PLANE * 0.99))
    if len(ys) == 0:
        return None
    pts = pixels_to_points(r, ys, xs)
    return tuple(float(v) for v in np.median(pts, axis=0))


def _name(r: Render, mask: np.ndarray) -> int | None:
    """The object under most of `mask`'s pixels, if it covers at least MIN_OVERLAP of them."""
    ids = r.seg[mask]
    ids = ids[ids >= 0]
    if len(ids) == 0:
        return None
    values, counts = np.unique(ids, return_counts=True)
    best = int(np.argmax(counts))
    return int(values[best]) if counts[best] >= MIN_OVERLAP * mask.sum() else None


def _box(mask: np.ndarray) -> tuple[int, int, int, int]:
    x, y, w, h = cv2.boundingRect(mask.astype(np.uint8))
    return int(x), int(y), int(x + w), int(y + h)


def proposals_seg(r: Render) -> list[Proposal]:
    """One proposal per object visible in the segmentation mask, in object-id order."""
    out = []
    for object_id in sorted(int(v) for v in np.unique(r.seg) if v >= 0):
        mask = r.seg == object_id
        if mask.sum() < 4:
            continue
        out.append(Proposal(box=_box(mask), object_id=object_id, centroid=_centroid(r, mask), score=1.0, mask=mask))
    return out


def _foreground(r: Render) -> np.ndarray:
    """Pixels unlike the table (in Lab), cut along colour edges so touching objects part.

    The table's colour is read off the image (its median where depth says table or above),
    so lighting does not matter; depth only rules out the floor and the table's sides.
    """
    ys, xs = np.mgrid[0:r.height, 0:r.width]
    z = pixels_to_points(r, ys.ravel(), xs.ravel())[:, 2].reshape(r.height, r.width)
    on_table = (z > -0.005) & (r.depth < FAR_PLANE * 0.99)
    lab = cv2.cvtColor(r.rgb, cv2.COLOR_RGB2LAB).astype(np.float32)
    if not on_table.any():
        return np.zeros(on_table.shape, bool)
    table_lab = np.median(lab[on_table], axis=0)
    distance = np.linalg.norm(lab - table_lab, axis=2)
    mask = (distance > COLOUR_THRESHOLD) & on_table
    edges = cv2.Canny(cv2.GaussianBlur(r.rgb, (3, 3), 0), 60, 150) > 0
    mask &= ~edges | (distance > 3 * COLOUR_THRESHOLD)  # keep strong interiors, cut on weak rims
    mask = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, np.ones((2, 2), np.uint8))
    return mask.astype(bool)


def _depth_steps(depth: np.ndarray) -> np.ndarray:
    """Pixels where depth jumps between neighbours: the outline of a nearer surface over a farther one."""
    d = depth.astype(np.float32)
    jump = np.zeros(d.shape, bool)
    jump[1:, :] |= np.abs(np.diff(d, axis=0)) > DEPTH_STEP_M
    jump[:, 1:] |= np.abs(np.diff(d, axis=1)) > DEPTH_STEP_M
    return jump


def _solidity(piece: np.ndarray) -> float:
    contours, _ = cv2.findContours(piece.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    hull = cv2.convexHull(np.concatenate(contours))
    return float(piece.sum()) / max(1.0, cv2.contourArea(hull) + 0.5 * cv2.arcLength(hull, True))


def _split_at_steps(part: np.ndarray, steps: np.ndarray) -> list[np.ndarray]:
    """One same-coloured region, or its pieces where it crosses depth steps if every piece is box-like.

    A row or column of same-coloured blocks parts into convex pieces; a teddy's limbs or a
    bowl's rim would part into ragged ones, so those regions stay whole.
    """
    n, comp = cv2.connectedComponents((part & ~steps).astype(np.uint8))
    pieces = [comp == c for c in range(1, n)]
    pieces = [p for p in pieces if p.sum() >= MIN_AREA_PX]
    if len(pieces) < 2 or min(_solidity(p) for p in pieces) < SPLIT_SOLIDITY:
        return [part]
    return pieces


def _split_by_colour(r: Render, mask: np.ndarray) -> np.ndarray:
    """Label image: connected regions of similar hue, so two touching objects of two colours part."""
    hsv = cv2.cvtColor(r.rgb, cv2.COLOR_RGB2HSV)
    hue_bin = (hsv[:, :, 0].astype(np.int32) * 12) // 180  # 12 hue sectors
    grey = hsv[:, :, 1] < 60  # white, black, grey: hue means nothing
    value_bin = np.where(hsv[:, :, 2] < 90, 0, 1)
    key = np.where(grey, 100 + value_bin, hue_bin)
    labels = np.zeros(mask.shape, np.int32)
    steps = _depth_steps(r.depth)
    next_label = 1
    for k in np.unique(key[mask]):
        part = (mask & (key == k)).astype(np.uint8)
        part = cv2.morphologyEx(part, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
        n, comp = cv2.connectedComponents(part & mask.astype(np.uint8))
        for c in range(1, n):
            for piece in _split_at_steps(comp == c, steps):
                labels[piece & (labels == 0)] = next_label
                next_label += 1
    return labels


def proposals_rgb(r: Render) -> list[Proposal]:
    """Regions found in the RGB image with OpenCV, not read off the mask; then named by overlap.

    Small fragments (a highlight, a shadow, a seam) merge into the region they touch or drop.
    """
    labels = _split_by_colour(r, _foreground(r))
    out = []
    for label in range(1, int(labels.max()) + 1):
        mask = labels == label
        area = int(mask.sum())
        if area < MIN_AREA_PX:
            continue
        box = _box(mask)
        box_area = max(1, (box[2] - box[0]) * (box[3] - box[1]))
        out.append(Proposal(box=box, object_id=_name(r, mask), centroid=_centroid(r, mask),
                            score=round(min(1.0, area / box_area), 3), mask=mask))
    return _merge_fragments(r, out)


def _merge_fragments(r: Render, proposals: list[Proposal]) -> list[Proposal]:
    """Join proposals whose boxes mostly overlap (one object split by shading) into one."""
    merged: list[Proposal] = []
    for p in sorted(proposals, key=lambda p: -int(p.mask.sum())):
        for i, q in enumerate(merged):
            if _overlap_of_smaller(p.box, q.box) > 0.6:
                mask = p.mask | q.mask
                merged[i] = Proposal(box=_box(mask), object_id=_name(r, mask), centroid=_centroid(r, mask),
                                     score=q.score, mask=mask)
                break
        else:
            merged.append(p)
    return sorted(merged, key=lambda p: (p.box[0], p.box[1]))


def _overlap_of_smaller(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> float:
    ix = max(0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0, min(a[3], b[3]) - max(a[1], b[1]))
    smaller = min((a[2] - a[0]) * (a[3] - a[1]), (b[2] - b[0]) * (b[3] - b[1]))
    return ix * iy / smaller if smaller > 0 else 0.0


def iou(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> float:
    """Intersection over union of two (x1, y1, x2, y2) boxes."""
    ix = max(0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


def object_boxes(r: Render) -> dict[int, tuple[int, int, int, int]]:
    """The true box of each visible object, from the mask (for IoU scoring)."""
    return {p.object_id: p.box for p in proposals_seg(r)}


__all__ = ["CAMERAS", "CameraSpec", "Render", "Proposal", "render", "proposals_rgb", "proposals_seg",
           "pixels_to_points", "iou", "object_boxes"]
