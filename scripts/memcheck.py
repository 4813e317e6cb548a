"""Valgrind memcheck over a short detect + train run; passes when no error and no definitely-lost
block has a frame in the package's native module.

    python scripts/memcheck.py            # runs itself under valgrind (make valgrind)
    python scripts/memcheck.py --workload # the workload alone

The workload: every native kernel once on small real frames (the bundled samples at 1/4 size),
``detect()`` 20 times, a shared ``CascadeClassifier`` from 2 threads, and a 2-stage 12x12 HAAR
training run (2 trainer threads) on crops of the same frames. Valgrind reports CPU features without
AVX-512, so the package's run-time dispatch picks the AVX2 kernels (``AHCC_SIMD=avx2`` is set as
well; the AVX-512 file is compiled but never entered, which is what a ``-DAHCC_AVX512=OFF`` build
would give). ``PYTHONMALLOC=malloc`` so that valgrind sees every allocation.

Reports in CPython, NumPy or OpenCV themselves (no frame of ours in the stack) are counted and
printed as a total but do not fail the check: they are not this package's to fix, and CPython keeps
module state until exit by design.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OURS = re.compile(r"_core\.cpython|ahcc::")


def workload() -> None:
    import cv2
    import numpy as np

    import ahcc_native as an
    from ahcc_native.data import sample_frames
    from ahcc_native.pipeline.detector import DEFAULT_MODEL
    from ahcc_native.train.cascade import train_cascade

    frames = [cv2.resize(cv2.imread(str(f)), None, fx=0.25, fy=0.25, interpolation=cv2.INTER_AREA)
              for f in sample_frames() if f.name in ("68.jpg", "file0DruCB.jpg", "144.jpg")]
    greys = [cv2.cvtColor(f, cv2.COLOR_BGR2GRAY) for f in frames]
    found = 0
    for k in range(20):
        found += len(an.detect(frames[k % len(frames)]))
    clf = an.CascadeClassifier(DEFAULT_MODEL)
    out = []
    ts = [threading.Thread(target=lambda g=g: out.append(clf.detect_multi_scale(g, 1.1, 0, mask=(g > 90).astype(np.uint8),
                                                                              num_threads=2))) for g in greys[:2]]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    g = greys[0]
    an.integral(g)
    an.resize_linear_exact(g, (37, 23))
    an.resize_linear_exact(g[:, :5], (7, 60))
    an.hough_circles(g, 1.0, 20.0, 100.0, 15.0, 3, 30)
    an.field_mask(frames[0])
    an.hsv_mask(frames[1], (10, 60, 60), (35, 255, 255))
    an.group_rectangles(np.concatenate(out), 2, 0.2)
    sys.path.insert(0, str(ROOT / "fuzz"))
    from fuzzlib import tiny_positives

    pos = tiny_positives(greys, 40)
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        r = train_cascade(pos, greys, d, stages=2, width=12, height=12, num_pos=30, num_neg=40,
                          max_weak=3, threads=2, progress=None)
        an.CascadeClassifier(r.cascade).detect_multi_scale(greys[1], 1.2, 1)
    print(f"workload done: {found} detections over 20 detect() calls, {len(r.stages)} stages trained", flush=True)


def main() -> int:
    if "--workload" in sys.argv:
        workload()
        return 0
    log = ROOT / "out" / "valgrind" / "memcheck.log"
    log.parent.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, PYTHONMALLOC="malloc", AHCC_SIMD="avx2", OMP_NUM_THREADS="1")
    cmd = ["valgrind", "--tool=memcheck", "--leak-check=full", "--show-leak-kinds=definite",
           "--errors-for-leak-kinds=definite", "--num-callers=40", f"--log-file={log}", sys.executable, __file__, "--workload"]
    rc = subprocess.call(cmd, env=env, cwd=ROOT)
    text = log.read_text(errors="replace")
    blocks = re.split(r"\n==\d+== \n", text)
    ours = [b for b in blocks if OURS.search(b) and re.search(r"Invalid|uninitialised|definitely lost|Mismatched|overlap", b)]
    summary = re.findall(r"ERROR SUMMARY: (\d+) errors", text)
    lost = re.findall(r"definitely lost: ([\d,]+) bytes in ([\d,]+) blocks", text)
    print(f"valgrind exit {rc}; all reports: {summary[-1] if summary else '?'} errors; definitely lost "
          f"{lost[-1][0] + ' bytes' if lost else '0 bytes'} in total; with a frame of ours: {len(ours)} (log: {log})")
    for b in ours[:5]:
        print(b[:3000])
    return 1 if ours or rc != 0 else 0


if __name__ == "__main__":
    sys.exit(main())
