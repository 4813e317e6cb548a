"""NumPy reference of the fused HSV range mask."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .._internal.validate_hsv import check_bounds, check_frame

__all__ = ["hsv_mask"]

_SHIFT = 12
_I = np.arange(1, 256, dtype=np.int64)
# OpenCV's 8-bit division tables: round(255 * 2^12 / v) and round(180 * 2^12 / (6 d)); no quotient is a tie.
SDIV = np.concatenate([[0], (2 * (255 << _SHIFT) + _I) // (2 * _I)]).astype(np.int64)
HDIV = np.concatenate([[0], (2 * (180 << _SHIFT) + 6 * _I) // (12 * _I)]).astype(np.int64)


def hsv_mask(frame: np.ndarray, lower: Sequence[int], upper: Sequence[int]) -> np.ndarray:
    """uint8 (H, W) mask: 255 where the pixel's 8-bit HSV lies in [lower, upper], else 0.

    Equal to ``cv2.inRange(cv2.cvtColor(frame, cv2.COLOR_BGR2HSV), lower, upper)`` bit for bit,
    with OpenCV's integer rule (12-bit fixed point, all arithmetic exact in int64):

    * ``V = max(B, G, R)``, ``d = V - min(B, G, R)``;
    * ``S = (d * SDIV[V] + 2048) >> 12`` with ``SDIV[v] = round(255 * 4096 / v)``, ``SDIV[0] = 0``;
    * ``h' = G - B`` if ``V == R``, else ``B - R + 2 d`` if ``V == G``, else ``R - G + 4 d``;
    * ``H = (h' * HDIV[d] + 2048) >> 12`` (floor shift), plus 180 if negative, with
      ``HDIV[d] = round(180 * 4096 / (6 d))``, ``HDIV[0] = 0``; H is in 0..179.

    Bounds are inclusive. Hue wraps when ``lower[0] > upper[0]``: a pixel is inside when
    ``H >= lower[0] or H <= upper[0]`` (S and V as usual), i.e. the OR of
    ``inRange(hsv, lower, (179, upper[1], upper[2]))`` and ``inRange(hsv, (0, lower[1], lower[2]), upper)``.

    Raises:
        TypeError: frame not a uint8 array, bounds not sequences of ints.
        ValueError: frame not (H, W, 3) or empty; H outside 0..179, S or V outside 0..255,
            lower S > upper S or lower V > upper V (message names the argument).
    """
    f = check_frame("frame", frame)
    lo, hi = check_bounds(lower, upper)
    b, g, r = (f[..., i].astype(np.int64) for i in range(3))
    v = np.maximum(np.maximum(b, g), r)
    d = v - np.minimum(np.minimum(b, g), r)
    s = (d * SDIV[v] + (1 << (_SHIFT - 1))) >> _SHIFT
    hp = np.where(v == r, g - b, np.where(v == g, b - r + 2 * d, r - g + 4 * d))
    h = (hp * HDIV[d] + (1 << (_SHIFT - 1))) >> _SHIFT
    h = np.where(h < 0, h + 180, h)
    if lo[0] <= hi[0]:
        in_h = (h >= lo[0]) & (h <= hi[0])
    else:
        in_h = (h >= lo[0]) | (h <= hi[0])
    inside = in_h & (s >= lo[1]) & (s <= hi[1]) & (v >= lo[2]) & (v <= hi[2])
    return np.where(inside, np.uint8(255), np.uint8(0)).astype(np.uint8)
