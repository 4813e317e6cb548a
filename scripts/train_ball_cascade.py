#!/usr/bin/env python3
"""Train the ball cascade with ``ahcc_native.train.cascade`` (the paper's preset) and score it on held-out frames.

Data (``shared/data``; licences in ``python/ahcc_native/models/MODELS.md``), TRAINING split only
(``datasets.split``: in each folder, sorted by name, index % 5 == 4 is held out):
  positives  robocup_msl YOLO ball boxes and orange_ball mask boxes (longer side >= 12 px), cropped
             to 24x24 by ``samples.make_samples``: the first copy of each box plain, the rest with the
             paper's augmentation (rotation +-20 deg, flip p=0.5, brightness/contrast +-15 %,
             noise sigma 5, scale 0.8-1.2), seeded;
  negatives  soccer_posneg/negative training images, plus the ball-free strips (left, right, above,
             below every labelled ball, half a ball's size away) of the robocup_msl and orange_ball
             training frames.
Evaluation on the HELD-OUT frames of robocup_msl and orange_ball: ``ahcc_native.CascadeClassifier``
(identical detections to cv2 4.x), scale factor 1.1, 3 neighbours, min size 24x24; a detection
matches a ball when IoU >= 0.5 with the squared label box (one-to-one); recall over the balls with a
side >= 24 px (the window; smaller ones cannot be found at min size 24) and over all balls; false
positives per image = unmatched detections / images.

Usage: python scripts/train_ball_cascade.py [--out DIR] [--model FILE] [--stages 20 --max-depth 3 ...]
       python scripts/train_ball_cascade.py --evaluate-only [--model FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Dict, List, Tuple

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from make_proto_cascade import iou, square  # noqa: E402  (one definition of the box rules)

DATA = ROOT.parent / "shared" / "data"
MODEL = ROOT / "python" / "ahcc_native" / "models" / "ball_haar.xml"
SEED = 20240602
WIN = 24


def _sets(data: Path) -> Dict[str, list]:
    from ahcc_native.data import datasets

    return {"robocup_msl": datasets.load(data / "robocup_msl").items,
            "orange_ball": datasets.load(data / "orange_ball").items,
            "soccer_negative": [it for it in datasets.load(data / "soccer_posneg").items if it.label is False]}


def ball_free_strips(grey: np.ndarray, boxes: np.ndarray) -> List[np.ndarray]:
    """The parts of a frame left, right, above and below all its balls (each grown by half its size)."""
    H, W = grey.shape
    if len(boxes) == 0:
        return [grey]
    m = np.maximum(boxes[:, 2], boxes[:, 3]) // 2
    x0 = int(max(0, (boxes[:, 0] - m).min()))
    y0 = int(max(0, (boxes[:, 1] - m).min()))
    x1 = int(min(W, (boxes[:, 0] + boxes[:, 2] + m).max()))
    y1 = int(min(H, (boxes[:, 1] + boxes[:, 3] + m).max()))
    parts = [grey[:, :x0], grey[:, x1:], grey[:y0, :], grey[y1:, :]]
    return [np.ascontiguousarray(p) for p in parts if p.shape[0] >= WIN and p.shape[1] >= WIN]


def training_data(data: Path, count: int) -> Tuple[np.ndarray, List[np.ndarray], Dict[str, int]]:
    from ahcc_native.data import datasets
    from ahcc_native.train.samples import make_samples

    sets = _sets(data)
    train = {k: datasets.split(v, "train") for k, v in sets.items()}
    pos_items = train["robocup_msl"] + train["orange_ball"]
    pos = make_samples(pos_items, (WIN, WIN), count=count, seed=SEED, min_size=12)
    bgs: List[np.ndarray] = []
    for it in train["soccer_negative"]:
        bgs.append(datasets.read_image(it.path, grey=True))
    for it in pos_items:
        bgs += ball_free_strips(datasets.read_image(it.path, grey=True), it.boxes)
    boxes = sum(int((np.maximum(it.boxes[:, 2], it.boxes[:, 3]) >= 12).sum()) for it in pos_items)
    info = {"train_frames_msl": len(train["robocup_msl"]), "train_frames_orange": len(train["orange_ball"]),
            "train_negative_images": len(train["soccer_negative"]), "positive_boxes": boxes, "positives": len(pos),
            "background_images": len(bgs)}
    return pos, bgs, info


def evaluate(data: Path, model: Path) -> Dict[str, object]:
    from ahcc_native import CascadeClassifier
    from ahcc_native.data import datasets

    clf = CascadeClassifier(model)
    res: Dict[str, object] = {}
    for name in ("robocup_msl", "orange_ball"):
        items = datasets.split(_sets(data)[name], "test")
        n_img = fp = 0
        hit = {"all": 0, "ge24": 0}
        tot = {"all": 0, "ge24": 0}
        t0 = time.perf_counter()
        for it in items:
            g = datasets.read_image(it.path, grey=True)
            det = [tuple(int(v) for v in d) for d in clf.detect_multi_scale(g, 1.1, 3, (WIN, WIN))]
            used: set = set()
            for b in it.boxes:
                sq = square(tuple(int(v) for v in b), g.shape[:2])
                big = max(int(b[2]), int(b[3])) >= WIN
                j = next((j for j, d in enumerate(det) if j not in used and iou(sq, d) >= 0.5), None)
                tot["all"] += 1
                tot["ge24"] += big
                if j is not None:
                    used.add(j)
                    hit["all"] += 1
                    hit["ge24"] += big
            fp += len(det) - len(used)
            n_img += 1
        res[name] = {"held_out_images": n_img, "balls": tot["all"], "balls_ge24": tot["ge24"],
                     "recall_ge24": round(hit["ge24"] / tot["ge24"], 3) if tot["ge24"] else None,
                     "recall_all": round(hit["all"] / tot["all"], 3) if tot["all"] else None,
                     "false_positives_per_image": round(fp / max(n_img, 1), 2),
                     "seconds": round(time.perf_counter() - t0, 1)}
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=DATA)
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "ball_haar")
    ap.add_argument("--model", type=Path, default=MODEL)
    ap.add_argument("--positives", type=int, default=2000, help="samples to crop (boxes cycled, augmented after the first copy)")
    ap.add_argument("--num-pos", type=int, default=None)
    ap.add_argument("--num-neg", type=int, default=3000)
    ap.add_argument("--stages", type=int, default=20)
    ap.add_argument("--max-depth", type=int, default=3)
    ap.add_argument("--max-weak", type=int, default=100)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--evaluate-only", action="store_true")
    a = ap.parse_args()
    if not a.evaluate_only:
        from ahcc_native.train.cascade import train_cascade

        pos, bgs, info = training_data(a.data, a.positives)
        print(json.dumps(info), flush=True)
        r = train_cascade(pos, bgs, a.out, preset="paper", stages=a.stages, max_depth=a.max_depth, max_weak=a.max_weak,
                          num_pos=a.num_pos, num_neg=a.num_neg, threads=a.threads, seed=SEED)
        a.model.parent.mkdir(parents=True, exist_ok=True)
        a.model.write_bytes(r.cascade.read_bytes())
        print(json.dumps({"stages": len(r.stages), "weak": sum(s.weak for s in r.stages), "stop": r.stop,
                          "seconds": r.seconds}), flush=True)
    print(json.dumps(evaluate(a.data, a.model), indent=1))


if __name__ == "__main__":
    main()
