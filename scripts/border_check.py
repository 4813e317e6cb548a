"""Balls cut by the frame's edge on a labelled set's frames: which balls each model finds, by kind, and
what a border costs (docs/models.md, "Balls cut by the frame's edge").

For each model: the balls found (IoU >= 0.5, greedy one-to-one, best score first, as ``ahcc eval``)
per kind: cut by the frame's edge (``samples.is_cut``), 24 px and larger, 12-24 px, below 12 px. With
``--time``: the median time of ``detect()`` per frame for the first model with ``border=0`` and with
``border=P``, on the first 40 frames, three rounds in alternating order, single thread.

Usage: python scripts/border_check.py [--data shared/data/robocup_msl] [--part test] [--time 48] MODEL...
(a bundled model's name or a bundle folder, e.g. one written by ``ahcc fit ... --border auto``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Dict, List

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def kind_of(box: List[int], width: int, height: int) -> str:
    from ahcc_native.train.samples import is_cut

    s = max(box[2], box[3])
    if is_cut(box, width, height):
        return "cut by the edge"
    return ">= 24 px" if s >= 24 else ("12-24 px" if s >= 12 else "< 12 px")


def found_by_kind(model: str, items: List[object]) -> Dict[str, List[int]]:
    import cv2

    from ahcc_native import Detector
    from ahcc_native.evaluate.metrics import iou_matrix

    det = Detector(model=model)
    out: Dict[str, List[int]] = {}
    for it in items:
        img = cv2.imread(str(it.path))  # type: ignore[attr-defined]
        H, W = img.shape[:2]
        dets = det.detect(img)
        boxes = it.boxes  # type: ignore[attr-defined]
        hit = np.zeros(len(boxes), bool)
        if dets and len(boxes):
            iou = iou_matrix(np.asarray([(d.x, d.y, d.w, d.h) for d in dets], np.float64), boxes)
            for k in np.argsort([-d.score for d in dets], kind="stable"):
                free = np.where(hit, -1.0, iou[k])
                j = int(np.argmax(free))
                if free[j] >= 0.5:
                    hit[j] = True
        for b, h in zip(boxes.tolist(), hit):
            acc = out.setdefault(kind_of(b, W, H), [0, 0])
            acc[0] += int(h)
            acc[1] += 1
    return out


def border_cost(model: str, items: List[object], border: int) -> Dict[int, float]:
    import cv2

    from ahcc_native import Detector

    imgs = [cv2.imread(str(it.path)) for it in items[:40]]  # type: ignore[attr-defined]
    dets = {P: Detector(model=model, border=P) for P in (0, border)}
    times: Dict[int, List[float]] = {0: [], border: []}
    for rnd in range(3):
        for P in ((0, border) if rnd % 2 == 0 else (border, 0)):
            for img in imgs:
                t = time.perf_counter()
                dets[P].detect(img)
                times[P].append(time.perf_counter() - t)
    return {P: 1000.0 * float(np.median(v)) for P, v in times.items()}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("models", nargs="+")
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data" / "robocup_msl")
    ap.add_argument("--part", choices=("train", "test", "all"), default="test")
    ap.add_argument("--time", type=int, default=0, metavar="P", help="also time the first model with border=P")
    a = ap.parse_args()
    import cv2

    from ahcc_native.data import datasets

    cv2.setNumThreads(1)
    items = datasets.load(a.data).part(a.part)
    for m in a.models:
        f = found_by_kind(m, items)
        print(m, a.part, ", ".join(f"{k}: {v[0]} of {v[1]}" for k, v in sorted(f.items())))
    if a.time:
        t = border_cost(a.models[0], items, a.time)
        print(f"{a.models[0]}: median {t[0]:.2f} ms with border 0, {t[a.time]:.2f} ms with border {a.time} "
              f"({t[a.time] / t[0]:.2f}x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
