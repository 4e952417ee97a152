"""The picture of a grounding, as INGRESS draws its figures: the chosen box in red, the other
candidates dashed in blue, on the rendered view (`robochat ground --image FILE.png`).
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from grounders.base import Grounding

SCALE = 2  # the views are small; a larger picture shows the boxes clearly
RED, BLUE = (0, 0, 255), (255, 120, 0)  # BGR


def dashed_rectangle(img: np.ndarray, box: tuple[int, int, int, int], colour, dash: int = 6) -> None:
    """A rectangle of `dash`-pixel strokes with gaps of the same length."""
    x1, y1, x2, y2 = box
    for (ax, ay), (bx, by) in (((x1, y1), (x2, y1)), ((x2, y1), (x2, y2)), ((x2, y2), (x1, y2)), ((x1, y2), (x1, y1))):
        length = max(abs(bx - ax), abs(by - ay))
        for s in range(0, length, 2 * dash):
            e = min(length, s + dash)
            p = (ax + (bx - ax) * s // max(1, length), ay + (by - ay) * s // max(1, length))
            q = (ax + (bx - ax) * e // max(1, length), ay + (by - ay) * e // max(1, length))
            cv2.line(img, p, q, colour, 2)


def draw_grounding(rgb: np.ndarray, proposals, grounding: Grounding, path: str | Path) -> None:
    """Write a PNG of the view with the grounding's boxes. Raises OSError if `path` cannot be written."""
    img = cv2.resize(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), None, fx=SCALE, fy=SCALE, interpolation=cv2.INTER_NEAREST)
    chosen = set(grounding.referents)
    for p in proposals:
        box = tuple(int(v * SCALE) for v in p.box)
        if p.object_id in chosen:
            continue
        if p.object_id in grounding.probabilities:
            dashed_rectangle(img, box, BLUE)
    for p in proposals:
        if p.object_id in chosen:
            x1, y1, x2, y2 = (int(v * SCALE) for v in p.box)
            cv2.rectangle(img, (x1, y1), (x2, y2), RED, 2)
            label = f"{p.object_id}: {grounding.probabilities.get(p.object_id, 0.0):.2f}"
            cv2.putText(img, label, (x1, max(12, y1 - 4)), cv2.FONT_HERSHEY_SIMPLEX, 0.45, RED, 1, cv2.LINE_AA)
    if not cv2.imwrite(str(path), img):
        raise OSError(f"could not write the image {path}; give a writable path ending in .png")


__all__ = ["draw_grounding", "dashed_rectangle"]
