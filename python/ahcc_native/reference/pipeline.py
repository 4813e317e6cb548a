"""Reference AHCC pipeline: the data flow of ``cpp/src/pipeline/pipeline.cpp`` (``detect_balls``), stage by stage.

``cpp/src/pipeline/pipeline.cpp`` is the implementation; this module is its specification in Python, on the
NumPy reference kernels: the reference cascade, ``reference.hsv_mask``, ``reference.field_mask.field_hull``,
``reference.hough_circles``, ``reference.bgr_to_gray``, ``reference.group_rectangles``,
``reference.resize_linear_exact``, ``reference.candidates``, ``reference.hough.circle_support``,
``reference.run_labels`` and ``reference.median_value`` (NumPy throughout, except the field hull's
fill, which is OpenCV's in the native code too: see ``reference.field_mask``). Argument checks, model
loading and the operating point are ``ahcc_native.Detector``'s own (this Detector is its subclass); only
the data flow and the kernels are here. The tests hold the native detector to this one exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, List, Optional, Tuple

import numpy as np

from ..pipeline.color import HsvProfile
from ..pipeline.detector import (GROUP_EPS, HOUGH_WINDOW, DebugInfo, Detection, Detector as _Detector, mean_window,
                                 same_ball, turf_hue)
from .candidates import band_boxes, box_tiles, candidate_bands, score_features
from .cascade import CascadeClassifier
from .colour_lut import colour_lut_mask
from .field_mask import field_hull
from .group_rectangles import group_greedy, group_rectangles
from .hough import circle_support, hough_circles
from .hsv_mask import hsv_mask
from .median_value import median_value
from .resize import bgr_to_gray, resize_linear_exact
from .run_labels import run_labels

__all__ = ["Detector", "Kernels", "analysis_image", "detect", "reference_kernels"]


@dataclass(frozen=True)
class Kernels:
    """The kernels the data flow runs on: the NumPy references by default (:func:`reference_kernels`); the
    tests also run it on the native kernels, to compare every stage with the one-call C++ pipeline."""

    cascade: Callable[..., Any]
    hsv_mask: Callable[[np.ndarray, Tuple[int, int, int], Tuple[int, int, int]], np.ndarray]
    field_hull: Callable[..., np.ndarray]
    hough_circles: Callable[..., np.ndarray]
    bgr_to_gray: Callable[[np.ndarray], np.ndarray]
    group_rectangles: Callable[[np.ndarray, int, float], np.ndarray]
    resize_linear_exact: Callable[[np.ndarray, Tuple[int, int]], np.ndarray]
    candidate_bands: Callable[..., List[Tuple[int, int, int, np.ndarray]]]
    band_boxes: Callable[[np.ndarray, int, int], np.ndarray]
    colour_lut_mask: Callable[[np.ndarray, np.ndarray], np.ndarray]
    group_greedy: Callable[..., Tuple[np.ndarray, np.ndarray]]
    circle_support: Callable[[np.ndarray, float, float, float, float], float]
    run_labels: Callable[[np.ndarray], Tuple[np.ndarray, np.ndarray]]
    median_value: Callable[[np.ndarray], int]


def reference_kernels() -> Kernels:
    return Kernels(CascadeClassifier, hsv_mask, field_hull, hough_circles, bgr_to_gray, group_rectangles,
                   resize_linear_exact, candidate_bands, band_boxes, colour_lut_mask, group_greedy, circle_support,
                   run_labels, median_value)


def _similar_counts(groups: np.ndarray, raw: np.ndarray, eps: float) -> np.ndarray:
    """For each group rectangle, the raw windows similar to it (OpenCV's SimilarRects rule)."""
    if len(groups) == 0:
        return np.zeros(0, np.int64)
    g = groups.astype(np.float64)[:, None, :]
    r = raw.astype(np.float64)[None, :, :]
    delta = eps * (np.minimum(g[..., 2], r[..., 2]) + np.minimum(g[..., 3], r[..., 3])) * 0.5
    ok = ((np.abs(g[..., 0] - r[..., 0]) <= delta) & (np.abs(g[..., 1] - r[..., 1]) <= delta)
          & (np.abs(g[..., 0] + g[..., 2] - r[..., 0] - r[..., 2]) <= delta)
          & (np.abs(g[..., 1] + g[..., 3] - r[..., 1] - r[..., 3]) <= delta))
    counts: np.ndarray = np.maximum(ok.sum(axis=1), 1)
    return counts


def _clip(rects: np.ndarray, shape: Tuple[int, int]) -> np.ndarray:
    r = np.asarray(rects, np.int64).reshape(-1, 4)
    x0, y0 = np.maximum(r[:, 0], 0), np.maximum(r[:, 1], 0)
    x1, y1 = np.minimum(r[:, 0] + r[:, 2], shape[1]), np.minimum(r[:, 1] + r[:, 3], shape[0])
    out = np.stack([x0, y0, x1 - x0, y1 - y0], axis=1)
    return out[(out[:, 2] > 0) & (out[:, 3] > 0)].astype(np.int32)


def _blobs(cand: np.ndarray, min_area: int, labels: Callable[[np.ndarray], Tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """8-connected blobs of at least ``min_area`` pixels as (x, y, w, h), sorted by (y, x, w, h)
    (``labels`` is a ``run_labels`` kernel: its components are ``x, y, w, h, area``)."""
    comps = labels(cand)[1]
    boxes = [tuple(int(v) for v in c[:4]) for c in comps.tolist() if c[4] >= min_area]
    boxes.sort(key=lambda b: (b[1], b[0], b[2], b[3]))
    return np.asarray(boxes, np.int32).reshape(-1, 4)


def _level_fits(img: Tuple[int, int], win: Tuple[int, int], scale_factor: float, lo: int, hi: int) -> bool:
    """Whether the cascade pyramid on an ``img`` = (w, h) image has a level whose window width lies in
    ``[lo, hi]`` (its scale list: factors multiplied in double, sizes rounded from float32)."""
    f = 1.0
    while True:
        if not (win[0] * f <= img[0] + 1.0 and win[1] * f <= img[1] + 1.0):
            return False
        if round(win[0] * f) > img[0] or round(win[1] * f) > img[1]:
            return False
        ww = int(np.rint(np.float32(win[0]) * np.float32(f)))
        if ww > hi:
            return False
        if ww >= lo:
            return True
        f *= scale_factor


def analysis_image(img: np.ndarray, f: int) -> np.ndarray:
    """Every ``f``-th pixel of every ``f``-th row: pixel ``(i, j)`` of the ``(ceil(H / f), ceil(W / f))``
    result is ``img[min(f i + f // 2, H - 1), min(f j + f // 2, W - 1)]`` (``pipeline.hpp``, analysis_image)."""
    if f == 1:
        return img
    H, W = img.shape[:2]
    rows = np.minimum(np.arange(-(-H // f)) * f + f // 2, H - 1)
    cols = np.minimum(np.arange(-(-W // f)) * f + f // 2, W - 1)
    return np.ascontiguousarray(img[rows][:, cols])


def _upsampled(m: np.ndarray, f: int, shape: Tuple[int, int]) -> np.ndarray:
    """An analysis-image mask at the frame's ``shape``: frame pixel ``(y, x)`` takes ``(y // f, x // f)``."""
    if f == 1:
        return m
    return np.ascontiguousarray(m[np.arange(shape[0]) // f][:, np.arange(shape[1]) // f])


def _box(d: Detection) -> Tuple[int, int, int, int]:
    return d.x, d.y, d.w, d.h


def _lround(v: float) -> int:
    """C's lround: half away from zero."""
    return int(math.floor(abs(v) + 0.5)) * (1 if v >= 0 else -1)


class Detector(_Detector):
    """Same arguments and results as ``ahcc_native.Detector``; the data flow in Python on ``kernels``
    (the NumPy references unless given)."""

    def __init__(self, *args: Any, kernels: Optional[Kernels] = None, **kwargs: Any) -> None:
        self._k = kernels if kernels is not None else reference_kernels()
        super().__init__(*args, **kwargs)

    def _cascade(self, path: Any, stages: Optional[int]) -> Any:
        return self._k.cascade(path, stages)

    def _median_value(self, frame: np.ndarray) -> int:
        return int(self._k.median_value(frame))

    def _turf_hue(self, frame: np.ndarray) -> Optional[int]:
        return turf_hue(frame)  # NumPy

    def _scan_band(self, gray: np.ndarray, band: Tuple[int, int, int, np.ndarray]) -> List[np.ndarray]:
        """The raw windows of one candidate band (``cpp/src/pipeline/pipeline.cpp``, ``scan_band``)."""
        assert self._clf is not None
        s0, s1, step, bmask = band
        H, W = gray.shape
        win_w, win_h = self._clf.window_size
        sf = self.scale_factor
        out: List[np.ndarray] = []
        lo, hi = max(s0, win_w), s1
        if lo <= hi and _level_fits((W, H), (win_w, win_h), sf, lo, hi):
            out.append(np.asarray(self._clf.detect_multi_scale(gray, sf, 0, (lo, 0), (hi, H), bmask, self.num_threads),
                                  np.int32).reshape(-1, 4))
        k = min(self.candidates.enlarge, win_w / s0)
        top = min(s1, win_w - 1)
        if not k > 1.0 or top < s0:
            return out
        grow = top // 2 + 2
        boxes: List[List[int]] = []
        for b in self._k.band_boxes(bmask, step, grow).tolist():
            if max(b[2], b[3]) <= 12 * top:
                boxes.append(b)
            elif self.candidates.tiles:
                boxes += box_tiles(bmask, step, b, 4 * top, grow).tolist()
        boxes.sort(key=lambda b: b[2] * b[3])
        budget, used = H * W // 4, 0
        for bx, by, bw, bh in boxes:
            if used + bw * bh > budget:
                break
            used += bw * bh
            uw, uh = _lround(bw * k), _lround(bh * k)
            mw = top * uw // bw
            if uw < win_w or uh < win_h or mw < win_w:
                continue
            up = self._k.resize_linear_exact(np.ascontiguousarray(gray[by:by + bh, bx:bx + bw]), (uw, uh))
            rows = by + (np.arange(uh, dtype=np.int64) * bh) // uh
            cols = bx + (np.arange(uw, dtype=np.int64) * bw) // uw
            umask = np.ascontiguousarray(bmask[rows][:, cols])
            if not _level_fits((uw, uh), (win_w, win_h), sf, win_w, mw):
                continue
            r = np.asarray(self._clf.detect_multi_scale(up, sf, 0, (win_w, win_h), (mw, uh), umask, self.num_threads),
                           np.int32).reshape(-1, 4)
            fx, fy = bw / uw, bh / uh
            out.append(np.asarray([(bx + _lround(x * fx), by + _lround(y * fy), max(1, _lround(w * fx)),
                                    max(1, _lround(h * fy))) for x, y, w, h in r.tolist()], np.int32).reshape(-1, 4))
        return out

    def _run(self, img: np.ndarray, prof: HsvProfile, debug: bool, f: int) -> Any:
        """The data flow of ``cpp/src/pipeline/pipeline.cpp`` (``detect_balls``), stage by stage on ``self._k``;
        colour, field and candidates on the analysis image at scale ``f``."""
        k = self._k
        H, W = img.shape[:2]
        small = analysis_image(img, f)
        full = np.full((H, W), 255, np.uint8)
        zeros = np.zeros((H, W), np.uint8)
        empty = np.zeros((0, 4), np.int32)
        st, rule, scored = self.stages, self.candidates, self.scorer is not None
        gray = k.bgr_to_gray(img)
        need_field = "hull" in st or ("hsv" in st and (rule.not_field or scored))
        need_ball = "hsv" in st and (rule.colour or scored)
        fld = self.field_profile(img)
        green = k.hsv_mask(small, fld.lower, fld.upper) if need_field else None
        ball = None
        if need_ball:
            cm = self.colour_model
            ball = k.hsv_mask(small, prof.lower, prof.upper) if cm is None else k.colour_lut_mask(small, cm.table)
        roi: Optional[np.ndarray] = None
        if "hull" in st:
            assert green is not None
            hull = k.field_hull(green, -(-self.margin // f))
            if hull.any():
                roi = hull
        cand: Optional[np.ndarray] = roi
        if "hsv" in st:
            parts: List[np.ndarray] = []
            if rule.colour:
                assert ball is not None
                parts.append(ball)
            if rule.not_field:
                assert green is not None
                parts.append(255 - green)
            c = parts[0] if len(parts) == 1 else (parts[0] | parts[1])
            cand = c if roi is None else (c & roi)
        lo_s, hi_s = 2 * self.min_radius, 2 * self.max_radius
        bands: List[Tuple[int, int, int, np.ndarray]] = []
        blobs, raw, windows = empty, empty, empty
        if "cascade" in st:
            assert self._clf is not None
            win = self._clf.window_size
            chunks: List[np.ndarray] = []
            if "hsv" in st:
                assert cand is not None
                lo_a = max(lo_s // f, 1)
                hi_a = max(lo_a, -(-hi_s // f))
                bands = k.candidate_bands(cand, lo_a, hi_a, rule.density, max(win[0] // f, 1), self.scale_factor,
                                          rule.max_windows / (f * f), rule.rank)
                if f > 1:  # the analysis image's bands as the frame's
                    bands = [(max(lo_s, f * b0), min(hi_s, f * b1 + f - 1), f * g, _upsampled(m, f, (H, W)))
                             for b0, b1, g, m in bands if max(lo_s, f * b0) <= min(hi_s, f * b1 + f - 1)]
                for b in bands:
                    if b[3].any():
                        chunks += self._scan_band(gray, b)
            elif _level_fits((W, H), win, self.scale_factor, lo_s, hi_s):
                mask = None if cand is None else _upsampled(cand, f, (H, W))
                chunks.append(np.asarray(self._clf.detect_multi_scale(gray, self.scale_factor, 0, (lo_s, 0), (hi_s, H), mask,
                                                                      self.num_threads), np.int32).reshape(-1, 4))
            raw = np.concatenate(chunks) if chunks else empty
            if len(raw):
                raw = np.unique(raw, axis=0)
                raw = raw[np.lexsort((raw[:, 0], raw[:, 1], raw[:, 3], raw[:, 2]))]
            if self.grouping == "greedy":
                groups, counts = k.group_greedy(raw, self.min_neighbors, GROUP_EPS)
                keep = [i for i, g in enumerate(groups.tolist()) if len(_clip(np.asarray([g]), (H, W)))]
                windows = _clip(groups[keep], (H, W)) if keep else empty
                neigh = np.asarray(counts, np.int64)[keep]
            else:
                if len(raw):
                    windows = _clip(k.group_rectangles(raw, self.min_neighbors, GROUP_EPS), (H, W))
                neigh = _similar_counts(windows, raw, GROUP_EPS)
        else:
            assert cand is not None
            blobs = _blobs(cand, -(-self.min_blob_area // (f * f)), self._k.run_labels) * f
            sq = []
            for x, y, w, h in blobs.tolist():
                s = max(w, h)
                sq.append((x + w // 2 - s // 2, y + h // 2 - s // 2, s, s))
            windows = _clip(np.asarray(sq, np.int32).reshape(-1, 4), (H, W))
            neigh = np.ones(len(windows), np.int64)
        found: List[Tuple[Detection, List[float]]] = []
        for (x, y, w, h), n in zip(windows.tolist(), neigh.tolist()):
            cx, cy, r, support = x + w / 2.0, y + h / 2.0, w / 2.0, 0.0
            if "hough" in st:
                m = max(w // 4, 1)
                px, py = max(x - m, 0), max(y - m, 0)
                fd = -(-w // HOUGH_WINDOW)  # wider windows: every fd-th pixel of the patch
                ws = w // fd
                patch = np.ascontiguousarray(gray[py:min(y + h + m, H), px:min(x + w + m, W)][::fd, ::fd])
                side = max(patch.shape)
                circles = k.hough_circles(patch, 1.0, float(side), self.hough_param1,
                                          self.hough_param2, max(ws // 4, 1), max(3 * ws // 4, 2))
                hit = None
                for c_ in np.asarray(circles, np.float32).reshape(-1, 3).tolist():
                    fx, fy = px + float(c_[0]) * fd, py + float(c_[1]) * fd
                    if x <= fx < x + w and y <= fy < y + h:
                        hit = (fx, fy, c_)
                        break
                if hit is None:
                    continue
                support = self._k.circle_support(patch, hit[2][0], hit[2][1], hit[2][2], self.hough_param1)
                cx, cy, r = float(hit[0]), float(hit[1]), float(hit[2][2]) * fd
            feats = score_features((x, y, w, h), int(n), support, gray, ball, green, f)
            if self.scorer is not None:
                z = self.scorer.bias
                for wk, fk in zip(self.scorer.weights, feats):
                    z += wk * fk
                score = 1.0 / (1.0 + math.exp(-z))
            else:
                score = float(n) * (1.0 + support) if "hough" in st else float(n)
            found.append((Detection(x, y, w, h, cx, cy, r, score), feats))
        found.sort(key=lambda t: (-t[0].score, t[0].y, t[0].x))
        kept: List[Tuple[Detection, List[float]]] = []
        one_per_ball = self.grouping == "greedy" and self._one_per_ball
        for t in found:
            if t[0].score < self.min_score:
                continue
            if self.max_balls and len(kept) >= self.max_balls:
                break
            if one_per_ball and any(same_ball(_box(o[0]), _box(t[0])) for o in kept):
                continue
            kept.append(t)
        if one_per_ball and self.box == "mean" and kept:
            # every other window, whatever its score, joins the first ball kept that it is the same ball as
            members: List[List[Detection]] = [[d] for d, _ in kept]
            ids = {id(d) for d, _ in kept}
            for d, _ in found:
                if id(d) not in ids:
                    owner = next((j for j, (o, _) in enumerate(kept) if same_ball(_box(o), _box(d))), None)
                    if owner is not None:
                        members[owner].append(d)
            kept = [(Detection(*mean_window([(m.x, m.y, m.w, m.h, m.cx, m.cy, m.r) for m in ms], [m.score for m in ms]),
                               score=d.score) if len(ms) > 1 else d, fs) for ms, (d, fs) in zip(members, kept)]
        found = kept
        dets = [d for d, _ in found]
        if not debug:
            return dets
        def up(m: Optional[np.ndarray]) -> Optional[np.ndarray]:
            return None if m is None else _upsampled(m, f, (H, W))

        ball, green, roi, shown = up(ball), up(green), up(roi), up(cand)
        if "cascade" in st and "hsv" in st:
            shown = zeros.copy()
            for b in bands:
                shown |= b[3]
        info = DebugInfo(prof, ball if ball is not None else zeros, green if green is not None else zeros,
                         roi if roi is not None else full, shown if shown is not None else full, blobs, raw, windows,
                         bands, np.asarray([f for _, f in found], np.float64).reshape(-1, 10))
        return dets, info


def detect(frame: np.ndarray, **options: Any) -> List[Detection]:
    out: List[Detection] = Detector(**options).detect(frame)
    return out
