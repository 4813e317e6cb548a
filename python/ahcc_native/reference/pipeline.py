"""Reference AHCC pipeline: ``ahcc_native.pipeline.Detector``'s data flow on the NumPy reference kernels.

The stage logic is shared (``ahcc_native.pipeline``); only the kernels differ: the reference
cascade (NumPy), ``reference.hsv_mask``, ``reference.field_mask.field_hull``, ``reference.hough_circles``,
``reference.bgr_to_gray``, ``reference.group_rectangles``, ``reference.resize_linear_exact``,
``reference.candidates``, ``reference.hough.circle_support``, ``reference.run_labels`` and
``reference.median_value``: NumPy throughout, except the field hull's fill, which is OpenCV's in the
native code too (see ``reference.field_mask``). The tests hold the native detector to
this one exactly.
"""

from __future__ import annotations

from typing import Any, List

import numpy as np

from ..pipeline import Detection, Detector as _Detector, Kernels
from .candidates import band_boxes, candidate_bands
from .cascade import CascadeClassifier
from .colour_lut import colour_lut_mask
from .field_mask import field_hull
from .group_rectangles import group_greedy, group_rectangles
from .hough import circle_support, hough_circles
from .hsv_mask import hsv_mask
from .median_value import median_value
from .resize import bgr_to_gray, resize_linear_exact
from .run_labels import run_labels

__all__ = ["Detector", "detect", "reference_kernels"]


def reference_kernels() -> Kernels:
    return Kernels(CascadeClassifier, hsv_mask, field_hull, hough_circles, bgr_to_gray, group_rectangles,
                   resize_linear_exact, candidate_bands, band_boxes, colour_lut_mask, group_greedy, circle_support,
                   run_labels, median_value)


class Detector(_Detector):
    """Same arguments and results as ``ahcc_native.Detector``, reference kernels underneath."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs["_kernels"] = reference_kernels()
        super().__init__(*args, **kwargs)


def detect(frame: np.ndarray, **options: Any) -> List[Detection]:
    out: List[Detection] = Detector(**options).detect(frame)
    return out
