"""Hough circles, HOUGH_GRADIENT (``cv2.HoughCircles``), in NumPy: edges, voting, centres and radii.

The edge stage is written out here too (:func:`hough_edges`: the 3x3 Sobel gradients with a replicated
border and Canny with the L1 magnitude), independent of the native ``hough_edges`` kernel it checks;
``tests/test_hough.py`` holds both to the wheel's ``cv2.Sobel`` / ``cv2.Canny`` by name.
"""

from __future__ import annotations

import math
from typing import List, Tuple

import numpy as np

from ..pipeline.hough import check_hough_args
from .morphology import morph_binary

__all__ = ["canny_edges", "circle_support", "hough_circles", "hough_edges"]

f32 = np.float32
_FLT_EPSILON = np.finfo(np.float32).eps


_TG22 = 13573  # tan(22.5 deg) * 2^15, OpenCV's Canny sector bound


def _sobel(g: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """``cv2.Sobel(g, CV_16S, 1, 0)`` and ``(0, 1)``, ksize 3, BORDER_REPLICATE (exact integers)."""
    p = np.pad(g.astype(np.int32), 1, mode="edge")
    H, W = g.shape

    def at(dy: int, dx: int) -> np.ndarray:
        return p[1 + dy:1 + dy + H, 1 + dx:1 + dx + W]

    gx = (at(-1, 1) - at(-1, -1)) + 2 * (at(0, 1) - at(0, -1)) + (at(1, 1) - at(1, -1))
    gy = (at(1, -1) + 2 * at(1, 0) + at(1, 1)) - (at(-1, -1) + 2 * at(-1, 0) + at(-1, 1))
    return gx.astype(np.int16), gy.astype(np.int16)


def hough_edges(gray: np.ndarray, canny_threshold: int) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(edges uint8 0/255, dx int16, dy int16)`` of a uint8 (H, W) image: the edge stage of HOUGH_GRADIENT,
    :func:`canny_edges` with ``low = max(1, t // 2)``, ``high = t``."""
    return canny_edges(gray, max(1, canny_threshold // 2), canny_threshold)


def canny_edges(gray: np.ndarray, low: int, high: int) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(edges uint8 0/255, dx int16, dy int16)``: ``cv2.Canny`` with the L1 magnitude and integer thresholds.

    Rules: ``dx, dy`` as :func:`_sobel`; ``low`` and ``high`` swapped if ``low > high``; magnitude ``m = |dx| + |dy|``, 0 outside the image. A pixel with ``m > low`` is
    a peak when, in its sector (``|dy| 2^15 < |dx| 13573``: horizontal; ``> |dx| (13573 + 2^16)``:
    vertical; else the diagonal that ``sign(dx * dy)`` names), ``m`` is ``>`` the neighbour before it
    and ``>=`` the one after (diagonal: ``>`` both). Peaks with ``m > high`` are strong; an edge is a
    peak 8-connected through peaks to a strong one.
    """
    g = np.asarray(gray)
    gx, gy = _sobel(g)
    H, W = g.shape
    if low > high:
        low, high = high, low
    ax, ay = np.abs(gx.astype(np.int64)), np.abs(gy.astype(np.int64))
    mp = np.zeros((H + 2, W + 2), np.int64)
    mp[1:-1, 1:-1] = ax + ay
    m = mp[1:-1, 1:-1]

    def nb(dy: int, dx: int) -> np.ndarray:
        return mp[1 + dy:1 + dy + H, 1 + dx:1 + dx + W]

    tg, yy = ax * _TG22, ay << 15
    horizontal = yy < tg
    vertical = ~horizontal & (yy > tg + (ax << 16))
    diagonal = ~horizontal & ~vertical
    anti = (gx < 0) != (gy < 0)  # the signs differ: up-right against down-left
    peak = np.where(horizontal, (m > nb(0, -1)) & (m >= nb(0, 1)), False)
    peak |= vertical & (m > nb(-1, 0)) & (m >= nb(1, 0))
    peak |= diagonal & ~anti & (m > nb(-1, -1)) & (m > nb(1, 1))
    peak |= diagonal & anti & (m > nb(-1, 1)) & (m > nb(1, -1))
    peak &= m > low
    edge = peak & (m > high)
    # hysteresis: grow the strong peaks through the peaks, one 8-neighbourhood step at a time
    while True:
        e = np.pad(edge, 1)
        grown = np.zeros_like(edge)
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                grown |= e[1 + dy:1 + dy + H, 1 + dx:1 + dx + W]
        grown &= peak
        if np.array_equal(grown, edge):
            break
        edge = grown
    return np.where(edge, 255, 0).astype(np.uint8), gx, gy


# the 64 points of the support check: angles and their cos/sin from the C library, as the native code
_CIRCLE_COS_SIN = [(math.cos(k * (2.0 * math.pi / 64.0)), math.sin(k * (2.0 * math.pi / 64.0))) for k in range(64)]


def circle_support(patch: np.ndarray, cx: float, cy: float, r: float, param1: float) -> float:
    """The share (k / 64) of 64 points on the circle ``(cx, cy, r)`` that lie on an edge of ``patch``.

    Edges: :func:`canny_edges` with ``floor(max(param1 / 2, 1))`` and ``floor(param1)`` (how
    ``cv2.Canny`` takes float thresholds for the L1 magnitude), dilated by a 3x3 square. Point k is
    ``(round(cx + r cos t), round(cy + r sin t))``, ``t = k 2 pi / 64``, rounded half to even.
    """
    edges, _, _ = canny_edges(np.asarray(patch), int(math.floor(max(param1 / 2.0, 1.0))), int(math.floor(param1)))
    edges = morph_binary(edges, np.ones((3, 3), np.uint8), True)
    hits = 0
    for c, s in _CIRCLE_COS_SIN:
        x, y = round(cx + r * c), round(cy + r * s)
        hits += bool(0 <= x < edges.shape[1] and 0 <= y < edges.shape[0] and edges[y, x])
    return hits / 64.0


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
    edges, gx, gy = hough_edges(g, int(round(a.param1)))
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
