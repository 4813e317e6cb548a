"""Shared test helpers: the cascade files to test against and real photographs."""

from __future__ import annotations

import glob
import os
from pathlib import Path
from typing import Dict, List

import cv2
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SAMPLES = ROOT / "python" / "ahcc_native" / "data" / "samples"
SHARED_DATA = ROOT.parent / "shared" / "data"

HAS_CV2_CASCADE = hasattr(cv2, "CascadeClassifier")
needs_cv2_cascade = pytest.mark.skipif(
    not HAS_CV2_CASCADE,
    reason=f"cv2 {cv2.__version__} has no CascadeClassifier (OpenCV 5 removed it); equivalence needs a 4.x wheel",
)


needs_cv2_group = pytest.mark.skipif(
    not hasattr(cv2, "groupRectangles"),
    reason=f"cv2 {cv2.__version__} has no groupRectangles (OpenCV 5 removed it); equivalence needs a 4.x wheel",
)


def cascade_files() -> Dict[str, str]:
    """Every cascade the cv2 wheel and Debian's opencv-data ship, by file name."""
    dirs: List[str] = []
    data = getattr(cv2, "data", None)
    if data is not None and getattr(data, "haarcascades", None):
        dirs.append(data.haarcascades)
    dirs += ["/usr/share/opencv4/haarcascades", "/usr/share/opencv4/lbpcascades"]
    out: Dict[str, str] = {}
    for d in dirs:
        for f in sorted(glob.glob(os.path.join(d, "*.xml"))):
            out.setdefault(os.path.basename(f), f)
    return out


CASCADES = cascade_files()


def cascade(name: str) -> str:
    if name not in CASCADES:
        pytest.fail(f"cascade {name} not installed: install Debian's opencv-data (see README)")
    return CASCADES[name]


def _skimage_photos() -> Dict[str, np.ndarray]:
    from skimage import data as skd

    out: Dict[str, np.ndarray] = {}
    for name in ("astronaut", "coffee", "chelsea", "camera", "rocket", "motorcycle_left"):
        fn = getattr(skd, name, None)
        if fn is None:
            continue
        try:
            img = np.asarray(fn())
        except Exception:  # pragma: no cover - an image the installed release must download
            continue
        if img.ndim == 3:
            img = np.ascontiguousarray(img[..., 2::-1])  # RGB -> BGR
        out[name] = img
    return out


def _sample_frames() -> Dict[str, np.ndarray]:
    out: Dict[str, np.ndarray] = {}
    for f in sorted(SAMPLES.glob("*/*.jpg")):
        img = cv2.imread(str(f), cv2.IMREAD_COLOR)
        assert img is not None, f"cannot read bundled sample {f}"
        out[f"{f.parent.name}/{f.name}"] = img
    return out


_PHOTOS: Dict[str, np.ndarray] = {}


def photos() -> Dict[str, np.ndarray]:
    """Real BGR (or grey) photographs: scikit-image's samples and the bundled frames."""
    if not _PHOTOS:
        _PHOTOS.update(_skimage_photos())
        _PHOTOS.update(_sample_frames())
    return _PHOTOS


def to_gray(img: np.ndarray) -> np.ndarray:
    return img if img.ndim == 2 else cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)


def rect_set(rects: np.ndarray) -> List[tuple]:
    """Rectangles as a sorted list of tuples (order depends on threading, the set does not)."""
    a = np.asarray(rects).reshape(-1, 4)
    return sorted(map(tuple, a.tolist()))
