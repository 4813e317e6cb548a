"""ahcc_native: real-time ball detection for humanoid soccer robots.

An OpenCV-compatible Haar/LBP cascade engine in C++ (the same XML files and the same detections as
OpenCV 4.x, faster, with a mask of where to look) and, on top of it, the Augmented Haar Cascade
Classifier pipeline.
"""

from __future__ import annotations

from ._internal.errors import CascadeError
from .engine.cascade import CascadeClassifier
from .engine.cascade_model import CascadeModel, load_cascade
from .pipeline.hough import hough_circles
from .engine.kernels import bgr_to_gray, group_rectangles, integral, resize_linear_exact
from .pipeline.field import field_hull, field_mask
from .pipeline.detector import DebugInfo, Detection, Detector, detect, draw, panel

from ._internal.version import __version__  # noqa: E402, F401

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


from .pipeline.masks import hsv_mask  # noqa: E402
from .pipeline.color import PROFILES, HsvProfile, auto_profile, get_profile, median_value  # noqa: E402

__all__ += ["hsv_mask", "HsvProfile", "PROFILES", "get_profile", "auto_profile", "median_value"]

from .stream.tracker import Track, Tracker  # noqa: E402

__all__ += ["Track", "Tracker"]

from .pipeline.registry import ModelInfo, model_path, models  # noqa: E402

__all__ += ["ModelInfo", "models", "model_path"]
