"""The native cascade engine against OpenCV 4.x and against the NumPy reference."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Dict, List

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native import reference as ref
from support import (CASCADES, HAS_CV2_CASCADE, cascade, haar_chain_cascade, lbp_tree_cascade, needs_cv2_cascade, photos, rect_set,
                     rounding_cascade, to_gray, truncate_cascade)

ALL = sorted(CASCADES)
TREES = "haarcascade_eye_tree_eyeglasses.xml"  # deeper trees and tilted features
LBP = "lbpcascade_frontalface_improved.xml"
FACE = "haarcascade_frontalface_default.xml"


def scaled(img: np.ndarray, width: int) -> np.ndarray:
    h, w = img.shape[:2]
    return cv2.resize(img, (width, max(1, round(h * width / w))), interpolation=cv2.INTER_AREA)


def equivalence_images() -> Dict[str, np.ndarray]:
    """Real photographs: two at full size, the rest at half size to keep the sweep affordable."""
    ph = photos()
    out: Dict[str, np.ndarray] = {}
    for name in ("astronaut", "soccer_posneg/file0DruCB.jpg"):
        out[name] = to_gray(ph[name])
    for name in ("coffee", "camera", "chelsea", "orange_ball/68.jpg", "robocup_msl/20190606_r2_cam0_20190606_204236.jpg",
                 "soccer_posneg/1.jpg"):
        out[name + "@half"] = scaled(to_gray(ph[name]), ph[name].shape[1] // 2)
    return out


_cv: Dict[str, object] = {}
_ours: Dict[str, an.CascadeClassifier] = {}


def classifiers(name: str):
    if name not in _ours:
        _ours[name] = an.CascadeClassifier(cascade(name))
        _cv[name] = cv2.CascadeClassifier(cascade(name))
        assert not _cv[name].empty()
    return _ours[name], _cv[name]


PARAMS = [  # scale_factor, min_neighbors, min_size, max_size
    (1.1, 0, (0, 0), (0, 0)),
    (1.1, 3, (0, 0), (0, 0)),
    (1.25, 3, (40, 40), (0, 0)),
    (1.3, 0, (0, 0), (120, 120)),
]


@needs_cv2_cascade
@pytest.mark.parametrize("name", ALL)
def test_equals_opencv_on_real_photos(name: str) -> None:
    cv2.setNumThreads(1)
    ours, cv = classifiers(name)
    checked = 0
    for img_name, img in equivalence_images().items():
        for sf, mn, mins, maxs in PARAMS:
            a = ours.detect_multi_scale(img, sf, mn, mins, maxs)
            b = cv.detectMultiScale(img, scaleFactor=sf, minNeighbors=mn, minSize=mins, maxSize=maxs)
            assert a.dtype == np.int32 and a.shape[1:] == (4,)
            assert rect_set(a) == rect_set(b), f"{name} on {img_name} with {sf, mn, mins, maxs}"
            checked += len(b)
    # the licence-plate cascade rejects every window of these photos, even without grouping; its
    # stages are compared on windows that pass them in test_truncated_cascades_equal_opencv
    assert checked > 0 or name == "haarcascade_russian_plate_number.xml", f"{name} found nothing: an empty comparison"


@needs_cv2_cascade
@pytest.mark.parametrize("name", ALL)
def test_truncated_cascades_equal_opencv(name: str, tmp_path: Path) -> None:
    """The first 1-3 stages accept thousands of windows: every scan rule is exercised."""
    cv2.setNumThreads(1)
    imgs = equivalence_images()
    total = 0
    for n in (1, 3):
        path = truncate_cascade(cascade(name), tmp_path / f"t{n}.xml", n)
        ours, cv = an.CascadeClassifier(path), cv2.CascadeClassifier(path)
        for img_name in ("astronaut", "coffee@half", "robocup_msl/20190606_r2_cam0_20190606_204236.jpg@half"):
            img = imgs[img_name]
            # grouping is quadratic in the raw windows (here up to 10^5): grouped on a small image only
            for sf, mn in ((1.1, 0), (1.3, 2 if img_name == "coffee@half" and n == 3 else 0)):
                b = cv.detectMultiScale(img, scaleFactor=sf, minNeighbors=mn)
                assert rect_set(ours.detect_multi_scale(img, sf, mn)) == rect_set(b), (name, n, img_name, sf, mn)
                total += len(b)
    assert total > 100


@needs_cv2_cascade
@pytest.mark.parametrize("name", ["lbpcascade_frontalface.xml", "lbpcascade_profileface.xml"])
def test_lbp_trees_equal_opencv(name: str, tmp_path: Path) -> None:
    path = lbp_tree_cascade(cascade(name), tmp_path / "trees.xml", 4)
    ours, cv = an.CascadeClassifier(path), cv2.CascadeClassifier(path)
    assert ours.model.max_nodes_per_tree == 2
    for img in equivalence_images().values():
        assert rect_set(ours.detect_multi_scale(img, 1.1, 0)) == rect_set(cv.detectMultiScale(img, 1.1, 0))


@needs_cv2_cascade
def test_equivalence_sweep_is_not_vacuous() -> None:
    """The sweep above must compare real detections, not only empty lists."""
    ours, cv = classifiers(FACE)
    img = equivalence_images()["astronaut"]
    raw = cv.detectMultiScale(img, 1.1, 0)
    assert len(raw) > 10
    assert rect_set(ours.detect_multi_scale(img, 1.1, 0)) == rect_set(raw)


@needs_cv2_cascade
@pytest.mark.parametrize("name", [FACE, LBP, TREES, "haarcascade_licence_plate_rus_16stages.xml"])
def test_bgr_input_and_min_size_fallback(name: str) -> None:
    ours, cv = classifiers(name)
    bgr = photos()["astronaut"]
    assert rect_set(ours.detect_multi_scale(bgr, 1.1, 2)) == rect_set(cv.detectMultiScale(bgr, 1.1, 2))
    g = to_gray(bgr)
    # no window is as large as min_size: OpenCV falls back to the closest single scale
    for mins, maxs in (((900, 900), (0, 0)), ((60, 60), (60, 60)), ((61, 47), (61, 47))):
        a = ours.detect_multi_scale(g, 1.1, 0, mins, maxs)
        b = cv.detectMultiScale(g, 1.1, 0, minSize=mins, maxSize=maxs)
        assert rect_set(a) == rect_set(b), (mins, maxs)


@needs_cv2_cascade
@pytest.mark.parametrize("shape", [(23, 23), (24, 31), (25, 24), (47, 61), (97, 129)])
def test_small_and_odd_images(shape) -> None:
    rng = np.random.default_rng(shape[0])
    base = to_gray(photos()["astronaut"])
    for name in (FACE, LBP, TREES):
        ours, cv = classifiers(name)
        img = cv2.resize(base, shape[::-1], interpolation=cv2.INTER_AREA)
        noisy = np.clip(img.astype(int) + rng.integers(-20, 21, img.shape), 0, 255).astype(np.uint8)
        for im in (img, noisy):
            assert rect_set(ours.detect_multi_scale(im, 1.05, 0)) == rect_set(cv.detectMultiScale(im, 1.05, 0))


def centre_filter(rects: np.ndarray, mask: np.ndarray) -> np.ndarray:
    keep = [r for r in np.asarray(rects).reshape(-1, 4) if mask[r[1] + r[3] // 2, r[0] + r[2] // 2]]
    return np.asarray(keep, np.int32).reshape(-1, 4)


def blob_mask(shape, fraction: float, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    h, w = shape
    m = np.zeros(shape, np.uint8)
    r = max(2, int(np.sqrt(fraction * h * w / n / np.pi)))
    for _ in range(n):
        cv2.circle(m, (int(rng.integers(0, w)), int(rng.integers(0, h))), r, 255, -1)
    return m


@needs_cv2_cascade
@pytest.mark.parametrize("name", [FACE, LBP, TREES, "haarcascade_russian_plate_number.xml"])
def test_mask_keeps_exactly_the_raw_windows_centred_on_it(name: str) -> None:
    ours, cv = classifiers(name)
    for img_name in ("astronaut", "soccer_posneg/file0DruCB.jpg"):
        g = to_gray(photos()[img_name])
        raw = cv.detectMultiScale(g, 1.1, 0)
        for seed, (frac, n) in enumerate([(0.1, 3), (0.05, 1), (0.3, 12), (0.02, 60)]):
            m = blob_mask(g.shape, frac, n, seed)
            expected = rect_set(centre_filter(raw, m))
            assert rect_set(ours.detect_multi_scale(g, 1.1, 0, mask=m)) == expected, (img_name, seed)
        # grouping the filtered raw windows is the grouped result
        m = blob_mask(g.shape, 0.2, 4, 7)
        ungrouped = ours.detect_multi_scale(g, 1.1, 0, mask=m)
        assert rect_set(ours.detect_multi_scale(g, 1.1, 3, mask=m)) == rect_set(an.group_rectangles(ungrouped, 3))


@needs_cv2_cascade
def test_full_and_empty_masks() -> None:
    ours, cv = classifiers(FACE)
    g = to_gray(photos()["astronaut"])
    full = np.full(g.shape, 1, np.uint8)
    assert rect_set(ours.detect_multi_scale(g, mask=full)) == rect_set(cv.detectMultiScale(g, 1.1, 3))
    empty = np.zeros(g.shape, np.uint8)
    rects, stats = ours.detect_with_stats(g, mask=empty)
    assert len(rects) == 0 and stats["windows"] == 0 and stats["pixels"] == 0


def test_masked_work_falls_with_the_masked_area() -> None:
    ours = an.CascadeClassifier(cascade(FACE))
    g = to_gray(photos()["soccer_posneg/1.jpg"])
    _, full = ours.detect_with_stats(g)
    _, part = ours.detect_with_stats(g, mask=blob_mask(g.shape, 0.1, 3, 1))
    assert part["windows"] < 0.2 * full["windows"]
    assert part["deep_windows"] < 0.2 * full["deep_windows"]
    assert part["pixels"] < 0.5 * full["pixels"]


def dot_mask(shape, n: int, seed: int, spacing: int = 8) -> np.ndarray:
    """``n`` single pixels at distinct points of a ``spacing`` grid: as many parts as a capped
    candidate band of a large frame (with spacing >= 8, no two touch on the engine's 4-pixel cells)."""
    rng = np.random.default_rng(seed)
    h, w = shape
    gw = w // spacing
    m = np.zeros(shape, np.uint8)
    points = rng.choice((h // spacing) * gw, size=n, replace=False)
    m[(points // gw) * spacing, (points % gw) * spacing] = 255
    return m


@needs_cv2_cascade
@pytest.mark.parametrize("n", [33, 120, 256, 257, 600])
def test_scattered_parts_keep_exactly_the_raw_windows_centred_on_them(n: int) -> None:
    # masks of more than 32 parts used to be scanned as one box; up to 256 parts each part is its own
    # region (boxes merged where their windows meet), above that one box again: the same windows
    ours, cv = classifiers(FACE)
    g = cv2.resize(to_gray(photos()["soccer_posneg/file0DruCB.jpg"]), (960, 540), interpolation=cv2.INTER_AREA)
    raw = cv.detectMultiScale(g, 1.2, 0)
    m = cv2.dilate(dot_mask(g.shape, n, n, spacing=16), np.ones((3, 3), np.uint8))  # still n parts
    m |= blob_mask(g.shape, 0.02, 2, n)  # and a few windows that are faces' raw hits
    assert rect_set(ours.detect_multi_scale(g, 1.2, 0, mask=m)) == rect_set(centre_filter(raw, m))


def test_scattered_parts_cost_their_own_pixels() -> None:
    # 64 dots over a 1280x720 frame: their regions' pixels, not the whole frame's at every level
    ours = an.CascadeClassifier(cascade(FACE))
    g = cv2.resize(to_gray(photos()["soccer_posneg/1.jpg"]), (1280, 720), interpolation=cv2.INTER_AREA)
    _, full = ours.detect_with_stats(g, 1.2, 0)
    _, dots = ours.detect_with_stats(g, 1.2, 0, mask=dot_mask(g.shape, 64, 5))
    assert dots["pixels"] < 0.4 * full["pixels"]  # 0.20; as one box around them (before 2026-12-23) 0.9995


def at_each_simd_level(ours: an.CascadeClassifier, g: np.ndarray) -> list:
    """Detections (whole image, then under a blob mask) and the integral's sum, scalar then best level."""
    m = blob_mask(g.shape, 0.2, 3, 3)
    best = an.simd_level()
    results = []
    try:
        for level in ("scalar", best):
            an.set_simd_level(level)
            results.append((rect_set(ours.detect_multi_scale(g, 1.1, 0)), rect_set(ours.detect_multi_scale(g, 1.1, 0, mask=m)),
                            an.integral(g)[0].sum()))
    finally:
        an.set_simd_level(best)
    return results


@pytest.mark.parametrize("name", [FACE, LBP, TREES])
def test_scalar_and_vector_kernels_agree(name: str) -> None:
    results = at_each_simd_level(an.CascadeClassifier(cascade(name)), to_gray(photos()["astronaut"]))
    assert results[0] == results[1]
    assert len(results[0][0]) > 0


@pytest.mark.parametrize("name", [FACE, LBP])
def test_stage_sums_exact_where_float_rounding_decides(name: str, tmp_path: Path) -> None:
    """The vector kernels sum a stump stage's leaves in float and fall back to double near the
    threshold: on a stage whose float sum fails every window that its double sum passes, every
    window passes at every SIMD level (a kernel that trusted the float sum would find nothing)."""
    ours = an.CascadeClassifier(rounding_cascade(cascade(name), tmp_path / "rounding.xml"))
    g = scaled(to_gray(photos()["astronaut"]), 256)
    results = at_each_simd_level(ours, g)
    assert results[0] == results[1]
    passed = len(results[0][0])
    assert passed > 1000  # the variance rule (HAAR) rejects only flat windows
    if HAS_CV2_CASCADE:
        assert results[0][0] == rect_set(cv2.CascadeClassifier(str(tmp_path / "rounding.xml")).detectMultiScale(g, 1.1, 0))


def reweighted_cascade(src: str, dst: Path, nstages: int, scale: float) -> str:
    """``src`` cut after ``nstages`` stages, every rectangle weight times ``scale``."""
    import xml.etree.ElementTree as ET

    tree = ET.parse(truncate_cascade(src, dst, nstages))
    for rect in tree.getroot().iter("rects"):
        for r in rect:
            v = r.text.split()
            r.text = " ".join(v[:4] + [repr(float(v[4]) * scale)])
    tree.write(dst, xml_declaration=True, encoding="utf-8")
    return str(dst)


@pytest.mark.parametrize("scale", [1.0, 0.5, -1.0, 5.0])
def test_features_summed_in_int32_equal_the_float_rule(scale: float, tmp_path: Path) -> None:
    """The vector kernels compute a stump's Haar feature in int32 where its weights are integers and
    no weighted sum reaches 2^24 (cascade_kernels.hpp, IntStump). The bundled `msl` cascade's
    BASIC features (x2/y2, x3/y3, x4/y4, x2_y2) take that path as they are; weights times 0.5 (not
    integers), times -1 (x2_y2 then matches no shape) and times 5 (integers past the shapes'
    coefficients) each send some or all of them down the float path. Every variant, cut after three
    stages so that thousands of windows reach the later stumps, gives the scalar kernel's windows at
    the best SIMD level and, where cv2 has a CascadeClassifier, OpenCV's."""
    src = str(Path(an.__file__).parent / "models" / "msl" / "cascade.xml")
    path = reweighted_cascade(src, tmp_path / "w.xml", 3, scale)
    ours = an.CascadeClassifier(path)
    g = scaled(to_gray(photos()["robocup_msl/20190606_r2_cam0_20190606_204236.jpg"]), 400)
    results = at_each_simd_level(ours, g)
    assert results[0] == results[1]
    assert len(results[0][0]) > 200
    if HAS_CV2_CASCADE:
        assert results[0][0] == rect_set(cv2.CascadeClassifier(path).detectMultiScale(g, 1.1, 0))


@pytest.mark.parametrize("nodes", [3, 7, 8, 12, 32, 33])
def test_deep_haar_trees(nodes: int, tmp_path: Path) -> None:
    """Trees of every size class of the vector walk (leaves permuted below 8 nodes, gathered from 8,
    scalar above 32) give the scalar kernel's detections, and OpenCV's where it has a cascade engine."""
    path = haar_chain_cascade(cascade(FACE), tmp_path / "chain.xml", nodes)
    ours = an.CascadeClassifier(path)
    assert ours.model.max_nodes_per_tree == nodes
    g = to_gray(photos()["astronaut"])
    results = at_each_simd_level(ours, g)
    assert results[0] == results[1]
    assert len(results[0][0]) > 0
    if HAS_CV2_CASCADE:
        assert results[0][0] == rect_set(cv2.CascadeClassifier(path).detectMultiScale(g, 1.1, 0))


@pytest.mark.parametrize("name", [FACE, LBP])
def test_results_do_not_depend_on_threads(name: str) -> None:
    ours = an.CascadeClassifier(cascade(name))
    g = to_gray(photos()["astronaut"])
    one = rect_set(ours.detect_multi_scale(g, 1.1, 0, num_threads=1))
    assert len(one) > 0
    for n in (2, 4):
        assert rect_set(ours.detect_multi_scale(g, 1.1, 0, num_threads=n)) == one
    grouped = ours.detect_multi_scale(g, 1.1, 3)
    for n in (2, 4):
        np.testing.assert_array_equal(ours.detect_multi_scale(g, 1.1, 3, num_threads=n), grouped)


def test_one_classifier_shared_by_eight_threads() -> None:
    ours = an.CascadeClassifier(cascade(FACE))
    imgs = [to_gray(photos()[k]) for k in ("astronaut", "coffee", "soccer_posneg/file0DruCB.jpg", "camera")]
    expected = [ours.detect_multi_scale(im, 1.1, 3) for im in imgs]
    errors: List[str] = []

    def work(k: int) -> None:
        for j in range(6):
            i = (k + j) % len(imgs)
            got = ours.detect_multi_scale(imgs[i], 1.1, 3)
            if not np.array_equal(got, expected[i]):
                errors.append(f"thread {k}, image {i}")

    threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors


def test_strided_and_read_only_inputs() -> None:
    ours = an.CascadeClassifier(cascade(LBP))
    bgr = photos()["astronaut"]
    view = bgr[::2, 1::2]          # column-strided: copied by the wrapper
    crop = bgr[40:400, 30:470]     # row-strided: used in place
    ro = np.array(bgr)
    ro.flags.writeable = False
    for im in (view, crop, ro, to_gray(bgr)[::-1], to_gray(bgr)[10:300, 7:301]):
        assert rect_set(ours.detect_multi_scale(im, 1.1, 0)) == rect_set(ours.detect_multi_scale(np.ascontiguousarray(im), 1.1, 0))


# --- native == reference, every feature kind, on small images -----------------------------------

REF_CASES = [
    FACE,                                   # upright Haar stumps
    "haarcascade_russian_plate_number.xml", # tilted features
    TREES,                                  # deeper trees + tilted
    "haarcascade_frontalface_alt2.xml",     # two-node trees
    LBP,
    "lbpcascade_frontalface.xml",
    "haarcascade_licence_plate_rus_16stages.xml",  # old haartraining layout
]


@pytest.mark.parametrize("name", REF_CASES)
def test_native_equals_reference(name: str) -> None:
    ours = an.CascadeClassifier(cascade(name))
    theirs = ref.CascadeClassifier(cascade(name))
    assert (ours.window_size, ours.feature_type, ours.num_stages) == (theirs.window_size, theirs.feature_type, theirs.num_stages)
    rng = np.random.default_rng(5)
    base = to_gray(photos()["astronaut"])
    for width in (96, 131):
        img = scaled(base, width)
        m = blob_mask(img.shape, 0.3, 2, width)
        for mn in (0, 3):
            for mask in (None, m):
                a = ours.detect_multi_scale(img, 1.1, mn, mask=mask)
                b = theirs.detect_multi_scale(img, 1.1, mn, mask=mask)
                assert rect_set(a) == rect_set(b), (name, width, mn, mask is None)
    noise = rng.integers(0, 256, (60, 83), dtype=np.uint8)
    assert rect_set(ours.detect_multi_scale(noise, 1.07, 0)) == rect_set(theirs.detect_multi_scale(noise, 1.07, 0))


# --- the old haartraining layout ----------------------------------------------------------------

def write_old_layout(model: an.CascadeModel, path: Path) -> None:
    """Write a HAAR model in the old (haartraining) layout, trees and tilted features included."""
    f32 = lambda v: repr(float(np.float32(v)))  # noqa: E731 - round-trips the float32 value
    W, H = model.window_size
    out = ['<?xml version="1.0"?>', "<opencv_storage>", '<converted type_id="opencv-haar-classifier">', f"<size>{W} {H}</size>", "<stages>"]
    tree = node = leaf = 0
    for s in range(model.num_stages):
        out.append("<_><trees>")
        for _ in range(int(model.stage_tree_counts[s])):
            n = int(model.tree_node_counts[tree])
            out.append("<_>")
            for k in range(n):
                i = node + k
                fi = int(model.node_feature[i])
                rects = "".join(
                    f"<_>{' '.join(str(int(v)) for v in model.rects[fi, r])} {f32(model.weights[fi, r])}</_>"
                    for r in range(3) if model.weights[fi, r] != 0
                )
                out.append(f"<_><feature><rects>{rects}</rects><tilted>{int(model.tilted[fi])}</tilted></feature>")
                out.append(f"<threshold>{f32(model.node_threshold[i])}</threshold>")
                for side, child in (("left", int(model.node_left[i])), ("right", int(model.node_right[i]))):
                    if child > 0:
                        out.append(f"<{side}_node>{child}</{side}_node>")
                    else:
                        out.append(f"<{side}_val>{f32(model.leaf_values[leaf - child])}</{side}_val>")
                out.append("</_>")
            out.append("</_>")
            node += n
            leaf += n + 1
            tree += 1
        out.append(f"</trees><stage_threshold>{f32(model.stage_thresholds[s])}</stage_threshold><parent>{s - 1}</parent><next>-1</next></_>")
    out.append("</stages></converted></opencv_storage>")
    path.write_text("\n".join(out))


@needs_cv2_cascade
@pytest.mark.parametrize("name", ["haarcascade_lefteye_2splits.xml", "haarcascade_russian_plate_number.xml", "haarcascade_frontalface_alt2.xml"])
def test_old_layout_with_trees_and_tilted_features(name: str, tmp_path: Path) -> None:
    new = an.CascadeClassifier(cascade(name))
    old_path = tmp_path / "old.xml"
    write_old_layout(new.model, old_path)
    old = an.CascadeClassifier(old_path)
    assert old.model.old_format and (old.window_size, old.num_stages) == (new.window_size, new.num_stages)
    cv_old = cv2.CascadeClassifier(str(old_path))
    assert not cv_old.empty()
    for img_name in ("astronaut", "robocup_msl/20190606_r2_cam0_20190606_204236.jpg"):
        g = to_gray(photos()[img_name])
        for mn in (0, 3):
            a = old.detect_multi_scale(g, 1.1, mn)
            assert rect_set(a) == rect_set(cv_old.detectMultiScale(g, 1.1, mn))
            assert rect_set(a) == rect_set(new.detect_multi_scale(g, 1.1, mn))


def test_properties() -> None:
    c = an.CascadeClassifier(cascade(FACE))
    assert (c.window_size, c.feature_type, c.num_stages) == ((24, 24), "HAAR", 25)
    lbp = an.CascadeClassifier(cascade(LBP))
    assert (lbp.window_size, lbp.feature_type, lbp.num_stages) == ((45, 45), "LBP", 19)
    assert "LBP" in repr(lbp)


def test_scale_factor_too_close_to_one_is_refused() -> None:
    c = an.CascadeClassifier(cascade(FACE))
    g = to_gray(photos()["astronaut"])
    with pytest.raises(ValueError, match="scale_factor"):
        c.detect_multi_scale(g, scale_factor=1.0000001)
    assert c.detect_multi_scale(g, scale_factor=1.001, min_size=(400, 400)).shape[1] == 4


@pytest.mark.parametrize("seed", range(6))
def test_detect_in_regions_equals_filtered_raw_windows(seed: int, tmp_path) -> None:
    """Sized regions (the pipeline's per-blob crops): exactly the unmasked raw windows that lie inside
    an admitting region's box, overlapping and frame-edge boxes included."""
    from ahcc_native import _core

    rng = np.random.default_rng(seed)
    img = to_gray(photos()["astronaut"])
    # one or two stages: raw windows nearly everywhere, so every box edge and merge is exercised
    src = cascade(TREES if seed % 2 else FACE)
    clf = an.CascadeClassifier(truncate_cascade(src, tmp_path / "cut.xml", 1 + seed % 2))
    H, W = img.shape
    raw = clf.detect_multi_scale(img, 1.1, 0)
    regs = []
    for _ in range(int(rng.integers(3, 8))):  # boxes around raw windows (some cut them), some overlapping
        ax, ay, aw, ah = (int(v) for v in raw[int(rng.integers(len(raw)))])
        x0, y0 = max(0, ax - int(rng.integers(-5, 40))), max(0, ay - int(rng.integers(-5, 40)))
        x1, y1 = min(W, ax + aw + int(rng.integers(-10, 40))), min(H, ay + ah + int(rng.integers(-10, 40)))
        lo = int(aw * rng.uniform(0.6, 1.0))
        regs.append((x0, y0, max(x1 - x0, 0), max(y1 - y0, 0), lo, lo, int(aw * rng.uniform(1.0, 1.6)), 0))
    regs.append((W - 90, H - 90, 90, 90, 24, 24, 0, 0))  # touching the frame's corner, no upper limit
    r = np.asarray(regs, np.int32)
    r[:, 7] = r[:, 6]
    keep = np.zeros(len(raw), bool)
    for x, y, w, h, lw, lh, hw, hh in r.tolist():
        keep |= ((raw[:, 0] >= x) & (raw[:, 1] >= y) & (raw[:, 0] + raw[:, 2] <= x + w) & (raw[:, 1] + raw[:, 3] <= y + h)
                 & (raw[:, 2] >= lw) & (raw[:, 3] >= lh) & ((hw == 0) | (raw[:, 2] <= hw)) & ((hh == 0) | (raw[:, 3] <= hh)))
    want = raw[keep]
    assert len(want) >= 5, "the regions should hold windows"
    for threads in (1, 2):
        got = clf._impl.detect_in_regions(img, 1.1, 0, 0, 0, 0, 0, r, threads)
        assert rect_set(got) == rect_set(want)
