"""OpenCV's ``groupRectangles``: cluster similar detections and average each cluster."""

from __future__ import annotations

import numpy as np

from .._internal.validate import check_int, check_positive_real, check_rects

__all__ = ["group_rectangles", "partition_rects"]


def _similar(r: np.ndarray, i: int, cand: np.ndarray, eps: float) -> np.ndarray:
    """``SimilarRects(eps)(r[i], r[j])`` for every j in ``cand``.

    Two rectangles are similar when all four edges are within ``delta`` of each other, with
    ``delta = eps * (min(w_i, w_j) + min(h_i, h_j)) * 0.5`` in double, evaluated left to right;
    the edge differences are exact integers. The relation is symmetric.
    """
    x, y, w, h = (r[cand, k] for k in range(4))
    xi, yi, wi, hi = (int(v) for v in r[i])
    with np.errstate(over="ignore"):  # a huge eps: delta inf, every rectangle similar
        delta = eps * (np.minimum(w, wi) + np.minimum(h, hi)).astype(np.float64) * 0.5
    similar: np.ndarray = (
        (np.abs(x - xi) <= delta)
        & (np.abs(y - yi) <= delta)
        & (np.abs(x + w - (xi + wi)) <= delta)
        & (np.abs(y + h - (yi + hi)) <= delta)
    )
    return similar


def partition_rects(rects: np.ndarray, eps: float) -> np.ndarray:
    """Class label of every rectangle: connected components of the similarity graph.

    Labels are numbered by first appearance: the class of ``rects[0]`` is 0, the next
    rectangle not in class 0 opens class 1, and so on (what ``cv::partition``'s union-find and
    final numbering pass produce). The similarity relation is symmetric, so the components do
    not depend on the order in which they are discovered; here each is collected by a
    depth-first search started from its first member.

    Speed-up only: ``delta <= eps * (w_i + h_i) * 0.5``, so the partners of ``r[i]`` are looked
    for among the rectangles whose ``x`` lies within that bound (found in ``x``-sorted order).
    """
    r = np.asarray(rects, np.int64).reshape(-1, 4)
    n = len(r)
    order = np.argsort(r[:, 0], kind="stable")
    xs = r[order, 0]
    # bounded (a search past every int32 x finds them all) so that a huge eps stays an int64
    with np.errstate(over="ignore"):
        reach = np.ceil(np.clip(eps * (r[:, 2] + r[:, 3]) * 0.5, 0.0, 2.0**33)).astype(np.int64) + 1

    labels = np.full(n, -1, np.int64)
    nclasses = 0
    for first in range(n):
        if labels[first] >= 0:
            continue
        labels[first] = nclasses
        stack = [first]
        while stack:
            i = stack.pop()
            lo = np.searchsorted(xs, r[i, 0] - reach[i], side="left")
            hi = np.searchsorted(xs, r[i, 0] + reach[i], side="right")
            cand = order[lo:hi]
            cand = cand[labels[cand] < 0]
            new = cand[_similar(r, i, cand, eps)]
            labels[new] = nclasses
            stack.extend(new.tolist())
        nclasses += 1
    return labels


def group_rectangles(rects: np.ndarray, min_neighbors: int, eps: float = 0.2) -> np.ndarray:
    """``cv2.groupRectangles(rects, min_neighbors, eps)[0]`` as an int32 (N, 4) array.

    Args:
        rects: integer (N, 4) ``x, y, w, h`` (N may be 0).
        min_neighbors: OpenCV's ``groupThreshold``.
        eps: relative edge tolerance.

    Rules (OpenCV 4.x):

    1. ``min_neighbors <= 0`` or no rectangles: the input is returned unchanged (same order,
       duplicates kept).
    2. Partition into classes with :func:`partition_rects` (classes numbered by first
       appearance).
    3. Each class is averaged: the int sums ``Sx, Sy, Sw, Sh`` of its ``n`` members are
       multiplied by the float32 ``s = 1.0f / n`` in float32 (the int sum is first converted
       to float32) and rounded half to even (``saturate_cast<int>(float)``). The sums are 64-bit
       and the rounded values saturate to int32 (OpenCV's int sums overflow, and its rounding turns
       a value that float carries past 2**31 into INT_MIN): the same results wherever OpenCV's
       arithmetic stays in int32, as every cascade's windows do.
    4. Classes with ``n <= min_neighbors`` are dropped.
    5. A surviving class i is also dropped when it lies inside another class j with
       ``n_j > min_neighbors`` (j is any other class, whether or not j itself survives this
       step): with ``dx = round_half_even(w_j * eps)``, ``dy = round_half_even(h_j * eps)`` in
       double, ``x_i >= x_j - dx``, ``y_i >= y_j - dy``, ``x_i + w_i <= x_j + w_j + dx``,
       ``y_i + h_i <= y_j + h_j + dy``, and ``n_j > max(3, n_i) or n_i < 3``.
    6. Output order = class number.
    """
    r = check_rects("rects", rects)
    thr = check_int("min_neighbors", min_neighbors, minimum=0)
    eps = check_positive_real("eps", eps)
    if thr <= 0 or len(r) == 0:
        return r.copy()

    labels = partition_rects(r, eps)
    nclasses = int(labels.max()) + 1
    sums = np.zeros((nclasses, 4), np.int64)
    np.add.at(sums, labels, r.astype(np.int64))
    counts = np.bincount(labels, minlength=nclasses)

    s = np.float32(1.0) / counts.astype(np.float32)
    # saturated to int32 where float rounds a coordinate near 2**31 past it (OpenCV: INT_MIN there)
    avg = np.clip(np.rint(sums.astype(np.float32) * s[:, None]).astype(np.int64), -2**31, 2**31 - 1)

    kept = []
    for i in range(nclasses):
        n1 = int(counts[i])
        if n1 <= thr:
            continue
        x1, y1, w1, h1 = avg[i].tolist()
        inside = False
        for j in range(nclasses):
            n2 = int(counts[j])
            if j == i or n2 <= thr:
                continue
            x2, y2, w2, h2 = avg[j].tolist()
            dx = int(np.rint(np.clip(w2 * eps, -4e18, 4e18)))  # bounded for any eps, as natively
            dy = int(np.rint(np.clip(h2 * eps, -4e18, 4e18)))
            if (
                x1 >= x2 - dx
                and y1 >= y2 - dy
                and x1 + w1 <= x2 + w2 + dx
                and y1 + h1 <= y2 + h2 + dy
                and (n2 > max(3, n1) or n1 < 3)
            ):
                inside = True
                break
        if not inside:
            kept.append((x1, y1, w1, h1))
    return np.asarray(kept, np.int32).reshape(-1, 4)


def group_greedy(rects: np.ndarray, min_neighbors: int, eps: float = 0.2) -> "tuple[np.ndarray, np.ndarray]":
    """The pipeline's greedy grouping (``cpp/include/ahcc/engine/group_rectangles.hpp``, group_greedy):
    ``(groups int32 (G, 4), counts int64 (G,))``.

    Neighbours of a rectangle: those similar to it (``_similar``, itself included). Rectangles are
    taken by neighbour count, most first, ties in input order; one whose unused neighbours number
    more than ``min_neighbors`` makes a group: their average, ``rint(sum / n)`` per coordinate, and
    they are used up; one with too few stays available.
    """
    r = np.asarray(rects, np.int64).reshape(-1, 4)
    n = len(r)
    nb = [np.flatnonzero(_similar(r, i, np.arange(n), eps)) for i in range(n)]
    order = sorted(range(n), key=lambda i: -len(nb[i]))
    used = np.zeros(n, bool)
    out, counts = [], []
    for i in order:
        if used[i]:
            continue
        m = nb[i][~used[nb[i]]]
        if len(m) <= min_neighbors:
            continue
        used[nb[i]] = True
        out.append(np.rint(r[m].sum(axis=0) / len(m)).astype(np.int64))
        counts.append(len(m))
    return np.asarray(out, np.int32).reshape(-1, 4), np.asarray(counts, np.int64)
