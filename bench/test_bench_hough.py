"""Hough circles against cv2.HoughCircles (HOUGH_GRADIENT), single-threaded, same patch and parameters.

Target: native time <= cv2 time on ball-crop-sized patches (48..160 px) and on scikit-image coins.
Results are asserted identical to cv2's.
"""

from __future__ import annotations

from typing import Dict, Tuple

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import reference as ref
from benchlib import alternate_medians, record

cv2.setNumThreads(1)


def _patches() -> Dict[str, Tuple[np.ndarray, tuple]]:
    from skimage import data

    coins = data.coins()
    out: Dict[str, Tuple[np.ndarray, tuple]] = {"coins": (coins, (1.0, 20.0, 100.0, 30.0, 10, 60))}
    for s in (48, 96, 160):
        p = cv2.GaussianBlur(np.ascontiguousarray(coins[100 : 100 + s, 100 : 100 + s]), (5, 5), 1.5)
        out[f"patch{s}"] = (p, (1.0, float(s), 100.0, 20.0, s // 8, s // 2))
    return out


PATCHES = _patches()


def _cv2(g: np.ndarray, p: tuple) -> np.ndarray:
    c = cv2.HoughCircles(g, cv2.HOUGH_GRADIENT, p[0], p[1], param1=p[2], param2=p[3], minRadius=p[4], maxRadius=p[5])
    return np.zeros((0, 3), np.float32) if c is None else c[0]


@pytest.mark.parametrize("name", sorted(PATCHES))
@pytest.mark.parametrize("side", ["native", "cv2", "reference"])
def test_hough(benchmark, name: str, side: str) -> None:
    benchmark.group = "hough"
    g, p = PATCHES[name]
    if side == "reference" and name == "coins":
        pytest.skip("reference too slow on coins")
    fn = {"native": lambda: an.hough_circles(g, *p), "cv2": lambda: _cv2(g, p), "reference": lambda: ref.hough_circles(g, *p)}[side]
    got = benchmark(fn)
    np.testing.assert_array_equal(got, _cv2(g, p))


@pytest.mark.ratio
def test_speed_ratio_against_opencv() -> None:
    results = {}
    for name, (g, p) in PATCHES.items():
        np.testing.assert_array_equal(an.hough_circles(g, *p), _cv2(g, p))
        t = alternate_medians({"native": lambda: an.hough_circles(g, *p), "cv2": lambda: _cv2(g, p)}, rounds=31)
        results[name] = {"native_s": t["native"], "cv2_s": t["cv2"], "ratio": t["native"] / t["cv2"], "shape": list(g.shape)}
    record("hough", {"cv2": cv2.__version__, "cases": results})
    slow = {k: v["ratio"] for k, v in results.items() if v["ratio"] > 1.0}
    assert not slow, f"native slower than cv2.HoughCircles: {slow}"
