"""``ahcc calibrate``: the paper's HSV grid search for the ball-colour profile, on a TRAINING split.

For every profile of a grid, the pipeline runs without the cascade (``stages = hull, hsv, hough``:
colour candidates inside the field hull, each confirmed by the Hough check; the pipeline's default
parameters, no model's colour table, learned score or operating point) on the training images, and
two figures are taken:

* recall: on sets with boxes, the fraction of labelled balls matched one-to-one by a confirmed
  candidate whose centre lies inside the ball's box (``evaluate.match(rule="centre")``; a colour blob
  often covers only the lit part of a ball, so IoU >= 0.5 would reject candidates that put the cascade
  on the right spot; ``rule="iou"`` is available); on image-level sets, the fraction of positive
  images with a confirmed candidate;
* false positives: on sets with boxes, unmatched confirmed candidates per image; on image-level sets,
  the fraction of negative images with a confirmed candidate.

The chosen profile has the highest recall among those with false positives <= ``max_fp``; ties go
to fewer false positives, then to the narrower profile (smaller HSV box). If no profile meets the
bound, the one with the fewest false positives is chosen and the result says so.

Grids (OpenCV 8-bit HSV): ``orange`` H lower {0, 5, 10, 15} x H upper {25, 30, 35, 40} x S lower
{50, 80, 110, 140} x V lower {50, 80, 110, 140}, S and V upper 255 (256 profiles, around the paper's
indoor H[10,35] S[60,255] V[60,255] and outdoor H[8,40] S[50,255] V[70,255]); ``white`` H 0..179,
S lower 0, S upper {30, 45, 60, 80, 100} x V lower {120, 140, 160, 180, 200}, V upper 255 (25).

Never run this on the images a figure is reported on: the CLI refuses any part but ``train``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..pipeline.color import HsvProfile
from .._internal.progress import progress
from .metrics import object_metrics

__all__ = ["GRIDS", "grid", "CalibrationResult", "score_profile", "calibrate"]

GRIDS: Dict[str, Dict[str, Sequence[int]]] = {
    "orange": {"h_lo": (0, 5, 10, 15), "h_hi": (25, 30, 35, 40), "s_lo": (50, 80, 110, 140), "v_lo": (50, 80, 110, 140)},
    "white": {"s_hi": (30, 45, 60, 80, 100), "v_lo": (120, 140, 160, 180, 200)},
}
STAGES = ("hull", "hsv", "hough")


def grid(ball: str) -> List[HsvProfile]:
    """The profiles of the ``ball`` grid (see the module docstring)."""
    if ball == "orange":
        g = GRIDS["orange"]
        return [HsvProfile(f"orange_h{a}-{b}_s{s}_v{v}", (a, s, v), (b, 255, 255))
                for a, b, s, v in itertools.product(g["h_lo"], g["h_hi"], g["s_lo"], g["v_lo"])]
    if ball == "white":
        g = GRIDS["white"]
        return [HsvProfile(f"white_s{s}_v{v}", (0, 0, v), (179, s, 255)) for s, v in itertools.product(g["s_hi"], g["v_lo"])]
    raise ValueError(f"ball must be 'orange' or 'white', got {ball!r}")


def _volume(p: HsvProfile) -> int:
    dh = p.upper[0] - p.lower[0] + 1 if p.lower[0] <= p.upper[0] else p.upper[0] + 181 - p.lower[0]
    return dh * (p.upper[1] - p.lower[1] + 1) * (p.upper[2] - p.lower[2] + 1)


@dataclass(frozen=True)
class CalibrationResult:
    """The chosen ``profile``, whether it met the bound, and every profile's ``(profile, recall, fp)``."""

    profile: HsvProfile
    recall: float
    fp: float
    met_bound: bool
    max_fp: float
    fp_unit: str
    table: List[Tuple[HsvProfile, float, float]]
    images: int


def score_profile(profile: HsvProfile, frames: Sequence[np.ndarray], items: Sequence[Any], iou_threshold: float = 0.5,
                  rule: str = "centre", **detector_options: Any) -> Tuple[float, float]:
    """``(recall, false positives)`` of one profile on the frames (see the module docstring)."""
    from ..pipeline.detector import Detector
    from ..pipeline.registry import model_path

    if "model" not in detector_options and "cascade" not in detector_options:
        # the paper's plain pipeline: no model's colour table, learned score or operating point (the
        # cascade file is not run: the stages leave it out)
        detector_options = dict(detector_options, cascade=str(model_path("proto")))
    det = Detector(profile=profile, stages=STAGES, **detector_options)
    dets = [det.detect(f) for f in frames]
    boxed = any(len(it.boxes) for it in items)
    if boxed:
        om = object_metrics([it.boxes for it in items], [[(d.x, d.y, d.w, d.h) for d in ds] for ds in dets],
                            [[d.score for d in ds] for ds in dets], iou_threshold, rule)
        a = om.at()
        return float(a["recall"]), float(a["fp_per_image"])
    pos = [bool(ds) for ds, it in zip(dets, items) if it.label]
    neg = [bool(ds) for ds, it in zip(dets, items) if it.label is False]
    return (float(np.mean(pos)) if pos else 0.0), (float(np.mean(neg)) if neg else 0.0)


def calibrate(items: Sequence[Any], ball: str = "orange", max_fp: float = 0.5, iou_threshold: float = 0.5,
              profiles: Optional[Sequence[HsvProfile]] = None, show_progress: bool = True, rule: str = "centre",
              **detector_options: Any) -> CalibrationResult:
    """The grid search over ``items`` (``datasets.Item``, the TRAINING split; see the module docstring)."""
    from ..data.datasets import read_image

    if not items:
        raise ValueError("items must not be empty")
    if not max_fp >= 0:
        raise ValueError(f"max_fp must be >= 0, got {max_fp!r}")
    cands = list(profiles) if profiles is not None else grid(ball)
    frames = [read_image(it.path) for it in items]
    seq = progress(cands, "  grid", total=len(cands)) if show_progress else cands
    table = [(p, *score_profile(p, frames, items, iou_threshold, rule, **detector_options)) for p in seq]
    ok = [t for t in table if t[2] <= max_fp]
    if ok:
        best = min(ok, key=lambda t: (-t[1], t[2], _volume(t[0])))
    else:
        best = min(table, key=lambda t: (t[2], -t[1], _volume(t[0])))
    boxed = any(len(it.boxes) for it in items)
    unit = "false positives per image" if boxed else "fraction of negative images with a detection"
    return CalibrationResult(best[0], best[1], best[2], bool(ok), float(max_fp), unit, table, len(items))


def write_json(res: CalibrationResult, path: Path, name: str, provenance: Dict[str, Any]) -> None:
    """The chosen profile as JSON that ``color.load_profile`` reads, with the search's figures."""
    from ..pipeline.color import save_profile

    save_profile(HsvProfile(name, res.profile.lower, res.profile.upper), path,
                 calibration={"recall": res.recall, "false_positives": res.fp, "fp_unit": res.fp_unit,
                              "max_fp": res.max_fp, "met_bound": res.met_bound, "images": res.images,
                              "stages": list(STAGES), **provenance})


# --- profiles learned from labelled pixels ---------------------------------------------------------
#
# ``learn_profiles`` reads the HSV values of the labelled balls (the inscribed disc of each box, 0.9 of
# its radius, so that the field around a ball's rim is not counted) and of the ball-free pixels of the
# same frames (outside every box grown by a quarter of its size), and searches HSV boxes with 3-D
# cumulative histograms (H in bins of 2, S and V in bins of 8), so each box costs O(1) per ball.
#
# The ball box: a ball counts as covered when at least ``cover`` (0.25) of its disc lies in the box and
# that is at least ``min_pixels`` pixels. Among the boxes whose ball recall reaches ``target`` (0.985; or
# within 0.01 of the best box's, when that is lower), those whose share of ball-free pixels is within max(0.002, 10 %) of the smallest share
# qualify, and the widest of them wins (the most selective box that keeps the balls, with the margin
# that costs nothing on the training frames). Two families are searched: coloured balls (a hue range around the balls' hue quantiles,
# S >= s_lo, V >= v_lo) and white balls (any hue, S <= s_hi, V >= v_lo).
#
# The field box: the default field green ``PROFILES["field"]``, its hue, S and V lower bounds raised
# until at most ``field_leak`` (5 %) of the ball pixels fall in it (a yellow ball's green-yellow rim
# must not count as field, or the not-field candidates lose it), each bound at most 60 / 120 / 120.

_HQ, _SQ = 2, 8                      # bin widths of H and of S, V
ALTERNATIVE_TARGETS = (0.9, 0.95, 0.97)
_NH, _NS = 180 // _HQ, 256 // _SQ    # 90 hue bins, 32 S and V bins


@dataclass(frozen=True)
class LearnedProfiles:
    """The result of :func:`learn_profiles`: the ball and field boxes and the figures behind them.

    ``recall``: share of training balls the ball box covers; ``background``: share of ball-free pixels
    in it; ``field_leak``: share of ball pixels inside the field box; ``kind``: ``"coloured"`` or
    ``"white"``; ``balls``, ``images``: what it was learned from; ``alternatives``: the most selective
    boxes at lower recall targets (``ALTERNATIVE_TARGETS``), ``(profile, recall, background)``, for a
    search that weighs recall against the cost of what a box lets through (``ahcc fit``).
    """

    ball: HsvProfile
    field: HsvProfile
    kind: str
    recall: float
    background: float
    field_leak: float
    balls: int
    images: int
    alternatives: Tuple[Tuple[HsvProfile, float, float], ...] = ()

    def as_dict(self) -> Dict[str, Any]:
        return {"ball": {"name": self.ball.name, "lower": list(self.ball.lower), "upper": list(self.ball.upper)},
                "field": {"name": self.field.name, "lower": list(self.field.lower), "upper": list(self.field.upper)},
                "kind": self.kind, "recall": round(self.recall, 4), "background": round(self.background, 5),
                "field_leak": round(self.field_leak, 4), "balls": self.balls, "images": self.images}


def _disc_and_free(shape: Tuple[int, int], boxes: np.ndarray) -> Tuple[List[np.ndarray], np.ndarray]:
    """Flat pixel indices of each box's inscribed disc (0.9 of the radius), and the ball-free mask."""
    H, W = shape
    free = np.ones((H, W), bool)
    discs = []
    for x, y, w, h in np.asarray(boxes).reshape(-1, 4).tolist():
        r = 0.45 * min(w, h)
        cx, cy = x + w / 2.0 - 0.5, y + h / 2.0 - 0.5
        y0, y1 = max(int(np.floor(cy - r)), 0), min(int(np.ceil(cy + r)) + 1, H)
        x0, x1 = max(int(np.floor(cx - r)), 0), min(int(np.ceil(cx + r)) + 1, W)
        yy, xx = np.mgrid[y0:y1, x0:x1]
        inside = (xx - cx) ** 2 + (yy - cy) ** 2 <= r * r
        discs.append((yy[inside] * W + xx[inside]).ravel())
        g = max(w, h) // 4
        free[max(y - g, 0):min(y + h + g, H), max(x - g, 0):min(x + w + g, W)] = False
    return discs, free


def _hist(hsv: np.ndarray) -> np.ndarray:
    """(90, 32, 32) counts of uint8 HSV pixels (N, 3)."""
    q = (hsv[:, 0].astype(np.int64) // _HQ) * (_NS * _NS) + (hsv[:, 1] // _SQ) * _NS + hsv[:, 2] // _SQ
    return np.bincount(q, minlength=_NH * _NS * _NS).reshape(_NH, _NS, _NS).astype(np.float64)


def _cum(h: np.ndarray) -> np.ndarray:
    """Inclusive 3-D prefix sums over the last three axes, padded with a zero plane in front (hue doubled
    so that a wrapping hue range is one run)."""
    d = np.concatenate([h, h], axis=-3)
    c = d.cumsum(-3).cumsum(-2).cumsum(-1)
    pad = [(0, 0)] * (c.ndim - 3) + [(1, 0), (1, 0), (1, 0)]
    out: np.ndarray = np.pad(c, pad)
    return out


def _box_sums(c: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Sums of the histogram over bin boxes ``(h0, h1, s0, s1, v0, v1)`` (inclusive; h1 may be up to
    h0 + 89 in the doubled hue axis): (..., B)."""
    h0, h1, s0, s1, v0, v1 = (boxes[:, k] for k in range(6))
    h1, s1, v1 = h1 + 1, s1 + 1, v1 + 1
    out: np.ndarray = (c[..., h1, s1, v1] - c[..., h0, s1, v1] - c[..., h1, s0, v1] - c[..., h1, s1, v0]
                       + c[..., h0, s0, v1] + c[..., h0, s1, v0] + c[..., h1, s0, v0] - c[..., h0, s0, v0])
    return out


def _profile_of(name: str, b: Any) -> HsvProfile:
    h0, h1, s0, s1, v0, v1 = (int(v) for v in b)
    lo_h, hi_h = (h0 % _NH) * _HQ, (h1 % _NH) * _HQ + _HQ - 1
    if h1 - h0 + 1 >= _NH:
        lo_h, hi_h = 0, 179
    return HsvProfile(name, (lo_h, s0 * _SQ, v0 * _SQ), (hi_h, min(s1 * _SQ + _SQ - 1, 255), min(v1 * _SQ + _SQ - 1, 255)))


def _box_volume(b: np.ndarray) -> np.ndarray:
    """Bins inside each bin box (h0, h1, s0, s1, v0, v1)."""
    out: np.ndarray = (b[:, 1] - b[:, 0] + 1) * (b[:, 3] - b[:, 2] + 1) * (b[:, 5] - b[:, 4] + 1)
    return out


def _candidate_boxes(hue_q: np.ndarray) -> np.ndarray:
    """Bin boxes of both families: coloured (hue ranges from the balls' hue quantiles) and white."""
    rows = []
    lows = sorted({int(v) for v in hue_q[0]})
    highs = sorted({int(v) for v in hue_q[1]})
    for h0 in lows:
        for h1 in highs:
            if not 0 < h1 - h0 < _NH - 1:
                continue
            for s0 in range(0, 24, 2):
                for v0 in range(0, 24, 2):
                    rows.append((h0, h1, s0, _NS - 1, v0, _NS - 1, 0))
    for s1 in range(1, 20):
        for v0 in range(8, 30):
            rows.append((0, _NH - 1, 0, s1, v0, _NS - 1, 1))
    return np.asarray(rows, np.int64)


def learn_profiles(items: Sequence[Any], frames: Optional[Sequence[np.ndarray]] = None, cover: float = 0.25,
                   min_pixels: int = 6, field_leak: float = 0.05, name: str = "learned",
                   target: float = 0.985) -> LearnedProfiles:
    """Ball and field HSV profiles learned from the labelled balls of ``items`` (the TRAINING split;
    see the comment above for the rules). ``frames``: the BGR images of ``items`` (read when None).

    Raises:
        ValueError: no item has a ball box, or ``cover`` / ``field_leak`` outside (0, 1].
    """
    import cv2

    from ..pipeline.color import PROFILES
    from ..data.datasets import read_image

    if not (0.0 < cover <= 1.0) or not (0.0 < field_leak <= 1.0):
        raise ValueError(f"cover and field_leak must be in (0, 1], got {cover!r} and {field_leak!r}")
    labelled = [k for k, it in enumerate(items) if len(it.boxes)]
    if not labelled:
        raise ValueError("learn_profiles needs labelled balls: no item has a ball box")
    ball_hists, disc_sizes, ball_px = [], [], []
    bg = np.zeros((_NH, _NS, _NS))
    rng = np.random.default_rng(0)
    for k in labelled:
        img = frames[k] if frames is not None else read_image(items[k].path)
        hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV).reshape(-1, 3)
        discs, free = _disc_and_free(img.shape[:2], items[k].boxes)
        for d in discs:
            px = hsv[d] if len(d) <= 600 else hsv[rng.choice(d, 600, replace=False)]
            ball_hists.append(_hist(px) / max(len(px), 1))
            disc_sizes.append(len(d))
            ball_px.append(px)
        bg += _hist(hsv[free.ravel()][::7])
    hb = np.stack(ball_hists)  # (N, 90, 32, 32) shares of each disc
    cb, cg = _cum(hb), _cum(bg[None] / max(bg.sum(), 1.0))[0]
    # hue quantiles of all ball pixels, on a circle cut where the balls' hue is rarest
    allpx = np.concatenate(ball_px)
    hue_bins = np.bincount(allpx[:, 0] // _HQ, minlength=_NH)
    cut = int(np.argmin(np.convolve(np.r_[hue_bins, hue_bins[:4]], np.ones(5), "valid")[:_NH])) + 2
    rel = (allpx[:, 0].astype(np.int64) // _HQ - cut) % _NH
    lo_q = np.percentile(rel, [0.5, 1, 2, 5, 10, 20]).astype(np.int64) + cut
    hi_q = np.percentile(rel, [80, 90, 95, 98, 99, 99.5]).astype(np.int64) + cut
    if lo_q.min() >= _NH:
        lo_q, hi_q = lo_q - _NH, hi_q - _NH
    boxes = _candidate_boxes(np.stack([lo_q, hi_q]))
    share = _box_sums(cb, boxes[:, :6])  # (N, B)
    sizes = np.asarray(disc_sizes, np.float64)[:, None]
    covered = (share >= cover) & (share * sizes >= min_pixels)
    recall = covered.mean(axis=0)
    background = _box_sums(cg, boxes[:, :6])
    # the most selective box that keeps the balls; among boxes about as selective, the widest (the
    # margin costs nothing on these frames and keeps balls in other light)
    def pick(goal: float) -> int:
        ok = np.flatnonzero(recall >= min(recall.max() - 0.01, goal))
        b_min = float(background[ok].min())
        near = ok[background[ok] <= b_min + max(0.002, 0.1 * b_min)]
        return int(near[np.argmax(_box_volume(boxes[near, :6]))])

    best = pick(target)
    kind = "white" if boxes[best, 6] else "coloured"
    ball = _profile_of(f"{name}_ball", boxes[best, :6])
    alts: List[Tuple[HsvProfile, float, float]] = []
    for goal in ALTERNATIVE_TARGETS:
        j = pick(goal)
        if j != best and all(_profile_of("", boxes[j, :6]).lower != a[0].lower or _profile_of("", boxes[j, :6]).upper
                             != a[0].upper for a in alts):
            alts.append((_profile_of(f"{name}_ball_{goal}", boxes[j, :6]), float(recall[j]), float(background[j])))
    # the field: raise the default green's lower bounds until few ball pixels remain in it
    f = PROFILES["field"]
    lo = list(f.lower)

    def leak(lower: Sequence[int]) -> float:
        inside = ((allpx[:, 0] >= lower[0]) & (allpx[:, 0] <= f.upper[0]) & (allpx[:, 1] >= lower[1])
                  & (allpx[:, 2] >= lower[2]))
        return float(inside.mean())

    for c, cap in ((0, 60), (1, 120), (2, 120)):
        while leak(lo) > field_leak and lo[c] < cap:
            lo[c] += 1
    field = HsvProfile(f"{name}_field", (lo[0], lo[1], lo[2]), f.upper)
    return LearnedProfiles(ball, field, kind, float(recall[best]), float(background[best]), leak(lo), len(hb),
                           len(labelled), tuple(alts))


# --- a colour table learned from labelled pixels -----------------------------------------------------
#
# ``learn_colour_model``: the ball's colour as a table over quantised BGR (``colour_model``). Per cell:
# the share of ball pixels in it (each labelled ball's inscribed disc, 0.9 of its radius, weighing
# one: a big ball counts as much as a small one) and the share of ball-free pixels in it (outside
# every box grown by a quarter of its size, every 7th pixel), both smoothed with a Gaussian of
# ``sigma`` cells along each axis (edges repeated), so that colours next to the seen ones count too;
# the cell's probability is ball / (ball + ball-free), 0..255.

def _smoothing_matrix(n: int, sigma: float) -> np.ndarray:
    m = np.zeros((n, n))
    if sigma <= 0:
        return np.eye(n)
    r = int(np.ceil(3 * sigma))
    w = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma) ** 2)
    w /= w.sum()
    for i in range(n):
        for k, wk in zip(range(-r, r + 1), w):
            m[i, min(max(i + k, 0), n - 1)] += wk
    return m


def _smooth3(h: np.ndarray, sigma: float) -> np.ndarray:
    m = _smoothing_matrix(h.shape[0], sigma)
    out: np.ndarray = np.einsum("ia,abc->ibc", m, h)
    out = np.einsum("jb,ibc->ijc", m, out)
    out = np.einsum("kc,ijc->ijk", m, out)
    return np.asarray(out)


def learn_colour_model(items: Sequence[Any], frames: Optional[Sequence[np.ndarray]] = None, sigma: float = 1.0,
                       threshold: int = 128, name: str = "learned") -> Any:
    """A ``colour_model.ColourModel`` learned from the labelled balls of ``items`` (the TRAINING split;
    see the comment above). ``frames``: the BGR images of ``items`` (read when None).

    Raises:
        ValueError: no item has a ball box.
    """
    from ..pipeline.colour_model import LUT_CELLS, ColourModel, colour_cells
    from ..data.datasets import read_image

    labelled = [k for k, it in enumerate(items) if len(it.boxes)]
    if not labelled:
        raise ValueError("learn_colour_model needs labelled balls: no item has a ball box")
    hb = np.zeros(LUT_CELLS)
    hg = np.zeros(LUT_CELLS)
    for k in labelled:
        img = frames[k] if frames is not None else read_image(items[k].path)
        cells = colour_cells(img).ravel()
        discs, free = _disc_and_free(img.shape[:2], items[k].boxes)
        for d in discs:
            if len(d):
                hb += np.bincount(cells[d], minlength=LUT_CELLS) / len(d)
        hg += np.bincount(cells[free.ravel()][::7], minlength=LUT_CELLS)
    hb = _smooth3(hb.reshape(32, 32, 32) / max(hb.sum(), 1e-12), sigma)
    hg = _smooth3(hg.reshape(32, 32, 32) / max(hg.sum(), 1e-12), sigma)
    p = hb / np.maximum(hb + hg, 1e-300)
    probs = np.clip(np.rint(255 * p), 0, 255).astype(np.uint8).ravel()
    return ColourModel(probs, threshold, name)
