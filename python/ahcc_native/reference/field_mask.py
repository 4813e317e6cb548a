"""Reference field mask: the steps of ``cpp/src/pipeline/field_mask.cpp`` in NumPy, the hull fill by OpenCV's name.

Rules (shared with the native kernel):
  1. ``m = 255 where green != 0``;
  2. opening, then closing, with the elliptic element of :func:`ellipse` (``cv2.getStructuringElement(
     MORPH_ELLIPSE, (k, k))``; k <= 1 skips) and OpenCV's default border (pixels outside never erode or
     dilate): ``reference.morphology.morph_binary``;
  3. 8-connected regions and their areas (``reference.run_labels``); a region is kept when its area >=
     ``max(min_area, keep_fraction * largest)`` (compared as float64);
  4. one convex hull over the kept pixels, filled with 255. The hull of the kept pixels is the hull of
     each row's leftmost and rightmost kept pixel; the hull and its fill are OpenCV's in the native code
     too (``cv2.convexHull``, ``cv2.fillConvexPoly``), so this step is held to OpenCV by name;
  5. dilation by the elliptic element of side ``2 * margin + 1`` (margin 0 skips).
"""

from __future__ import annotations

from typing import Union

import cv2
import numpy as np

from .._internal.validate import check_image
from ..pipeline.color import HsvProfile
from ..pipeline.field import (DEFAULT_CLOSE_SIZE, DEFAULT_KEEP_FRACTION, DEFAULT_MARGIN, DEFAULT_MIN_AREA, DEFAULT_OPEN_SIZE,
                     check_hull_args, check_mask_args)
from .hsv_mask import hsv_mask
from .morphology import morph_binary
from .run_labels import run_labels

__all__ = ["field_mask", "field_hull"]


def ellipse(k: int) -> np.ndarray:
    """OpenCV's k x k elliptic element: with ``r = c = k // 2``, row ``i`` holds columns
    ``max(c - d, 0) .. min(c + d, k - 1)``, ``d = round(c * sqrt((r^2 - (i - r)^2) / r^2))`` (half to even;
    ``d = 0`` when ``r = 0``)."""
    r = c = k // 2
    out = np.zeros((k, k), np.uint8)
    for i in range(k):
        dy = i - r
        if abs(dy) > r:
            continue
        d = int(np.rint(c * np.sqrt((r * r - dy * dy) / (r * r)))) if r else 0
        out[i, max(c - d, 0):min(c + d + 1, k)] = 1
    return out


def field_hull(
    green: np.ndarray,
    margin: int = DEFAULT_MARGIN,
    min_area: int = DEFAULT_MIN_AREA,
    keep_fraction: float = DEFAULT_KEEP_FRACTION,
    open_size: int = DEFAULT_OPEN_SIZE,
    close_size: int = DEFAULT_CLOSE_SIZE,
) -> np.ndarray:
    """See the module docstring; same signature and checks as ``ahcc_native.pipeline.field.field_hull``."""
    g = check_image("green", green, allow_color=False)
    mg, ma, kf, o, c = check_hull_args(margin, min_area, keep_fraction, open_size, close_size)
    m: np.ndarray = np.where(g != 0, 255, 0).astype(np.uint8)
    if o > 1:
        m = morph_binary(morph_binary(m, ellipse(o), False), ellipse(o), True)
    if c > 1:
        m = morph_binary(morph_binary(m, ellipse(c), True), ellipse(c), False)
    out: np.ndarray = np.zeros(g.shape, np.uint8)
    runs, comps = run_labels(m)
    if len(comps) == 0:
        return out
    areas = comps[:, 4].astype(np.float64)
    limit = max(float(ma), kf * float(areas.max()))
    keep = runs[areas[runs[:, 3]] >= limit]
    if len(keep) == 0:
        return out
    pts = []
    for y in np.unique(keep[:, 0]).tolist():
        row = keep[keep[:, 0] == y]
        lo, hi = int(row[:, 1].min()), int(row[:, 2].max())
        pts += [(lo, y)] + ([(hi, y)] if hi != lo else [])
    cv2.fillConvexPoly(out, cv2.convexHull(np.asarray(pts, np.int32)), 255)
    if mg > 0:
        out = morph_binary(out, ellipse(2 * mg + 1), True)
    return out


def field_mask(
    frame: np.ndarray,
    profile: Union[str, HsvProfile] = "field",
    margin: int = DEFAULT_MARGIN,
    min_area: int = DEFAULT_MIN_AREA,
    keep_fraction: float = DEFAULT_KEEP_FRACTION,
    open_size: int = DEFAULT_OPEN_SIZE,
    close_size: int = DEFAULT_CLOSE_SIZE,
) -> np.ndarray:
    """``field_hull(reference.hsv_mask(frame, profile.lower, profile.upper), ...)``."""
    img, prof = check_mask_args(frame, profile, margin, min_area, keep_fraction, open_size, close_size)
    return field_hull(hsv_mask(img, prof.lower, prof.upper), margin, min_area, keep_fraction, open_size, close_size)
