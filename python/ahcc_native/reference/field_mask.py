"""Reference field mask: the same steps as ``cpp/src/field_mask.cpp`` written with NumPy and cv2.

Rules (shared with the native kernel):
  1. ``m = 255 where green != 0``;
  2. opening, then closing, with ``cv2.getStructuringElement(MORPH_ELLIPSE, (k, k))`` (k <= 1 skips),
     OpenCV's default morphology border (pixels outside never erode or dilate);
  3. 8-connected regions; region areas by counting labels; a region is kept when its area >=
     ``max(min_area, keep_fraction * largest)`` (compared as float64);
  4. every outer contour point of the kept regions (``RETR_EXTERNAL``, ``CHAIN_APPROX_SIMPLE``)
     enters one convex hull, filled with 255 (``fillConvexPoly``);
  5. dilation by an elliptic kernel of side ``2 * margin + 1`` (margin 0 skips).
"""

from __future__ import annotations

from typing import Union

import cv2
import numpy as np

from .._validate import check_image
from ..color import HsvProfile
from ..field import (DEFAULT_CLOSE_SIZE, DEFAULT_KEEP_FRACTION, DEFAULT_MARGIN, DEFAULT_MIN_AREA, DEFAULT_OPEN_SIZE,
                     check_hull_args, check_mask_args)
from .hsv_mask import hsv_mask

__all__ = ["field_mask", "field_hull"]


def _ellipse(k: int) -> np.ndarray:
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k))


def field_hull(
    green: np.ndarray,
    margin: int = DEFAULT_MARGIN,
    min_area: int = DEFAULT_MIN_AREA,
    keep_fraction: float = DEFAULT_KEEP_FRACTION,
    open_size: int = DEFAULT_OPEN_SIZE,
    close_size: int = DEFAULT_CLOSE_SIZE,
) -> np.ndarray:
    """See the module docstring; same signature and checks as ``ahcc_native.field.field_hull``."""
    g = check_image("green", green, allow_color=False)
    mg, ma, kf, o, c = check_hull_args(margin, min_area, keep_fraction, open_size, close_size)
    m: np.ndarray = np.where(g != 0, 255, 0).astype(np.uint8)
    if o > 1:
        m = cv2.morphologyEx(m, cv2.MORPH_OPEN, _ellipse(o))
    if c > 1:
        m = cv2.morphologyEx(m, cv2.MORPH_CLOSE, _ellipse(c))
    out: np.ndarray = np.zeros(g.shape, np.uint8)
    n, labels = cv2.connectedComponents(m, connectivity=8, ltype=cv2.CV_32S)
    areas = np.bincount(labels.ravel(), minlength=n).astype(np.float64)
    areas[0] = 0.0
    if n <= 1:
        return out
    limit = max(float(ma), kf * float(areas.max()))
    keep = (areas >= limit) & (areas > 0)
    if not keep.any():
        return out
    kept = np.where(keep[labels], 255, 0).astype(np.uint8)
    contours, _ = cv2.findContours(kept, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    pts = np.concatenate([np.asarray(k).reshape(-1, 2) for k in contours]).astype(np.int32)
    hull = cv2.convexHull(pts)
    cv2.fillConvexPoly(out, hull, 255)
    if mg > 0:
        out = cv2.dilate(out, _ellipse(2 * mg + 1))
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
