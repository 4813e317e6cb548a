"""HSV colour masks and profiles.

STAND-IN, replaced by the native kernel: this file is a throwaway cv2 implementation with the
agreed API, written on the ``pipeline`` branch so that the pipeline can be built before the
native ``hsv_mask`` kernel is merged. It is overwritten at merge.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Tuple, Union

import cv2
import numpy as np

from ._validate import check_image

__all__ = ["hsv_mask", "HsvProfile", "PROFILES", "get_profile", "auto_profile", "median_value"]

Triple = Tuple[int, int, int]


def _triple(name: str, v: object) -> Triple:
    if not isinstance(v, (tuple, list, np.ndarray)) or len(v) != 3:
        raise TypeError(f"{name} must be three ints (H, S, V)")
    out = []
    for c in v:
        if isinstance(c, (bool, np.bool_)) or not isinstance(c, (int, np.integer)):
            raise TypeError(f"{name} must be three ints (H, S, V), got {tuple(v)!r}")
        if not 0 <= int(c) <= 255:
            raise ValueError(f"{name} components must be in 0..255, got {tuple(v)!r}")
        out.append(int(c))
    return (out[0], out[1], out[2])


def hsv_mask(frame: np.ndarray, lower: Triple, upper: Triple) -> np.ndarray:
    """uint8 (H, W) 0/255 mask: ``cv2.inRange(cv2.cvtColor(frame, BGR2HSV), lower, upper)``;
    ``lower[0] > upper[0]`` wraps the hue around 180."""
    img = check_image("frame", frame)
    if img.ndim != 3:
        raise ValueError(f"frame must have shape (H, W, 3), got {img.shape}")
    lo, hi = _triple("lower", lower), _triple("upper", upper)
    hsv = cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_BGR2HSV)
    if lo[0] <= hi[0]:
        return cv2.inRange(hsv, np.array(lo, np.uint8), np.array(hi, np.uint8))
    a = cv2.inRange(hsv, np.array(lo, np.uint8), np.array((255, hi[1], hi[2]), np.uint8))
    b = cv2.inRange(hsv, np.array((0, lo[1], lo[2]), np.uint8), np.array(hi, np.uint8))
    return cv2.bitwise_or(a, b)


@dataclass(frozen=True)
class HsvProfile:
    """An HSV box (OpenCV 8-bit HSV, H in 0..179)."""

    name: str
    lower: Triple
    upper: Triple

    def widened(self, tolerance: float) -> "HsvProfile":
        if tolerance == 0:
            return self
        t = float(tolerance)
        lo = tuple(max(0, int(round(v - t * (180 if i == 0 else 255)))) for i, v in enumerate(self.lower))
        hi = tuple(min(179 if i == 0 else 255, int(round(v + t * (180 if i == 0 else 255)))) for i, v in enumerate(self.upper))
        return HsvProfile(self.name, (lo[0], lo[1], lo[2]), (hi[0], hi[1], hi[2]))

    def mask(self, frame: np.ndarray) -> np.ndarray:
        return hsv_mask(frame, self.lower, self.upper)


PROFILES: Dict[str, HsvProfile] = {
    "indoor": HsvProfile("indoor", (10, 60, 60), (35, 255, 255)),
    "outdoor": HsvProfile("outdoor", (8, 50, 70), (40, 255, 255)),
    "white": HsvProfile("white", (0, 0, 180), (179, 50, 255)),
    "field": HsvProfile("field", (35, 50, 40), (85, 255, 255)),
}


def get_profile(profile: Union[str, HsvProfile], tolerance: float = 0.0) -> HsvProfile:
    if isinstance(profile, HsvProfile):
        return profile.widened(tolerance)
    if not isinstance(profile, str):
        raise TypeError(f"profile must be a str or HsvProfile, got {type(profile).__name__}")
    if profile not in PROFILES:
        raise ValueError(f"profile must be one of {sorted(PROFILES)}, got {profile!r}")
    return PROFILES[profile].widened(tolerance)


def median_value(frame: np.ndarray) -> int:
    img = check_image("frame", frame)
    if img.ndim != 3:
        raise ValueError(f"frame must have shape (H, W, 3), got {img.shape}")
    return int(np.median(img.max(axis=2)))


def auto_profile(frame: np.ndarray, tolerance: float = 0.0) -> HsvProfile:
    return get_profile("outdoor" if median_value(frame) >= 128 else "indoor", tolerance)
