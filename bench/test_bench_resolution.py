"""detect()'s cost against the frame size (issue 17): 320x240, 640x480, 1280x720 and 1920x1080.

No labelled set here has frames above 640x480, so each bundled 640x480 sample frame is resized
(``cv2.INTER_AREA`` down, ``cv2.INTER_LINEAR`` up; 16:9 sizes from the frame's middle 640x360
band) to every size: the same scene at more pixels, with balls, lines and crowds as many times
larger. That is a cost curve, not an accuracy figure (an upscaled frame is smoother than a camera's).

Each model runs twice: as shipped (colour, field and candidates on the analysis image, whose scale
``analysis_scale_for`` picks from the frame's size: 2 at 1280x720, 3 at 1920x1080) and with
``analysis_scale=1`` (every stage at full resolution, the pipeline before the analysis image), so the
gain is measured in one process. The targets are on the shipped pipeline.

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
    full_res: Dict[str, Dict[str, float]] = {}
    failures: List[str] = []
    for m in an.models():
        if m.status == "prototype":
            continue
        for scale, out in ((None, doc), (1, full_res)):
            det = an.Detector(model=m.name, analysis_scale=scale)
            out[m.name] = {f"{w}x{h}": round(float(np.median([_frame_ms(det, _resized(f, (w, h))) for f in frames.values()])), 2)
                           for w, h in SIZES}
        row = doc[m.name]
        growth = row["1920x1080"] / row["640x480"]
        if growth >= 1920 * 1080 / (640 * 480):
            failures.append(f"{m.name}: 1920x1080 costs {growth:.2f}x 640x480 (the pixel count is 6.75x)")
    # the per-pixel stages alone (colour, field hull, candidates; no cascade) of white at 1920x1080
    hd = [_resized(f, (1920, 1080)) for f in frames.values()]
    stage_ms = {scale: round(float(np.median([_frame_ms(an.Detector(model="white", stages=("hull", "hsv"),
                                                                     analysis_scale=scale), f) for f in hd])), 2)
                for scale in (None, 1)}
    if doc.get("white", {}).get("1920x1080", 0.0) > WHITE_1080P_MS:
        failures.append(f"white: median {doc['white']['1920x1080']:.2f} ms at 1920x1080 (> {WHITE_1080P_MS})")
    record("resolution", {"median_ms": doc, "median_ms_full_resolution": full_res,
                          "white_hull_hsv_1920x1080_ms": {"analysis image": stage_ms[None], "full resolution": stage_ms[1]},
                          "frames": len(frames), "cv2": cv2.__version__, "failures": failures})
    assert not failures, "; ".join(failures)
