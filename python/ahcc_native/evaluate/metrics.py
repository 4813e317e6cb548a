"""Detection metrics (DESIGN.md "Measuring") and a runner that scores a detector on a dataset.

Image level (the paper's protocol): an image is predicted positive when the detector reports at least
one ball (with score >= a threshold, if one is given); against the image's label this gives the
confusion matrix (TP, FP, FN, TN) and accuracy, precision, recall, F1.

Object level: in each image, detections are taken best score first and each is matched to the
not-yet-matched labelled ball with the highest IoU, if that IoU is >= ``iou_threshold`` (0.5); a
matched detection is a true positive, an unmatched one a false positive; unmatched balls are misses.
Because the matching is greedy by score, the matches of the detections with score >= t are the same
whatever lower-scored detections exist, so one matching gives the whole precision-recall curve over
score thresholds. IoU is computed on continuous boxes (``x, y, w, h``; area ``w * h``).

A ratio whose denominator is 0 is reported as 0.0 (precision with no detection, recall with no ball).
Average precision is the area under the all-point interpolated PR curve (VOC 2010+ style).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, TextIO, Tuple

import numpy as np

from .._internal.progress import progress

__all__ = [
    "Confusion",
    "image_metrics",
    "iou_matrix",
    "match",
    "ObjectMetrics",
    "object_metrics",
    "Record",
    "run",
    "summarise",
]


def _ratio(a: float, b: float) -> float:
    return float(a) / float(b) if b else 0.0


def _f1(p: float, r: float) -> float:
    return 2 * p * r / (p + r) if p + r > 0 else 0.0


@dataclass(frozen=True)
class Confusion:
    """Image-level confusion matrix: true/false positives and negatives (counts of images)."""

    tp: int
    fp: int
    fn: int
    tn: int

    @property
    def n(self) -> int:
        return self.tp + self.fp + self.fn + self.tn

    @property
    def accuracy(self) -> float:
        return _ratio(self.tp + self.tn, self.n)

    @property
    def precision(self) -> float:
        return _ratio(self.tp, self.tp + self.fp)

    @property
    def recall(self) -> float:
        return _ratio(self.tp, self.tp + self.fn)

    @property
    def f1(self) -> float:
        return _f1(self.precision, self.recall)

    def as_dict(self) -> Dict[str, float]:
        return {"images": self.n, "tp": self.tp, "fp": self.fp, "fn": self.fn, "tn": self.tn,
                "accuracy": self.accuracy, "precision": self.precision, "recall": self.recall, "f1": self.f1}


def image_metrics(labels: Sequence[Optional[bool]], predicted: Sequence[bool]) -> Confusion:
    """The confusion matrix of image labels (True = shows a ball) against predictions."""
    if len(labels) != len(predicted):
        raise ValueError(f"labels and predicted must have the same length, got {len(labels)} and {len(predicted)}")
    tp = fp = fn = tn = 0
    for t, p in zip(labels, predicted):
        if t is None:
            raise ValueError("labels must be True or False, got None (an image without an image-level label)")
        t, p = bool(t), bool(p)
        tp += t and p
        fp += (not t) and p
        fn += t and not p
        tn += not t and not p
    return Confusion(tp, fp, fn, tn)


def _rects(name: str, a: object) -> np.ndarray:
    r = np.asarray(a, np.float64)
    if r.size == 0:
        return np.zeros((0, 4))
    if r.ndim != 2 or r.shape[1] != 4:
        raise ValueError(f"{name} must have shape (N, 4) (x, y, w, h), got {r.shape}")
    return r


def iou_matrix(a: object, b: object) -> np.ndarray:
    """IoU of every box of ``a`` (N, 4) with every box of ``b`` (M, 4), boxes ``x, y, w, h``: (N, M)."""
    A, B = _rects("a", a), _rects("b", b)
    x0 = np.maximum(A[:, None, 0], B[None, :, 0])
    y0 = np.maximum(A[:, None, 1], B[None, :, 1])
    x1 = np.minimum(A[:, None, 0] + A[:, None, 2], B[None, :, 0] + B[None, :, 2])
    y1 = np.minimum(A[:, None, 1] + A[:, None, 3], B[None, :, 1] + B[None, :, 3])
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    union = (A[:, 2] * A[:, 3])[:, None] + (B[:, 2] * B[:, 3])[None, :] - inter
    out: np.ndarray = np.where(union > 0, inter / np.where(union > 0, union, 1.0), 0.0)
    return out


def _centre_affinity(D: np.ndarray, G: np.ndarray) -> np.ndarray:
    """(M, N): 1 - (distance of detection centre to ball centre) / (ball half-diagonal) where the
    detection's centre lies inside the ball's box, else -1."""
    dc = D[:, :2] + D[:, 2:] / 2.0
    gc = G[:, :2] + G[:, 2:] / 2.0
    inside = ((dc[:, None, 0] >= G[None, :, 0]) & (dc[:, None, 0] < G[None, :, 0] + G[None, :, 2])
              & (dc[:, None, 1] >= G[None, :, 1]) & (dc[:, None, 1] < G[None, :, 1] + G[None, :, 3]))
    dist = np.hypot(dc[:, None, 0] - gc[None, :, 0], dc[:, None, 1] - gc[None, :, 1])
    half = np.maximum(np.hypot(G[:, 2], G[:, 3]) / 2.0, 1e-9)[None, :]
    out: np.ndarray = np.where(inside, 1.0 - dist / half, -1.0)
    return out


def match(gt: object, dets: object, scores: object, iou_threshold: float = 0.5,
          rule: str = "iou") -> Tuple[np.ndarray, np.ndarray]:
    """One-to-one matching in one image, greedy by score (see the module docstring).

    ``rule="iou"`` (the evaluation's): a detection matches the free ball of highest IoU if that IoU is
    >= ``iou_threshold``. ``rule="centre"`` (calibration's, for colour candidates that cover only part
    of a ball): it matches the free ball whose box contains the detection's centre, the nearest centre
    first.

    Returns ``(tp, gt_index)``, both in the order of ``dets``: ``tp[j]`` whether detection ``j`` matched,
    ``gt_index[j]`` the ball it matched (-1 if none). Ties in score keep the input order.
    """
    G, D = _rects("gt", gt), _rects("dets", dets)
    s = np.asarray(scores, np.float64).reshape(-1)
    if len(s) != len(D):
        raise ValueError(f"scores must have one value per detection, got {len(s)} for {len(D)} detections")
    if not (0.0 < iou_threshold <= 1.0):
        raise ValueError(f"iou_threshold must be in (0, 1], got {iou_threshold!r}")
    if rule == "iou":
        aff, need = iou_matrix(D, G), iou_threshold
    elif rule == "centre":
        aff, need = _centre_affinity(D, G), 0.0
    else:
        raise ValueError(f"rule must be 'iou' or 'centre', got {rule!r}")
    taken = np.zeros(len(G), bool)
    gi = np.full(len(D), -1, np.int64)
    for j in np.argsort(-s, kind="stable"):
        if len(G) == 0:
            break
        cand = np.where(taken, -np.inf, aff[j])
        k = int(np.argmax(cand))
        if cand[k] >= need:
            taken[k] = True
            gi[j] = k
    return gi >= 0, gi


@dataclass
class ObjectMetrics:
    """Object-level results over a set of images: every detection's score and whether it matched."""

    n_images: int
    n_gt: int
    scores: np.ndarray  # (D,) float64, all detections of all images
    tp: np.ndarray  # (D,) bool

    def at(self, threshold: Optional[float] = None) -> Dict[str, float]:
        """Counts and ratios for the detections with score >= ``threshold`` (all when None)."""
        keep = np.ones(len(self.scores), bool) if threshold is None else self.scores >= threshold
        tp = int(self.tp[keep].sum())
        fp = int(keep.sum()) - tp
        p, r = _ratio(tp, tp + fp), _ratio(tp, self.n_gt)
        return {"images": self.n_images, "balls": self.n_gt, "detections": tp + fp, "tp": tp, "fp": fp,
                "fn": self.n_gt - tp, "precision": p, "recall": r, "f1": _f1(p, r),
                "fp_per_image": _ratio(fp, self.n_images)}

    def pr_curve(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(thresholds, precision, recall)`` at each distinct score, highest threshold first."""
        if len(self.scores) == 0:
            return np.zeros(0), np.zeros(0), np.zeros(0)
        order = np.argsort(-self.scores, kind="stable")
        s, t = self.scores[order], self.tp[order]
        ctp, cfp = np.cumsum(t), np.cumsum(~t)
        last = np.r_[s[1:] != s[:-1], True]  # the last detection of each distinct score
        ctp, cfp, s = ctp[last], cfp[last], s[last]
        prec = ctp / (ctp + cfp)
        rec = ctp / self.n_gt if self.n_gt else np.zeros(len(ctp))
        return s, prec.astype(np.float64), rec.astype(np.float64)

    def average_precision(self) -> float:
        _, p, r = self.pr_curve()
        if len(p) == 0 or self.n_gt == 0:
            return 0.0
        mp = np.maximum.accumulate(p[::-1])[::-1]  # precision envelope
        rr = np.r_[0.0, r]
        return float(np.sum((rr[1:] - rr[:-1]) * mp))

    def best_f1(self) -> Dict[str, float]:
        """The operating point (score threshold) with the highest F1."""
        thr, p, r = self.pr_curve()
        if len(thr) == 0:
            return {"threshold": math.inf, **self.at(math.inf)}
        f = np.where(p + r > 0, 2 * p * r / np.where(p + r > 0, p + r, 1), 0)
        k = int(np.argmax(f))
        return {"threshold": float(thr[k]), **self.at(float(thr[k]))}


def object_metrics(gts: Sequence[object], dets: Sequence[object], scores: Sequence[object],
                   iou_threshold: float = 0.5, rule: str = "iou") -> ObjectMetrics:
    """Match every image (``gts[i]``, ``dets[i]``, ``scores[i]``; :func:`match`) and pool the results."""
    if not (len(gts) == len(dets) == len(scores)):
        raise ValueError(f"gts, dets and scores must have one entry per image, got {len(gts)}, {len(dets)}, {len(scores)}")
    all_s: List[np.ndarray] = []
    all_t: List[np.ndarray] = []
    n_gt = 0
    for g, d, s in zip(gts, dets, scores):
        t, _ = match(g, d, s, iou_threshold, rule)
        all_s.append(np.asarray(s, np.float64).reshape(-1))
        all_t.append(t)
        n_gt += len(_rects("gt", g))
    sc = np.concatenate(all_s) if all_s else np.zeros(0)
    tp = np.concatenate(all_t) if all_t else np.zeros(0, bool)
    return ObjectMetrics(len(gts), n_gt, sc, tp.astype(bool))


# --- running a detector over a dataset -----------------------------------------------------------

@dataclass
class Record:
    """One image's truth and detections: ``boxes``/``scores`` from the detector, ``ms`` its time."""

    path: str
    label: Optional[bool]
    gt: np.ndarray
    boxes: np.ndarray
    scores: np.ndarray
    ms: float
    extra: Dict[str, Any] = field(default_factory=dict)


def run(items: Sequence[Any], detect: Callable[[np.ndarray], Sequence[Any]], desc: str = "eval",
        show_progress: bool = True, stream: Optional[TextIO] = None, jobs: int = 1) -> List[Record]:
    """Run ``detect(frame)`` (returning ``Detection``-like objects with ``x, y, w, h, score``) on every
    ``datasets.Item`` and collect the records in item order (time per image in ms, the image read
    excluded). ``jobs > 1`` runs images in that many threads (a ``Detector`` may be shared by threads
    and releases the GIL); times are then measured under that contention."""
    from concurrent.futures import ThreadPoolExecutor

    from ..data.datasets import read_image

    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise ValueError(f"jobs must be an int >= 1, got {jobs!r}")

    def one(it: Any) -> Record:
        img = read_image(it.path)
        t = time.perf_counter()
        dets = detect(img)
        ms = 1000.0 * (time.perf_counter() - t)
        boxes = np.asarray([(d.x, d.y, d.w, d.h) for d in dets], np.int32).reshape(-1, 4)
        scores = np.asarray([d.score for d in dets], np.float64)
        return Record(str(it.path), it.label, it.boxes, boxes, scores, ms)

    if jobs == 1:
        seq: Iterable[Any] = progress(items, desc, stream) if show_progress else items
        return [one(it) for it in seq]
    with ThreadPoolExecutor(jobs) as pool:
        done: Iterable[Record] = pool.map(one, items)
        if show_progress:
            done = progress(done, desc, stream, total=len(items))
        return list(done)


def summarise(records: Sequence[Record], iou_threshold: float = 0.5) -> Dict[str, Any]:
    """Image-level and (when any image has boxes or is a labelled negative of a box set) object-level
    metrics of ``records``, plus time per image. Object-level needs boxes: it is ``None`` when every
    positive image lacks them (image-level sets such as ``positive/`` + ``negative/``).

    ``object["centre_rule"]`` is a diagnostic beside the metric: the same matching with
    ``rule="centre"`` (a detection whose centre lies in a ball's box), which tells a detector that
    finds balls but draws its windows too large or too small (IoU < 0.5) from one that misses them."""
    labels = [r.label for r in records]
    pred = [len(r.boxes) > 0 for r in records]
    out: Dict[str, Any] = {"images": len(records)}
    out["image"] = image_metrics(labels, pred).as_dict() if all(v is not None for v in labels) else None
    boxed = all(len(r.gt) > 0 for r in records if r.label)
    if boxed and any(len(r.gt) for r in records):
        om = object_metrics([r.gt for r in records], [r.boxes for r in records], [r.scores for r in records], iou_threshold)
        centre = object_metrics([r.gt for r in records], [r.boxes for r in records], [r.scores for r in records],
                                iou_threshold, "centre").at()
        out["object"] = {**om.at(), "ap": om.average_precision(), "best_f1": om.best_f1(), "iou_threshold": iou_threshold,
                         # a diagnostic, not the metric: matches when a detection's centre lies in the ball's box
                         "centre_rule": {k: centre[k] for k in ("tp", "fp", "precision", "recall", "f1")}}
        out["_object_metrics"] = om
    else:
        out["object"] = None
    ms = np.asarray([r.ms for r in records]) if records else np.zeros(1)
    out["ms_per_image"] = {"mean": float(ms.mean()), "median": float(np.median(ms)), "max": float(ms.max())}
    return out
