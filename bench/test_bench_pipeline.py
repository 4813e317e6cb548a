"""The AHCC pipeline against the paper's Algorithm 2 written with cv2 4.x calls, 640x480 real frames.

Baseline (cv2, single-threaded): cvtColor -> inRange (ball profile, field profile) -> findContours of
the field -> convexHull of the largest contours -> fillConvexPoly (+ dilate margin) -> candidates = ball
AND hull -> for each candidate blob, detectMultiScale on the blob's ROI crop (cv2 has no mask) ->
HoughCircles on each detection's patch. Same model, same profile. Target (issue): ``detect()`` at least
5x faster; the ratio test asserts it and records ``out/bench/pipeline.json``.
"""

from __future__ import annotations

from typing import List, Tuple

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.color import PROFILES
from ahcc_native.pipeline import DEFAULT_MODEL
from benchlib import alternate_medians, needs_cv2_cascade, record, vga_frames

FRAMES = vga_frames()
PROFILE = "indoor"


def algorithm2(clf: "cv2.CascadeClassifier", frame: np.ndarray) -> List[Tuple[int, int, int, int]]:
    hsv = cv2.cvtColor(frame, cv2.COLOR_BGR2HSV)
    gray = cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
    bp, fp = PROFILES[PROFILE], PROFILES["field"]
    ball = cv2.inRange(hsv, np.array(bp.lower, np.uint8), np.array(bp.upper, np.uint8))
    green = cv2.inRange(hsv, np.array(fp.lower, np.uint8), np.array(fp.upper, np.uint8))
    contours, _ = cv2.findContours(green, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    roi = np.zeros_like(green)
    if contours:
        areas = [cv2.contourArea(c) for c in contours]
        big = [c for c, a in zip(contours, areas) if a >= max(256, 0.2 * max(areas))]
        if big:
            cv2.fillConvexPoly(roi, cv2.convexHull(np.concatenate(big)), 255)
            roi = cv2.dilate(roi, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (33, 33)))
    cand = cv2.bitwise_and(ball, roi) if roi.any() else ball
    blobs, _ = cv2.findContours(cand, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    out = []
    H, W = gray.shape
    for b in blobs:
        x, y, w, h = cv2.boundingRect(b)
        if w * h < 12:
            continue
        gx, gy = w, h
        x0, y0, x1, y1 = max(x - gx, 0), max(y - gy, 0), min(x + w + gx, W), min(y + h + gy, H)
        for (dx, dy, dw, dh) in np.asarray(clf.detectMultiScale(gray[y0:y1, x0:x1], 1.1, 3, minSize=(24, 24))).reshape(-1, 4):
            patch = gray[y0 + dy:y0 + dy + dh, x0 + dx:x0 + dx + dw]
            c = cv2.HoughCircles(patch, cv2.HOUGH_GRADIENT, 1, max(dw, 1), param1=100, param2=15,
                                 minRadius=max(int(dw) // 4, 1), maxRadius=max(3 * int(dw) // 4, 2))
            if c is not None:
                out.append((int(x0 + dx), int(y0 + dy), int(dw), int(dh)))
    return out


@needs_cv2_cascade
@pytest.mark.parametrize("side", ["native", "cv2"])
def test_pipeline(benchmark, side: str) -> None:
    benchmark.group = "pipeline"
    frame = FRAMES[sorted(FRAMES)[-1]]
    clf = cv2.CascadeClassifier(str(DEFAULT_MODEL))
    det = an.Detector(profile=PROFILE)
    fn = (lambda: det.detect(frame)) if side == "native" else (lambda: algorithm2(clf, frame))
    out = benchmark(fn)
    assert isinstance(out, list)


@needs_cv2_cascade
@pytest.mark.ratio
def test_pipeline_ratio() -> None:
    clf = cv2.CascadeClassifier(str(DEFAULT_MODEL))
    det = an.Detector(profile=PROFILE)
    rows = {}
    ratios = []
    for name, frame in sorted(FRAMES.items()):
        t = alternate_medians({"native": lambda: det.detect(frame), "cv2": lambda: algorithm2(clf, frame)}, rounds=5, warmup=1)
        ours = det.detect(frame)
        theirs = algorithm2(clf, frame)
        ratios.append(t["cv2"] / t["native"])
        rows[name] = {"native_ms": round(1e3 * t["native"], 2), "cv2_ms": round(1e3 * t["cv2"], 2),
                      "ratio": round(ratios[-1], 2), "native_detections": len(ours), "cv2_detections": len(theirs),
                      "native_boxes": [(d.x, d.y, d.w, d.h) for d in ours][:5], "cv2_boxes": theirs[:5]}
    ratio = float(np.median(ratios))
    record("pipeline", {"model": DEFAULT_MODEL.name, "profile": PROFILE, "frames": rows, "median_ratio": round(ratio, 2),
                        "target": 5.0, "note": "color.py / hough.py are cv2 stand-ins until the native kernels merge"})
    assert ratio >= 5.0, f"detect() is {ratio:.2f}x Algorithm 2 (cv2), target 5x"
