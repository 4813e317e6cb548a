"""Native engine kernels with validated arguments: integral images, exact resize, grey, grouping."""

from __future__ import annotations

from typing import Sequence, Tuple

import numpy as np

from .. import _core
from .._internal.layout import rows_contiguous
from .._internal.validate import check_dsize, check_image, check_int, check_positive_real, check_rects

__all__ = ["integral", "resize_linear_exact", "bgr_to_gray", "group_rectangles", "group_greedy"]


def integral(gray: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(sum, sqsum, tilted)`` of a uint8 (H, W) image, equal to ``cv2.integral3(gray)``.

    Shapes (H+1, W+1); dtypes int32, float64, int32. ``tilted[Y, X]`` sums ``gray[y, x]`` over
    ``y < Y`` and ``|X - 1 - x| <= Y - 1 - y`` (the 45-degree integral).
    """
    g = check_image("gray", gray, allow_color=False)
    s, q, t = _core.engine.integral(rows_contiguous(g))
    return s, q, t


def resize_linear_exact(gray: np.ndarray, dsize: Sequence[int]) -> np.ndarray:
    """``cv2.resize(gray, dsize, interpolation=cv2.INTER_LINEAR_EXACT)`` bit for bit (uint8 grey)."""
    g = check_image("gray", gray, allow_color=False)
    w, h = check_dsize("dsize", dsize)
    return _core.engine.resize_linear_exact(rows_contiguous(g), w, h)


def bgr_to_gray(image: np.ndarray) -> np.ndarray:
    """``cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)`` bit for bit; a grey image is returned as is.

    Not a kernel of ours: it calls Debian's OpenCV (``cv::cvtColor``), as the native pipeline's grey
    conversion does; ``reference.bgr_to_gray`` writes the rule out and the tests hold both to the wheel."""
    img = check_image("image", image)
    if img.ndim == 2:
        return img
    return _core.engine.bgr_to_gray(rows_contiguous(img))


def group_rectangles(rects: object, min_neighbors: int, eps: float = 0.2) -> np.ndarray:
    """Cluster similar rectangles as ``cv2.groupRectangles`` / ``detectMultiScale`` do.

    Returns one averaged rectangle per cluster of more than ``min_neighbors`` members, in the order
    of each cluster's first member; ``min_neighbors == 0`` returns ``rects`` unchanged (as int32).

    Unlike OpenCV, which returns the input for any ``min_neighbors <= 0`` and takes any ``eps``, a
    negative ``min_neighbors`` or an ``eps`` that is not a finite number > 0 raises ValueError.
    """
    r = check_rects("rects", rects)
    mn = check_int("min_neighbors", min_neighbors, minimum=0)
    e = check_positive_real("eps", eps)
    return _core.engine.group_rectangles(np.ascontiguousarray(r), mn, e)


def group_greedy(rects: object, min_neighbors: int, eps: float = 0.2) -> "tuple[np.ndarray, np.ndarray]":
    """The pipeline's greedy grouping: ``(groups int32 (G, 4), member counts int64 (G,))``; see
    ``reference.group_rectangles.group_greedy`` for the rule (OpenCV's similarity, no chains)."""
    r = check_rects("rects", rects)
    mn = check_int("min_neighbors", min_neighbors, minimum=0)
    e = check_positive_real("eps", eps)
    g, c = _core.engine.group_greedy(r, mn, e)
    return g, c
