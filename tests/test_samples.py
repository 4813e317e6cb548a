"""Positives: the .vec format (OpenCV's layout, written and read), crops from every dataset layout,
the seeded augmentation, and errors that name the file and line."""

from __future__ import annotations

import struct
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from support import photos, to_gray

from ahcc_native.train.samples import Augment, crop_sample, make_samples, read_vec, vec_count, write_vec


def _grey() -> np.ndarray:
    return np.ascontiguousarray(to_gray(photos()["astronaut"]))


def test_vec_round_trip(tmp_path: Path) -> None:
    s = np.random.default_rng(0).integers(0, 256, (17, 13, 9), dtype=np.uint8)
    write_vec(tmp_path / "a.vec", s)
    np.testing.assert_array_equal(read_vec(tmp_path / "a.vec", (9, 13)), s)
    assert vec_count(tmp_path / "a.vec", (9, 13)) == 17


def test_vec_bytes_are_opencv_layout(tmp_path: Path) -> None:
    """Header int32 count, int32 w*h, int16 0, int16 0; per sample a zero byte and w*h int16 pixels."""
    s = np.array([[[0, 1], [254, 255]], [[7, 8], [9, 10]], [[200, 100], [50, 25]]], np.uint8)
    write_vec(tmp_path / "a.vec", s)
    want = struct.pack("<iihh", 3, 4, 0, 0)
    for smp in s:
        want += b"\x00" + struct.pack("<4h", *smp.ravel().tolist())
    assert (tmp_path / "a.vec").read_bytes() == want
    # and a file written byte by byte the same way (as opencv_createsamples does) reads back
    (tmp_path / "b.vec").write_bytes(want)
    np.testing.assert_array_equal(read_vec(tmp_path / "b.vec"), s)


def test_vec_errors(tmp_path: Path) -> None:
    write_vec(tmp_path / "a.vec", np.zeros((4, 20, 20), np.uint8))
    with pytest.raises(ValueError, match=r"400 pixels per sample.*24x24.*--width 20 --height 20"):
        read_vec(tmp_path / "a.vec", (24, 24))
    (tmp_path / "t.vec").write_bytes((tmp_path / "a.vec").read_bytes()[:-5])
    with pytest.raises(ValueError, match="truncated"):
        read_vec(tmp_path / "t.vec")
    (tmp_path / "s.vec").write_bytes(b"\x01\x00")
    with pytest.raises(ValueError, match="not a .vec file"):
        read_vec(tmp_path / "s.vec")
    with pytest.raises(FileNotFoundError):
        read_vec(tmp_path / "none.vec")
    (tmp_path / "r.vec").write_bytes(struct.pack("<iihh", 1, 6, 0, 0) + b"\x00" + b"\x00" * 12)
    with pytest.raises(ValueError, match="not square"):
        read_vec(tmp_path / "r.vec")


def test_plain_crop_is_the_box_resized() -> None:
    g = _grey()
    c = crop_sample(g, (100, 60, 48, 48), (24, 24))
    want = cv2.resize(g[60:108, 100:148], (24, 24), interpolation=cv2.INTER_AREA)
    assert np.abs(c.astype(int) - want.astype(int)).max() <= 2
    # a box of another aspect ratio is grown around its centre to the window's
    wide = crop_sample(g, (100, 72, 48, 24), (24, 24))
    assert np.abs(wide.astype(int) - c.astype(int)).max() <= 2


def _info(tmp_path: Path) -> Path:
    cv2.imwrite(str(tmp_path / "img.png"), _grey())
    (tmp_path / "info.txt").write_text("img.png 2 100 60 48 48 200 200 30 30\n")
    return tmp_path / "info.txt"


def test_augmentation_is_seeded_and_changes_the_copies(tmp_path: Path) -> None:
    info = _info(tmp_path)
    a = make_samples(info, (24, 24), count=20, seed=3)
    b = make_samples(info, (24, 24), count=20, seed=3)
    c = make_samples(info, (24, 24), count=20, seed=4)
    np.testing.assert_array_equal(a, b)
    assert a.shape == (20, 24, 24) and a.dtype == np.uint8
    np.testing.assert_array_equal(a[:2], c[:2])  # the plain first copies
    assert not np.array_equal(a[2:], c[2:])
    plain = make_samples(info, (24, 24), count=4, augment=Augment.none())
    np.testing.assert_array_equal(plain[0], plain[2])
    # augmented copies of box 0 differ from the plain crop by noise, photometry and geometry
    diffs = [np.abs(a[k].astype(int) - a[0].astype(int)).mean() for k in range(2, 20, 2)]
    assert min(diffs) > 1.0


def test_noise_and_photometry_ranges() -> None:
    g = np.full((100, 100), 128, np.uint8)
    rng_aug = Augment(rotation=0, scale=(1, 1), flip=0, brightness=0.15, contrast=0.15, noise=5.0)
    items = make_samples([_item(g, (38, 38, 24, 24))], (24, 24), count=200, seed=1, augment=rng_aug, keep_original=False)
    m = items.reshape(len(items), -1).astype(float)
    assert 4.0 < m.std(1).mean() < 6.0  # sigma 5 on a flat patch
    assert m.mean(1).min() >= 128 * 0.85 - 2 and m.mean(1).max() <= 128 * 1.15 + 2


def _item(g: np.ndarray, box: tuple):  # type: ignore[no-untyped-def]
    import tempfile

    from ahcc_native.data.datasets import Item

    d = Path(tempfile.mkdtemp())
    cv2.imwrite(str(d / "g.png"), g)
    return Item(d / "g.png", np.array([box], np.int32), True)


def test_yolo_voc_and_mask_sources(tmp_path: Path) -> None:
    g = _grey()
    H, W = g.shape
    y = tmp_path / "yolo"
    (y / "images").mkdir(parents=True)
    (y / "labels").mkdir()
    cv2.imwrite(str(y / "images" / "a.png"), g)
    (y / "labels" / "a.txt").write_text(f"0 {(100 + 24) / W} {(60 + 24) / H} {48 / W} {48 / H}\n")
    m = tmp_path / "masks"
    (m / "images").mkdir(parents=True)
    (m / "masks").mkdir()
    cv2.imwrite(str(m / "images" / "a.png"), g)
    mask = np.zeros_like(g)
    mask[60:108, 100:148] = 255
    cv2.imwrite(str(m / "masks" / "a.png"), mask)
    v = tmp_path / "voc"
    v.mkdir()
    cv2.imwrite(str(v / "a.png"), g)
    (v / "a.xml").write_text("<annotation><filename>a.png</filename><object><name>ball</name><bndbox><xmin>101</xmin>"
                             "<ymin>61</ymin><xmax>148</xmax><ymax>108</ymax></bndbox></object></annotation>")
    want = crop_sample(g, (100, 60, 48, 48), (24, 24))
    for src in (y, m, v / "a.xml"):
        s = make_samples(src, (24, 24), augment=Augment.none())
        assert s.shape == (1, 24, 24), src
        np.testing.assert_array_equal(s[0], want)


def test_info_errors_name_file_and_line(tmp_path: Path) -> None:
    cv2.imwrite(str(tmp_path / "img.png"), _grey())
    (tmp_path / "bad.png").write_text("not an image")
    (tmp_path / "info.txt").write_text("img.png 1 10 10 30 30\nmissing.png 1 0 0 20 20\n")
    with pytest.raises(FileNotFoundError, match=r"info\.txt:2"):
        make_samples(tmp_path / "info.txt")
    (tmp_path / "info.txt").write_text("img.png 1 10 10 30 30\n# comment\nbad.png 1 0 0 20 20\n")
    with pytest.raises(ValueError, match=r"info\.txt:3.*bad\.png"):
        make_samples(tmp_path / "info.txt")
    with pytest.raises(ValueError, match="no box"):
        make_samples(tmp_path / "info.txt", min_size=1000)


def test_cli_samples(tmp_path: Path) -> None:
    info = _info(tmp_path)
    r = subprocess.run([sys.executable, "-m", "ahcc_native", "samples", str(info), "--out", str(tmp_path / "p.vec"),
                        "--num", "10", "--seed", "7", "--width", "20", "--height", "20"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    np.testing.assert_array_equal(read_vec(tmp_path / "p.vec"), make_samples(info, (20, 20), count=10, seed=7))
