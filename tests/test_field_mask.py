"""field_mask / field_hull: native (C++) == reference (cv2/NumPy) exactly, behaviour, bad input."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import ahcc_native as an
from ahcc_native import reference as ref
from support import photos


@pytest.mark.parametrize("name", sorted(k for k, v in photos().items() if v.ndim == 3))  # colour photographs
def test_real_frames_equal_reference(name: str) -> None:
    img = photos()[name]
    for margin in (0, 16):
        np.testing.assert_array_equal(an.field_mask(img, margin=margin), ref.field_mask(img, margin=margin))


@pytest.mark.parametrize("shape", [(1, 1), (7, 13), (31, 17), (64, 49)])
@pytest.mark.parametrize("seed", range(4))
def test_random_masks_equal_reference(shape: tuple, seed: int) -> None:
    rng = np.random.default_rng(seed)
    g = (rng.random(shape) < rng.uniform(0.2, 0.9)).astype(np.uint8) * rng.integers(1, 256, dtype=np.uint8)
    args = dict(margin=int(rng.integers(0, 6)), min_area=int(rng.integers(0, 30)), keep_fraction=float(rng.uniform(0, 1)),
                open_size=int(rng.integers(0, 6)), close_size=int(rng.integers(0, 6)))
    np.testing.assert_array_equal(an.field_hull(g, **args), ref.field_hull(g, **args))


@pytest.mark.parametrize("seed", range(6))
def test_polygon_fields_every_margin(seed: int) -> None:
    """Convex fields of every shape (slivers, corners, cut by the border) and margins up to 40 px: the
    native dilation works on row spans, the reference calls cv2.dilate."""
    rng = np.random.default_rng(50 + seed)
    for _ in range(8):
        h, w = (int(v) for v in rng.integers(20, 200, 2))
        g = np.zeros((h, w), np.uint8)
        for _ in range(int(rng.integers(1, 3))):
            pts = np.column_stack([rng.integers(-w // 3, w + w // 3, 5), rng.integers(-h // 3, h + h // 3, 5)])
            cv2.fillPoly(g, [pts.astype(np.int32)], 255)
        for margin in (1, 2, 7, int(rng.integers(3, 41))):
            args = dict(margin=margin, min_area=0, open_size=0, close_size=0)
            np.testing.assert_array_equal(an.field_hull(g, **args), ref.field_hull(g, **args))


def test_strided_and_readonly_views() -> None:
    rng = np.random.default_rng(1)
    big = (rng.random((90, 120)) < 0.6).astype(np.uint8) * 255
    view = big[5:80:2, 3:111]
    view.flags.writeable = False
    np.testing.assert_array_equal(an.field_hull(view), ref.field_hull(view))
    flipped = big[:, ::-1]
    np.testing.assert_array_equal(an.field_hull(flipped), ref.field_hull(np.ascontiguousarray(flipped)))


def test_hull_fills_and_keeps_ball_on_edge() -> None:
    g = np.zeros((120, 160), np.uint8)
    cv2.rectangle(g, (20, 40), (140, 110), 255, -1)
    cv2.rectangle(g, (60, 60), (100, 90), 0, -1)       # a robot on the field: a hole
    g[5:8, 5:8] = 255                                   # speckle: removed by the opening
    hull = an.field_hull(g, margin=10)
    assert hull[75, 80] == 255                          # hole filled by the hull
    assert hull[33, 80] == 255                          # margin above the field edge
    assert hull[6, 6] == 0
    assert set(np.unique(hull)) <= {0, 255}


def test_small_regions_dropped_large_kept() -> None:
    g = np.zeros((100, 200), np.uint8)
    g[10:90, 10:90] = 255
    g[10:90, 120:190] = 255          # 70 % of the largest: kept
    g[95:99, 195:199] = 255          # tiny: dropped
    h = an.field_hull(g, margin=0, keep_fraction=0.5, open_size=0, close_size=0)
    assert h[50, 100] == 255         # one hull over both big regions
    assert h[97, 197] == 0


def test_empty_and_no_field() -> None:
    assert not an.field_hull(np.zeros((30, 40), np.uint8)).any()
    grey = np.full((30, 40, 3), 128, np.uint8)
    assert not an.field_mask(grey).any()


@pytest.mark.parametrize("bad, exc", [
    (np.zeros((4, 4), np.float32), TypeError), ([[0, 1]], TypeError), (np.zeros((0, 4), np.uint8), ValueError),
    (np.zeros((4, 4, 3), np.uint8), ValueError),
])
def test_bad_green(bad: object, exc: type) -> None:
    with pytest.raises(exc, match="green"):
        an.field_hull(bad)  # type: ignore[arg-type]
    with pytest.raises(exc, match="green"):
        ref.field_hull(bad)  # type: ignore[arg-type]


@pytest.mark.parametrize("kw, exc", [
    ({"margin": -1}, ValueError), ({"margin": 1.5}, TypeError), ({"min_area": -3}, ValueError),
    ({"keep_fraction": 1.5}, ValueError), ({"keep_fraction": "x"}, TypeError), ({"open_size": 999}, ValueError),
    ({"close_size": True}, TypeError),
])
def test_bad_parameters(kw: dict, exc: type) -> None:
    name = next(iter(kw))
    g = np.zeros((8, 8), np.uint8)
    with pytest.raises(exc, match=name):
        an.field_hull(g, **kw)
    with pytest.raises(exc, match=name):
        ref.field_hull(g, **kw)


def test_field_mask_bad_frame_and_profile() -> None:
    with pytest.raises(ValueError, match="frame"):
        an.field_mask(np.zeros((8, 8), np.uint8))
    with pytest.raises(ValueError, match="profile"):
        an.field_mask(np.zeros((8, 8, 3), np.uint8), profile="lunar")


@settings(max_examples=60, deadline=None)
@given(h=st.integers(1, 40), w=st.integers(1, 40), seed=st.integers(0, 2**16), margin=st.integers(0, 8),
       open_size=st.integers(0, 7), close_size=st.integers(0, 7), frac=st.floats(0, 1))
def test_hypothesis_equal_reference(h: int, w: int, seed: int, margin: int, open_size: int, close_size: int, frac: float) -> None:
    g = (np.random.default_rng(seed).random((h, w)) < 0.5).astype(np.uint8) * 255
    a = an.field_hull(g, margin, 0, frac, open_size, close_size)
    np.testing.assert_array_equal(a, ref.field_hull(g, margin, 0, frac, open_size, close_size))


@pytest.mark.parametrize("seed", range(3))
def test_many_regions_nested_and_noisy_equal_reference(seed: int) -> None:
    """Several kept regions (polygons, discs, a ring with a disc in its hole, noise) under random
    cleanup and keep rules: the native hull (run labels, each row's extreme kept pixels) equals the
    reference's (cv2 labelling, outer contours, convexHull) bit for bit."""
    rng = np.random.default_rng(700 + seed)
    for _ in range(60):
        h, w = (int(v) for v in rng.integers(8, 150, 2))
        g = np.zeros((h, w), np.uint8)
        for _ in range(int(rng.integers(1, 6))):
            kind = int(rng.integers(0, 4))
            if kind == 0:
                pts = rng.integers(-20, max(h, w) + 20, (int(rng.integers(3, 8)), 2)).astype(np.int32)
                cv2.fillPoly(g, [cv2.convexHull(pts)], 255)
            elif kind == 1:
                cv2.circle(g, (int(rng.integers(0, w)), int(rng.integers(0, h))), int(rng.integers(1, 40)), 255, -1)
            elif kind == 2:
                c, r = (int(rng.integers(0, w)), int(rng.integers(0, h))), int(rng.integers(8, 40))
                cv2.circle(g, c, r, 255, 3)  # a ring ...
                cv2.circle(g, c, r // 3, 255, -1)  # ... with a disc in its hole
            else:
                g |= ((rng.random((h, w)) < rng.uniform(0, 0.6)) * 255).astype(np.uint8)
        args = dict(margin=int(rng.integers(0, 20)), min_area=int(rng.integers(0, 300)), keep_fraction=float(rng.uniform(0, 1)),
                    open_size=int(rng.integers(0, 8)), close_size=int(rng.integers(0, 8)))
        np.testing.assert_array_equal(an.field_hull(g, **args), ref.field_hull(g, **args), err_msg=str(args))
