"""Native colour masks with validated arguments: the fused HSV range mask and the learned colour table's mask."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .. import _core
from .._internal.layout import rows_contiguous
from .._internal.validate_hsv import check_bounds, check_frame

__all__ = ["hsv_mask", "colour_lut_mask"]


def hsv_mask(frame: np.ndarray, lower: Sequence[int], upper: Sequence[int]) -> np.ndarray:
    """uint8 (H, W) mask, 255 where the 8-bit HSV of the BGR ``frame`` lies in ``[lower, upper]``.

    Bit for bit ``cv2.inRange(cv2.cvtColor(frame, cv2.COLOR_BGR2HSV), lower, upper)`` (H in
    0..179), computed in one fused pass without an HSV image. When ``lower[0] > upper[0]`` the hue
    range wraps (``H >= lower[0] or H <= upper[0]``). The rule is in
    :func:`ahcc_native.reference.hsv_mask`; the errors are the same.
    """
    f = check_frame("frame", frame)
    lo, hi = check_bounds(lower, upper)
    return _core.pipeline.hsv_mask(rows_contiguous(f), lo, hi)


def colour_lut_mask(frame: np.ndarray, lut: np.ndarray) -> np.ndarray:
    """255 where the pixel's BGR cell (``colour_model.colour_cells``) holds a non-zero entry of ``lut``
    (uint8 (32768,)), else 0."""
    f = check_frame("frame", frame)
    t = np.asarray(lut)
    if t.dtype != np.uint8 or t.shape != (32768,):
        raise ValueError(f"lut must be uint8 of shape (32768,), got {t.dtype} {t.shape}")
    return _core.pipeline.colour_lut_mask(rows_contiguous(f), np.ascontiguousarray(t))
