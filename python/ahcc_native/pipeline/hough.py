"""Hough circles (``cv2.HoughCircles`` with ``HOUGH_GRADIENT``): our own edges, voting and radii."""

from __future__ import annotations

import math
from typing import NamedTuple, SupportsFloat, cast

import numpy as np

from .. import _core
from .._internal.layout import rows_contiguous
from .._internal.validate import _is_real, check_image, check_int, check_positive_real

__all__ = ["hough_circles", "HoughArgs", "check_hough_args", "MAX_EXTENT"]

#: Largest image side and radius accepted (the C++ fixed-point voting stays inside int32).
MAX_EXTENT = 32767
_MAX_PARAM = 1e9


class HoughArgs(NamedTuple):
    gray: np.ndarray
    dp: float
    min_dist: float
    param1: float
    param2: float
    min_radius: int
    max_radius: int


def check_hough_args(
    gray: object, dp: object, min_dist: object, param1: object, param2: object, min_radius: object, max_radius: object
) -> HoughArgs:
    """The checks that :func:`hough_circles` and its NumPy reference share.

    ``gray`` uint8 (H, W) with H, W <= 32767; ``dp`` a finite real in [1, max(H, W)];
    ``min_dist``, ``param1``, ``param2`` finite reals > 0 (param1/param2 <= 1e9); ``min_radius``
    an int in [0, 32767]; ``max_radius`` an int <= 32767 (<= 0: max(H, W)). A ``dp`` so large that
    OpenCV's radius histogram would have no bin is refused (OpenCV reads out of bounds there).

    Raises:
        TypeError: a wrong type (ndarray, dtype, real, int).
        ValueError: a value out of range; the message names the argument.
    """
    g = check_image("gray", gray, allow_color=False)
    h, w = g.shape
    if h > MAX_EXTENT or w > MAX_EXTENT:
        raise ValueError(f"gray must be at most {MAX_EXTENT} on each side, got shape {g.shape}")
    if not _is_real(dp):
        raise TypeError(f"dp must be a real number, got {type(dp).__name__}")
    dpf = float(cast(SupportsFloat, dp))
    if not math.isfinite(dpf) or dpf < 1.0:
        raise ValueError(f"dp must be a finite number >= 1, got {dpf!r}")
    if dpf > max(h, w):
        raise ValueError(f"dp must be <= max(H, W) = {max(h, w)} (the accumulator would be empty), got {dpf!r}")
    md = check_positive_real("min_dist", min_dist)
    p1 = check_positive_real("param1", param1)
    p2 = check_positive_real("param2", param2)
    for name, v in (("param1", p1), ("param2", p2)):
        if v > _MAX_PARAM:
            raise ValueError(f"{name} must be <= {_MAX_PARAM:g}, got {v!r}")
    lo = check_int("min_radius", min_radius, minimum=0)
    if lo > MAX_EXTENT:
        raise ValueError(f"min_radius must be <= {MAX_EXTENT}, got {lo}")
    hi = check_int("max_radius", max_radius)
    if hi > MAX_EXTENT:
        raise ValueError(f"max_radius must be <= {MAX_EXTENT}, got {hi}")
    # OpenCV's radius histogram size, float32 cvRound((maxR - minR) / dp * 10), from the kernel itself
    if hi >= 0 and _core.pipeline.hough_radius_bins(dpf, lo, hi, h, w) < 1:
        raise ValueError(f"dp = {dpf!r} is too large for the radius range [{lo}, {hi}]: the radius histogram would be empty")
    return HoughArgs(g, dpf, md, p1, p2, lo, hi)


def hough_circles(
    gray: np.ndarray, dp: float, min_dist: float, param1: float, param2: float, min_radius: int = 0, max_radius: int = 0
) -> np.ndarray:
    """Circles as ``cv2.HoughCircles(gray, cv2.HOUGH_GRADIENT, dp, min_dist, param1=param1,
    param2=param2, minRadius=min_radius, maxRadius=max_radius)`` finds them.

    Returns float32 (N, 3) rows ``(x, y, r)``, strongest first; (0, 3) where OpenCV returns None.
    Every stage is ours: the edges (Sobel 3x3 + Canny(max(1, p1 // 2), p1, L1), p1 = round(param1),
    equal to OpenCV's), the voting (10-bit fixed point along both gradient directions, radii min_radius..max_radius),
    the centres (votes > round(param2), local maxima, at ``(i + 0.5) * dp``) and the radius
    estimate (10 histogram bins per dp) are ours and reproduce OpenCV's arithmetic.
    ``max_radius <= 0`` means max(H, W); ``max_radius < 0`` returns centres only with r = 0;
    ``0 < max_radius <= min_radius`` means ``min_radius + 2`` -- all as in OpenCV. Unlike
    OpenCV, ``dp < 1`` and ``min_radius < 0`` are refused rather than clamped.
    Blur first if the image is noisy (OpenCV's advice too).
    """
    a = _plain_args(gray, dp, min_dist, param1, param2, min_radius, max_radius)
    if a is None:  # anything unusual: the full checks (which raise on bad input)
        a = check_hough_args(gray, dp, min_dist, param1, param2, min_radius, max_radius)
    return _core.pipeline.hough_circles(rows_contiguous(a.gray), a.dp, a.min_dist, a.param1, a.param2, a.min_radius, a.max_radius)


_REAL = (float, int)


def _plain_args(
    gray: object, dp: object, min_dist: object, param1: object, param2: object, min_radius: object, max_radius: object
) -> "HoughArgs | None":
    """The common call (a uint8 (H, W) array, plain Python numbers, all in range) checked in a few
    comparisons, or None so that :func:`check_hough_args` decides. Accepts nothing that it refuses:
    a per-patch call costs about 20 us, and the full checks 2-3 us of it."""
    if type(gray) is not np.ndarray or gray.dtype != np.uint8 or gray.ndim != 2:
        return None
    h, w = gray.shape
    if not (0 < h <= MAX_EXTENT and 0 < w <= MAX_EXTENT):
        return None
    if type(dp) not in _REAL or type(min_dist) not in _REAL or type(param1) not in _REAL or type(param2) not in _REAL:
        return None
    if type(min_radius) is not int or type(max_radius) is not int:
        return None
    try:
        dpf, md, p1, p2 = float(dp), float(min_dist), float(param1), float(param2)  # type: ignore[arg-type]
    except OverflowError:
        return None
    lo, hi = min_radius, max_radius
    if not (1.0 <= dpf <= max(h, w) and 0.0 < md < math.inf and 0.0 < p1 <= _MAX_PARAM and 0.0 < p2 <= _MAX_PARAM):
        return None
    if not (0 <= lo <= MAX_EXTENT and -(2**31) <= hi <= MAX_EXTENT) or (hi >= 0 and _core.pipeline.hough_radius_bins(dpf, lo, hi, h, w) < 1):
        return None
    return HoughArgs(gray, dpf, md, p1, p2, lo, hi)
