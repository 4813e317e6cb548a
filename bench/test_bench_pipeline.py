"""The AHCC pipeline against the paper's Algorithm 2 written with cv2 4.x calls, 640x480 real frames.

Baseline: :func:`ahcc_native.baseline.cv2_ahcc` (cvtColor, inRange, findContours, convexHull,
fillConvexPoly, detectMultiScale on each candidate's crop, HoughCircles on each window's patch; its
docstring lists the steps). Same model (the bundled default), same profile, same sizes and Hough
parameters, both single-threaded. Target (issue 3): ``detect()`` at least 5x faster. The ratio test
records ``out/bench/pipeline.json`` with per-frame times and both sides' detections.

Why the detections differ: the baseline runs the cascade on each blob's crop (a window near a crop's
edge sees less context and windows of overlapping crops are found twice), takes the biggest field
contour's hull with a square dilation, and keeps blobs by contour area; the pipeline runs one masked
scan over the frame (a window counts when its centre is on a candidate), OpenCV's grouping over all
windows, and the largest field regions by pixel count with an elliptic margin.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.baseline import cv2_ahcc
from ahcc_native.color import PROFILES
from ahcc_native.pipeline import DEFAULT_MODEL
from benchlib import alternate_medians, needs_cv2_cascade, record, vga_frames

FRAMES = vga_frames()
PROFILE = "indoor"


@needs_cv2_cascade
@pytest.mark.parametrize("side", ["native", "cv2"])
def test_pipeline(benchmark, side: str) -> None:
    benchmark.group = "pipeline"
    frame = FRAMES[sorted(FRAMES)[-1]]
    clf = cv2.CascadeClassifier(str(DEFAULT_MODEL))
    det = an.Detector(profile=PROFILE)
    prof = PROFILES[PROFILE]
    fn = (lambda: det.detect(frame)) if side == "native" else (lambda: cv2_ahcc(frame, clf, prof))
    out = benchmark(fn)
    assert isinstance(out, list)


@needs_cv2_cascade
@pytest.mark.ratio
def test_pipeline_ratio() -> None:
    clf = cv2.CascadeClassifier(str(DEFAULT_MODEL))
    det = an.Detector(profile=PROFILE)
    prof = PROFILES[PROFILE]
    rows = {}
    ratios = []
    for name, frame in sorted(FRAMES.items()):
        t = alternate_medians({"native": lambda: det.detect(frame), "cv2": lambda: cv2_ahcc(frame, clf, prof)},
                              rounds=7, warmup=1)
        ours = det.detect(frame)
        theirs = cv2_ahcc(frame, clf, prof)
        ratios.append(t["cv2"] / t["native"])
        rows[name] = {"native_ms": round(1e3 * t["native"], 2), "cv2_ms": round(1e3 * t["cv2"], 2),
                      "ratio": round(ratios[-1], 2), "native_detections": len(ours), "cv2_detections": len(theirs),
                      "native_boxes": [(d.x, d.y, d.w, d.h) for d in ours][:5],
                      "cv2_boxes": [tuple(b[:4]) for b in theirs][:5]}
    ratio = float(np.median(ratios))
    record("pipeline", {"model": DEFAULT_MODEL.name, "profile": PROFILE, "frames": rows, "median_ratio": round(ratio, 2),
                        "median_native_ms": float(np.median([r["native_ms"] for r in rows.values()])),
                        "median_cv2_ms": float(np.median([r["cv2_ms"] for r in rows.values()])), "target": 5.0})
    assert ratio >= 5.0, f"detect() is {ratio:.2f}x Algorithm 2 (cv2), target 5x"
