"""Argument checks shared by the native wrappers and the NumPy references.

Both paths call these so that they accept and refuse exactly the same inputs with the same
messages. The rules:

* a wrong *type* (not an ndarray, a dtype other than uint8, a float where an int is needed,
  ``bool`` for a number) raises :class:`TypeError`;
* a wrong *value* (ndim, shape, empty array, out-of-range number) raises :class:`ValueError`;
* every message starts with the argument's name.

Nothing is converted or copied here: a strided view stays a view, and a wrapper that needs
C-contiguous memory makes that copy itself.
"""

from __future__ import annotations

import math
import numbers
from typing import Optional, Sequence, SupportsFloat, SupportsInt, Tuple, cast

import numpy as np

__all__ = [
    "check_image",
    "check_mask",
    "check_size",
    "check_dsize",
    "check_scale_factor",
    "check_int",
    "check_positive_real",
    "check_rects",
]

_INT32_MIN = -(2**31)
_INT32_MAX = 2**31 - 1


def _is_int(value: object) -> bool:
    if type(value) is int:  # the common case, without the slower abstract-class checks
        return True
    return isinstance(value, (numbers.Integral, np.integer)) and not isinstance(value, (bool, np.bool_))


def _is_real(value: object) -> bool:
    t = type(value)
    if t is float or t is int:
        return True
    return not isinstance(value, (bool, np.bool_)) and isinstance(value, (numbers.Real, np.floating, np.integer))


def check_image(name: str, arr: object, allow_color: bool = True) -> np.ndarray:
    """An 8-bit image: uint8 (H, W), or (H, W, 3) BGR when ``allow_color``; H, W >= 1.

    Raises:
        TypeError: not a numpy array, or dtype is not uint8.
        ValueError: wrong ndim or channel count, or an empty array.
    """
    if not isinstance(arr, np.ndarray):
        raise TypeError(f"{name} must be a numpy.ndarray, got {type(arr).__name__}")
    if arr.dtype != np.uint8:
        raise TypeError(f"{name} must have dtype uint8, got {arr.dtype}")
    if allow_color:
        if not (arr.ndim == 2 or (arr.ndim == 3 and arr.shape[2] == 3)):
            raise ValueError(f"{name} must have shape (H, W) or (H, W, 3), got {arr.shape}")
    elif arr.ndim != 2:
        raise ValueError(f"{name} must have shape (H, W), got {arr.shape}")
    if arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ValueError(f"{name} must not be empty, got shape {arr.shape}")
    return arr


def check_mask(name: str, mask: object, shape: Sequence[int]) -> Optional[np.ndarray]:
    """``None``, or a uint8 (H, W) array whose shape equals ``shape[:2]`` (the image's).

    Raises:
        TypeError: not None and not a uint8 numpy array.
        ValueError: not 2-D, or another height/width than the image.
    """
    if mask is None:
        return None
    if not isinstance(mask, np.ndarray):
        raise TypeError(f"{name} must be None or a numpy.ndarray, got {type(mask).__name__}")
    if mask.dtype != np.uint8:
        raise TypeError(f"{name} must have dtype uint8, got {mask.dtype}")
    hw = tuple(int(v) for v in shape[:2])
    if mask.ndim != 2 or tuple(mask.shape) != hw:
        raise ValueError(f"{name} must have shape {hw} (the image's height and width), got {mask.shape}")
    return mask


def check_size(name: str, value: object) -> Tuple[int, int]:
    """A ``(width, height)`` pair of non-negative ints (0 means "no limit" where documented).

    Raises:
        TypeError: not a sequence of two ints.
        ValueError: a negative or too large component.
    """
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise TypeError(f"{name} must be a (width, height) pair of ints, got {type(value).__name__}")
    items = list(value)
    if len(items) != 2:
        raise ValueError(f"{name} must be a (width, height) pair, got {len(items)} values")
    if not all(_is_int(v) for v in items):
        raise TypeError(f"{name} must be a (width, height) pair of ints, got {tuple(items)!r}")
    w, h = int(items[0]), int(items[1])
    if w < 0 or h < 0:
        raise ValueError(f"{name} must not be negative, got ({w}, {h})")
    if w > _INT32_MAX or h > _INT32_MAX:
        raise ValueError(f"{name} must fit in int32, got ({w}, {h})")
    return w, h


def check_dsize(name: str, value: object) -> Tuple[int, int]:
    """An output size ``(width, height)``: ints >= 1 with at most 2**31 - 1 pixels (OpenCV's limit:
    its area is an int); a larger one would be a MemoryError, or an out-of-memory kill, not an image."""
    w, h = check_size(name, value)
    if w < 1 or h < 1:
        raise ValueError(f"{name} must be positive, got ({w}, {h})")
    if w * h > _INT32_MAX:
        raise ValueError(f"{name} must have at most 2**31 - 1 pixels, got ({w}, {h})")
    return w, h


def check_scale_factor(name: str, value: object) -> float:
    """A finite real number > 1.

    Raises:
        TypeError: not a real number (bool included).
        ValueError: not finite, or <= 1.
    """
    if not _is_real(value):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(cast(SupportsFloat, value))
    if not math.isfinite(v) or v <= 1.0:
        raise ValueError(f"{name} must be a finite number > 1, got {v!r}")
    return v


def check_positive_real(name: str, value: object) -> float:
    """A finite real number > 0.

    Raises:
        TypeError: not a real number (bool included).
        ValueError: not finite, or <= 0.
    """
    if not _is_real(value):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(cast(SupportsFloat, value))
    if not math.isfinite(v) or v <= 0.0:
        raise ValueError(f"{name} must be a finite number > 0, got {v!r}")
    return v


def check_int(name: str, value: object, minimum: Optional[int] = None) -> int:
    """An int (numpy integers included, bool excluded) that fits int32, optionally >= ``minimum``.

    Raises:
        TypeError: not an int.
        ValueError: below ``minimum`` or outside int32.
    """
    if not _is_int(value):
        raise TypeError(f"{name} must be an int, got {type(value).__name__}")
    v = int(cast(SupportsInt, value))
    if minimum is not None and v < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {v}")
    if not _INT32_MIN <= v <= _INT32_MAX:
        raise ValueError(f"{name} must fit in int32, got {v}")
    return v


def check_rects(name: str, rects: object) -> np.ndarray:
    """Rectangles ``(x, y, w, h)`` as an int32 (N, 4) array (a new array; N may be 0).

    Accepts any integer array-like of shape (N, 4); an empty sequence means N = 0.

    Raises:
        TypeError: a non-integer dtype.
        ValueError: another shape, or values outside int32.
    """
    arr = np.asarray(rects)
    if arr.size == 0:
        if arr.ndim == 2 and arr.shape[1] not in (0, 4):
            raise ValueError(f"{name} must have shape (N, 4), got {arr.shape}")
        return np.zeros((0, 4), np.int32)
    if arr.dtype == np.bool_ or not np.issubdtype(arr.dtype, np.integer):
        raise TypeError(f"{name} must hold integers, got dtype {arr.dtype}")
    if arr.ndim != 2 or arr.shape[1] != 4:
        raise ValueError(f"{name} must have shape (N, 4), got {arr.shape}")
    if arr.min() < _INT32_MIN or arr.max() > _INT32_MAX:
        raise ValueError(f"{name} values must fit in int32")
    return arr.astype(np.int32)
