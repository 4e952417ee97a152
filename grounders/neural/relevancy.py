"""Relevancy clustering (INGRESS section 4.2): which regions are worth keeping.

    points_i = (normalise(-CEL_i), normalise(METEOR_i))      # both in [0, 1], 1 is best
    K-means, K = 2, over the points (OpenCV, seeded)
    relevant = the cluster holding the point nearest (1, 1)
    keep at most `cap` of it, nearest (1, 1) first; never empty

Edge cases: one region is relevant by itself; when every point is the same (all
regions equally good) K-means has nothing to split and all are kept, up to the cap.
"""

from __future__ import annotations

import cv2
import numpy as np

CAP = 5  # INGRESS keeps at most five candidates for the second stage
SEED = 0


def normalise(values: np.ndarray, higher_is_better: bool = True) -> np.ndarray:
    """Min-max to [0, 1] with 1 the best; all-equal values map to 1."""
    v = np.asarray(values, dtype=np.float64)
    if not higher_is_better:
        v = -v
    span = v.max() - v.min() if len(v) else 0.0
    if span < 1e-9:
        return np.ones_like(v)
    return (v - v.min()) / span


def relevant(ce_loss: np.ndarray, meteor: np.ndarray, cap: int = CAP, seed: int = SEED) -> list[int]:
    """Indices of the relevant regions, best (nearest (1, 1)) first.

    Args:
        ce_loss: (N,) average cross-entropy of the expression per region (lower is better).
        meteor: (N,) METEOR of each region's caption against the expression (higher is better).
        cap: most candidates returned.
        seed: OpenCV's RNG seed, so the same scores always give the same clusters.

    Returns:
        A non-empty list for N >= 1, an empty one for N = 0.
    """
    n = len(ce_loss)
    if n == 0:
        return []
    points = np.stack([normalise(ce_loss, higher_is_better=False), normalise(meteor)], axis=1)  # (N, 2)
    distance = np.linalg.norm(points - 1.0, axis=1)
    order = [int(i) for i in np.argsort(distance, kind="stable")]
    if n == 1 or np.ptp(points, axis=0).max() < 1e-9:
        return order[:cap]
    cv2.setRNGSeed(seed)
    criteria = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 50, 1e-4)
    _, labels, _ = cv2.kmeans(points.astype(np.float32), 2, None, criteria, 4, cv2.KMEANS_PP_CENTERS)
    labels = labels.ravel()
    best_label = labels[order[0]]
    return [i for i in order if labels[i] == best_label][:cap]


__all__ = ["CAP", "normalise", "relevant"]
