"""Fuzz target: the cascade XML loader and the engine on what it accepts.

Input: the bytes of a cascade file. ``ahcc_native.CascadeClassifier(path)`` may only refuse it with
``CascadeError`` (a ``ValueError``); a file it accepts must run: ``detect_multi_scale`` on a small
grey image (with and without a mask, raw and grouped) returns int32 (N, 4) rectangles inside the
image, and the parsed model's arrays agree with its counts.

Seeds (fuzz/corpus/cascade_xml/): OpenCV's own cascades cut to their first stages (new layout HAAR,
HAAR with tilted features, LBP; the old haartraining layout) and cascades written by our trainer.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fuzzlib import expect, main, scratch_file  # noqa: E402

_rng = np.random.default_rng(0)
IMAGE = _rng.integers(0, 256, (48, 40), dtype=np.uint8)
IMAGE[10:30, 8:28] = 230  # a bright square: some windows pass early stages
MASK = np.zeros(IMAGE.shape, np.uint8)
MASK[5:40, 5:35] = 1


@expect((ValueError,))
def check(data: bytes) -> None:
    import ahcc_native as an

    path = scratch_file("cascade.xml", data)
    clf = an.CascadeClassifier(path)
    m = clf.model
    assert m.stage_tree_counts.sum() == m.tree_node_counts.size, "trees per stage vs trees"
    assert m.tree_node_counts.sum() == m.node_left.size == m.node_right.size == m.node_feature.size
    h, w = IMAGE.shape
    for mn, mask in ((0, None), (2, MASK)):
        r = clf.detect_multi_scale(IMAGE, 1.25, mn, mask=mask)
        assert isinstance(r, np.ndarray) and r.dtype == np.int32 and r.ndim == 2 and r.shape[1] == 4, r
        if mn == 0 and len(r):
            assert (r[:, 0] >= 0).all() and (r[:, 1] >= 0).all(), r
            assert (r[:, 0] + r[:, 2] <= w).all() and (r[:, 1] + r[:, 3] <= h).all(), r


if __name__ == "__main__":
    main(check)
