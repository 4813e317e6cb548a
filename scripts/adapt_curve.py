#!/usr/bin/env python3
"""What a few labelled frames buy: ``ahcc fit --init MODEL`` on N frames of a set (``make adapt-curve``).

For each N, N evenly spaced frames of the set's training split (index % 5 != 4, sorted by name) are
linked into a YOLO folder under ``out/adapt/``, the model is adapted to them (``fit(..., init=MODEL)``:
its cascade kept, everything else learned), and the result is scored on the set's held-out split
(index % 5 == 4), object level, IoU >= 0.5. Prints one JSON line per N and writes
``out/adapt/curve.json``.

Usage: python scripts/adapt_curve.py [--set robocup_msl] [--init white] [--frames 25 50 100]
"""

from __future__ import annotations

import argparse
import json
import shutil
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--set", default="robocup_msl", help="a YOLO set of shared/data")
    ap.add_argument("--init", default="white", help="the model to adapt")
    ap.add_argument("--frames", type=int, nargs="+", default=[25, 50, 100])
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    import cv2

    # the installed package (`make setup`), not the source tree, whose `_core` holds only type stubs
    from ahcc_native import Detector
    from ahcc_native.data import datasets
    from ahcc_native.evaluate.metrics import run, summarise
    from ahcc_native.train.fit import fit

    cv2.setNumThreads(1)
    root = DATA / a.set
    train = sorted(datasets.load(root).part("train"), key=lambda it: it.path.name)
    test = datasets.load(root).part("test")
    work = ROOT / "out" / "adapt"
    rows = []
    for n in a.frames:
        sub = work / f"{a.set}_{n}"
        if sub.exists():
            shutil.rmtree(sub)
        (sub / "images").mkdir(parents=True)
        (sub / "labels").mkdir()
        (sub / "classes.txt").write_text("ball\n")
        for k in range(n):
            it = train[int(k * len(train) / n)]
            (sub / "images" / it.path.name).symlink_to(it.path.resolve())
            lines = [f"0 {(x + w / 2) / W:.6f} {(y + h / 2) / H:.6f} {w / W:.6f} {h / H:.6f}"
                     for W, H in [datasets.image_size(it.path)] for x, y, w, h in it.boxes.tolist()]
            (sub / "labels" / (it.path.stem + ".txt")).write_text("".join(ln + "\n" for ln in lines))
        t0 = time.perf_counter()
        r = fit([sub], work / f"model_{n}", init=a.init, threads=a.threads, progress=None)
        seconds = time.perf_counter() - t0
        recs = run(test, Detector(model=str(r.bundle)).detect, show_progress=False)
        o = summarise(recs)["object"]
        row = {"set": a.set, "split": "held-out (index % 5 == 4)", "init": a.init, "frames": n,
               "fit_seconds": round(seconds, 1), "precision": round(float(o["precision"]), 3),
               "recall": round(float(o["recall"]), 3), "f1": round(float(o["f1"]), 3),
               "median_ms": round(float(np.median([rec.ms for rec in recs])), 1)}
        rows.append(row)
        print(json.dumps(row), flush=True)
    (work / "curve.json").write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
