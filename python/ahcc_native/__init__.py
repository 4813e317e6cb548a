"""ahcc_native: real-time ball detection for humanoid soccer robots.

An OpenCV-compatible Haar/LBP cascade engine in C++ (the same XML files and the same detections as
OpenCV 4.x, faster, with a mask of where to look) and, on top of it, the Augmented Haar Cascade
Classifier pipeline.
"""

from __future__ import annotations

from ._errors import CascadeError
from .cascade import CascadeClassifier
from .cascade_model import CascadeModel, load_cascade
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
    "integral",
    "load_cascade",
    "resize_linear_exact",
    "simd_level",
    "set_simd_level",
]


def simd_level() -> str:
    """The vector kernels in use: ``"avx2"`` or ``"scalar"``."""
    from . import _core

    return str(_core.simd_level())


def set_simd_level(name: str) -> str:
    """Select ``"avx2"`` or ``"scalar"`` kernels (lowered to what the CPU has); returns the level set.

    Results never depend on it; the scalar path exists for old CPUs and for tests. The environment
    variable ``AHCC_SIMD=scalar`` selects it at import.
    """
    from . import _core

    if name not in ("avx2", "scalar"):
        raise ValueError(f"name must be 'avx2' or 'scalar', got {name!r}")
    return str(_core.set_simd_level(name))
