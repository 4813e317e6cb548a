"""Reference for the native ``median_value`` (``color.median_value``): the auto profile's statistic.

V = max(B, G, R) at every 4th row and column starting at (0, 0); the lower median, i.e. element
``(n - 1) // 2`` of the ``n`` sampled values sorted, an int in 0..255.
"""

from __future__ import annotations

import numpy as np

from .._internal.validate_hsv import check_frame


def median_value(frame: np.ndarray) -> int:
    v = np.sort(check_frame("frame", frame)[::4, ::4].max(axis=2).ravel())
    return int(v[(v.size - 1) // 2])
