"""Reference for the native ``run_labels``: 8-connected components of a mask, from its runs.

Runs are maximal horizontal stretches of non-zero pixels, listed row by row, left to right. Two runs
of neighbouring rows touch when their column ranges, each widened by one pixel, overlap (that is
8-connectivity). A component is numbered by the position of its first run in that order.
Returns ``runs`` int32 (N, 4): ``y, x0, x1, label`` (x1 inclusive) and ``components`` int64 (M, 5):
``x, y, w, h, area`` (bounding box and pixel count).
"""

from __future__ import annotations

from typing import Dict, List, Tuple

import numpy as np


def run_labels(mask: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    runs: List[List[int]] = []
    for y, row in enumerate(mask != 0):
        edges = np.diff(np.concatenate(([0], row.astype(np.int8), [0])))
        runs += [[y, int(a), int(b) - 1] for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1))]
    parent = list(range(len(runs)))

    def root(i: int) -> int:
        while parent[i] != i:
            i = parent[i]
        return i

    by_row: Dict[int, List[int]] = {}
    for i, (y, a, b) in enumerate(runs):
        for k in by_row.get(y - 1, []):
            if runs[k][1] <= b + 1 and runs[k][2] >= a - 1:
                ra, rb = root(i), root(k)
                parent[max(ra, rb)] = min(ra, rb)
        by_row.setdefault(y, []).append(i)
    label: Dict[int, int] = {}
    boxes: List[List[int]] = []
    out = []
    for i, (y, a, b) in enumerate(runs):
        r = root(i)
        if r not in label:
            label[r] = len(boxes)
            boxes.append([a, y, b, y, 0])
        c = boxes[label[r]]
        c[0], c[1], c[2], c[3], c[4] = min(c[0], a), min(c[1], y), max(c[2], b), max(c[3], y), c[4] + b - a + 1
        out.append([y, a, b, label[r]])
    comps = [[x0, y0, x1 - x0 + 1, y1 - y0 + 1, n] for x0, y0, x1, y1, n in boxes]
    return np.asarray(out, np.int32).reshape(-1, 4), np.asarray(comps, np.int64).reshape(-1, 5)
