"""Reference Hough circles. STAND-IN, replaced by the native kernel's NumPy reference at merge."""

from __future__ import annotations

import numpy as np

from ..hough import hough_circles as _stand_in

__all__ = ["hough_circles"]


def hough_circles(gray: np.ndarray, dp: float, min_dist: float, param1: float, param2: float,
                  min_radius: int, max_radius: int) -> np.ndarray:
    """Stand-in: the cv2-based ``ahcc_native.hough.hough_circles``."""
    return _stand_in(gray, dp, min_dist, param1, param2, min_radius, max_radius)
