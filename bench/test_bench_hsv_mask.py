"""hsv_mask against cv2.cvtColor(BGR2HSV) + cv2.inRange on the bundled 640x480 frames.

Target: the native fused pass at least 2x faster than OpenCV's two calls, both single-threaded.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import reference as ref
from benchlib import alternate_medians, record, vga_frames

FRAMES = vga_frames()
LO, HI = (10, 60, 60), (35, 255, 255)  # the indoor profile
FIRST = next(iter(FRAMES.values()))


def cv_mask(frame: np.ndarray) -> np.ndarray:
    return cv2.inRange(cv2.cvtColor(frame, cv2.COLOR_BGR2HSV), LO, HI)


WANT = cv_mask(FIRST)


@pytest.mark.benchmark(group="hsv_mask")
def test_native(benchmark) -> None:
    np.testing.assert_array_equal(benchmark(an.hsv_mask, FIRST, LO, HI), WANT)


@pytest.mark.benchmark(group="hsv_mask")
def test_cv2(benchmark) -> None:
    np.testing.assert_array_equal(benchmark(cv_mask, FIRST), WANT)


@pytest.mark.benchmark(group="hsv_mask")
def test_reference(benchmark) -> None:
    np.testing.assert_array_equal(benchmark.pedantic(ref.hsv_mask, (FIRST, LO, HI), rounds=3), WANT)


@pytest.mark.ratio
def test_speed_ratio_against_opencv() -> None:
    rows = {}
    total = {"native": 0.0, "cv2": 0.0}
    for name, f in FRAMES.items():
        np.testing.assert_array_equal(an.hsv_mask(f, LO, HI), cv_mask(f))
        med = alternate_medians({"native": lambda: an.hsv_mask(f, LO, HI), "cv2": lambda: cv_mask(f)}, rounds=41)
        rows[name] = {"native_ms": round(med["native"] * 1e3, 4), "cv2_ms": round(med["cv2"] * 1e3, 4),
                      "speedup": round(med["cv2"] / med["native"], 2)}
        for k in total:
            total[k] += med[k]
    speedup = total["cv2"] / total["native"]
    record("hsv_mask", {"bounds": [LO, HI], "simd": an.simd_level(), "frames": rows,
                        "speedup_total": round(speedup, 2), "target": 2.0})
    assert speedup >= 2.0, f"hsv_mask is {speedup:.2f}x cv2.cvtColor + cv2.inRange, target 2x"
