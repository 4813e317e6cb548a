"""The plan (``pipeline.plan``) and the C++ side of the ROS node (``cpp/src/stream/``): a plan written
from a Detector and read by C++ gives that Detector's detections, exactly, frame by frame; the C++
tracker gives the Python Tracker's tracks; a malformed plan is a clear error naming its line.

Data: the bundled sample frames (``python/ahcc_native/data/samples``), at their size, and for three
variants also at 1280x720 (analysis scale 2) and rotated; random frames and detection sequences (seeded)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Dict, List

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import _core
from ahcc_native.pipeline.bundle import CandidateRule
from ahcc_native.pipeline.detector import analysis_scale_for, turf_hue
from ahcc_native.pipeline.plan import PLAN_HEADER, plan_text, write_plan
from ahcc_native.stream.tracker import Tracker
from support import SAMPLES, orange_strip_frame, orange_table


SMALL = [cv2.imread(str(p)) for p in sorted(SAMPLES.rglob("*.jpg"))]
#: frames with an analysis scale of 2 (the plan's per-frame choice of it), for the variants marked "big"
BIG = [cv2.resize(SMALL[0], (1280, 720), interpolation=cv2.INTER_LINEAR)]
BIG.append(np.ascontiguousarray(cv2.rotate(BIG[0], cv2.ROTATE_90_CLOCKWISE)))
BIG_TOO = {"white", "msl", "white-full-resolution", "msl-border"}

DETECTORS: Dict[str, Dict[str, Any]] = {
    "white": dict(model="white"),
    "msl": dict(model="msl"),
    "orange": dict(model="orange"),
    # an LBP cascade (OpenCV's, from Debian's opencv-data): the plan's node subsets
    "lbp-face-cascade": dict(cascade="/usr/share/opencv4/lbpcascades/lbpcascade_frontalface_improved.xml", stages=("cascade",),
                             min_radius=20, max_radius=200),
    "white-auto-profile": dict(model="white", profile="auto"),
    "orange-named-profile-tolerance": dict(model="orange", profile="outdoor", tolerance=0.1),
    # blobs without the cascade: every blob scored (the model's min_score is the cascade's, and keeps none of them)
    "orange-hull-hsv-only": dict(model="orange", stages=("hull", "hsv"), min_score=-1.0),
    "msl-hough-opencv-groups": dict(model="msl", stages=("hsv", "cascade", "hough"), grouping="opencv", min_neighbors=1,
                                    min_score=-1.0, max_balls=0),
    "white-full-resolution": dict(model="white", analysis_scale=1),
    # a border around the frame (boxes clipped back to it), every window kept
    "msl-border": dict(model="msl", border=48, min_score=-1.0, max_balls=0),
    # every ball kept, each the mean of its windows (the bundle's box) or its best window
    "msl-mean-boxes": dict(model="msl", min_score=-1.0, max_balls=0, min_neighbors=1, box="mean"),
    "msl-best-boxes": dict(model="msl", min_score=-1.0, max_balls=0, min_neighbors=1, box="best"),
}


def _array(dets: List[Any]) -> np.ndarray:
    return np.array([[d.x, d.y, d.w, d.h, d.cx, d.cy, d.r, d.score] for d in dets], np.float64).reshape(-1, 8)


@pytest.mark.parametrize("name", sorted(DETECTORS))
def test_the_plan_detector_is_the_python_detector(name: str, tmp_path: Path) -> None:
    kw = DETECTORS[name]
    if "cascade" in kw and not Path(kw["cascade"]).is_file():
        pytest.skip(f"{kw['cascade']} is missing: apt-get install opencv-data")
    det = an.Detector(**kw)
    plan = write_plan(det, tmp_path / "p.plan")
    native = _core.stream.PlanDetector(str(plan))
    assert native.name == (det.model or Path(det.cascade_path).stem)
    found = 0
    for i, img in enumerate(SMALL + (BIG if name in BIG_TOO else [])):
        want, got = _array(det.detect(img)), native.detect(img)
        assert np.array_equal(want, got), f"frame {i} ({img.shape}): Detector {want.tolist()}, plan {got.tolist()}"
        fp = det.field_profile(img)
        assert native.field_for(img) == (tuple(fp.lower), tuple(fp.upper)), f"frame {i}: field profile"
        found += len(want)
    assert found > 0, "no detection on any frame: the comparison would say little"


def test_the_turf_moves_the_field_in_the_plan_too(tmp_path: Path) -> None:
    """``white``'s floor (field_hue_floor 28) moves the field on the yellow-green turf of 1.jpg."""
    det = an.Detector(model="white")
    img = cv2.imread(str(SAMPLES / "soccer_posneg" / "1.jpg"))
    native = _core.stream.PlanDetector(str(write_plan(det, tmp_path / "p.plan")))
    lower = native.field_for(img)[0]
    assert lower[0] < det.field.lower[0] and tuple(det.field_profile(img).lower) == lower


def test_turf_hue_and_analysis_scale_match_python() -> None:
    rng = np.random.default_rng(3)
    for k in range(40):
        h, w = int(rng.integers(4, 200)), int(rng.integers(4, 200))
        img = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
        if k % 3 == 0:  # mostly one colour, so that the hue is defined
            img = np.clip(img // 8 + rng.integers(0, 256, 3, dtype=np.uint8), 0, 255).astype(np.uint8)
        want = turf_hue(img)
        assert _core.pipeline.turf_hue(img) == (-1 if want is None else want), k
    for h in (1, 2, 240, 479, 480, 720, 1080, 2160, 5000):
        for w in (1, 3, 320, 640, 1280, 1920, 3840):
            assert _core.stream.analysis_scale_for(h, w) == analysis_scale_for(h, w), (h, w)
            for m in (2, 12, 16, 24, 40):
                assert _core.stream.analysis_scale_for(h, w, m) == analysis_scale_for(h, w, m), (h, w, m)


@pytest.mark.parametrize("params", [dict(), dict(max_coast=1, max_distance=40.0), dict(radius_ratio=None, gate=4.0),
                                    dict(max_coast=0, measurement_std=5.0, accel_std=0.5, init_velocity_std=3.0, radius_alpha=1.0)])
def test_the_cpp_tracker_is_the_python_tracker(params: Dict[str, Any]) -> None:
    py = Tracker(**params)
    full = {**dict(max_coast=5, gate=9.21, max_distance=None, radius_ratio=2.0, measurement_std=2.0, accel_std=1.5,
                   init_velocity_std=15.0, radius_alpha=0.3), **params}
    cc = _core.stream.Tracker(full["max_coast"], full["gate"], full["max_distance"] or 0.0, full["radius_ratio"] or 0.0,
                              full["measurement_std"], full["accel_std"], full["init_velocity_std"], full["radius_alpha"])
    rng = np.random.default_rng(11)
    x, y, vx, vy, states = 100.0, 80.0, 3.0, -1.0, set()
    for t in range(400):
        x, y = x + vx + rng.normal(0, 1), y + vy + rng.normal(0, 1)
        if rng.random() < 0.05:
            x, y = rng.uniform(0, 640), rng.uniform(0, 480)  # the ball is kicked, or a false ball
        dets = []
        if rng.random() > 0.3:
            dets.append((x + rng.normal(0, 2), y + rng.normal(0, 2), 10 + rng.normal(0, 1)))
        if rng.random() < 0.2:
            dets.insert(int(rng.integers(0, len(dets) + 1)), (rng.uniform(0, 640), rng.uniform(0, 480), rng.uniform(3, 30)))
        dt = float(rng.choice([1.0, 1.0, 1.0, 2.0, 3.0]))
        want = py.update([an.Detection(0, 0, 0, 0, cx, cy, r, 1.0) for cx, cy, r in dets], dt)
        got = cc.update(np.asarray(dets, np.float64).reshape(-1, 3), dt)
        states.add(want.state)
        assert got[0] == want.state and got[6] == (-1 if want.matched is None else want.matched), (t, got, want)
        assert got[7:] == (want.hits, want.misses, want.frame), (t, got, want)
        if want.state != "lost":
            assert got[1:6] == (want.x, want.y, want.vx, want.vy, want.r), (t, got, want)
    assert {"tracking", "lost"} <= states and ("coasting" in states) == (full["max_coast"] > 0), states


def _plan(tmp_path: Path, text: str) -> str:
    p = tmp_path / "bad.plan"
    p.write_text(text)
    return str(p)


GOOD = plan_text(an.Detector(model="orange"))


def _edit(key: str, value: str) -> str:
    return "\n".join(f"{key} {value}" if line.split(" ", 1)[0] == key else line for line in GOOD.splitlines()) + "\n"


@pytest.mark.parametrize("text, says", [
    ("", "empty"),
    ("ahcc-plan 2\n", "not a plan"),
    (GOOD.replace("\nmargin ", "\n# margin "), "missing key 'margin'"),
    (GOOD + "margin 3\n", "'margin' repeated"),
    (GOOD + "colour 3\n", "unknown key 'colour'"),
    (_edit("min_neighbors", "three"), "not an integer"),
    (_edit("scale_factor", "1.0"), "scale_factor is out of range"),
    (_edit("field", "0 0 0 180 255 255"), "field upper bound must be in [0, 179]"),
    (_edit("stages", "hull hsv cascade rainbow"), "unknown stage 'rainbow'"),
    (_edit("stages", "hull hsv"), "a cascade without the cascade stage"),
    (_edit("leaf_values", "3 1.0 2.0"), "leaf_values: the count says 3 values"),
    (_edit("candidates", "0 0 0.1 2.0 0.0 0 0"), "colour or not-field"),
    (_edit("candidates", "1 0 0.1 2.0 0.0 0 2"), "candidates tiles must be 0 or 1"),
    (_edit("candidates", "1 0 0.1 2.0 0.0"), "candidates: expected 6 or 7 value(s), got 5"),
    (_edit("scorer", "2 1.0 2.0 0.0"), "0 or 10 weights"),
    (_edit("colour_lut", "hex 00ff"), "colour_lut"),
    (_edit("grouping", "average"), "grouping must be"),
    (_edit("box", "median"), "box must be 'best' or 'mean'"),
    (_edit("border", "600"), "border must be in [0, 512]"),
])
def test_a_bad_plan_is_a_clear_error_naming_its_line(tmp_path: Path, text: str, says: str) -> None:
    path = _plan(tmp_path, text)
    with pytest.raises(ValueError) as e:
        _core.stream.PlanDetector(path)
    assert says in str(e.value) and path in str(e.value), str(e.value)


def test_a_plan_of_six_candidate_values_reads_as_no_tiles(tmp_path: Path) -> None:
    """Plans written before ``tiles`` existed (six candidate values) load, without tiles."""
    det = an.Detector(model="msl", candidates=CandidateRule(True, False, 0.02, 2.0, 60000.0, "dense", False),
                      min_score=-1.0, max_balls=0)
    text = plan_text(det)
    line = next(ln for ln in text.splitlines() if ln.startswith("candidates "))
    assert line.endswith(" 0") and len(line.split()) == 8
    native = _core.stream.PlanDetector(_plan(tmp_path, text.replace(line, line[:-2])))
    for img in SMALL:
        assert np.array_equal(native.detect(img), _array(det.detect(img)))


def test_a_plan_without_box_reads_as_the_best_window(tmp_path: Path) -> None:
    """Plans written before ``box`` existed load, each ball its best window; with ``box mean`` the
    plan's detector gives the Python detector's mean boxes, which differ from them on these frames."""
    kw = dict(model="msl", min_score=-1.0, max_balls=0, min_neighbors=1)
    best, mean = an.Detector(box="best", **kw), an.Detector(box="mean", **kw)
    text = plan_text(mean)
    assert "\nbox mean\n" in text
    old = _core.stream.PlanDetector(_plan(tmp_path, text.replace("\nbox mean\n", "\n")))
    differs = False
    for img in SMALL:
        assert np.array_equal(old.detect(img), _array(best.detect(img)))
        differs = differs or not np.array_equal(_array(best.detect(img)), _array(mean.detect(img)))
    assert differs, "the frames must tell the two boxes apart"


def test_tiles_reach_the_plan(tmp_path: Path) -> None:
    """A far ball's sizes on a long strip of ball colour: detections only with ``tiles``, and the plan's
    detector gives the Python detector's with and without them."""
    from ahcc_native.pipeline.bundle import PARAM_DEFAULTS, resolve_model

    img = orange_strip_frame()
    found = []
    for tiles in (False, True):
        model = resolve_model("proto").with_(
            name="strip", candidates=CandidateRule(True, False, 0.1, 2.0, tiles=tiles), stages=("hsv", "cascade"),
            params=dict(PARAM_DEFAULTS, min_neighbors=1, min_radius=4, max_radius=7), colour=orange_table(),
            max_balls=0, min_score=-1.0)
        det = an.Detector(model=model)
        native = _core.stream.PlanDetector(str(write_plan(det, tmp_path / f"tiles{int(tiles)}.plan")))
        want = _array(det.detect(img))
        assert np.array_equal(native.detect(img), want), f"tiles {tiles}"
        found.append(len(want))
    assert found[0] == 0 and found[1] > 0


def test_a_plan_with_an_invalid_cascade_is_refused(tmp_path: Path) -> None:
    lines = GOOD.splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("node_feature "))
    n = int(lines[k].split()[1])
    lines[k] = f"node_feature {n} " + " ".join(["999999"] * n)
    with pytest.raises(ValueError, match="feature"):
        _core.stream.PlanDetector(_plan(tmp_path, "\n".join(lines) + "\n"))


def test_a_missing_plan_file_and_a_non_detector_are_errors(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="cannot be read"):
        _core.stream.PlanDetector(str(tmp_path / "none.plan"))
    with pytest.raises(TypeError, match="Detector"):
        plan_text("orange")
    assert GOOD.startswith(PLAN_HEADER + "\n")


def test_latency_stats_percentiles_in_fixed_memory() -> None:
    """The nodes' timings (cpp/include/ahcc/stream/latency.hpp): percentiles within 0.5 % of NumPy's."""
    rng = np.random.default_rng(2)
    v = np.concatenate([rng.lognormal(1.5, 0.6, 50_000), rng.uniform(0.002, 0.01, 100), [250.0, 4000.0]])
    st = _core.stream.LatencyStats()
    assert st.count == 0 and np.isnan(st.percentile(50))
    for x in v:
        st.add(float(x))
    assert st.count == len(v)
    for q in (0, 5, 50, 95, 99, 100):
        assert st.percentile(q) == pytest.approx(np.percentile(v, q), rel=0.005), q
    with pytest.raises(ValueError, match="q must be"):
        st.percentile(101)


def test_ahcc_ros_write_plan_writes_the_plan_of_the_model(tmp_path: Path) -> None:
    """``ahcc ros --write-plan FILE --model M --profile P`` (no ROS needed): the plan of that Detector."""
    import subprocess
    import sys

    out = tmp_path / "orange.plan"
    p = subprocess.run([sys.executable, "-m", "ahcc_native.cli.main", "ros", "--model", "orange", "--profile", "outdoor",
                        "--write-plan", str(out)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and str(out) in p.stdout, p.stderr
    assert out.read_text() == plan_text(an.Detector(model="orange", profile="outdoor"))
    bad = subprocess.run([sys.executable, "-m", "ahcc_native.cli.main", "ros", "--model", "nosuchmodel", "--write-plan",
                          str(tmp_path / "x.plan")], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "nosuchmodel" in bad.stderr and not (tmp_path / "x.plan").exists(), bad.stderr


@pytest.mark.parametrize("value", ["2147483647", "-2147483648"])
def test_a_plan_rectangle_at_int32_extremes_is_refused_not_overflowed(tmp_path: Path, value: str) -> None:
    """The engine's window check (cascade.cpp) adds a rectangle's x and width in 64 bits: a plan reaches
    it without the Python loader's checks (UBSan reported the signed overflow; fuzz/regressions/plan)."""
    lines = GOOD.splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("rects "))
    t = lines[k].split()
    t[2] = value
    lines[k] = " ".join(t)
    with pytest.raises(ValueError, match="feature 0 rectangle 0 outside the window"):
        _core.stream.PlanDetector(_plan(tmp_path, "\n".join(lines) + "\n"))
