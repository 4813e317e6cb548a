#!/usr/bin/env python3
"""Train the bundled prototype ball cascade (``python/ahcc_native/models/ball_proto.xml``).

A small, reproducible stand-in until the real trainer exists: a 24x24 HAAR cascade of boosted
stumps (Gentle AdaBoost, NumPy), trained on a seeded random subset of OpenCV's BASIC Haar features,
written in OpenCV's new traincascade XML layout so that ``cv2.CascadeClassifier`` (4.x) and
``ahcc_native.CascadeClassifier`` both load it.

Data (``shared/data``, see MODELS.md for licences):
  positives  orange_ball mask bounding boxes and robocup_msl YOLO class-0 boxes, squared, resized to
             24x24, with horizontal, vertical and both flips;
  negatives  random square crops without a ball from the same training frames (away from every
             labelled ball) and from soccer_posneg/negative; re-mined after each stage (only crops that
             the cascade so far accepts are kept, as opencv_traincascade does).
Held out (never seen by training): in each set, sorted by file name, every 5th file (index % 5 == 4),
plus every file that is also a bundled sample frame. ``--evaluate`` scores the written model on them.

Usage: python scripts/make_proto_cascade.py [--data DIR] [--out FILE] [--evaluate]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Dict, Iterator, List, Sequence, Tuple

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_DATA = ROOT.parent / "shared" / "data"
DEFAULT_OUT = ROOT / "python" / "ahcc_native" / "models" / "ball_proto.xml"
SAMPLES = ROOT / "python" / "ahcc_native" / "data" / "samples"

WIN = 24
SEED = 20240601
N_FEATURES = 1000
N_STAGES = 7
MAX_WEAK = 15
MIN_HIT = 0.995
MAX_FA = 0.5
NEG_PER_POS = 1.0
EVAL_IMAGES = 40
MIN_BALL = 12  # boxes smaller than this (pixels, longer side) are skipped as positives

Box = Tuple[int, int, int, int]


# --- data ------------------------------------------------------------------------------------

def sample_names() -> set:
    return {p.name.replace("neg_", "") for p in SAMPLES.glob("*/*.jpg")}


def split(files: Sequence[Path]) -> Tuple[List[Path], List[Path]]:
    """(train, held_out): every 5th file by sorted name, and the bundled samples, are held out."""
    samples = sample_names()
    train, held = [], []
    for i, f in enumerate(sorted(files)):
        (held if i % 5 == 4 or f.name in samples else train).append(f)
    return train, held


def orange_boxes(data: Path, img: Path) -> List[Box]:
    m = cv2.imread(str(data / "orange_ball" / "masks" / (img.stem + ".png")), cv2.IMREAD_GRAYSCALE)
    if m is None or not m.any():
        return []
    ys, xs = np.nonzero(m > 127)
    return [(int(xs.min()), int(ys.min()), int(xs.max() - xs.min() + 1), int(ys.max() - ys.min() + 1))]


def msl_boxes(data: Path, img: Path, shape: Tuple[int, int]) -> List[Box]:
    lab = data / "robocup_msl" / "labels" / (img.stem + ".txt")
    out: List[Box] = []
    if not lab.exists():
        return out
    H, W = shape
    for line in lab.read_text().split("\n"):
        p = line.split()
        if len(p) == 5 and p[0] == "0":
            cx, cy, w, h = (float(v) for v in p[1:])
            out.append((int(round((cx - w / 2) * W)), int(round((cy - h / 2) * H)), int(round(w * W)), int(round(h * H))))
    return out


def labelled_sets(data: Path) -> Dict[str, List[Tuple[Path, List[Box]]]]:
    """{"orange_ball": [(image, boxes)], "robocup_msl": [...], "soccer_negative": [(image, [])]}."""
    out: Dict[str, List[Tuple[Path, List[Box]]]] = {}
    ob = sorted((data / "orange_ball" / "images").glob("*.jpg"))
    out["orange_ball"] = [(f, orange_boxes(data, f)) for f in ob]
    ms = sorted((data / "robocup_msl" / "images").glob("*.jpg"))
    rows = []
    for f in ms:
        img = cv2.imread(str(f), cv2.IMREAD_GRAYSCALE)
        rows.append((f, msl_boxes(data, f, img.shape[:2])))
    out["robocup_msl"] = rows
    out["soccer_negative"] = [(f, []) for f in sorted((data / "soccer_posneg" / "negative").glob("*.jpg"))]
    return out


def square(b: Box, shape: Tuple[int, int]) -> Box:
    x, y, w, h = b
    s = max(w, h)
    cx, cy = x + w / 2, y + h / 2
    x0, y0 = int(round(cx - s / 2)), int(round(cy - s / 2))
    x0 = min(max(x0, 0), max(shape[1] - s, 0))
    y0 = min(max(y0, 0), max(shape[0] - s, 0))
    return x0, y0, min(s, shape[1]), min(s, shape[0])


def positives(items: Sequence[Tuple[Path, List[Box]]]) -> np.ndarray:
    crops = []
    for f, boxes in items:
        g = cv2.imread(str(f), cv2.IMREAD_GRAYSCALE)
        for b in boxes:
            if max(b[2], b[3]) < MIN_BALL:
                continue
            x, y, w, h = square(b, g.shape[:2])
            c = cv2.resize(g[y:y + h, x:x + w], (WIN, WIN), interpolation=cv2.INTER_AREA)
            crops += [c, c[:, ::-1], c[::-1, :], c[::-1, ::-1]]
    return np.ascontiguousarray(np.stack(crops))


def _overlaps(x: int, y: int, s: int, boxes: List[Box]) -> bool:
    for bx, by, bw, bh in boxes:
        m = max(bw, bh) // 2
        if x < bx + bw + m and bx - m < x + s and y < by + bh + m and by - m < y + s:
            return True
    return False


def negative_stream(items: Sequence[Tuple[Path, List[Box]]], rng: np.random.Generator, batch: int = 8000) -> Iterator[np.ndarray]:
    greys = [(cv2.imread(str(f), cv2.IMREAD_GRAYSCALE), boxes) for f, boxes in items]
    while True:
        crops = []
        while len(crops) < batch:
            g, boxes = greys[int(rng.integers(len(greys)))]
            H, W = g.shape
            # pyramid-like sizes: most windows small and unsmoothed, as a detector's scan sees them
            s = min(int(WIN * 1.1 ** int(rng.geometric(0.25) - 1)), min(H, W))
            x, y = int(rng.integers(0, W - s + 1)), int(rng.integers(0, H - s + 1))
            if _overlaps(x, y, s, boxes):
                continue
            c = g[y:y + s, x:x + s]
            crops.append(c if s == WIN else cv2.resize(c, (WIN, WIN), interpolation=cv2.INTER_LINEAR))
        yield np.stack(crops)


# --- features --------------------------------------------------------------------------------

def basic_features() -> List[List[Tuple[int, int, int, int, float]]]:
    """OpenCV traincascade's BASIC Haar set (x2, y2, x3, y3, x2y2) for a 24x24 window."""
    out = []
    for x in range(WIN):
        for y in range(WIN):
            for dx in range(1, WIN + 1):
                for dy in range(1, WIN + 1):
                    if x + 2 * dx <= WIN and y + dy <= WIN:
                        out.append([(x, y, 2 * dx, dy, -1.0), (x + dx, y, dx, dy, 2.0)])
                    if x + dx <= WIN and y + 2 * dy <= WIN:
                        out.append([(x, y, dx, 2 * dy, -1.0), (x, y + dy, dx, dy, 2.0)])
                    if x + 3 * dx <= WIN and y + dy <= WIN:
                        out.append([(x, y, 3 * dx, dy, -1.0), (x + dx, y, dx, dy, 3.0)])
                    if x + dx <= WIN and y + 3 * dy <= WIN:
                        out.append([(x, y, dx, 3 * dy, -1.0), (x, y + dy, dx, dy, 3.0)])
                    if x + 2 * dx <= WIN and y + 2 * dy <= WIN:
                        out.append([(x, y, 2 * dx, 2 * dy, -1.0), (x, y, dx, dy, 2.0), (x + dx, y + dy, dx, dy, 2.0)])
    return out


class FeatureTable:
    """Corner indices and weights of F features (up to 3 rects) into a flattened 25x25 integral."""

    def __init__(self, feats: List[List[Tuple[int, int, int, int, float]]]) -> None:
        F = len(feats)
        S = WIN + 1
        self.idx = np.zeros((3, 4, F), np.int64)
        self.w = np.zeros((3, F), np.float64)
        for j, rects in enumerate(feats):
            for k, (x, y, w, h, wt) in enumerate(rects):
                self.idx[k, :, j] = [y * S + x, y * S + x + w, (y + h) * S + x, (y + h) * S + x + w]
                self.w[k, j] = wt

    def values(self, ii: np.ndarray, nf: np.ndarray, cols: np.ndarray | None = None) -> np.ndarray:
        idx = self.idx if cols is None else self.idx[:, :, cols]
        w = self.w if cols is None else self.w[:, cols]
        v = np.zeros((ii.shape[0], idx.shape[2]), np.float64)
        for k in range(3):
            if not w[k].any():
                continue
            r = ii[:, idx[k, 0]] - ii[:, idx[k, 1]] - ii[:, idx[k, 2]] + ii[:, idx[k, 3]]
            v += r * w[k]
        return (v / nf[:, None]).astype(np.float32)


def integrals(crops: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Flattened 25x25 integrals and OpenCV's variance norm factor over the inner (1,1,22,22) rect."""
    c = crops.astype(np.float64)
    ii = np.zeros((len(c), WIN + 1, WIN + 1))
    ii[:, 1:, 1:] = c.cumsum(1).cumsum(2)
    inner = c[:, 1:WIN - 1, 1:WIN - 1]
    area = float((WIN - 2) ** 2)
    s = inner.sum((1, 2))
    q = (inner ** 2).sum((1, 2))
    nf = area * q - s * s
    nf = np.where(nf > 0, np.sqrt(np.maximum(nf, 0)), 1.0)
    return ii.reshape(len(c), -1), nf


# --- boosting --------------------------------------------------------------------------------

Stump = Tuple[int, float, float, float]  # feature, threshold, left (value < thr), right


def train_stage(X: np.ndarray, y: np.ndarray) -> Tuple[List[Stump], float]:
    """Gentle AdaBoost stumps until the false-alarm rate at MIN_HIT is <= MAX_FA (or MAX_WEAK)."""
    n, F = X.shape
    order = np.argsort(X, axis=0, kind="stable")
    Xs = np.take_along_axis(X, order, axis=0)
    valid = Xs[1:] > Xs[:-1]  # a split between rows i and i+1 exists only if their values differ
    thr_all = 0.5 * (Xs[1:] + Xs[:-1])
    w = np.where(y > 0, 0.5 / (y > 0).sum(), 0.5 / (y < 0).sum())
    score = np.zeros(n)
    stumps: List[Stump] = []
    pos, neg = y > 0, y < 0
    thr = 0.0
    for _ in range(MAX_WEAK):
        ws = w[order]
        wys = (w * y)[order]
        cw = np.cumsum(ws, axis=0)[:-1]
        cwy = np.cumsum(wys, axis=0)[:-1]
        tw, twy = ws.sum(0), wys.sum(0)
        rw, rwy = tw - cw, twy - cwy
        with np.errstate(divide="ignore", invalid="ignore"):
            gain = np.where(valid & (cw > 1e-12) & (rw > 1e-12), cwy * cwy / cw + rwy * rwy / rw, -np.inf)
        i, f = np.unravel_index(int(np.argmax(gain)), gain.shape)
        left, right = float(cwy[i, f] / cw[i, f]), float(rwy[i, f] / rw[i, f])
        t = float(np.float32(thr_all[i, f]))
        h = np.where(X[:, f] < t, left, right)
        score += h
        w = w * np.exp(-y * h)
        w /= w.sum()
        stumps.append((int(f), t, left, right))
        ps = np.sort(score[pos])
        thr = float(ps[int(np.floor((1.0 - MIN_HIT) * len(ps)))]) - 1e-4
        fa = float((score[neg] >= thr).mean())
        if fa <= MAX_FA:
            break
    return stumps, thr


def cascade_pass(stages: List[Tuple[List[Stump], float]], table: FeatureTable, crops: np.ndarray) -> np.ndarray:
    ii, nf = integrals(crops)
    alive = np.ones(len(crops), bool)
    for stumps, thr in stages:
        cols = np.array([s[0] for s in stumps])
        v = table.values(ii[alive], nf[alive], cols)
        sc = np.zeros(v.shape[0])
        for k, (_, t, l, r) in enumerate(stumps):
            sc += np.where(v[:, k] < t, l, r)
        idx = np.nonzero(alive)[0]
        alive[idx[sc < thr]] = False
    return alive


def write_xml(path: Path, stages: List[Tuple[List[Stump], float]], feats: List[List[Tuple[int, int, int, int, float]]]) -> None:
    used = sorted({s[0] for st, _ in stages for s in st})
    remap = {f: i for i, f in enumerate(used)}
    p = ['<?xml version="1.0"?>', "<opencv_storage>", '<cascade type_id="opencv-cascade-classifier">',
         "  <stageType>BOOST</stageType>", "  <featureType>HAAR</featureType>",
         f"  <height>{WIN}</height>", f"  <width>{WIN}</width>",
         "  <stageParams>", "    <boostType>GAB</boostType>", f"    <minHitRate>{MIN_HIT}</minHitRate>",
         f"    <maxFalseAlarm>{MAX_FA}</maxFalseAlarm>", "    <weightTrimRate>1.</weightTrimRate>",
         "    <maxDepth>1</maxDepth>", f"    <maxWeakCount>{MAX_WEAK}</maxWeakCount></stageParams>",
         "  <featureParams>", "    <maxCatCount>0</maxCatCount>", "    <featSize>1</featSize>", "    <mode>BASIC</mode></featureParams>",
         f"  <stageNum>{len(stages)}</stageNum>", "  <stages>"]
    for k, (stumps, thr) in enumerate(stages):
        p += [f"    <!-- stage {k} -->", "    <_>", f"      <maxWeakCount>{len(stumps)}</maxWeakCount>",
              f"      <stageThreshold>{np.float32(thr)!r}</stageThreshold>".replace("np.float32(", "").replace(")<", "<"),
              "      <weakClassifiers>"]
        for f, t, l, r in stumps:
            p += ["        <_>", f"          <internalNodes>0 -1 {remap[f]} {float(np.float32(t))!r}</internalNodes>",
                  f"          <leafValues>{float(np.float32(l))!r} {float(np.float32(r))!r}</leafValues></_>"]
        p += ["      </weakClassifiers></_>"]
    p += ["  </stages>", "  <features>"]
    for f in used:
        body = "".join(f"<_>{x} {y} {w} {h} {wt:.1f}</_>" for x, y, w, h, wt in feats[f])
        p += [f"    <_><rects>{body}</rects><tilted>0</tilted></_>"]
    p += ["  </features>", "</cascade>", "</opencv_storage>", ""]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(p))


def train(data: Path, out: Path) -> Dict[str, object]:
    t0 = time.time()
    rng = np.random.default_rng(SEED)
    sets = labelled_sets(data)
    tr = {k: split([f for f, _ in v])[0] for k, v in sets.items()}
    train_items = {k: [(f, b) for f, b in v if f in set(tr[k])] for k, v in sets.items()}
    pos = positives(train_items["orange_ball"] + train_items["robocup_msl"])
    all_feats = basic_features()
    pick = np.sort(rng.choice(len(all_feats), size=N_FEATURES, replace=False))
    feats = [all_feats[i] for i in pick]
    table = FeatureTable(feats)
    pii, pnf = integrals(pos)
    Xp = table.values(pii, pnf)
    stream = negative_stream(train_items["orange_ball"] + train_items["robocup_msl"] + train_items["soccer_negative"], rng)
    stages: List[Tuple[List[Stump], float]] = []
    need = int(NEG_PER_POS * len(pos))
    log = []
    alive_p = np.ones(len(pos), bool)
    for s in range(N_STAGES):
        negs: List[np.ndarray] = []
        drawn = got = 0
        while got < need and drawn < 1_000_000:
            batch = next(stream)
            drawn += len(batch)
            keep = batch[cascade_pass(stages, table, batch)] if stages else batch
            negs.append(keep)
            got += len(keep)
        if got < need // 4:
            break
        neg = np.concatenate(negs)[:need]
        nii, nnf = integrals(neg)
        Xn = table.values(nii, nnf)
        X = np.concatenate([Xp[alive_p], Xn])
        y = np.concatenate([np.ones(int(alive_p.sum())), -np.ones(len(neg))])
        stumps, thr = train_stage(X, y)
        stages.append((stumps, thr))
        sc = np.zeros(len(pos))
        cols = np.array([q[0] for q in stumps])
        v = table.values(pii, pnf, cols)
        for k, (_, t, l, r) in enumerate(stumps):
            sc += np.where(v[:, k] < t, l, r)
        alive_p &= sc >= thr
        log.append({"stage": s, "weak": len(stumps), "neg_acceptance": round(got / drawn, 5), "pos_hit": round(float(alive_p.mean()), 4)})
        print(json.dumps(log[-1]), flush=True)
    write_xml(out, stages, feats)
    return {"positives": int(len(pos)), "negatives_per_stage": need, "stages": log, "seconds": round(time.time() - t0, 1)}


# --- held-out evaluation ---------------------------------------------------------------------

def iou(a: Box, b: Box) -> float:
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    inter = max(0, x1 - x0) * max(0, y1 - y0)
    return inter / float(a[2] * a[3] + b[2] * b[3] - inter)


def evaluate(data: Path, model: Path) -> Dict[str, object]:
    """Object-level recall (IoU >= 0.5 against the squared label) and false positives per image on the first
    EVAL_IMAGES held-out files of each set (sorted by name); cascade alone, scale 1.1, 3 neighbours, min 24x24."""
    clf = cv2.CascadeClassifier(str(model))
    sets = labelled_sets(data)
    res: Dict[str, object] = {}
    for name, items in sets.items():
        held = set(split([f for f, _ in items])[1][:EVAL_IMAGES])
        n_obj = hit = fp = n_img = img_pos = 0
        for f, boxes in items:
            if f not in held:
                continue
            g = cv2.imread(str(f), cv2.IMREAD_GRAYSCALE)
            gt = [square(b, g.shape[:2]) for b in boxes if max(b[2], b[3]) >= WIN]
            det = [tuple(int(v) for v in d) for d in np.asarray(clf.detectMultiScale(g, 1.1, 3, minSize=(WIN, WIN))).reshape(-1, 4)]
            used = set()
            for b in gt:
                j = next((j for j, d in enumerate(det) if j not in used and iou(b, d) >= 0.5), None)  # type: ignore[arg-type]
                if j is not None:
                    used.add(j)
                    hit += 1
            n_obj += len(gt)
            fp += len(det) - len(used)
            n_img += 1
            img_pos += bool(det)
        res[name] = {"held_out_images": n_img, "balls": n_obj, "recall": round(hit / n_obj, 3) if n_obj else None,
                     "false_positives_per_image": round(fp / max(n_img, 1), 2), "images_with_detection": img_pos}
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--evaluate", action="store_true", help="only score an existing model on the held-out files")
    a = ap.parse_args()
    cv2.setNumThreads(1)
    if not a.evaluate:
        print(json.dumps(train(a.data, a.out), indent=1))
    print(json.dumps(evaluate(a.data, a.out), indent=1))


if __name__ == "__main__":
    main()
