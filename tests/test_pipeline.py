"""The AHCC pipeline: behaviour, ablation subsets, native == reference, bad input, debug/draw/panel."""

from __future__ import annotations

import dataclasses
import itertools
import xml.etree.ElementTree as ET

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import ahcc_native as an
from ahcc_native import reference as ref
from ahcc_native.pipeline.detector import DEFAULT_MODEL, STAGES
from support import SAMPLES, native_kernels, needs_cv2_cascade, orange_strip_frame, orange_table

ABLATION = [("cascade",), ("hsv", "cascade"), ("hull", "hsv", "cascade"), STAGES]
ALL_SUBSETS = [s for n in range(1, 5) for s in itertools.combinations(STAGES, n) if "cascade" in s or "hsv" in s]


def synthetic_frame(h: int = 60, w: int = 80, seed: int = 0) -> np.ndarray:
    """Green turf, a white line, an orange ball with shading."""
    rng = np.random.default_rng(seed)
    img = np.zeros((h, w, 3), np.uint8)
    img[:] = (40, 140, 50)
    img[: h // 6] = (90, 90, 90)
    cv2.line(img, (0, h // 2), (w, h // 2 + 3), (230, 230, 230), 2)
    c, r = (int(w * 0.6), int(h * 0.6)), max(min(h, w) // 5, 4)
    cv2.circle(img, c, r, (0, 120, 250), -1)
    cv2.circle(img, (c[0] - r // 3, c[1] - r // 3), max(r // 3, 1), (60, 180, 255), -1)
    noise = rng.integers(-12, 13, img.shape)
    return np.clip(img.astype(np.int32) + noise, 0, 255).astype(np.uint8)


def sample(name: str) -> np.ndarray:
    img = cv2.imread(str(SAMPLES / name), cv2.IMREAD_COLOR)
    assert img is not None
    return img


def test_bundled_model_loads_in_both_engines() -> None:
    root = ET.parse(DEFAULT_MODEL).getroot()
    assert root.find("cascade").get("type_id") == "opencv-cascade-classifier"  # type: ignore[union-attr]
    clf = an.CascadeClassifier(DEFAULT_MODEL)
    assert clf.window_size == (24, 24) and clf.feature_type == "HAAR" and clf.num_stages >= 5


@needs_cv2_cascade
@pytest.mark.parametrize("model", ["orange", "white", "proto"])
def test_cv2_loads_bundled_models_with_identical_detections(model: str) -> None:
    path = an.model_path(model)
    clf = cv2.CascadeClassifier(str(path))
    assert not clf.empty()
    for name in ("orange_ball/68.jpg", "orange_ball/144.jpg", "soccer_posneg/1.jpg"):
        g = cv2.cvtColor(sample(name), cv2.COLOR_BGR2GRAY)
        if model == "proto":
            # proto says yes to most windows (14,000-27,000 raw hits on these frames at half size), and cv2's
            # grouping is quadratic in them: a full-size frame takes cv2 about a minute, a half-size one seconds
            g = cv2.resize(g, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)
        ours = an.CascadeClassifier(path).detect_multi_scale(g, 1.1, 3, (24, 24), (120, 120))
        theirs = clf.detectMultiScale(g, 1.1, 3, minSize=(24, 24), maxSize=(120, 120))
        assert sorted(map(tuple, ours.tolist())) == sorted(map(tuple, np.asarray(theirs).reshape(-1, 4).tolist()))


def test_proto_model_finds_held_out_orange_balls() -> None:
    """The prototype model on the held-out orange frames (the trained 'orange' model misses them: see
    models.json; this pins the prototype's behaviour, which the pipeline tests were written against)."""
    found = sum(bool(an.detect(sample(name), model="proto")) for name in ("orange_ball/68.jpg", "orange_ball/144.jpg"))
    assert found == 2


def test_detects_orange_ball_on_sample_frames() -> None:
    img = sample("orange_ball/68.jpg")
    ball = an.pipeline.color.PROFILES["indoor"].mask(img)
    n, lab, stats, cen = cv2.connectedComponentsWithStats(ball)
    k = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    bx, by = cen[k]
    dets = an.detect(img, model="proto")
    assert dets, "no detection on a held-out orange-ball frame"
    assert any(abs(d.cx - bx) < d.w and abs(d.cy - by) < d.h for d in dets[:3])
    assert all(a.score >= b.score for a, b in zip(dets, dets[1:]))


@pytest.mark.parametrize("stages", ALL_SUBSETS, ids=lambda s: "+".join(s))
@pytest.mark.parametrize("seed", [0, 1])
def test_native_equals_reference_small_frames(stages: tuple, seed: int) -> None:
    img = synthetic_frame(48 + 7 * seed, 64 + 5 * seed, seed)
    # the proto model: its plain orange profile and cascade find this frame's ball (the default model's
    # learned colour table does not), so there is something to compare
    kw = dict(stages=stages, min_neighbors=1, min_radius=4, min_blob_area=4, model="proto")
    a, ia = an.Detector(**kw).detect(img, debug=True)
    b, ib = ref.Detector(**kw).detect(img, debug=True)
    assert len(ia.windows) > 0, "nothing reached the last stage: the comparison would be empty"
    assert a or "hough" in stages, "no detection without the Hough check"
    assert a == b
    for f in ("ball_mask", "field_mask", "roi", "candidates", "blobs", "raw_windows", "windows"):
        np.testing.assert_array_equal(getattr(ia, f), getattr(ib, f), err_msg=f)


@pytest.mark.parametrize("stages, scale", [(s, 2 + i % 2) for i, s in enumerate(ALL_SUBSETS)],
                         ids=lambda v: "+".join(v) if isinstance(v, tuple) else str(v))
def test_native_equals_reference_on_the_analysis_image(stages: tuple, scale: int) -> None:
    """Colour, field and candidates on every 2nd or 3rd pixel (analysis_scale, alternating over the
    stage subsets), the cascade and Hough at full resolution: native == NumPy reference, masks, bands
    mapped to frame sizes and blobs included. Without ``debug`` the native pipeline reads the bands'
    masks on the analysis image (the cascade's ``mask_scale``) instead of upsampling them; the
    balls are the same."""
    img = synthetic_frame(96 + 7 * scale, 128 + 5 * scale, scale)
    kw = dict(stages=stages, min_neighbors=1, min_radius=4, min_blob_area=4, model="proto", analysis_scale=scale)
    a, ia = an.Detector(**kw).detect(img, debug=True)
    b, ib = ref.Detector(**kw).detect(img, debug=True)
    assert len(ia.windows) > 0, "nothing reached the last stage: the comparison would be empty"
    assert a == b
    assert an.Detector(**kw).detect(img) == b
    for f in ("ball_mask", "field_mask", "roi", "candidates", "blobs", "raw_windows", "windows"):
        np.testing.assert_array_equal(getattr(ia, f), getattr(ib, f), err_msg=f)
    assert [x[:3] for x in ia.bands] == [x[:3] for x in ib.bands]
    assert all(step % scale == 0 for _, _, step, _ in ia.bands)


@pytest.mark.parametrize("scale", [2, 3, 4, 5])
def test_analysis_image_at_every_width_modulo_the_scale(scale: int) -> None:
    """Each frame width modulo the scale, so that the analysis image's last column is sometimes past
    the frame's last pixel column (it then takes the last column): the colour mask, read on the
    analysis image and shown at the frame's size, is the reference's; noise makes every pixel count."""
    clamped = 0
    for extra in range(scale):
        w = 8 * scale + extra
        img = np.random.default_rng(w).integers(0, 256, (3 * scale + extra, w, 3), dtype=np.uint8)
        img[:, -1] = (0, 120, 250)  # the last column is ball-coloured, its neighbour random
        kw = dict(stages=("hsv",), min_blob_area=1, analysis_scale=scale, model="orange")
        _, ia = an.Detector(**kw).detect(img, debug=True)
        _, ib = ref.Detector(**kw).detect(img, debug=True)
        np.testing.assert_array_equal(ia.ball_mask, ib.ball_mask)
        if scale * (-(-w // scale) - 1) + scale // 2 > w - 1:  # the last analysis column is the frame's last
            clamped += 1
            assert ia.ball_mask[:, -1].all()
    assert clamped >= 1


@pytest.mark.parametrize("h, w, f", [(480, 640, 1), (608, 800, 1), (360, 640, 1), (720, 1280, 2), (1080, 1920, 3),
                                     (2160, 3840, 5), (960, 1280, 2), (1, 1_000_000, 1), (3, 3, 1)])
def test_analysis_scale_for_frame_sizes(h: int, w: int, f: int) -> None:
    from ahcc_native.pipeline.detector import analysis_scale_for

    assert analysis_scale_for(h, w) == f


@pytest.mark.parametrize("h, w, min_size, f", [(720, 1280, 12, 3), (900, 1600, 12, 3), (1080, 1920, 12, 3), (1440, 2560, 12, 3),
                                               (720, 1280, 16, 2), (1080, 1920, 16, 4), (1080, 1920, 24, 3), (2160, 3840, 12, 5),
                                               (480, 640, 12, 1), (608, 800, 4, 1), (720, 1280, 0, 2), (720, 1280, 1, 2)])
def test_analysis_scale_keeps_the_smallest_bands_grid(h: int, w: int, min_size: int, f: int) -> None:
    # the smallest band's grid in frame pixels, f * max(1, max(min_size // f, 1) // 4), is no finer than
    # at full resolution, max(1, min_size // 4): at 1280x720 with 12-pixel windows scale 2 gives 2 against 3
    from ahcc_native import _core
    from ahcc_native.pipeline.detector import analysis_scale_for

    got = analysis_scale_for(h, w, min_size)
    assert got == f
    if min_size and got > 1:
        assert got * max(1, max(min_size // got, 1) // 4) >= max(1, min_size // 4)
    assert _core.stream.analysis_scale_for(h, w, min_size) == got
    with pytest.raises(ValueError, match="min_size"):
        analysis_scale_for(h, w, -1)
    with pytest.raises(ValueError, match="min_size"):
        _core.stream.analysis_scale_for(h, w, -1)


def test_analysis_image_of_an_upscaled_frame_is_the_frame() -> None:
    """A frame enlarged 2x by repeating pixels: its analysis image at scale 2 is the frame, and the
    detector's colour masks and field hull there (margin in frame pixels: 10 for 5) are the frame's
    own, each pixel repeated 2 x 2; the band sizes stay in frame pixels."""
    img = cv2.imread(str(SAMPLES / "robocup_msl/20190606_r2_cam0_20190606_204236.jpg"))
    big = np.repeat(np.repeat(img, 2, axis=0), 2, axis=1)
    np.testing.assert_array_equal(ref.analysis_image(big, 2), img)
    stages = ("hull", "hsv", "cascade")
    _, small = an.Detector(model="white", stages=stages, margin=5).detect(img, debug=True)
    det = an.Detector(model="white", stages=stages, margin=10, analysis_scale=2)
    _, large = det.detect(big, debug=True)
    for f in ("ball_mask", "field_mask", "roi"):
        np.testing.assert_array_equal(getattr(large, f), np.repeat(np.repeat(getattr(small, f), 2, axis=0), 2, axis=1), err_msg=f)
    assert small.ball_mask.any() and (small.roi == 0).any() and small.roi.any()
    assert large.bands[0][0] == 2 * det.min_radius and large.bands[-1][1] == 2 * det.max_radius


def _model_bundle(rule: "an.pipeline.bundle.CandidateRule", grouping: str, scored: bool, table: bool) -> "an.pipeline.bundle.ModelBundle":
    """The proto cascade with a fitted model's extras: a candidate rule, greedy grouping, a score, a colour table."""
    from ahcc_native.pipeline.bundle import PARAM_DEFAULTS, Scorer, resolve_model

    return resolve_model("proto").with_(
        candidates=rule, params=dict(PARAM_DEFAULTS, min_neighbors=1, min_radius=4, max_radius=30, grouping=grouping),
        scorer=Scorer((0.8, 2.0, -1.0, -0.5, 0.3, 1.5, 0.2, -0.1, 0.4, 1.0), -2.0) if scored else None,
        colour=orange_table() if table else None, max_balls=2 if scored else 0)


@pytest.mark.parametrize("rule, grouping, scored, table", [
    (an.pipeline.bundle.CandidateRule(True, False, 0.1, 1.0), "greedy", True, True),
    (an.pipeline.bundle.CandidateRule(True, False, 0.3, 3.0), "greedy", False, True),
    (an.pipeline.bundle.CandidateRule(False, True, 0.2, 2.0), "opencv", True, False),
    (an.pipeline.bundle.CandidateRule(True, True, 0.0, 2.5), "greedy", True, False),
])
@pytest.mark.parametrize("stages", [STAGES, ("hsv", "cascade")], ids=lambda s: "+".join(s))
def test_native_equals_reference_with_model_extras(rule: object, grouping: str, scored: bool, table: bool,
                                                   stages: tuple) -> None:
    """Bands, enlarged crops, greedy groups, the learned score and the colour table: native == reference."""
    b = _model_bundle(rule, grouping, scored, table)  # type: ignore[arg-type]
    for img in (synthetic_frame(60, 84, 4), cv2.resize(sample("orange_ball/68.jpg"), (72, 96))):
        a, ia = an.Detector(model=b, stages=stages).detect(img, debug=True)
        c, ic = ref.Detector(model=b, stages=stages).detect(img, debug=True)
        assert [(d.x, d.y, d.w, d.h, d.cx, d.cy, d.r) for d in a] == [(d.x, d.y, d.w, d.h, d.cx, d.cy, d.r) for d in c]
        assert [d.score for d in a] == pytest.approx([d.score for d in c], rel=1e-12, abs=1e-12)
        for f in ("ball_mask", "field_mask", "roi", "candidates", "raw_windows", "windows"):
            np.testing.assert_array_equal(getattr(ia, f), getattr(ic, f), err_msg=f)
        assert [x[:3] for x in ia.bands] == [x[:3] for x in ic.bands]
        np.testing.assert_allclose(ia.features, ic.features, rtol=1e-12, atol=1e-12)
        assert len(ia.raw_windows) > 0, "the case must exercise the cascade"
        if scored:
            assert all(0.0 < d.score < 1.0 for d in a) and len(a) <= 2


def test_a_small_ball_on_a_long_line_is_scanned_enlarged_with_tiles() -> None:
    """A far ball on a field line joins it into one group of candidate cells far longer than 12 times
    the largest size its enlarged crops serve: without ``tiles`` the group is not enlarged at all; with
    them it is cut into tiles and scanned enlarged (windows below the cascade's 24 pixels come back
    along it), natively as in the reference."""
    img = orange_strip_frame()  # one group of cells, tiles of 4 x 15 pixels
    rule = an.pipeline.bundle.CandidateRule(True, False, 0.1, 2.0)
    b = _model_bundle(rule, "greedy", False, True)
    b = b.with_(params=dict(b.params, min_radius=4, max_radius=7))  # sizes 8..14: only enlarged crops
    for impl in (an, ref):
        _, info = impl.Detector(model=b, stages=("hsv", "cascade")).detect(img, debug=True)
        assert len(info.raw_windows) == 0, impl.__name__
    b = b.with_(candidates=dataclasses.replace(rule, tiles=True))
    a, ia = an.Detector(model=b, stages=("hsv", "cascade")).detect(img, debug=True)
    c, ic = ref.Detector(model=b, stages=("hsv", "cascade")).detect(img, debug=True)
    assert [x[:3] for x in ia.bands] == [(8, 14, 2)]
    assert len(ia.raw_windows) > 0 and (ia.raw_windows[:, 2] < 24).all()
    xs = ia.raw_windows[:, 0] + ia.raw_windows[:, 2] // 2
    assert xs.min() < 120 and xs.max() > 360, "windows along the whole strip"
    np.testing.assert_array_equal(ia.raw_windows, ic.raw_windows)
    assert [(d.x, d.y, d.w, d.h) for d in a] == [(d.x, d.y, d.w, d.h) for d in c]


@pytest.mark.slow
def test_native_equals_reference_crop_of_real_frame() -> None:
    img = cv2.resize(sample("orange_ball/68.jpg"), (120, 160))
    for stages in ABLATION:
        assert an.Detector(stages=stages).detect(img) == ref.Detector(stages=stages).detect(img)


@pytest.mark.parametrize("stages", ABLATION, ids=lambda s: "+".join(s))
def test_ablation_rows_run_and_restrict(stages: tuple) -> None:
    img = sample("orange_ball/144.jpg")
    dets, info = an.Detector(stages=stages).detect(img, debug=True)
    assert all(isinstance(d, an.Detection) for d in dets)
    if "hsv" in stages:
        assert info.candidates.mean() < 128          # the cascade ran on a small part of the frame
        assert info.bands and any(b[3].any() for b in info.bands)
    else:
        assert not info.ball_mask.any()
    if "hough" not in stages:
        assert [(d.x, d.y, d.w, d.h) for d in dets] == sorted(((d.x, d.y, d.w, d.h) for d in dets),
                                                              key=lambda r: [(e.x, e.y, e.w, e.h) for e in dets].index(r))


def test_hough_only_keeps_confirmed_windows() -> None:
    img = sample("orange_ball/68.jpg")
    _, info = an.Detector(stages=("hull", "hsv", "cascade")).detect(img, debug=True)
    with_h = an.Detector().detect(img)
    boxes = {tuple(r) for r in info.windows.tolist()}
    assert all((d.x, d.y, d.w, d.h) in boxes for d in with_h)
    assert len(with_h) <= len(boxes)
    for d in with_h:
        assert d.x <= d.cx < d.x + d.w and d.y <= d.cy < d.y + d.h


def test_hough_on_wide_windows_runs_decimated_and_finds_the_circle() -> None:
    """A window wider than HOUGH_WINDOW (here a 97-pixel blob) is checked on every 2nd pixel of its
    patch: the circle still comes back at the ball, in frame coordinates, and the one-call C++
    pipeline, the Python data flow on the native kernels and the NumPy reference agree."""
    from ahcc_native.pipeline.detector import HOUGH_WINDOW

    img = synthetic_frame(240, 320)  # ball centre (192, 144), radius 48
    kw = dict(model="proto", stages=("hsv", "hough"), min_radius=2, max_radius=80)
    dets = an.Detector(**kw).detect(img)
    assert dets and dets[0].w > HOUGH_WINDOW
    d = dets[0]
    assert abs(d.cx - 192) <= 4 and abs(d.cy - 144) <= 4 and 40 <= d.r <= 56, d
    assert dets == ref.Detector(**kw, kernels=native_kernels()).detect(img) == ref.Detector(**kw).detect(img)


def test_hsv_without_cascade_uses_blobs() -> None:
    img = synthetic_frame(90, 120)
    dets = an.Detector(model="proto", stages=("hsv",), min_radius=2).detect(img)
    assert dets and dets[0].w >= 10


def test_no_field_means_whole_frame_roi() -> None:
    img = sample("orange_ball/68.jpg")  # grey carpet: no field colour
    _, info = an.Detector().detect(img, debug=True)
    assert info.roi.all()


def test_field_profile_sets_the_hull_colour() -> None:
    """Detector(field=...) is the hull's colour: a profile no pixel matches leaves the whole frame;
    a custom profile runs identically on the native and the reference kernels."""
    img = synthetic_frame(60, 80, 3)
    none = an.HsvProfile("none", (100, 250, 250), (101, 255, 255))
    _, info = an.Detector(field=none, stages=("hull", "hsv")).detect(img, debug=True)
    assert info.roi.all() and not info.field_mask.any()
    _, info = an.Detector(stages=("hull", "hsv")).detect(img, debug=True)
    assert info.field_mask.any()
    wide = an.HsvProfile("wide", (25, 40, 30), (90, 255, 255))
    kw = dict(field=wide, min_neighbors=1, min_radius=4, min_blob_area=4)
    a, ia = an.Detector(**kw).detect(img, debug=True)
    b, ib = ref.Detector(**kw).detect(img, debug=True)
    assert a == b
    np.testing.assert_array_equal(ia.roi, ib.roi)


def test_detect_caches_detectors_and_is_deterministic() -> None:
    img = synthetic_frame(90, 120)
    a = an.detect(img, stages=("hsv", "cascade"))
    b = an.detect(img, stages=["hsv", "cascade"])
    assert a == b
    assert an.Detector(num_threads=2).detect(img) == an.Detector().detect(img)


def test_draw_and_panel_shapes() -> None:
    img = sample("soccer_posneg/1.jpg")
    dets, info = an.Detector().detect(img, debug=True)
    out = an.draw(img, dets)
    assert out.shape == img.shape and out.dtype == np.uint8 and out is not img
    p = an.panel(img, info, dets)
    assert p.shape == (img.shape[0], 5 * img.shape[1], 3)
    with pytest.raises(TypeError, match="debug"):
        an.panel(img, "nope")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="detections"):
        an.draw(img, [1, 2])  # type: ignore[list-item]


@pytest.mark.parametrize("kw, exc, name", [
    ({"stages": ("cascade", "magic")}, ValueError, "stages"), ({"stages": "cascade"}, TypeError, "stages"),
    ({"stages": ("hull", "hough")}, ValueError, "stages"), ({"scale_factor": 1.0}, ValueError, "scale_factor"),
    ({"min_neighbors": -1}, ValueError, "min_neighbors"), ({"min_radius": 0}, ValueError, "min_radius"),
    ({"min_radius": 10, "max_radius": 5}, ValueError, "max_radius"), ({"tolerance": 2.0}, ValueError, "tolerance"),
    ({"num_threads": 0}, ValueError, "num_threads"), ({"profile": "lunar"}, ValueError, "profile"),
    ({"profile": 3}, TypeError, "profile"), ({"cascade": 3}, TypeError, "cascade"),
    ({"min_neighbors": 1.5}, TypeError, "min_neighbors"), ({"field": "moon"}, ValueError, "field"),
    ({"field": (35, 50, 40)}, TypeError, "field"), ({"analysis_scale": 0}, ValueError, "analysis_scale"),
    ({"analysis_scale": 65}, ValueError, "analysis_scale"), ({"analysis_scale": 2.0}, TypeError, "analysis_scale"),
    ({"analysis_scale": True}, TypeError, "analysis_scale"),
])
def test_bad_options(kw: dict, exc: type, name: str) -> None:
    with pytest.raises(exc, match=name):
        an.Detector(**kw)


def test_missing_cascade_file(tmp_path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(FileNotFoundError):
        an.Detector(cascade=str(tmp_path / "none.xml"))


@pytest.mark.parametrize("frame, exc", [
    (np.zeros((10, 10), np.uint8), ValueError), (np.zeros((10, 10, 3), np.float32), TypeError),
    (np.zeros((0, 10, 3), np.uint8), ValueError), ([[1, 2, 3]], TypeError), (np.zeros((10, 10, 4), np.uint8), ValueError),
])
def test_bad_frames(frame: object, exc: type) -> None:
    with pytest.raises(exc, match="frame"):
        an.detect(frame)  # type: ignore[arg-type]


def test_strided_readonly_frame() -> None:
    big = synthetic_frame(120, 160)
    view = big[::2, ::2]
    view.flags.writeable = False
    assert an.detect(view) == an.detect(np.ascontiguousarray(view))


_dtypes = st.sampled_from([np.uint8, np.uint8, np.uint8, np.int16, np.float32, np.bool_])


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(h=st.integers(0, 40), w=st.integers(0, 40), c=st.sampled_from([None, 1, 3, 3, 4]), dtype=_dtypes,
       step=st.integers(1, 3), seed=st.integers(0, 1000),
       stages=st.lists(st.sampled_from(list(STAGES) + ["bogus"]), max_size=4),
       mn=st.integers(-1, 4), minr=st.integers(-1, 30), maxr=st.integers(-1, 60), sf=st.floats(0.5, 3.0),
       tol=st.floats(-0.2, 1.2))
def test_hypothesis_no_crash(h: int, w: int, c, dtype, step: int, seed: int, stages: list, mn: int, minr: int, maxr: int,
                             sf: float, tol: float) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    shape = (h * step, w * step) if c is None else (h * step, w * step, c)
    frame = (rng.integers(0, 256, shape) if dtype != np.bool_ else rng.integers(0, 2, shape)).astype(dtype)[::step, ::step]
    try:
        det = an.Detector(stages=stages, min_neighbors=mn, min_radius=minr, max_radius=maxr, scale_factor=sf, tolerance=tol)
        out = det.detect(frame)
        assert isinstance(out, list)
    except (TypeError, ValueError):
        pass
    try:
        an.field_mask(frame, margin=minr)
    except (TypeError, ValueError):
        pass


@pytest.mark.parametrize("stages", ALL_SUBSETS, ids=lambda s: "+".join(s))
def test_native_pipeline_equals_python_orchestration_on_real_frames(stages: tuple) -> None:
    """The one-call C++ pipeline == the stage-by-stage Python data flow on the same native kernels, on
    the bundled full-size frames (thousands of raw windows, many Hough patches)."""
    from ahcc_native.data import sample_frames

    variants = [{}, {"min_neighbors": 1, "margin": 0, "hough_param2": 10.0}] if stages == STAGES else [{}]
    for path in sample_frames():
        if path.name == "astronaut.jpg":  # no field, no ball: 150k raw windows make the Python path slow
            continue
        img = cv2.imread(str(path))
        for kw in variants:
            a, ia = an.Detector(stages=stages, **kw).detect(img, debug=True)
            b, ib = ref.Detector(stages=stages, kernels=native_kernels(), **kw).detect(img, debug=True)
            assert a == b, path.name
            for f in ("ball_mask", "field_mask", "roi", "candidates", "blobs", "raw_windows", "windows"):
                np.testing.assert_array_equal(getattr(ia, f), getattr(ib, f), err_msg=f"{path.name} {f}")


def test_native_pipeline_equals_python_orchestration_on_a_full_hd_frame() -> None:
    """A 1920x1080 frame (analysis scale 3) through every bundled fitted model (colour tables, learned
    scores, window budgets, compact ranks): the one-call C++ pipeline == the Python data flow on the
    native kernels, bands and score features included."""
    img = cv2.resize(cv2.imread(str(SAMPLES / "soccer_posneg/file0DruCB.jpg"))[60:420], (1920, 1080),
                     interpolation=cv2.INTER_LINEAR)
    msl = an.pipeline.bundle.resolve_model("msl")
    tiled = msl.with_(candidates=dataclasses.replace(msl.candidates, tiles=True))
    for m in ("white", "msl", "orange", tiled):
        a, ia = an.Detector(model=m).detect(img, debug=True)
        b, ib = ref.Detector(model=m, kernels=native_kernels()).detect(img, debug=True)
        assert len(ia.raw_windows) > 0, m
        assert an.Detector(model=m).detect(img) == a, m  # without debug, the bands are read on the analysis image
        assert [(d.x, d.y, d.w, d.h, d.cx, d.cy, d.r) for d in a] == [(d.x, d.y, d.w, d.h, d.cx, d.cy, d.r) for d in b], m
        assert [d.score for d in a] == pytest.approx([d.score for d in b], rel=1e-12, abs=1e-12)
        for f in ("ball_mask", "field_mask", "roi", "candidates", "blobs", "raw_windows", "windows"):
            np.testing.assert_array_equal(getattr(ia, f), getattr(ib, f), err_msg=f"{m} {f}")
        assert [x[:3] for x in ia.bands] == [x[:3] for x in ib.bands], m
        np.testing.assert_allclose(ia.features, ib.features, rtol=1e-12, atol=1e-12)


def test_the_field_mask_is_computed_when_the_score_weighs_it() -> None:
    """Without the hull or the not-field rule the field-colour mask serves only the score, so the
    pipeline computes it only when the score gives the field's share a weight (or with ``debug``).
    ``msl`` gives it none: its balls are the same either way; with a weight on the field's share
    around the window the scores change, and native and reference pipelines agree on them."""
    img = sample("robocup_msl/20190606_r2_cam0_20190606_204236.jpg")
    msl = an.pipeline.bundle.resolve_model("msl")
    assert msl.scorer is not None and msl.scorer.weights[3] == msl.scorer.weights[4] == 0.0
    assert "hull" not in msl.stages and not msl.candidates.not_field
    w = list(msl.scorer.weights)
    w[4] = -3.0
    plain = msl.with_(max_balls=0, min_score=-1.0, params=dict(msl.params, min_neighbors=1))
    weighed = plain.with_(scorer=an.pipeline.bundle.Scorer(tuple(w), msl.scorer.bias))
    a, b = an.Detector(model=weighed).detect(img), ref.Detector(model=weighed).detect(img)
    assert [d.score for d in a] == pytest.approx([d.score for d in b], rel=1e-12, abs=1e-12) and len(a) >= 3
    dbg, info = an.Detector(model=weighed).detect(img, debug=True)
    assert dbg == a and info.features[:, 4].max() > 0, "the field lies around some window"
    base = an.Detector(model=plain).detect(img)
    assert sorted(d.score for d in base) != sorted(d.score for d in a)
    assert an.Detector(model=plain).detect(img, debug=True)[0] == base


def test_one_ball_one_detection_with_greedy_grouping() -> None:
    """Greedy grouping returns one detection per ball: of windows that overlap by IoU >= 0.5 or of
    which one holds the other's centre (a window on part of a ball, or one around it), only the best.
    On the bundled robocup_msl frame, ``msl`` at min_neighbors 1 finds its ball with three windows
    (21, 23 and 38 pixels, IoU 0.31-0.58): OpenCV's grouping keeps them all, greedy grouping the best
    one, natively as in the reference."""
    from ahcc_native.pipeline.detector import same_ball

    img = sample("robocup_msl/20190606_r2_cam0_20190606_204236.jpg")
    opts = dict(model="msl", max_balls=0, min_score=-1e12, min_neighbors=1, box="best")

    def pairs(dets: list) -> int:
        bx = [(d.x, d.y, d.w, d.h) for d in dets]
        return sum(same_ball(a, b) for i, a in enumerate(bx) for b in bx[i + 1:])

    assert pairs(an.Detector(grouping="opencv", **opts).detect(img)) >= 2
    greedy = an.Detector(**opts).detect(img)
    assert pairs(greedy) == 0 and len(greedy) >= 2
    ball = [d for d in greedy if 180 <= d.x <= 200 and 460 <= d.y <= 485]
    assert len(ball) == 1 and ball[0] == greedy[0], "the best window on the ball, and no other"
    crop = np.ascontiguousarray(img[420:580, 120:280])
    a = an.Detector(**opts).detect(crop)
    c = ref.Detector(**opts).detect(crop)
    assert [(d.x, d.y, d.w, d.h) for d in a] == [(d.x, d.y, d.w, d.h) for d in c] and len(a) >= 1
    assert [d.score for d in a] == pytest.approx([d.score for d in c], rel=1e-12, abs=1e-12)


def test_a_balls_mean_box_is_the_score_weighted_mean_of_its_windows() -> None:
    """With ``box="mean"`` a ball's box and circle are the score-weighted mean of every window that is
    that ball (each joining the best ball kept that it is the same ball as, whatever its score), the
    corners rounded half up; with ``"best"`` they are its best window's. On the bundled robocup_msl
    frame where ``msl`` sees its ball with three windows (21, 23 and 38 pixels): the mean is computed
    here from the windows of a detector that keeps every group, it differs from the best window, and
    native and reference pipelines agree on it."""
    from ahcc_native.pipeline.detector import mean_window, same_ball

    img = sample("robocup_msl/20190606_r2_cam0_20190606_204236.jpg")
    opts = dict(model="msl", max_balls=0, min_score=-1e12, min_neighbors=1)
    every = an.Detector(**opts)
    every._one_per_ball = False
    wins = every.detect(img)
    best = an.Detector(box="best", **opts).detect(img)
    mean = an.Detector(box="mean", **opts).detect(img)
    assert len(mean) == len(best) >= 2
    box = lambda d: (d.x, d.y, d.w, d.h)  # noqa: E731
    members: dict = {box(b): [b] for b in best}
    for w in wins:
        if box(w) not in members:
            owner = next((b for b in best if same_ball(box(b), box(w))), None)
            if owner is not None:
                members[box(owner)].append(w)
    assert max(len(m) for m in members.values()) >= 3, "the frame must show a ball seen by several windows"
    for b, m in zip(best, mean):
        ms = members[box(b)]
        want = mean_window([(d.x, d.y, d.w, d.h, d.cx, d.cy, d.r) for d in ms], [d.score for d in ms])
        assert (m.x, m.y, m.w, m.h) == want[:4]
        assert (m.cx, m.cy, m.r) == pytest.approx(want[4:], rel=1e-12)
        assert m.score == b.score
    assert [box(d) for d in mean] != [box(d) for d in best]
    crop = np.ascontiguousarray(img[420:580, 120:280])
    a, c = an.Detector(box="mean", **opts).detect(crop), ref.Detector(box="mean", **opts).detect(crop)
    assert [box(d) for d in a] == [box(d) for d in c] and len(a) >= 1
    assert [v for d in a for v in (d.cx, d.cy, d.r, d.score)] == pytest.approx([v for d in c for v in (d.cx, d.cy, d.r, d.score)],
                                                                               rel=1e-12)
    assert [box(d) for d in a] != [box(d) for d in an.Detector(box="best", **opts).detect(crop)]


def test_mean_window_rounds_half_up_and_keeps_the_box_in_its_windows() -> None:
    """``mean_window``: corners averaged and rounded half up (0.5 -> 1, not Python's banker's 0), so
    a mean of windows inside a frame stays inside it and at least a pixel wide; weights summing to no
    more than 0 keep the best window as it is."""
    from ahcc_native.pipeline.detector import mean_window

    two = [(0, 0, 3, 3, 1.5, 1.5, 1.5), (1, 1, 2, 2, 2.0, 2.0, 1.0)]
    assert mean_window(two, [1.0, 1.0]) == (1, 1, 2, 2, 1.75, 1.75, 1.25)  # x0 0.5 -> 1, x1 3.0 -> 3
    one = mean_window([(2, 4, 10, 10, 7.0, 9.0, 5.0)], [0.3])
    assert one[:4] == (2, 4, 10, 10) and one[4:] == pytest.approx((7.0, 9.0, 5.0), rel=1e-15)
    assert mean_window(two, [0.0, 0.0]) == two[0]
    assert mean_window([(0, 0, 1, 1, 0.5, 0.5, 0.5), (1, 0, 1, 1, 1.5, 0.5, 0.5)], [1.0, 1.0])[2] == 1
    rng = np.random.default_rng(3)
    for _ in range(500):
        n = int(rng.integers(1, 6))
        wins = []
        for _ in range(n):
            x, y = int(rng.integers(0, 30)), int(rng.integers(0, 30))
            w, h = int(rng.integers(1, 31 - x)) if x < 30 else 1, int(rng.integers(1, 31 - y)) if y < 30 else 1
            wins.append((x, y, w, h, x + w / 2, y + h / 2, w / 2))
        x, y, w, h, *_ = mean_window(wins, rng.random(n).tolist())
        assert 0 <= x and 0 <= y and w >= 1 and h >= 1 and x + w <= 31 and y + h <= 31


def test_box_is_checked() -> None:
    with pytest.raises(ValueError, match="box must be one of"):
        an.Detector(model="msl", box="median")
    with pytest.raises(ValueError, match="box must be one of"):
        an.Detector(model="msl", box=1)  # type: ignore[arg-type]


@pytest.mark.parametrize("a, b, same", [
    ((10, 10, 20, 20), (10, 10, 20, 20), True),    # the same window
    ((0, 0, 40, 40), (25, 25, 10, 10), True),      # a small window inside a large one (IoU 0.06)
    ((0, 0, 10, 10), (4, 4, 12, 12), True),        # b's window holds a's centre (5, 5)
    ((0, 0, 10, 10), (5, 0, 10, 10), True),        # b's left edge on a's centre: half-open, inside
    ((0, 0, 10, 10), (6, 0, 10, 10), False),       # IoU 0.25, neither centre inside the other
    ((0, 0, 11, 11), (0, 11, 11, 11), False),      # touching, not overlapping
    ((0, 0, 10, 10), (0, 10, 10, 10), False),
])
def test_same_ball_rule(a: tuple, b: tuple, same: bool) -> None:
    from ahcc_native.pipeline.detector import same_ball

    assert same_ball(a, b) is same and same_ball(b, a) is same
