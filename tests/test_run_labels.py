"""run_labels (run-length 8-connected labelling under the field hull and the blobs): native == reference,
and the same components as cv2.connectedComponentsWithStats."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from ahcc_native import _core
from ahcc_native import reference as ref


def cv2_components(mask: np.ndarray) -> list:
    n, _, stats, _ = cv2.connectedComponentsWithStats((mask != 0).astype(np.uint8), connectivity=8, ltype=cv2.CV_32S)
    return sorted(tuple(int(v) for v in stats[i, :5]) for i in range(1, n))


def label_image(runs: np.ndarray, shape: tuple) -> np.ndarray:
    img = np.full(shape, -1, np.int64)
    for y, x0, x1, lab in runs.tolist():
        img[y, x0:x1 + 1] = lab
    return img


def check(mask: np.ndarray) -> None:
    runs, comps = _core.pipeline.run_labels(mask)
    rruns, rcomps = ref.run_labels(mask)
    np.testing.assert_array_equal(runs, rruns)
    np.testing.assert_array_equal(comps, rcomps)
    assert sorted(tuple(c) for c in comps.tolist()) == cv2_components(mask)
    # the runs cover exactly the non-zero pixels, and their labels are cv2's up to renumbering
    lab = label_image(runs, mask.shape)
    np.testing.assert_array_equal(lab >= 0, mask != 0)
    _, theirs = cv2.connectedComponents((mask != 0).astype(np.uint8), connectivity=8, ltype=cv2.CV_32S)
    pairs = set(zip(lab[mask != 0].tolist(), theirs[mask != 0].tolist()))
    assert len(pairs) == len(comps) == len({b for _, b in pairs})


@pytest.mark.parametrize("shape", [(1, 1), (1, 29), (17, 1), (9, 8), (31, 65), (50, 203)])
@pytest.mark.parametrize("density", [0.0, 0.1, 0.45, 0.6, 0.9, 1.0])
def test_random_masks(shape: tuple, density: float) -> None:
    rng = np.random.default_rng(int(density * 100) + shape[0] * 1000 + shape[1])
    values = rng.integers(1, 256, shape, dtype=np.uint8)  # any non-zero value counts
    check(np.where(rng.random(shape) < density, values, 0).astype(np.uint8))


def test_diagonal_touch_and_row_tails() -> None:
    """Runs touching only at a corner are one component (8-connectivity); runs one pixel apart are not;
    widths around the 8-byte scan step."""
    m = np.zeros((6, 19), np.uint8)
    m[0, 0:3] = 255
    m[1, 3:5] = 255  # diagonal neighbour of (0, 2)
    m[3, 0:2] = 255
    m[4, 3:18] = 255  # a gap of one column to (3, 1): separate
    m[5, 18] = 1  # diagonal neighbour of (4, 17)
    check(m)
    runs, comps = _core.pipeline.run_labels(m)
    assert len(comps) == 3


def test_strided_views() -> None:
    rng = np.random.default_rng(3)
    big = ((rng.random((90, 140)) < 0.5) * 255).astype(np.uint8)
    for view in (big[1::2, 3:117], big[:, 5:], big[10:80:3, ::1]):
        check(view)


def test_bad_input() -> None:
    with pytest.raises(TypeError):
        _core.pipeline.run_labels(np.zeros((4, 4), np.int32))
    with pytest.raises((TypeError, ValueError)):
        _core.pipeline.run_labels(np.zeros((4, 4, 3), np.uint8))
