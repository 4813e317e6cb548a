"""Native hsv_mask == cv2.inRange(cv2.cvtColor(BGR2HSV)) == the NumPy reference."""

from __future__ import annotations

import glob

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import reference as ref
from support import SHARED_DATA, photos

BOUNDS = [
    ((10, 60, 60), (35, 255, 255)),  # indoor
    ((8, 50, 70), (40, 255, 255)),  # outdoor
    ((0, 0, 160), (179, 60, 255)),  # white
    ((35, 50, 40), (85, 255, 255)),  # field
    ((0, 0, 0), (179, 255, 255)),
    ((0, 0, 0), (0, 0, 0)),
    ((179, 255, 255), (179, 255, 255)),
    ((90, 1, 1), (90, 254, 254)),
]
WRAPS = [((170, 80, 80), (10, 255, 255)), ((179, 0, 0), (0, 255, 255)), ((100, 30, 30), (99, 200, 200))]


def cv_mask(frame: np.ndarray, lo, hi) -> np.ndarray:
    hsv = cv2.cvtColor(np.ascontiguousarray(frame), cv2.COLOR_BGR2HSV)
    if lo[0] <= hi[0]:
        return cv2.inRange(hsv, lo, hi)
    return cv2.inRange(hsv, lo, (179, hi[1], hi[2])) | cv2.inRange(hsv, (0, lo[1], lo[2]), hi)


def check(frame: np.ndarray, lo, hi, reference: bool = True) -> None:
    want = cv_mask(frame, lo, hi)
    got = an.hsv_mask(frame, lo, hi)
    assert got.dtype == np.uint8 and got.shape == frame.shape[:2]
    np.testing.assert_array_equal(got, want)
    if reference:
        np.testing.assert_array_equal(ref.hsv_mask(frame, lo, hi), want)


@pytest.fixture(scope="module")
def all_colours() -> np.ndarray:
    a = np.arange(1 << 24, dtype=np.uint32)
    return np.stack([(a >> 16) & 255, (a >> 8) & 255, a & 255], -1).astype(np.uint8).reshape(4096, 4096, 3)


@pytest.mark.parametrize("lo,hi", BOUNDS[:5] + WRAPS[:1])
def test_all_colours(all_colours: np.ndarray, simd: str, lo, hi) -> None:
    check(all_colours, lo, hi, reference=False)


def test_all_colours_reference(all_colours: np.ndarray) -> None:
    lo, hi = BOUNDS[0]
    np.testing.assert_array_equal(ref.hsv_mask(all_colours, lo, hi), cv_mask(all_colours, lo, hi))


@pytest.mark.parametrize("lo,hi", BOUNDS + WRAPS)
def test_random(simd: str, lo, hi) -> None:
    rng = np.random.default_rng(hash((lo, hi)) % 2**32)
    check(rng.integers(0, 256, (61, 97, 3), dtype=np.uint8), lo, hi)


@pytest.mark.parametrize("shape", [(1, 1), (1, 31), (1, 32), (1, 33), (1, 34), (1, 35), (3, 65), (17, 1), (33, 66), (480, 640)])
def test_odd_shapes(simd: str, shape) -> None:
    frame = np.random.default_rng(sum(shape)).integers(0, 256, shape + (3,), dtype=np.uint8)
    for lo, hi in BOUNDS[:4] + WRAPS[:1]:
        check(frame, lo, hi)


def test_two_ranges_in_one_pass(simd: str) -> None:
    """_core.pipeline.hsv_masks (the pipeline's field + ball pass) gives each range's hsv_mask, at every SIMD level,
    on row lengths around the vector widths and on strided views."""
    from ahcc_native import _core

    rng = np.random.default_rng(5)
    pairs = [(BOUNDS[3], BOUNDS[0]), (BOUNDS[2], WRAPS[0]), (WRAPS[1], BOUNDS[5]), (BOUNDS[4], BOUNDS[6])]
    frames = [rng.integers(0, 256, (5, w, 3), dtype=np.uint8) for w in (1, 15, 16, 17, 21, 22, 31, 32, 33, 34, 35, 67)]
    frames.append(rng.integers(0, 256, (40, 90, 3), dtype=np.uint8)[3:37:2, 1:85])
    for frame in frames:
        for (lo_a, hi_a), (lo_b, hi_b) in pairs:
            a, b = _core.pipeline.hsv_masks(frame, lo_a, hi_a, lo_b, hi_b)
            np.testing.assert_array_equal(a, cv_mask(frame, lo_a, hi_a))
            np.testing.assert_array_equal(b, cv_mask(frame, lo_b, hi_b))


def test_two_ranges_all_colours(all_colours: np.ndarray, simd: str) -> None:
    from ahcc_native import _core

    (lo_a, hi_a), (lo_b, hi_b) = BOUNDS[3], WRAPS[0]
    a, b = _core.pipeline.hsv_masks(all_colours, lo_a, hi_a, lo_b, hi_b)
    np.testing.assert_array_equal(a, cv_mask(all_colours, lo_a, hi_a))
    np.testing.assert_array_equal(b, cv_mask(all_colours, lo_b, hi_b))


def test_views_and_read_only(simd: str) -> None:
    base = np.random.default_rng(3).integers(0, 256, (120, 150, 3), dtype=np.uint8)
    lo, hi = BOUNDS[0]
    for view in (base[3:97, 5:131], base[::2], base[:, ::3], base[::-1], base[:, ::-1], base[..., ::-1]):
        check(view, lo, hi)
    ro = base.copy()
    ro.flags.writeable = False
    check(ro, lo, hi)


@pytest.mark.parametrize("name", sorted(k for k, v in photos().items() if v.ndim == 3))  # colour photographs
def test_real_photos(simd: str, name: str) -> None:
    img = photos()[name]
    for lo, hi in BOUNDS[:4] + WRAPS[:1]:
        check(img, lo, hi, reference=img.size < 2_000_000)


def test_shared_data_frames() -> None:
    files = sorted(glob.glob(str(SHARED_DATA / "*" / "**" / "*.jpg"), recursive=True))[::40]
    if not files:
        pytest.skip("no shared data")
    for f in files:
        img = cv2.imread(f, cv2.IMREAD_COLOR)
        for lo, hi in BOUNDS[:4] + WRAPS[:1]:
            check(img, lo, hi, reference=False)


def test_wrap_is_or_of_two_ranges() -> None:
    frame = np.random.default_rng(7).integers(0, 256, (64, 64, 3), dtype=np.uint8)
    lo, hi = (170, 80, 80), (10, 255, 255)
    hsv = cv2.cvtColor(frame, cv2.COLOR_BGR2HSV)
    want = cv2.inRange(hsv, (170, 80, 80), (179, 255, 255)) | cv2.inRange(hsv, (0, 80, 80), (10, 255, 255))
    np.testing.assert_array_equal(an.hsv_mask(frame, lo, hi), want)
    assert want.any()


@pytest.mark.parametrize("fn", [an.hsv_mask, ref.hsv_mask])
def test_bad_input(fn) -> None:
    ok = np.zeros((4, 4, 3), np.uint8)
    lo, hi = (0, 0, 0), (179, 255, 255)
    with pytest.raises(TypeError, match="frame"):
        fn(ok.astype(np.float32), lo, hi)
    with pytest.raises(TypeError, match="frame"):
        fn([[1, 2, 3]], lo, hi)
    with pytest.raises(ValueError, match="frame"):
        fn(ok[..., 0], lo, hi)
    with pytest.raises(ValueError, match="frame"):
        fn(np.zeros((4, 4, 4), np.uint8), lo, hi)
    with pytest.raises(ValueError, match="frame"):
        fn(np.zeros((0, 4, 3), np.uint8), lo, hi)
    for bad in [(180, 0, 0), (-1, 0, 0), (0, 256, 0), (0, 0, -1), (0, 0), (0, 0, 0, 0), (0.5, 0, 0), "abc", 5, None]:
        with pytest.raises(ValueError, match="lower"):
            fn(ok, bad, hi)
        with pytest.raises(ValueError, match="upper"):
            fn(ok, lo, bad)
    with pytest.raises(ValueError, match="lower S"):
        fn(ok, (0, 100, 0), (179, 99, 255))
    with pytest.raises(ValueError, match="lower V"):
        fn(ok, (0, 0, 100), (179, 255, 99))
