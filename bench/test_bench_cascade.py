"""Cascade engine benchmarks against cv2.CascadeClassifier (OpenCV 4.x), 640x480 real frames.

Targets (issue 2): frontalface_default at least 2x faster, lbpcascade_frontalface_improved at least
1.5x faster, and a mask of a few compact regions covering 10 % of the frame costing at most 15 % of
the unmasked call. The `ratio` tests measure and assert them; the pytest-benchmark groups give the
per-call timings. Everything asserts that both sides return the same rectangles.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

import ahcc_native as an
from benchlib import MODELS, alternate_medians, blob_mask, cascade, needs_cv2_cascade, rect_set, record, vga_frames

FRAMES = vga_frames()
FRAME_NAMES = sorted(FRAMES)
CASES = {
    "haar": ("haarcascade_frontalface_default.xml", 2.0),
    "lbp": ("lbpcascade_frontalface_improved.xml", 1.5),
}


def grey(name: str) -> np.ndarray:
    return cv2.cvtColor(FRAMES[name], cv2.COLOR_BGR2GRAY)


@needs_cv2_cascade
@pytest.mark.parametrize("kind", sorted(CASES))
@pytest.mark.parametrize("side", ["native", "cv2"])
def test_detect_multi_scale(benchmark, kind: str, side: str) -> None:
    path = cascade(CASES[kind][0])
    benchmark.group = f"cascade_{kind}"
    g = grey(FRAME_NAMES[0])
    ours = an.CascadeClassifier(path)
    theirs = cv2.CascadeClassifier(path)
    fn = (lambda: ours.detect_multi_scale(g, 1.1, 3)) if side == "native" else (lambda: theirs.detectMultiScale(g, 1.1, 3))
    got = benchmark(fn)
    assert rect_set(got) == rect_set(theirs.detectMultiScale(g, 1.1, 3))


@pytest.mark.parametrize("masked", [False, True])
def test_detect_masked(benchmark, masked: bool) -> None:
    benchmark.group = "cascade_masked"
    g = grey(FRAME_NAMES[0])
    ours = an.CascadeClassifier(cascade(CASES["haar"][0]))
    mask = blob_mask(g.shape) if masked else None
    got = benchmark(lambda: ours.detect_multi_scale(g, 1.1, 0, mask=mask))
    if masked:
        full = ours.detect_multi_scale(g, 1.1, 0)
        keep = [r for r in full if mask[r[1] + r[3] // 2, r[0] + r[2] // 2]]
        assert rect_set(got) == rect_set(np.asarray(keep).reshape(-1, 4))


@needs_cv2_cascade
@pytest.mark.ratio
@pytest.mark.parametrize("kind", sorted(CASES))
def test_speed_ratio_against_opencv(kind: str) -> None:
    name, target = CASES[kind]
    ours = an.CascadeClassifier(cascade(name))
    theirs = cv2.CascadeClassifier(cascade(name))
    rows = {}
    total = {"native": 0.0, "cv2": 0.0}
    for f in FRAME_NAMES:
        g = grey(f)
        assert rect_set(ours.detect_multi_scale(g, 1.1, 3)) == rect_set(theirs.detectMultiScale(g, 1.1, 3))
        med = alternate_medians({"native": lambda: ours.detect_multi_scale(g, 1.1, 3), "cv2": lambda: theirs.detectMultiScale(g, 1.1, 3)})
        rows[f] = {"native_ms": round(1000 * med["native"], 2), "cv2_ms": round(1000 * med["cv2"], 2),
                   "speedup": round(med["cv2"] / med["native"], 2)}
        for k in total:
            total[k] += med[k]
    speedup = total["cv2"] / total["native"]
    record(f"cascade_{kind}", {"cascade": name, "frames": rows, "speedup_total": round(speedup, 2), "target": target,
                               "params": "scale_factor 1.1, min_neighbors 3, single thread"})
    assert speedup >= target, f"{name}: {speedup:.2f}x, target {target}x"


BALL_CASCADES = {
    "ball_haar": MODELS / "ball_haar.xml",  # the paper's preset: HAAR BASIC 24x24, depth-3 trees
    "msl": MODELS / "msl" / "cascade.xml",  # the fitted msl model: stumps, 20 stages
}


@needs_cv2_cascade
@pytest.mark.ratio
@pytest.mark.parametrize("kind", sorted(BALL_CASCADES))
def test_speed_ratio_ball_cascades(kind: str) -> None:
    """The bundled ball cascades over whole frames (min size 24): recorded, no target (the issue's
    targets are the face cascades above); both sides return the same rectangles."""
    path = str(BALL_CASCADES[kind])
    ours, theirs = an.CascadeClassifier(path), cv2.CascadeClassifier(path)
    rows, total = {}, {"native": 0.0, "cv2": 0.0}
    for f in FRAME_NAMES:
        g = grey(f)
        assert rect_set(ours.detect_multi_scale(g, 1.1, 3, min_size=(24, 24))) == rect_set(
            theirs.detectMultiScale(g, 1.1, 3, minSize=(24, 24)))
        med = alternate_medians({"native": lambda: ours.detect_multi_scale(g, 1.1, 3, min_size=(24, 24)),
                                 "cv2": lambda: theirs.detectMultiScale(g, 1.1, 3, minSize=(24, 24))})
        rows[f] = {"native_ms": round(1000 * med["native"], 2), "cv2_ms": round(1000 * med["cv2"], 2)}
        for k in total:
            total[k] += med[k]
    speedup = total["cv2"] / total["native"]
    record(f"cascade_ball_{kind}", {"cascade": path, "stages": ours.num_stages, "frames": rows,
                                    "speedup_total": round(speedup, 2), "params": "scale_factor 1.1, min_neighbors 3, "
                                    "min size 24, single thread"})
    print(f"{kind}: {ours.num_stages} stages, {speedup:.2f}x")


@pytest.mark.ratio
def test_masked_cost_against_unmasked() -> None:
    """Five random placements of three discs covering 10 % of each frame, against the full call."""
    name = CASES["haar"][0]
    ours = an.CascadeClassifier(cascade(name))
    rows = {}
    total = {"masked": 0.0, "full": 0.0}
    placements = 5
    for i, f in enumerate(FRAME_NAMES):
        g = grey(f)
        masks = [blob_mask(g.shape, 0.10, 3, seed=100 * i + k) for k in range(placements)]
        fns = {"full": lambda: ours.detect_multi_scale(g, 1.1, 3)}
        for k, mask in enumerate(masks):
            fns[f"mask{k}"] = lambda mask=mask: ours.detect_multi_scale(g, 1.1, 3, mask=mask)
        med = alternate_medians(fns, rounds=9)
        masked = sum(med[f"mask{k}"] for k in range(placements)) / placements
        rows[f] = {"full_ms": round(1000 * med["full"], 2), "masked_ms_mean": round(1000 * masked, 2),
                   "ratio": round(masked / med["full"], 3)}
        total["full"] += med["full"]
        total["masked"] += masked
    ratio = total["masked"] / total["full"]
    record("cascade_masked", {"cascade": name, "mask": f"3 discs covering 10 % of the frame, {placements} placements per frame",
                              "frames": rows, "ratio_total": round(ratio, 3), "target": 0.15})
    assert ratio <= 0.15, f"masked call costs {ratio:.3f} of the unmasked one, target 0.15"
