"""``ahcc calibrate``: the paper's HSV grid search for the ball-colour profile, on a TRAINING split.

For every profile of a grid, the pipeline runs without the cascade (``stages = hull, hsv, hough``:
colour candidates inside the field hull, each confirmed by the Hough check) on the training images,
and two figures are taken:

* recall: on sets with boxes, the fraction of labelled balls matched one-to-one by a confirmed
  candidate whose centre lies inside the ball's box (``evaluate.match(rule="centre")``; a colour blob
  often covers only the lit part of a ball, so IoU >= 0.5 would reject candidates that put the cascade
  on the right spot; ``rule="iou"`` is available); on image-level sets, the fraction of positive
  images with a confirmed candidate;
* false positives: on sets with boxes, unmatched confirmed candidates per image; on image-level sets,
  the fraction of negative images with a confirmed candidate.

The chosen profile has the highest recall among those with false positives <= ``max_fp``; ties go
to fewer false positives, then to the narrower profile (smaller HSV box). If no profile meets the
bound, the one with the fewest false positives is chosen and the result says so.

Grids (OpenCV 8-bit HSV): ``orange`` H lower {0, 5, 10, 15} x H upper {25, 30, 35, 40} x S lower
{50, 80, 110, 140} x V lower {50, 80, 110, 140}, S and V upper 255 (256 profiles, around the paper's
indoor H[10,35] S[60,255] V[60,255] and outdoor H[8,40] S[50,255] V[70,255]); ``white`` H 0..179,
S lower 0, S upper {30, 45, 60, 80, 100} x V lower {120, 140, 160, 180, 200}, V upper 255 (25).

Never run this on the images a figure is reported on: the CLI refuses any part but ``train``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .color import HsvProfile
from .evaluate import object_metrics, progress

__all__ = ["GRIDS", "grid", "CalibrationResult", "score_profile", "calibrate"]

GRIDS: Dict[str, Dict[str, Sequence[int]]] = {
    "orange": {"h_lo": (0, 5, 10, 15), "h_hi": (25, 30, 35, 40), "s_lo": (50, 80, 110, 140), "v_lo": (50, 80, 110, 140)},
    "white": {"s_hi": (30, 45, 60, 80, 100), "v_lo": (120, 140, 160, 180, 200)},
}
STAGES = ("hull", "hsv", "hough")


def grid(ball: str) -> List[HsvProfile]:
    """The profiles of the ``ball`` grid (see the module docstring)."""
    if ball == "orange":
        g = GRIDS["orange"]
        return [HsvProfile(f"orange_h{a}-{b}_s{s}_v{v}", (a, s, v), (b, 255, 255))
                for a, b, s, v in itertools.product(g["h_lo"], g["h_hi"], g["s_lo"], g["v_lo"])]
    if ball == "white":
        g = GRIDS["white"]
        return [HsvProfile(f"white_s{s}_v{v}", (0, 0, v), (179, s, 255)) for s, v in itertools.product(g["s_hi"], g["v_lo"])]
    raise ValueError(f"ball must be 'orange' or 'white', got {ball!r}")


def _volume(p: HsvProfile) -> int:
    dh = p.upper[0] - p.lower[0] + 1 if p.lower[0] <= p.upper[0] else p.upper[0] + 181 - p.lower[0]
    return dh * (p.upper[1] - p.lower[1] + 1) * (p.upper[2] - p.lower[2] + 1)


@dataclass(frozen=True)
class CalibrationResult:
    """The chosen ``profile``, whether it met the bound, and every profile's ``(profile, recall, fp)``."""

    profile: HsvProfile
    recall: float
    fp: float
    met_bound: bool
    max_fp: float
    fp_unit: str
    table: List[Tuple[HsvProfile, float, float]]
    images: int


def score_profile(profile: HsvProfile, frames: Sequence[np.ndarray], items: Sequence[Any], iou_threshold: float = 0.5,
                  rule: str = "centre", **detector_options: Any) -> Tuple[float, float]:
    """``(recall, false positives)`` of one profile on the frames (see the module docstring)."""
    from .pipeline import Detector

    det = Detector(profile=profile, stages=STAGES, **detector_options)
    dets = [det.detect(f) for f in frames]
    boxed = any(len(it.boxes) for it in items)
    if boxed:
        om = object_metrics([it.boxes for it in items], [[(d.x, d.y, d.w, d.h) for d in ds] for ds in dets],
                            [[d.score for d in ds] for ds in dets], iou_threshold, rule)
        a = om.at()
        return float(a["recall"]), float(a["fp_per_image"])
    pos = [bool(ds) for ds, it in zip(dets, items) if it.label]
    neg = [bool(ds) for ds, it in zip(dets, items) if it.label is False]
    return (float(np.mean(pos)) if pos else 0.0), (float(np.mean(neg)) if neg else 0.0)


def calibrate(items: Sequence[Any], ball: str = "orange", max_fp: float = 0.5, iou_threshold: float = 0.5,
              profiles: Optional[Sequence[HsvProfile]] = None, show_progress: bool = True, rule: str = "centre",
              **detector_options: Any) -> CalibrationResult:
    """The grid search over ``items`` (``datasets.Item``, the TRAINING split; see the module docstring)."""
    from .datasets import read_image

    if not items:
        raise ValueError("items must not be empty")
    if not max_fp >= 0:
        raise ValueError(f"max_fp must be >= 0, got {max_fp!r}")
    cands = list(profiles) if profiles is not None else grid(ball)
    frames = [read_image(it.path) for it in items]
    seq = progress(cands, "  grid", total=len(cands)) if show_progress else cands
    table = [(p, *score_profile(p, frames, items, iou_threshold, rule, **detector_options)) for p in seq]
    ok = [t for t in table if t[2] <= max_fp]
    if ok:
        best = min(ok, key=lambda t: (-t[1], t[2], _volume(t[0])))
    else:
        best = min(table, key=lambda t: (t[2], -t[1], _volume(t[0])))
    boxed = any(len(it.boxes) for it in items)
    unit = "false positives per image" if boxed else "fraction of negative images with a detection"
    return CalibrationResult(best[0], best[1], best[2], bool(ok), float(max_fp), unit, table, len(items))


def write_json(res: CalibrationResult, path: Path, name: str, provenance: Dict[str, Any]) -> None:
    """The chosen profile as JSON that ``color.load_profile`` reads, with the search's figures."""
    from .color import save_profile

    save_profile(HsvProfile(name, res.profile.lower, res.profile.upper), path,
                 calibration={"recall": res.recall, "false_positives": res.fp, "fp_unit": res.fp_unit,
                              "max_fp": res.max_fp, "met_bound": res.met_bound, "images": res.images,
                              "stages": list(STAGES), **provenance})
