"""What the depth image says about each region: its size in metres and where it stands.

A 32x32 crop loses scale, and a box's pixel size depends on how far the object is from
the camera, so "the medium block" and "the small block" look alike to the CNN. The head
camera renders depth (world/camera.py), so every region also gets

    [dx, dy, dz, cx, cy, cz]    extent and median position of its pixels, robot frame

(dx the extent away from the camera, dy across, dz upward; scaled to about unit range).
The region encoder appends these to the normalised box. The relations the expressions
speak of (left of, behind, on top of) are defined on the same depth centroids.

The whole-image context (R-LSTM's "the leftmost cup") gets the same six slots filled with
where the referred region stands among its look-alikes (Yu et al. 2016's visual
comparison; INGRESS's whole-image context alone cannot see which cup is leftmost):

    [left margin, right margin, back margin, front margin, n_peers / 5, 1]
    left margin = cy - max(peer cy), ...   (positive: clear of every peer on that side)

At grounding the look-alikes are the other stage-1 candidates (they match the
self-referential words); in training, the regions of the kind (and colour, if named).
"""

from __future__ import annotations

import numpy as np

GEOM_DIM = 6
CENTROID_DIM = 3  # the last three slots: where the region stands (S-LSTM does not see them)
_SCALE = np.full(6, 10.0, np.float32)  # decimetres: a 3 cm offset is 0.3
_OFFSET = np.array([0.0, 0.0, 0.0, 0.55, 0.0, 0.0], np.float32)  # the head camera looks at x = 0.55 m
_MAX_PIXELS = 600  # points per region: percentiles need no more, and it keeps encoding fast
MARGIN_SCALE = 10.0
MARGIN_CLIP = 3.0


def region_geometry(render, proposals) -> np.ndarray:
    """(N, GEOM_DIM) float32 scaled [dx, dy, dz, cx, cy, cz] per world.camera Proposal.

    Zeros where a proposal has no mask or its mask sees nothing but background.
    """
    from world.camera import FAR_PLANE, pixels_to_points

    out = np.zeros((len(proposals), GEOM_DIM), np.float32)
    rows, ys_all, xs_all = [], [], []
    for i, p in enumerate(proposals):
        if p.mask is None:
            continue
        x1, y1, x2, y2 = p.box  # the mask lies inside its box: look there only
        ys, xs = np.nonzero(p.mask[y1:y2, x1:x2] & (render.depth[y1:y2, x1:x2] < FAR_PLANE * 0.99))
        ys, xs = ys + y1, xs + x1
        if len(ys) > _MAX_PIXELS:  # an even subsample keeps the result deterministic
            step = -(-len(ys) // _MAX_PIXELS)
            ys, xs = ys[::step], xs[::step]
        if len(ys):
            rows.append((i, len(ys)))
            ys_all.append(ys)
            xs_all.append(xs)
    if not rows:
        return out
    pts = pixels_to_points(render, np.concatenate(ys_all), np.concatenate(xs_all))  # one projection for all
    start = 0
    for i, n in rows:
        low, mid, high = np.percentile(pts[start:start + n], [5, 50, 95], axis=0)
        out[i] = (np.concatenate([high - low, mid]).astype(np.float32) - _OFFSET) * _SCALE
        start += n
    return out


def centroids(geometry: np.ndarray) -> np.ndarray:
    """(N, 3) robot-frame centroids (metres) back from `region_geometry` rows."""
    return geometry[:, 3:6] / _SCALE[3:6] + _OFFSET[3:6]


def peer_layout(centroid: np.ndarray, peers: np.ndarray) -> np.ndarray:
    """The whole-image slots for a region at `centroid` (3,) among `peers` (K, 3) look-alikes."""
    if len(peers) == 0:
        return np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0], np.float32)
    cx, cy = float(centroid[0]), float(centroid[1])
    margins = np.array([cy - peers[:, 1].max(), peers[:, 1].min() - cy,
                        cx - peers[:, 0].max(), peers[:, 0].min() - cx], np.float32)
    margins = np.clip(margins * MARGIN_SCALE, -MARGIN_CLIP, MARGIN_CLIP)
    return np.concatenate([margins, [min(len(peers), 5) / 5.0, 1.0]]).astype(np.float32)


__all__ = ["GEOM_DIM", "CENTROID_DIM", "region_geometry", "centroids", "peer_layout"]
