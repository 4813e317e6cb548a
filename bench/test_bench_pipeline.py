"""The AHCC pipeline against the paper's Algorithm 2 written with cv2 4.x calls, 640x480 real frames.

Baseline (the target's): :func:`ahcc_native.evaluate.baseline.cv2_ahcc` with ``scan="masked"``: cvtColor,
inRange, findContours, convexHull, fillConvexPoly, one ``detectMultiScale`` on the grey frame masked
to the candidate regions (the issue's "masked detectMultiScale"), HoughCircles on each window's
patch. Recorded beside it, not the target: ``scan="crops"``, one ``detectMultiScale`` per candidate
crop at that candidate's sizes, a stronger baseline than the paper's. Same model (the bundled
default), same profile, same sizes and Hough parameters, all single-threaded. Target (issue 3):
``detect()`` at least 5x faster than the masked baseline (median over the frames). The ratio test
records ``out/bench/pipeline.json`` with per-frame times and all sides' detections.

Why the detections differ: the masked baseline's cascade sees zeros outside the candidate regions
(windows across a region's edge see a different image) and scans every window of the frame at the
union of the candidates' sizes; the crop baseline's windows near a crop's edge see less context and
windows of overlapping crops are found twice; both take the biggest field contour's hull with a
square dilation and keep blobs by contour area. The pipeline scans, on the unmasked frame, the
windows inside each candidate's grown box at that candidate's sizes, groups all of them with
OpenCV's rule, and takes the largest field regions by pixel count with an elliptic margin.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.evaluate.baseline import cv2_ahcc
from ahcc_native.pipeline.color import PROFILES
from ahcc_native.pipeline.detector import DEFAULT_MODEL
from benchlib import alternate_medians, needs_cv2_cascade, record, vga_frames

FRAMES = vga_frames()
PROFILE = "indoor"


@needs_cv2_cascade
@pytest.mark.parametrize("side", ["native", "cv2_masked", "cv2_crops"])
def test_pipeline(benchmark, side: str) -> None:
    benchmark.group = "pipeline"
    frame = FRAMES[sorted(FRAMES)[-1]]
    clf = cv2.CascadeClassifier(str(DEFAULT_MODEL))
    det = an.Detector(profile=PROFILE)
    prof = PROFILES[PROFILE]
    fn = (lambda: det.detect(frame)) if side == "native" else (lambda: cv2_ahcc(frame, clf, prof, scan=side[4:]))
    out = benchmark(fn)
    assert out == fn()  # the timed calls return what a plain call returns (no state carried between frames)
    if side == "native":
        assert out == an.detect(frame, profile=PROFILE)


@needs_cv2_cascade
@pytest.mark.ratio
def test_pipeline_ratio() -> None:
    clf = cv2.CascadeClassifier(str(DEFAULT_MODEL))
    det = an.Detector(profile=PROFILE)
    prof = PROFILES[PROFILE]
    rows = {}
    ratios, crop_ratios = [], []
    for name, frame in sorted(FRAMES.items()):
        t = alternate_medians({"native": lambda: det.detect(frame),
                               "masked": lambda: cv2_ahcc(frame, clf, prof, scan="masked"),
                               "crops": lambda: cv2_ahcc(frame, clf, prof, scan="crops")}, rounds=7, warmup=1)
        ours = det.detect(frame)
        masked = cv2_ahcc(frame, clf, prof, scan="masked")
        crops = cv2_ahcc(frame, clf, prof, scan="crops")
        ratios.append(t["masked"] / t["native"])
        crop_ratios.append(t["crops"] / t["native"])
        rows[name] = {"native_ms": round(1e3 * t["native"], 2), "cv2_masked_ms": round(1e3 * t["masked"], 2),
                      "cv2_crops_ms": round(1e3 * t["crops"], 2), "ratio": round(ratios[-1], 2),
                      "ratio_crops": round(crop_ratios[-1], 2), "native_detections": len(ours),
                      "cv2_masked_detections": len(masked), "cv2_crops_detections": len(crops),
                      "native_boxes": [(d.x, d.y, d.w, d.h) for d in ours][:5],
                      "cv2_masked_boxes": [tuple(b[:4]) for b in masked][:5],
                      "cv2_crops_boxes": [tuple(b[:4]) for b in crops][:5]}
    ratio = float(np.median(ratios))
    record("pipeline", {"model": DEFAULT_MODEL.name, "profile": PROFILE, "frames": rows, "median_ratio": round(ratio, 2),
                        "median_ratio_crops": round(float(np.median(crop_ratios)), 2),
                        "min_ratio": round(float(np.min(ratios)), 2),
                        "median_native_ms": float(np.median([r["native_ms"] for r in rows.values()])),
                        "median_cv2_masked_ms": float(np.median([r["cv2_masked_ms"] for r in rows.values()])),
                        "median_cv2_crops_ms": float(np.median([r["cv2_crops_ms"] for r in rows.values()])),
                        "target": 5.0})
    assert ratio >= 5.0, f"detect() is {ratio:.2f}x Algorithm 2 (cv2, masked detectMultiScale), target 5x"
