"""Candidate bands and band boxes: native == NumPy reference, the rules on hand-made masks, bad input."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from ahcc_native.pipeline import candidates as native
from ahcc_native.reference import candidates as ref
from support import SAMPLES


def _blobs(h: int, w: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    m = np.zeros((h, w), np.uint8)
    for _ in range(6):
        cv2.circle(m, (int(rng.integers(0, w)), int(rng.integers(0, h))), int(rng.integers(1, 12)), 255, -1)
    cv2.line(m, (0, int(rng.integers(0, h))), (w - 1, int(rng.integers(0, h))), 255, 1)
    return m


@pytest.mark.parametrize("shape", [(1, 1), (7, 5), (33, 47), (61, 80), (120, 97)])
@pytest.mark.parametrize("sizes", [(1, 1), (4, 9), (6, 50), (12, 400), (3, 3)])
@pytest.mark.parametrize("density", [0.0, 0.1, 0.35, 1.0])
def test_bands_equal_reference(shape: tuple, sizes: tuple, density: float) -> None:
    m = _blobs(*shape, seed=shape[0] * 7 + sizes[0])
    a = native.candidate_bands(m, sizes[0], sizes[1], density)
    b = ref.candidate_bands(m, sizes[0], sizes[1], density)
    assert [x[:3] for x in a] == [x[:3] for x in b] and len(a) >= 1
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x[3], y[3])


@pytest.mark.parametrize("density", [1 / 16, 0.25, 0.5, 15 / 16])
@pytest.mark.parametrize("cap, rank", [(0.0, "dense"), (3000.0, "dense"), (3000.0, "compact")])
def test_one_pixel_grids_equal_reference_at_the_density_floor(density: float, cap: float, rank: str) -> None:
    """Bands of sizes 4-7 have a grid of one pixel, whose inner cells are counted four at a time: sparse
    random masks put many 4x4 windows exactly on ``density * 16`` pixels, the floor that keeps a cell,
    and cells at every column offset from the frame's edges (widths 64 .. 71)."""
    rng = np.random.default_rng(int(density * 16) + int(cap))
    for w in range(64, 72):
        m = np.where(rng.random((37, w)) < density, 255, 0).astype(np.uint8)
        a = native.candidate_bands(m, 4, 30, density, 12, 1.2, cap, rank)
        b = ref.candidate_bands(m, 4, 30, density, 12, 1.2, cap, rank)
        assert [x[:3] for x in a] == [x[:3] for x in b] and a[0][2] == 1
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x[3], y[3])
        assert 0 < (a[0][3] > 0).mean() < 1  # the floor keeps some cells and drops others


@pytest.mark.parametrize("rank", ["dense", "compact"])
@pytest.mark.parametrize("cap", [1.0, 500.0, 4000.0, 1e9])
@pytest.mark.parametrize("window, sf", [(24, 1.1), (12, 1.25)])
def test_capped_bands_equal_reference_and_keep_a_subset(cap: float, window: int, sf: float, rank: str) -> None:
    m = _blobs(90, 120, seed=11)
    a = native.candidate_bands(m, 6, 80, 0.05, window, sf, cap, rank)
    b = ref.candidate_bands(m, 6, 80, 0.05, window, sf, cap, rank)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x[3], y[3])
    full = native.candidate_bands(m, 6, 80, 0.05)
    cost = sum(ref.band_cell_windows(lo, hi, g, window, sf) * ((mk[::g, ::g] > 0).sum()) for lo, hi, g, mk in a)
    assert cost <= cap + 1e-6 or cap == 1e9
    for (lo, hi, g, mk), (_, _, _, fm) in zip(a, full):
        assert not (mk & ~fm).any()  # a subset of the uncapped cells
    if cap == 1e9:
        assert all(np.array_equal(x[3], y[3]) for x, y in zip(a, full))
    elif cap == 500.0:
        assert sum((x[3] > 0).sum() for x in a) < sum((y[3] > 0).sum() for y in full)


@pytest.mark.parametrize("rank", ["dense", "compact"])
@pytest.mark.parametrize("share", [0.003, 0.05, 0.3, 0.9])
def test_a_cap_through_many_tied_cells_keeps_the_references_cells(share: float, rank: str) -> None:
    """The cap's selection (a histogram of rank buckets, then the bucket that holds the last kept
    rank): on a frame of textures whose cells' ranks fill many buckets, repeat exactly across
    thousands of cells (solid areas: density 1, ring 1) and go below zero (compact: a sparse window in
    a dense ring), caps that cut at several places keep the reference's cells, ties by index."""
    rng = np.random.default_rng(int(share * 1000))
    h, w = 150, 200
    m = np.zeros((h, w), np.uint8)
    m[:, :70] = np.where(rng.random((h, 70)) < 0.4, 255, 0)  # random texture: ranks in many buckets
    m[20:130, 80:140] = 255                                 # solid: thousands of equal ranks
    ring = np.full((60, 50), 255, np.uint8)
    ring[20:40, 15:35] = np.where(rng.random((20, 20)) < 0.15, 255, 0)  # a sparse hole in a dense ring
    m[40:100, 145:195] = ring
    full = native.candidate_bands(m, 4, 30, 0.05)
    cells = sum(int((mk[::g, ::g] > 0).sum()) for _, _, g, mk in full)
    cap = share * sum(ref.band_cell_windows(lo, hi, g, 12, 1.2) * int((mk[::g, ::g] > 0).sum()) for lo, hi, g, mk in full)
    a = native.candidate_bands(m, 4, 30, 0.05, 12, 1.2, cap, rank)
    b = ref.candidate_bands(m, 4, 30, 0.05, 12, 1.2, cap, rank)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x[3], y[3])
    kept = sum(int((mk[::g, ::g] > 0).sum()) for _, _, g, mk in a)
    assert 0 < kept < cells


def test_the_cap_keeps_compact_cells_before_dense_areas() -> None:
    """Under the cap with rank "compact", a ball-sized square clear around it outranks an area as dense
    inside as around (a crowd, a shirt, a wide line), even where the area's cells come first in
    row-major order; with "dense" the tie of density 1 goes to the first cell."""
    m = np.zeros((64, 96), np.uint8)
    m[0:24, :] = 255  # a dense area along the top: rank 1 - 1 = 0
    m[44:54, 40:50] = 255  # a 10 x 10 square below it, empty around
    cost = ref.band_cell_windows(8, 15, 2, 24, 1.1)
    for impl in (native, ref):
        (lo, hi, step, full), = impl.candidate_bands(m, 8, 15, 1.0)
        assert full[:24].any() and full[44:54, 40:50].any()  # both are dense without the cap
        (_, _, _, kept), = impl.candidate_bands(m, 8, 15, 1.0, 24, 1.1, 1.5 * cost, "compact")
        ys, xs = np.nonzero(kept)
        assert len(ys) == step * step  # one cell
        assert 44 <= ys.min() and ys.max() < 54 and 40 <= xs.min() and xs.max() < 50
        (_, _, _, kept), = impl.candidate_bands(m, 8, 15, 1.0, 24, 1.1, 1.5 * cost, "dense")
        ys, xs = np.nonzero(kept)
        assert len(ys) == step * step and ys.max() < 24
        with pytest.raises(ValueError, match="rank must be one of dense, compact"):
            impl.candidate_bands(m, 8, 15, 1.0, 24, 1.1, 1.5 * cost, "tight")


@pytest.mark.parametrize("shape", [(1, 7), (9, 8), (13, 33), (50, 203)])
@pytest.mark.parametrize("rank", ["dense", "compact"])
def test_any_nonzero_value_counts_once_at_every_simd_level(simd: str, shape: tuple, rank: str) -> None:
    # the mask's integral counts pixels that are not 0 (vector kernel: eight at a time, then the tail)
    rng = np.random.default_rng(shape[1])
    m = rng.choice(np.array([0, 0, 0, 1, 2, 128, 255], np.uint8), size=shape)
    for cap in (0.0, 300.0):
        a = native.candidate_bands(m, 2, 40, 0.2, 12, 1.2, cap, rank)
        b = ref.candidate_bands((m != 0).astype(np.uint8) * 255, 2, 40, 0.2, 12, 1.2, cap, rank)
        assert [x[:3] for x in a] == [x[:3] for x in b]
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x[3], y[3])


def test_bands_on_a_real_frame_and_strided_views() -> None:
    img = cv2.imread(str(SAMPLES / "orange_ball" / "68.jpg"))
    m = cv2.inRange(cv2.cvtColor(img, cv2.COLOR_BGR2HSV), (0, 100, 100), (25, 255, 255))
    view = m[3:-2, 5:-1]
    a = native.candidate_bands(view, 8, 200, 0.1)
    b = ref.candidate_bands(np.ascontiguousarray(view), 8, 200, 0.1)
    assert [x[:3] for x in a] == [(8, 15, 2), (16, 31, 4), (32, 63, 8), (64, 127, 16), (128, 200, 32)]
    assert any(x[3].any() for x in a)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x[3], y[3])
        for grow in (0, 5, 40):
            np.testing.assert_array_equal(native.band_boxes(x[3], x[2], grow), ref.band_boxes(y[3], y[2], grow))


def test_band_rules_by_hand() -> None:
    # a 10x10 square of candidates in a 64x64 frame; band [8, 15] has step 2 and measures 8x8 windows
    m = np.zeros((64, 64), np.uint8)
    m[20:30, 20:30] = 255
    (lo, hi, step, mask), = native.candidate_bands(m, 8, 15, 1.0)
    assert (lo, hi, step) == (8, 15, 2)
    # a cell is dense at density 1 when its whole 8x8 window lies in the square: centres 24..25
    ys, xs = np.nonzero(mask)
    assert (ys.min(), ys.max(), xs.min(), xs.max()) == (24, 25, 24, 25)
    # density 0: any window touching the square; the 8x8 window of centre c spans [c - 4, c + 4)
    (_, _, _, any_mask), = native.candidate_bands(m, 8, 15, 0.0)
    ys, xs = np.nonzero(any_mask)
    assert (ys.min(), ys.max()) == (16, 33)
    # a one-pixel line fills 1/8 of an 8x8 window and 1/32 of a 32x32 one
    line = np.zeros((64, 64), np.uint8)
    line[32, :] = 255
    bands = native.candidate_bands(line, 8, 40, 0.1)
    assert [b[:2] for b in bands] == [(8, 15), (16, 31), (32, 40)]
    assert bands[0][3].any() and not bands[2][3].any()


def test_band_boxes_merge_and_grow() -> None:
    mask = np.zeros((40, 60), np.uint8)
    mask[0:4, 0:4] = 255      # two groups of cells whose grown boxes overlap ...
    mask[8:12, 8:12] = 255
    mask[30:32, 50:52] = 255  # ... and one apart
    boxes = native.band_boxes(mask, 2, 3)
    assert boxes.tolist() == [[0, 0, 15, 15], [47, 27, 8, 8]]
    np.testing.assert_array_equal(boxes, ref.band_boxes(mask, 2, 3))


def test_box_tiles_by_hand() -> None:
    """A long group cut into tiles: each tile is the box of its own cells, grown and clipped; a tile
    without a cell is left out; tiles come row by row."""
    mask = np.zeros((40, 100), np.uint8)
    mask[10:14, 0:90] = 255   # a line of cells 90 pixels long ...
    mask[18:20, 40:42] = 255  # ... and one cell below its middle, in the same grown box
    (box,) = native.band_boxes(mask, 2, 3)
    assert box.tolist() == [0, 7, 93, 16]
    tiles = native.box_tiles(mask, 2, box, 40, 3)
    # tile columns [0, 40), [40, 80), [80, 93); rows [7, 47): all cells lie in the first tile row
    assert tiles.tolist() == [[0, 7, 43, 10], [37, 7, 46, 16], [77, 7, 16, 10]]
    np.testing.assert_array_equal(tiles, ref.box_tiles(mask, 2, box, 40, 3))
    # a tile larger than the box: one tile, the box itself
    np.testing.assert_array_equal(native.box_tiles(mask, 2, box, 200, 3), box[None])


@pytest.mark.parametrize("tile, grow", [(1, 0), (7, 2), (30, 9), (64, 0)])
def test_box_tiles_equal_reference_on_a_real_frame(tile: int, grow: int) -> None:
    img = cv2.imread(str(SAMPLES / "orange_ball" / "68.jpg"))
    m = cv2.inRange(cv2.cvtColor(img, cv2.COLOR_BGR2HSV), (0, 0, 120), (179, 80, 255))  # the carpet's light parts
    n = 0
    for _, _, step, bmask in native.candidate_bands(m, 8, 64, 0.2):
        for box in native.band_boxes(bmask, step, grow):
            a = native.box_tiles(bmask, step, box, tile, grow)
            np.testing.assert_array_equal(a, ref.box_tiles(bmask, step, box, tile, grow))
            n += len(a)
    assert n > 10


def test_bad_arguments() -> None:
    m = np.zeros((10, 10), np.uint8)
    with pytest.raises(TypeError, match="cand must have dtype uint8"):
        native.candidate_bands(m.astype(np.float32), 4, 8, 0.1)
    with pytest.raises(ValueError, match="max_size must be >= min_size"):
        native.candidate_bands(m, 8, 4, 0.1)
    with pytest.raises(ValueError, match="min_size must be >= 1"):
        native.candidate_bands(m, 0, 4, 0.1)
    with pytest.raises(ValueError, match=r"density must be in \[0, 1\]"):
        native.candidate_bands(m, 4, 8, 1.5)
    with pytest.raises(TypeError, match="density must be a real number"):
        native.candidate_bands(m, 4, 8, "0.1")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="step must be >= 1"):
        native.band_boxes(m, 0, 2)
    with pytest.raises(ValueError, match="tile must be >= 1"):
        native.box_tiles(m, 2, [0, 0, 4, 4], 0, 2)
    with pytest.raises(ValueError, match="box must be a non-empty rectangle inside the mask"):
        native.box_tiles(m, 2, [5, 5, 8, 8], 4, 2)
    with pytest.raises(TypeError, match="box must be 4 integers"):
        native.box_tiles(m, 2, [0, 0, 4], 4, 2)
