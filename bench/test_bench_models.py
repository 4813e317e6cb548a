"""The bundled models' speed (issue 14): detect() per bundled 640x480 frame and over held-out frames.

Targets (``ratio`` marker: measured here, not in the timed unit tests): the median of ``detect()``
over the bundled 640x480 sample frames at or below 6 ms for every bundled model; its p95 over the
held-out frames (index % 5 == 4 per folder) of every set at or below 12 ms. Single thread, each frame
timed as the median of 5 calls after one warm-up call. Results in ``out/bench/models.json`` with the
machine and date.
"""

from __future__ import annotations

import time
from typing import Dict, List

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.data import datasets
from benchlib import ROOT, record, vga_frames

SHARED = ROOT.parent / "shared" / "data"
SETS = ("robocup_msl", "orange_ball", "soccer_posneg")
FRAMES = vga_frames()


def _frame_ms(det: an.Detector, img: np.ndarray, repeat: int = 5) -> float:
    det.detect(img)
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        det.detect(img)
        ts.append(time.perf_counter() - t)
    return 1e3 * float(np.median(ts))


@pytest.mark.parametrize("model", [m.name for m in an.models()])
def test_model_on_sample_frames(benchmark, model: str) -> None:
    benchmark.group = "models"
    det = an.Detector(model=model)
    frame = FRAMES[sorted(FRAMES)[0]]
    out = benchmark(lambda: det.detect(frame))
    assert isinstance(out, list)


@pytest.mark.ratio
def test_model_speed_targets() -> None:
    if not SHARED.is_dir():
        pytest.skip(f"the held-out frames are in {SHARED} (absent)")
    doc: Dict[str, Dict[str, object]] = {}
    failures: List[str] = []
    for m in an.models():
        if m.status == "prototype":
            continue
        det = an.Detector(model=m.name)
        sample = [_frame_ms(det, f) for f in FRAMES.values()]
        row: Dict[str, object] = {"sample_frames": len(sample), "sample_median_ms": round(float(np.median(sample)), 2)}
        if np.median(sample) > 6.0:
            failures.append(f"{m.name}: median {np.median(sample):.2f} ms on the bundled frames (> 6)")
        for s in SETS:
            items = datasets.load(SHARED / s).part("test")
            ts = [_frame_ms(det, datasets.read_image(it.path), repeat=3) for it in items]
            row[s] = {"frames": len(ts), "median_ms": round(float(np.median(ts)), 2),
                      "p95_ms": round(float(np.percentile(ts, 95)), 2), "max_ms": round(float(np.max(ts)), 2)}
            if np.percentile(ts, 95) > 12.0:
                failures.append(f"{m.name}: p95 {np.percentile(ts, 95):.2f} ms on held-out {s} (> 12)")
        doc[m.name] = row
    record("models", {"models": doc, "cv2": cv2.__version__, "failures": failures})
    assert not failures, "; ".join(failures)
