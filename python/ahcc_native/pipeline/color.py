"""HSV colour profiles of the AHCC pipeline (OpenCV 8-bit HSV: H in 0..179, S and V in 0..255)."""

from __future__ import annotations

import math
import numbers
import os
from dataclasses import dataclass
from typing import Dict, Tuple, Union

import numpy as np

from .._internal.validate_hsv import check_bounds, check_frame
from .masks import hsv_mask

__all__ = ["HsvProfile", "PROFILES", "get_profile", "auto_profile", "median_value", "SWITCH_V", "load_profile", "save_profile"]

_MAX = (179, 255, 255)


def _check_tolerance(tolerance: object) -> float:
    if isinstance(tolerance, (bool, np.bool_)) or not isinstance(tolerance, (numbers.Real, np.floating, np.integer)):
        raise TypeError(f"tolerance must be a real number, got {type(tolerance).__name__}")
    t = float(tolerance)
    if not (math.isfinite(t) and 0.0 <= t <= 1.0):
        raise ValueError(f"tolerance must be in [0, 1], got {t!r}")
    return t


@dataclass(frozen=True)
class HsvProfile:
    """An inclusive HSV box; ``lower[0] > upper[0]`` means a hue range that wraps through 0."""

    name: str
    lower: Tuple[int, int, int]
    upper: Tuple[int, int, int]

    def __post_init__(self) -> None:
        lo, hi = check_bounds(self.lower, self.upper)
        object.__setattr__(self, "lower", lo)
        object.__setattr__(self, "upper", hi)

    def widened(self, tolerance: float) -> "HsvProfile":
        """Each bound moved outwards by ``round(tolerance * width)`` of its channel, clipped.

        ``width`` is ``upper - lower`` (for a wrapping hue, ``upper + 180 - lower``). S and V are
        clipped to 0..255. Hue is clipped to 0..179 and never made to wrap by widening (a non-wrapping
        range stays one; a wrapping range keeps wrapping and, if it would cover everything, becomes
        0..179). ``tolerance`` in [0, 1], else ValueError; 0 returns the profile itself.
        """
        t = _check_tolerance(tolerance)
        if t == 0.0:
            return self
        lo, hi = list(self.lower), list(self.upper)
        for c in (1, 2):
            w = int(round(t * (hi[c] - lo[c])))
            lo[c], hi[c] = max(0, lo[c] - w), min(255, hi[c] + w)
        if lo[0] <= hi[0]:
            w = int(round(t * (hi[0] - lo[0])))
            lo[0], hi[0] = max(0, lo[0] - w), min(179, hi[0] + w)
        else:
            w = int(round(t * (hi[0] + 180 - lo[0])))
            nlo, nhi = lo[0] - w, hi[0] + w
            if nlo <= nhi + 1:
                lo[0], hi[0] = 0, 179
            else:
                lo[0], hi[0] = nlo, nhi
        return HsvProfile(self.name, (lo[0], lo[1], lo[2]), (hi[0], hi[1], hi[2]))

    def mask(self, frame: np.ndarray) -> np.ndarray:
        """``hsv_mask(frame, self.lower, self.upper)``: uint8 (H, W), 255 inside."""
        return hsv_mask(frame, self.lower, self.upper)


PROFILES: Dict[str, HsvProfile] = {
    # the paper's orange/yellow ball, indoor and outdoor light
    "indoor": HsvProfile("indoor", (10, 60, 60), (35, 255, 255)),
    "outdoor": HsvProfile("outdoor", (8, 50, 70), (40, 255, 255)),
    # white FIFA-style ball: any hue, low saturation, bright
    "white": HsvProfile("white", (0, 0, 160), (179, 60, 255)),
    # green turf, for the field mask
    "field": HsvProfile("field", (35, 50, 40), (85, 255, 255)),
}

# Median V above which a frame counts as outdoor. Measured (median_value) on /work/shared/data:
# orange_ball (indoor, 23 frames) 5th..95th percentile 140..157, median 149; soccer_posneg (outdoor,
# 783 frames) 57..166, median 120. The distributions overlap (indoor halls here are brightly lit,
# many outdoor frames are overcast), so no threshold separates them; 160 sits above 95 % of the
# indoor frames, so indoor frames keep the indoor profile and only clearly sunlit frames switch.
SWITCH_V = 160


def get_profile(profile: Union[str, HsvProfile], tolerance: float = 0.0) -> HsvProfile:
    """A profile by name (a key of PROFILES) or passed through, widened by ``tolerance``.

    Raises ValueError for an unknown name (listing the known ones) or a tolerance outside [0, 1].
    """
    if isinstance(profile, HsvProfile):
        p = profile
    elif isinstance(profile, str):
        if profile not in PROFILES:
            raise ValueError(f"profile {profile!r} is unknown; known profiles: {', '.join(sorted(PROFILES))}")
        p = PROFILES[profile]
    else:
        raise TypeError(f"profile must be a name or an HsvProfile, got {type(profile).__name__}")
    return p.widened(tolerance)


def median_value(frame: np.ndarray) -> int:
    """Median of V = max(B, G, R) over every 4th row and column (a 1/16 grid from (0, 0)).

    The lower median (element ``(n - 1) // 2`` of the sorted values), an int in 0..255.
    """
    from .. import _core
    from .._internal.layout import rows_contiguous

    return int(_core.pipeline.median_value(rows_contiguous(check_frame("frame", frame))))


def auto_profile(frame: np.ndarray, tolerance: float = 0.0, switch_v: int = SWITCH_V) -> HsvProfile:
    """The paper's per-frame choice: "outdoor" when ``median_value(frame) > switch_v``, else "indoor".

    ``switch_v`` defaults to 160, chosen from data (see SWITCH_V): above 95 % of the indoor
    orange_ball frames' median V (140..157), while sunlit outdoor soccer_posneg frames reach 166.
    """
    if isinstance(switch_v, bool) or not isinstance(switch_v, (int, np.integer)) or not 0 <= int(switch_v) <= 255:
        raise ValueError(f"switch_v must be an int in 0..255, got {switch_v!r}")
    name = "outdoor" if median_value(frame) > int(switch_v) else "indoor"
    return get_profile(name, tolerance)


def load_profile(path: Union[str, "os.PathLike[str]"]) -> HsvProfile:
    """A user-defined profile from a JSON file ``{"name": ..., "lower": [H, S, V], "upper": [H, S, V]}``
    (what ``ahcc calibrate --json`` writes; other keys are ignored).

    Raises FileNotFoundError for a missing file, ValueError (naming the file) for bad JSON or bounds.
    """
    import json

    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"profile file {p} does not exist")
    try:
        with open(p) as f:
            d = json.load(f)
        return HsvProfile(str(d.get("name", os.path.splitext(os.path.basename(p))[0])), tuple(d["lower"]), tuple(d["upper"]))
    except (json.JSONDecodeError, KeyError, TypeError, AttributeError, ValueError) as e:
        raise ValueError(f"profile file {p}: expected JSON with 'lower' and 'upper' [H, S, V] lists ({e})") from None


def save_profile(profile: HsvProfile, path: Union[str, "os.PathLike[str]"], **extra: object) -> None:
    """Write ``profile`` as JSON that :func:`load_profile` reads (``extra`` keys are added, e.g. provenance)."""
    import json

    with open(path, "w") as f:
        json.dump({"name": profile.name, "lower": list(profile.lower), "upper": list(profile.upper), **extra}, f, indent=1)
        f.write("\n")
