"""Reference for the native ``morph_binary``: flat erosion and dilation, OpenCV's rules.

``dst[y, x] = op(src[y + i - ay, x + j - ax] for every member (i, j) of the kernel)`` with the anchor
``(ax, ay) = (cols // 2, rows // 2)``; ``op`` is ``min`` (erode) or ``max`` (dilate), not reflected for
dilation (as cv2.dilate). Pixels outside the image count as 255 for erosion and 0 for dilation, so
they never change the result: OpenCV's default border for both.
"""

from __future__ import annotations

import numpy as np


def morph_binary(src: np.ndarray, kernel: np.ndarray, dilate: bool) -> np.ndarray:
    """cv2.dilate (``dilate``) or cv2.erode of a uint8 (H, W) image by a uint8 kernel (non-zero = member)."""
    h, w = src.shape
    kh, kw = kernel.shape
    ay, ax = kh // 2, kw // 2
    neutral = 0 if dilate else 255
    padded = np.full((h + kh, w + kw), neutral, np.uint8)
    padded[ay:ay + h, ax:ax + w] = src
    out = np.full((h, w), neutral, np.uint8)
    op = np.maximum if dilate else np.minimum
    for i, j in zip(*np.nonzero(kernel)):
        op(out, padded[i:i + h, j:j + w], out=out)
    return out
