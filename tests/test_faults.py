"""Faults: unreadable and truncated images in a dataset, and a full disk while a model is written.

* An image that is missing, truncated (a JPEG without its end-of-image marker, a PNG without IEND;
  OpenCV would decode the rest and fill grey) or not an image is reported by name, and either stops
  the run (``on_error="raise"``, the default) or is left out (``"skip"``), in
  ``datasets.read_images``, ``samples.make_samples`` and ``train.train_cascade`` alike. It is never used.
* Disk full: models and stage files are written by ``samples.write_atomic`` (temporary file in the
  same folder, fsync, rename). A write that fails (ENOSPC) leaves the previous file byte for byte and
  no temporary file behind. Tested twice: with the failure injected into the file object (always),
  and on a real 64 KiB tmpfs mounted for the test (where the process may mount, as root in CI; the
  injected test covers the same code where it may not).
"""

from __future__ import annotations

import errno
import io
import os
import subprocess
import sys
from pathlib import Path
from typing import Iterator, List, Tuple

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.data import datasets
from ahcc_native.train import samples
from ahcc_native.data import sample_frames
from ahcc_native.train.cascade import train_cascade

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fuzz"))
from fuzzlib import tiny_positives  # noqa: E402


def _grey_frames() -> List[np.ndarray]:
    return [cv2.resize(cv2.imread(str(f), cv2.IMREAD_GRAYSCALE), None, fx=0.25, fy=0.25, interpolation=cv2.INTER_AREA)
            for f in sample_frames()]


@pytest.fixture()
def bad_set(tmp_path: Path) -> Tuple[Path, List[str]]:
    """An info file over five real crops: good.jpg, good.png, cut.jpg (half a JPEG), cut.png (half a
    PNG), junk.jpg (not an image). Returns the info file and the names of the bad ones."""
    img = cv2.imread(str(sample_frames()[2]), cv2.IMREAD_COLOR)[150:250, 300:420]
    jpg = cv2.imencode(".jpg", img)[1].tobytes()
    png = cv2.imencode(".png", img)[1].tobytes()
    (tmp_path / "good.jpg").write_bytes(jpg)
    (tmp_path / "good.png").write_bytes(png)
    (tmp_path / "cut.jpg").write_bytes(jpg[: len(jpg) // 2])
    (tmp_path / "cut.png").write_bytes(png[: len(png) // 2])
    (tmp_path / "junk.jpg").write_bytes(b"\xff\xd8 this is not a JPEG \xff\xd9")
    info = tmp_path / "info.txt"
    info.write_text("".join(f"{n} 1 20 20 40 40\n" for n in ("good.jpg", "cut.jpg", "good.png", "cut.png", "junk.jpg")))
    return info, ["cut.jpg", "cut.png", "junk.jpg"]


def test_truncated_files_are_refused_by_name(bad_set: Tuple[Path, List[str]]) -> None:
    info, bad = bad_set
    # OpenCV may decode a truncated file (grey where the data stops); our reader must refuse it by name
    for name, why in (("cut.jpg", "no JPEG end-of-image marker"), ("cut.png", "no PNG IEND chunk")):
        with pytest.raises(ValueError, match=rf"{name} cannot be read: truncated \({why}\)"):
            datasets.read_image(info.parent / name)
    with pytest.raises(ValueError, match=r"junk\.jpg cannot be read"):
        datasets.read_image(info.parent / "junk.jpg")
    assert datasets.read_image(info.parent / "good.jpg").shape == (100, 120, 3)


def test_read_images_raise_or_skip(bad_set: Tuple[Path, List[str]]) -> None:
    info, bad = bad_set
    items = datasets.load(info).items
    with pytest.raises(ValueError, match=r"cut\.jpg cannot be read: truncated"):
        list(datasets.read_images(items))
    log = io.StringIO()
    got = list(datasets.read_images(items, on_error="skip", log=log))
    assert [it.path.name for it, _ in got] == ["good.jpg", "good.png"]
    lines = log.getvalue().splitlines()
    assert len(lines) == 3 and all(ln.startswith("skipped ") for ln in lines)
    for name, ln in zip(bad, lines):
        assert name in ln
    with pytest.raises(ValueError, match="on_error must be"):
        list(datasets.read_images(items, on_error="ignore"))


def test_make_samples_raise_or_skip(bad_set: Tuple[Path, List[str]]) -> None:
    info, bad = bad_set
    with pytest.raises(ValueError, match=r"info\.txt:2: image .*cut\.jpg cannot be read: truncated"):
        samples.make_samples(info, (12, 12))
    log = io.StringIO()
    s = samples.make_samples(info, (12, 12), on_error="skip", log=log)
    assert s.shape == (2, 12, 12)  # one box from each good image
    for name in bad:
        assert name in log.getvalue()
    clean = samples.make_samples([it for it in datasets.load(info).items if it.path.name.startswith("good")], (12, 12))
    np.testing.assert_array_equal(s, clean)


def test_training_with_an_unreadable_negative(bad_set: Tuple[Path, List[str]], tmp_path: Path) -> None:
    info, bad = bad_set
    neg = tmp_path / "neg"
    neg.mkdir()
    for k, g in enumerate(_grey_frames()[:3]):
        cv2.imwrite(str(neg / f"bg{k}.png"), g)
    (neg / "bg3.jpg").write_bytes((info.parent / "cut.jpg").read_bytes())
    pos = _positives()
    with pytest.raises(ValueError, match=r"bg3\.jpg cannot be read: truncated"):
        train_cascade(pos, neg, tmp_path / "a", stages=1, width=12, height=12, num_pos=20, num_neg=20, max_weak=2,
                      progress=None, threads=1)
    log = io.StringIO()
    r = train_cascade(pos, neg, tmp_path / "b", stages=1, width=12, height=12, num_pos=20, num_neg=20, max_weak=2,
                      progress=log, threads=1, on_error="skip")
    assert "skipped " in log.getvalue() and "bg3.jpg" in log.getvalue()
    assert r.cascade.is_file()
    # the same as training on the three good negatives only
    r2 = train_cascade(pos, [neg / f"bg{k}.png" for k in range(3)], tmp_path / "c", stages=1, width=12, height=12,
                       num_pos=20, num_neg=20, max_weak=2, progress=None, threads=1)
    assert r.cascade.read_bytes() == r2.cascade.read_bytes()


def _positives(mark: bool = True) -> np.ndarray:
    pos: np.ndarray = tiny_positives(_grey_frames(), 36, mark=mark)
    return pos


_REAL_FDOPEN = os.fdopen


class _FullDisk:
    """A file object that takes ``room`` bytes and then fails as a full disk does (ENOSPC)."""

    def __init__(self, fd: int, room: int) -> None:
        self.f = _REAL_FDOPEN(fd, "wb")
        self.room = room

    def __enter__(self) -> "_FullDisk":
        return self

    def __exit__(self, *exc: object) -> None:
        self.f.close()

    def write(self, b: bytes) -> int:
        take = min(len(b), self.room)
        self.f.write(bytes(b[:take]))
        self.room -= take
        if take < len(b):
            raise OSError(errno.ENOSPC, "No space left on device")
        return take

    def fileno(self) -> int:
        return self.f.fileno()

    def flush(self) -> None:
        self.f.flush()


def test_disk_full_while_writing_keeps_the_previous_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    target = tmp_path / "cascade.xml"
    samples.write_atomic(target, b"previous model\n")
    monkeypatch.setattr(samples.os, "fdopen", lambda fd, mode: _FullDisk(fd, 7))
    with pytest.raises(OSError) as e:
        samples.write_atomic(target, b"a new model that does not fit\n" * 100)
    assert e.value.errno == errno.ENOSPC
    assert target.read_bytes() == b"previous model\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cascade.xml"]


def test_disk_full_during_training_keeps_the_last_cascade(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # the disk fills while stage 2's cascade.xml is written: the file from stage 1 stays, loadable;
    # the run resumes from there (after space is freed) to the cascade of an uninterrupted run
    pos, negs = _positives(mark=False), _grey_frames()
    kw = dict(stages=3, width=12, height=12, num_pos=20, num_neg=30, max_weak=3, progress=None, threads=1)
    whole = train_cascade(pos, negs, tmp_path / "whole", **kw)  # type: ignore[arg-type]
    assert len(whole.stages) == 3
    real = _REAL_FDOPEN
    writes = {"n": 0}

    def fdopen(fd: int, mode: str) -> object:
        writes["n"] += 1  # params.xml, stage0.xml, cascade.xml, stage1.xml, cascade.xml (fails), ...
        return _FullDisk(fd, 10) if writes["n"] == 5 else real(fd, mode)

    monkeypatch.setattr(samples.os, "fdopen", fdopen)
    out = tmp_path / "run"
    with pytest.raises(OSError):
        train_cascade(pos, negs, out, **kw)  # type: ignore[arg-type]
    monkeypatch.setattr(samples.os, "fdopen", real)
    first = an.CascadeClassifier(out / "cascade.xml")
    assert first.num_stages == 1
    assert not [p for p in out.iterdir() if p.name.endswith(".tmp")]
    again = train_cascade(pos, negs, out, **kw)  # type: ignore[arg-type]
    assert again.resumed_from == 2
    assert (out / "cascade.xml").read_bytes() == whole.cascade.read_bytes()


@pytest.fixture()
def tiny_tmpfs(tmp_path: Path) -> Iterator[Path]:
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    p = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mnt)], capture_output=True, text=True)
    if p.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({p.stderr.strip() or p.returncode}); "
                    "test_disk_full_while_writing_keeps_the_previous_file covers the same code")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", str(mnt)], check=True)


def test_disk_full_on_a_real_tmpfs(tiny_tmpfs: Path) -> None:
    target = tiny_tmpfs / "cascade.xml"
    old = b"<previous model/>\n" * 100
    samples.write_atomic(target, old)
    with pytest.raises(OSError) as e:
        samples.write_atomic(target, b"x" * (80 * 1024))  # more than the file system holds
    assert e.value.errno == errno.ENOSPC
    assert target.read_bytes() == old
    assert sorted(p.name for p in tiny_tmpfs.iterdir()) == ["cascade.xml"]
