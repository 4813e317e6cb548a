"""Reference HSV mask. STAND-IN, replaced by the native kernel's NumPy reference at merge."""

from __future__ import annotations

from typing import Tuple

import numpy as np

from ..color import hsv_mask as _stand_in

__all__ = ["hsv_mask"]


def hsv_mask(frame: np.ndarray, lower: Tuple[int, int, int], upper: Tuple[int, int, int]) -> np.ndarray:
    """Stand-in: the cv2-based ``ahcc_native.color.hsv_mask``."""
    return _stand_in(frame, lower, upper)
