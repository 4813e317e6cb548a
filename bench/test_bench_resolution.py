"""detect()'s cost against the frame size (issue 17): 320x240, 640x480, 1280x720 and 1920x1080.

No labelled set here has frames above 640x480, so each bundled 640x480 sample frame is resized
(``cv2.INTER_AREA`` down, ``cv2.INTER_LINEAR`` up; 16:9 sizes from the frame's middle 640x360
band) to every size: the same scene at more pixels, with balls, lines and crowds as many times
larger. That is a cost curve, not an accuracy figure (an upscaled frame is smoother than a camera's).

Targets (``ratio`` marker): the median per frame of ``white`` at 1920x1080 at or below 8 ms, and
for every bundled model the cost growing less than the pixel count (median at 1920x1080 below
6.75x the median at 640x480). Single thread, each frame the median of 5 calls after one warm-up.
Results in ``out/bench/resolution.json`` with the machine and date.
"""

from __future__ import annotations

from typing import Dict, List, Tuple

import cv2
import numpy as np
import pytest

import ahcc_native as an
from benchlib import record, vga_frames
from test_bench_models import _frame_ms

SIZES: Tuple[Tuple[int, int], ...] = ((320, 240), (640, 480), (1280, 720), (1920, 1080))
WHITE_1080P_MS = 8.0


def _resized(img: np.ndarray, size: Tuple[int, int]) -> np.ndarray:
    w, h = size
    if w * 3 != h * 4:  # 16:9: the frame's middle 640x360 band
        img = img[60:420]
    interp = cv2.INTER_AREA if w < img.shape[1] else cv2.INTER_LINEAR
    return img if (w, h) == (img.shape[1], img.shape[0]) else cv2.resize(img, (w, h), interpolation=interp)


@pytest.mark.ratio
def test_cost_against_frame_size() -> None:
    cv2.setNumThreads(1)
    frames = vga_frames()
    doc: Dict[str, Dict[str, float]] = {}
    failures: List[str] = []
    for m in an.models():
        if m.status == "prototype":
            continue
        det = an.Detector(model=m.name)
        row = {f"{w}x{h}": round(float(np.median([_frame_ms(det, _resized(f, (w, h))) for f in frames.values()])), 2)
               for w, h in SIZES}
        doc[m.name] = row
        growth = row["1920x1080"] / row["640x480"]
        if growth >= 1920 * 1080 / (640 * 480):
            failures.append(f"{m.name}: 1920x1080 costs {growth:.2f}x 640x480 (the pixel count is 6.75x)")
    if doc.get("white", {}).get("1920x1080", 0.0) > WHITE_1080P_MS:
        failures.append(f"white: median {doc['white']['1920x1080']:.2f} ms at 1920x1080 (> {WHITE_1080P_MS})")
    record("resolution", {"median_ms": doc, "frames": len(frames), "cv2": cv2.__version__, "failures": failures})
    assert not failures, "; ".join(failures)
