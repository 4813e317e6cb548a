"""HSV profiles: the table, widening, lookup, per-frame choice."""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.pipeline import color
from support import photos


def test_table() -> None:
    P = an.PROFILES
    assert P["indoor"].lower == (10, 60, 60) and P["indoor"].upper == (35, 255, 255)
    assert P["outdoor"].lower == (8, 50, 70) and P["outdoor"].upper == (40, 255, 255)
    assert P["field"].lower == (35, 50, 40) and P["field"].upper == (85, 255, 255)
    assert P["white"].lower == (0, 0, 160) and P["white"].upper == (179, 60, 255)
    for name, p in P.items():
        assert p.name == name
    with pytest.raises(dataclasses.FrozenInstanceError):
        P["indoor"].name = "x"  # type: ignore[misc]


def test_widened() -> None:
    p = an.PROFILES["indoor"]
    assert p.widened(0.0) is p
    w = p.widened(0.1)  # H width 25 -> 2 (rounded 2.5 -> 2), S/V width 195 -> 20 (19.5 -> 20)
    assert w.lower == (8, 40, 40) and w.upper == (37, 255, 255)
    full = p.widened(1.0)
    assert full.lower == (0, 0, 0) and full.upper == (60, 255, 255)
    wrap = an.HsvProfile("red", (170, 80, 80), (10, 255, 255))
    assert wrap.widened(0.1).lower == (168, 62, 62) and wrap.widened(0.1).upper == (12, 255, 255)
    assert wrap.widened(1.0).lower == (150, 0, 0) and wrap.widened(1.0).upper == (30, 255, 255)
    assert an.HsvProfile("r", (100, 0, 0), (80, 9, 9)).widened(0.5).lower == (0, 0, 0)
    for bad in (-0.1, 1.5, float("nan")):
        with pytest.raises(ValueError, match="tolerance"):
            p.widened(bad)


def test_bad_profile() -> None:
    with pytest.raises(ValueError, match="lower"):
        an.HsvProfile("x", (200, 0, 0), (10, 255, 255))
    with pytest.raises(ValueError, match="lower S"):
        an.HsvProfile("x", (0, 100, 0), (10, 50, 255))


def test_get_profile() -> None:
    assert an.get_profile("field") is an.PROFILES["field"]
    p = an.HsvProfile("mine", (1, 2, 3), (4, 5, 6))
    assert an.get_profile(p) is p
    assert an.get_profile("indoor", 0.1) == an.PROFILES["indoor"].widened(0.1)
    with pytest.raises(ValueError, match="indoor"):
        an.get_profile("nope")
    with pytest.raises(ValueError, match="tolerance"):
        an.get_profile("indoor", 2.0)


def test_mask_and_median() -> None:
    img = photos()["soccer_posneg/1.jpg"]
    p = an.PROFILES["field"]
    np.testing.assert_array_equal(p.mask(img), an.hsv_mask(img, p.lower, p.upper))
    v = img[::4, ::4].max(axis=2).ravel()
    assert an.median_value(img) == int(np.sort(v)[(v.size - 1) // 2])
    assert an.median_value(np.full((5, 7, 3), 200, np.uint8)) == 200


def test_auto_profile() -> None:
    dark = np.full((40, 40, 3), 100, np.uint8)
    bright = np.full((40, 40, 3), 200, np.uint8)
    assert an.auto_profile(dark).name == "indoor"
    assert an.auto_profile(bright).name == "outdoor"
    assert an.auto_profile(bright, switch_v=250).name == "indoor"
    assert an.auto_profile(dark, 0.1) == an.PROFILES["indoor"].widened(0.1)
    assert color.SWITCH_V == 160
    with pytest.raises(ValueError, match="switch_v"):
        an.auto_profile(dark, switch_v=300)


@pytest.mark.parametrize("shape", [(1, 1), (3, 5), (4, 4), (17, 33), (480, 640), (481, 643)])
def test_median_value_native_equals_reference(shape: tuple) -> None:
    """The native median (a histogram) equals the reference's sorted sample, on random frames (also
    narrow value ranges, where ties decide), strided and read-only views and the bundled frames."""
    from ahcc_native import reference as ref
    from ahcc_native.data import sample_frames

    rng = np.random.default_rng(shape[0] * 1000 + shape[1])
    for lo, hi in ((0, 256), (100, 104), (250, 256)):
        img = rng.integers(lo, hi, shape + (3,), dtype=np.uint8)
        assert an.median_value(img) == ref.median_value(img)
        view = img[1::2, ::-1] if shape[0] > 1 else img[:, ::-1]
        assert an.median_value(view) == ref.median_value(view)
        img.setflags(write=False)
        assert an.median_value(img) == ref.median_value(img)
    for p in sample_frames():
        f = cv2.imread(str(p), cv2.IMREAD_COLOR)
        assert an.median_value(f) == ref.median_value(f)
