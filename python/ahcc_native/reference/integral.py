"""Integral images: upright sum, squared sum and 45-degree tilted sum (``cv2.integral3``)."""

from __future__ import annotations

from typing import Tuple

import numpy as np

from .._internal.validate import check_image

__all__ = ["integral", "integral_int64", "tilted_integral_int64", "wrap_int32"]


def tilted_integral_int64(gray: np.ndarray) -> np.ndarray:
    """The 45-degree tilted integral, exact, as int64 of shape (H + 1, W + 1).

    Definition (pixels outside the image count as 0)::

        T[Y, X] = sum of I[y, x] over y < Y and |x - (X - 1)| <= Y - 1 - y

    i.e. the triangle whose apex is the pixel (x, y) = (X - 1, Y - 1) and which widens by one
    pixel on each side for every row upwards. ``T[0, :]`` is 0, but column 0 is not: the apex of
    ``T[Y, 0]`` lies in column -1 and its rows y <= Y - 2 reach into the image
    (``T[Y, 0] = sum over y <= Y - 2 of I[y, 0 .. Y - 2 - y]``); likewise ``T[Y, W]`` sums the
    triangle left of the right border.

    Computed by the recurrence (exact, by inclusion-exclusion of the triangles)::

        T[Y, X] = T[Y-1, X-1] + T[Y-1, X+1] - T[Y-2, X] + I[Y-1, X-1] + I[Y-2, X-1]

    with T[-1, .] = T[0, .] = 0 and I = 0 outside the image. The recurrence reaches columns
    X - 1 and X + 1 of the row above, so it runs on columns padded by H on both sides, where the
    same definition holds (triangles there just overlap the image partly or not at all).
    """
    img = np.asarray(gray, dtype=np.int64)
    H, W = img.shape
    pad = H + 1
    # column c of the work arrays is X = c - pad
    ncols = W + 1 + 2 * pad
    Ipad = np.zeros((H, ncols), np.int64)
    # I[y, X - 1] sits in column X + pad, i.e. pixel x sits in column x + 1 + pad
    Ipad[:, pad + 1 : pad + 1 + W] = img
    T = np.zeros((H + 1, ncols), np.int64)
    for Y in range(1, H + 1):
        row = np.zeros(ncols, np.int64)
        row[1:-1] = T[Y - 1, :-2] + T[Y - 1, 2:]
        if Y >= 2:
            row -= T[Y - 2]
            row += Ipad[Y - 2]
        row += Ipad[Y - 1]
        T[Y] = row
    return T[:, pad : pad + W + 1]


def integral_int64(gray: np.ndarray, tilted: bool = False) -> Tuple[np.ndarray, np.ndarray, "np.ndarray | None"]:
    """Exact sum, squared sum and (optionally) tilted integrals as int64, shape (H + 1, W + 1).

    ``S[Y, X] = sum(I[:Y, :X])``, ``Q[Y, X] = sum(I[:Y, :X] ** 2)``; row 0 and column 0 are 0.
    The detector works with these exact values and reproduces OpenCV's int32 storage by wrapping
    the rectangle sums it reads (see ``cascade.py``).
    """
    img = np.asarray(gray, dtype=np.int64)
    H, W = img.shape
    S = np.zeros((H + 1, W + 1), np.int64)
    Q = np.zeros((H + 1, W + 1), np.int64)
    S[1:, 1:] = img.cumsum(axis=0).cumsum(axis=1)
    Q[1:, 1:] = (img * img).cumsum(axis=0).cumsum(axis=1)
    return S, Q, tilted_integral_int64(img) if tilted else None


def integral(gray: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``cv2.integral3(gray)``: (sum int32, sqsum float64, tilted int32), each (H + 1, W + 1).

    Args:
        gray: uint8 (H, W), any strides.

    Returns:
        ``sum[Y, X] = sum(gray[:Y, :X])`` as int32 (wrapping modulo 2**32 like OpenCV's int
        accumulator; only images above 8.4 megapixels can wrap), ``sqsum[Y, X] =
        sum(gray[:Y, :X] ** 2)`` as float64 (exact), and the tilted sum of
        :func:`tilted_integral_int64` as int32 (wrapping likewise).
    """
    check_image("gray", gray, allow_color=False)
    S, Q, T = integral_int64(gray, tilted=True)
    assert T is not None
    return wrap_int32(S), Q.astype(np.float64), wrap_int32(T)


def wrap_int32(a: np.ndarray) -> np.ndarray:
    """Reduce int64 values modulo 2**32 into int32 (two's complement), as a C int accumulator."""
    return (np.asarray(a, np.int64) & 0xFFFFFFFF).astype(np.uint32).view(np.int32)
