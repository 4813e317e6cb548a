"""Argument checks of the HSV mask, shared by the native wrapper and the NumPy reference."""

from __future__ import annotations

from typing import Tuple

import numpy as np

from .validate import _is_int, check_image

__all__ = ["check_frame", "check_bounds"]

Bound = Tuple[int, int, int]


def check_frame(name: str, frame: object) -> np.ndarray:
    """A uint8 BGR (H, W, 3) array, H, W >= 1 (TypeError for the type/dtype, ValueError for the shape)."""
    arr = check_image(name, frame)
    if arr.ndim != 3:
        raise ValueError(f"{name} must have shape (H, W, 3), got {arr.shape}")
    return arr


def _bound(name: str, value: object) -> Bound:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or not hasattr(value, "__iter__"):
        raise ValueError(f"{name} must be a sequence of 3 ints (H, S, V), got {value!r}")
    items = list(value)
    if len(items) != 3 or not all(_is_int(v) for v in items):
        raise ValueError(f"{name} must be a sequence of 3 ints (H, S, V), got {value!r}")
    h, s, v = (int(x) for x in items)
    if not 0 <= h <= 179:
        raise ValueError(f"{name} H must be in 0..179, got {h}")
    if not (0 <= s <= 255 and 0 <= v <= 255):
        raise ValueError(f"{name} S and V must be in 0..255, got ({s}, {v})")
    return h, s, v


def check_bounds(lower: object, upper: object) -> Tuple[Bound, Bound]:
    """``(lower, upper)`` as int triples; lower H may exceed upper H (the hue range wraps)."""
    lo = _bound("lower", lower)
    hi = _bound("upper", upper)
    if lo[1] > hi[1]:
        raise ValueError(f"lower S must not exceed upper S, got lower={lo}, upper={hi}")
    if lo[2] > hi[2]:
        raise ValueError(f"lower V must not exceed upper V, got lower={lo}, upper={hi}")
    return lo, hi
