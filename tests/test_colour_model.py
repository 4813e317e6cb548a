"""The learned ball colour: the table mask (native == reference), the model's file, learning from labels."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from ahcc_native.data import datasets, synth
from ahcc_native.pipeline import masks
from ahcc_native.evaluate.calibrate import learn_colour_model, learn_profiles
from ahcc_native.pipeline.colour_model import LUT_CELLS, ColourModel, colour_cells, load_colour_model
from ahcc_native.reference.colour_lut import colour_lut_mask as ref_mask


@pytest.mark.parametrize("shape", [(1, 1, 3), (7, 13, 3), (64, 81, 3), (5, 200, 3), (3, 34, 3), (2, 35, 3)])
@pytest.mark.parametrize("seed", [0, 1])
def test_mask_equals_reference(shape: tuple, seed: int, simd: str) -> None:
    """At every kernel level (the AVX2 one: 32-pixel blocks, row tails of 1-34 pixels)."""
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, shape, dtype=np.uint8)
    lut = (rng.random(LUT_CELLS) < 0.3).astype(np.uint8) * rng.integers(1, 256, LUT_CELLS).astype(np.uint8)
    np.testing.assert_array_equal(masks.colour_lut_mask(img, lut), ref_mask(img, lut))
    view = np.concatenate([img, img], axis=1)[:, 1::2]  # a strided view
    np.testing.assert_array_equal(masks.colour_lut_mask(view, lut), ref_mask(np.ascontiguousarray(view), lut))


def test_every_colour_at_every_level(simd: str) -> None:
    """All 2^24 BGR colours, one table cell in three set: the kernel of this level == the NumPy rule."""
    a = np.arange(1 << 24, dtype=np.uint32)
    img = np.stack([(a >> 16) & 255, (a >> 8) & 255, a & 255], -1).astype(np.uint8).reshape(4096, 4096, 3)
    lut = (np.arange(LUT_CELLS) % 3 == 0).astype(np.uint8)
    want = np.where(lut[colour_cells(img)] != 0, 255, 0).astype(np.uint8)
    np.testing.assert_array_equal(masks.colour_lut_mask(img, lut), want)


def test_cell_rule() -> None:
    px = np.array([[[0, 0, 0], [255, 255, 255], [8, 16, 24], [7, 15, 31]]], np.uint8)
    assert colour_cells(px).tolist() == [[0, 32767, 1 * 1024 + 2 * 32 + 3, 0 * 1024 + 1 * 32 + 3]]
    lut = np.zeros(LUT_CELLS, np.uint8)
    lut[1 * 1024 + 2 * 32 + 3] = 1
    assert masks.colour_lut_mask(px, lut).tolist() == [[0, 0, 255, 0]]


def test_model_file_and_checks(tmp_path: Path) -> None:
    p = np.arange(LUT_CELLS, dtype=np.int64).astype(np.uint8)
    m = ColourModel(p, 200, "x")
    assert m.table.sum() == (p >= 200).sum() and not m.table.flags.writeable
    m.save(tmp_path / "c.lut")
    back = load_colour_model(tmp_path / "c.lut", 100)
    np.testing.assert_array_equal(back.probabilities, p)
    assert back.threshold == 100 and back.with_threshold(5).threshold == 5
    img = np.full((4, 5, 3), 200, np.uint8)
    np.testing.assert_array_equal(m.mask(img), ref_mask(img, m.table))
    with pytest.raises(ValueError, match="threshold must be an int in 1..255"):
        ColourModel(p, 0)
    with pytest.raises(ValueError, match="probabilities must be uint8"):
        ColourModel(p.astype(np.int32), 10)
    (tmp_path / "short.lut").write_bytes(b"\0" * 100)
    with pytest.raises(ValueError, match=r"short.lut: expected 32768 bytes"):
        load_colour_model(tmp_path / "short.lut", 10)
    with pytest.raises(FileNotFoundError, match="does not exist"):
        load_colour_model(tmp_path / "none.lut", 10)
    with pytest.raises(ValueError, match="lut must be uint8 of shape"):
        masks.colour_lut_mask(img, np.zeros(10, np.uint8))


def test_learned_from_labels(tmp_path: Path) -> None:
    """On rendered orange balls over turf the table and the boxes take the ball, not the field."""
    root = synth.generate(tmp_path / "o", 12, "orange", seed=3, size=(240, 180), negatives=0.0)
    items = datasets.load(root).items
    frames = [datasets.read_image(it.path) for it in items]
    cm = learn_colour_model(items, frames, threshold=200)
    lp = learn_profiles(items, frames)
    ball = fld = 0.0
    nb = nf = 0
    for img, it in zip(frames, items):
        m = cm.mask(img) > 0
        inside = np.zeros(m.shape, bool)
        for x, y, w, h in it.boxes.tolist():
            cv2.circle(inside.view(np.uint8), (x + w // 2, y + h // 2), max(1, int(0.35 * min(w, h))), 1, -1)
        ball += m[inside].sum()
        nb += inside.sum()
        fld += m[~inside].sum()
        nf += (~inside).sum()
    assert ball / nb > 0.5 and fld / nf < 0.1, (ball / nb, fld / nf)
    assert lp.kind == "coloured" and lp.recall >= 0.9
    lo, hi = lp.ball.lower[0], lp.ball.upper[0]
    assert (lo <= 15 <= hi) if lo <= hi else (15 >= lo or 15 <= hi)  # the balls' hue lies in the box
    assert lp.field.lower[0] > (hi if lo <= hi else 0)  # the field's hue starts above the ball's
    with pytest.raises(ValueError, match="no item has a ball box"):
        learn_colour_model([datasets.Item(items[0].path)])


def test_table_joined_with_a_box(tmp_path: Path) -> None:
    """``with_box``: a cell with at least half of its 512 colours in the box is ball colour at any
    threshold, every other cell keeps its probability, and the union lives in the saved table."""
    from ahcc_native.pipeline.color import HsvProfile

    box = HsvProfile("neutral", (0, 0, 150), (179, 20, 255))
    a = np.arange(1 << 24, dtype=np.uint32)
    img = np.stack([(a >> 16) & 255, (a >> 8) & 255, a & 255], -1).astype(np.uint8).reshape(4096, 4096, 3)
    share = np.bincount(colour_cells(img).ravel(), weights=(box.mask(img) > 0).ravel(), minlength=LUT_CELLS) / 512
    rng = np.random.default_rng(3)
    p = rng.integers(0, 200, LUT_CELLS).astype(np.uint8)
    m = ColourModel(p, 150, "t").with_box(box, "t+neutral")
    assert m.name == "t+neutral" and m.threshold == 150
    full, none = share == 1.0, share == 0.0
    assert full.sum() > 10 and none.sum() > 30000
    assert (m.probabilities[full] == 255).all() and (m.table[full] == 1).all()
    np.testing.assert_array_equal(m.probabilities[none], p[none])
    joined = share >= 0.5  # a cell joins when at least half of its colours lie in the box
    assert (m.probabilities[joined] == 255).all() and joined.sum() > full.sum()
    np.testing.assert_array_equal(m.probabilities[~joined], p[~joined])
    # the table's own cells stay, the box's join; the union survives another threshold and the file
    assert (m.table >= ColourModel(p, 150).table).all() and m.with_threshold(254).table[full].all()
    m.save(tmp_path / "u.lut")
    np.testing.assert_array_equal(load_colour_model(tmp_path / "u.lut", 150).table, m.table)
