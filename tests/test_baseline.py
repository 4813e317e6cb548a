"""The cv2-composed baseline (OpenCV 4.x only) against the native pipeline's stages."""

from __future__ import annotations

import sys
import types

import cv2
import numpy as np
import pytest

from ahcc_native.evaluate import baseline
from ahcc_native.pipeline.color import PROFILES, HsvProfile
import ahcc_native as an
from ahcc_native.pipeline.detector import DEFAULT_MODEL
from support import needs_cv2_cascade


def _scene() -> np.ndarray:
    img = np.zeros((240, 320, 3), np.uint8)
    img[:] = (40, 140, 40)  # turf green
    cv2.circle(img, (160, 120), 20, (0, 120, 255), -1)  # an orange disc
    return img


@needs_cv2_cascade
def test_runs_and_returns_tuples() -> None:
    clf = baseline.cv2_classifier(str(DEFAULT_MODEL))
    out = baseline.cv2_ahcc(_scene(), clf, PROFILES["indoor"])
    assert isinstance(out, list)
    for x, y, w, h, cx, cy, r in out:
        assert x <= cx < x + w and y <= cy < y + h and r > 0
    # a path works as well as a classifier object
    assert baseline.cv2_ahcc(_scene(), str(DEFAULT_MODEL), PROFILES["indoor"]) == out
    # no ball colour: nothing, and no cascade call needed
    assert baseline.cv2_ahcc(np.full((240, 320, 3), (40, 140, 40), np.uint8), clf, PROFILES["indoor"]) == []


@needs_cv2_cascade
def test_bad_arguments(tmp_path: object) -> None:
    clf = baseline.cv2_classifier(str(DEFAULT_MODEL))
    with pytest.raises(TypeError, match="profile must be an HsvProfile"):
        baseline.cv2_ahcc(_scene(), clf, "indoor")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="wrapping hue"):
        baseline.cv2_ahcc(_scene(), clf, HsvProfile("red", (170, 50, 50), (10, 255, 255)))
    with pytest.raises(ValueError, match="frame must be a uint8 BGR"):
        baseline.cv2_ahcc(np.zeros((10, 10), np.uint8), clf, PROFILES["indoor"])
    with pytest.raises(ValueError, match="cannot load"):
        baseline.cv2_classifier("/nonexistent/cascade.xml")
    with pytest.raises(ValueError, match="scan must be one of"):
        baseline.cv2_ahcc(_scene(), clf, PROFILES["indoor"], scan="full")


def test_refuses_opencv5(monkeypatch: pytest.MonkeyPatch) -> None:
    fake = types.ModuleType("cv2")
    fake.__version__ = "5.0.0"  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "cv2", fake)
    with pytest.raises(RuntimeError, match=r"needs OpenCV 4\.x with cv2\.CascadeClassifier; this cv2 is 5\.0\.0"):
        baseline.cv2_ahcc(_scene(), "x.xml", PROFILES["indoor"])


@needs_cv2_cascade
def test_real_frames_confirmed_windows() -> None:
    from ahcc_native.evaluate.bench import load_frames
    from ahcc_native.pipeline.color import auto_profile

    # the permissive prototype model, so that there are windows to check the mechanics on; at half size,
    # since cv2 groups its many raw hits in quadratic time (a full-size frame takes it about a minute)
    clf = baseline.cv2_classifier(str(an.model_path("proto")))
    found = 0
    for f in load_frames("samples", size=(320, 240)):
        prof = auto_profile(f)
        hsv = cv2.cvtColor(f, cv2.COLOR_BGR2HSV)
        ball = cv2.inRange(hsv, np.array(prof.lower), np.array(prof.upper))
        for x, y, w, h, cx, cy, r in baseline.cv2_ahcc(f, clf, prof) + baseline.cv2_ahcc(f, clf, prof, scan="crops"):
            found += 1
            assert 0 <= x and 0 <= y and x + w <= f.shape[1] and y + h <= f.shape[0]
            # every window was searched around a ball-colour candidate
            gx, gy = w, h
            assert ball[max(y - gy, 0):y + h + gy, max(x - gx, 0):x + w + gx].any()
    assert found > 0


@needs_cv2_cascade
def test_masked_scan_is_one_call_on_the_masked_frame() -> None:
    """scan="masked" runs detectMultiScale once, on the grey frame zeroed outside the grown candidate
    boxes, at the candidates' size range; scan="crops" once per candidate crop."""
    calls = []

    class Spy:
        def __init__(self, clf: object) -> None:
            self.clf = clf

        def detectMultiScale(self, img: np.ndarray, **kw: object) -> object:  # noqa: N802 (cv2's name)
            calls.append((img.copy(), kw))
            return self.clf.detectMultiScale(img, **kw)  # type: ignore[attr-defined]

    spy = Spy(baseline.cv2_classifier(str(an.model_path("proto"))))
    img = _scene()
    cv2.circle(img, (60, 60), 10, (0, 120, 255), -1)  # a second candidate
    baseline.cv2_ahcc(img, spy, PROFILES["indoor"])
    assert len(calls) == 1
    masked, kw = calls[0]
    assert masked.shape == img.shape[:2]
    grey = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    # disc radius 20 at (160, 120): box 41 x 41 grown by 21 on each side; radius 10 at (60, 60): 21 x 21 grown by 11
    assert np.array_equal(masked[99:142, 119:202], grey[99:142, 119:202]) and masked[0:20].max() == 0
    assert masked[120, 210:].max() == 0 and masked[60, 45:76].min() > 0
    assert kw["minSize"] == (max(12, int(0.75 * 21)), max(12, int(0.75 * 21))) and kw["maxSize"] == (82, 82)
    calls.clear()
    baseline.cv2_ahcc(img, spy, PROFILES["indoor"], scan="crops")
    assert sorted(c[0].shape for c in calls) == [(21 + 22, 21 + 22), (41 + 42, 41 + 42)]  # boxes grown by half
