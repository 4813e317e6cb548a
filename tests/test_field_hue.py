"""The field profile that follows a frame's turf (``Detector.field_profile``, ``turf_hue``; a bundle's
``pipeline.field_hue_floor``): the turf hue is OpenCV's hue, the lowest field hue moves only down and
not below the floor, and the native pipeline and its reference agree where it moves."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import reference as ref
from ahcc_native.pipeline.bundle import BundleError, load_bundle, resolve_model
from ahcc_native.pipeline.detector import turf_hue
from support import SAMPLES


def _frame(hue: int, sat: int = 200, val: int = 150, top_hue: int = 120) -> np.ndarray:
    """A 120x160 frame whose lower half is one HSV colour (the top half another)."""
    hsv = np.zeros((120, 160, 3), np.uint8)
    hsv[:60] = (top_hue, sat, val)
    hsv[60:] = (hue, sat, val)
    return cv2.cvtColor(hsv, cv2.COLOR_HSV2BGR)


def test_turf_hue_is_opencvs_hue_of_the_lower_half() -> None:
    rng = np.random.default_rng(5)
    for _ in range(20):
        img = rng.integers(0, 256, (96, 128, 3), dtype=np.uint8)
        px = img[48::4, ::4].reshape(-1, 1, 3)
        hsv = cv2.cvtColor(px, cv2.COLOR_BGR2HSV).reshape(-1, 3).astype(np.int32)
        keep = (hsv[:, 2] > 40) & (hsv[:, 1] > 60)
        want = np.sort(hsv[keep, 0])[int(keep.sum()) // 2]
        got = turf_hue(img)
        assert got is not None and abs(got - int(want)) <= 1, (got, want)  # OpenCV rounds S and H itself
    for hue in (30, 35, 60, 90):
        assert turf_hue(_frame(hue)) == hue  # the top half does not count
    assert turf_hue(np.full((120, 160, 3), 128, np.uint8)) is None  # grey: nothing saturated


def test_field_profile_moves_down_to_the_floor_only() -> None:
    w = resolve_model("white")
    assert w.params["field_hue_floor"] == 28 and w.field.lower[0] == 52
    d = an.Detector(model=w)
    assert d.field_profile(_frame(35)).lower == (31,) + w.field.lower[1:]
    assert d.field_profile(_frame(30)).lower[0] == 28  # not below the floor
    assert d.field_profile(_frame(60)) == w.field  # a green turf keeps the profile
    assert d.field_profile(_frame(20)).lower[0] == 28
    assert d.field_profile(np.full((120, 160, 3), 128, np.uint8)) == w.field
    assert d.field_profile(_frame(35)).upper == w.field.upper
    off = an.Detector(model=w.with_(params=dict(w.params, field_hue_floor=0)))
    assert off.field_profile(_frame(30)) == w.field
    assert an.Detector(model="msl").field_profile(_frame(30)) == resolve_model("msl").field  # floor 0 there


def test_native_and_reference_agree_where_the_field_moves() -> None:
    img = cv2.imread(str(SAMPLES / "soccer_posneg" / "1.jpg"))
    native, reference = an.Detector(model="white"), ref.Detector(model="white")
    assert native.field_profile(img).lower[0] < resolve_model("white").field.lower[0], "the sample must move the field"
    dets, info = native.detect(img, debug=True)
    rdets, rinfo = reference.detect(img, debug=True)
    assert dets, "the comparison needs a detection"
    assert dets == rdets
    np.testing.assert_array_equal(info.field_mask, rinfo.field_mask)
    np.testing.assert_array_equal(info.roi, rinfo.roi)


@pytest.mark.parametrize("bad", [-1, 180, 2.5, "28"])
def test_bundle_refuses_a_bad_floor(tmp_path: Path, bad: object) -> None:
    src = resolve_model("white").path
    assert src is not None
    doc = json.loads((Path(src) / "model.json").read_text())
    doc["pipeline"]["field_hue_floor"] = bad
    for f in Path(src).iterdir():
        if f.is_file():
            (tmp_path / f.name).write_bytes(f.read_bytes())
    (tmp_path / "model.json").write_text(json.dumps(doc))
    with pytest.raises(BundleError, match="field_hue_floor"):
        load_bundle(tmp_path)
