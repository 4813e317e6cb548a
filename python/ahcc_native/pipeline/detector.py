"""The AHCC pipeline: field hull, candidate bands, the cascade where they allow it, Hough, a score.

The data flow runs in one C++ call (``cpp/src/pipeline/pipeline.cpp``, ``detect_balls``);
``reference/pipeline.py`` states it stage by stage in Python on the NumPy kernels, and the tests hold
the two to the same results.

Data flow of :meth:`Detector.detect` (DESIGN.md), each stage switchable with ``stages``:

1. ``"hull"``: the field-colour mask (the model's field profile) -> :func:`field_hull` (cleanup,
   largest regions, filled convex hull, ``margin``) = the region of interest. An empty hull (no field
   in view) means no restriction: the whole frame.
2. ``"hsv"``: the candidate mask, by the model's :class:`~ahcc_native.pipeline.bundle.CandidateRule`: pixels of
   the ball's colour (``profile``; ``"auto"`` picks indoor/outdoor by median V) and/or pixels not of
   the field's colour, AND the region of interest. Then the candidate bands
   (``reference/candidates.py``): for window sizes ``2 min_radius .. 2 max_radius`` in bands of one
   octave, a grid cell is dense when at least ``density`` of the window around it is candidate; the
   cascade scans the band's sizes only at window centres on dense cells. Sizes below the cascade's
   window are scanned on crops of the groups of dense cells enlarged by up to ``enlarge``
   (``INTER_LINEAR_EXACT``), the windows mapped back to the frame, smallest first, up to a quarter of
   the frame; a group whose box is longer than 12 times the largest size served (a far ball on a
   field line or a robot joins them into one group) is left out, or with the rule's ``tiles`` cut
   into tiles of 4 times that size, each the box of its own cells (``reference/candidates.box_tiles``).
   Without ``"hsv"`` the cascade runs on the region of interest (or the whole frame), sizes
   ``[2 min_radius, 2 max_radius]``.
3. ``"cascade"``: the cascade's raw windows (``min_neighbors=0``) of all bands, sorted by ``(w, h, y,
   x)`` without repeats, grouped with ``group_rectangles(raw, min_neighbors, 0.2)`` and clipped to the
   frame; a window's ``neighbours`` is the number of raw windows similar to it (OpenCV's eps=0.2
   rule). Without ``"cascade"`` the windows are the 8-connected blobs of the candidate mask (at least
   ``min_blob_area`` pixels) made square, neighbours 1.
4. ``"hough"``: in each window's grey patch (grown by a quarter of the window on each side, clipped),
   ``hough_circles(patch, 1, patch side, hough_param1, hough_param2, w // 4, 3 * w // 4)``; the first
   circle (strongest) whose centre lies inside the window confirms it, others are dropped. A window
   wider than ``HOUGH_WINDOW`` (64) pixels is checked on every ``f``-th pixel of every ``f``-th row of
   its patch, ``f = ceil(w / 64)``, with ``w // f`` in place of ``w`` and the circle scaled back by
   ``f`` (the vote's cost grows with the patch's area times its radii: one 320-pixel window took a
   second at full resolution).

Large frames: the colour masks, the field hull and the candidates (stages 1-2, and the blobs
without the cascade) are computed on the *analysis image*, every ``f``-th pixel of every ``f``-th row
(pixel ``(i, j)`` = frame pixel ``(min(f i + f // 2, H - 1), min(f j + f // 2, W - 1))``), with
``f = analysis_scale`` or, by default, :func:`analysis_scale_for` the frame's size and ``2 min_radius``
(1 up to about 640x480 pixels, 3 at 1280x720 and 1920x1080 with the bundled models' 12-pixel smallest
windows, whose smallest band a scale of 2 would grid finer than full resolution does). The cascade, the Hough check and the grey score
features stay at full resolution, and every size (radii, margin, blob area, the window budget) stays
in frame pixels: the bands of the analysis image are mapped back to frame sizes, steps and masks
(``cpp/include/ahcc/pipeline/pipeline.hpp``, ``detect_balls``). So the cost of stages 1-2 stays near
that of a 640x480 frame while the cascade still sees every pixel of the ball.

Border: with ``border`` P > 0 (a bundle's ``pipeline.border``) the data flow above runs on the frame
inside P black pixels, so that windows may reach past the frame's edge and a ball cut by it can be
matched; boxes come back clipped to the frame, circles shifted (their centre may lie outside it).
The ball colour (``"auto"``) and the analysis scale are chosen on the frame itself.

Score: with a learned scorer (the model's ``score``), ``sigmoid(bias + weights . features)`` over the
ten features of ``bundle.SCORE_FEATURES`` (``reference/candidates.score_features``); otherwise
``neighbours * (1 + support)``, where ``support`` in [0, 1] is the fraction of 64 points on the
confirming circle that lie on a Canny edge (thresholds ``hough_param1 / 2``, ``hough_param1``, dilated
3x3) of the patch, and ``neighbours`` without ``"hough"``. Detections are sorted by score, then by
``(y, x)``; those below ``min_score`` are dropped and at most ``max_balls`` kept (0: all). ``cx, cy, r``
are the circle's (frame coordinates) or the window's centre and half its width. With greedy grouping
a ball is one detection (:func:`same_ball`); with ``box="mean"`` (a bundle's ``pipeline.box``) its box
and circle are then the score-weighted mean of every window that is that ball, whatever their scores
(each joins the best ball kept that it is the same ball as; :func:`mean_window`), rather than those of
its best window: the cascade's windows on one ball scatter around it in place and size, and the best
scored of them is not always the best placed.
"""

from __future__ import annotations

import math
import numbers
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union, overload

import cv2
import numpy as np

from .._internal.validate import check_image, check_int, check_scale_factor
from ..engine.cascade import CascadeClassifier
from .bundle import BOXES  # what a ball's box is with greedy grouping: its best window, or the mean (mean_window)
from .color import SWITCH_V, HsvProfile, PROFILES, get_profile, median_value

__all__ = ["Detection", "turf_hue", "DebugInfo", "Detector", "STAGES", "ABLATION", "DEFAULT_MODEL", "ANALYSIS_PIXELS",
           "analysis_scale_for", "same_ball", "mean_window", "BOXES", "detect", "draw", "panel"]

STAGES = ("hull", "hsv", "cascade", "hough")
# The paper's Table 4 rows (its order): HCC, +HSV, +HSV+hull, +Hough (all four).
ABLATION: Tuple[Tuple[str, ...], ...] = (("cascade",), ("hsv", "cascade"), ("hull", "hsv", "cascade"), STAGES)
GROUP_EPS = 0.2
HOUGH_WINDOW = 64  # the Hough check's widest window at full resolution (cpp/src/pipeline/pipeline.cpp kHoughWindow)
#: The automatic analysis scale makes the analysis image about this many pixels (analysis_scale_for).
ANALYSIS_PIXELS = 640 * 480


def analysis_scale_for(height: int, width: int, min_size: int = 0) -> int:
    """The default analysis scale of an ``height`` x ``width`` frame: the integer nearest to
    ``sqrt(H W / ANALYSIS_PIXELS)`` (halves up), at least 1 and at most ``min(H, W)``: 1 for 640x480
    and 800x608, 2 for 1280x720, 3 for 1920x1080.

    With ``min_size`` (the smallest window searched, ``2 min_radius``) a scale above 1 is raised
    until the smallest candidate band's grid is no finer in frame pixels than at full resolution (a
    band of analysis size ``s`` has a grid of ``max(1, s // 4)`` analysis pixels): at min_size 12,
    scale 2 would make it 2 frame pixels against 3, 2.25x the cells to rank and to scan, which cost
    more than the whole pipeline at full resolution (1280x720 and 1600x900, every bundled model), so
    1280x720 takes scale 3 there."""
    min_size = check_int("min_size", min_size, minimum=0)
    f = 1
    while (2 * f + 1) ** 2 * ANALYSIS_PIXELS <= 4 * height * width:
        f += 1
    if min_size > 0 and f > 1:
        full = max(1, min_size // 4)
        while f * max(1, max(min_size // f, 1) // 4) < full:
            f += 1
    return max(1, min(f, height, width))


def _default_model_path() -> Path:
    from .registry import DEFAULT_MODEL_NAME, model_path

    return model_path(DEFAULT_MODEL_NAME)


#: The cascade file of the bundled model that ``detect(frame)`` and ``Detector()`` run.
DEFAULT_MODEL = _default_model_path()


@dataclass(frozen=True)
class Detection:
    """One ball: window ``x, y, w, h`` (ints), circle ``cx, cy, r`` and a ``score`` (higher is better)."""

    x: int
    y: int
    w: int
    h: int
    cx: float
    cy: float
    r: float
    score: float


@dataclass(frozen=True)
class DebugInfo:
    """The intermediate results of one :meth:`Detector.detect` call (uint8 masks are 0/255, (H, W)).

    ``ball_mask``: ball colour (zeros when not computed); ``field_mask``: field colour; ``roi``: the
    filled hull plus margin (all 255 when ``"hull"`` is off or no field is seen); ``candidates``: the
    union of the band masks the cascade ran with (all 255 when nothing restricts it; the candidate
    mask itself without the cascade); ``bands``: ``(min_size, max_size, step, mask)`` per candidate
    band; ``blobs``: int32 (N, 4) candidate blobs (without the cascade); ``raw_windows``: the cascade's
    ungrouped windows; ``windows``: grouped windows before the Hough check; ``features``: float64
    (N, 10) score features of the returned balls; ``profile``: the ball-colour profile used.
    """

    profile: HsvProfile
    ball_mask: np.ndarray
    field_mask: np.ndarray
    roi: np.ndarray
    candidates: np.ndarray
    blobs: np.ndarray
    raw_windows: np.ndarray
    windows: np.ndarray
    bands: List[Tuple[int, int, int, np.ndarray]] = field(default_factory=list)
    features: np.ndarray = field(default_factory=lambda: np.zeros((0, 10)))


#: With greedy grouping, a ball that overlaps a better one by this IoU is dropped (see ``same_ball``; the
#: C++ pipeline's ``PipelineParams::nms_iou``).
NMS_IOU = 0.5


def holds_centre(a: Sequence[int], b: Sequence[int]) -> bool:
    """Whether the centre of window ``b`` (``x, y, w, h``) lies inside window ``a`` (half-open, in half
    pixels, so that it is exact)."""
    cx2, cy2 = 2 * b[0] + b[2], 2 * b[1] + b[3]
    return 2 * a[0] <= cx2 < 2 * (a[0] + a[2]) and 2 * a[1] <= cy2 < 2 * (a[1] + a[3])


def same_ball(a: Sequence[int], b: Sequence[int]) -> bool:
    """One ball, one detection (greedy grouping; the C++ pipeline's rule, of which this is the twin): two
    windows (``x, y, w, h``) are one ball when they overlap by IoU >= ``NMS_IOU`` or one holds the
    other's centre (a window on part of a ball, or one around it with its surroundings)."""
    return _iou(a, b) >= NMS_IOU or holds_centre(a, b) or holds_centre(b, a)


def mean_window(windows: Sequence[Tuple[int, int, int, int, float, float, float]],
                weights: Sequence[float]) -> Tuple[int, int, int, int, float, float, float]:
    """The score-weighted mean of one ball's windows ``(x, y, w, h, cx, cy, r)``, its best first (the
    C++ pipeline's ``mean_ball``, of which this is the twin, summing in the same order): the corners
    averaged and rounded half up, so that the box stays inside the frame and at least a pixel wide, and
    the circle averaged. The best window as it is when the weights sum to no more than 0."""
    sw = x0 = y0 = x1 = y1 = cx = cy = r = 0.0
    for (x, y, w, h, c_x, c_y, rr), s in zip(windows, weights):
        s = float(s)
        sw += s
        x0 += s * x
        y0 += s * y
        x1 += s * (x + w)
        y1 += s * (y + h)
        cx += s * c_x
        cy += s * c_y
        r += s * rr
    if not (sw > 0.0) or not math.isfinite(sw):
        return tuple(windows[0])  # type: ignore[return-value]
    bx0, by0 = math.floor(x0 / sw + 0.5), math.floor(y0 / sw + 0.5)
    return bx0, by0, math.floor(x1 / sw + 0.5) - bx0, math.floor(y1 / sw + 0.5) - by0, cx / sw, cy / sw, r / sw


def _iou(a: Sequence[int], b: Sequence[int]) -> float:
    ix = max(0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    iy = max(0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    inter = float(ix * iy)
    return inter / (float(a[2]) * a[3] + float(b[2]) * b[3] - inter)


def turf_hue(frame: np.ndarray) -> Optional[int]:
    """The median hue (OpenCV's 0..179) of the saturated pixels (S > 60, V > 40) among every 4th pixel of
    every 4th row of the frame's lower half, where a robot's camera sees its field; None when fewer than
    100 of them are saturated. NumPy only, so that the pipeline and its reference share it."""
    px = frame[frame.shape[0] // 2::4, ::4].reshape(-1, 3).astype(np.int32)
    b, g, r = px[:, 0], px[:, 1], px[:, 2]
    v = px.max(1)
    d = v - px.min(1)
    keep = (v > 40) & (d * 255 > 60 * v)
    if int(keep.sum()) < 100:
        return None
    b, g, r, v, d = b[keep], g[keep], r[keep], v[keep], d[keep]
    h = np.where(v == r, 60 * (g - b) / d, np.where(v == g, 120 + 60 * (b - r) / d, 240 + 60 * (r - g) / d))
    h = np.round(np.where(h < 0, h + 360, h) / 2).astype(np.int32) % 180
    return int(np.sort(h)[len(h) // 2])


def _real(name: str, v: object, minimum: float, maximum: float = float("inf")) -> float:
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (numbers.Real, np.floating, np.integer)):
        raise TypeError(f"{name} must be a real number, got {type(v).__name__}")
    f = float(v)
    if not (minimum <= f <= maximum):
        raise ValueError(f"{name} must be in [{minimum}, {maximum}], got {f!r}")
    return f


def check_stages(stages: object) -> Tuple[str, ...]:
    if isinstance(stages, str) or not isinstance(stages, Iterable):
        raise TypeError(f"stages must be a sequence of stage names, got {type(stages).__name__}")
    items = list(stages)
    for s in items:
        if not isinstance(s, str):
            raise TypeError(f"stages must hold strings, got {type(s).__name__}")
        if s not in STAGES:
            raise ValueError(f"stages: unknown stage {s!r} (known: {', '.join(STAGES)})")
    if "cascade" not in items and "hsv" not in items:
        raise ValueError(f"stages must include 'cascade' or 'hsv', got {tuple(items)!r}")
    return tuple(s for s in STAGES if s in items)


Options = Dict[str, Any]


class Detector:
    """The AHCC ball detector (see the module docstring for the data flow and the score).

    A detector runs a model: a bundled model's name, a model bundle folder, or a bare cascade file
    (``ahcc_native.pipeline.bundle``). The model sets every parameter below; an argument that is not None
    overrides it.

    Args:
        cascade: a cascade XML file, run with the default pipeline parameters (not with ``model``).
        profile: ball colour: ``"auto"`` (indoor/outdoor per frame by median V), a name in
            ``PROFILES`` or an :class:`HsvProfile`.
        stages: a subset of ``("hull", "hsv", "cascade", "hough")`` with ``"cascade"`` or ``"hsv"``.
        tolerance: HSV profile widening (``HsvProfile.widened``), in [0, 1].
        scale_factor, min_neighbors: the cascade's.
        min_radius, max_radius: plausible ball radii in pixels (window sizes are twice).
        num_threads: the cascade's worker threads (default 1).
        margin: the field hull's dilation; min_blob_area: the smallest blob without the cascade.
        hough_param1, hough_param2: Canny high threshold and accumulator threshold of the Hough check.
        model: a bundled model's name (``ahcc_native.models()``), a bundle folder or its ``model.json``,
            a cascade XML file, or a ``ModelBundle``; None: the default model.
        field: the field colour: a name in ``PROFILES`` or an :class:`HsvProfile` (a wrapping hue is allowed).
            A model's ``field_hue_floor`` lets its lowest hue follow each frame's turf down to that
            floor (:meth:`field_profile`: a yellow-green turf that the profile would leave out).
        candidates: the candidate rule (``bundle.CandidateRule``).
        (A model's learned colour table, ``colour_model``, is the ball colour unless ``profile`` is given.)
        max_balls: at most this many balls per frame (0: no limit); min_score: the score threshold.
        grouping: ``"opencv"`` (cv2.groupRectangles) or ``"greedy"`` (``kernels.group_greedy``, then one
            detection per ball: of two that overlap by IoU >= 0.5, or of which one holds the other's
            window centre, only the better one; :func:`same_ball`).
        box: with greedy grouping, a ball's box: ``"best"`` (its best-scored window) or ``"mean"`` (the
            score-weighted mean of its windows, :func:`mean_window`); a model that does not say: best.
        analysis_scale: colour, field and candidates on every ``f``-th pixel (module docstring, "Large
            frames"); None: :func:`analysis_scale_for` each frame's size; 1: always full resolution.
            A frame smaller than ``f`` on a side is analysed at ``min(H, W)``.
        border: black pixels added around the frame before the pipeline runs (0: none), so that the
            cascade can scan windows that reach past the frame's edge: a ball cut by the edge (at a
            robot's feet, say) is found. Boxes are then clipped to the frame (the part of the ball
            in view), while ``cx, cy, r`` keep the whole ball, whose centre may lie outside the frame.
    """

    #: With greedy grouping, one detection per ball (:func:`same_ball`). ``ahcc fit``'s operating-point
    #: search turns it off on its own detectors, to apply the rule itself in the order of the score it
    #: learns from their windows (``train.fit._one_per_ball``).
    _one_per_ball: bool = True

    def __init__(
        self,
        cascade: Optional[Union[str, "Path"]] = None,
        profile: Optional[Union[str, HsvProfile]] = None,
        stages: Optional[Sequence[str]] = None,
        tolerance: Optional[float] = None,
        scale_factor: Optional[float] = None,
        min_neighbors: Optional[int] = None,
        min_radius: Optional[int] = None,
        max_radius: Optional[int] = None,
        num_threads: int = 1,
        margin: Optional[int] = None,
        min_blob_area: Optional[int] = None,
        hough_param1: Optional[float] = None,
        hough_param2: Optional[float] = None,
        model: Optional[Any] = None,
        field: Optional[Union[str, HsvProfile]] = None,
        candidates: Optional[Any] = None,
        max_balls: Optional[int] = None,
        min_score: Optional[float] = None,
        grouping: Optional[str] = None,
        box: Optional[str] = None,
        analysis_scale: Optional[int] = None,
        border: Optional[int] = None,
    ) -> None:
        from .bundle import MAX_BORDER, CandidateRule, ModelBundle, resolve_model

        if cascade is not None and not isinstance(cascade, (str, Path)):
            raise TypeError(f"cascade must be None or a path, got {type(cascade).__name__}")
        if model is not None and cascade is not None:
            raise ValueError("pass either cascade (a file) or model (a bundled model's name or a bundle), not both")
        if cascade is not None:
            if not Path(cascade).is_file():
                raise FileNotFoundError(f"cascade file {cascade} does not exist")
            bundle = ModelBundle(Path(cascade).stem, Path(cascade))
        else:
            bundle = resolve_model(model)
        self.bundle = bundle
        self.model: Optional[str] = bundle.name if cascade is None else None
        self.cascade_path = str(bundle.cascade)
        prm = bundle.params

        def pick(v: Any, key: str) -> Any:
            return prm[key] if v is None else v

        # the model's learned colour table, unless a profile is asked for
        self.colour_model = bundle.colour if profile is None else None
        profile = bundle.ball if profile is None else profile
        if isinstance(profile, str) and profile != "auto":
            get_profile(profile)
        elif not isinstance(profile, (str, HsvProfile)):
            raise TypeError(f"profile must be 'auto', a profile name or an HsvProfile, got {type(profile).__name__}")
        self.profile = profile
        self.stages = check_stages(bundle.stages if stages is None else stages)
        self.tolerance = _real("tolerance", pick(tolerance, "tolerance"), 0.0, 1.0)
        self.scale_factor = check_scale_factor("scale_factor", pick(scale_factor, "scale_factor"))
        self.min_neighbors = check_int("min_neighbors", pick(min_neighbors, "min_neighbors"), minimum=0)
        self.min_radius = check_int("min_radius", pick(min_radius, "min_radius"), minimum=1)
        self.max_radius = check_int("max_radius", pick(max_radius, "max_radius"), minimum=1)
        if self.max_radius < self.min_radius:
            raise ValueError(f"max_radius must be >= min_radius ({self.min_radius}), got {self.max_radius}")
        if self.max_radius > 1_000_000:
            raise ValueError(f"max_radius must be <= 1000000, got {self.max_radius}")
        self.num_threads = check_int("num_threads", num_threads, minimum=1)
        self.margin = check_int("margin", pick(margin, "margin"), minimum=0)
        self.min_blob_area = check_int("min_blob_area", pick(min_blob_area, "min_blob_area"), minimum=1)
        self.hough_param1 = _real("hough_param1", pick(hough_param1, "hough_param1"), 1.0, 1e6)
        self.hough_param2 = _real("hough_param2", pick(hough_param2, "hough_param2"), 1.0, 1e6)
        fld = bundle.field if field is None else field
        if isinstance(fld, str):
            if fld not in PROFILES:
                raise ValueError(f"field: profile {fld!r} is unknown; known profiles: {', '.join(sorted(PROFILES))}")
            self.field = PROFILES[fld]
        elif isinstance(fld, HsvProfile):
            self.field = fld
        else:
            raise TypeError(f"field must be a profile name or an HsvProfile, got {type(fld).__name__}")
        rule = bundle.candidates if candidates is None else candidates
        if not isinstance(rule, CandidateRule):
            raise TypeError(f"candidates must be a bundle.CandidateRule, got {type(rule).__name__}")
        self.candidates = rule
        self.max_balls = check_int("max_balls", bundle.max_balls if max_balls is None else max_balls, minimum=0)
        self.min_score = _real("min_score", bundle.min_score if min_score is None else min_score, -1e12, 1e12)
        self.scorer = bundle.scorer
        self.field_hue_floor = int(prm.get("field_hue_floor", 0))
        self.grouping = prm["grouping"] if grouping is None else grouping
        if self.grouping not in ("opencv", "greedy"):
            raise ValueError(f"grouping must be 'opencv' or 'greedy', got {self.grouping!r}")
        self.box = prm.get("box", "best") if box is None else box
        if not isinstance(self.box, str) or self.box not in BOXES:
            raise ValueError(f"box must be one of {', '.join(map(repr, BOXES))}, got {self.box!r}")
        self.analysis_scale = None if analysis_scale is None else check_int("analysis_scale", analysis_scale, minimum=1)
        if self.analysis_scale is not None and self.analysis_scale > 64:
            raise ValueError(f"analysis_scale must be <= 64, got {self.analysis_scale}")
        self.border = check_int("border", pick(border, "border"), minimum=0)
        if self.border > MAX_BORDER:
            raise ValueError(f"border must be <= {MAX_BORDER}, got {self.border}")
        self._clf = self._cascade(self.cascade_path, bundle.cascade_stages) if "cascade" in self.stages else None

    def _cascade(self, path: Union[str, Path], stages: Optional[int]) -> Any:
        """The cascade the pipeline scans with (the reference pipeline puts the NumPy one here)."""
        return CascadeClassifier(path, stages)

    def _turf_hue(self, frame: np.ndarray) -> Optional[int]:
        """:func:`turf_hue` by the native kernel (``_core.pipeline.turf_hue``, the same integers and rounding;
        the NumPy one took 1.1 ms of a 640x480 frame and 8 ms of a 1920x1080 one)."""
        from .. import _core
        from .._internal.layout import rows_contiguous

        hue = _core.pipeline.turf_hue(rows_contiguous(frame))
        return None if hue < 0 else hue

    def _median_value(self, frame: np.ndarray) -> int:
        """The frame's median V, for the ``"auto"`` profile switch (the reference's is NumPy)."""
        return median_value(frame)

    def __repr__(self) -> str:
        name = self.model if self.model is not None else self.cascade_path
        return f"Detector({name!r}, profile={self.profile!r}, stages={self.stages!r})"

    def field_profile(self, frame: np.ndarray) -> HsvProfile:
        """The field colour for this frame: the model's field profile, whose lowest hue is lowered to
        ``turf_hue(frame) - 4`` (not below the model's ``field_hue_floor``) on a yellow-green turf.
        A floor of 0 (the default), or a wrapping hue, keeps the profile as it is."""
        fp, floor = self.field, self.field_hue_floor
        if not floor or floor >= fp.lower[0] or fp.lower[0] > fp.upper[0]:
            return fp
        hue = self._turf_hue(frame)
        lo = fp.lower[0] if hue is None else min(fp.lower[0], max(floor, hue - 4))
        return fp if lo == fp.lower[0] else HsvProfile(fp.name, (lo, fp.lower[1], fp.lower[2]), fp.upper)

    def ball_profile(self, frame: np.ndarray) -> HsvProfile:
        if isinstance(self.profile, HsvProfile):
            return self.profile.widened(self.tolerance)
        if self.profile == "auto":  # color.auto_profile on this detector's median_value kernel
            return get_profile("outdoor" if self._median_value(frame) > SWITCH_V else "indoor", self.tolerance)
        return get_profile(self.profile, self.tolerance)

    @overload
    def detect(self, frame: np.ndarray) -> List[Detection]: ...
    @overload
    def detect(self, frame: np.ndarray, debug: bool) -> Any: ...

    def detect(self, frame: np.ndarray, debug: bool = False) -> Any:
        """Balls in a BGR uint8 (H, W, 3) frame, best first; with ``debug=True`` ``(detections, DebugInfo)``."""
        img = check_image("frame", frame)
        if img.ndim != 3:
            raise ValueError(f"frame must have shape (H, W, 3) (BGR), got {img.shape}")
        if not isinstance(debug, (bool, np.bool_)):
            raise TypeError(f"debug must be a bool, got {type(debug).__name__}")
        prof = self.ball_profile(img)
        H, W = img.shape[:2]
        f = analysis_scale_for(H, W, 2 * self.min_radius) if self.analysis_scale is None else min(self.analysis_scale, H, W)
        P = self.border
        if not P:
            return self._run(img, prof, bool(debug), f)
        padded = np.zeros((H + 2 * P, W + 2 * P, 3), np.uint8)
        padded[P:P + H, P:P + W] = img
        return _unpad(self._run(padded, prof, bool(debug), f), P, H, W, bool(debug))

    def _run(self, img: np.ndarray, prof: HsvProfile, debug: bool, f: int) -> Any:
        """The whole data flow in one C++ call (``cpp/src/pipeline/pipeline.cpp``, ``detect_balls``); the NumPy
        reference (``reference/pipeline.py``) states it stage by stage and must give the same results."""
        from .. import _core
        from .._internal.layout import rows_contiguous

        fp, st, c, sc = self.field_profile(img), self.stages, self.candidates, self.scorer
        arr, info = _core.pipeline.detect_balls(
            rows_contiguous(img), None if self._clf is None else self._clf._impl, "hull" in st, "hsv" in st,
            "cascade" in st, "hough" in st, prof.lower, prof.upper, fp.lower, fp.upper, self.margin, self.min_radius,
            self.max_radius, self.min_blob_area, self.scale_factor, self.min_neighbors, self.num_threads,
            self.hough_param1, self.hough_param2, c.colour, c.not_field, c.density, c.enlarge, c.max_windows,
            c.rank == "compact", c.tiles, [] if sc is None else list(sc.weights), 0.0 if sc is None else sc.bias, self.min_score, self.max_balls,
            None if self.colour_model is None else self.colour_model.table, self.grouping == "greedy", f, debug,
            self._one_per_ball, self.box == "mean")
        dets = [Detection(int(x), int(y), int(w), int(h), cx, cy, r, score) for x, y, w, h, cx, cy, r, score in arr.tolist()]
        if not debug:
            return dets
        assert info is not None
        H, W = img.shape[:2]

        def mask(m: Optional[np.ndarray], fill: int) -> np.ndarray:
            return np.full((H, W), fill, np.uint8) if m is None else m

        return dets, DebugInfo(prof, mask(info["ball_mask"], 0), mask(info["field_mask"], 0), mask(info["roi"], 255),
                               mask(info["candidates"], 255), info["blobs"], info["raw_windows"], info["windows"],
                               [tuple(b) for b in info["bands"]], info["features"])

def _unpad(out: Any, P: int, H: int, W: int, debug: bool) -> Any:
    """The results of a run on a frame padded by ``P`` pixels, in the frame's coordinates: boxes
    clipped to the frame (a box wholly outside it is dropped), circles shifted, masks cropped."""
    dets, info = out if debug else (out, None)
    keep, res = [], []
    for k, d in enumerate(dets):
        x0, y0 = max(d.x - P, 0), max(d.y - P, 0)
        x1, y1 = min(d.x + d.w - P, W), min(d.y + d.h - P, H)
        if x1 > x0 and y1 > y0:
            keep.append(k)
            res.append(Detection(x0, y0, x1 - x0, y1 - y0, d.cx - P, d.cy - P, d.r, d.score))
    if not debug:
        return res
    assert info is not None

    def crop(m: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(m[P:P + H, P:P + W])

    def shift(r: np.ndarray) -> np.ndarray:
        r = np.asarray(r, np.int32).reshape(-1, 4).copy()
        r[:, :2] -= P
        return r

    feats = np.asarray(info.features)
    return res, DebugInfo(info.profile, crop(info.ball_mask), crop(info.field_mask), crop(info.roi),
                          crop(info.candidates), shift(info.blobs), shift(info.raw_windows), shift(info.windows),
                          [(lo, hi, st, crop(m)) for lo, hi, st, m in info.bands], feats[keep] if len(dets) else feats)


_CACHE: Dict[Tuple[Any, ...], Detector] = {}
_CACHE_LOCK = threading.Lock()


def _key(options: Dict[str, Any]) -> Tuple[Any, ...]:
    def norm(v: Any) -> Any:
        return tuple(v) if isinstance(v, list) else v
    try:
        key = tuple(sorted((k, norm(v)) for k, v in options.items()))
        hash(key)
    except TypeError:
        raise TypeError("detect: options must be hashable values (str, numbers, tuples, HsvProfile)") from None
    return key


def detect(frame: np.ndarray, **options: Any) -> List[Detection]:
    """``Detector(**options).detect(frame)`` with one cached Detector per option set."""
    key = _key(options)
    with _CACHE_LOCK:
        det = _CACHE.get(key)
    if det is None:
        det = Detector(**options)
        with _CACHE_LOCK:
            if len(_CACHE) > 32:
                _CACHE.clear()
            _CACHE[key] = det
    out: List[Detection] = det.detect(frame)
    return out


def _check_dets(detections: object) -> List[Detection]:
    if not isinstance(detections, (list, tuple)) or not all(isinstance(d, Detection) for d in detections):
        raise TypeError("detections must be a list of Detection")
    return list(detections)


def draw(frame: np.ndarray, detections: Sequence[Detection]) -> np.ndarray:
    """An annotated BGR copy: each window in green, its circle in red, the score above."""
    img = check_image("frame", frame)
    out = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR) if img.ndim == 2 else np.ascontiguousarray(img).copy()
    for d in _check_dets(detections):
        cv2.rectangle(out, (d.x, d.y), (d.x + d.w, d.y + d.h), (0, 255, 0), 2)
        cv2.circle(out, (int(round(d.cx)), int(round(d.cy))), max(int(round(d.r)), 1), (0, 0, 255), 2)
        cv2.putText(out, f"{d.score:.1f}", (d.x, max(d.y - 4, 10)), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 255, 255), 1)
    return out


def panel(frame: np.ndarray, debug: DebugInfo, detections: Optional[Sequence[Detection]] = None) -> np.ndarray:
    """Side by side (like Fig. 9(b) of the paper): input | ball-colour mask | field hull (roi) |
    candidates with blob boxes and raw windows | detections. BGR uint8 (H, 5 W, 3)."""
    img = check_image("frame", frame)
    if img.ndim != 3:
        raise ValueError(f"frame must have shape (H, W, 3), got {img.shape}")
    if not isinstance(debug, DebugInfo):
        raise TypeError(f"debug must be a DebugInfo, got {type(debug).__name__}")
    if debug.roi.shape != img.shape[:2]:
        raise ValueError(f"debug belongs to a frame of shape {debug.roi.shape}, not {img.shape[:2]}")

    def bgr(m: np.ndarray) -> np.ndarray:
        return cv2.cvtColor(m, cv2.COLOR_GRAY2BGR)

    roi = bgr(debug.roi)
    roi[debug.field_mask != 0] = (0, 160, 0)
    cand = bgr(debug.candidates // 2)
    for x, y, w, h in debug.raw_windows.tolist():
        cv2.rectangle(cand, (x, y), (x + w, y + h), (255, 128, 0), 1)
    for x, y, w, h in debug.blobs.tolist():
        cv2.rectangle(cand, (x, y), (x + w, y + h), (0, 165, 255), 1)
    dets = [] if detections is None else _check_dets(detections)
    tiles = [np.ascontiguousarray(img), bgr(debug.ball_mask), roi, cand, draw(img, dets)]
    for t, name in zip(tiles, ("input", "ball colour", "field hull", "candidates", "detections")):
        cv2.putText(t, name, (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 255, 255), 1)
    return np.hstack(tiles)
