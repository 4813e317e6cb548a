"""``ahcc fit``: the paper's whole recipe from labelled frames to a model bundle.

``fit(datasets, out)`` takes one or more labelled sets (YOLO, VOC, masks or info files; see
``ahcc_native.data.datasets``) and writes a model bundle (``ahcc_native.pipeline.bundle``) to ``out``:

1. **Split.** The frames (``part`` of each set: all by default) are divided into a fitting part and a
   validation part (``val_fraction``, default 0.2) by a seeded hash of each file's name, so the split
   does not depend on the order of the files. Nothing is tuned on frames outside these two parts,
   and the validation frames are used for nothing but the operating point and its figures.
2. **Colour.** The ball and field profiles are learned from the labelled pixels of the fitting
   frames (``calibrate.learn_profiles``).
3. **Sizes.** The window sizes span the labelled balls (``0.8 x`` the smallest to ``1.25 x`` the
   largest); when balls smaller than the cascade's window are common (more than 2 %), windows below
   it are scanned on enlarged crops (``enlarge`` up to ``max_enlarge``, 2: down to 12 pixels for the
   24-pixel window; smaller balls are left out, they cost the most to scan). With ``border="auto"``
   (off by default: docs/models.md says what it bought and cost on robocup_msl), when more than
   ``CUT_SHARE`` (2 %) of the balls are cut by the frame's edge, the frame gets a black border of
   twice the window (``Detector(border=...)``, ``_border``); with a border (auto or given), steps 5-6
   cut their samples and negatives from the frames with it (``samples.whole_ball``).
4. **Candidates.** For each rule (ball colour, not field colour, both; inside the field hull or
   not) and each learned ball profile (the most selective boxes at several recall targets), the
   candidate recall (balls whose centre lies on the band of their size), the searched share of the
   frame and the estimated number of windows per frame are measured on the fitting frames at several
   densities, each as the detector applies it: no frame may ask for more than ``max_windows`` (the
   budget or ``FRAME_CAP``, 2, times it), and a frame over it keeps its most compact cells. The best
   recall within a mean of ``window_budget`` windows a frame is kept (then the fewest windows); with
   several sets the recall is the mean of the sets' recalls, so that every set counts alike. Step 7
   then chooses which cells a capped frame keeps (the densest or the most compact).
5. **Cascade.** Positives: every labelled ball of the fitting frames, cropped to the window, more
   copies with the paper's augmentation (rotation +-20 deg, flip, brightness and contrast +-15 %,
   noise, scale 0.8-1.2). Negatives: the ball-free fitting frames and the ball-free parts of every
   labelled fitting frame, cut to where the candidate rule sends the cascade (the distractors it
   will meet: lines, robot feet, goal posts, shoes). ``ahcc_native.train.cascade`` trains it (resumable: the
   work folder ``<out>.work`` keeps finished stages until the bundle is written).
6. **Bootstrapping and score.** The cascade's first ``bootstrap_stages`` (10) stages are trained,
   and the pipeline runs with them on fitting frames: its windows that match no ball (IoU < 0.2,
   centre outside every box) join the background images, spread through them, as hard negatives of
   the stages after them, which go on from those first stages (``train_cascade(start=...)``). After
   the cascade, the pipeline runs on fitting frames again; its windows that match no ball are the
   negatives of a learned score (a logistic regression over ``bundle.SCORE_FEATURES`` against the
   windows that do match a ball).
7. **Operating point.** On the validation frames: the cascade's stage count (the last ``stage_choices``,
   not below half the stages trained), ``min_neighbors``, the Hough check on or off, ``max_balls`` and
   ``min_score`` that give the best F1 among the points with precision >= ``min_precision`` (0.95)
   when that floor costs at most ``max_f1_cost`` (0.05) of the best F1 of every point tried (floor or
   not), else the best F1 (a floor met only by a few detections, recall near zero, is no point a
   robot can use). The balls of each point are counted as the detector with its learned score returns
   them: one detection per ball, in that score's order (``_one_per_ball``), its box the score-weighted
   mean of the windows on it (``box``, default ``"mean"``: ``_ball_boxes``). Then, by the same rule at
   that point, which cells a frame over its window budget
   keeps (``candidates.RANKS``: the densest or the most compact; "dense" on a tie), and whether a
   group of candidate cells too long for one enlarged crop is cut into tiles (``candidates.tiles``;
   not on a tie).
8. **Bundle.** Written atomically, with the data record (sets, licences when a set has a LICENSE or
   SOURCE.md file, the split), the validation figures, the list of every image used, and a report.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence, TextIO, Tuple, Union

import numpy as np

__all__ = ["FitOptions", "FitResult", "PRESETS", "fit", "ball_free_rects", "fit_split"]

PathLike = Union[str, "os.PathLike[str]"]
DENSITIES = (0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4)
#: A frame's candidate bands may cost at most this times the window budget (its best-ranked cells are kept).
FRAME_CAP = 2.0
#: Thresholds of the learned colour table tried for the candidates (ball probability x 255).
COLOUR_THRESHOLDS = (128, 180, 217, 230, 242)
#: Where the candidates' ball colour may come from (``FitOptions.colour``): the learned table at one of
#: its thresholds or the learned HSV box, judged together ("auto"), or only one of the two.
COLOUR_SOURCES = ("auto", "table", "box")


@dataclass(frozen=True)
class FitOptions:
    """The recipe's settings (``PRESETS``): cascade training, the searches of the operating point."""

    val_fraction: float = 0.2
    window: int = 24
    stages: int = 20
    feature: str = "HAAR"
    mode: str = "BASIC"
    max_depth: int = 1
    num_neg: int = 3000
    min_positives: int = 3000
    max_positives: int = 6000
    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.5
    max_enlarge: float = 2.0          # windows down to half the cascade's (smaller balls cost most to scan)
    min_precision: float = 0.95
    max_f1_cost: float = 0.05         # the precision floor is kept where it costs at most this much F1
    scale_factor: float = 1.2         # the pyramid step (1.1 scans twice the windows for little more recall)
    stage_choices: int = 8            # stage counts tried: the last this many (half the stages at least)
    neighbour_choices: Tuple[int, ...] = (1, 2, 3, 4)
    score_frames: int = 400           # fitting frames the score is learned on
    candidate_frames: int = 300       # fitting frames the candidate rule is chosen on
    window_budget: float = 60000.0    # windows per frame the candidate rule may cost (about 6 ms here)
    cascade_seconds: float = 1200.0   # no cascade stage is started after this (the last stages mine longest)
    bootstrap_stages: int = 10        # stages trained before the bootstrapping round (0: no round)
    max_hard_negatives: int = 4000
    border: Union[int, str] = 0       # black pixels scanned around the frame; "auto": from the labels (_border)
    colour: str = "auto"              # the ball colour of the candidates: "auto" (tables or box, judged), "table", "box"
    box: str = "mean"                 # a ball's box: "mean" of its windows by score, or its "best" window (Detector(box=...))
    threads: Optional[int] = None
    seed: int = 0

    def check(self) -> None:
        if not 0.05 <= self.val_fraction <= 0.5:
            raise ValueError(f"val_fraction must be in [0.05, 0.5], got {self.val_fraction!r}")
        if self.threads is not None and self.threads < 1:
            raise ValueError(f"threads must be >= 1, got {self.threads}")
        if not 1 <= self.stages <= 50:
            raise ValueError(f"stages must be in 1..50, got {self.stages}")
        from ..pipeline.bundle import MAX_BORDER

        if self.border != "auto" and (isinstance(self.border, bool) or not isinstance(self.border, int)
                                      or not 0 <= self.border <= MAX_BORDER):
            raise ValueError(f"border must be 'auto' or an int in 0..{MAX_BORDER}, got {self.border!r}")
        from ..pipeline.bundle import BOXES

        if self.box not in BOXES:
            raise ValueError(f"box must be one of {', '.join(BOXES)}, got {self.box!r}")
        if self.colour not in COLOUR_SOURCES:
            raise ValueError(f"colour must be one of {', '.join(COLOUR_SOURCES)}, got {self.colour!r}")


PRESETS: Dict[str, Dict[str, Any]] = {
    # the default: BASIC Haar stumps, 20 stages (about 15 minutes for 2,000 frames on 2 cores)
    "default": {},
    # a quick model (tests, a first look at a new set)
    "fast": dict(stages=10, num_neg=1000, min_positives=500, max_positives=1500, stage_choices=4, score_frames=150,
                 candidate_frames=100, bootstrap_stages=0),
    # the paper's cascade: depth-3 trees (hours)
    "paper": dict(max_depth=3, num_neg=4996, min_positives=1020),
}


@dataclass
class FitResult:
    bundle: Path
    validation: Dict[str, Any]
    seconds: float
    log: List[str] = field(default_factory=list)


# --- data -----------------------------------------------------------------------------------------

def fit_split(items: Sequence[Any], val_fraction: float, seed: int) -> Tuple[List[Any], List[Any]]:
    """``(fitting, validation)``: the items sorted by a seeded SHA-1 of their file name, the first
    ``round(val_fraction * n)`` for validation; both keep the input order."""
    def key(it: Any) -> str:
        return hashlib.sha1(f"{seed}:{Path(it.path).name}".encode()).hexdigest()

    order = sorted(range(len(items)), key=lambda k: key(items[k]))
    val = set(order[:int(round(val_fraction * len(items)))])
    return [it for k, it in enumerate(items) if k not in val], [it for k, it in enumerate(items) if k in val]


def ball_free_rects(width: int, height: int, boxes: np.ndarray, grow: float = 0.5,
                    min_side: int = 24) -> List[Tuple[int, int, int, int]]:
    """Rectangles ``(x0, y0, x1, y1)`` that together cover the frame minus every ball box grown by
    ``grow`` times its longer side on each side; each at least ``min_side`` on both sides.

    The frame is cut around the first box it overlaps (left and right parts of full height, the parts
    above and below between them) and each part again around the next box, until no box overlaps.
    """
    g = []
    for x, y, w, h in np.asarray(boxes).reshape(-1, 4).tolist():
        m = int(math.ceil(grow * max(w, h)))
        g.append((x - m, y - m, x + w + m, y + h + m))
    out: List[Tuple[int, int, int, int]] = []
    stack = [((0, 0, int(width), int(height)), 0)]
    while stack:
        (x0, y0, x1, y1), k = stack.pop()
        if x1 - x0 < min_side or y1 - y0 < min_side:
            continue
        for j in range(k, len(g)):
            bx0, by0, bx1, by1 = g[j]
            if bx0 < x1 and bx1 > x0 and by0 < y1 and by1 > y0:
                cx0, cx1 = max(bx0, x0), min(bx1, x1)
                stack += [((x0, y0, cx0, y1), j + 1), ((cx1, y0, x1, y1), j + 1),
                          ((cx0, y0, cx1, max(by0, y0)), j + 1), ((cx0, min(by1, y1), cx1, y1), j + 1)]
                break
        else:
            out.append((x0, y0, x1, y1))
    return sorted(out)


@dataclass(frozen=True)
class _Set:
    name: str
    root: Path
    kind: str
    items: List[Any]


def _licence(root: Path) -> str:
    for name in ("LICENSE", "LICENSE.txt", "LICENCE", "SOURCE.md", "README.md"):
        f = root / name
        if f.is_file():
            text = f.read_text(errors="replace")
            for line in text.splitlines():
                low = line.lower()
                if "licen" in low and len(line.strip()) < 200:
                    return f"{line.strip().lstrip('#').strip()} (from {f.name})"
            return f"see {f.name}"
    return "unknown (no LICENSE or SOURCE.md beside the data)"


def _load_sets(paths: Sequence[PathLike], part: str) -> List[_Set]:
    from ..data import datasets

    out = []
    for p in paths:
        ds = datasets.load(Path(p))
        if ds.kind in ("bg", "posneg"):
            raise ValueError(f"dataset {p} ({ds.kind}) has no ball boxes: ahcc fit needs labelled balls "
                             "(YOLO, VOC, masks or an info file)")
        items = ds.part(part)
        if not any(len(it.boxes) for it in items):
            raise ValueError(f"dataset {p}: no labelled ball in its {part!r} part (ahcc fit needs ball boxes)")
        root = Path(p) if Path(p).is_dir() else Path(p).parent
        out.append(_Set(root.name, root, ds.kind, items))
    return out


def _check_boxes(items: Sequence[Any]) -> List[Any]:
    """The items with their boxes clipped to the image; a box mostly outside it is an error."""
    from ..data.datasets import Item, image_size

    out = []
    for it in items:
        if not len(it.boxes):
            out.append(it)
            continue
        W, H = image_size(it.path)
        b = it.boxes.astype(np.int64)
        x0, y0 = np.maximum(b[:, 0], 0), np.maximum(b[:, 1], 0)
        x1, y1 = np.minimum(b[:, 0] + b[:, 2], W), np.minimum(b[:, 1] + b[:, 3], H)
        inside = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
        bad = np.flatnonzero(inside < 0.5 * b[:, 2] * b[:, 3])
        if len(bad):
            k = int(bad[0])
            raise ValueError(f"{it.path}: ball box {tuple(int(v) for v in b[k])} (x, y, w, h) lies outside the "
                             f"{W}x{H} image")
        out.append(Item(it.path, np.stack([x0, y0, x1 - x0, y1 - y0], 1).astype(np.int32), it.label))
    return out


# --- progress -------------------------------------------------------------------------------------

class _Log:
    def __init__(self, stream: Optional[TextIO]) -> None:
        self.stream = stream
        self.lines: List[str] = []
        self.t0 = time.perf_counter()

    def __call__(self, text: str) -> None:
        line = f"[{time.perf_counter() - self.t0:6.0f} s] {text}"
        self.lines.append(line)
        if self.stream is not None:
            print(line, file=self.stream, flush=True)

    def bar(self, items: Sequence[Any], desc: str) -> Iterable[Any]:
        from .._internal.progress import progress

        if self.stream is None:
            return items
        return progress(items, f"  {desc}", self.stream)


# --- the recipe -----------------------------------------------------------------------------------

def _subset(items: Sequence[Any], n: int) -> List[Any]:
    if len(items) <= n:
        return list(items)
    idx = np.unique(np.linspace(0, len(items) - 1, n).round().astype(int))
    return [items[i] for i in idx]


def _map(fn: Any, items: Sequence[Any], threads: int) -> Iterable[Any]:
    """``fn`` of each item in order, on up to ``threads`` threads (the pipeline's C++ call and the
    kernels release the GIL; a Detector may be shared by threads): the same results as a plain loop."""
    if threads <= 1 or len(items) <= 1:
        return map(fn, items)
    from concurrent.futures import ThreadPoolExecutor

    def results() -> Iterable[Any]:  # the pool lives while the results are read
        with ThreadPoolExecutor(min(threads, len(items))) as pool:
            yield from pool.map(fn, items)

    return results()


def _sizes(items: Sequence[Any], window: int, max_enlarge: float) -> Tuple[int, int, float, Dict[str, Any]]:
    """``(min_radius, max_radius, enlarge, figures)`` from the labelled ball sizes (longer side)."""
    s = np.concatenate([np.maximum(it.boxes[:, 2], it.boxes[:, 3]) for it in items if len(it.boxes)]).astype(np.float64)
    lo = max(6.0, 0.8 * float(s.min()))
    hi = 1.25 * float(s.max())
    small = float((s < window).mean())
    enlarge = 1.0
    if small > 0.02:
        enlarge = float(min(max_enlarge, max(1.0, window / lo)))
    lo = max(lo, window / enlarge)
    r_lo, r_hi = max(1, int(math.floor(lo / 2))), max(2, int(math.ceil(hi / 2)))
    return r_lo, max(r_hi, r_lo), round(enlarge, 3), {
        "ball_sizes_px": {"min": int(s.min()), "p5": float(np.percentile(s, 5)), "median": float(np.median(s)),
                          "max": int(s.max())}, "share_below_window": round(small, 4)}


#: Balls cut by the frame's edge, as a share of the labelled balls, above which the frame gets a border.
CUT_SHARE = 0.02


def _border(items: Sequence[Any], window: int) -> Tuple[int, Dict[str, Any]]:
    """The frame's black border (``Detector(border=...)``) from the labels: twice the cascade's window
    when more than ``CUT_SHARE`` of the labelled balls are cut by the frame's edge (``samples.is_cut``:
    a ball at a robot's feet, at the fisheye's rim), else 0; a square window can match such a ball
    only if it may reach past the edge."""
    from ..data.datasets import image_size
    from .samples import is_cut

    n = cut = 0
    for it in items:
        if not len(it.boxes):
            continue
        W, H = image_size(it.path)
        for b in it.boxes.tolist():
            n += 1
            cut += is_cut(b, W, H)
    share = cut / n if n else 0.0
    return (2 * window if share > CUT_SHARE else 0), {"cut_balls": cut, "balls": n, "cut_share": round(share, 4)}


def _padded(img: np.ndarray, P: int) -> np.ndarray:
    """The frame with ``P`` black pixels around it (as ``Detector.detect`` pads it)."""
    if not P:
        return img
    return np.pad(img, ((P, P), (P, P)) + ((0, 0),) * (img.ndim - 2))


def _ball_covered(bands: Sequence[Tuple[int, int, int, np.ndarray]], box: Sequence[int], scale_factor: float) -> bool:
    """Whether a band of the ball's size (one scale step of slack) has a window centre at the ball's centre."""
    x, y, w, h = (int(v) for v in box)
    s = max(w, h)
    if not bands:
        return False
    H, W = bands[0][3].shape
    cx, cy = min(x + w // 2, W - 1), min(y + h // 2, H - 1)
    for lo, hi, _, mask in bands:
        if lo / scale_factor <= s <= hi * scale_factor and mask[cy, cx]:
            return True
    return False


def candidate_stats(frames: Sequence[np.ndarray], items: Sequence[Any], detector: Any) -> Dict[str, Any]:
    """Candidate recall per stage and searched share of the frame of ``detector`` (debug run):

    ``hull_recall``: balls whose centre lies in the region of interest; ``candidate_recall``: balls
    whose centre lies on a candidate band of their size (one scale step of slack) and whose size the
    pipeline scans; ``roi_share`` / ``searched_share``: mean share of the frame in the region of
    interest / under a window centre that the cascade evaluates (the union of the band masks)."""
    lo_s = 2 * detector.min_radius / detector.scale_factor
    hi_s = 2 * detector.max_radius * detector.scale_factor
    n = hull = cand = 0
    roi_share, searched = [], []
    for img, it in zip(frames, items):
        _, info = detector.detect(img, debug=True)
        roi_share.append(float((info.roi > 0).mean()))
        searched.append(float((info.candidates > 0).mean()))
        for b in it.boxes.tolist():
            n += 1
            x, y, w, h = b
            cx, cy = min(x + w // 2, img.shape[1] - 1), min(y + h // 2, img.shape[0] - 1)
            hull += bool(info.roi[cy, cx])
            s = max(w, h)
            if lo_s <= s <= hi_s:
                cand += _ball_covered(info.bands, b, detector.scale_factor) if info.bands else bool(info.candidates[cy, cx])
    return {"balls": n, "hull_recall": hull / n if n else 0.0, "candidate_recall": cand / n if n else 0.0,
            "roi_share": float(np.mean(roi_share)) if roi_share else 0.0,
            "searched_share": float(np.mean(searched)) if searched else 0.0}


def _masks(img: np.ndarray, base: Any, colour: Any = None) -> Tuple[np.ndarray, np.ndarray, Optional[np.ndarray]]:
    """The ball-colour mask (``colour``: a ColourModel or an HsvProfile; default the base's ball
    profile), the field-colour mask and the field hull (None when no field is seen)."""
    from ..pipeline.field import field_hull
    from ..pipeline.masks import hsv_mask

    c = base.ball if colour is None else colour
    bm = hsv_mask(img, c.lower, c.upper) if hasattr(c, "lower") else c.mask(img)
    gm = hsv_mask(img, base.field.lower, base.field.upper)
    hull = field_hull(gm, base.params["margin"])
    return bm, gm, (hull if hull.any() else None)


def _cand_mask(bm: np.ndarray, gm: np.ndarray, roi: Optional[np.ndarray], colour: bool, not_field: bool,
               use_hull: bool) -> np.ndarray:
    c = bm.copy() if colour else np.zeros_like(bm)
    if not_field:
        c |= 255 - gm
    return c & roi if (use_hull and roi is not None) else c


def _union(bands: Sequence[Tuple[int, int, int, np.ndarray]], shape: Tuple[int, int]) -> np.ndarray:
    u = np.zeros(shape, bool)
    for b in bands:
        u |= b[3] > 0
    return u


def windows_estimate(bands: Sequence[Tuple[int, int, int, np.ndarray]], window: int, scale_factor: float) -> float:
    """About how many windows the cascade evaluates on these candidate bands: per pyramid size s of a
    band, its mask's pixels over the square of the scan step in frame pixels (2 s / window below twice
    the window, s / window above; enlarged crops keep that step)."""
    total = 0.0
    for lo, hi, _, mask in bands:
        px = float(np.count_nonzero(mask))
        if px == 0:
            continue
        s = float(lo)
        while s <= hi:
            step = max(2.0 * s / window if s < 2 * window else s / window, 1.0)
            total += px / (step * step)
            s *= scale_factor
    return total


def _choose_candidates(frames: Sequence[np.ndarray], items: Sequence[Any], base: Any, colours: Sequence[Any],
                       window: int, budget: float, log: _Log, sets: Optional[Sequence[str]] = None,
                       threads: int = 1) -> Tuple[Any, Any, bool, Dict[str, Any]]:
    """The candidate rule, the ball colour (one of ``colours``: ColourModels or HsvProfiles), whether
    the hull stage runs, and the figures of every choice tried.

    Each choice is judged as the detector will apply it: its bands capped at ``max_windows`` (the
    budget or ``FRAME_CAP`` times it; a capped frame keeps its most compact cells), its recall and
    windows measured on the capped bands. Kept: the best recall among the choices whose mean windows
    per frame are within ``budget`` (recall within 0.005 of it counts as equal; then the fewest
    windows), or the fewest windows when none is. A rule that asks for too many windows on a few
    frames thus keeps its ball on the others, where judging it uncapped would have ruled it out (on
    rendered white-ball scenes: 0.96 of the balls within the budget against 0.87).

    ``sets`` names each item's set: the recall is then the mean of the sets' recalls, so that every
    kind of field counts alike however many balls it brings, and a rule that loses one set's balls (a
    colour table that learned one set's bright balls, against another's shaded ones) pays for it in
    full; ``recall_by_set`` records each. One set (or none given): the plain share of the balls.
    Frames are judged ``threads`` at a time (the same figures)."""
    from ..pipeline.bundle import CandidateRule
    from ..pipeline.candidates import candidate_bands

    lo_s, hi_s = 2 * base.params["min_radius"], 2 * base.params["max_radius"]
    sf = base.params["scale_factor"]
    rules = [(True, False), (False, True), (True, True)]
    caps = (budget, FRAME_CAP * budget)
    names = sorted(set(sets)) if sets is not None else ["all"]
    group = [names.index(g) for g in sets] if sets is not None else [0] * len(items)
    n_balls = np.zeros(len(names))
    # per choice: the summed searched share and windows (row 0 uncapped, then one row per cap) and the
    # balls covered per set (likewise)
    stats: Dict[Tuple[int, bool, bool, bool, float], np.ndarray] = {}
    covered: Dict[Tuple[int, bool, bool, bool, float], np.ndarray] = {}

    def one(k: int) -> List[Tuple[Tuple[int, bool, bool, bool, float], List[Tuple[float, float, float]]]]:
        """Frame k's (covered balls, searched share, windows) per choice: uncapped, then per cap."""
        img, balls = frames[k], items[k].boxes.tolist()
        out = []
        for pi, colour in enumerate(colours):
            bm, gm, roi = _masks(img, base, colour)
            for col, not_field in rules:
                if not col and pi > 0:
                    continue  # the not-field rule does not depend on the ball colour
                for use_hull in (False, True):
                    if not_field and not use_hull:
                        continue  # "not field" without the field's hull is most of any frame
                    cm = _cand_mask(bm, gm, roi, col, not_field, use_hull)
                    for d in DENSITIES:
                        bands = candidate_bands(cm, lo_s, hi_s, d)
                        row = [(float(sum(_ball_covered(bands, b, sf) for b in balls)),
                                float(_union(bands, cm.shape).mean()), windows_estimate(bands, window, sf))]
                        for cap in caps:
                            if row[0][2] > cap:  # the cap bites on this frame: judge the bands the detector keeps
                                kept = candidate_bands(cm, lo_s, hi_s, d, window, sf, cap, "compact")
                                row.append((float(sum(_ball_covered(kept, b, sf) for b in balls)),
                                            float(_union(kept, cm.shape).mean()), windows_estimate(kept, window, sf)))
                            else:
                                row.append(row[0])
                        out.append(((pi, col, not_field, use_hull, d), row))
        return out

    for k, res in zip(log.bar(range(len(items)), "candidate rules"), _map(one, range(len(items)), threads)):
        g = group[k]
        n_balls[g] += len(items[k].boxes)
        for key, row in res:
            acc = stats.setdefault(key, np.zeros((1 + len(caps), 2)))
            hits = covered.setdefault(key, np.zeros((1 + len(caps), len(names))))
            for ci, (cov, share, win) in enumerate(row):
                hits[ci, g] += cov
                acc[ci] += (share, win)
    nf = max(len(frames), 1)
    seen = n_balls > 0

    def recall(hits: np.ndarray) -> float:
        return float((hits[seen] / n_balls[seen]).mean()) if seen.any() else 0.0

    table = []
    for key, acc in stats.items():
        pi, colour, not_field, use_hull, d = key
        hits = covered[key]
        for ci, cap in enumerate(caps):
            row = {"profile": pi, "colour": colour, "not_field": not_field, "hull": use_hull, "density": d,
                   "max_windows": cap, "recall": recall(hits[1 + ci]), "searched_share": float(acc[1 + ci, 0]) / nf,
                   "windows": float(acc[1 + ci, 1]) / nf, "uncapped_recall": recall(hits[0]),
                   "uncapped_searched_share": float(acc[0, 0]) / nf, "uncapped_windows": float(acc[0, 1]) / nf}
            if sets is not None:
                row["recall_by_set"] = {n: float(hits[1 + ci, j] / n_balls[j]) for j, n in enumerate(names) if seen[j]}
            table.append(row)
    within = [t for t in table if t["windows"] <= budget]
    if within:
        top = max(t["recall"] for t in within)
        pick = min((t for t in within if t["recall"] >= top - 0.005),
                   key=lambda t: (t["windows"], -t["density"], t["max_windows"]))
    else:
        pick = min(table, key=lambda t: t["windows"])
    prof = colours[int(pick["profile"])]
    what = f"box {prof.lower}..{prof.upper}" if hasattr(prof, "lower") else f"colour table >= {prof.threshold}"
    rule = CandidateRule(bool(pick["colour"]), bool(pick["not_field"]), float(pick["density"]), base.candidates.enlarge,
                         float(pick["max_windows"]), "compact")
    log(f"candidates: {'colour' if rule.colour else ''}{'+' if rule.colour and rule.not_field else ''}"
        f"{'not-field' if rule.not_field else ''}{' in the hull' if pick['hull'] else ''}, ball {what}, "
        f"density {rule.density}, at most {rule.max_windows:.0f} windows a frame: recall {pick['recall']:.3f} "
        f"(uncapped {pick['uncapped_recall']:.3f}; best of all uncapped {max(t['uncapped_recall'] for t in table):.3f}), "
        f"searched share {pick['searched_share']:.3f}, about {pick['windows']:.0f} windows per frame (budget {budget:.0f})")
    fig = {"chosen": {**pick, "colour_source": what},
           "rules": sorted(({**t, "profile": int(t["profile"])} for t in table), key=lambda t: (-t["recall"], t["windows"]))}
    return rule, prof, bool(pick["hull"]), fig


def _negatives(items: Sequence[Any], base: Any, use_hull: bool, window: int, log: _Log) -> Tuple[List[np.ndarray], Dict[str, int]]:
    """Grey background images for the cascade's negatives: the parts of the ball-free areas (ball-free
    frames, and labelled frames minus their grown balls) where the candidate bands send the cascade,
    and the whole ball-free area of every fourth frame."""
    from ..pipeline.candidates import candidate_bands
    from ..data.datasets import read_image
    from ..engine.kernels import bgr_to_gray
    from .samples import whole_ball

    rule = base.candidates
    lo_s, hi_s = 2 * base.params["min_radius"], 2 * base.params["max_radius"]
    P = int(base.params.get("border", 0))
    bgs: List[np.ndarray] = []
    pixels = 0
    for k, it in enumerate(log.bar(items, "negatives")):
        img = read_image(it.path)
        boxes = it.boxes
        if P:  # the frame as the detector scans it: the border around it, the cut balls whole
            H0, W0 = img.shape[:2]
            boxes = np.asarray([whole_ball(b, W0, H0) for b in it.boxes.tolist()], np.int64).reshape(-1, 4) + [P, P, 0, 0]
            img = _padded(img, P)
        bm, gm, roi = _masks(img, base)
        union = _union(candidate_bands(_cand_mask(bm, gm, roi, rule.colour, rule.not_field, use_hull), lo_s, hi_s,
                                       rule.density), bm.shape)
        grey = bgr_to_gray(img)
        H, W = union.shape
        generic = k % 4 == 0  # every fourth frame gives all of its ball-free area, so that the cascade
        for x0, y0, x1, y1 in ball_free_rects(W, H, boxes, 0.5, window):  # also knows the rest of a scene
            if generic:
                bgs.append(np.ascontiguousarray(grey[y0:y1, x0:x1]))
                pixels += (x1 - x0) * (y1 - y0)
                continue
            sub = union[y0:y1, x0:x1]
            if not sub.any():
                continue
            ys, xs = np.nonzero(sub)
            gx0, gy0 = max(int(xs.min()) - window, 0), max(int(ys.min()) - window, 0)
            gx1, gy1 = min(int(xs.max()) + 1 + window, x1 - x0), min(int(ys.max()) + 1 + window, y1 - y0)
            if gx1 - gx0 >= window and gy1 - gy0 >= window:
                bgs.append(np.ascontiguousarray(grey[y0 + gy0:y0 + gy1, x0 + gx0:x0 + gx1]))
                pixels += (gx1 - gx0) * (gy1 - gy0)
    if not bgs:
        raise ValueError("no ball-free image area for the cascade's negatives (every frame is covered by balls)")
    return bgs, {"background_images": len(bgs), "background_pixels": pixels}


def _hard_negatives(items: Sequence[Any], probe: Any, opt: FitOptions, log: _Log, threads: int = 1) -> List[np.ndarray]:
    """Grey crops (the window grown by a quarter on each side) of the probe pipeline's windows that
    match no ball on fitting frames: IoU below 0.2 with every ball and the centre outside every box.
    Frames are run ``threads`` at a time, in chunks, and taken in order until there are enough."""
    from ..data.datasets import read_image
    from ..evaluate.metrics import iou_matrix
    from ..engine.kernels import bgr_to_gray
    from ..pipeline.detector import Detector

    det = Detector(model=probe.with_(stages=tuple(s for s in probe.stages if s != "hough"), scorer=None, max_balls=0,
                                     min_score=-1e12, params=dict(probe.params, min_neighbors=1)))
    out: List[np.ndarray] = []
    sel = _subset(items, max(1, opt.max_hard_negatives // 4))

    def one(it: Any) -> Tuple[np.ndarray, List[Any]]:
        img = read_image(it.path)
        return img, det.detect(img)

    chunk = 8 * max(1, threads)
    runs = (r for k in range(0, len(sel), chunk) for r in _map(one, sel[k:k + chunk], threads))
    for it, (img, dets) in zip(log.bar(sel, "bootstrapping"), runs):
        if not dets:
            continue
        P = int(probe.params.get("border", 0))
        grey = _padded(bgr_to_gray(img), P)  # crops reach into the border as the detector's windows do
        H, W = grey.shape
        boxes = np.asarray([(d.x, d.y, d.w, d.h) for d in dets], np.float64)
        iou = iou_matrix(boxes, it.boxes) if len(it.boxes) else np.zeros((len(dets), 0))
        for k, d in enumerate(dets):
            cx, cy = d.x + d.w / 2.0, d.y + d.h / 2.0
            inside = any(x <= cx < x + w and y <= cy < y + h for x, y, w, h in it.boxes.tolist())
            if inside or (iou.shape[1] and iou[k].max() >= 0.2):
                continue
            m = max(1, d.w // 4)
            x0, y0 = max(d.x + P - m, 0), max(d.y + P - m, 0)
            x1, y1 = min(d.x + d.w + P + m, W), min(d.y + d.h + P + m, H)
            if x1 - x0 >= opt.window and y1 - y0 >= opt.window:
                out.append(np.ascontiguousarray(grey[y0:y1, x0:x1]))
        if len(out) >= opt.max_hard_negatives:
            break
    return out[:opt.max_hard_negatives]


def _interleave(base: List[np.ndarray], extra: List[np.ndarray]) -> List[np.ndarray]:
    """``extra`` spread evenly through ``base`` (the trainer mines background images in list order)."""
    if not extra:
        return list(base)
    out: List[np.ndarray] = []
    step = len(base) / len(extra)
    j = 0
    for k, e in enumerate(extra):
        while j < len(base) and j < (k + 1) * step:
            out.append(base[j])
            j += 1
        out.append(e)
    return out + base[j:]


def _logistic(X: np.ndarray, y: np.ndarray, l2: float = 1.0, iters: int = 60) -> Tuple[np.ndarray, float]:
    """Weights and bias of an L2-regularised logistic regression (Newton steps) on standardised
    features, returned for the raw features."""
    mu, sd = X.mean(0), X.std(0)
    sd = np.where(sd > 1e-9, sd, 1.0)
    Z = np.c_[(X - mu) / sd, np.ones(len(X))]
    w = np.zeros(Z.shape[1])
    reg = np.r_[np.full(Z.shape[1] - 1, l2), 0.0]
    for _ in range(iters):
        p = 1.0 / (1.0 + np.exp(-np.clip(Z @ w, -40, 40)))
        g = Z.T @ (p - y) + reg * w
        Hm = (Z * (p * (1 - p))[:, None]).T @ Z + np.diag(reg + 1e-9)
        step = np.linalg.solve(Hm, g)
        w -= step
        if np.abs(step).max() < 1e-8:
            break
    weights = w[:-1] / sd
    bias = float(w[-1] - np.sum(w[:-1] * mu / sd))
    return weights, bias


def _run(detector: Any, frames: Sequence[np.ndarray], threads: int = 1) -> List[Tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per frame: boxes (N, 4), plain scores (N,) and score features (N, 10) of every window."""
    def one(img: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        dets, info = detector.detect(img, debug=True)
        return (np.asarray([(d.x, d.y, d.w, d.h) for d in dets], np.int32).reshape(-1, 4),
                np.asarray([d.score for d in dets], np.float64), info.features)

    return list(_map(one, frames, threads))


def _keep_neighbours(runs: Sequence[Tuple[np.ndarray, np.ndarray, np.ndarray]],
                     mn: int) -> List[Tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """The windows of each run with more than ``mn`` neighbours (feature 0 is their log)."""
    out = []
    for bx, sc, f in runs:
        if len(f):
            k = f[:, 0] > math.log(mn) + 1e-9
            out.append((bx[k], sc[k], f[k]))
        else:
            out.append((bx, sc, f))
    return out


def _same_ball_matrix(boxes: np.ndarray) -> np.ndarray:
    """bool (N, N): which pairs of windows ``x, y, w, h`` are one ball (``pipeline.detector.same_ball``,
    vectorised: the same IoU in float64 and the same centre test in half pixels)."""
    from ..pipeline.detector import NMS_IOU

    bx = np.asarray(boxes, np.int64).reshape(-1, 4)
    x0, y0, w, h = bx[:, 0], bx[:, 1], bx[:, 2], bx[:, 3]
    x1, y1 = x0 + w, y0 + h
    ix = np.maximum(0, np.minimum(x1[:, None], x1[None]) - np.maximum(x0[:, None], x0[None]))
    iy = np.maximum(0, np.minimum(y1[:, None], y1[None]) - np.maximum(y0[:, None], y0[None]))
    inter = (ix * iy).astype(np.float64)
    area = w.astype(np.float64) * h
    with np.errstate(invalid="ignore", divide="ignore"):
        overlap = inter / (area[:, None] + area[None] - inter) >= NMS_IOU
    cx2, cy2 = 2 * x0 + w, 2 * y0 + h  # centres in half pixels
    holds = ((2 * x0[:, None] <= cx2[None]) & (cx2[None] < 2 * x1[:, None]) &
             (2 * y0[:, None] <= cy2[None]) & (cy2[None] < 2 * y1[:, None]))  # [a, b]: a holds b's centre
    same: np.ndarray = overlap | holds | holds.T
    return same


def _one_per_ball(boxes: np.ndarray, order: np.ndarray) -> np.ndarray:
    """``order`` (best first) without the windows that are one ball with a better one kept before them
    (``pipeline.detector.same_ball``: the pipeline's rule with greedy grouping). The search's runs keep
    every group (``Detector._one_per_ball`` off), so that this drops, in the learned score's order,
    what the detector with that score drops; on runs the detector suppressed itself (the exact runs)
    it drops nothing."""
    order = np.asarray(order, np.int64)
    if len(order) < 2:
        return order
    same = _same_ball_matrix(boxes)
    alive = np.ones(len(same), bool)
    keep: List[int] = []
    for i in order.tolist():
        if alive[i]:
            keep.append(i)
            alive &= ~same[i]
    return np.asarray(keep, np.int64)


def _ball_boxes(boxes: np.ndarray, scores: np.ndarray, order: np.ndarray, keep: np.ndarray) -> np.ndarray:
    """``boxes`` with each kept window (``keep``, from ``_one_per_ball`` in ``order``) replaced by the
    score-weighted mean of the windows that are that ball (``pipeline.detector.mean_window``, the
    detector's ``box="mean"``): every other window joins the first kept window, in ``order``, that it is
    the same ball as, whatever its score, as the detector has it."""
    from ..pipeline.detector import mean_window

    out = np.array(boxes, np.int64).reshape(-1, 4)
    if len(keep) == 0 or len(keep) == len(out):
        return out
    same = _same_ball_matrix(out)
    members: Dict[int, List[int]] = {int(k): [int(k)] for k in keep}
    kept = [int(k) for k in keep]
    for i in np.asarray(order, np.int64).tolist():
        if i not in members:
            k = next((k for k in kept if same[k, i]), None)
            if k is not None:
                members[k].append(i)
    for k, ms in members.items():
        if len(ms) > 1:
            win = [(int(out[i, 0]), int(out[i, 1]), int(out[i, 2]), int(out[i, 3]), 0.0, 0.0, 0.0) for i in ms]
            out[k] = mean_window(win, [float(scores[i]) for i in ms])[:4]
    return out


def _by_plain_score(runs: Sequence[Tuple[np.ndarray, np.ndarray, np.ndarray]]) -> List[Tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """The runs with one detection per ball in the order of their plain scores, as a detector without a
    learned score returns them: the windows the score is learned from (a second window on a matched ball
    would be a negative there), each ball its best window itself (the features are the window's), not
    the mean of its windows (``box="mean"``)."""
    out = []
    for bx, sc, f in runs:
        k = _one_per_ball(bx, np.argsort(-sc, kind="stable"))
        k.sort()
        out.append((bx[k], sc[k], f[k]) if len(f) else (bx, sc, f))
    return out


def _operating(val_runs: Sequence[Tuple[np.ndarray, np.ndarray, np.ndarray]], items: Sequence[Any],
               weights: Optional[np.ndarray], bias: float, max_balls_choices: Sequence[int],
               min_precision: float, max_f1_cost: float = 1.0, box: Optional[str] = "best") -> Dict[str, Any]:
    """The best (max_balls, min_score) on the validation runs: the best F1 among points with precision
    >= min_precision whose F1 is within max_f1_cost of the best F1, else the best F1; ties to the
    higher threshold. The point carries ``best_f1`` (the best F1 of every point) and ``unfloored``
    (the best-F1 point itself), so that ``_by_rule`` can weigh it against other runs' points.
    ``box``: the runs keep every group, and the windows are counted as the detector with that ``box``
    returns them (one per ball, ``_one_per_ball``; with ``"mean"`` the kept windows' boxes are
    ``_ball_boxes``); None: the runs are a detector's own balls, counted as they are."""
    from ..evaluate.metrics import object_metrics

    ranked = []  # per frame: its scores, its balls best first and their boxes
    for boxes, plain, feats in val_runs:
        sc = plain if weights is None else 1.0 / (1.0 + np.exp(-(feats @ weights + bias))) if len(feats) else plain
        order = np.argsort(-sc, kind="stable")
        if box is None:
            ranked.append((sc, order, boxes))
            continue
        keep = _one_per_ball(boxes, order)
        ranked.append((sc, keep, _ball_boxes(boxes, sc, order, keep) if box == "mean" else boxes))
    points: List[Dict[str, Any]] = []  # per max_balls: its best-F1 point and its best point at the floor
    for mb in max_balls_choices:
        gts, ds, ss = [], [], []
        for (sc, o, shown), it in zip(ranked, items):
            if mb:
                o = o[:mb]
            gts.append(it.boxes)
            ds.append(shown[o])
            ss.append(sc[o])
        om = object_metrics(gts, ds, ss)
        thr, p, r = om.pr_curve()
        if len(thr) == 0:
            continue
        f = np.where(p + r > 0, 2 * p * r / np.where(p + r > 0, p + r, 1), 0.0)

        def point(k: int, mb: int = int(mb), om: Any = om, thr: np.ndarray = thr, p: np.ndarray = p,
                  r: np.ndarray = r, f: np.ndarray = f) -> Dict[str, Any]:
            return {"max_balls": mb, "min_score": float(thr[k]), "precision": float(p[k]), "recall": float(r[k]),
                    "f1": float(f[k]), **{k2: v for k2, v in om.at(float(thr[k])).items()
                                          if k2 in ("tp", "fp", "fn", "fp_per_image")}}

        points.append(point(int(np.argmax(f))))
        floor = np.flatnonzero(p >= min_precision)
        if floor.size:
            points.append(point(int(floor[np.argmax(f[floor])])))
    if not points:
        return {"max_balls": 1, "min_score": math.inf, "precision": 0.0, "recall": 0.0, "f1": 0.0,
                "meets_precision": False, "best_f1": 0.0, "unfloored": {}}
    for pt in points:
        pt["meets_precision"] = pt["precision"] >= min_precision
    top = max(pt["f1"] for pt in points)
    unfloored = dict(max(points, key=lambda pt: pt["f1"]))
    return _by_rule([dict(pt, best_f1=top, unfloored=unfloored) for pt in points], max_f1_cost, lambda pt: 0)


def _by_rule(points: Sequence[Dict[str, Any]], max_f1_cost: float, tie: Any) -> Dict[str, Any]:
    """The operating point's rule over points of several runs (each from ``_operating``): the best F1
    among the points at the precision floor whose F1 is within ``max_f1_cost`` of the best F1 of any
    point (``best_f1``, floor or not), else the best-F1 point (``unfloored``); ties by ``tie(point)``
    (higher wins), then the first. ``meets_precision`` of the result says which of the two it is."""
    top = max(pt["best_f1"] for pt in points)
    ok = [pt for pt in points if pt["meets_precision"] and pt["f1"] >= top - max_f1_cost]
    pool = ok or [{**pt, **pt["unfloored"]} if pt["unfloored"] else pt for pt in points]
    out = dict(max(pool, key=lambda pt: (pt["f1"], tie(pt))))
    out["meets_precision"] = bool(ok)
    return out


def _cascade(fit_items: Sequence[Any], base: Any, use_hull: bool, rule: Any, lp: Any, cand_fig: Dict[str, Any],
             opt: FitOptions, preset: str, work: Path, threads: int, log: _Log,
             progress: Optional[TextIO]) -> Tuple[Path, int, Dict[str, Any], Dict[str, Any], Dict[str, Any]]:
    """Steps 5 and 6's first half: positives, negatives, the bootstrapping round and the cascade.

    Returns the cascade file, its stage count and the record's cascade, negatives and bootstrap parts.
    """
    from .samples import make_samples
    from .cascade import train_cascade

    win = (opt.window, opt.window)
    n_boxes = sum(int((np.maximum(it.boxes[:, 2], it.boxes[:, 3]) >= 4).sum()) for it in fit_items if len(it.boxes))
    count = int(min(opt.max_positives, max(opt.min_positives, 3 * n_boxes)))
    pos = make_samples(fit_items, win, count=count, seed=opt.seed, min_size=4, border=int(base.params.get("border", 0)))
    # the work folder resumes an interrupted run of the same recipe on the same data, else starts anew
    key = json.dumps({"recipe": "bootstrap-continues", "options": asdict(opt), "preset": preset, "rule": rule.as_dict(),
                      "hull": use_hull, "colour": cand_fig["chosen"]["colour_source"], "field": [lp.field.lower, lp.field.upper],
                      "frames": sorted(str(it.path) for it in fit_items)}, sort_keys=True, default=str)
    if (work / "fit.key").is_file() and (work / "fit.key").read_text() != key:
        import shutil

        shutil.rmtree(work)
    work.mkdir(parents=True, exist_ok=True)
    (work / "fit.key").write_text(key)
    bgs, neg_fig = _negatives(fit_items, base, use_hull, opt.window, log)
    log(f"cascade: {len(pos)} positives from {n_boxes} balls, {neg_fig['background_images']} background images "
        f"({neg_fig['background_pixels'] / 1e6:.1f} M pixels)")
    t_cascade = time.perf_counter()
    boot_fig: Dict[str, Any] = {}
    train: Dict[str, Any] = dict(feature=opt.feature, mode=opt.mode, width=opt.window, height=opt.window,
                                 max_depth=opt.max_depth, num_neg=opt.num_neg, min_hit_rate=opt.min_hit_rate,
                                 max_false_alarm=opt.max_false_alarm, threads=threads, seed=opt.seed,
                                 progress=progress)
    start: Optional[Path] = None
    if opt.bootstrap_stages:
        # the bootstrapping round: the cascade's first stages, the pipeline with them on fitting frames,
        # and its windows that match no ball join the background images; the cascade then goes on from
        # those stages, so that its later stages learn the hard negatives (the round costs no stage twice)
        probe = train_cascade(pos, bgs, work / "probe", stages=min(opt.bootstrap_stages, opt.stages),
                              time_budget_s=opt.cascade_seconds, **train)
        hard = _hard_negatives(fit_items, base.with_(cascade=probe.cascade, cascade_stages=None), opt, log, threads)
        bgs = _interleave(bgs, hard)
        start = work / "probe"
        boot_fig = {"probe_stages": len(probe.stages), "hard_negatives": len(hard)}
        log(f"bootstrapping: the cascade's first {len(probe.stages)} stages give {len(hard)} false windows on fitting "
            "frames, which join the negatives of the stages after them")
    tr = train_cascade(pos, bgs, work / "cascade", stages=opt.stages, start=start,
                       time_budget_s=max(60.0, opt.cascade_seconds - (time.perf_counter() - t_cascade)), **train)
    n_stages = len(tr.stages)
    log(f"cascade: {n_stages} stages in {tr.seconds:.0f} s ({tr.stop})")
    fig = {"stages_trained": n_stages, "stop": tr.stop, "seconds": tr.seconds, "positives": int(len(pos))}
    return tr.cascade, n_stages, fig, neg_fig, boot_fig


def fit(datasets: Sequence[PathLike], out: PathLike, *, preset: str = "default", part: str = "all",
        name: Optional[str] = None, progress: Optional[TextIO] = sys.stderr, on_error: str = "raise",
        init: Any = None, **overrides: Any) -> FitResult:
    """Fit a model bundle to labelled sets (see the module docstring) and write it to ``out``.

    Args:
        datasets: one or more labelled sets (paths ``datasets.load`` reads).
        out: the bundle folder to write (replaced atomically; its work folder is ``<out>.work``).
        preset: ``"default"``, ``"fast"`` or ``"paper"`` (``PRESETS``); ``overrides`` change single
            ``FitOptions`` fields (``val_fraction``, ``threads``, ``seed``, ...).
        part: ``"all"`` (default), ``"train"`` or ``"test"`` frames of each set (the project's held-out
            rule, ``datasets.split``): pass ``"train"`` to keep a set's held-out part for ``ahcc eval``.
        name: the model's name (default: the folder's name).
        progress: where progress goes (None: silent).
        on_error: an unreadable image: ``"raise"`` (default) or ``"skip"`` (reported and left out).
        init: adapt a model instead of training a cascade: a bundled model's name, a bundle folder or a
            cascade XML (``bundle.resolve_model``). Its cascade is kept (every stage of it may be chosen)
            and everything else is learned from ``datasets`` as usual: colours, sizes, candidate rule,
            score and operating point. Minutes instead of the cascade's twenty, and a few dozen
            labelled frames of a new field are enough to learn them.

    Raises:
        FileNotFoundError: a dataset or an image it names is missing.
        ValueError: no labelled ball, a box outside its image, an unreadable image, bad options.
    """
    import cv2

    from .._internal.version import __version__
    from ..pipeline.bundle import ModelBundle, Scorer, file_digest, write_bundle
    from ..evaluate.calibrate import learn_colour_model, learn_profiles
    from ..pipeline.color import PROFILES
    from ..data.datasets import read_image
    from ..pipeline.bundle import resolve_model
    from ..engine.cascade import CascadeClassifier
    from ..pipeline.detector import Detector

    if preset not in PRESETS:
        raise ValueError(f"preset must be one of {', '.join(PRESETS)}, got {preset!r}")
    unknown = set(overrides) - set(FitOptions.__dataclass_fields__)
    if unknown:
        raise TypeError(f"unknown fit option(s): {', '.join(sorted(unknown))}")
    opt = replace(FitOptions(**PRESETS[preset]), **{k: v for k, v in overrides.items() if v is not None})
    opt.check()
    start: Optional[ModelBundle] = None
    if init is not None:
        start = resolve_model(init)
        ww, wh = CascadeClassifier(str(start.cascade)).window_size
        if ww != wh:
            raise ValueError(f"init: {start.cascade} has a {ww}x{wh} window; ahcc fit needs a square one")
        opt = replace(opt, window=int(ww))
    if on_error not in ("raise", "skip"):
        raise ValueError(f"on_error must be 'raise' or 'skip', got {on_error!r}")
    if isinstance(datasets, (str, os.PathLike)):
        datasets = [datasets]
    outdir = Path(out)
    work = outdir.parent / f"{outdir.name}.work"
    log = _Log(progress)
    t0 = time.perf_counter()
    cv2.setNumThreads(1)
    threads = opt.threads or os.cpu_count() or 1

    sets = _load_sets(datasets, part)
    items: List[Any] = []
    origin: Dict[str, str] = {}
    for s in sets:
        for it in s.items:
            origin[str(it.path)] = s.name
        items += s.items
    # every image must be readable (or is skipped), and every box inside its image
    good = []
    for it in log.bar(items, "checking images"):
        try:
            read_image(it.path, grey=True)
        except (FileNotFoundError, ValueError) as e:
            if on_error == "raise":
                raise
            log(f"skipped {it.path}: {e}")
            continue
        good.append(it)
    items = _check_boxes(good)
    fit_items, val_items = fit_split(items, opt.val_fraction, opt.seed)

    def nb(its: Sequence[Any]) -> int:
        return sum(len(it.boxes) for it in its)

    if nb(fit_items) == 0 or nb(val_items) == 0:
        raise ValueError(f"too few labelled balls to fit and validate: {nb(fit_items)} in the fitting part, "
                         f"{nb(val_items)} in the validation part (val_fraction {opt.val_fraction})")
    log(f"{len(items)} frames from {', '.join(s.name for s in sets)} ({part}): {len(fit_items)} to fit "
        f"({nb(fit_items)} balls), {len(val_items)} to validate ({nb(val_items)} balls)")

    # colour and sizes
    labelled = [it for it in fit_items if len(it.boxes)]
    prof_items = _subset(labelled, 400)
    lp = learn_profiles(prof_items, [read_image(it.path) for it in prof_items], name=name or outdir.name)
    log(f"profiles: ball {lp.ball.lower}..{lp.ball.upper} ({lp.kind}; covers {lp.recall:.3f} of the balls, "
        f"{lp.background:.3f} of the ball-free pixels), field {lp.field.lower}..{lp.field.upper}")
    r_lo, r_hi, enlarge, size_fig = _sizes(fit_items, opt.window, opt.max_enlarge)
    log(f"sizes: windows {2 * r_lo}..{2 * r_hi} px, enlarge {enlarge} (balls below the {opt.window} px window: "
        f"{100 * size_fig['share_below_window']:.1f} %)")
    from ..pipeline.bundle import PARAM_DEFAULTS, CandidateRule
    from ..pipeline.candidates import RANKS

    if opt.border == "auto":
        border, border_fig = _border(fit_items, opt.window)
    else:
        border, border_fig = int(opt.border), {"given": int(opt.border)}
    size_fig["border"] = {"pixels": border, **border_fig}
    if border:
        log(f"border: {border} black pixels around the frame ({border_fig.get('cut_balls', '?')} balls cut by the "
            "frame's edge)")
    params = dict(PARAM_DEFAULTS, min_radius=r_lo, max_radius=r_hi, scale_factor=opt.scale_factor, min_neighbors=1,
                  grouping="greedy", box=opt.box, border=border)
    base = ModelBundle(name or outdir.name, Path("."), None, lp.ball, lp.field, CandidateRule(enlarge=enlarge),
                       ("hull", "hsv", "cascade"), params)
    # the ball colour: a table learned on half of the labelled fitting frames, its thresholds (and the
    # HSV boxes) judged on the other half; the table kept is then learned on all of them
    half_a, half_b = labelled[::2], labelled[1::2] or labelled
    table = learn_colour_model(half_a, name=base.name)
    colours: List[Any] = ([table.with_threshold(t) for t in COLOUR_THRESHOLDS] if opt.colour != "box" else []) + \
        ([lp.ball] if opt.colour != "table" else [])
    judge = _subset(half_b, opt.candidate_frames)
    rule, chosen, use_hull, cand_fig = _choose_candidates([read_image(it.path) for it in judge], judge, base, colours,
                                                          opt.window, opt.window_budget, log,
                                                          [origin[str(it.path)] for it in judge], threads)
    stages = ("hull", "hsv", "cascade") if use_hull else ("hsv", "cascade")
    colour_model = None
    if not hasattr(chosen, "lower"):
        colour_model = learn_colour_model(labelled, name=base.name).with_threshold(chosen.threshold)
    base = base.with_(candidates=rule, stages=stages, colour=colour_model)

    if start is not None:
        casc, n_stages = start.cascade, CascadeClassifier(str(start.cascade)).num_stages
        cascade_fig: Dict[str, Any] = {"stages_trained": 0, "stages": n_stages, "stop": f"kept from {start.name} (init)",
                                       "seconds": 0.0, "positives": 0, "init": start.name}
        neg_fig: Dict[str, Any] = {}
        boot_fig: Dict[str, Any] = {}
        work.mkdir(parents=True, exist_ok=True)
        log(f"cascade: the {n_stages} stages of {start.name} kept (init): no training")
    else:
        casc, n_stages, cascade_fig, neg_fig, boot_fig = _cascade(fit_items, base, use_hull, rule, lp, cand_fig, opt,
                                                                  preset, work, threads, log, progress)

    # the operating point: stage count, neighbours, Hough; for each, the score learned on fitting frames
    score_items = [it for it in _subset(fit_items, opt.score_frames)]
    score_frames = [read_image(it.path) for it in score_items]
    val_frames = [read_image(it.path) for it in val_items]
    counts = [len(it.boxes) for it in fit_items if len(it.boxes)]
    per = np.bincount(counts)
    many = int(np.searchsorted(np.cumsum(per) / max(len(counts), 1), 0.99) )
    max_balls_choices = sorted({1, max(1, many)})
    choices = []
    # the last stage_choices stage counts, but not below half the stages trained: a cascade cut that short
    # passes so many windows that it is no operating point, and scoring it takes minutes (with 7 of 20
    # stages trained, the 1-stage cut alone ran over 20 minutes on 720 frames here)
    ks = list(range(max(1, n_stages - opt.stage_choices + 1, (n_stages + 1) // 2), n_stages + 1))
    from ..evaluate.metrics import match

    for k in log.bar(ks, "operating point"):
        for hough in (False, True):
            st = stages + (("hough",) if hough else ())
            b = base.with_(cascade=casc, cascade_stages=k, stages=st, params=dict(params, min_neighbors=1))
            det = Detector(model=b)
            det._one_per_ball = False  # every group: _operating applies the rule in the learned score's order
            fr, vr = _run(det, score_frames, threads), _run(det, val_frames, threads)
            for mn in opt.neighbour_choices:
                # min_neighbors mn keeps the groups of more than mn windows: approximated here by the
                # neighbour count (feature 0); the chosen point is run again exactly below
                frm, vrm = _by_plain_score(_keep_neighbours(fr, mn)), _keep_neighbours(vr, mn)
                X = [f for (_, _, f) in frm if len(f)]
                Y = [match(it.boxes, bx, sc)[0] for (bx, sc, f), it in zip(frm, score_items) if len(f)]
                weights, bias = None, 0.0
                if X:
                    Xc, Yc = np.concatenate(X), np.concatenate(Y).astype(np.float64)
                    if 5 <= Yc.sum() < len(Yc):
                        weights, bias = _logistic(Xc, Yc)
                op = _operating(vrm, val_items, weights, bias, max_balls_choices, opt.min_precision, opt.max_f1_cost,
                                box=opt.box)
                choices.append({"stages": k, "hough": hough, "min_neighbors": mn, "weights": weights, "bias": bias, **op})
    best = _by_rule(choices, opt.max_f1_cost, lambda c: -c["stages"])
    log(f"operating point: {best['stages']} stages, min_neighbors {best['min_neighbors']}, Hough "
        f"{'on' if best['hough'] else 'off'}, max_balls {best['max_balls']}, min_score {best['min_score']:.4f}: "
        f"validation precision {best['precision']:.3f}, recall {best['recall']:.3f}, F1 {best['f1']:.3f}")

    st = stages + (("hough",) if best["hough"] else ())
    scorer = None if best["weights"] is None else Scorer(tuple(float(v) for v in best["weights"]), best["bias"])
    chosen = base.with_(cascade=casc, cascade_stages=best["stages"], stages=st,
                        params=dict(params, min_neighbors=best["min_neighbors"]), scorer=scorer)
    # the exact run keeps the rule's verdict: at the floor where the floor was chosen, else the best F1
    exact_cost = opt.max_f1_cost if best["meets_precision"] else 0.0
    exact = _operating(_run(Detector(model=chosen), val_frames, threads), val_items, None, 0.0, [best["max_balls"]], opt.min_precision,
                       exact_cost, box=None)
    # the exact run's own threshold (its scores are the scorer's, so no weights are applied again)
    exact_keys = ("min_score", "precision", "recall", "f1", "tp", "fp", "fn", "fp_per_image", "meets_precision")
    best.update({k: exact[k] for k in exact_keys if k in exact})
    log(f"exact run of that point: validation precision {best['precision']:.3f}, recall {best['recall']:.3f}, "
        f"F1 {best['f1']:.3f} at min_score {best['min_score']:.4f}")
    rank_keys = ("precision", "recall", "f1", "meets_precision")
    rank_fig = {chosen.candidates.rank: {k: exact[k] for k in rank_keys}}
    current = exact  # the exact run of the point as chosen so far
    if chosen.candidates.max_windows > 0:
        # which cells a frame over its window budget keeps (candidates.RANKS): the rank that does better
        # on the validation frames at that point, by the operating point's rule (dense on a tie)
        other = next(r for r in RANKS if r != chosen.candidates.rank)
        alt = chosen.with_(candidates=replace(chosen.candidates, rank=other))
        ex = _operating(_run(Detector(model=alt), val_frames, threads), val_items, None, 0.0, [best["max_balls"]], opt.min_precision,
                        exact_cost, box=None)
        runs = {chosen.candidates.rank: exact, other: ex}
        won = _by_rule([dict(op, rank=r) for r, op in runs.items()], exact_cost, lambda op: op["rank"] == "dense")
        pick = won["rank"]
        rank_fig[other] = {k: ex[k] for k in rank_keys}
        if pick == other:
            chosen = alt
        best.update({k: won[k] for k in exact_keys if k in won})
        rank_fig[pick] = {k: won[k] for k in rank_keys}
        current = runs[pick]
        log(f"cells kept over the window budget: {pick} (validation F1 {rank_fig['dense']['f1']:.3f} dense, "
            f"{rank_fig['compact']['f1']:.3f} compact)")
    tiles_fig: Dict[str, Any] = {}
    if chosen.candidates.enlarge > 1.0:
        # whether a group of cells too long for one enlarged crop is cut into tiles (candidates.tiles):
        # the choice that does better on the validation frames at that point, by the same rule (no
        # tiles on a tie: they cost time)
        alt = chosen.with_(candidates=replace(chosen.candidates, tiles=True))
        ex = _operating(_run(Detector(model=alt), val_frames, threads), val_items, None, 0.0, [best["max_balls"]], opt.min_precision,
                        exact_cost, box=None)
        won = _by_rule([dict(current, tiles=False), dict(ex, tiles=True)], exact_cost, lambda op: not op["tiles"])
        if won["tiles"]:
            chosen = alt
            best.update({k: won[k] for k in exact_keys if k in won})
        tiles_fig = {"off": {k: current[k] for k in rank_keys}, "on": {k: ex[k] for k in rank_keys}}
        log(f"long groups of cells cut into tiles: {'yes' if won['tiles'] else 'no'} (validation F1 "
            f"{tiles_fig['off']['f1']:.3f} without, {tiles_fig['on']['f1']:.3f} with)")
    validation: Dict[str, Any] = {"split": f"validation part of the fitted frames ({len(val_items)} frames, "
                                              f"{nb(val_items)} balls; "
                           f"seeded hash of file names, seed {opt.seed}, fraction {opt.val_fraction})",
                  "level": "object", "iou": 0.5, **{k: best[k] for k in ("precision", "recall", "f1", "tp", "fp", "fn",
                                                                          "fp_per_image") if k in best},
                  "candidates": {**cand_fig["chosen"], "rank": chosen.candidates.rank, "ranks": rank_fig,
                                 "tiles": chosen.candidates.tiles, "tiles_choice": tiles_fig},
                  "meets_min_precision": best["meets_precision"],
                  "min_precision": opt.min_precision,
                  "choices": [{k: v for k, v in c.items() if k not in ("weights", "bias", "unfloored")} for c in choices]}
    final = chosen.with_(max_balls=best["max_balls"],
                         min_score=float(best["min_score"]) if math.isfinite(best["min_score"]) else 1e9)
    used = fit_items + val_items
    trained = "".join(f"{Path(it.path).name} {file_digest(it.path)}\n" for it in used)
    seconds = round(time.perf_counter() - t0, 1)
    adapted = f", the cascade of {start.name} kept (init)" if start is not None else ""
    record = {"description": f"ahcc fit (preset {preset}) on {', '.join(s.name for s in sets)}{adapted}",
              "data": {"sets": [{"set": s.name, "path": str(s.root), "kind": s.kind, "part": part,
                                 "frames": len(s.items)} for s in sets],
                       "licences": {s.name: _licence(s.root) for s in sets},
                       "split": f"the {part!r} frames of each set; validation: {validation['split']}"},
              "validation": validation,
              "fit": {"preset": preset, "options": {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(opt).items()},
                      "profiles": lp.as_dict(), "sizes": size_fig, "negatives": neg_fig, "bootstrap": boot_fig,
                      "cascade": cascade_fig,
                      "seconds": seconds, "version": __version__},
              "trained_on": "trained_on.txt"}
    final = final.with_(record=record)
    files = validation_report(final, val_items, work / "report", _report(final, validation, log.lines), jobs=threads)
    log(f"report: validation PR curve, confusion matrix and ablation ({len(val_items)} frames)")
    path = write_bundle(outdir, final, {"trained_on.txt": trained.encode(), **files})
    import shutil

    shutil.rmtree(work, ignore_errors=True)
    log(f"model bundle written to {path} ({time.perf_counter() - t0:.0f} s)")
    return FitResult(path, validation, seconds, log.lines)


def _report(b: Any, validation: Dict[str, Any], lines: Sequence[str]) -> str:
    v = validation
    out = [f"# Model `{b.name}` (ahcc fit)", "",
           f"Validation ({v['split']}), object level, IoU >= 0.5: precision {100 * v['precision']:.1f} %, "
           f"recall {100 * v['recall']:.1f} %, F1 {100 * v['f1']:.1f} % (TP {v.get('tp')}, FP {v.get('fp')}, "
           f"FN {v.get('fn')}).", "",
           "These figures come from frames carved out of the training data for choosing the operating point;",
           "score the model on held-out frames with `ahcc eval DATASET --model <this folder>`.", "",
           "## Operating points tried (validation)", "",
           "| stages | Hough | min_neighbors | max_balls | min_score | precision | recall | F1 |", "|---|---|---|---|---|---|---|---|"]
    for c in sorted(v["choices"], key=lambda c: -c["f1"])[:20]:
        out.append(f"| {c['stages']} | {'on' if c['hough'] else 'off'} | {c['min_neighbors']} | {c['max_balls']} | "
                   f"{c['min_score']:.4f} | {100 * c['precision']:.1f} | {100 * c['recall']:.1f} | {100 * c['f1']:.1f} |")
    out += ["", "## Log", "", "```"] + list(lines) + ["```", ""]
    return "\n".join(out)


def validation_report(bundle: Any, val_items: Sequence[Any], scratch: Path, fit_text: str = "",
                      jobs: int = 1) -> Dict[str, bytes]:
    """The bundle's ``report.md`` (and ``confusion.png``, ``pr_curve.png`` when matplotlib is
    installed) on its validation frames: the figures at the operating point, the image-level confusion
    matrix, the PR curve over the score (the same model with ``min_score`` lifted, so the whole curve
    shows), the ablation (the paper's Table 4 rows, each with the bundle's other settings), then
    ``fit_text`` (the operating points tried and the log); ``jobs`` frames at a time. Returns file name -> bytes."""
    import shutil

    from ..pipeline.detector import ABLATION
    from ..evaluate.metrics import run, summarise
    from ..pipeline.detector import Detector
    from ..evaluate.report import ablation_table, write_report

    def summary_of(b: Any) -> Tuple[Dict[str, Any], List[Any]]:
        recs = run(val_items, Detector(model=b).detect, show_progress=False, jobs=jobs)
        return summarise(recs), recs

    at_point, records = summary_of(bundle)
    open_summary, _ = summary_of(bundle.with_(min_score=-1e12))
    at_point["_object_metrics"] = open_summary.get("_object_metrics")
    rows = [{"stages": st, "summary": summary_of(bundle.with_(stages=st))[0]} for st in ABLATION]
    header = {"frames": f"the validation part of the fitted frames ({len(val_items)}), never used to fit the cascade "
                        "or the score", "model": bundle.name,
              "operating point": f"{bundle.cascade_stages} stages, stages {' + '.join(bundle.stages)}, min_neighbors "
                                 f"{bundle.params['min_neighbors']}, max_balls {bundle.max_balls}, min_score "
                                 f"{bundle.min_score:.4f}",
              "PR curve": "over the score, min_score lifted",
              "ablation": "the bundle with only those stages (without the colour stage the learned score's colour "
                          "features are zero, so its threshold may drop every window)"}
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    files: Dict[str, bytes] = {}
    try:
        write_report(scratch, f"Model {bundle.name}: validation", header, at_point, records, rows, n_frames=0)
        for name in ("confusion.png", "pr_curve.png"):
            if (scratch / name).is_file():
                files[name] = (scratch / name).read_bytes()
        text = (scratch / "report.md").read_text()
        text = text.replace("## Frames\n\nLabelled balls blue; detections green (match) or red (false alarm).\n\n", "")
    except ImportError:  # no matplotlib: the tables without the pictures
        from ..evaluate.report import metrics_table

        text = "\n".join([f"# Model {bundle.name}: validation", ""] + [f"- {k}: {v}" for k, v in header.items()] + [""]
                          + metrics_table(at_point) + ["## Ablation (the paper's Table 4)", ""] + ablation_table(rows))
    files["report.md"] = (text.rstrip("\n") + "\n\n" + fit_text).encode()
    return files
