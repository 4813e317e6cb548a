"""Reference for the native candidate bands and score features (``cpp/include/ahcc/pipeline/candidates.hpp``,
``pipeline.hpp``), in NumPy.

Candidate bands. For a candidate mask of H x W pixels and ball (window) sizes ``min_size`` ..
``max_size``: bands ``[s, min(2 s - 1, max_size)]`` for ``s = min_size, 2 min_size, 4 min_size, ...``
up to ``max_size``. A band's grid has step ``g = max(1, s // 4)``; cell ``(i, j)`` spans columns
``[j g, min((j + 1) g, W))`` and rows likewise, and its centre is ``(min(j g + g // 2, W - 1),
min(i g + g // 2, H - 1))``. Its density window is the ``s x s`` square whose top-left corner is
``(cx - s // 2, cy - s // 2)``, clipped to the frame; the cell is dense when that square holds
``n > 0`` candidate pixels and ``n >= density * area`` (compared in float64). The band's mask is 255
on the pixels of its dense cells.

The cap (``max_windows`` > 0): a dense cell of band ``[s0, s1]`` with step ``g`` costs about
``g^2 * sum(1 / max(1, step(s))^2)`` windows over ``s = s0, s0 f, s0 f^2, ... <= s1`` (``f`` the scale
factor; ``step(s) = 2 s / window`` below twice the window, ``s / window`` above). The budget is shared
out by water-filling: bands in order of need (stable), each taking ``min(need, left / bands left)``;
a band over its share keeps its ``floor(share / cost + 1e-9)`` best-ranked cells, in float64, descending,
ties in row-major cell order. The rank is ``n / area`` (``rank="dense"``), or for ``rank="compact"``
``n / area`` minus the density of the ring around the density window (the square grown by ``s // 4``
on every side, both clipped to the frame; nothing subtracted when the ring is empty).

Band boxes: 8-connected groups of dense cells, each as the box of its cells (clipped to the frame)
grown by ``grow`` pixels on every side and clipped; boxes that overlap are merged (the first pair
found, scanning pairs in order, until none overlaps), then sorted by ``(y, x)``.

Box tiles (a band box too long to enlarge whole): tile ``(ty, tx)`` of side ``tile`` from the box's
top-left corner takes the dense cells whose top-left pixel ``(j g, i g)`` lies in the box and in the
tile; its box is theirs, grown and clipped as above. Tiles without a cell are left out; row by row.
"""

from __future__ import annotations

import math
from typing import List, Tuple

import numpy as np

from .run_labels import run_labels

__all__ = ["candidate_bands", "band_boxes", "box_tiles", "score_features"]

Band = Tuple[int, int, int, np.ndarray]


def band_cell_windows(min_size: int, max_size: int, step: int, window: int, scale_factor: float) -> float:
    """The estimated windows of one dense cell of a band (module docstring, the cap)."""
    per_pixel = 0.0
    s = float(min_size)
    while s <= max_size:
        st = max(2.0 * s / window if s < 2.0 * window else s / window, 1.0)
        per_pixel += 1.0 / (st * st)
        s *= scale_factor
    return float(step) * step * per_pixel


def candidate_bands(cand: np.ndarray, min_size: int, max_size: int, density: float, window: int = 24,
                    scale_factor: float = 1.1, max_windows: float = 0.0, rank: str = "dense") -> List[Band]:
    """``[(min_size, max_size, step, mask), ...]`` of a uint8 (H, W) candidate mask (module docstring)."""
    if rank not in ("dense", "compact"):
        raise ValueError(f"rank must be one of dense, compact, got {rank!r}")
    if min_size < 1 or max_size < min_size:
        raise ValueError("candidate sizes must satisfy 1 <= min_size <= max_size")
    if not 0.0 <= density <= 1.0:
        raise ValueError("density must be in [0, 1]")
    H, W = cand.shape
    S = np.zeros((H + 1, W + 1), np.int64)
    S[1:, 1:] = (cand != 0).astype(np.int64).cumsum(0).cumsum(1)
    bands, dense = [], []
    s = min_size
    while s <= max_size:
        g = max(1, s // 4)
        x0c, y0c = np.arange(0, W, g), np.arange(0, H, g)
        cx, cy = np.minimum(x0c + g // 2, W - 1), np.minimum(y0c + g // 2, H - 1)
        wx0, wx1 = np.maximum(cx - s // 2, 0), np.minimum(cx - s // 2 + s, W)
        wy0, wy1 = np.maximum(cy - s // 2, 0), np.minimum(cy - s // 2 + s, H)
        n = S[wy1][:, wx1] - S[wy0][:, wx1] - S[wy1][:, wx0] + S[wy0][:, wx0]
        area = (wy1 - wy0).astype(np.float64)[:, None] * (wx1 - wx0).astype(np.float64)[None, :]
        ok = (n > 0) & (n.astype(np.float64) >= density * area)
        idx = np.flatnonzero(ok.ravel())
        key = n.astype(np.float64) / area
        if max_windows > 0 and rank == "compact":
            q = s // 4
            ox0, ox1 = np.maximum(cx - s // 2 - q, 0), np.minimum(cx - s // 2 + s + q, W)
            oy0, oy1 = np.maximum(cy - s // 2 - q, 0), np.minimum(cy - s // 2 + s + q, H)
            ring = S[oy1][:, ox1] - S[oy0][:, ox1] - S[oy1][:, ox0] + S[oy0][:, ox0] - n
            ring_area = (oy1 - oy0).astype(np.float64)[:, None] * (ox1 - ox0).astype(np.float64)[None, :] - area
            key = key - np.where(ring_area > 0, ring.astype(np.float64) / np.where(ring_area > 0, ring_area, 1.0), 0.0)
        dense.append((idx, key.ravel()[idx], ok.shape))
        bands.append((s, min(2 * s - 1, max_size), g))
        s *= 2
    if max_windows > 0:
        cost = [band_cell_windows(lo, hi, g, window, scale_factor) for lo, hi, g in bands]
        need = [c * len(d[0]) for c, d in zip(cost, dense)]
        left = float(max_windows)
        order = sorted(range(len(bands)), key=lambda k: need[k])
        for r, k in enumerate(order):
            share = min(need[k], left / (len(bands) - r))
            left -= share
            keep = int(math.floor(share / cost[k] + 1e-9))
            idx, dens, shape = dense[k]
            if keep < len(idx):
                o = np.argsort(-dens, kind="stable")[:keep]
                dense[k] = (idx[o], dens[o], shape)
    out: List[Band] = []
    for (lo, hi, g), (idx, _, shape) in zip(bands, dense):
        grid = np.zeros(shape[0] * shape[1], bool)
        grid[idx] = True
        mask = np.repeat(np.repeat(grid.reshape(shape), g, axis=0), g, axis=1)[:H, :W].astype(np.uint8) * 255
        out.append((lo, hi, g, mask))
    return out


def band_boxes(mask: np.ndarray, step: int, grow: int) -> np.ndarray:
    """int32 (N, 4) boxes of a band mask's groups of dense cells (module docstring)."""
    H, W = mask.shape
    g = step
    grid = (mask[::g, ::g] != 0).astype(np.uint8)
    boxes = []
    for j0, i0, gw, gh, _ in run_labels(grid)[1].tolist():
        x0, y0 = max(j0 * g - grow, 0), max(i0 * g - grow, 0)
        x1, y1 = min(min((j0 + gw) * g, W) + grow, W), min(min((i0 + gh) * g, H) + grow, H)
        boxes.append([x0, y0, x1, y1])
    # groups are numbered in scan order of their first cell, as the native code numbers them
    merged = True
    while merged:
        merged = False
        for a in range(len(boxes)):
            for b in range(a + 1, len(boxes)):
                A, B = boxes[a], boxes[b]
                if min(A[2], B[2]) > max(A[0], B[0]) and min(A[3], B[3]) > max(A[1], B[1]):
                    boxes[a] = [min(A[0], B[0]), min(A[1], B[1]), max(A[2], B[2]), max(A[3], B[3])]
                    del boxes[b]
                    merged = True
                    break
            if merged:
                break
    boxes.sort(key=lambda r: (r[1], r[0]))
    return np.asarray([[x0, y0, x1 - x0, y1 - y0] for x0, y0, x1, y1 in boxes], np.int32).reshape(-1, 4)


def box_tiles(mask: np.ndarray, step: int, box: "List[int] | Tuple[int, int, int, int]", tile: int, grow: int) -> np.ndarray:
    """int32 (N, 4) tiles of a band box (module docstring)."""
    H, W = mask.shape
    g = step
    bx, by, bw, bh = (int(v) for v in box)
    ys = np.arange(-(-max(by, 0) // g) * g, min(by + bh, H), g)
    xs = np.arange(-(-max(bx, 0) // g) * g, min(bx + bw, W), g)
    on = mask[np.ix_(ys, xs)] != 0
    ty, tx = (ys - by) // tile, (xs - bx) // tile
    out = []
    for a in range(-(-bh // tile)):
        for b in range(-(-bw // tile)):
            sub = on[np.ix_(ty == a, tx == b)]
            if not sub.any():
                continue
            yy, xx = ys[ty == a][sub.any(1)], xs[tx == b][sub.any(0)]
            x0, y0 = max(int(xx.min()) - grow, 0), max(int(yy.min()) - grow, 0)
            x1, y1 = min(min(int(xx.max()) + g, W) + grow, W), min(min(int(yy.max()) + g, H) + grow, H)
            out.append([x0, y0, x1 - x0, y1 - y0])
    return np.asarray(out, np.int32).reshape(-1, 4)


_ANGLES = [[(math.cos((k + 0.5 * o) * (2.0 * math.pi / 16.0)), math.sin((k + 0.5 * o) * (2.0 * math.pi / 16.0)))
            for k in range(16)] for o in range(2)]
_DISC = (0.15, 0.35, 0.55, 0.75)
_RING = (1.15, 1.3, 1.45, 1.6)


def score_features(window: Tuple[int, int, int, int], neighbours: int, support: float, gray: np.ndarray,
                   ball_mask: "np.ndarray | None", field_mask: "np.ndarray | None", mask_scale: int = 1) -> List[float]:
    """The ten score features of a window (``pipeline.hpp``, score_features), in plain Python floats; the
    masks may be of the analysis image at ``mask_scale`` (frame pixel ``(x, y)`` read at ``(x // s, y // s)``)."""
    x, y, w, h = window
    H, W = gray.shape
    cx, cy, R = x + w / 2.0, y + h / 2.0, w / 2.0

    def sample(radii: Tuple[float, ...]) -> Tuple[int, int, int, float, float]:
        n = nb = nf = 0
        tot = sq = 0.0
        for i, rho in enumerate(radii):
            for c, s in _ANGLES[i % 2]:
                fx, fy = math.floor(cx + rho * R * c), math.floor(cy + rho * R * s)
                if fx < 0 or fy < 0 or fx >= W or fy >= H:
                    continue
                v = float(gray[fy, fx])
                n += 1
                tot += v
                sq += v * v
                nb += ball_mask is not None and bool(ball_mask[fy // mask_scale, fx // mask_scale])
                nf += field_mask is not None and bool(field_mask[fy // mask_scale, fx // mask_scale])
        return n, nb, nf, tot, sq

    dn, db, df, dsum, dsq = sample(_DISC)
    rn, rb, rf, rsum, _ = sample(_RING)
    dmean = dsum / dn if dn else 0.0
    rmean = rsum / rn if rn else 0.0
    var = max(dsq / dn - dmean * dmean, 0.0) if dn else 0.0
    return [math.log(max(neighbours, 1)), db / dn if dn else 0.0, rb / rn if rn else 0.0, df / dn if dn else 0.0,
            rf / rn if rn else 0.0, (dmean - rmean) / 255.0, math.sqrt(var) / 64.0, math.log(w), cy / H, float(support)]
