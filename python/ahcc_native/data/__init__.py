"""Labelled data: dataset readers (``datasets``), rendered ball scenes (``synth``), and here the bundled
sample frames and the OpenCV cascade files installed on this machine."""

from __future__ import annotations

import glob
import os
from pathlib import Path
from typing import Dict, List

SAMPLES = Path(__file__).resolve().parent / "samples"

__all__ = ["SAMPLES", "sample_frames", "opencv_cascades", "opencv_cascade", "split_of"]


def sample_frames() -> List[Path]:
    """The bundled sample frames (see ``samples/README.md`` for their sources and licences)."""
    return sorted(SAMPLES.glob("*.jpg")) + sorted(SAMPLES.glob("*/*.jpg"))


def opencv_cascades() -> Dict[str, str]:
    """OpenCV's own cascade files found here, by file name.

    Looked for in the cv2 wheel's ``cv2.data.haarcascades`` (4.x wheels only) and in Debian's
    ``opencv-data`` package (``/usr/share/opencv4/haarcascades`` and ``lbpcascades``).
    """
    dirs: List[str] = []
    try:
        import cv2

        d = getattr(getattr(cv2, "data", None), "haarcascades", None)
        if d:
            dirs.append(d)
    except ImportError:  # pragma: no cover - cv2 is a dependency
        pass
    dirs += ["/usr/share/opencv4/haarcascades", "/usr/share/opencv4/lbpcascades"]
    out: Dict[str, str] = {}
    for d in dirs:
        for f in sorted(glob.glob(os.path.join(d, "*.xml"))):
            out.setdefault(os.path.basename(f), f)
    return out


def opencv_cascade(name: str) -> str:
    """The path of one of OpenCV's cascade files, e.g. ``"haarcascade_frontalface_default.xml"``.

    Raises:
        FileNotFoundError: not installed (``apt-get install opencv-data`` provides them all).
    """
    found = opencv_cascades()
    if name not in found:
        raise FileNotFoundError(f"OpenCV cascade {name!r} not found; install Debian's opencv-data package")
    return found[name]


def split_of(index: int) -> str:
    """The project's held-out rule: within a labelled set sorted by file name, the file at ``index`` is
    ``"heldout"`` (validation/test, never trained or tuned on) when ``index % 5 == 4``, else ``"train"``."""
    return "heldout" if index % 5 == 4 else "train"
