"""Metrics, checked by hand on small cases."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

from ahcc_native.evaluate import metrics as ev


def test_image_metrics_hand_checked() -> None:
    labels = [True, True, True, True, False, False, False]
    pred = [True, True, True, False, True, False, False]
    c = ev.image_metrics(labels, pred)
    assert (c.tp, c.fp, c.fn, c.tn) == (3, 1, 1, 2)
    assert c.accuracy == pytest.approx(5 / 7)
    assert c.precision == pytest.approx(3 / 4) and c.recall == pytest.approx(3 / 4) and c.f1 == pytest.approx(3 / 4)
    d = c.as_dict()
    assert d["images"] == 7 and d["tn"] == 2


def test_image_metrics_degenerate() -> None:
    c = ev.image_metrics([False, False], [False, False])
    assert (c.accuracy, c.precision, c.recall, c.f1) == (1.0, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="same length"):
        ev.image_metrics([True], [])
    with pytest.raises(ValueError, match="None"):
        ev.image_metrics([None], [True])  # type: ignore[list-item]


def test_iou_hand_checked() -> None:
    a = [[0, 0, 10, 10]]
    b = [[5, 0, 10, 10], [0, 0, 10, 10], [20, 20, 5, 5], [0, 0, 5, 5]]
    np.testing.assert_allclose(ev.iou_matrix(a, b), [[50 / 150, 1.0, 0.0, 25 / 100]])
    assert ev.iou_matrix(np.zeros((0, 4)), b).shape == (0, 4)
    with pytest.raises(ValueError, match=r"a must have shape \(N, 4\)"):
        ev.iou_matrix([[1, 2, 3]], b)


def test_match_greedy_by_score_one_to_one() -> None:
    gt = [[0, 0, 10, 10], [100, 100, 10, 10]]
    # two detections on the first ball: the higher-scored one wins even though the other overlaps more
    dets = [[0, 0, 10, 10], [1, 0, 10, 10], [100, 100, 10, 10], [300, 300, 10, 10]]
    scores = [1.0, 2.0, 0.5, 9.0]
    tp, gi = ev.match(gt, dets, scores)
    assert tp.tolist() == [False, True, True, False] and gi.tolist() == [-1, 0, 1, -1]
    # below IoU 0.5 nothing matches
    tp, _ = ev.match([[0, 0, 10, 10]], [[6, 0, 10, 10]], [1.0])
    assert tp.tolist() == [False]
    # a detection takes the best still-free ball
    tp, gi = ev.match([[0, 0, 10, 10], [2, 0, 10, 10]], [[2, 0, 10, 10], [0, 0, 10, 10]], [2.0, 1.0])
    assert gi.tolist() == [1, 0]
    with pytest.raises(ValueError, match="one value per detection"):
        ev.match(gt, dets, [1.0])
    with pytest.raises(ValueError, match="iou_threshold"):
        ev.match(gt, dets, scores, iou_threshold=0.0)


def test_object_metrics_and_pr_curve_hand_checked() -> None:
    # image 1: one ball, found (score 0.9) plus a false positive (0.3)
    # image 2: two balls, one found (0.6), one missed; a false positive (0.8)
    # image 3: no ball, a false positive (0.1)
    gts = [[[0, 0, 10, 10]], [[0, 0, 20, 20], [50, 50, 20, 20]], []]
    dets = [[[0, 0, 10, 10], [40, 40, 10, 10]], [[0, 0, 20, 20], [200, 0, 10, 10]], [[5, 5, 5, 5]]]
    scores = [[0.9, 0.3], [0.6, 0.8], [0.1]]
    om = ev.object_metrics(gts, dets, scores)
    a = om.at()
    assert (a["tp"], a["fp"], a["fn"], a["balls"], a["detections"]) == (2, 3, 1, 3, 5)
    assert a["precision"] == pytest.approx(2 / 5) and a["recall"] == pytest.approx(2 / 3)
    assert a["f1"] == pytest.approx(2 * 0.4 * (2 / 3) / (0.4 + 2 / 3)) and a["fp_per_image"] == pytest.approx(1.0)
    thr, p, r = om.pr_curve()
    # sorted: 0.9 TP, 0.8 FP, 0.6 TP, 0.3 FP, 0.1 FP
    np.testing.assert_allclose(thr, [0.9, 0.8, 0.6, 0.3, 0.1])
    np.testing.assert_allclose(p, [1.0, 0.5, 2 / 3, 0.5, 0.4])
    np.testing.assert_allclose(r, [1 / 3, 1 / 3, 2 / 3, 2 / 3, 2 / 3])
    # AP: envelope 1.0 up to recall 1/3, then 2/3 up to 2/3
    assert om.average_precision() == pytest.approx(1 / 3 * 1.0 + 1 / 3 * 2 / 3)
    b = om.best_f1()
    assert b["threshold"] == pytest.approx(0.6) and b["tp"] == 2 and b["fp"] == 1
    assert om.at(0.85)["tp"] == 1 and om.at(0.85)["fp"] == 0


def test_pr_curve_ties_and_empty() -> None:
    om = ev.object_metrics([[[0, 0, 4, 4]]], [[[0, 0, 4, 4], [9, 9, 4, 4]]], [[1.0, 1.0]])
    thr, p, r = om.pr_curve()
    assert thr.tolist() == [1.0] and p.tolist() == [0.5] and r.tolist() == [1.0]
    empty = ev.object_metrics([[[0, 0, 4, 4]]], [[]], [[]])
    assert empty.pr_curve()[0].size == 0 and empty.average_precision() == 0.0
    assert empty.at()["recall"] == 0.0 and empty.at()["precision"] == 0.0
    with pytest.raises(ValueError, match="one entry per image"):
        ev.object_metrics([[]], [], [])


class _Det:
    def __init__(self, x: int, y: int, w: int, h: int, score: float) -> None:
        self.x, self.y, self.w, self.h, self.score = x, y, w, h, score


def test_run_and_summarise(tmp_path: Path) -> None:
    import cv2

    from ahcc_native.data.datasets import Item

    paths = []
    for k in range(3):
        p = tmp_path / f"{k}.png"
        img = np.zeros((20, 20, 3), np.uint8)
        if k < 2:
            img[2:10, 2:10] = 255
        cv2.imwrite(str(p), img)
        paths.append(p)
    items = [Item(paths[0], np.array([[2, 2, 8, 8]]), True), Item(paths[1], np.array([[2, 2, 8, 8]]), True),
             Item(paths[2], np.zeros((0, 4)), False)]

    def detect(img: np.ndarray) -> list:
        ys, xs = np.nonzero(img[..., 0])
        return [_Det(int(xs.min()), int(ys.min()), 8, 8, 1.0)] if len(xs) else []

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    buf, log = Terminal(), io.StringIO()
    recs = ev.run(items, detect, stream=buf)
    assert "3/3" in buf.getvalue()  # the bar, on a terminal
    assert len(ev.run(items, detect, stream=log)) == 3 and log.getvalue() == ""  # none in a log
    s = ev.summarise(recs)
    assert s["image"]["tp"] == 2 and s["image"]["tn"] == 1 and s["image"]["accuracy"] == 1.0
    assert s["object"]["tp"] == 2 and s["object"]["fp"] == 0 and s["object"]["recall"] == 1.0
    # an image-level set (positives without boxes) has no object-level figures
    s2 = ev.summarise([ev.Record("a", True, np.zeros((0, 4)), np.zeros((0, 4)), np.zeros(0), 1.0)])
    assert s2["object"] is None and s2["image"]["fn"] == 1


def test_match_centre_rule() -> None:
    gt = [[0, 0, 20, 20], [100, 0, 20, 20]]
    # a small blob on the lit top of ball 0 (IoU well below 0.5), one far off, one on ball 1
    dets = [[5, 2, 8, 8], [50, 50, 5, 5], [104, 4, 12, 12]]
    tp, gi = ev.match(gt, dets, [1.0, 2.0, 0.5], rule="centre")
    assert tp.tolist() == [True, False, True] and gi.tolist() == [0, -1, 1]
    assert ev.match(gt, dets, [1.0, 2.0, 0.5])[0].tolist() == [False, False, False]
    # one-to-one: the nearer centre of two candidates on one ball wins only if it scores higher
    tp, _ = ev.match([[0, 0, 20, 20]], [[8, 8, 4, 4], [2, 2, 4, 4]], [1.0, 2.0], rule="centre")
    assert tp.tolist() == [False, True]
    with pytest.raises(ValueError, match="rule must be"):
        ev.match(gt, dets, [1.0, 2.0, 0.5], rule="area")


def test_summarise_centre_diagnostic() -> None:
    # a window on the ball but twice its size: not a match at IoU 0.5, a hit for the diagnostic
    r = ev.Record("a", True, np.array([[10, 10, 10, 10]]), np.array([[5, 5, 20, 20]]), np.array([1.0]), 1.0)
    s = ev.summarise([r])
    assert s["object"]["tp"] == 0 and s["object"]["centre_rule"]["tp"] == 1
