"""Hough circles (HOUGH_GRADIENT).

STAND-IN, replaced by the native kernel: a throwaway cv2 implementation with the agreed API,
overwritten at merge.
"""

from __future__ import annotations

import cv2
import numpy as np

from ._validate import check_image

__all__ = ["hough_circles"]


def hough_circles(gray: np.ndarray, dp: float, min_dist: float, param1: float, param2: float,
                  min_radius: int, max_radius: int) -> np.ndarray:
    """float32 (N, 3) ``x, y, r`` as ``cv2.HoughCircles(gray, HOUGH_GRADIENT, ...)``."""
    g = check_image("gray", gray, allow_color=False)
    c = cv2.HoughCircles(np.ascontiguousarray(g), cv2.HOUGH_GRADIENT, dp, min_dist, param1=param1, param2=param2,
                         minRadius=min_radius, maxRadius=max_radius)
    if c is None:
        return np.zeros((0, 3), np.float32)
    return np.asarray(c, np.float32).reshape(-1, 3)
