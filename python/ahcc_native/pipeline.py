"""The AHCC pipeline: field hull, ball-colour candidates, masked cascade, Hough-circle check.

Data flow of :meth:`Detector.detect` (DESIGN.md), each stage switchable with ``stages``:

1. ``"hull"``: the field-colour mask (``field``, default ``PROFILES["field"]``) -> :func:`field_hull` (cleanup, largest
   regions, filled convex hull, ``margin``) = the region of interest. An empty hull (no field in view)
   means no restriction: the whole frame.
2. ``"hsv"``: ball-colour mask (``profile``; ``"auto"`` picks indoor/outdoor by median V) AND the
   region of interest = candidate pixels; 8-connected blobs of at least ``min_blob_area`` pixels are
   the candidates. Each blob's box grown by half its size (a ball's colour blob may cover only part
   of the ball, e.g. a patterned ball) is a region: the cascade scans the windows that lie inside a
   region (as on a crop of it) with sizes ``[max(int(0.75 * shorter side), 2 * min_radius),
   min(2 * longer side, 2 * max_radius)]`` of that blob, all regions in one pyramid
   (``Cascade.detect_in_regions``). The candidate mask (``DebugInfo.candidates``) is the union of the
   grown boxes. No blob, or none whose sizes allow a window: no detection, no cascade call.
   Without ``"hsv"`` the cascade runs on the region of interest (or the whole frame), sizes
   ``[2 * min_radius, 2 * max_radius]``.
3. ``"cascade"``: the cascade's raw windows (``min_neighbors=0``, regions or mask as above), sorted by
   ``(w, h, y, x)``, grouped with ``group_rectangles(raw, min_neighbors, 0.2)`` and clipped to the frame; a window's ``neighbours`` is
   the number of raw windows similar to it (OpenCV's eps=0.2 rule). Without ``"cascade"`` the windows
   are the candidate blobs' boxes made square (needs ``"hsv"``), neighbours 1.
4. ``"hough"``: in each window's grey patch (grown by a quarter of the window on each side, clipped),
   ``hough_circles(patch, 1, patch side, hough_param1, hough_param2, w // 4, 3 * w // 4)``; the first
   circle (strongest) whose centre lies inside the window confirms it, others are dropped.

Score: ``neighbours * (1 + support)`` where ``support`` in [0, 1] is the fraction of 64 points on the
confirming circle that lie on a Canny edge (thresholds ``hough_param1 / 2``, ``hough_param1``, dilated
3x3) of the patch; without ``"hough"`` the score is ``neighbours``. Detections are sorted by score,
then by ``(y, x)``; ``cx, cy, r`` are the circle's (frame coordinates) or the window's centre and
half its width.
"""

from __future__ import annotations

import math
import numbers
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple, Union, overload

import cv2
import numpy as np

from ._validate import check_image, check_int, check_scale_factor
from .color import HsvProfile, PROFILES, auto_profile, get_profile

__all__ = ["Detection", "DebugInfo", "Detector", "Kernels", "STAGES", "DEFAULT_MODEL", "detect", "draw", "panel"]

STAGES = ("hull", "hsv", "cascade", "hough")
#: The bundled model that ``detect(frame)`` and ``Detector()`` run (see ``ahcc_native.models()``).
DEFAULT_MODEL_NAME = "orange"
DEFAULT_MODEL = Path(__file__).resolve().parent / "models" / "ball_orange.xml"
GROUP_EPS = 0.2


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

    ``ball_mask``: ball colour (zeros when ``"hsv"`` is off); ``field_mask``: field colour; ``roi``: the
    filled hull plus margin (all 255 when ``"hull"`` is off or no field is seen); ``candidates``: the
    mask the cascade ran with (all 255 when nothing restricts it); ``blobs``: int32 (N, 4) candidate
    boxes; ``raw_windows``: the cascade's ungrouped windows; ``windows``: grouped windows before the
    Hough check; ``profile``: the ball-colour profile used.
    """

    profile: HsvProfile
    ball_mask: np.ndarray
    field_mask: np.ndarray
    roi: np.ndarray
    candidates: np.ndarray
    blobs: np.ndarray
    raw_windows: np.ndarray
    windows: np.ndarray


@dataclass(frozen=True)
class Kernels:
    """The kernels a pipeline runs on: the native ones, or the NumPy references (reference/pipeline.py)."""

    cascade: Callable[[str], Any]
    hsv_mask: Callable[[np.ndarray, Tuple[int, int, int], Tuple[int, int, int]], np.ndarray]
    field_hull: Callable[..., np.ndarray]
    hough_circles: Callable[..., np.ndarray]
    bgr_to_gray: Callable[[np.ndarray], np.ndarray]
    group_rectangles: Callable[[np.ndarray, int, float], np.ndarray]


def native_kernels() -> Kernels:
    from .cascade import CascadeClassifier
    from .field import field_hull
    from .hough import hough_circles
    from .kernels import bgr_to_gray, group_rectangles, hsv_mask

    return Kernels(CascadeClassifier, hsv_mask, field_hull, hough_circles, bgr_to_gray, group_rectangles)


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


def _similar_counts(groups: np.ndarray, raw: np.ndarray, eps: float) -> np.ndarray:
    """For each group rectangle, the raw windows similar to it (OpenCV's SimilarRects rule)."""
    if len(groups) == 0:
        return np.zeros(0, np.int64)
    g = groups.astype(np.float64)[:, None, :]
    r = raw.astype(np.float64)[None, :, :]
    delta = eps * (np.minimum(g[..., 2], r[..., 2]) + np.minimum(g[..., 3], r[..., 3])) * 0.5
    ok = ((np.abs(g[..., 0] - r[..., 0]) <= delta) & (np.abs(g[..., 1] - r[..., 1]) <= delta)
          & (np.abs(g[..., 0] + g[..., 2] - r[..., 0] - r[..., 2]) <= delta)
          & (np.abs(g[..., 1] + g[..., 3] - r[..., 1] - r[..., 3]) <= delta))
    counts: np.ndarray = np.maximum(ok.sum(axis=1), 1)
    return counts


def _clip(rects: np.ndarray, shape: Tuple[int, int]) -> np.ndarray:
    r = np.asarray(rects, np.int64).reshape(-1, 4)
    x0, y0 = np.maximum(r[:, 0], 0), np.maximum(r[:, 1], 0)
    x1, y1 = np.minimum(r[:, 0] + r[:, 2], shape[1]), np.minimum(r[:, 1] + r[:, 3], shape[0])
    out = np.stack([x0, y0, x1 - x0, y1 - y0], axis=1)
    return out[(out[:, 2] > 0) & (out[:, 3] > 0)].astype(np.int32)


# Angles and their cos/sin from the C library (math.cos), exactly as the native pipeline computes them.
_CIRCLE_COS_SIN = [(math.cos(k * (2.0 * math.pi / 64.0)), math.sin(k * (2.0 * math.pi / 64.0))) for k in range(64)]


def _circle_support(patch: np.ndarray, cx: float, cy: float, r: float, param1: float) -> float:
    edges = cv2.Canny(np.ascontiguousarray(patch), max(param1 / 2.0, 1.0), param1)
    edges = cv2.dilate(edges, np.ones((3, 3), np.uint8))
    hits = 0
    for c, s in _CIRCLE_COS_SIN:
        x, y = round(cx + r * c), round(cy + r * s)  # half to even
        hits += bool(0 <= x < patch.shape[1] and 0 <= y < patch.shape[0] and edges[y, x])
    return hits / 64.0


def _sized(raw: np.ndarray, regions: Sequence[Tuple[int, int, int, int, int, int]]) -> np.ndarray:
    """The raw windows (clipped to the frame, as the engine returns them) that lie inside a blob's
    box ``[x0, x1) x [y0, y1)`` whose sizes ``[lo, hi]`` admit the window (width and height): what
    ``Cascade.detect_in_regions`` scans."""
    if len(raw) == 0:
        return raw
    r = raw.astype(np.int64)
    keep = np.zeros(len(raw), bool)
    for x0, y0, x1, y1, lo, hi in regions:
        keep |= ((r[:, 0] >= x0) & (r[:, 1] >= y0) & (r[:, 0] + r[:, 2] <= x1) & (r[:, 1] + r[:, 3] <= y1)
                 & (r[:, 2] >= lo) & (r[:, 2] <= hi) & (r[:, 3] >= lo) & (r[:, 3] <= hi))
    out: np.ndarray = raw[keep]
    return out


def _blobs(cand: np.ndarray, min_area: int) -> np.ndarray:
    """8-connected blobs of at least ``min_area`` pixels as (x, y, w, h), sorted by (y, x, w, h)
    (label numbering differs between labelling algorithms; this order does not)."""
    n, _, stats, _ = cv2.connectedComponentsWithStats(cand, connectivity=8, ltype=cv2.CV_32S)
    boxes = [tuple(int(v) for v in stats[i, :4]) for i in range(1, n) if stats[i, cv2.CC_STAT_AREA] >= min_area]
    boxes.sort(key=lambda b: (b[1], b[0], b[2], b[3]))
    return np.asarray(boxes, np.int32).reshape(-1, 4)


class Detector:
    """The AHCC ball detector (see the module docstring for the data flow and the score).

    Args:
        cascade: a cascade XML path, or None for the bundled model ``model``.
        model: a bundled model's name (``ahcc_native.models()``), or None for the default
            (``DEFAULT_MODEL_NAME``); not together with ``cascade``.
        profile: ball colour: ``"auto"`` (indoor/outdoor per frame by median V), a name in
            ``PROFILES`` or an :class:`HsvProfile`; None means the bundled model's own profile
            (``"auto"`` with a ``cascade`` file).
        stages: a subset of ``("hull", "hsv", "cascade", "hough")`` with ``"cascade"`` or ``"hsv"``.
        tolerance: HSV profile widening (``HsvProfile.widened``), in [0, 1].
        scale_factor, min_neighbors: the cascade's.
        min_radius, max_radius: plausible ball radii in pixels (the cascade's size limits are twice).
        num_threads: the cascade's worker threads.
        margin: the field hull's dilation; min_blob_area: the smallest candidate blob (pixels).
        hough_param1, hough_param2: Canny high threshold and accumulator threshold of the Hough check.
        field: the field colour of the hull stage: a name in ``PROFILES`` or an :class:`HsvProfile`
            (default ``"field"``); a wrapping hue is allowed.
    """

    def __init__(
        self,
        cascade: Optional[Union[str, "Path"]] = None,
        profile: Optional[Union[str, HsvProfile]] = None,
        stages: Sequence[str] = STAGES,
        tolerance: float = 0.0,
        scale_factor: float = 1.1,
        min_neighbors: int = 3,
        min_radius: int = 6,
        max_radius: int = 160,
        num_threads: int = 1,
        margin: int = 16,
        min_blob_area: int = 12,
        hough_param1: float = 100.0,
        hough_param2: float = 15.0,
        model: Optional[str] = None,
        field: Union[str, HsvProfile] = "field",
        _kernels: Optional[Kernels] = None,
    ) -> None:
        self._native = _kernels is None
        self._k = _kernels if _kernels is not None else native_kernels()
        if cascade is not None and not isinstance(cascade, (str, Path)):
            raise TypeError(f"cascade must be None or a path, got {type(cascade).__name__}")
        if model is not None and cascade is not None:
            raise ValueError("pass either cascade (a file) or model (a bundled model's name), not both")
        if cascade is None:
            from .registry import model_info

            info = model_info(DEFAULT_MODEL_NAME if model is None else model)
            self.model: Optional[str] = info.name
            self.cascade_path = str(info.path)
            if profile is None:
                profile = info.profile
        else:
            self.model = None
            self.cascade_path = str(cascade)
        if profile is None:
            profile = "auto"
        if isinstance(profile, str) and profile != "auto":
            get_profile(profile)
        elif not isinstance(profile, (str, HsvProfile)):
            raise TypeError(f"profile must be 'auto', a profile name or an HsvProfile, got {type(profile).__name__}")
        self.profile = profile
        self.stages = check_stages(stages)
        self.tolerance = _real("tolerance", tolerance, 0.0, 1.0)
        self.scale_factor = check_scale_factor("scale_factor", scale_factor)
        self.min_neighbors = check_int("min_neighbors", min_neighbors, minimum=0)
        self.min_radius = check_int("min_radius", min_radius, minimum=1)
        self.max_radius = check_int("max_radius", max_radius, minimum=1)
        if self.max_radius < self.min_radius:
            raise ValueError(f"max_radius must be >= min_radius ({self.min_radius}), got {self.max_radius}")
        if self.max_radius > 1_000_000:
            raise ValueError(f"max_radius must be <= 1000000, got {self.max_radius}")
        self.num_threads = check_int("num_threads", num_threads, minimum=1)
        self.margin = check_int("margin", margin, minimum=0)
        self.min_blob_area = check_int("min_blob_area", min_blob_area, minimum=1)
        self.hough_param1 = _real("hough_param1", hough_param1, 1.0, 1e6)
        self.hough_param2 = _real("hough_param2", hough_param2, 1.0, 1e6)
        if isinstance(field, str):
            if field not in PROFILES:
                raise ValueError(f"field: profile {field!r} is unknown; known profiles: {', '.join(sorted(PROFILES))}")
            self.field = PROFILES[field]
        elif isinstance(field, HsvProfile):
            self.field = field
        else:
            raise TypeError(f"field must be a profile name or an HsvProfile, got {type(field).__name__}")
        self._clf = self._k.cascade(self.cascade_path) if "cascade" in self.stages else None

    def __repr__(self) -> str:
        return f"Detector({self.cascade_path!r}, profile={self.profile!r}, stages={self.stages!r})"

    def ball_profile(self, frame: np.ndarray) -> HsvProfile:
        if isinstance(self.profile, HsvProfile):
            return self.profile.widened(self.tolerance)
        if self.profile == "auto":
            return auto_profile(frame, self.tolerance)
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
        if self._native:
            return self._detect_native(img, prof, bool(debug))
        return self._detect_python(img, prof, bool(debug))

    def _detect_native(self, img: np.ndarray, prof: HsvProfile, debug: bool) -> Any:
        from . import _core
        from ._layout import rows_contiguous

        fp = self.field
        st = self.stages
        arr, info = _core.detect_balls(
            rows_contiguous(img), None if self._clf is None else self._clf._impl, "hull" in st, "hsv" in st,
            "cascade" in st, "hough" in st, prof.lower, prof.upper, fp.lower, fp.upper, self.margin, self.min_radius,
            self.max_radius, self.min_blob_area, self.scale_factor, self.min_neighbors, self.num_threads,
            self.hough_param1, self.hough_param2, debug)
        dets = [Detection(int(x), int(y), int(w), int(h), cx, cy, r, score) for x, y, w, h, cx, cy, r, score in arr.tolist()]
        if not debug:
            return dets
        assert info is not None
        H, W = img.shape[:2]

        def mask(m: Optional[np.ndarray], fill: int) -> np.ndarray:
            return np.full((H, W), fill, np.uint8) if m is None else m

        return dets, DebugInfo(prof, mask(info["ball_mask"], 0), mask(info["field_mask"], 0), mask(info["roi"], 255),
                               mask(info["candidates"], 255), info["blobs"], info["raw_windows"], info["windows"])

    def _detect_python(self, img: np.ndarray, prof: HsvProfile, debug: bool) -> Any:
        """The same data flow, stage by stage in Python on ``self._k`` (the reference pipeline runs this
        on the NumPy kernels; the native path must give exactly its results)."""
        k = self._k
        H, W = img.shape[:2]
        full = np.full((H, W), 255, np.uint8)
        zeros = np.zeros((H, W), np.uint8)
        empty = np.zeros((0, 4), np.int32)
        gray = k.bgr_to_gray(img)
        green, roi = zeros, full
        if "hull" in self.stages:
            fp = self.field
            green = k.hsv_mask(img, fp.lower, fp.upper)
            hull = k.field_hull(green, self.margin)
            if hull.any():
                roi = hull
        lo_s, hi_s = 2 * self.min_radius, 2 * self.max_radius
        ball, blobs = zeros, empty
        regions: List[Tuple[int, int, int, int, int, int]] = []  # per blob: box x0, y0, x1, y1 and sizes lo, hi
        cand: Optional[np.ndarray] = None if roi is full else roi
        sizes: Optional[Tuple[int, int]] = (lo_s, hi_s)
        if "hsv" in self.stages:
            ball = k.hsv_mask(img, prof.lower, prof.upper)
            cmask = ball if roi is full else cv2.bitwise_and(ball, roi)
            blobs = _blobs(cmask, self.min_blob_area)
            cand = np.zeros((H, W), np.uint8)
            for x, y, w, h in blobs.tolist():
                gx, gy = (w + 1) // 2, (h + 1) // 2
                x0, y0, x1, y1 = max(x - gx, 0), max(y - gy, 0), min(x + w + gx, W), min(y + h + gy, H)
                cand[y0:y1, x0:x1] = 255
                lo_b, hi_b = max(int(0.75 * min(w, h)), lo_s), min(2 * max(w, h), hi_s)
                if lo_b <= hi_b:
                    regions.append((x0, y0, x1, y1, lo_b, hi_b))
            sizes = (min(r[4] for r in regions), max(r[5] for r in regions)) if regions else None
        raw = empty
        if "cascade" in self.stages:
            assert self._clf is not None
            if sizes is None:
                windows, neigh = empty, np.zeros(0, np.int64)
            else:
                lo, hi = sizes
                raw = np.asarray(self._clf.detect_multi_scale(gray, self.scale_factor, 0, (lo, lo), (hi, hi), cand,
                                                              self.num_threads), np.int32).reshape(-1, 4)
                if "hsv" in self.stages:
                    raw = _sized(raw, regions)
                raw = raw[np.lexsort((raw[:, 0], raw[:, 1], raw[:, 3], raw[:, 2]))] if len(raw) else raw
                windows = _clip(k.group_rectangles(raw, self.min_neighbors, GROUP_EPS), (H, W)) if len(raw) else empty
                neigh = _similar_counts(windows, raw, GROUP_EPS)
        else:
            sq = []
            for x, y, w, h in blobs.tolist():
                s = max(w, h)
                sq.append((x + w // 2 - s // 2, y + h // 2 - s // 2, s, s))
            windows = _clip(np.asarray(sq, np.int32).reshape(-1, 4), (H, W))
            neigh = np.ones(len(windows), np.int64)
        dets: List[Detection] = []
        for (x, y, w, h), n in zip(windows.tolist(), neigh.tolist()):
            if "hough" not in self.stages:
                dets.append(Detection(x, y, w, h, x + w / 2.0, y + h / 2.0, w / 2.0, float(n)))
                continue
            m = max(w // 4, 1)
            px, py = max(x - m, 0), max(y - m, 0)
            patch = gray[py:min(y + h + m, H), px:min(x + w + m, W)]
            side = max(patch.shape)
            circles = k.hough_circles(np.ascontiguousarray(patch), 1.0, float(side), self.hough_param1, self.hough_param2,
                                      max(w // 4, 1), max(3 * w // 4, 2))
            for c in np.asarray(circles, np.float32).reshape(-1, 3).tolist():
                fx, fy = px + c[0], py + c[1]
                if x <= fx < x + w and y <= fy < y + h:
                    sup = _circle_support(patch, c[0], c[1], c[2], self.hough_param1)
                    dets.append(Detection(x, y, w, h, float(fx), float(fy), float(c[2]), float(n) * (1.0 + sup)))
                    break
        dets.sort(key=lambda d: (-d.score, d.y, d.x))
        if not debug:
            return dets
        info = DebugInfo(prof, ball, green, roi, cand if cand is not None else full, blobs, raw, windows)
        return dets, info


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
