"""Synthetic scenes: labels agree with the pixels, seeded runs reproduce, bad arguments are refused."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from ahcc_native.data import datasets as ds
from ahcc_native.data import synth
from ahcc_native.cli.main import main


def _hsv_fraction(img: np.ndarray, box: np.ndarray, lo: tuple, hi: tuple) -> float:
    x, y, w, h = (int(v) for v in box)
    # the inscribed square of the ball's disc: ball pixels only (unless occluded)
    m = int(round(w * 0.2))
    patch = img[y + m:y + h - m, x + m:x + w - m]
    hsv = cv2.cvtColor(patch, cv2.COLOR_BGR2HSV)
    return float((cv2.inRange(hsv, np.array(lo), np.array(hi)) > 0).mean())


def test_generate_reads_back_as_yolo(tmp_path: Path) -> None:
    out = synth.generate(tmp_path / "o", 12, "orange", seed=3)
    d = ds.load(out)
    assert d.kind == "yolo" and len(d.items) == 12
    assert (out / "classes.txt").read_text() == "ball\n"
    n_balls = sum(len(it.boxes) for it in d.items)
    assert n_balls >= 8
    orange_like = []
    for it in d.items:
        img = ds.read_image(it.path)
        assert img.shape == (480, 640, 3)
        for b in it.boxes:
            x, y, w, h = b.tolist()
            assert x >= 0 and y >= 0 and x + w <= 640 and y + h <= 480 and w >= 3 and h >= 3
            if w >= 16 and x > 0 and y > 0 and x + w < 640 and y + h < 480:
                # the paper's wide orange range, S and V loosened for shading
                orange_like.append(_hsv_fraction(img, b, (0, 80, 40), (40, 255, 255)))
    assert orange_like and np.median(orange_like) > 0.6


def test_white_balls_have_black_patches(tmp_path: Path) -> None:
    out = synth.generate(tmp_path / "w", 10, "white", seed=5, negatives=0.0)
    dark, bright = [], []
    for it in ds.load(out).items:
        assert len(it.boxes) >= 1
        img = ds.read_image(it.path, grey=True)
        for x, y, w, h in it.boxes.tolist():
            if w < 24 or x == 0 or y == 0 or x + w >= 640 or y + h >= 480:
                continue
            m = w // 4
            patch = img[y + m:y + h - m, x + m:x + w - m]
            dark.append(float((patch < 70).mean()))
            bright.append(float((patch > 150).mean()))
    assert dark and np.median(dark) > 0.05 and np.median(bright) > 0.3


def test_reproducible_and_seed_dependent(tmp_path: Path) -> None:
    a = synth.generate(tmp_path / "a", 3, "white", seed=11)
    b = synth.generate(tmp_path / "b", 3, "white", seed=11)
    c = synth.generate(tmp_path / "c", 3, "white", seed=12)
    for name in sorted(p.name for p in (a / "images").iterdir()):
        assert (a / "images" / name).read_bytes() == (b / "images" / name).read_bytes()
        lab = name.replace(".jpg", ".txt")
        assert (a / "labels" / lab).read_text() == (b / "labels" / lab).read_text()
    ia = ds.read_image(sorted((a / "images").iterdir())[0])
    ic = ds.read_image(sorted((c / "images").iterdir())[0])
    assert np.abs(ia.astype(int) - ic.astype(int)).mean() > 5
    # scene i does not depend on n
    d = synth.generate(tmp_path / "d", 1, "white", seed=11)
    first = sorted((a / "images").iterdir())[0].name
    assert (d / "images" / first).read_bytes() == (a / "images" / first).read_bytes()


def test_negatives_and_distractors(tmp_path: Path) -> None:
    rng = np.random.default_rng(0)
    img, boxes = synth.render_scene(rng, "orange", negative=True, background="clutter")
    assert boxes == [] and img.dtype == np.uint8 and img.shape == (480, 640, 3)
    out = synth.generate(tmp_path / "n", 6, "orange", seed=1, negatives=1.0)
    assert all(len(it.boxes) == 0 and it.label is False for it in ds.load(out).items)
    # a field scene is mostly green turf
    img, _ = synth.render_scene(np.random.default_rng(4), "white", background="field")
    hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
    assert (cv2.inRange(hsv, np.array((35, 50, 40)), np.array((85, 255, 255))) > 0).mean() > 0.4


def test_scale_changes(tmp_path: Path) -> None:
    sizes = []
    for i in range(30):
        _, boxes = synth.render_scene(np.random.default_rng([7, i]), "orange", (320, 240), max_r=50)
        sizes += [max(w, h) for _, _, w, h in boxes]
    assert min(sizes) < 20 and max(sizes) > 40


def test_bad_arguments(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="ball must be one of orange, white"):
        synth.generate(tmp_path, 1, "blue")
    with pytest.raises(ValueError, match="n must be >= 1"):
        synth.generate(tmp_path, 0)
    with pytest.raises(TypeError, match="n must be an int"):
        synth.generate(tmp_path, 1.5)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="negatives must be in"):
        synth.generate(tmp_path, 1, negatives=2.0)
    with pytest.raises(ValueError, match="background must be"):
        synth.render_scene(np.random.default_rng(0), background="beach")
    with pytest.raises(ValueError, match="size must be at least"):
        synth.render_scene(np.random.default_rng(0), size=(10, 10))


def test_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["synth", "--out", str(tmp_path / "s"), "--n", "2", "--ball", "white", "--seed", "4"]) == 0
    assert "2 white-ball scenes" in capsys.readouterr().out
    assert len(list((tmp_path / "s" / "images").iterdir())) == 2
    assert main(["synth", "--out", str(tmp_path / "s"), "--n", "0"]) == 2
    assert "n must be >= 1" in capsys.readouterr().err


def _mask_box(mask: np.ndarray) -> tuple:
    ys, xs = np.nonzero(mask)
    return (int(xs.min()), int(ys.min()), int(xs.max()) + 1 - int(xs.min()), int(ys.max()) + 1 - int(ys.min()))


def _real_frame(seed: int) -> synth.Backdrop:
    """A stand-in for a real frame: a rendered field scene with one ball, as a backdrop."""
    img, boxes = synth.render_scene(np.random.default_rng([seed, 99]), "white", background="field", max_balls=1)
    return synth.Backdrop(img, tuple(boxes))


@pytest.mark.parametrize("pattern", synth.PATTERNS)
@pytest.mark.parametrize("layout", ["field", "clutter", "real"])
def test_labels_are_the_rendered_balls(pattern: str, layout: str) -> None:
    """Every layout option: each label's edges are those of its ball's rendered disc (to 2 px: a blur moves the half-alpha contour), balls a
    backdrop already shows stay first, and the patterns differ in the pixels they give the ball."""
    rendered = 0
    for i in range(8):
        rng = np.random.default_rng([31, i])
        backdrop = _real_frame(i) if layout == "real" else None
        img, boxes, masks = synth.render_scene(rng, "white", background=None if backdrop else layout, pattern=pattern,
                                               backdrop=backdrop, max_balls=3, with_masks=True)
        kept = list(backdrop.boxes) if backdrop else []
        assert boxes[:len(kept)] == kept and len(boxes) == len(kept) + len(masks)
        for box, mask in zip(boxes[len(kept):], masks):
            got = _mask_box(mask)
            edges = (box[0], box[1], box[0] + box[2], box[1] + box[3])
            mask_edges = (got[0], got[1], got[0] + got[2], got[1] + got[3])
            assert all(abs(a - b) <= 2 for a, b in zip(edges, mask_edges)), (box, got)
            assert all(not (box[0] < kx + kw and kx < box[0] + box[2] and box[1] < ky + kh and ky < box[1] + box[3])
                       for kx, ky, kw, kh in kept), "a new ball covers a ball the backdrop shows"
            rendered += 1
    assert rendered >= 8


def test_patterns_dress_the_ball_differently() -> None:
    def ball(pattern: str, seed: int) -> np.ndarray:
        rng = np.random.default_rng(seed)
        patch, alpha = synth._sphere(rng, 40.0, (240.0, 240.0, 240.0), True, np.array([0.0, 0.0, 1.0]), pattern)
        return patch[alpha > 0.99]

    for seed in range(3):
        plain, pent, modern, col = (ball(p, seed) for p in ("plain", "pentagons", "modern", "coloured"))
        assert (plain.max(axis=1) < 50).mean() < 0.01  # nothing dark on a plain ball
        assert 0.05 < (pent.max(axis=1) < 50).mean() < 0.5  # black pentagons
        assert (modern.max(axis=1) < 50).mean() > 0.03  # dark patches and bands
        sat = col.max(axis=1) - col.min(axis=1)
        assert (sat > 60).mean() > 0.05 > ((pent.max(axis=1) - pent.min(axis=1)) > 60).mean()  # coloured patches


def test_backgrounds_render_into_real_frames_and_keep_their_balls(tmp_path: Path) -> None:
    real = synth.generate(tmp_path / "real", 10, "white", seed=2, negatives=0.3)
    frames = synth.backdrops([real], "train")
    assert len(frames) == 8  # the held-out rule leaves out 2 of 10
    out = synth.generate(tmp_path / "s", 16, "white", seed=4, patterns=("modern", "plain"), backgrounds=frames,
                         real_share=1.0)
    d = ds.load(out)
    assert len(d.items) == 16 and sum(len(it.boxes) for it in d.items) > 16
    # the defaults draw the same scenes as before backgrounds and patterns existed
    a = synth.generate(tmp_path / "a", 2, "white", seed=4)
    b = synth.generate(tmp_path / "b", 2, "white", seed=4, patterns=("pentagons",), backgrounds=(), real_share=0.3)
    for name in sorted(p.name for p in (a / "images").iterdir()):
        assert (a / "images" / name).read_bytes() == (b / "images" / name).read_bytes()
    # a crop of a real frame keeps a ball only when at least half of it is inside, clipped to the frame
    img = np.full((300, 400, 3), 90, np.uint8)
    bd = synth._crop_backdrop(np.random.default_rng(0), img, np.array([[-10, 100, 40, 40], [150, 120, 30, 30]]), (640, 480))
    assert bd.image.shape == (480, 640, 3)
    for x, y, w, h in bd.boxes:
        assert x >= 0 and y >= 0 and x + w <= 640 and y + h <= 480 and w > 20 and h > 20
    # clear of balls: no ball in any crop, and None where the ball fills every possible crop
    balls = np.array([[0, 0, 30, 30]])
    crops = [synth._crop_backdrop(np.random.default_rng(k), img, balls, (640, 480), keep_balls=False) for k in range(20)]
    assert any(c is not None for c in crops) and all(c.boxes == () for c in crops if c is not None)
    assert synth._crop_backdrop(np.random.default_rng(0), img, np.array([[0, 0, 400, 300]]), (640, 480), False) is None
    clear = synth.generate(tmp_path / "clear", 8, "white", seed=4, backgrounds=frames, real_share=1.0, keep_balls=False)
    assert all(len(it.boxes) <= 2 for it in ds.load(clear).items)  # only rendered balls (max_balls 2)
    # image-level positives have balls without boxes: never a backdrop
    pos = tmp_path / "pn"
    (pos / "positive").mkdir(parents=True)
    (pos / "negative").mkdir()
    for k in range(5):
        cv2.imwrite(str(pos / "positive" / f"p{k}.jpg"), img)
        cv2.imwrite(str(pos / "negative" / f"n{k}.jpg"), img)
    assert sorted(p.parent.name for p, _ in synth.backdrops([pos])) == ["negative"] * 4


def test_sheet_and_new_arguments(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = synth.generate(tmp_path / "s", 12, "white", seed=6, negatives=0.0)
    png = synth.sheet(out, tmp_path / "sheet.png", scenes=4, balls=8, tile=48)
    pic = cv2.imread(str(png))
    assert pic is not None and pic.shape[1] == 8 * 48 and pic.shape[0] >= 2 * 96 + 48
    with pytest.raises(ValueError, match="pattern must be one of"):
        synth.render_scene(np.random.default_rng(0), "white", pattern="stars")
    with pytest.raises(ValueError, match="patterns must be a non-empty subset"):
        synth.generate(tmp_path / "x", 1, "white", patterns=())
    with pytest.raises(ValueError, match="real_share must be in"):
        synth.generate(tmp_path / "x", 1, "white", real_share=1.5)
    with pytest.raises(ValueError, match=r"backdrop.image must be uint8 \(480, 640, 3\)"):
        synth.render_scene(np.random.default_rng(0), backdrop=synth.Backdrop(np.zeros((10, 10, 3), np.uint8)))
    assert main(["synth", "--out", str(tmp_path / "c"), "--n", "3", "--ball", "white", "--patterns", "modern",
                 "--backgrounds", str(out), "--real-share", "1", "--sheet", str(tmp_path / "c.png"), "--no-progress"]) == 0
    said = capsys.readouterr().out
    assert "100% of them into 10 real frames" in said and (tmp_path / "c.png").is_file()
    assert main(["synth", "--out", str(out), "--n", "0", "--sheet", str(tmp_path / "only.png")]) == 0
    assert (tmp_path / "only.png").is_file()


def test_on_field_and_max_balls(tmp_path: Path) -> None:
    """``on_field``: balls stand on the turf, so a real frame without field pixels never carries them
    (its crops are drawn again, then the scene is a rendered field); ``max_balls`` caps each scene's."""
    from ahcc_native.pipeline.color import PROFILES

    grey = tmp_path / "grey"
    (grey / "negative").mkdir(parents=True)
    (grey / "positive").mkdir()
    for k in range(6):  # a hall without a field: walls and a ceiling
        cv2.imwrite(str(grey / "negative" / f"n{k}.jpg"), np.full((300, 400, 3), 60 + 20 * k, np.uint8))
    frames = synth.backdrops([grey])
    field = PROFILES["field"]

    def green_share(img: np.ndarray) -> float:
        hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
        return float((cv2.inRange(hsv, np.array(field.lower, np.uint8), np.array(field.upper, np.uint8)) > 0).mean())

    kw = dict(negatives=0.0, backgrounds=frames, real_share=1.0, keep_balls=False)
    off = synth.generate(tmp_path / "off", 6, "white", seed=5, **kw)
    on = synth.generate(tmp_path / "on", 6, "white", seed=5, on_field=True, max_balls=1, **kw)
    off_items, on_items = ds.load(off).items, ds.load(on).items
    assert max(green_share(ds.read_image(it.path)) for it in off_items) < 0.05  # balls rendered into the grey hall
    assert min(green_share(ds.read_image(it.path)) for it in on_items) > 0.3   # rendered fields instead
    assert [len(it.boxes) for it in on_items] == [1] * 6
    many = synth.generate(tmp_path / "many", 12, "white", seed=5, negatives=0.0, max_balls=4)
    assert max(len(it.boxes) for it in ds.load(many).items) > 2
    for bad in (0, synth.MAX_BALLS + 1):
        with pytest.raises(ValueError, match="max_balls"):
            synth.generate(tmp_path / "bad", 1, "white", max_balls=bad)
    with pytest.raises(TypeError, match="on_field"):
        synth.generate(tmp_path / "bad", 1, "white", on_field=1)
