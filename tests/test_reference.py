"""The NumPy references equal OpenCV 4.x bit for bit.

* ``integral`` == ``cv2.integral3`` (and the tilted sum == its written definition);
* ``bgr_to_gray`` == ``cv2.cvtColor(..., COLOR_BGR2GRAY)`` (all 2**24 colours);
* ``resize_linear_exact`` == ``cv2.resize(..., INTER_LINEAR_EXACT)``;
* ``group_rectangles`` == ``cv2.groupRectangles``;
* ``CascadeClassifier.detect_multi_scale`` == ``cv2.CascadeClassifier.detectMultiScale`` for every
  installed cascade, on real photographs, plus cascades cut down to their first stages (which
  accept thousands of windows, so every rule of the scan is exercised), synthetic cascades
  (LBP trees, a 300-pixel window) and the ``mask`` extension.

Detections are compared as sets (``rect_set``): OpenCV's order depends on its threads.
"""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Dict, List, Sequence, Tuple

import cv2
import numpy as np
import pytest

from ahcc_native.reference import CascadeClassifier, bgr_to_gray, group_rectangles, integral, resize_linear_exact
from ahcc_native.reference.cascade import clip_rects, scale_factors
from ahcc_native.reference.integral import tilted_integral_int64
from support import CASCADES, needs_cv2_group, haar_cascade_xml, lbp_tree_cascade, needs_cv2_cascade, photos, rect_set, to_gray, truncate_cascade

ALL_CASCADES = sorted(CASCADES)
SEED = 20240611


# ---------------------------------------------------------------------------------------------
# images


def _area(img: np.ndarray, size: Tuple[int, int]) -> np.ndarray:
    return cv2.resize(img, size, interpolation=cv2.INTER_AREA)


@functools.lru_cache(maxsize=None)
def _images() -> Dict[str, np.ndarray]:
    """Small real images (odd sizes) on which the reference stays fast."""
    ph = photos()
    astro = ph["astronaut"]
    out = {
        # BGR, the astronaut's face fills a third of the frame
        "astro_face": _area(astro[0:300, 100:400], (127, 129)),
        # grey robot-soccer frame
        "robocup": to_gray(_area(ph["robocup_msl/20190606_r2_cam0_20190606_204236.jpg"], (201, 151))),
        "chelsea": to_gray(_area(ph["chelsea"], (151, 101))),
    }
    # low contrast: a gain ramp takes the inner standard deviation of windows across the
    # variance limit (10 grey levels), and a flat patch gives nf == 0
    g = to_gray(_area(astro, (121, 91))).astype(np.float64)
    gain = np.linspace(0.05, 0.6, g.shape[1])[None, :]
    low = np.clip(np.rint(128 + (g - g.mean()) * gain), 0, 255).astype(np.uint8)
    low[10:40, 10:50] = 77
    out["low_contrast"] = low
    return out


# ---------------------------------------------------------------------------------------------
# cascade files derived from the installed ones


@pytest.fixture(scope="session")
def derived_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("cascades")


@functools.lru_cache(maxsize=None)
def _reference(path: str) -> CascadeClassifier:
    return CascadeClassifier(path)


@functools.lru_cache(maxsize=None)
def _opencv(path: str) -> "cv2.CascadeClassifier":
    c = cv2.CascadeClassifier(path)
    assert not c.empty(), path
    return c


def _raw_clipped(ref: CascadeClassifier, gray: np.ndarray, *args: object) -> np.ndarray:
    return clip_rects(ref.raw_windows(gray, *args), gray.shape)  # type: ignore[arg-type]


# ---------------------------------------------------------------------------------------------
# integral


SHAPES = [(1, 1), (1, 17), (17, 1), (2, 3), (7, 9), (31, 17), (64, 48), (151, 201)]


@pytest.mark.parametrize("shape", SHAPES)
def test_integral_random(shape: Tuple[int, int]) -> None:
    rng = np.random.default_rng(SEED + shape[0] * 1000 + shape[1])
    img = rng.integers(0, 256, shape, dtype=np.uint8)
    for got, want in zip(integral(img), cv2.integral3(img)):
        assert got.dtype == want.dtype
        np.testing.assert_array_equal(got, want)


def test_integral_extremes_and_views() -> None:
    for img in (np.zeros((5, 7), np.uint8), np.full((40, 33), 255, np.uint8)):
        for got, want in zip(integral(img), cv2.integral3(img)):
            np.testing.assert_array_equal(got, want)
    rng = np.random.default_rng(SEED)
    big = rng.integers(0, 256, (61, 93), dtype=np.uint8)
    for view in (big[::2, 1::3], big[3:40, 5:77], big[::-1, ::-1]):
        for got, want in zip(integral(view), cv2.integral3(np.ascontiguousarray(view))):
            np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("name", ["astronaut", "camera", "soccer_posneg/1.jpg"])
def test_integral_real(name: str) -> None:
    g = to_gray(photos()[name])[:203, :301]
    for got, want in zip(integral(g), cv2.integral3(g)):
        np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("shape", [(1, 1), (1, 6), (6, 1), (4, 5), (9, 4), (11, 13)])
def test_tilted_integral_is_its_definition(shape: Tuple[int, int]) -> None:
    """T[Y, X] = sum of I[y, x] over y < Y and |x - (X - 1)| <= Y - 1 - y."""
    rng = np.random.default_rng(SEED + 7)
    img = rng.integers(0, 256, shape, dtype=np.uint8)
    H, W = shape
    want = np.zeros((H + 1, W + 1), np.int64)
    for Y in range(H + 1):
        for X in range(W + 1):
            want[Y, X] = sum(int(img[y, x]) for y in range(Y) for x in range(W) if abs(x - (X - 1)) <= Y - 1 - y)
    np.testing.assert_array_equal(tilted_integral_int64(img), want)
    np.testing.assert_array_equal(cv2.integral3(img)[2], want)


# ---------------------------------------------------------------------------------------------
# BGR -> grey


def test_gray_all_colours() -> None:
    v = np.arange(1 << 24, dtype=np.uint32)
    bgr = np.stack([v & 255, (v >> 8) & 255, v >> 16], axis=-1).astype(np.uint8).reshape(4096, 4096, 3)
    np.testing.assert_array_equal(bgr_to_gray(bgr), cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY))


@pytest.mark.parametrize("shape", [(1, 1, 3), (1, 9, 3), (9, 1, 3), (37, 53, 3)])
def test_gray_shapes_and_views(shape: Tuple[int, int, int]) -> None:
    rng = np.random.default_rng(SEED + shape[0])
    img = rng.integers(0, 256, shape, dtype=np.uint8)
    np.testing.assert_array_equal(bgr_to_gray(img), cv2.cvtColor(img, cv2.COLOR_BGR2GRAY))
    big = rng.integers(0, 256, (80, 90, 3), dtype=np.uint8)
    view = big[1::3, ::2]
    np.testing.assert_array_equal(bgr_to_gray(view), cv2.cvtColor(np.ascontiguousarray(view), cv2.COLOR_BGR2GRAY))


def test_gray_real() -> None:
    for img in photos().values():
        if img.ndim == 3:
            np.testing.assert_array_equal(bgr_to_gray(img), cv2.cvtColor(img, cv2.COLOR_BGR2GRAY))


# ---------------------------------------------------------------------------------------------
# INTER_LINEAR_EXACT


def _cv_resize(src: np.ndarray, dsize: Tuple[int, int]) -> np.ndarray:
    return cv2.resize(np.ascontiguousarray(src), dsize, interpolation=cv2.INTER_LINEAR_EXACT)


def test_resize_random_sizes() -> None:
    rng = np.random.default_rng(SEED)
    for _ in range(400):
        sw, sh = (int(v) for v in rng.integers(1, 90, 2))
        dw, dh = (int(v) for v in rng.integers(1, 180, 2))
        src = rng.integers(0, 256, (sh, sw), dtype=np.uint8)
        np.testing.assert_array_equal(resize_linear_exact(src, (dw, dh)), _cv_resize(src, (dw, dh)), err_msg=f"{sw}x{sh}->{dw}x{dh}")


@pytest.mark.parametrize("source", ["random", "photo"])
def test_resize_vga_pyramid(source: str) -> None:
    """The pyramid of a 640x480 frame: round(640 / 1.1**k) x round(480 / 1.1**k)."""
    if source == "random":
        src = np.random.default_rng(SEED).integers(0, 256, (480, 640), dtype=np.uint8)
    else:
        src = to_gray(cv2.resize(photos()["soccer_posneg/1.jpg"], (640, 480)))
    for k in range(0, 30):
        s = 1.1**k
        dsize = (round(640 / s), round(480 / s))
        np.testing.assert_array_equal(resize_linear_exact(src, dsize), _cv_resize(src, dsize), err_msg=str(dsize))


# sizes where scale = 1 / (dst / src) differs from src / dst and a coefficient lands on a tie
TIE_SIZES = [(49, 256), (93, 256), (98, 512), (99, 256), (103, 256), (105, 256), (117, 256), (123, 256)]


@pytest.mark.parametrize("src_len,dst_len", TIE_SIZES + [(3, 256), (257, 256), (511, 256), (333, 512)])
def test_resize_rounding_ties(src_len: int, dst_len: int) -> None:
    rng = np.random.default_rng(SEED + src_len)
    row = rng.integers(0, 256, (3, src_len), dtype=np.uint8)
    np.testing.assert_array_equal(resize_linear_exact(row, (dst_len, 3)), _cv_resize(row, (dst_len, 3)))
    col = np.ascontiguousarray(row.T)
    np.testing.assert_array_equal(resize_linear_exact(col, (3, dst_len)), _cv_resize(col, (3, dst_len)))


@pytest.mark.parametrize(
    "src_shape,dsize",
    [
        ((1, 1), (5, 7)),
        ((1, 13), (4, 1)),
        ((13, 1), (1, 29)),
        ((1, 13), (29, 3)),
        ((40, 60), (30, 20)),  # exact 2x: OpenCV takes its INTER_AREA path
        ((41, 61), (61, 41)),  # same size: a copy
        ((41, 61), (1, 1)),
        ((2, 2), (199, 3)),
        ((97, 131), (130, 96)),
    ],
)
def test_resize_edge_sizes(src_shape: Tuple[int, int], dsize: Tuple[int, int]) -> None:
    src = np.random.default_rng(SEED + sum(src_shape)).integers(0, 256, src_shape, dtype=np.uint8)
    np.testing.assert_array_equal(resize_linear_exact(src, dsize), _cv_resize(src, dsize))


def test_resize_views_and_photo() -> None:
    g = to_gray(photos()["coffee"])
    for view in (g[::2, ::3], g[7:300, 11:451], g[::-1]):
        for dsize in ((123, 77), (301, 211), (view.shape[1] // 2, view.shape[0] // 2)):
            np.testing.assert_array_equal(resize_linear_exact(view, dsize), _cv_resize(view, dsize))


# ---------------------------------------------------------------------------------------------
# groupRectangles


def _cv_group(rects: np.ndarray, thr: int, eps: float) -> np.ndarray:
    got, _weights = cv2.groupRectangles(np.asarray(rects).tolist(), thr, eps)
    return np.asarray(got, np.int32).reshape(-1, 4)


@needs_cv2_group
def test_group_random_lists() -> None:
    rng = np.random.default_rng(SEED)
    for _ in range(600):
        n = int(rng.integers(1, 70))
        centres = rng.integers(0, 120, (max(n // 5, 1), 4))
        centres[:, 2:] += 8
        r = centres[rng.integers(0, len(centres), n)] + rng.integers(-5, 6, (n, 4))
        r[:, 2:] = np.maximum(r[:, 2:], 1)
        thr = int(rng.integers(0, 7))
        eps = float(rng.choice([0.2, 0.05, 0.5, 1.0]))
        np.testing.assert_array_equal(group_rectangles(r, thr, eps), _cv_group(r, thr, eps))


@needs_cv2_group
def test_group_threshold_zero_and_empty() -> None:
    r = np.array([[1, 2, 30, 40], [1, 2, 30, 40], [100, 100, 5, 5]], np.int32)
    for thr in (0, -3):
        want, weights = cv2.groupRectangles(r.tolist(), thr)
        np.testing.assert_array_equal(want, r)  # unchanged, duplicates kept
        np.testing.assert_array_equal(weights, [1, 1, 1])
    np.testing.assert_array_equal(group_rectangles(r, 0), r)
    # OpenCV returns the input for a negative threshold too; we call that a caller's mistake
    with pytest.raises(ValueError, match="min_neighbors"):
        group_rectangles(r, -3)
    assert cv2.groupRectangles([], 1) == ((), ())
    empty = group_rectangles(np.zeros((0, 4), np.int32), 3)
    assert empty.shape == (0, 4) and empty.dtype == np.int32
    assert group_rectangles([], 1).shape == (0, 4)


@needs_cv2_cascade
@pytest.mark.parametrize("name", ["haarcascade_frontalface_default.xml", "haarcascade_eye.xml", "lbpcascade_frontalface.xml"])
def test_group_raw_detections(name: str, derived_dir: Path) -> None:
    path = truncate_cascade(CASCADES[name], derived_dir / f"group3_{name}", 3)
    for img in _images().values():
        raw = _opencv(path).detectMultiScale(img, 1.1, 0)
        raw = np.asarray(raw, np.int32).reshape(-1, 4)
        assert len(raw) > 50
        for thr in (1, 2, 3, 5):
            got = group_rectangles(raw, thr, 0.2)
            np.testing.assert_array_equal(got, _cv_group(raw, thr, 0.2))
            assert rect_set(got) == rect_set(_opencv(path).detectMultiScale(img, 1.1, thr))


# ---------------------------------------------------------------------------------------------
# the cascade detector


@needs_cv2_cascade
@pytest.mark.parametrize("name", ALL_CASCADES)
def test_detect_full_cascade(name: str) -> None:
    """Every installed cascade, as shipped, on real photographs; min_neighbors 0 and 3."""
    ref, cv = _reference(CASCADES[name]), _opencv(CASCADES[name])
    for key in ("astro_face", "robocup"):
        img = _images()[key]
        for mn in (0, 3):
            got = ref.detect_multi_scale(img, 1.1, mn)
            assert got.dtype == np.int32 and got.ndim == 2 and got.shape[1] == 4
            assert rect_set(got) == rect_set(cv.detectMultiScale(img, 1.1, mn)), (key, mn)


@needs_cv2_cascade
@pytest.mark.parametrize("name", ALL_CASCADES)
def test_detect_truncated_cascade(name: str, derived_dir: Path) -> None:
    """The first two stages of every cascade: thousands of raw windows, then grouping."""
    path = truncate_cascade(CASCADES[name], derived_dir / f"trunc2_{name}", 2)
    ref, cv = _reference(path), _opencv(path)
    for key, mns in (("astro_face", (0, 3)), ("low_contrast", (0,))):
        img = _images()[key]
        for mn in mns:
            want = cv.detectMultiScale(img, 1.1, mn)
            if mn == 0:
                assert len(want) > 10
            assert rect_set(ref.detect_multi_scale(img, 1.1, mn)) == rect_set(want), (key, mn)


SCALE_CASES = [
    (1.1, (0, 0), (10, 10)),  # max_size below the window: fallback to the scale nearest min_size
    (1.1, (500, 500), (0, 0)),  # min_size above every window: fallback to the largest
    (1.1, (30, 30), (30, 30)),  # min == max between two scales: the nearer one
    (1.1, (30, 30), (25, 25)),  # min > max
    (1.2, (31, 0), (60, 0)),  # a 0 component of max_size means the image size
    (1.05, (0, 40), (0, 0)),  # the first scanned level is not factor 1 (stripe count from it)
    (1.3, (0, 0), (50, 45)),
    (1.01, (0, 0), (0, 0)),  # several factors give the same window size
    (2.5, (0, 0), (0, 0)),  # step 1 from factor 2 on
    (1.15, (0, 0), (0, 60)),
]


@needs_cv2_cascade
@pytest.mark.parametrize("name", ["haarcascade_eye_tree_eyeglasses.xml", "lbpcascade_frontalface.xml"])
@pytest.mark.parametrize("scale_factor,min_size,max_size", SCALE_CASES)
def test_detect_scale_parameters(
    name: str, scale_factor: float, min_size: Tuple[int, int], max_size: Tuple[int, int], derived_dir: Path
) -> None:
    path = truncate_cascade(CASCADES[name], derived_dir / f"trunc2_{name}", 2)
    ref, cv = _reference(path), _opencv(path)
    img = _images()["chelsea"]
    assert scale_factors(img.shape[::-1], ref.window_size, scale_factor, min_size, max_size)
    for mn in (0, 3):
        want = cv.detectMultiScale(img, scale_factor, mn, minSize=min_size, maxSize=max_size)
        got = ref.detect_multi_scale(img, scale_factor, mn, min_size, max_size)
        assert rect_set(got) == rect_set(want), mn


@needs_cv2_cascade
@pytest.mark.parametrize(
    "name", ["haarcascade_frontalface_default.xml", "haarcascade_eye_tree_eyeglasses.xml", "lbpcascade_frontalface.xml"]
)
def test_stage_sums_are_double(name: str, derived_dir: Path) -> None:
    """Stage sums equal OpenCV's ``levelWeights`` exactly when accumulated in double, tree after
    tree; a float32 accumulator does not (Haar stumps, Haar trees with tilted features, LBP)."""
    path = truncate_cascade(CASCADES[name], derived_dir / f"trunc2_{name}", 2)
    ref, cv = _reference(path), _opencv(path)
    img = cv2.cvtColor(_images()["astro_face"], cv2.COLOR_BGR2GRAY)
    rects, _levels, weights = cv.detectMultiScale3(img, 1.1, 0, outputRejectLevels=True)
    want = sorted(zip(map(tuple, np.asarray(rects).reshape(-1, 4).tolist()), np.asarray(weights).ravel().tolist()))
    assert len(want) > 100

    def pairs(acc: type) -> List[tuple]:
        raw, sums = ref.raw_windows_and_sums(img, 1.1, _accumulate=acc)
        x0 = np.maximum(raw[:, 0], 0)
        y0 = np.maximum(raw[:, 1], 0)
        x1 = np.minimum(raw[:, 0] + raw[:, 2], img.shape[1])
        y1 = np.minimum(raw[:, 1] + raw[:, 3], img.shape[0])
        clipped = np.stack([x0, y0, x1 - x0, y1 - y0], axis=1)
        return sorted(zip(map(tuple, clipped.tolist()), sums.tolist()))

    assert pairs(np.float64) == want
    assert pairs(np.float32) != want


@needs_cv2_cascade
def test_detect_order_single_thread(derived_dir: Path) -> None:
    """With one OpenCV thread the raw list and the grouped list have the reference's order."""
    path = truncate_cascade(CASCADES["haarcascade_frontalface_default.xml"], derived_dir / "trunc2_default_order.xml", 2)
    ref, cv = _reference(path), _opencv(path)
    img = _images()["low_contrast"]
    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        for mn in (0, 3):
            np.testing.assert_array_equal(ref.detect_multi_scale(img, 1.1, mn), cv.detectMultiScale(img, 1.1, mn))
    finally:
        cv2.setNumThreads(threads)


@needs_cv2_cascade
def test_detect_bgr_and_strided_input(derived_dir: Path) -> None:
    path = truncate_cascade(CASCADES["haarcascade_frontalcatface_extended.xml"], derived_dir / "trunc3_catext.xml", 3)
    ref, cv = _reference(path), _opencv(path)
    big = _area(photos()["chelsea"], (302, 202))
    for img in (big[::2, ::2], big[1:150, 3:200], big[::2, ::-2], to_gray(big)[::2, 1::2]):
        want = cv.detectMultiScale(np.ascontiguousarray(img), 1.1, 2)
        assert rect_set(ref.detect_multi_scale(img, 1.1, 2)) == rect_set(want)


@needs_cv2_cascade
@pytest.mark.parametrize("name", ["lbpcascade_frontalface.xml", "lbpcascade_profileface.xml"])
def test_detect_lbp_trees(name: str, derived_dir: Path) -> None:
    """LBP cascades with two-node trees (OpenCV's categorical tree path)."""
    path = lbp_tree_cascade(CASCADES[name], derived_dir / f"lbptree_{name}", 3)
    ref, cv = _reference(path), _opencv(path)
    assert ref.model.max_nodes_per_tree == 2
    for key in ("astro_face", "robocup"):
        img = _images()[key]
        want = cv.detectMultiScale(img, 1.1, 0)
        assert len(want) > 20
        assert rect_set(ref.detect_multi_scale(img, 1.1, 0)) == rect_set(want)


@needs_cv2_cascade
def test_detect_window_squared_sum_wraps(derived_dir: Path) -> None:
    """A 300x300 window: its inner squared sum exceeds 2**32 on bright images and OpenCV reads it
    modulo 2**32 (so such windows fail the variance test); exact sums would accept them."""
    path = haar_cascade_xml(
        derived_dir / "window300.xml",
        (300, 300),
        [(-0.5, [([0, -1, 0, 0.0], [-1.0, 1.0])])],
        [([(0, 0, 150, 300, -1.0), (150, 0, 150, 300, 1.0)], False)],
    )
    ref, cv = _reference(path), _opencv(path)
    rng = np.random.default_rng(SEED)
    bright = rng.integers(200, 256, (330, 340), dtype=np.uint8)
    normal = to_gray(_area(photos()["soccer_posneg/1.jpg"], (340, 330)))
    for img in (bright, normal):
        assert rect_set(_raw_clipped(ref, img, 1.02)) == rect_set(cv.detectMultiScale(img, 1.02, 0))
    assert len(cv.detectMultiScale(normal, 1.02, 0)) > 100


@needs_cv2_cascade
def test_old_format_cascade(derived_dir: Path) -> None:
    """The haartraining layout runs through the same detector (converted in memory)."""
    for name in ALL_CASCADES:
        if "plate_rus_16stages" not in name:
            continue
        ref = _reference(CASCADES[name])
        assert ref.model.old_format and ref.window_size == (64, 16) and ref.num_stages == 16
        for k in (1, 3):
            path = truncate_cascade(CASCADES[name], derived_dir / f"old{k}_{name}", k)
            for key in ("robocup", "chelsea"):
                img = _images()[key]
                want = _opencv(path).detectMultiScale(img, 1.05, 0)
                assert rect_set(_reference(path).detect_multi_scale(img, 1.05, 0)) == rect_set(want)


@needs_cv2_cascade
def test_detect_tiny_images() -> None:
    ref, cv = _reference(CASCADES["haarcascade_frontalface_default.xml"]), _opencv(CASCADES["haarcascade_frontalface_default.xml"])
    rng = np.random.default_rng(SEED)
    for shape in ((1, 1), (1, 200), (200, 1), (23, 200), (24, 24), (25, 31)):
        img = rng.integers(0, 256, shape, dtype=np.uint8)
        got = ref.detect_multi_scale(img, 1.1, 0)
        assert got.shape == (len(got), 4) and got.dtype == np.int32
        assert rect_set(got) == rect_set(cv.detectMultiScale(img, 1.1, 0))


# ---------------------------------------------------------------------------------------------
# mask


def _masks(shape: Tuple[int, int]) -> Dict[str, np.ndarray]:
    h, w = shape
    rng = np.random.default_rng(SEED)
    blobs = np.zeros(shape, np.uint8)
    for _ in range(6):
        cx, cy, r = int(rng.integers(0, w)), int(rng.integers(0, h)), int(rng.integers(5, 30))
        cv2.circle(blobs, (cx, cy), r, 255, -1)
    left = np.zeros(shape, np.uint8)
    left[:, : w // 2] = 1
    return {"blobs": blobs, "left": left, "none": np.zeros(shape, np.uint8), "all": np.full(shape, 7, np.uint8)}


@needs_cv2_cascade
@pytest.mark.parametrize("name", ["haarcascade_frontalface_default.xml", "lbpcascade_frontalface.xml"])
def test_mask_filters_raw_windows(name: str, derived_dir: Path) -> None:
    """detect(mask) == clip(cv2.groupRectangles(raw windows whose centre is set in the mask)).

    The raw windows are the reference's unclipped ones, which are first shown to be OpenCV's
    (OpenCV only returns them clipped)."""
    path = truncate_cascade(CASCADES[name], derived_dir / f"trunc2_{name}", 2)
    ref, cv = _reference(path), _opencv(path)
    img = _images()["astro_face"]
    gray = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    raw = ref.raw_windows(gray, 1.1)
    assert rect_set(clip_rects(raw, gray.shape)) == rect_set(cv.detectMultiScale(img, 1.1, 0))
    for mname, mask in _masks(gray.shape).items():
        cx = np.minimum(raw[:, 0] + raw[:, 2] // 2, gray.shape[1] - 1)
        cy = np.minimum(raw[:, 1] + raw[:, 3] // 2, gray.shape[0] - 1)
        kept = raw[mask[cy, cx] != 0]
        for mn in (0, 3):
            want = clip_rects(_cv_group(kept, mn, 0.2), gray.shape) if len(kept) else np.zeros((0, 4), np.int32)
            got = ref.detect_multi_scale(img, 1.1, mn, mask=mask)
            np.testing.assert_array_equal(got, want, err_msg=f"{mname} {mn}")
        if mname == "all":
            assert rect_set(ref.detect_multi_scale(img, 1.1, 3, mask=mask)) == rect_set(cv.detectMultiScale(img, 1.1, 3))
        if mname == "none":
            assert ref.detect_multi_scale(img, 1.1, 0, mask=mask).shape == (0, 4)


# ---------------------------------------------------------------------------------------------
# argument checks and properties


def _classifier() -> CascadeClassifier:
    return _reference(CASCADES["lbpcascade_frontalface.xml"])


def test_properties() -> None:
    c = _reference(CASCADES["haarcascade_frontalface_default.xml"])
    assert c.window_size == (24, 24) and c.feature_type == "HAAR" and c.num_stages == 25
    c = _classifier()
    assert c.window_size == (24, 24) and c.feature_type == "LBP" and c.num_stages == 20


IMG = np.zeros((40, 50), np.uint8)


@pytest.mark.parametrize(
    "kwargs,error,word",
    [
        ({"image": IMG.astype(np.float32)}, TypeError, "image"),
        ({"image": IMG.tolist()}, TypeError, "image"),
        ({"image": IMG.astype(bool)}, TypeError, "image"),
        ({"image": IMG[0]}, ValueError, "image"),
        ({"image": np.zeros((40, 50, 4), np.uint8)}, ValueError, "image"),
        ({"image": np.zeros((40, 50, 3, 1), np.uint8)}, ValueError, "image"),
        ({"image": np.zeros((0, 50), np.uint8)}, ValueError, "image"),
        ({"scale_factor": 1.0}, ValueError, "scale_factor"),
        ({"scale_factor": 0.5}, ValueError, "scale_factor"),
        ({"scale_factor": float("nan")}, ValueError, "scale_factor"),
        ({"scale_factor": "1.1"}, TypeError, "scale_factor"),
        ({"min_neighbors": 2.5}, TypeError, "min_neighbors"),
        ({"min_size": (-1, 0)}, ValueError, "min_size"),
        ({"min_size": (1.5, 2)}, TypeError, "min_size"),
        ({"min_size": (1, 2, 3)}, ValueError, "min_size"),
        ({"max_size": (0, -5)}, ValueError, "max_size"),
        ({"max_size": 7}, TypeError, "max_size"),
        ({"mask": np.zeros((40, 51), np.uint8)}, ValueError, "mask"),
        ({"mask": np.zeros((40, 50, 1), np.uint8)}, ValueError, "mask"),
        ({"mask": np.zeros((40, 50), bool)}, TypeError, "mask"),
        ({"num_threads": -1}, ValueError, "num_threads"),
        ({"num_threads": 1.0}, TypeError, "num_threads"),
    ],
)
def test_detect_rejects_bad_arguments(kwargs: dict, error: type, word: str) -> None:
    args = {"image": IMG, **kwargs}
    with pytest.raises(error, match=word):
        _classifier().detect_multi_scale(**args)


def test_detect_accepts_good_arguments() -> None:
    c = _classifier()
    for kwargs in (
        {"scale_factor": 2, "min_neighbors": np.int64(1), "min_size": np.array([3, 4]), "max_size": [60, 60]},
        {"mask": np.ones((40, 50), np.uint8), "num_threads": 2},
        {"min_neighbors": 0},
    ):
        out = c.detect_multi_scale(IMG, **kwargs)
        assert out.shape == (0, 4) and out.dtype == np.int32


def test_kernel_arguments() -> None:
    with pytest.raises(TypeError, match="gray"):
        integral(np.zeros((3, 3), np.uint16))
    with pytest.raises(ValueError, match="gray"):
        integral(np.zeros((3, 3, 3), np.uint8))
    with pytest.raises(ValueError, match="dsize"):
        resize_linear_exact(np.zeros((3, 3), np.uint8), (0, 4))
    with pytest.raises(TypeError, match="dsize"):
        resize_linear_exact(np.zeros((3, 3), np.uint8), (2.0, 4))
    with pytest.raises(ValueError, match="bgr"):
        bgr_to_gray(np.zeros((3, 3, 2), np.uint8))
    with pytest.raises(ValueError, match="rects"):
        group_rectangles(np.zeros((3, 5), np.int32), 1)
    with pytest.raises(TypeError, match="rects"):
        group_rectangles(np.zeros((3, 4), np.float64) + 0.5, 1)
    with pytest.raises(TypeError, match="min_neighbors"):
        group_rectangles(np.zeros((3, 4), np.int32), 1.5)  # type: ignore[arg-type]
