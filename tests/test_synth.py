"""Synthetic scenes: labels agree with the pixels, seeded runs reproduce, bad arguments are refused."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from ahcc_native import datasets as ds
from ahcc_native import synth
from ahcc_native.cli import main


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
