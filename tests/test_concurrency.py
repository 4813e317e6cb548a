"""Shared objects under threads: one Detector and one CascadeClassifier used by 8 threads at once give
exactly the single-threaded results, and ``num_threads`` 1, 2, 4 give identical detections.

Data: the bundled sample frames (``ahcc_native.data.sample_frames()``) shrunk to a quarter with
``INTER_AREA`` (120-200 px a side, so that the bundled prototype model runs in milliseconds) plus two
half-size frames for the cascade. Every thread visits the frames in its own order, several rounds, so
calls on different frames overlap in time; results are compared as exact arrays / Detection lists
(the engine is deterministic: the same input gives the same output in the same order).
"""

from __future__ import annotations

import threading
from typing import Callable, Dict, List, Sequence, TypeVar

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.data import sample_frames
from ahcc_native.pipeline.detector import DEFAULT_MODEL
from support import cascade

T = TypeVar("T")
THREADS = 8
ROUNDS = 2


def _frames(scale: float) -> Dict[str, np.ndarray]:
    out = {}
    for f in sample_frames():
        img = cv2.imread(str(f), cv2.IMREAD_COLOR)
        assert img is not None, f
        out[f.name] = cv2.resize(img, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    assert len(out) >= 6
    return out


FRAMES = _frames(0.25)


def run_shared(fn: Callable[[str], T], names: Sequence[str], threads: int = THREADS, rounds: int = ROUNDS) -> List[Dict[str, T]]:
    """``fn(name)`` for every name, from ``threads`` threads at once (each its own rotation of the
    names, ``rounds`` times, released together by a barrier); one {name: result} dict per thread and round."""
    barrier = threading.Barrier(threads)
    results: List[List[Dict[str, T]]] = [[] for _ in range(threads)]
    errors: List[BaseException] = []

    def work(k: int) -> None:
        try:
            order = list(names[k % len(names):]) + list(names[:k % len(names)])
            if k % 2:
                order.reverse()
            barrier.wait()
            for _ in range(rounds):
                results[k].append({n: fn(n) for n in order})
        except BaseException as e:  # pragma: no cover - reported below
            errors.append(e)

    ts = [threading.Thread(target=work, args=(k,)) for k in range(threads)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert not errors, errors
    return [r for per in results for r in per]


def test_detector_shared_by_8_threads_equals_single_threaded() -> None:
    det = an.Detector(model="proto")  # the permissive prototype: many detections to compare
    expected = {n: det.detect(f) for n, f in FRAMES.items()}
    assert sum(len(d) for d in expected.values()) >= 3, "the frames must produce detections to compare"
    for got in run_shared(lambda n: det.detect(FRAMES[n]), list(FRAMES)):
        assert got == expected


def test_detect_function_shared_by_8_threads() -> None:
    # the cached module-level detector (an.detect) is shared the same way
    expected = {n: an.detect(f) for n, f in FRAMES.items()}
    for got in run_shared(lambda n: an.detect(FRAMES[n]), list(FRAMES), rounds=1):
        assert got == expected


@pytest.mark.parametrize("model, min_neighbors", [("ball_proto", 0), ("ball_proto", 3), ("haarcascade_eye.xml", 3),
                                                  ("lbpcascade_frontalface_improved.xml", 0)])
def test_cascade_shared_by_8_threads_equals_single_threaded(model: str, min_neighbors: int) -> None:
    clf = an.CascadeClassifier(DEFAULT_MODEL if model == "ball_proto" else cascade(model))
    grey = {n: cv2.cvtColor(f, cv2.COLOR_BGR2GRAY) for n, f in FRAMES.items()}
    grey["astronaut_half"] = cv2.cvtColor(_frames(0.5)["astronaut.jpg"], cv2.COLOR_BGR2GRAY)  # a face and eyes
    masks = {n: (g > 96).astype(np.uint8) for n, g in grey.items()}

    def call(n: str) -> np.ndarray:
        key, masked = n.split("|")
        m = masks[key] if masked == "m" else None
        return np.asarray(clf.detect_multi_scale(grey[key], 1.1, min_neighbors, mask=m))

    names = [f"{n}|{m}" for n in grey for m in ("", "m")]
    expected = {n: call(n) for n in names}
    assert sum(len(r) for r in expected.values()) > 0
    for got in run_shared(call, names, rounds=2):
        for n in names:
            np.testing.assert_array_equal(got[n], expected[n], err_msg=n)


@pytest.mark.parametrize("model", ["haarcascade_frontalface_default.xml", "lbpcascade_frontalface_improved.xml"])
def test_cascade_num_threads_identical(model: str) -> None:
    clf = an.CascadeClassifier(cascade(model))
    frames = _frames(0.5)
    raw = 0
    for name in ("astronaut.jpg", "144.jpg", "neg_file033umj.jpg"):
        g = cv2.cvtColor(frames[name], cv2.COLOR_BGR2GRAY)
        for mn in (0, 3):
            base = clf.detect_multi_scale(g, 1.1, mn, num_threads=1)
            raw += len(base) if mn == 0 else 0
            for nt in (2, 4):
                np.testing.assert_array_equal(clf.detect_multi_scale(g, 1.1, mn, num_threads=nt), base,
                                              err_msg=f"{name} min_neighbors={mn} num_threads={nt}")
    assert raw > 0


def test_detector_num_threads_identical() -> None:
    dets = {nt: an.Detector(model="proto", num_threads=nt) for nt in (1, 2, 4)}
    total = 0
    for name, f in FRAMES.items():
        base = dets[1].detect(f, debug=True)
        total += len(base[0])
        for nt in (2, 4):
            got = dets[nt].detect(f, debug=True)
            assert got[0] == base[0], (name, nt)
            np.testing.assert_array_equal(got[1].raw_windows, base[1].raw_windows)
    assert total >= 3


def test_threads_with_num_threads_inside() -> None:
    # 4 Python threads, each asking the shared classifier for 2 worker threads
    clf = an.CascadeClassifier(cascade("lbpcascade_frontalface_improved.xml"))
    g = cv2.cvtColor(_frames(0.5)["astronaut.jpg"], cv2.COLOR_BGR2GRAY)
    base = clf.detect_multi_scale(g, 1.05, 0, num_threads=1)
    assert len(base) > 0
    for got in run_shared(lambda _: clf.detect_multi_scale(g, 1.05, 0, num_threads=2), ["a", "b"], threads=4, rounds=2):
        for r in got.values():
            np.testing.assert_array_equal(r, base)
