"""Hardening measurements (issue 7): RSS growth over 100,000 ``detect()`` calls, and throughput with
2 threads sharing one Detector on this 2-core machine.

Data: two bundled sample frames (``ahcc_native.data.sample_frames()``), ``orange_ball/68.jpg`` and
``soccer_posneg/file0DruCB.jpg``, shrunk to a quarter with ``INTER_AREA`` (120x160 and 160x120): each
has a ball the bundled model finds there (1 detection each), so every call runs all four stages
(hull, HSV, masked cascade, Hough), and a call takes about 2 ms, so that 100,000 calls fit in a few
minutes. Both tests are ``ratio`` (measurements, not part of ``make test``'s bench smoke); each writes
``out/bench/<name>.json``.

Leak rule (the issue's): after a warm-up of 5,000 calls, RSS (``/proc/self/statm``) may grow by less
than 1 MB over the next 100,000 calls. RSS is also sampled every 10,000 calls, so a slow, steady
leak shows as a trend in the JSON even when it stays under the limit. Python's own allocator keeps
freed blocks, so the figure is the process's, NumPy and OpenCV included.
"""

from __future__ import annotations

import os
import threading
import time
from typing import Dict, List

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.data import sample_frames
from benchlib import record

FRAME_NAMES = ("68.jpg", "file0DruCB.jpg")
WARMUP = 5_000
CALLS = 100_000


def small_frames() -> List[np.ndarray]:
    out = []
    for f in sample_frames():
        if f.name in FRAME_NAMES:
            img = cv2.imread(str(f), cv2.IMREAD_COLOR)
            out.append(cv2.resize(img, None, fx=0.25, fy=0.25, interpolation=cv2.INTER_AREA))
    assert len(out) == len(FRAME_NAMES)
    return out


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


@pytest.mark.ratio
def test_rss_growth_over_100k_detect_calls() -> None:
    frames = small_frames()
    expected = [an.detect(f) for f in frames]
    assert all(len(e) >= 1 for e in expected), "each frame must give a detection (all stages run)"
    for k in range(WARMUP):
        an.detect(frames[k % 2])
    start = rss_bytes()
    samples: List[int] = []
    t0 = time.perf_counter()
    for k in range(CALLS):
        d = an.detect(frames[k % 2])
        if k % 10_000 == 9_999:
            assert d == expected[k % 2]
            samples.append(rss_bytes())
    seconds = time.perf_counter() - t0
    growth = rss_bytes() - start
    record("hardening_rss", {
        "data": "bundled orange_ball/68.jpg and soccer_posneg/file0DruCB.jpg at 1/4 size (INTER_AREA), alternating",
        "calls": CALLS, "warmup_calls": WARMUP, "seconds": round(seconds, 1),
        "ms_per_call": round(1000 * seconds / CALLS, 3), "rss_start_mb": round(start / 2**20, 2),
        "rss_growth_kb": round(growth / 1024, 1), "rss_every_10k_mb": [round(s / 2**20, 2) for s in samples],
        "target": "growth < 1 MB"})
    assert growth < 2**20, f"RSS grew by {growth / 1024:.0f} KB over {CALLS} detect() calls"


def _throughput(det: an.Detector, frames: List[np.ndarray], threads: int, calls: int) -> float:
    """Frames per second when ``threads`` Python threads share ``det`` (calls split evenly)."""
    barrier = threading.Barrier(threads + 1)
    per = calls // threads
    expected = [det.detect(f) for f in frames]
    wrong: List[int] = []

    def work(k: int) -> None:
        barrier.wait()
        for i in range(per):
            j = (i + k) % len(frames)
            if det.detect(frames[j]) != expected[j]:
                wrong.append(j)

    ts = [threading.Thread(target=work, args=(k,)) for k in range(threads)]
    for t in ts:
        t.start()
    barrier.wait()
    t0 = time.perf_counter()
    for t in ts:
        t.join()
    fps = per * threads / (time.perf_counter() - t0)
    assert not wrong, f"{len(wrong)} calls from {threads} threads differ from the single-threaded result"
    return fps


@pytest.mark.ratio
def test_throughput_two_threads_on_two_cores() -> None:
    """One shared Detector; 1 thread vs 2 threads (each its own frames), and the cascade's own
    ``num_threads=2`` inside one thread; rounds alternated, medians."""
    frames = small_frames()
    vga = []
    for f in sample_frames():
        if f.name in FRAME_NAMES:
            img = cv2.imread(str(f), cv2.IMREAD_COLOR)
            vga.append(img if img.shape[:2] == (480, 640) else cv2.rotate(img, cv2.ROTATE_90_CLOCKWISE))
    det1, det2 = an.Detector(num_threads=1), an.Detector(num_threads=2)
    res: Dict[str, Dict[str, List[float]]] = {}
    for label, fr, calls in (("quarter", frames, 2000), ("vga", vga, 60)):
        r: Dict[str, List[float]] = {"1 thread": [], "2 threads": [], "1 thread, num_threads=2": []}
        for _ in range(5):
            r["1 thread"].append(_throughput(det1, fr, 1, calls))
            r["2 threads"].append(_throughput(det1, fr, 2, calls))
            r["1 thread, num_threads=2"].append(_throughput(det2, fr, 1, calls))
        res[label] = r
    med = {label: {k: round(float(np.median(v)), 1) for k, v in r.items()} for label, r in res.items()}
    load = os.getloadavg()
    record("hardening_threads", {
        "data": "bundled orange_ball/68.jpg and soccer_posneg/file0DruCB.jpg: 1/4 size, and 640x480 (rotated)",
        "frames_per_second_median_of_5": med,
        "speedup_2_threads": {label: round(m["2 threads"] / m["1 thread"], 2) for label, m in med.items()},
        "speedup_num_threads_2": {label: round(m["1 thread, num_threads=2"] / m["1 thread"], 2) for label, m in med.items()},
        "cpus": os.cpu_count(), "load_average_after": [round(v, 2) for v in load],
        "note": "the machine's 2 cores are shared with other work; see load_average_after"})
