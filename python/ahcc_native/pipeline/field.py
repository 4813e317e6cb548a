"""The field mask: where on the image the pitch is, so that the ball search can stay on it."""

from __future__ import annotations

import numbers
from typing import Union

import numpy as np

from .. import _core
from .._internal.layout import rows_contiguous
from .._internal.validate import check_image, check_int
from .color import HsvProfile, get_profile

__all__ = ["field_mask", "field_hull", "DEFAULT_MARGIN", "DEFAULT_MIN_AREA", "DEFAULT_KEEP_FRACTION"]

DEFAULT_MARGIN = 16
DEFAULT_MIN_AREA = 256
DEFAULT_KEEP_FRACTION = 0.2
DEFAULT_OPEN_SIZE = 5
DEFAULT_CLOSE_SIZE = 5


def check_fraction(name: str, value: object) -> float:
    """A real number in [0, 1] (bool excluded)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.floating, np.integer)):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(value)
    if not 0.0 <= v <= 1.0:
        raise ValueError(f"{name} must be in [0, 1], got {v!r}")
    return v


def check_hull_args(margin: object, min_area: object, keep_fraction: object, open_size: object,
                    close_size: object) -> "tuple[int, int, float, int, int]":
    """The field-hull parameters, validated identically for the native and the reference path."""
    m = check_int("margin", margin, minimum=0)
    if m > 1024:
        raise ValueError(f"margin must be <= 1024, got {m}")
    a = check_int("min_area", min_area, minimum=0)
    f = check_fraction("keep_fraction", keep_fraction)
    o = check_int("open_size", open_size, minimum=0)
    c = check_int("close_size", close_size, minimum=0)
    for name, v in (("open_size", o), ("close_size", c)):
        if v > 255:
            raise ValueError(f"{name} must be <= 255, got {v}")
    return m, a, f, o, c


def field_hull(
    green: np.ndarray,
    margin: int = DEFAULT_MARGIN,
    min_area: int = DEFAULT_MIN_AREA,
    keep_fraction: float = DEFAULT_KEEP_FRACTION,
    open_size: int = DEFAULT_OPEN_SIZE,
    close_size: int = DEFAULT_CLOSE_SIZE,
) -> np.ndarray:
    """The region of interest from an already computed field-colour mask (the pipeline's entry).

    Steps: non-zero -> 255; opening then closing with elliptic kernels ``open_size`` / ``close_size``
    (<= 1 skips); 8-connected regions; those with area >= ``max(min_area, keep_fraction * largest)``
    are kept; one convex hull over all their outer contours is filled; the hull is dilated by an
    elliptic kernel of side ``2 * margin + 1`` so that a ball standing on the field edge stays inside.
    No region kept -> all zeros.

    Returns:
        uint8 (H, W), 0 or 255.
    """
    g = check_image("green", green, allow_color=False)
    m, a, f, o, c = check_hull_args(margin, min_area, keep_fraction, open_size, close_size)
    return _core.pipeline.field_hull(rows_contiguous(g), m, a, f, o, c)


def field_mask(
    frame: np.ndarray,
    profile: Union[str, HsvProfile] = "field",
    margin: int = DEFAULT_MARGIN,
    min_area: int = DEFAULT_MIN_AREA,
    keep_fraction: float = DEFAULT_KEEP_FRACTION,
    open_size: int = DEFAULT_OPEN_SIZE,
    close_size: int = DEFAULT_CLOSE_SIZE,
) -> np.ndarray:
    """The field's region of interest of a BGR frame: ``field_hull(hsv_mask(frame, profile))``.

    Args:
        frame: uint8 BGR (H, W, 3).
        profile: an :class:`HsvProfile` or a name in ``PROFILES`` (default ``"field"``, green turf).
        margin, min_area, keep_fraction, open_size, close_size: see :func:`field_hull`.

    Returns:
        uint8 (H, W), 0 or 255.
    """
    img, prof = check_mask_args(frame, profile, margin, min_area, keep_fraction, open_size, close_size)
    return field_hull(prof.mask(img), margin, min_area, keep_fraction, open_size, close_size)


def check_mask_args(frame: object, profile: object, margin: object, min_area: object, keep_fraction: object,
                    open_size: object, close_size: object) -> "tuple[np.ndarray, HsvProfile]":
    """The field-mask checks that :func:`field_mask` and its NumPy reference share: the BGR frame and
    the profile (the hull arguments are checked too, so a bad one fails before any pixel work)."""
    img = check_image("frame", frame)
    if img.ndim != 3:
        raise ValueError(f"frame must have shape (H, W, 3), got {img.shape}")
    prof = get_profile(profile)  # type: ignore[arg-type]
    check_hull_args(margin, min_area, keep_fraction, open_size, close_size)
    return img, prof
