"""Native exact bilinear resize and grey conversion == OpenCV == the NumPy reference."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import reference as ref
from support import photos, to_gray


def cv_resize(src: np.ndarray, dsize) -> np.ndarray:
    return cv2.resize(np.ascontiguousarray(src), tuple(dsize), interpolation=cv2.INTER_LINEAR_EXACT)


@pytest.mark.parametrize("level", ["scalar", "best"])
def test_pyramid_of_a_real_frame(level: str) -> None:
    g = to_gray(photos()["soccer_posneg/1.jpg"])
    best = an.simd_level()
    try:
        if level == "scalar":
            an.set_simd_level("scalar")
        f = 1.0
        while 24 * f <= 480:
            s = np.float32(f)
            dsize = (int(np.rint(np.float32(640) / s)), int(np.rint(np.float32(480) / s)))
            np.testing.assert_array_equal(an.resize_linear_exact(g, dsize), cv_resize(g, dsize), err_msg=str(dsize))
            f *= 1.1
    finally:
        an.set_simd_level(best)


def test_random_sizes_up_and_down() -> None:
    rng = np.random.default_rng(3)
    for _ in range(60):
        h, w = (int(v) for v in rng.integers(1, 90, 2))
        src = rng.integers(0, 256, (h, w), dtype=np.uint8)
        dsize = tuple(int(v) for v in rng.integers(1, 180, 2))
        got = an.resize_linear_exact(src, dsize)
        np.testing.assert_array_equal(got, cv_resize(src, dsize))
        np.testing.assert_array_equal(got, ref.resize_linear_exact(src, dsize))


def test_views() -> None:
    g = to_gray(photos()["astronaut"])
    for view in (g[::3, ::2], g[10:200, 33:301], g[::-1, ::-1]):
        np.testing.assert_array_equal(an.resize_linear_exact(view, (77, 51)), cv_resize(view, (77, 51)))


def test_gray_conversion() -> None:
    rng = np.random.default_rng(0)
    for bgr in (photos()["astronaut"], rng.integers(0, 256, (37, 53, 3), dtype=np.uint8), photos()["coffee"][::2, 1::3]):
        np.testing.assert_array_equal(an.bgr_to_gray(bgr), cv2.cvtColor(np.ascontiguousarray(bgr), cv2.COLOR_BGR2GRAY))
        np.testing.assert_array_equal(an.bgr_to_gray(bgr), ref.bgr_to_gray(bgr))


def test_bad_input() -> None:
    g = np.zeros((5, 5), np.uint8)
    with pytest.raises(ValueError, match="dsize"):
        an.resize_linear_exact(g, (0, 3))
    with pytest.raises(TypeError, match="dsize"):
        an.resize_linear_exact(g, (2.5, 3))
    with pytest.raises(TypeError, match="gray"):
        an.resize_linear_exact(g.astype(np.int16), (3, 3))
