"""The frame's border (``Detector(border=...)``, a bundle's ``pipeline.border``): balls cut by the frame's
edge, the samples made for them (``samples.is_cut``, ``whole_ball``) and the fit's rule (``fit._border``).

Data: the bundled sample frames; synthetic boxes and grey images."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.data.datasets import Item
from ahcc_native.pipeline.bundle import BundleError, load_bundle
from ahcc_native.pipeline.detector import DebugInfo, Detection, _unpad
from ahcc_native.pipeline.registry import model_info
from ahcc_native.reference.pipeline import Detector as ReferenceDetector
from ahcc_native.cli.main import main
from ahcc_native.train.fit import FitOptions, _border
from ahcc_native.train.samples import Augment, is_cut, make_samples, whole_ball
from support import SAMPLES

MSL_FRAME = SAMPLES / "robocup_msl" / "20190606_r2_cam0_20190606_204236.jpg"
#: every detection, so that the comparisons below compare many windows
LOOSE = dict(min_score=-1.0, max_balls=0)


def _rows(dets: list) -> list:
    return [(d.x, d.y, d.w, d.h, d.cx, d.cy, d.r, d.score) for d in dets]


@pytest.mark.parametrize("model, frame", [("msl", MSL_FRAME), ("white", SAMPLES / "soccer_posneg" / "file0DruCB.jpg")])
def test_a_border_is_the_pipeline_on_the_padded_frame_clipped_back(model: str, frame: Path) -> None:
    """Detector(border=P) = the detector on the frame inside P black pixels, boxes shifted and clipped."""
    img = cv2.imread(str(frame))
    P = 48
    H, W = img.shape[:2]
    padded = cv2.copyMakeBorder(img, P, P, P, P, cv2.BORDER_CONSTANT, value=(0, 0, 0))
    plain = an.Detector(model=model, border=0, **LOOSE)
    # the ball profile is chosen on the frame itself, and the analysis scale by its size
    want = []
    for d in plain._run(padded, plain.ball_profile(img), False, 1):
        x0, y0, x1, y1 = max(d.x - P, 0), max(d.y - P, 0), min(d.x + d.w - P, W), min(d.y + d.h - P, H)
        if x1 > x0 and y1 > y0:
            want.append((x0, y0, x1 - x0, y1 - y0, d.cx - P, d.cy - P, d.r, d.score))
    got = an.Detector(model=model, border=P, **LOOSE).detect(img)
    assert len(want) > 0
    assert _rows(got) == want
    for d in got:
        assert 0 <= d.x and 0 <= d.y and d.x + d.w <= W and d.y + d.h <= H


def test_the_reference_pipeline_gives_the_same_balls_with_a_border() -> None:
    img = cv2.imread(str(MSL_FRAME))
    native = an.Detector(model="msl", border=48, **LOOSE)
    ref = ReferenceDetector(model="msl", border=48, **LOOSE)
    got, info = native.detect(img, debug=True)
    assert len(got) > 0
    assert _rows(got) == _rows(ref.detect(img))
    # the debug masks and windows are in the frame's coordinates
    assert info.roi.shape == img.shape[:2] and info.candidates.shape == img.shape[:2]
    assert all(m.shape == img.shape[:2] for _, _, _, m in info.bands)
    assert len(info.features) == len(got)


def test_a_ball_cut_by_the_edge_is_scanned_past_the_edge() -> None:
    """A ball at the bottom edge: without a border every window lies inside the frame; with one the
    cascade's windows may reach past the edge, and their boxes come back clipped to the frame."""
    img = cv2.imread(str(MSL_FRAME))
    H, W = img.shape[:2]
    cut = img[: H // 2 + 40]  # half of the frame, its lower edge through the robots and balls
    _, plain = an.Detector(model="msl", border=0, **LOOSE).detect(cut, debug=True)
    _, padded = an.Detector(model="msl", border=48, **LOOSE).detect(cut, debug=True)
    h = cut.shape[0]
    raw0, raw1 = np.asarray(plain.raw_windows).reshape(-1, 4), np.asarray(padded.raw_windows).reshape(-1, 4)
    assert (raw0[:, 1] + raw0[:, 3] <= h).all() and (raw0[:, 1] >= 0).all()
    past = (raw1[:, 1] + raw1[:, 3] > h) | (raw1[:, 0] < 0) | (raw1[:, 1] < 0) | (raw1[:, 0] + raw1[:, 2] > W)
    assert past.any(), "no window reached past the frame's edge"


def test_unpad_clips_at_every_edge_and_drops_boxes_outside() -> None:
    """``_unpad``, the step back from the padded frame: windows (padded coordinates) past each edge are
    clipped to the 100x80 frame, one wholly in the border is dropped with its features, circles shift."""
    P, W, H = 10, 100, 80
    dets = [Detection(2, 30, 20, 20, 12.0, 40.0, 10.0, 0.9),     # past the left edge
            Detection(95, 30, 20, 20, 105.0, 40.0, 10.0, 0.8),   # past the right edge
            Detection(40, 3, 20, 20, 50.0, 13.0, 10.0, 0.7),     # past the top edge
            Detection(40, 80, 20, 20, 50.0, 90.0, 10.0, 0.6),    # past the bottom edge
            Detection(0, 0, 8, 8, 4.0, 4.0, 4.0, 0.5),           # wholly in the border
            Detection(40, 40, 20, 20, 50.0, 50.0, 10.0, 0.4)]    # inside
    got = _unpad(dets, P, H, W, False)
    assert [(d.x, d.y, d.w, d.h) for d in got] == [(0, 20, 12, 20), (85, 20, 15, 20), (30, 0, 20, 13),
                                                    (30, 70, 20, 10), (30, 30, 20, 20)]
    assert [(d.cx, d.cy, d.r, d.score) for d in got] == [(2.0, 30.0, 10.0, 0.9), (95.0, 30.0, 10.0, 0.8),
                                                          (40.0, 3.0, 10.0, 0.7), (40.0, 80.0, 10.0, 0.6),
                                                          (40.0, 40.0, 10.0, 0.4)]
    full = np.zeros((H + 2 * P, W + 2 * P), np.uint8)
    full[P:P + H, P:P + W] = 255
    feats = np.arange(60, dtype=np.float64).reshape(6, 10)
    raw = np.array([[2, 30, 20, 20]], np.int32)
    info = DebugInfo(an.PROFILES["indoor"], full, full, full, full, raw, raw, raw, [(24, 48, 2, full)], feats)
    got2, out = _unpad((dets, info), P, H, W, True)
    assert got2 == got and out.roi.shape == (H, W) and (out.roi == 255).all()
    assert out.bands[0][3].shape == (H, W) and out.raw_windows.tolist() == [[-8, 20, 20, 20]]
    assert np.array_equal(out.features, feats[[0, 1, 2, 3, 5]])


def test_border_is_checked() -> None:
    for bad in (-1, 513):
        with pytest.raises(ValueError, match="border"):
            an.Detector(model="msl", border=bad)
    with pytest.raises(TypeError, match="border"):
        an.Detector(model="msl", border=1.5)  # type: ignore[arg-type]


def test_a_bundle_with_a_bad_border_names_the_key(tmp_path: Path) -> None:
    src = model_info("msl").bundle
    dst = tmp_path / "m"
    shutil.copytree(src, dst)
    doc = json.loads((dst / "model.json").read_text())
    doc["pipeline"]["border"] = 600
    (dst / "model.json").write_text(json.dumps(doc))
    with pytest.raises(BundleError, match="pipeline.border"):
        load_bundle(dst)
    doc["pipeline"]["border"] = 16
    (dst / "model.json").write_text(json.dumps(doc))
    assert an.Detector(model=str(dst)).border == 16


@pytest.mark.parametrize("box, cut", [
    ((0, 100, 30, 80), True),      # the left edge
    ((570, 100, 30, 80), True),    # the right edge (x + w = 600)
    ((200, 0, 80, 30), True),      # the top edge
    ((200, 370, 80, 30), True),    # the bottom edge (y + h = 400)
    ((0, 100, 75, 80), False),     # touches the edge but is nearly square: a whole ball there
    ((100, 100, 30, 80), False),   # long but inside the frame
    ((0, 100, 600, 30), False),    # wide, but no edge cuts it across its short side
])
def test_is_cut(box: tuple, cut: bool) -> None:
    assert is_cut(box, 600, 400) is cut


def test_whole_ball_is_the_square_on_the_far_side_of_the_cut() -> None:
    W, H = 600, 400
    assert whole_ball((0, 100, 30, 80), W, H) == (-50, 100, 80, 80)
    assert whole_ball((570, 100, 30, 80), W, H) == (570, 100, 80, 80)
    assert whole_ball((200, 0, 80, 30), W, H) == (200, -50, 80, 80)
    assert whole_ball((200, 370, 80, 30), W, H) == (200, 370, 80, 80)
    # reach limits how far past the edge the square goes; it stays centred on the box along the edge
    assert whole_ball((200, 370, 80, 30), W, H, reach=20) == (215, 370, 50, 50)
    assert whole_ball((100, 100, 30, 80), W, H) == (100, 100, 30, 80)


def test_samples_of_a_cut_ball_show_the_border_black(tmp_path: Path) -> None:
    """With a border, a ball cut by the bottom edge gives a sample whose lower part is the black
    border, as the detector scans it; without one the crop mirrors the ball (a ball that is not there)."""
    img = np.full((100, 160), 90, np.uint8)
    cv2.circle(img, (80, 100), 30, 230, -1)  # a bright ball whose lower half is outside the frame
    p = tmp_path / "f.png"
    cv2.imwrite(str(p), img)
    items = [Item(p, np.array([[50, 70, 60, 30]], np.int32))]
    with_border = make_samples(items, (24, 24), augment=Augment.none(), border=48)[0]
    mirrored = make_samples(items, (24, 24), augment=Augment.none())[0]
    assert with_border[6:12].mean() > 150         # the ball's upper half
    assert with_border[13:].max() == 0            # the border below the frame's edge
    assert mirrored[14:].mean() > 150             # the mirrored ball instead
    with pytest.raises(ValueError, match="border"):
        make_samples(items, (24, 24), border=-1)


def test_the_fit_gives_a_border_when_cut_balls_are_common(tmp_path: Path) -> None:
    img = np.zeros((400, 600, 3), np.uint8)
    p = tmp_path / "f.png"
    cv2.imwrite(str(p), img)
    whole = [Item(p, np.array([[100, 100, 40, 40]], np.int32)) for _ in range(49)]
    cut = [Item(p, np.array([[200, 370, 80, 30]], np.int32))]
    assert _border(whole, 24)[0] == 0
    assert _border(whole + cut, 24)[0] == 0          # 2 % of the balls: not common
    border, fig = _border(whole + cut * 2, 24)       # 4 %
    assert border == 48 and fig["cut_balls"] == 2 and fig["balls"] == 51


@pytest.mark.parametrize("bad", [-1, 513, "some", 1.5, True])
def test_the_fit_checks_its_border_option(bad: object) -> None:
    with pytest.raises(ValueError, match="border"):
        FitOptions(border=bad).check()  # type: ignore[arg-type]
    FitOptions(border="auto").check()
    FitOptions(border=48).check()


def test_the_cli_refuses_a_bad_border(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as e:
        main(["fit", str(tmp_path), "--out", str(tmp_path / "m"), "--border", "wide"])
    assert e.value.code == 2 and "expected auto or a number of pixels" in capsys.readouterr().err
