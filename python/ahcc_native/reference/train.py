"""NumPy reference of the trainer's kernels: training feature values and the stump split search.

Same signatures as the native kernels ``train_feature_values`` / ``train_best_split`` (without the
thread count). The rules, written out:

* Integrals: ``sum[Y, X]`` = pixels over ``[0, X) x [0, Y)``; tilted ``t[Y, X]`` = pixels ``(x, y)`` with
  ``y < Y`` and ``|X - 1 - x| <= Y - 1 - y`` (OpenCV's ``integral``). An upright rectangle sums
  ``s[y, x] - s[y, x+w] - s[y+h, x] + s[y+h, x+w]``; a tilted one ``t(x, y) - t(x-h, y+h) - t(x+w, y+w)
  + t(x+w-h, y+w+h)`` with ``t(x, y) = t[y, x]``.
* Haar value: ``float32(w0*S0 + w1*S1 [+ w2*S2])`` evaluated in float32 in that order, divided (float32)
  by ``nf = float32(sqrt(area*sqsum - sum^2))`` over the window shrunk by one pixel; 0 when nf is 0.
* LBP value: the 8-bit code of the 3x3 cell grid, neighbour >= centre, bits TL 128, T 64, TR 32, R 16,
  BR 8, B 4, BL 2, L 1.
* Split search (Haar, stumps): samples with ``w > 0``, sorted by value (stable); a split between
  consecutive distinct values, left = the smaller ones; score ``(yl^2 R + yr^2 L) / (L R)`` with
  ``L, yl`` running (sequential) sums of ``w`` and ``w*y`` on the left and ``R = W - L``, ``yr = WY - yl``
  (``W``, ``WY`` sequential sums in sample order); best score wins, ties to the lower feature then the
  lower threshold; threshold = float32 midpoint; left/right = ``yl / L`` and ``yr / R``.
"""

from __future__ import annotations

from typing import Tuple

import numpy as np

__all__ = ["integrals", "feature_values", "best_split"]


def integrals(samples: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(sum int64 (N, H+1, W+1), tilted int64 (N, H+1, W+1), nf float32 (N,)) of uint8 (N, H, W) windows."""
    s = samples.astype(np.int64)
    n, H, W = s.shape
    ii = np.zeros((n, H + 1, W + 1), np.int64)
    ii[:, 1:, 1:] = s.cumsum(1).cumsum(2)
    t = np.zeros((n, H + 1, W + 1), np.int64)
    for Y in range(1, H + 1):
        for X in range(W + 1):
            acc = np.zeros(n, np.int64)
            for y in range(Y):
                d = Y - 1 - y
                lo, hi = max(0, X - 1 - d), min(W - 1, X - 1 + d)
                if lo <= hi:
                    acc += s[:, y, lo:hi + 1].sum(1)
            t[:, Y, X] = acc
    inner = s[:, 1:H - 1, 1:W - 1]
    area = float((W - 2) * (H - 2))
    sm = inner.sum((1, 2)).astype(np.float64)
    sq = (inner * inner).sum((1, 2)).astype(np.float64)
    nf = np.sqrt(area * sq - sm * sm).astype(np.float32)
    return ii, t, np.asarray(nf, np.float32)


def feature_values(samples: np.ndarray, rects: np.ndarray, weights: np.ndarray, tilted: np.ndarray, lbp: bool) -> np.ndarray:
    """float32 (F, N): the training value of every feature on every window."""
    ii, tt, nf = integrals(samples)
    F, n = len(rects), len(samples)
    out = np.zeros((F, n), np.float32)
    for f in range(F):
        if lbp:
            x, y, w, h = (int(v) for v in rects[f, 0])

            def cell(i: int, j: int) -> np.ndarray:
                x0, y0 = x + i * w, y + j * h
                r: np.ndarray = ii[:, y0, x0] - ii[:, y0, x0 + w] - ii[:, y0 + h, x0] + ii[:, y0 + h, x0 + w]
                return r

            c = cell(1, 1)
            code = np.zeros(n, np.int64)
            for (i, j), bit in zip([(0, 0), (1, 0), (2, 0), (2, 1), (2, 2), (1, 2), (0, 2), (0, 1)],
                                   [128, 64, 32, 16, 8, 4, 2, 1]):
                code |= np.where(cell(i, j) >= c, bit, 0)
            out[f] = code.astype(np.float32)
            continue
        acc = np.zeros(n, np.float32)
        for k in range(3):
            wt = np.float32(weights[f, k])
            if k == 2 and wt == 0:
                break
            x, y, w, h = (int(v) for v in rects[f, k])
            if tilted[f]:
                S = tt[:, y, x] - tt[:, y + h, x - h] - tt[:, y + w, x + w] + tt[:, y + w + h, x + w - h]
            else:
                S = ii[:, y, x] - ii[:, y, x + w] - ii[:, y + h, x] + ii[:, y + h, x + w]
            term = wt * S.astype(np.float32)
            acc = term if k == 0 else (acc + term).astype(np.float32)
        with np.errstate(divide="ignore", invalid="ignore"):
            out[f] = np.where(nf == 0, np.float32(0), acc / np.where(nf == 0, np.float32(1), nf)).astype(np.float32)
    return out


def best_split(samples: np.ndarray, rects: np.ndarray, weights: np.ndarray, tilted: np.ndarray, lbp: bool,
               y: np.ndarray, w: np.ndarray) -> Tuple[int, float, float, float, float]:
    """(feature, threshold, score, left, right) of the best stump; feature -1 when none splits."""
    if lbp:
        raise ValueError("lbp: the reference split search covers ordered (Haar) features only")
    vals = feature_values(samples, rects, weights, tilted, False)
    act = np.flatnonzero(w > 0)
    wa = w[act].astype(np.float64)
    wya = wa * y[act].astype(np.float64)
    W, WY = float(np.cumsum(wa)[-1]), float(np.cumsum(wya)[-1])
    best = (-1, 0.0, -np.inf, 0.0, 0.0)
    for f in range(len(rects)):
        v = vals[f, act]
        order = np.argsort(v, kind="stable")
        sv = v[order]
        cw = np.cumsum(wa[order])
        cwy = np.cumsum(wya[order])
        j = np.flatnonzero(sv[:-1] < sv[1:])  # split after sorted position j
        if len(j) == 0:
            continue
        L, yl = cw[j], cwy[j]
        R, yr = W - L, WY - yl
        ok = (L > 0) & (R > 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            score = np.where(ok, (yl * yl * R + yr * yr * L) / (L * R), -np.inf)
        k = int(np.argmax(score))
        if score[k] > best[2]:
            thr = float((np.float32(sv[j[k]]) + np.float32(sv[j[k] + 1])) * np.float32(0.5))
            best = (f, thr, float(score[k]), float(yl[k] / L[k]), float(yr[k] / R[k]))
    return best
