"""morph_binary (row-span erosion / dilation under the field hull): native == cv2 == NumPy reference."""

from __future__ import annotations

import zlib

import cv2
import numpy as np
import pytest

from ahcc_native import _core
from ahcc_native import reference as ref

ELLIPSE = cv2.MORPH_ELLIPSE


def kernels() -> dict:
    ks = {f"ellipse{n}": cv2.getStructuringElement(ELLIPSE, (n, n)) for n in (1, 2, 3, 4, 5, 7, 9, 15)}
    ks.update({"rect3x5": np.ones((3, 5), np.uint8), "row1x7": np.ones((1, 7), np.uint8), "col6x1": np.ones((6, 1), np.uint8),
               "cross5": cv2.getStructuringElement(cv2.MORPH_CROSS, (5, 5)),
               "ellipse6x4": cv2.getStructuringElement(ELLIPSE, (6, 4)),
               "offcentre": np.array([[0, 0, 0, 1, 1], [0, 0, 0, 1, 1], [0, 0, 0, 0, 0]], np.uint8),
               "two_spans": np.array([[1, 0, 1], [1, 1, 1], [0, 1, 0]], np.uint8),  # OpenCV fallback
               "holes_row": np.array([[0, 0, 0], [0, 0, 0], [0, 0, 1]], np.uint8)})
    return ks


KERNELS = kernels()


def cv2_morph(src: np.ndarray, k: np.ndarray, dilate: bool) -> np.ndarray:
    return cv2.dilate(src, k) if dilate else cv2.erode(src, k)


@pytest.mark.parametrize("name", sorted(KERNELS))
@pytest.mark.parametrize("dilate", [False, True])
@pytest.mark.parametrize("shape", [(1, 1), (1, 17), (13, 1), (23, 37), (64, 90)])
def test_random_masks(name: str, dilate: bool, shape: tuple) -> None:
    k = KERNELS[name]
    rng = np.random.default_rng(zlib.crc32(repr((name, dilate, shape)).encode()))  # the same every run (hash() is salted)
    for density in (0.05, 0.5, 0.95):
        src = ((rng.random(shape) < density) * 255).astype(np.uint8)
        want = cv2_morph(src, k, dilate)
        np.testing.assert_array_equal(_core.pipeline.morph_binary(src, k, dilate), want)
        np.testing.assert_array_equal(ref.morph_binary(src, k, dilate), want)


@pytest.mark.parametrize("dilate", [False, True])
def test_grey_images_and_strided_views(dilate: bool) -> None:
    """Any uint8 values (a flat min / max), and views whose rows are strided."""
    rng = np.random.default_rng(7)
    big = rng.integers(0, 256, (80, 121), dtype=np.uint8)
    for k in (KERNELS["ellipse5"], KERNELS["ellipse9"], KERNELS["rect3x5"]):
        for src in (big, big[3:70:2, 5:101], big[:, 1:]):
            np.testing.assert_array_equal(_core.pipeline.morph_binary(src, k, dilate), cv2_morph(np.ascontiguousarray(src), k, dilate))


@pytest.mark.parametrize("dilate", [False, True])
def test_kernels_wider_than_a_word(dilate: bool) -> None:
    """0/255 masks run packed 64 pixels to a word: spans reaching across several words, widths that
    are no multiple of 8 or 64."""
    rng = np.random.default_rng(11)
    wide = {"row1x151": np.ones((1, 151), np.uint8), "ellipse131x9": cv2.getStructuringElement(ELLIPSE, (131, 9)),
            "rect3x65": np.ones((3, 65), np.uint8), "offcentre1x70": np.pad(np.ones((1, 40), np.uint8), ((0, 0), (30, 0)))}
    for name, k in wide.items():
        for shape in ((5, 200), (40, 129), (7, 64), (3, 63)):
            src = ((rng.random(shape) < (0.1 if dilate else 0.97)) * 255).astype(np.uint8)
            np.testing.assert_array_equal(_core.pipeline.morph_binary(src, k, dilate), cv2_morph(src, k, dilate), err_msg=f"{name} {shape}")


@pytest.mark.parametrize("dilate", [False, True])
def test_masks_that_are_not_0_255_keep_their_values(dilate: bool) -> None:
    """A mask of 0/1, or 0/255 with one other value, is not packed: min / max keep its values."""
    rng = np.random.default_rng(12)
    k = KERNELS["ellipse5"]
    ones = (rng.random((30, 77)) < 0.5).astype(np.uint8)
    almost = ones * 255
    almost[17, 70] = 128
    for src in (ones, almost):
        got = _core.pipeline.morph_binary(src, k, dilate)
        np.testing.assert_array_equal(got, cv2_morph(src, k, dilate))
    assert set(np.unique(_core.pipeline.morph_binary(ones, k, dilate))) <= {0, 1}


def test_border_pixels_never_erode_or_dilate() -> None:
    """Full masks stay full under erosion and empty ones empty under dilation (the default border)."""
    k = KERNELS["ellipse7"]
    full, empty = np.full((9, 10), 255, np.uint8), np.zeros((9, 10), np.uint8)
    np.testing.assert_array_equal(_core.pipeline.morph_binary(full, k, False), full)
    np.testing.assert_array_equal(_core.pipeline.morph_binary(empty, k, True), empty)


def test_real_field_masks() -> None:
    """The open / close the field hull runs, on the field colour of the bundled frames (640x480)."""
    from support import photos

    import ahcc_native as an
    from ahcc_native.pipeline.color import PROFILES

    fp = PROFILES["field"]
    k = KERNELS["ellipse5"]
    frames = [v for v in photos().values() if v.ndim == 3][:4]
    assert frames
    for img in frames:
        g = an.hsv_mask(img, fp.lower, fp.upper)
        for dilate in (False, True):
            np.testing.assert_array_equal(_core.pipeline.morph_binary(g, k, dilate), cv2_morph(g, k, dilate))


def test_bad_input() -> None:
    k = KERNELS["ellipse5"]
    with pytest.raises(ValueError, match="empty"):
        _core.pipeline.morph_binary(np.zeros((0, 4), np.uint8), k, True)
    with pytest.raises(ValueError, match="empty"):
        _core.pipeline.morph_binary(np.zeros((4, 4), np.uint8), np.zeros((0, 3), np.uint8), True)
    with pytest.raises(TypeError):
        _core.pipeline.morph_binary(np.zeros((4, 4), np.float32), k, True)
