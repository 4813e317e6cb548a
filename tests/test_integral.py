"""Native integral images == cv2.integral3 == the NumPy reference."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import reference as ref
from support import photos, to_gray

SHAPES = [(1, 1), (1, 17), (17, 1), (2, 3), (31, 47), (97, 129), (480, 640)]


def check(gray: np.ndarray) -> None:
    got = an.integral(gray)
    want = cv2.integral3(np.ascontiguousarray(gray))
    for g, w, name in zip(got, want, ("sum", "sqsum", "tilted")):
        assert g.dtype == w.dtype, name
        np.testing.assert_array_equal(g, w, err_msg=name)
    if gray.size <= 200 * 200:
        for g, r in zip(got, ref.integral(gray)):
            np.testing.assert_array_equal(g, r)


@pytest.mark.parametrize("shape", SHAPES)
def test_random(shape) -> None:
    check(np.random.default_rng(sum(shape)).integers(0, 256, shape, dtype=np.uint8))


def test_extremes_views_and_read_only() -> None:
    check(np.full((300, 301), 255, np.uint8))
    base = np.random.default_rng(1).integers(0, 256, (120, 150), dtype=np.uint8)
    check(base[3:97, 5:131])
    check(base[::2, ::3])
    check(base[::-1])
    ro = base.copy()
    ro.flags.writeable = False
    check(ro)


@pytest.mark.parametrize("name", ["astronaut", "camera", "soccer_posneg/1.jpg"])
def test_real(name: str) -> None:
    check(to_gray(photos()[name]))


def test_scalar_path_too() -> None:
    g = to_gray(photos()["coffee"])
    best = an.simd_level()
    try:
        an.set_simd_level("scalar")
        check(g)
    finally:
        an.set_simd_level(best)


def test_bad_input() -> None:
    with pytest.raises(TypeError, match="gray"):
        an.integral(np.zeros((4, 4), np.float32))
    with pytest.raises(ValueError, match="gray"):
        an.integral(np.zeros((4, 4, 3), np.uint8))
    with pytest.raises(ValueError, match="gray"):
        an.integral(np.zeros((0, 4), np.uint8))


@pytest.mark.parametrize("shape", [(1, 1), (1, 15), (2, 16), (3, 17), (5, 31), (7, 32), (9, 33), (31, 47), (97, 129), (120, 641)])
@pytest.mark.parametrize("pad", [0, 3])
def test_integral_split_is_the_plain_integral_split_by_column_parity(shape, pad, simd) -> None:
    """The cascade's step-2 integrals, written straight into rows split by column parity, equal
    cv2.integral's sum and squared sum (mod 2^32) split so, and nothing past those columns is written."""
    from ahcc_native import _core

    rng = np.random.default_rng(shape[0] * 1000 + shape[1])
    for gray in (rng.integers(0, 256, shape, dtype=np.uint8), np.full(shape, 255, np.uint8)):
        got_sum, got_sq, half = _core.engine._integral_split(gray, pad)
        s, q = cv2.integral2(gray, sdepth=cv2.CV_64F)[:2]
        plain = [(s.astype(np.int64) % 2**32).astype(np.uint32), (q.astype(np.int64) % 2**32).astype(np.uint32)]
        cols = shape[1] + 1
        for got, want in zip((got_sum, got_sq), plain):
            expect = np.full_like(got, 0xA5A5A5A5)
            expect[:, :(cols + 1) // 2] = want[:, 0::2]
            expect[:, half:half + cols // 2] = want[:, 1::2]
            np.testing.assert_array_equal(got, expect)
