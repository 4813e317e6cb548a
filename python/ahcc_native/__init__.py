"""ahcc_native: real-time ball detection for humanoid soccer robots.

An OpenCV-compatible Haar/LBP cascade engine in C++ (the same XML files and the same detections as
OpenCV 4.x, faster, with a mask of where to look) and, on top of it, the Augmented Haar Cascade
Classifier pipeline.
"""

from __future__ import annotations

from ._errors import CascadeError
from .cascade import CascadeClassifier
from .cascade_model import CascadeModel, load_cascade
from .hough import hough_circles
from .kernels import bgr_to_gray, group_rectangles, integral, resize_linear_exact
from .field import field_hull, field_mask
from .pipeline import DebugInfo, Detection, Detector, detect, draw, panel

__version__ = "0.1.0"

__all__ = [
    "CascadeClassifier",
    "CascadeError",
    "CascadeModel",
    "DebugInfo",
    "Detection",
    "Detector",
    "detect",
    "draw",
    "field_hull",
    "field_mask",
    "panel",
    "bgr_to_gray",
    "group_rectangles",
    "hough_circles",
    "integral",
    "load_cascade",
    "resize_linear_exact",
    "simd_level",
    "set_simd_level",
]


def simd_level() -> str:
    """The vector kernels in use: ``"avx512"``, ``"avx2"`` or ``"scalar"``."""
    from . import _core

    return str(_core.simd_level())


def set_simd_level(name: str) -> str:
    """Select ``"avx512"``, ``"avx2"`` or ``"scalar"`` kernels (lowered to what the CPU has); returns
    the level set. Levels are ordered: a kernel without an AVX-512 version uses its AVX2 one there.

    Results never depend on it; the scalar path exists for old CPUs and for tests. The environment
    variable ``AHCC_SIMD=scalar`` (or ``avx2``) selects a level at import.
    """
    from . import _core

    if name not in ("avx512", "avx2", "scalar"):
        raise ValueError(f"name must be 'avx512', 'avx2' or 'scalar', got {name!r}")
    return str(_core.set_simd_level(name))


from .masks import hsv_mask  # noqa: E402
from .color import PROFILES, HsvProfile, auto_profile, get_profile, median_value  # noqa: E402

__all__ += ["hsv_mask", "HsvProfile", "PROFILES", "get_profile", "auto_profile", "median_value"]

from .tracker import Track, Tracker  # noqa: E402

__all__ += ["Track", "Tracker"]

from .registry import ModelInfo, model_path, models  # noqa: E402

__all__ += ["ModelInfo", "models", "model_path"]
