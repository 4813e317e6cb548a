"""Benchmark helpers: real 640x480 frames, OpenCV's cascades, the timing protocol.

Protocol (DESIGN.md, Measuring): both sides single-threaded (cv2.setNumThreads(1), num_threads=1),
same frame and parameters, calls alternated, medians compared; results are asserted equal.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Callable, Dict, List, Tuple

import cv2
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from support import cascade, needs_cv2_cascade, rect_set  # noqa: E402,F401

from ahcc_native.evaluate.bench import machine  # noqa: E402,F401 - one definition, in the package

SAMPLES = ROOT / "python" / "ahcc_native" / "data" / "samples"
MODELS = ROOT / "python" / "ahcc_native" / "models"
RESULTS = ROOT / "out" / "bench"


def vga_frames() -> Dict[str, np.ndarray]:
    """The bundled real frames as 640x480 BGR (portrait NAO frames are rotated)."""
    out: Dict[str, np.ndarray] = {}
    for f in sorted(SAMPLES.glob("soccer_posneg/*.jpg")) + sorted(SAMPLES.glob("orange_ball/*.jpg")):
        img = cv2.imread(str(f), cv2.IMREAD_COLOR)
        if img.shape[:2] == (640, 480):
            img = cv2.rotate(img, cv2.ROTATE_90_CLOCKWISE)
        if img.shape[:2] == (480, 640):
            out[f"{f.parent.name}/{f.name}"] = img
    assert len(out) >= 4, "expected at least four 640x480 sample frames"
    return out


def blob_mask(shape: Tuple[int, int], fraction: float = 0.10, n: int = 3, seed: int = 0) -> np.ndarray:
    """A few compact discs (no overlap) covering `fraction` of the frame."""
    rng = np.random.default_rng(seed)
    h, w = shape
    r = int(round(np.sqrt(fraction * h * w / n / np.pi)))
    m = np.zeros(shape, np.uint8)
    centres: List[Tuple[int, int]] = []
    while len(centres) < n:
        c = (int(rng.integers(r, w - r)), int(rng.integers(r, h - r)))
        if all((c[0] - a) ** 2 + (c[1] - b) ** 2 > (2 * r + 2) ** 2 for a, b in centres):
            centres.append(c)
            cv2.circle(m, c, r, 255, -1)
    return m


def alternate_medians(fns: Dict[str, Callable[[], object]], rounds: int = 15, warmup: int = 2) -> Dict[str, float]:
    """Median seconds of each function, calls interleaved round by round."""
    for _ in range(warmup):
        for f in fns.values():
            f()
    times: Dict[str, List[float]] = {k: [] for k in fns}
    for _ in range(rounds):
        for k, f in fns.items():
            t = time.perf_counter()
            f()
            times[k].append(time.perf_counter() - t)
    return {k: float(np.median(v)) for k, v in times.items()}


def record(name: str, data: dict) -> None:
    RESULTS.mkdir(parents=True, exist_ok=True)
    data = dict(data, date=time.strftime("%Y-%m-%d"), machine=machine())
    (RESULTS / f"{name}.json").write_text(json.dumps(data, indent=2))
    print(f"\n{name}: " + json.dumps(data, indent=2))
