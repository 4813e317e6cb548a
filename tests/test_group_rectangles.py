"""Native rectangle grouping == cv2.groupRectangles == the NumPy reference."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import reference as ref
from support import cascade, needs_cv2_cascade, needs_cv2_group, photos, to_gray


def cv_group(rects: np.ndarray, threshold: int, eps: float = 0.2) -> np.ndarray:
    out, _ = cv2.groupRectangles([list(map(int, r)) for r in rects], threshold, eps)
    return np.asarray(out, np.int32).reshape(-1, 4)


def clustered(rng: np.random.Generator, n: int) -> np.ndarray:
    centres = rng.integers(0, 400, (max(1, n // 6), 2))
    size = rng.integers(20, 120, len(centres))
    idx = rng.integers(0, len(centres), n)
    jitter = rng.integers(-6, 7, (n, 4))
    r = np.column_stack([centres[idx], size[idx], size[idx]]) + jitter
    r[:, 2:] = np.maximum(r[:, 2:], 1)
    return r.astype(np.int32)


@needs_cv2_group
@pytest.mark.parametrize("threshold", [1, 2, 3, 5])
def test_random_clusters_in_order(threshold: int) -> None:
    rng = np.random.default_rng(threshold)
    for n in (1, 2, 7, 40, 200):
        r = clustered(rng, n)
        got = an.group_rectangles(r, threshold)
        np.testing.assert_array_equal(got, cv_group(r, threshold))
        np.testing.assert_array_equal(got, ref.group_rectangles(r, threshold))
        for eps in (0.05, 0.5):
            np.testing.assert_array_equal(an.group_rectangles(r, threshold, eps), cv_group(r, threshold, eps))


@needs_cv2_cascade
@needs_cv2_group
def test_raw_face_detections() -> None:
    raw = cv2.CascadeClassifier(cascade("haarcascade_frontalface_default.xml")).detectMultiScale(to_gray(photos()["astronaut"]), 1.05, 0)
    raw = np.asarray(raw, np.int32).reshape(-1, 4)
    assert len(raw) > 20
    np.testing.assert_array_equal(an.group_rectangles(raw, 3), cv_group(raw, 3))


def test_random_clusters_native_equals_reference() -> None:
    rng = np.random.default_rng(11)
    for n in (1, 5, 60, 300):
        r = clustered(rng, n)
        for t in (1, 3):
            np.testing.assert_array_equal(an.group_rectangles(r, t), ref.group_rectangles(r, t))


def test_zero_threshold_and_empty() -> None:
    r = clustered(np.random.default_rng(9), 10)
    np.testing.assert_array_equal(an.group_rectangles(r, 0), r)
    assert an.group_rectangles(np.zeros((0, 4), np.int32), 3).shape == (0, 4)


def test_bad_input() -> None:
    with pytest.raises(ValueError, match="rects"):
        an.group_rectangles(np.zeros((3, 5), np.int32), 1)
    with pytest.raises(TypeError, match="rects"):
        an.group_rectangles(np.zeros((3, 4), np.float64), 1)
    with pytest.raises(ValueError, match="min_neighbors"):
        an.group_rectangles(np.zeros((3, 4), np.int32), -1)
    with pytest.raises(ValueError, match="eps"):
        an.group_rectangles(np.zeros((3, 4), np.int32), 1, eps=float("nan"))


def lattice_windows(rng: np.random.Generator, n_levels: int = 12) -> np.ndarray:
    """Cascade-like raw windows: per pyramid level a dense patch of a lattice (step 1..3 px), plus
    strays with odd sizes, degenerate and negative sizes (the pair search groups by size)."""
    out = []
    for level in range(n_levels):
        w = int(round(20 * 1.1**level))
        step = 1 + level // 5
        x0, y0 = rng.integers(0, 200, 2)
        xs, ys = np.meshgrid(np.arange(x0, x0 + 40, step), np.arange(y0, y0 + 30, 2 * step))
        keep = rng.random(xs.size) < 0.6
        pts = np.column_stack([xs.ravel()[keep], ys.ravel()[keep]])
        out.append(np.column_stack([pts, np.full(len(pts), w), np.full(len(pts), w + level % 2)]))
    strays = np.column_stack([rng.integers(-50, 300, (80, 2)), rng.integers(-5, 60, (80, 2))])
    r = np.concatenate(out + [strays]).astype(np.int32)
    return r[rng.permutation(len(r))]


@needs_cv2_group
@pytest.mark.parametrize("seed", range(4))
def test_dense_lattices_and_strays(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    r = lattice_windows(rng)
    for eps in (0.05, 0.2, 0.45, 1.5):
        for threshold in (1, 3):
            got = an.group_rectangles(r, threshold, eps)
            np.testing.assert_array_equal(got, cv_group(r, threshold, eps))
    np.testing.assert_array_equal(an.group_rectangles(r, 2), ref.group_rectangles(r, 2))
