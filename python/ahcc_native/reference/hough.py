"""Hough circles, HOUGH_GRADIENT (``cv2.HoughCircles``), in NumPy: the voting, centres and radii.

The edge map and the Sobel gradients come from the native module (``_core.hough_edges``, which
calls Debian's OpenCV ``cv::Sobel`` 3x3 CV_16S BORDER_REPLICATE and ``cv::Canny(dx, dy, max(1,
t // 2), t, L1)``), so that native and reference see the same edges whatever cv2 wheel is
installed; ``tests/test_hough.py`` checks that these equal the wheel's ``cv2.Sobel``/``cv2.Canny``.
"""

from __future__ import annotations

from typing import List, Tuple

import numpy as np

from .. import _core
from .._layout import rows_contiguous
from ..hough import check_hough_args

__all__ = ["hough_circles"]

f32 = np.float32
_FLT_EPSILON = np.finfo(np.float32).eps


def _best_radius(hist: np.ndarray, dr: np.float32, min_r: int) -> Tuple[int, np.float32]:
    """OpenCV's radius choice from the distance histogram (10 bins per dp).

    From the top bin down: at the highest non-empty bin ``up`` (> 0) a window of up to 10 bins
    ``[lo, up]``, ``lo = max(up - 9, 0)``, is summed to ``cur``; its radius is
    ``r = (up + lo - 1) / 2 / 10 * dp + min_r`` (float32) and it wins when
    ``float32(cur * r_best) >= float32(best * r)`` (or nothing has won yet and ``cur >= best``).
    The search goes on at ``lo - 2``: bin ``lo - 1`` is never the top of a window (OpenCV's loop
    steps twice there).
    """
    nb = len(hist)
    # prev[j]: the highest non-empty bin <= j, or -1
    prev = np.maximum.accumulate(np.where(hist > 0, np.arange(nb), -1))
    csum = np.concatenate(([0], np.cumsum(hist)))
    tops: List[int] = []
    j = nb - 1
    while j > 0:
        up = int(prev[j])
        if up <= 0:
            break
        tops.append(up)
        j = max(up - 9, 0) - 2
    if not tops:
        return 0, f32(0)
    up_a = np.array(tops)
    lo_a = np.maximum(up_a - 9, 0)
    curs = (csum[up_a + 1] - csum[lo_a]).tolist()
    radii = (((up_a + lo_a - 1).astype(f32) / f32(2)) / f32(10) * dr + f32(min_r)).astype(f32).tolist()
    best, r_best = 0, 0.0
    eps = float(_FLT_EPSILON)
    for cur, r_cur in zip(curs, radii):
        # both products are exact in double (24-bit by 24-bit); compare them rounded to float32
        p, q = cur * r_best, best * r_cur
        if p >= q or (q - p <= q * 2.0**-23 and f32(p) == f32(q)) or (r_best < eps and cur >= best):
            r_best, best = r_cur, cur
    return best, f32(r_best)


def _far(kept: List[Tuple[np.float32, np.float32, np.float32]], x: np.float32, y: np.float32, md2: np.float32) -> bool:
    for kx, ky, _ in kept:
        ddx, ddy = x - kx, y - ky
        if ddx * ddx + ddy * ddy < md2:
            return False
    return True


def hough_circles(
    gray: np.ndarray, dp: float, min_dist: float, param1: float, param2: float, min_radius: int = 0, max_radius: int = 0
) -> np.ndarray:
    """``cv2.HoughCircles(gray, HOUGH_GRADIENT, ...)``; same signature and checks as the native one.

    Rules (all float arithmetic in float32, ``round`` = half to even, as OpenCV's cvRound):

    * radii: ``lo = max(0, min_radius)``; ``hi = max(H, W)`` if ``max_radius <= 0``, else
      ``lo + 2`` if ``max_radius <= lo``; ``max_radius < 0`` means centres only.
    * ``dr = float32(dp)``, ``idp = 1 / dr``; accumulator ``(A_r + 2) x (A_c + 2)``, ``A_r =
      ceil(H * idp)``, ``A_c = ceil(W * idp)``, votes land in ``[0, A_r) x [0, A_c)``.
    * every Canny edge pixel with gradient ``(vx, vy) != 0``: ``m = sqrt(vx^2 + vy^2)``,
      ``s = round(v * idp * 1024 / m)``, ``p0 = round(p * idp * 1024)``; for each of ``+s`` and
      ``-s``, radius ``r = lo .. hi``, the cell ``(p0 + r s) >> 10`` gets a vote until the first
      cell outside ``[0, A_c) x [0, A_r)``.
    * centres: cells of rows/columns ``1 .. A+0`` of the padded grid with votes > round(param2),
      ``>`` left and up, ``>=`` right and down; by votes descending, then cell index; the centre
      is ``((i + 0.5) dr, (j + 0.5) dr)``.
    * radius: the distances ``d = sqrt(dx^2 + dy^2)`` of the edge points with ``lo^2 <= d^2 <=
      hi^2`` fill ``n = round((hi - lo) / dr * 10)`` bins, ``bin = clip(round((d - lo) / dr * 10),
      0, n - 1)``; see :func:`_best_radius`; kept when its support > round(param2).
    * order: support descending, then larger r, smaller x, smaller y; a circle closer than
      ``min_dist`` (``dx^2 + dy^2 < min_dist^2``) to a kept one is dropped.
    """
    a = check_hough_args(gray, dp, min_dist, param1, param2, min_radius, max_radius)
    g = a.gray
    H, W = g.shape
    lo = max(0, a.min_radius)
    centres_only = a.max_radius < 0
    hi = a.max_radius
    if hi <= 0:
        hi = max(H, W)
    elif hi <= lo:
        hi = lo + 2
    edges, gx, gy = _core.hough_edges(rows_contiguous(g), int(round(a.param1)))
    thr = int(round(a.param2))
    dr = max(f32(a.dp), f32(1))
    idp = f32(1) / dr

    ys, xs = np.nonzero(edges)
    vx = gx[ys, xs].astype(f32)
    vy = gy[ys, xs].astype(f32)
    mag = np.sqrt(vx * vx + vy * vy)
    keep = ((vx != 0) | (vy != 0)) & (mag >= f32(1))
    xs, ys, vx, vy, mag = xs[keep], ys[keep], vx[keep], vy[keep], mag[keep]
    out = np.zeros((0, 3), np.float32)
    if xs.size == 0:
        return out
    sx = np.rint((vx * idp) * f32(1024) / mag).astype(np.int64)
    sy = np.rint((vy * idp) * f32(1024) / mag).astype(np.int64)
    x0 = np.rint((xs.astype(f32) * idp) * f32(1024)).astype(np.int64)
    y0 = np.rint((ys.astype(f32) * idp) * f32(1024)).astype(np.int64)

    acols = int(np.ceil(f32(W) * idp))
    arows = int(np.ceil(f32(H) * idp))
    astep = acols + 2
    cells: List[np.ndarray] = []
    for sign in (1, -1):
        alive = np.ones(xs.size, bool)
        for step in range(lo, hi + 1):
            x2 = (x0 + sign * step * sx) >> 10
            y2 = (y0 + sign * step * sy) >> 10
            alive &= (x2 >= 0) & (x2 < acols) & (y2 >= 0) & (y2 < arows)
            if not alive.any():
                break
            cells.append(y2[alive] * astep + x2[alive])
    size = (arows + 2) * astep
    accum = np.bincount(np.concatenate(cells), minlength=size) if cells else np.zeros(size, np.int64)
    A = accum.reshape(arows + 2, astep)

    c = A[1:-1, 1:-1]
    peak = (c > thr) & (c > A[1:-1, :-2]) & (c >= A[1:-1, 2:]) & (c > A[:-2, 1:-1]) & (c >= A[2:, 1:-1])
    py, px = np.nonzero(peak)
    idx = (py + 1) * astep + (px + 1)
    votes = accum[idx]
    idx = idx[np.lexsort((idx, -votes))]

    md = f32(a.min_dist)
    md2 = md * md
    kept: List[Tuple[np.float32, np.float32, np.float32]] = []
    if centres_only:
        for i in idx.tolist():
            cy, cx = divmod(i, astep)
            x, y = (f32(cx) + f32(0.5)) * dr, (f32(cy) + f32(0.5)) * dr
            if _far(kept, x, y, md2):
                kept.append((x, y, f32(0)))
        return np.array(kept, np.float32).reshape(-1, 3)

    nbins = int(np.rint(f32(hi - lo) / dr * f32(10)))
    pxf, pyf = xs.astype(f32), ys.astype(f32)
    lo2, hi2 = f32(lo) * f32(lo), f32(hi) * f32(hi)
    found: List[Tuple[int, np.float32, np.float32, np.float32]] = []
    for i in idx.tolist():
        cy, cx = divmod(i, astep)
        x, y = (f32(cx) + f32(0.5)) * dr, (f32(cy) + f32(0.5)) * dr
        ddx, ddy = x - pxf, y - pyf
        r2 = ddx * ddx + ddy * ddy
        d = np.sqrt(r2[(lo2 <= r2) & (r2 <= hi2)])
        if d.size == 0:
            continue
        b = np.clip(np.rint((d - f32(lo)) / dr * f32(10)), 0, nbins - 1).astype(np.int64)
        support, r = _best_radius(np.bincount(b, minlength=nbins), dr, lo)
        if support > thr:
            found.append((support, r, x, y))
    found.sort(key=lambda t: (-t[0], -t[1], t[2], t[3]))
    for _, r, x, y in found:
        if _far(kept, x, y, md2):
            kept.append((x, y, r))
    if kept:
        out = np.array(kept, np.float32).reshape(-1, 3)
    return out
