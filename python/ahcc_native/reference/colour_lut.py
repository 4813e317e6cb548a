"""Reference for the native ``colour_lut_mask``: 255 where the pixel's BGR cell
``(b >> 3) * 1024 + (g >> 3) * 32 + (r >> 3)`` holds a non-zero entry of ``lut``, else 0."""

from __future__ import annotations

import numpy as np


def colour_lut_mask(frame: np.ndarray, lut: np.ndarray) -> np.ndarray:
    b = frame.astype(np.int64) >> 3
    cells = (b[..., 0] << 10) | (b[..., 1] << 5) | b[..., 2]
    out: np.ndarray = np.where(np.asarray(lut)[cells] != 0, 255, 0).astype(np.uint8)
    return out
