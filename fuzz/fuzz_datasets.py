"""Fuzz target: the dataset readers (``ahcc_native.data.datasets``: YOLO, VOC, OpenCV info and bg files)
and the image reads that follow them.

Input: ``layout byte, cut byte, text``. The layout byte picks YOLO / VOC / info / bg; the text
(split at NUL bytes) becomes that layout's label files: YOLO ``labels/a.txt``, ``labels/t.txt`` and
``classes.txt``; a VOC ``Annotations/x.xml``; an info file; a bg file. Beside them lie two small real
images (``a.jpg``, ``b.png``, crops of a bundled sample frame) and ``t.jpg``, that JPEG cut to
``cut / 255`` of its length (255: whole), so the readers meet truncated images too.

``datasets.load`` may only refuse with ``ValueError`` (incl. ``UnicodeDecodeError``) or
``FileNotFoundError``; what it returns holds well-formed items (int32 (N, 4) boxes with w, h > 0,
labels that agree with the boxes); ``datasets.read_images(..., on_error="skip")`` then yields only
images that decoded whole and names each one it skipped.
"""

from __future__ import annotations

import io
import shutil
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fuzzlib import CORPUS, SCRATCH, expect, main  # noqa: E402

ASSETS = CORPUS.parent / "assets"
JPEG = (ASSETS / "a.jpg").read_bytes()
PNG = (ASSETS / "b.png").read_bytes()
LAYOUTS = ("yolo", "voc", "info", "bg")


def _tree(layout: str, cut: int) -> Path:
    root = SCRATCH / layout
    if root.exists():
        shutil.rmtree(root)
    img = root / ("images" if layout == "yolo" else "JPEGImages" if layout == "voc" else ".")
    img.mkdir(parents=True, exist_ok=True)
    (img / "a.jpg").write_bytes(JPEG)
    (img / "b.png").write_bytes(PNG)
    (img / "t.jpg").write_bytes(JPEG[: len(JPEG) * cut // 255])
    return root


@expect((ValueError, FileNotFoundError))
def check(data: bytes) -> None:
    from ahcc_native.data import datasets

    if len(data) < 2:
        return
    layout, cut, parts = LAYOUTS[data[0] % 4], data[1], data[2:].split(b"\0")
    root = _tree(layout, cut)
    if layout == "yolo":
        (root / "labels").mkdir()
        for name, text in zip(("labels/a.txt", "labels/t.txt", "classes.txt"), parts):
            (root / name).write_bytes(text)
        target = root
    elif layout == "voc":
        (root / "Annotations").mkdir()
        (root / "Annotations" / "x.xml").write_bytes(parts[0])
        target = root
    else:
        target = root / f"{layout}.txt"
        target.write_bytes(parts[0])
    ds = datasets.load(target)
    assert ds.kind == layout or (layout == "info" and ds.kind == "bg") or (layout == "bg" and ds.kind == "info"), ds.kind
    for it in ds.items:
        b = it.boxes
        assert b.dtype == np.int32 and b.ndim == 2 and b.shape[1] == 4, b
        assert it.label == (len(b) > 0) or ds.kind == "bg", (it.label, b)
        if ds.kind in ("yolo", "info") and len(b):
            assert (b[:, 2] > 0).all() and (b[:, 3] > 0).all(), b
    for part in ("train", "test"):
        datasets.split(ds.items, part)
    log = io.StringIO()
    got = list(datasets.read_images(ds.items, on_error="skip", log=log))
    skipped = len(ds.items) - len(got)
    assert log.getvalue().count("skipped") == skipped, log.getvalue()
    for it, im in got:
        assert im.dtype == np.uint8 and im.ndim == 3 and im.shape[2] == 3, im.shape
        if it.path.name == "t.jpg":
            assert cut == 255, "a truncated JPEG was used"


if __name__ == "__main__":
    main(check)
