#!/usr/bin/env python3
"""The candidate window budget of a fitted model, chosen on its validation frames (never held-out ones).

For each budget (``--budgets``) and rank of capped cells (``dense``, ``compact``), the bundled model
runs with its candidate rule changed to that budget on the validation part of its training frames
(the same 80 / 20 seeded split ``ahcc fit`` made: ``fit.fit_split`` of the frames
``make_models.fitted_items`` names), scored at object level (IoU >= 0.5), and on the bundled 640x480 sample
frames for the time (median over the frames of the median of 5 calls, single thread, every
configuration timed in turn, ``--rounds`` times). Prints one row per configuration; ``--json`` writes them.

Usage: python scripts/tune_budget.py msl [--budgets 120000 60000 30000 20000 10000] [--rounds 2]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path
from typing import Any, Dict, List

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT / "bench"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("model")
    ap.add_argument("--budgets", nargs="+", type=float, default=[120000, 60000, 30000, 20000, 10000])
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()

    import cv2

    import ahcc_native as an
    from ahcc_native.data import datasets
    from ahcc_native.evaluate.metrics import run, summarise
    from ahcc_native.train.fit import FitOptions, fit_split
    from benchlib import vga_frames
    from make_models import fitted_items

    cv2.setNumThreads(1)
    items: List[Any] = fitted_items(a.model)
    opt = FitOptions()
    _, val = fit_split(items, opt.val_fraction, opt.seed)
    base = an.Detector(model=a.model)
    configs = [(b, r) for b in a.budgets for r in ("dense", "compact")]
    dets = {c: an.Detector(model=a.model, candidates=dataclasses.replace(base.candidates, max_windows=c[0], rank=c[1]))
            for c in configs}
    frames = list(vga_frames().values())
    times: Dict[Any, List[float]] = {c: [] for c in configs}
    for _ in range(a.rounds):
        for c in configs:
            per = []
            for f in frames:
                dets[c].detect(f)
                ts = []
                for _ in range(5):
                    t = time.perf_counter()
                    dets[c].detect(f)
                    ts.append(time.perf_counter() - t)
                per.append(float(np.median(ts)))
            times[c].append(1e3 * float(np.median(per)))
    rows = []
    print(f"{a.model}: {len(val)} validation frames, {sum(len(it.boxes) for it in val)} balls")
    for c in configs:
        recs = run(val, dets[c].detect, show_progress=False)
        o = summarise(recs)["object"]
        ms = np.asarray([r.ms for r in recs])
        row = {"max_windows": c[0], "rank": c[1], "precision": round(float(o["precision"]), 4),
               "recall": round(float(o["recall"]), 4), "f1": round(float(o["f1"]), 4),
               "bundled_frame_median_ms": [round(t, 2) for t in times[c]],
               "validation_median_ms": round(float(np.median(ms)), 2), "validation_p95_ms": round(float(np.percentile(ms, 95)), 2)}
        rows.append(row)
        print(json.dumps(row), flush=True)
    if a.json:
        a.json.write_text(json.dumps({"model": a.model, "rows": rows, "date": time.strftime("%Y-%m-%d")}, indent=1))


if __name__ == "__main__":
    main()
