"""hough_circles: native == NumPy reference exactly; agreement with cv2.HoughCircles on real photos."""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Tuple

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import _core
from ahcc_native import reference as ref
from ahcc_native.reference.hough import hough_edges as ref_hough_edges

from support import SHARED_DATA, needs_shared_data

cv2.setNumThreads(1)


def cv2_circles(gray: np.ndarray, dp: float, md: float, p1: float, p2: float, lo: int, hi: int) -> np.ndarray:
    c = cv2.HoughCircles(gray, cv2.HOUGH_GRADIENT, dp, md, param1=p1, param2=p2, minRadius=lo, maxRadius=hi)
    return np.zeros((0, 3), np.float32) if c is None else c[0]


def synthetic(h: int, w: int, seed: int, n: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    img = np.full((h, w), int(rng.integers(0, 80)), np.uint8)
    for _ in range(n):
        r = int(rng.integers(3, max(4, min(h, w) // 3)))
        c = (int(rng.integers(0, w)), int(rng.integers(0, h)))
        cv2.circle(img, c, r, int(rng.integers(120, 256)), -1)
    noise = rng.normal(0, 6, img.shape)
    return np.clip(img + noise, 0, 255).astype(np.uint8)


# --- native == reference -------------------------------------------------------------------------

PARAMS = [
    (1.0, 10.0, 100.0, 15.0, 3, 25),
    (1.0, 5.0, 60.0, 8.0, 0, 0),
    (1.5, 8.0, 80.0, 10.0, 2, 20),
    (2.0, 4.0, 50.0, 5.0, 0, 15),
    (1.0, 10.0, 100.0, 10.0, 10, 5),  # max <= min -> min + 2
    (1.0, 6.0, 90.0, 12.0, 0, -1),  # centres only
    (1.25, 3.5, 40.5, 6.5, 1, 30),
]


@pytest.mark.parametrize("shape", [(1, 1), (7, 5), (33, 47), (48, 48), (61, 90), (97, 64)])
@pytest.mark.parametrize("params", PARAMS)
def test_native_equals_reference_synthetic(shape: Tuple[int, int], params: tuple) -> None:
    if params[0] > max(shape):  # an accumulator smaller than one cell: both refuse it
        g = synthetic(*shape, seed=0)
        for impl in (an, ref):
            with pytest.raises(ValueError, match="dp"):
                impl.hough_circles(g, *params)
        return
    for seed in range(2):
        g = synthetic(*shape, seed=seed + 7 * shape[0])
        for img in (g, cv2.GaussianBlur(g, (5, 5), 1.5)):
            np.testing.assert_array_equal(an.hough_circles(img, *params), ref.hough_circles(img, *params))


@pytest.mark.parametrize("seed", range(6))
def test_native_equals_reference_random(seed: int) -> None:
    rng = np.random.default_rng(seed)
    h, w = (int(v) for v in rng.integers(5, 70, 2))
    img = rng.integers(0, 256, (h, w), dtype=np.uint8)
    if seed % 2:
        img = cv2.GaussianBlur(img, (3, 3), 0)
    params = (float(rng.uniform(1, 2.5)), float(rng.uniform(1, 20)), float(rng.uniform(20, 250)),
              float(rng.uniform(1, 30)), int(rng.integers(0, 10)), int(rng.integers(-1, 40)))
    out = an.hough_circles(img, *params)
    assert out.dtype == np.float32 and out.ndim == 2 and out.shape[1] == 3
    np.testing.assert_array_equal(out, ref.hough_circles(img, *params))


def test_strided_and_readonly_views() -> None:
    big = synthetic(140, 150, seed=3)
    for view in (big[5:90:2, 3:120], big[::-1, ::-1], big[10:80, 7:99], np.asfortranarray(big)):
        ro = view.copy()
        ro.setflags(write=False)
        p = (1.0, 8.0, 80.0, 10.0, 2, 30)
        a = an.hough_circles(view, *p)
        np.testing.assert_array_equal(a, ref.hough_circles(view, *p))
        np.testing.assert_array_equal(a, an.hough_circles(np.ascontiguousarray(view), *p))
        np.testing.assert_array_equal(a, an.hough_circles(ro, *p))


def test_scalar_simd_level_same_result() -> None:
    img = synthetic(80, 90, seed=11)
    before = an.simd_level()
    try:
        an.set_simd_level("scalar")
        a = an.hough_circles(img, 1, 8, 80, 10, 2, 30)
    finally:
        an.set_simd_level(before)
    np.testing.assert_array_equal(a, an.hough_circles(img, 1, 8, 80, 10, 2, 30))


# --- the edge stage equals the cv2 wheel's Sobel + Canny ---------------------------------------------

def _cv2_edges(g: np.ndarray, t: int) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    dx = cv2.Sobel(g, cv2.CV_16S, 1, 0, ksize=3, borderType=cv2.BORDER_REPLICATE)
    dy = cv2.Sobel(g, cv2.CV_16S, 0, 1, ksize=3, borderType=cv2.BORDER_REPLICATE)
    return cv2.Canny(dx, dy, max(1, t // 2), t, L2gradient=False), dx, dy


def test_edges_native_and_reference_equal_cv2_wheel() -> None:
    from skimage import data

    rng = np.random.default_rng(5)
    imgs = [data.coins()] + [synthetic(int(h), int(w), int(h * w)) for h, w in rng.integers(1, 80, (20, 2))]
    imgs += [rng.integers(0, 256, (int(h), int(w)), dtype=np.uint8) for h, w in rng.integers(1, 60, (20, 2))]
    imgs += [g for g, _ in ball_crops()[:20]]
    for img in imgs:
        for t in (1, 3, 40, 100, 201):
            for blur in (False, True):
                g = cv2.GaussianBlur(img, (5, 5), 1.5) if blur else img
                theirs = _cv2_edges(g, t)
                for native, ref, cv in zip(_core.pipeline.hough_edges(g, t), ref_hough_edges(g, t), theirs):
                    np.testing.assert_array_equal(native, cv)
                    np.testing.assert_array_equal(ref, cv)


@pytest.mark.parametrize("param1", [1.0, 2.5, 37.5, 80.0, 80.7, 151.0])
def test_support_edges_equal_cv2_canny_with_float_thresholds(param1: float) -> None:
    """The support check's edges: cv2.Canny(patch, max(p1 / 2, 1), p1) (floored thresholds) dilated 3x3."""
    from skimage import data

    from ahcc_native.reference.hough import canny_edges

    rng = np.random.default_rng(11)
    imgs = [data.coins()[:120, :160]] + [synthetic(int(h), int(w), int(h + w)) for h, w in rng.integers(2, 70, (10, 2))]
    for img in imgs:
        low, high = int(np.floor(max(param1 / 2, 1.0))), int(np.floor(param1))
        mine = canny_edges(img, low, high)[0]
        np.testing.assert_array_equal(mine, cv2.Canny(img, max(param1 / 2, 1.0), param1))


def test_circle_support_native_equals_reference() -> None:
    from ahcc_native.reference.hough import circle_support

    rng = np.random.default_rng(12)
    seen = set()
    for k in range(60):
        h, w = (int(v) for v in rng.integers(8, 90, 2))
        img = cv2.GaussianBlur(synthetic(h, w, 100 + k, n=2), (5, 5), 1.0)
        for _ in range(5):
            cx, cy = float(rng.uniform(-2, w + 2)), float(rng.uniform(-2, h + 2))
            r, p1 = float(rng.uniform(1, max(h, w) / 2)), float(rng.choice([20.0, 55.5, 100.0, 300.0]))
            want = circle_support(img, cx, cy, r, p1)
            assert _core.pipeline.circle_support(img, cx, cy, r, p1) == want
            seen.add(want)
    assert len(seen) > 10 and max(seen) > 0.5  # the circles hit edges, not only empty patches
    with pytest.raises(ValueError, match="param1"):
        _core.pipeline.circle_support(np.zeros((8, 8), np.uint8), 4, 4, 2, 0.5)


# --- agreement with cv2.HoughCircles on real circle photos ---------------------------------------------

def _orange_crops() -> List[Tuple[np.ndarray, int]]:
    out: List[Tuple[np.ndarray, int]] = []
    d = SHARED_DATA / "orange_ball"
    for f in sorted((d / "images").glob("*.jpg")):
        m = cv2.imread(str(d / "masks" / (f.stem + ".png")), cv2.IMREAD_GRAYSCALE)
        img = cv2.imread(str(f), cv2.IMREAD_GRAYSCALE)
        if m is None or img is None or not m.any():
            continue
        ys, xs = np.nonzero(m)
        out.append(_crop(img, (xs.min() + xs.max()) / 2, (ys.min() + ys.max()) / 2, max(np.ptp(xs), np.ptp(ys)) + 1))
    return out


def _crop(img: np.ndarray, cx: float, cy: float, size: float) -> Tuple[np.ndarray, int]:
    half = int(round(size * 0.8))
    x0, y0 = max(0, int(cx) - half), max(0, int(cy) - half)
    patch = np.ascontiguousarray(img[y0 : int(cy) + half, x0 : int(cx) + half])
    return patch, int(round(size / 2))


def _msl_crops(limit: int = 40) -> List[Tuple[np.ndarray, int]]:
    out: List[Tuple[np.ndarray, int]] = []
    d = SHARED_DATA / "robocup_msl"
    for lab in sorted((d / "labels").glob("*.txt")):
        rows = [ln.split() for ln in lab.read_text().splitlines() if ln.strip()]
        balls = [r for r in rows if r[0] == "0"]
        if not balls:
            continue
        img = cv2.imread(str(d / "images" / (lab.stem + ".jpg")), cv2.IMREAD_GRAYSCALE)
        if img is None:
            continue
        h, w = img.shape
        _, cx, cy, bw, bh = (float(v) for v in balls[0])
        size = max(bw * w, bh * h)
        if size < 12:
            continue
        out.append(_crop(img, cx * w, cy * h, size))
        if len(out) >= limit:
            break
    return out


_CROPS: List[Tuple[np.ndarray, int]] = []


def ball_crops() -> List[Tuple[np.ndarray, int]]:
    """Grey ball crops (patch, labelled radius) from the shared orange_ball and robocup_msl sets."""
    if not _CROPS:
        _CROPS.extend(_orange_crops() + _msl_crops())
    return _CROPS


def _matched(a: np.ndarray, b: np.ndarray, tol: float = 2.0) -> int:
    """How many rows of ``a`` have a circle in ``b`` with centre and radius within ``tol``."""
    n = 0
    for x, y, r in a:
        if len(b) and np.any((np.hypot(b[:, 0] - x, b[:, 1] - y) <= tol) & (np.abs(b[:, 2] - r) <= tol)):
            n += 1
    return n


def _agreement(cases: List[Tuple[np.ndarray, tuple]]) -> Dict[str, float]:
    mine_total = theirs_total = mine_hit = theirs_hit = 0
    exact = 0
    for g, p in cases:
        a, b = an.hough_circles(g, *p), cv2_circles(g, *p)
        exact += int(np.array_equal(a, b))
        mine_total += len(a)
        theirs_total += len(b)
        mine_hit += _matched(a, b)
        theirs_hit += _matched(b, a)
    return {
        "ours_matched": mine_hit / max(1, mine_total),
        "cv2_matched": theirs_hit / max(1, theirs_total),
        "identical_cases": exact / max(1, len(cases)),
        "circles": float(mine_total),
    }


@needs_shared_data
@pytest.mark.parametrize("blur", [False, True])
@pytest.mark.parametrize("p2", [15, 22, 30])
def test_equals_cv2_on_ball_crops(blur: bool, p2: int) -> None:
    crops = ball_crops()
    assert len(crops) >= 30
    cases = []
    for g, r in crops:
        img = cv2.GaussianBlur(g, (5, 5), 1.5) if blur else g
        size = max(img.shape)
        cases.append((img, (1.0, float(size), 100.0, float(p2), max(0, int(r * 0.7)), int(r * 1.3) + 1)))
    ag = _agreement(cases)
    print(f"ball crops blur={blur} param2={p2}: {ag}")
    assert ag["circles"] > 0
    assert ag["identical_cases"] == 1.0, ag  # the wheel's circles exactly (4.14 and 5.1 both)


@pytest.mark.parametrize("blur", [False, True])
@pytest.mark.parametrize("params", [(1.0, 20.0, 100.0, 30.0, 10, 60), (1.5, 15.0, 120.0, 25.0, 15, 45), (2.0, 25.0, 80.0, 20.0, 0, 0)])
def test_equals_cv2_on_coins(blur: bool, params: tuple) -> None:
    from skimage import data

    g = data.coins()
    if blur:
        g = cv2.GaussianBlur(g, (5, 5), 1.5)
    ag = _agreement([(g, params)])
    print(f"coins blur={blur} {params}: {ag}")
    assert ag["circles"] > 0
    assert ag["identical_cases"] == 1.0, ag  # the wheel's circles exactly (4.14 and 5.1 both)


def test_conventions_match_cv2() -> None:
    from skimage import data

    g = data.coins()[:120, :150]
    for lo, hi in ((0, 0), (10, 0), (20, 10), (20, 20), (5, -1), (0, -5)):
        np.testing.assert_array_equal(an.hough_circles(g, 1, 10, 100, 20, lo, hi), cv2_circles(g, 1, 10, 100, 20, lo, hi))


# --- bad input ---------------------------------------------------------------------------------------------

G = np.zeros((20, 20), np.uint8)


@pytest.mark.parametrize("fn", [an.hough_circles, ref.hough_circles])
@pytest.mark.parametrize(
    "kwargs, exc, name",
    [
        ({"gray": G.astype(np.float32)}, TypeError, "gray"),
        ({"gray": [[1, 2]]}, TypeError, "gray"),
        ({"gray": np.zeros((4, 4, 3), np.uint8)}, ValueError, "gray"),
        ({"gray": np.zeros((0, 4), np.uint8)}, ValueError, "gray"),
        ({"gray": np.zeros((1, 40000), np.uint8)}, ValueError, "gray"),
        ({"dp": 0.5}, ValueError, "dp"),
        ({"dp": float("nan")}, ValueError, "dp"),
        ({"dp": float("inf")}, ValueError, "dp"),
        ({"dp": "1"}, TypeError, "dp"),
        ({"dp": 21.0}, ValueError, "dp"),
        ({"dp": 20.0, "min_radius": 3, "max_radius": 4}, ValueError, "dp"),
        ({"min_dist": 0.0}, ValueError, "min_dist"),
        ({"min_dist": -1}, ValueError, "min_dist"),
        ({"param1": 0}, ValueError, "param1"),
        ({"param1": 1e12}, ValueError, "param1"),
        ({"param2": -3.0}, ValueError, "param2"),
        ({"param2": None}, TypeError, "param2"),
        ({"min_radius": -1}, ValueError, "min_radius"),
        ({"min_radius": 2.5}, TypeError, "min_radius"),
        ({"min_radius": 10**6}, ValueError, "min_radius"),
        ({"max_radius": 1.0}, TypeError, "max_radius"),
        ({"max_radius": 2**40}, ValueError, "max_radius"),
        ({"max_radius": True}, TypeError, "max_radius"),
    ],
)
def test_bad_input(fn: object, kwargs: dict, exc: type, name: str) -> None:
    args = {"gray": G, "dp": 1.0, "min_dist": 5.0, "param1": 100.0, "param2": 10.0, "min_radius": 0, "max_radius": 0}
    args.update(kwargs)
    with pytest.raises(exc, match=name):
        fn(**args)  # type: ignore[operator]


def test_core_refuses_what_would_be_undefined() -> None:
    with pytest.raises(ValueError):
        _core.pipeline.hough_circles(G, 1000.0, 5.0, 100.0, 10.0, 3, 4)
    with pytest.raises(ValueError):
        _core.pipeline.hough_circles(G, 1.0, 5.0, 100.0, 10.0, 0, 10**6)
    assert _core.pipeline.hough_circles(np.zeros((1, 1), np.uint8), 1.0, 1.0, 1.0, 1.0, 0, 0).shape == (0, 3)


def test_flat_and_tiny_images_return_empty() -> None:
    for shape in ((1, 1), (2, 3), (5, 1), (30, 30)):
        z = np.full(shape, 77, np.uint8)
        assert an.hough_circles(z, 1, 1, 50, 1, 0, 0).shape == (0, 3)
        assert ref.hough_circles(z, 1, 1, 50, 1, 0, 0).shape == (0, 3)


def test_fast_argument_path_accepts_exactly_what_the_checks_accept() -> None:
    """hough_circles checks plain calls in a few comparisons (_plain_args) and everything else with
    check_hough_args: on a grid of edge values both accept the same calls with the same values."""
    import itertools

    from ahcc_native.pipeline.hough import _plain_args, check_hough_args

    g = np.zeros((20, 30), np.uint8)
    reals = [0.0, -1.0, 0.5, 1.0, 30, 31.0, float("nan"), float("inf"), 1e9, 2e9, 10**400, True, np.float32(2.0)]
    ints = [-(2**31) - 1, -(2**31), -1, 0, 5, 32767, 32768, 2.0, True, np.int64(3)]
    for dp, md, p1, lo, hi in itertools.product(reals[:8], reals[3:6] + reals[6:8], reals[5:10], ints, ints):
        fast = _plain_args(g, dp, md, p1, 20.0, lo, hi)
        try:
            full = check_hough_args(g, dp, md, p1, 20.0, lo, hi)
        except (TypeError, ValueError, OverflowError):
            assert fast is None, (dp, md, p1, lo, hi)
            continue
        assert fast is None or tuple(fast)[1:] == tuple(full)[1:], (dp, md, p1, lo, hi)
