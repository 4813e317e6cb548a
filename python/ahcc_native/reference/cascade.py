"""Reference cascade detector: OpenCV 4.x ``CascadeClassifier.detectMultiScale``, in NumPy.

The detector, as OpenCV 4.x runs it on the CPU (every rule below is checked against ``cv2`` in
``tests/test_reference.py``):

1. **Grey input.** A BGR image is converted with :func:`~.resize.bgr_to_gray`.
   An image narrower or lower than the cascade window gives no detections.
2. **Scales** (:func:`scale_factors`). ``factor`` starts at 1.0 (double) and is multiplied by
   ``scale_factor`` (double) while the window ``round(W * factor), round(H * factor)`` (double
   product, rounded half to even) fits the image; each factor is stored as float32. Then, in
   order, with the window now computed from the *float32* factor (float32 product, rounded half
   to even): stop at the first window wider or higher than ``max_size`` (``max_size`` with a 0
   component means the image size); skip windows narrower or lower than ``min_size``. If no
   scale survives, the single stored factor whose window is nearest to ``min_size`` (squared
   L2 distance in ints, first one on ties) is used.
3. **Levels.** For a float32 factor ``s`` the level is the grey image resized with
   :func:`~.resize.resize_linear_exact` to ``(round(Wimg / s), round(Himg / s))`` (float32
   division, rounded half to even); same size means a copy. Features are never scaled.
4. **Integrals** of each level (:func:`~.integral.integral_int64`): sum, squared sum and, when
   some feature is tilted, the tilted sum. OpenCV stores them as int32 tables that wrap modulo
   2**32 (the squared-sum table wraps on any image above ~33,000 bright pixels); a rectangle sum
   read from them equals the exact sum as long as it fits in int32, which holds for every window
   of at most 1024 x 1024 pixels (the loader's limit). The squared sum of a window is read as
   *unsigned* 32 bits, i.e. exact modulo 2**32 (so exact for windows up to about 257 x 257, and
   wrapped beyond, which OpenCV then mostly rejects in rule 6).
5. **Scan.** ``step = 1 if s >= 2 else 2`` (float32 compare). Window origins ``x`` run over
   ``0, step, ...`` below ``w + 1 - W`` (w, h: level size; W, H: cascade window) and ``y`` over
   ``0, step, ...`` below :func:`scanned_rows` ``(h, H, step, nstripes)``, which is ``h + 1 - H``
   except that OpenCV's row stripes can drop the last row of a level (``nstripes`` =
   :func:`stripe_count` of the first level). Rows are independent; within a row, a window
   *rejected by stage 0* makes the scan skip the next origin (``x += 2 * step``); a window
   refused by the variance test, or rejected by a later stage, does not.
6. **Variance (HAAR only).** On the window shrunk by one pixel on every side, ``area =
   (W - 2) * (H - 2)``; ``S`` its int sum, ``Q`` its squared sum (unsigned 32-bit). In double:
   ``nf = area * Q - S * S``; ``nf <= 0`` refuses the window; else ``vnf = float32(1.0 /
   sqrt(nf))`` and the window is refused unless ``area * vnf < 0.1`` (double product), i.e. the
   inner standard deviation is above 10 grey levels.
7. **HAAR feature value**, all float32 operations rounded one by one (no fused multiply-add)::

       v = w0 * float32(S0) + w1 * float32(S1)
       if w2 != 0: v = v + w2 * float32(S2)
       v = v * vnf

   with ``S_k`` the int sum of rectangle k: upright ``(x, y, w, h)`` is
   ``I[y, x] - I[y, x + w] - I[y + h, x] + I[y + h, x + w]``; tilted is ``T[y, x] -
   T[y + h, x - h] - T[y + w, x + w] + T[y + w + h, x + w - h]`` on the tilted integral.
   A node goes left when ``v < threshold`` (float32 compare).
8. **LBP feature value**: the cell ``(x, y, w, h)`` spans a 3 x 3 grid of ``w x h`` cells; the 8
   outer cell sums are compared (``>=``) with the centre sum giving bits TL 128, T 64, TR 32,
   R 16, BR 8, B 4, BL 2, L 1. A node goes left when bit ``code`` of its 256-bit subset is
   set: ``(subset[code >> 5] >> (code & 31)) & 1``. No variance test, no normalisation.
9. **Trees.** From the root, follow children until a child ``<= 0``, which is leaf ``-child`` of
   that tree. A stage's leaf values (float32) are summed in **double**, tree after tree in file
   order; the window is rejected at the first stage whose sum is ``< float32(threshold -
   1e-5f)`` (float32 subtraction). A window passing every stage is a detection.
10. **Raw rectangle** of a detection at ``(x, y)`` of level ``s``: ``(round(x * s), round(y *
    s), round(W * s), round(H * s))``, float32 products rounded half to even.
11. **Grouping**: :func:`~.group_rectangles.group_rectangles` with ``eps = 0.2`` and
    ``min_neighbors`` (``<= 0`` keeps the raw rectangles).
12. **Clipping**: every rectangle is intersected with the image ``(0, 0, Wimg, Himg)``; empty
    intersections are dropped.

Extension beyond OpenCV: ``mask``. A raw rectangle ``(x, y, w, h)`` is kept only when
``mask[min(y + h // 2, Himg - 1), min(x + w // 2, Wimg - 1)] != 0`` (its centre pixel);
filtering happens before grouping. Without a mask the result is OpenCV's.

The set of detections does not depend on threads; OpenCV's *order* does (its raw list is
filled by parallel stripes). This reference emits raw rectangles level by level, row by row,
left to right, which is exactly OpenCV's order with ``cv2.setNumThreads(1)``; the grouped
result then has the same order too.
"""

from __future__ import annotations

import os
from typing import List, Optional, Sequence, Tuple

import numpy as np

from .._internal.validate import check_image, check_int, check_mask, check_scale_factor, check_size
from ..engine.cascade_model import CascadeModel, load_cascade
from .group_rectangles import group_rectangles
from .integral import integral_int64
from .resize import bgr_to_gray, resize_linear_exact

__all__ = [
    "CascadeClassifier",
    "scale_factors",
    "level_size",
    "stripe_count",
    "scanned_rows",
    "clip_rects",
    "filter_by_mask",
    "GROUP_EPS",
    "THRESHOLD_EPS",
]

GROUP_EPS = 0.2
THRESHOLD_EPS = np.float32(1e-5)
VARIANCE_LIMIT = 0.1
LBP_BITS = ((0, 0, 128), (1, 0, 64), (2, 0, 32), (2, 1, 16), (2, 2, 8), (1, 2, 4), (0, 2, 2), (0, 1, 1))


def _round_f32(v: "np.ndarray | np.floating | float") -> np.ndarray:
    """``cvRound`` of a float32 value: round half to even."""
    return np.rint(np.asarray(v, np.float32)).astype(np.int64)


def scale_factors(
    image_size: Tuple[int, int],
    window_size: Tuple[int, int],
    scale_factor: float,
    min_size: Tuple[int, int] = (0, 0),
    max_size: Tuple[int, int] = (0, 0),
) -> List[np.float32]:
    """The float32 scale factors OpenCV scans (rule 2 of the module docstring).

    Args:
        image_size: ``(width, height)`` of the image.
        window_size: ``(width, height)`` of the cascade window.
    """
    iw, ih = image_size
    W, H = window_size
    if iw < W or ih < H:
        return []
    maxw, maxh = max_size
    if maxw == 0 or maxh == 0:
        maxw, maxh = iw, ih
    minw, minh = min_size

    candidates: List[np.float32] = []
    factor = 1.0
    while True:
        ww, wh = int(np.rint(W * factor)), int(np.rint(H * factor))
        if ww > iw or wh > ih:
            break
        candidates.append(np.float32(factor))
        factor *= scale_factor

    def window(s: np.float32) -> Tuple[int, int]:
        return int(_round_f32(np.float32(W) * s)), int(_round_f32(np.float32(H) * s))

    chosen: List[np.float32] = []
    for s in candidates:
        ww, wh = window(s)
        if ww > maxw or wh > maxh:
            break
        if ww < minw or wh < minh:
            continue
        chosen.append(s)

    if not chosen and candidates:
        dist = [(minw - ww) ** 2 + (minh - wh) ** 2 for ww, wh in map(window, candidates)]
        chosen.append(candidates[int(np.argmin(dist))])  # argmin: first minimum
    return chosen


def level_size(image_size: Tuple[int, int], s: np.float32) -> Tuple[int, int]:
    """``(round(Wimg / s), round(Himg / s))``: float32 division, round half to even."""
    iw, ih = image_size
    return int(_round_f32(np.float32(iw) / s)), int(_round_f32(np.float32(ih) / s))


def stripe_count(level0_width: int, window_width: int) -> int:
    """OpenCV's number of row stripes: ``ceil((w0 + 1 - W) / 32)`` from the *first* scanned level.

    ``w0`` is the width of the first level in :func:`scale_factors` order, ``W`` the cascade
    window width. It is the same for every level of one call.
    """
    return int(np.ceil(max(level0_width + 1 - window_width, 0) / 32.0))


def scanned_rows(level_height: int, window_height: int, step: int, nstripes: int) -> int:
    """How many rows ``y`` of a level are scanned: ``y`` runs over ``0, step, ...`` below this.

    OpenCV splits the ``hw = h + 1 - H`` window rows of a level into ``nstripes`` stripes of
    ``stripe = max((hw // step + nstripes - 1) // nstripes, 1) * step`` rows each and scans
    ``y < min(nstripes * stripe, hw)``. When ``hw`` is odd and ``step`` is 2, the stripes can
    stop one row short, so the last row ``hw - 1`` is then *not* scanned (reproduced here).
    With ``nstripes == 0`` nothing is scanned.
    """
    hw = max(level_height + 1 - window_height, 0)
    if nstripes <= 0:
        return 0
    stripe = max((hw // step + nstripes - 1) // nstripes, 1) * step
    return min(nstripes * stripe, hw)


def clip_rects(rects: np.ndarray, image_shape: Sequence[int]) -> np.ndarray:
    """Intersect every rectangle with the image ``(0, 0, W, H)``; drop empty intersections."""
    h_img, w_img = int(image_shape[0]), int(image_shape[1])
    r = np.asarray(rects, np.int64).reshape(-1, 4)
    x0 = np.maximum(r[:, 0], 0)
    y0 = np.maximum(r[:, 1], 0)
    x1 = np.minimum(r[:, 0] + r[:, 2], w_img)
    y1 = np.minimum(r[:, 1] + r[:, 3], h_img)
    out = np.stack([x0, y0, x1 - x0, y1 - y0], axis=1)
    keep = (out[:, 2] > 0) & (out[:, 3] > 0)
    return out[keep].astype(np.int32)


def filter_by_mask(rects: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Keep the rectangles whose centre pixel is set in ``mask``.

    Centre: ``(min(x + w // 2, W - 1), min(y + h // 2, H - 1))`` (floor division; raw windows
    never start left of or above the image).
    """
    r = np.asarray(rects, np.int64).reshape(-1, 4)
    h_img, w_img = mask.shape
    cx = np.clip(r[:, 0] + r[:, 2] // 2, 0, w_img - 1)
    cy = np.clip(r[:, 1] + r[:, 3] // 2, 0, h_img - 1)
    kept: np.ndarray = r[mask[cy, cx] != 0].astype(np.int32)
    return kept


class _Level:
    """The integral tables of one pyramid level, flattened, and the cascade's offsets into them."""

    def __init__(self, gray: np.ndarray, has_tilted: bool) -> None:
        S, Q, T = integral_int64(gray, tilted=has_tilted)
        self.step = S.shape[1]  # level width + 1
        self.size = S.size
        self.sum = S.ravel()
        self.sqsum = Q.ravel()
        # features index one table: the upright sum, followed by the tilted sum when present
        self.table = np.concatenate([self.sum, T.ravel()]) if T is not None else self.sum


class CascadeClassifier:
    """A cascade read with :func:`ahcc_native.engine.cascade_model.load_cascade`, evaluated in NumPy.

    Args:
        path: an OpenCV cascade XML file (new traincascade layout or old haartraining layout).
        stages: only the first ``stages`` stages (None: all), as ``ahcc_native.CascadeClassifier``.
    """

    def __init__(self, path: "str | os.PathLike[str]", stages: Optional[int] = None) -> None:
        m = load_cascade(path)
        if stages is not None:
            m = m.truncated(stages)
        self._m: CascadeModel = m
        self._stage_first_tree = np.concatenate([[0], np.cumsum(m.stage_tree_counts)[:-1]]).astype(np.int64)
        self._tree_first_node = np.concatenate([[0], np.cumsum(m.tree_node_counts)[:-1]]).astype(np.int64)
        self._tree_first_leaf = np.concatenate([[0], np.cumsum(m.tree_node_counts + 1)[:-1]]).astype(np.int64)
        self._stage_thr = (m.stage_thresholds.astype(np.float32) - THRESHOLD_EPS).astype(np.float32)
        self._corners = self._feature_corners()

    # ---- properties ----------------------------------------------------------------------
    @property
    def model(self) -> CascadeModel:
        return self._m

    @property
    def window_size(self) -> Tuple[int, int]:
        return self._m.window_size

    @property
    def feature_type(self) -> str:
        return self._m.feature_type

    @property
    def num_stages(self) -> int:
        return self._m.num_stages

    # ---- public API ----------------------------------------------------------------------
    def detect_multi_scale(
        self,
        image: np.ndarray,
        scale_factor: float = 1.1,
        min_neighbors: int = 3,
        min_size: Tuple[int, int] = (0, 0),
        max_size: Tuple[int, int] = (0, 0),
        mask: Optional[np.ndarray] = None,
        num_threads: int = 1,
    ) -> np.ndarray:
        """Detections as an int32 (N, 4) array of ``x, y, w, h`` (see the module docstring).

        ``num_threads`` is validated (an int >= 0) and otherwise ignored.

        Raises:
            TypeError: ``image``/``mask`` not uint8 arrays, non-int sizes or counts.
            ValueError: wrong shapes, empty image, ``scale_factor <= 1``, negative sizes.
        """
        check_image("image", image, allow_color=True)
        sf = check_scale_factor("scale_factor", scale_factor)
        mn = check_int("min_neighbors", min_neighbors, minimum=0)
        mins = check_size("min_size", min_size)
        maxs = check_size("max_size", max_size)
        msk = check_mask("mask", mask, image.shape)
        check_int("num_threads", num_threads, minimum=1)

        gray = bgr_to_gray(image) if image.ndim == 3 else image
        raw = self.raw_windows(gray, sf, mins, maxs)
        if msk is not None:
            raw = filter_by_mask(raw, msk)
        return clip_rects(group_rectangles(raw, mn, GROUP_EPS), gray.shape)

    def raw_windows(
        self,
        gray: np.ndarray,
        scale_factor: float = 1.1,
        min_size: Tuple[int, int] = (0, 0),
        max_size: Tuple[int, int] = (0, 0),
        _accumulate: type = np.float64,
    ) -> np.ndarray:
        """Every accepted window, ungrouped and unclipped, int32 (N, 4), in scan order.

        ``_accumulate`` (testing only) selects the dtype stage sums are accumulated in.
        """
        return self.raw_windows_and_sums(gray, scale_factor, min_size, max_size, _accumulate)[0]

    def raw_windows_and_sums(
        self,
        gray: np.ndarray,
        scale_factor: float = 1.1,
        min_size: Tuple[int, int] = (0, 0),
        max_size: Tuple[int, int] = (0, 0),
        _accumulate: type = np.float64,
    ) -> Tuple[np.ndarray, np.ndarray]:
        """:meth:`raw_windows` and, per window, the sum of the last stage (float64 (N,)).

        The sums are what ``cv2.CascadeClassifier.detectMultiScale3(...,
        outputRejectLevels=True)`` reports as ``levelWeights``.
        """
        check_image("gray", gray, allow_color=False)
        ih, iw = gray.shape
        W, H = self._m.window_size
        out, sums = [], []
        scales = scale_factors((iw, ih), (W, H), scale_factor, min_size, max_size)
        nstripes = 0
        for i, s in enumerate(scales):
            lw, lh = level_size((iw, ih), s)
            step = 1 if float(s) >= 2.0 else 2
            if i == 0:
                nstripes = stripe_count(lw, W)
            rows = scanned_rows(lh, H, step, nstripes)
            level_img = resize_linear_exact(gray, (lw, lh))
            xs, ys, last = self._scan_level(level_img, step, rows, _accumulate)
            sx = _round_f32(xs.astype(np.float32) * s)
            sy = _round_f32(ys.astype(np.float32) * s)
            win = _round_f32(np.float32(W) * s), _round_f32(np.float32(H) * s)
            rects = np.stack([sx, sy, np.full_like(sx, win[0]), np.full_like(sx, win[1])], axis=1)
            out.append(rects)
            sums.append(last)
        if not out:
            return np.zeros((0, 4), np.int32), np.zeros(0, np.float64)
        return np.concatenate(out).astype(np.int32), np.concatenate(sums).astype(np.float64)

    # ---- one pyramid level ---------------------------------------------------------------
    def _scan_level(self, img: np.ndarray, step: int, rows: int, acc: type) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Origins ``(x, y)`` of the windows of one level that pass every stage, in scan order,
        and their last stage sums.

        ``x`` runs over ``0, step, ...`` below ``w + 1 - W``, ``y`` over ``0, step, ...`` below
        ``rows`` (see :func:`scanned_rows`).
        """
        m = self._m
        W, H = m.window_size
        lh, lw = img.shape
        xs = np.arange(0, max(lw + 1 - W, 0), step)
        ys = np.arange(0, rows, step)
        if xs.size == 0 or ys.size == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.float64)
        lev = _Level(img, m.has_tilted)
        gy, gx = np.meshgrid(ys, xs, indexing="ij")  # grid (rows, cols)
        base = (gy * lev.step + gx).ravel()

        if m.feature_type == "HAAR":
            ok, vnf = self._variance(lev, base)
        else:
            ok, vnf = np.ones(base.size, bool), np.ones(base.size, np.float32)

        # stage 0 for every window that passed the variance test
        rej0 = np.zeros(base.size, bool)
        idx = np.nonzero(ok)[0]
        sum0 = self._stage_sums(0, lev, base[idx], vnf[idx], acc)
        rej0[idx] = ~self._passes(0, sum0)
        last = np.zeros(base.size, np.float64)
        last[idx] = sum0

        # the scan visits a window unless the previous visited one in its row failed stage 0
        rej0 = rej0.reshape(gy.shape)
        visited = np.ones(gy.shape, bool)
        for c in range(1, gy.shape[1]):
            visited[:, c] = ~(visited[:, c - 1] & rej0[:, c - 1])

        alive = np.nonzero(visited.ravel() & ok & ~rej0.ravel())[0]
        for stage in range(1, m.num_stages):
            if alive.size == 0:
                break
            total = self._stage_sums(stage, lev, base[alive], vnf[alive], acc)
            passed = self._passes(stage, total)
            alive = alive[passed]
            last[alive] = total[passed]
        return gx.ravel()[alive], gy.ravel()[alive], last[alive]

    def _variance(self, lev: _Level, base: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """Rule 6: (window accepted, float32 vnf) for windows at flat origins ``base``."""
        W, H = self._m.window_size
        corners = np.array([lev.step + 1, lev.step + W - 1, (H - 1) * lev.step + 1, (H - 1) * lev.step + W - 1])
        p = base[:, None] + corners[None, :]
        s = lev.sum[p[:, 0]] - lev.sum[p[:, 1]] - lev.sum[p[:, 2]] + lev.sum[p[:, 3]]
        q = (lev.sqsum[p[:, 0]] - lev.sqsum[p[:, 1]] - lev.sqsum[p[:, 2]] + lev.sqsum[p[:, 3]]) & 0xFFFFFFFF
        area = float((W - 2) * (H - 2))
        nf = area * q.astype(np.float64) - s.astype(np.float64) * s.astype(np.float64)
        positive = nf > 0
        vnf = np.ones(base.size, np.float32)
        vnf[positive] = (1.0 / np.sqrt(nf[positive])).astype(np.float32)
        ok = positive & (area * vnf.astype(np.float64) < VARIANCE_LIMIT)
        return ok, vnf

    # ---- features ------------------------------------------------------------------------
    def _feature_corners(self) -> np.ndarray:
        """(dx, dy) of the corners read by each feature, relative to the window origin.

        HAAR: (F, 3, 4, 2), corners p0..p3 of each rectangle, combined ``p0 - p1 - p2 + p3``.
        LBP: (F, 16, 2), the 4 x 4 grid of cell corners, index ``4 * row + col``.
        """
        m = self._m
        r = m.rects.astype(np.int64)
        if m.feature_type == "LBP":
            x, y, w, h = (r[:, 0, k] for k in range(4))
            grid = np.zeros((len(r), 16, 2), np.int64)
            for row in range(4):
                for col in range(4):
                    grid[:, 4 * row + col] = np.stack([x + col * w, y + row * h], axis=1)
            return grid
        x, y, w, h = (r[:, :, k] for k in range(4))
        upright = np.stack([np.stack([x, y], -1), np.stack([x + w, y], -1), np.stack([x, y + h], -1), np.stack([x + w, y + h], -1)], axis=2)
        tilted = np.stack(
            [np.stack([x, y], -1), np.stack([x - h, y + h], -1), np.stack([x + w, y + w], -1), np.stack([x + w - h, y + w + h], -1)],
            axis=2,
        )
        return np.where(m.tilted[:, None, None, None], tilted, upright)

    def _haar_values(self, lev: _Level, base: np.ndarray, feat: np.ndarray, vnf: np.ndarray) -> np.ndarray:
        """Rule 7: float32 value of feature ``feat[k]`` in the window at ``base[k]``."""
        m = self._m
        c = self._corners[feat]  # (P, 3, 4, 2)
        ofs = c[..., 1] * lev.step + c[..., 0] + np.where(m.tilted[feat], lev.size, 0)[:, None, None]
        v = lev.table[base[:, None, None] + ofs]  # (P, 3, 4)
        sums = (v[..., 0] - v[..., 1] - v[..., 2] + v[..., 3]).astype(np.float32)
        wt = m.weights[feat]  # float32 (P, 3)
        val = wt[:, 0] * sums[:, 0] + wt[:, 1] * sums[:, 1]
        val = np.where(wt[:, 2] != 0, val + wt[:, 2] * sums[:, 2], val)
        values: np.ndarray = (val * vnf).astype(np.float32)
        return values

    def _lbp_codes(self, lev: _Level, base: np.ndarray, feat: np.ndarray) -> np.ndarray:
        """Rule 8: the 8-bit LBP code of feature ``feat[k]`` in the window at ``base[k]``."""
        c = self._corners[feat]  # (P, 16, 2)
        v = lev.table[base[:, None] + c[..., 1] * lev.step + c[..., 0]]  # (P, 16)

        def cell(col: int, row: int) -> np.ndarray:
            k = 4 * row + col
            s: np.ndarray = v[:, k] - v[:, k + 1] - v[:, k + 4] + v[:, k + 5]
            return s

        centre = cell(1, 1)
        code = np.zeros(len(base), np.int64)
        for col, row, bit in LBP_BITS:
            code |= np.where(cell(col, row) >= centre, bit, 0)
        return code

    def _goes_left(self, lev: _Level, base: np.ndarray, node: np.ndarray, vnf: np.ndarray) -> np.ndarray:
        m = self._m
        feat = m.node_feature[node]
        if m.feature_type == "HAAR":
            left: np.ndarray = self._haar_values(lev, base, feat, vnf) < m.node_threshold[node]
            return left
        code = self._lbp_codes(lev, base, feat)
        words = m.node_subset[node, code >> 5].view(np.uint32).astype(np.int64)
        bit_set: np.ndarray = ((words >> (code & 31)) & 1) == 1
        return bit_set

    # ---- stages --------------------------------------------------------------------------
    def _passes(self, stage: int, total: np.ndarray) -> np.ndarray:
        """Rule 9: a stage passes unless its sum is below ``float32(threshold - 1e-5f)``."""
        passed: np.ndarray = ~(total < total.dtype.type(self._stage_thr[stage]))
        return passed

    def _stage_sums(self, stage: int, lev: _Level, base: np.ndarray, vnf: np.ndarray, acc: type) -> np.ndarray:
        """Rule 9 for one stage: the sum of its trees' leaves for each window at ``base``."""
        m = self._m
        first = int(self._stage_first_tree[stage])
        trees = np.arange(first, first + int(m.stage_tree_counts[stage]))
        n, t = base.size, trees.size
        # walk every (window, tree) pair down its tree, all pairs of a depth at once
        node = np.broadcast_to(self._tree_first_node[trees], (n, t)).copy()  # global node index
        leaf = np.zeros((n, t), np.int64)
        walking = np.ones((n, t), bool)
        while walking.any():
            wi, ti = np.nonzero(walking)
            nd = node[wi, ti]
            left = self._goes_left(lev, base[wi], nd, vnf[wi])
            child = np.where(left, m.node_left[nd], m.node_right[nd]).astype(np.int64)
            tree = trees[ti]
            is_leaf = child <= 0
            leaf[wi[is_leaf], ti[is_leaf]] = self._tree_first_leaf[tree[is_leaf]] - child[is_leaf]
            node[wi[~is_leaf], ti[~is_leaf]] = self._tree_first_node[tree[~is_leaf]] + child[~is_leaf]
            walking[wi[is_leaf], ti[is_leaf]] = False
        values = m.leaf_values[leaf]  # float32 (n, t)
        total: np.ndarray = np.zeros(n, acc)
        for k in range(t):  # in tree order: the rounding of the sum depends on it
            total = (total + values[:, k].astype(acc)).astype(acc)
        return total
