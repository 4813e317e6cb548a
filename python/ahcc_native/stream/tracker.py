"""Ball tracking: a constant-velocity Kalman filter over the best detection of each frame.

Model (units: pixels and frames; ``dt`` is the number of frames since the last update, 1 by default):

* state ``s = (x, y, vx, vy)``, transition ``F = [[1, 0, dt, 0], [0, 1, 0, dt], [0, 0, 1, 0], [0, 0, 0, 1]]``;
* process noise: white acceleration of standard deviation ``accel_std`` (px/frame^2) per axis,
  ``Q = accel_std^2 * g g^T`` with ``g = (dt^2 / 2, dt)`` for each axis;
* measurement ``z = (cx, cy)`` of a :class:`~ahcc_native.pipeline.detector.Detection`, ``H = [I 0]``,
  ``R = measurement_std^2 I``;
* a new track starts at the measurement with zero velocity, position variance ``measurement_std^2``
  and velocity variance ``init_velocity_std^2``.

Association, each frame: predict, then take the detections in their given order (best first, as
:func:`ahcc_native.detect` returns them) and use the first one that passes every gate:

* Mahalanobis: ``d^2 = (z - H s)^T S^-1 (z - H s) <= gate`` with ``S = H P H^T + R`` (``gate`` is a
  chi-square quantile with 2 degrees of freedom: 9.21 is 99 %);
* distance: the pixel distance to the prediction ``<= max_distance`` (``None``: no such gate);
* radius: ``1 / radius_ratio <= r / r_track <= radius_ratio`` (``None``: no such gate).

A gated detection updates the filter (state ``"tracking"``); a frame without one is a miss: the
track coasts on its prediction (state ``"coasting"``) for up to ``max_coast`` consecutive missed
frames, then it is dropped (state ``"lost"``). With no track, the best detection starts one at once.
The radius is smoothed exponentially, ``r <- r + radius_alpha * (r_det - r)``, and held while coasting.

Implementation: F, Q, H and R act on each axis alone and a new track starts with the axes
uncorrelated, so the x-y covariances stay exactly zero and the 4-state filter is two 2-state filters,
``(x, vx)`` and ``(y, vy)``, run here in plain floats (``S`` is diagonal; the update keeps the Joseph form).
On a robot the tracker runs once per frame beside the detector, and NumPy's per-call cost on 4x4
matrices (about 0.4 ms a frame) was a tenth of the detector's time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, Optional, Sequence, Tuple


from .._internal.validate import check_int, check_positive_real
from ..pipeline.detector import Detection, _check_dets

__all__ = ["Track", "Tracker", "TRACKING", "COASTING", "LOST"]

TRACKING = "tracking"
COASTING = "coasting"
LOST = "lost"


@dataclass(frozen=True)
class Track:
    """The tracker's output for one frame.

    ``state``: ``"tracking"`` (updated by a detection this frame), ``"coasting"`` (predicted only) or
    ``"lost"`` (no track; position, velocity and radius are None). ``x, y``: ball centre (px);
    ``vx, vy``: velocity (px per frame); ``r``: smoothed radius (px). ``matched``: index of the
    detection that updated the track this frame, or None. ``hits``: detections used since the track
    started; ``misses``: consecutive frames without one; ``frame``: frames seen by the tracker.
    """

    state: str
    x: Optional[float]
    y: Optional[float]
    vx: Optional[float]
    vy: Optional[float]
    r: Optional[float]
    matched: Optional[int]
    hits: int
    misses: int
    frame: int

    def to_dict(self) -> Dict[str, Any]:
        def rnd(v: Optional[float]) -> Optional[float]:
            return None if v is None else round(v, 3)

        return {"state": self.state, "x": rnd(self.x), "y": rnd(self.y), "vx": rnd(self.vx), "vy": rnd(self.vy),
                "r": rnd(self.r), "matched": self.matched, "hits": self.hits, "misses": self.misses}


class _Axis:
    """One axis of the filter: position ``p``, velocity ``v`` and their covariance
    ``[[ppos, pcross], [pcross, pvel]]``."""

    __slots__ = ("p", "v", "ppos", "pcross", "pvel")

    def __init__(self, p: float, ppos: float, pvel: float) -> None:
        self.p, self.v = float(p), 0.0
        self.ppos, self.pcross, self.pvel = ppos, 0.0, pvel

    def predict(self, dt: float, accel_var: float) -> None:
        """s <- F s, P <- F P F^T + Q with F = [[1, dt], [0, 1]], Q = accel_var * g g^T, g = (dt^2 / 2, dt)."""
        g0, g1 = dt * dt / 2.0, dt
        self.p += dt * self.v
        a, b, c = self.ppos, self.pcross, self.pvel
        self.ppos = a + dt * b + dt * (b + dt * c) + accel_var * g0 * g0
        self.pcross = b + dt * c + accel_var * g0 * g1
        self.pvel = c + accel_var * g1 * g1

    def correct(self, z: float, r: float) -> None:
        """Kalman update with measurement z of the position (variance r), Joseph form."""
        a, b, c = self.ppos, self.pcross, self.pvel
        s = a + r
        k0, k1 = a / s, b / s
        innov = z - self.p
        self.p += k0 * innov
        self.v += k1 * innov
        m = 1.0 - k0  # I - K H = [[m, 0], [-k1, 1]]
        self.ppos = m * a * m + k0 * r * k0
        self.pcross = -m * a * k1 + m * b + k0 * r * k1
        self.pvel = k1 * a * k1 - 2.0 * k1 * b + c + k1 * r * k1


def _optional_positive(name: str, value: object) -> Optional[float]:
    return None if value is None else check_positive_real(name, value)


class Tracker:
    """A single-ball tracker (see the module docstring for the model and the gates).

    Args:
        max_coast: frames a track may go without a detection before it is lost (>= 0).
        gate: Mahalanobis gate, a chi-square(2) quantile (> 0; 9.21 = 99 %).
        max_distance: pixel distance gate around the prediction, or None.
        radius_ratio: allowed radius ratio between a detection and the track (>= 1), or None.
        measurement_std: detection centre noise (px, > 0).
        accel_std: process noise, acceleration (px/frame^2, > 0).
        init_velocity_std: velocity uncertainty of a new track (px/frame, > 0).
        radius_alpha: radius smoothing factor in (0, 1].
    """

    def __init__(
        self,
        max_coast: int = 5,
        gate: float = 9.21,
        max_distance: Optional[float] = None,
        radius_ratio: Optional[float] = 2.0,
        measurement_std: float = 2.0,
        accel_std: float = 1.5,
        init_velocity_std: float = 15.0,
        radius_alpha: float = 0.3,
    ) -> None:
        self.max_coast = check_int("max_coast", max_coast, minimum=0)
        self.gate = check_positive_real("gate", gate)
        self.max_distance = _optional_positive("max_distance", max_distance)
        self.radius_ratio = _optional_positive("radius_ratio", radius_ratio)
        if self.radius_ratio is not None and self.radius_ratio < 1.0:
            raise ValueError(f"radius_ratio must be >= 1 or None, got {self.radius_ratio!r}")
        self.measurement_std = check_positive_real("measurement_std", measurement_std)
        self.accel_std = check_positive_real("accel_std", accel_std)
        self.init_velocity_std = check_positive_real("init_velocity_std", init_velocity_std)
        self.radius_alpha = check_positive_real("radius_alpha", radius_alpha)
        if self.radius_alpha > 1.0:
            raise ValueError(f"radius_alpha must be in (0, 1], got {self.radius_alpha!r}")
        self._R = self.measurement_std ** 2
        self.reset()

    def __repr__(self) -> str:
        return (f"Tracker(max_coast={self.max_coast}, gate={self.gate}, max_distance={self.max_distance}, "
                f"radius_ratio={self.radius_ratio})")

    def reset(self) -> None:
        """Forget the track (the next detection starts a new one)."""
        self._axes: Optional[Tuple[_Axis, _Axis]] = None
        self._r = 0.0
        self._hits = 0
        self._misses = 0
        self._frame = 0
        self._last = Track(LOST, None, None, None, None, None, None, 0, 0, 0)

    @property
    def track(self) -> Track:
        """The result of the last :meth:`update` (``"lost"`` before the first)."""
        return self._last

    def _start(self, d: Detection) -> None:
        pv, vv = self.measurement_std ** 2, self.init_velocity_std ** 2
        self._axes = (_Axis(d.cx, pv, vv), _Axis(d.cy, pv, vv))
        self._r = d.r
        self._hits, self._misses = 1, 0

    def _predict(self, dt: float) -> None:
        assert self._axes is not None
        q = self.accel_std ** 2
        for a in self._axes:
            a.predict(dt, q)

    def gated(self, d: Detection) -> bool:
        """Whether detection ``d`` passes the gates around the current (predicted) track."""
        if self._axes is None:
            return True
        ax, ay = self._axes
        ix, iy = d.cx - ax.p, d.cy - ay.p
        d2 = ix * ix / (ax.ppos + self._R) + iy * iy / (ay.ppos + self._R)
        if d2 > self.gate:
            return False
        if self.max_distance is not None and math.hypot(ix, iy) > self.max_distance:
            return False
        if self.radius_ratio is not None and self._r > 0:
            q = d.r / self._r
            if not (1.0 / self.radius_ratio <= q <= self.radius_ratio):
                return False
        return True

    def _correct(self, d: Detection) -> None:
        assert self._axes is not None
        self._axes[0].correct(d.cx, self._R)
        self._axes[1].correct(d.cy, self._R)
        self._r += self.radius_alpha * (d.r - self._r)
        self._hits += 1
        self._misses = 0

    def update(self, detections: Sequence[Detection], dt: float = 1.0) -> Track:
        """Advance by ``dt`` frames and use the best gated detection of this frame (a list, best first;
        empty for a frame without detections). Returns the new :class:`Track`.

        Raises:
            TypeError: ``detections`` is not a list/tuple of Detection, or ``dt`` is not a number.
            ValueError: a detection with a non-finite or negative centre/radius, or ``dt`` not > 0.
        """
        dets = _check_dets(detections)
        dt = check_positive_real("dt", dt)
        for i, d in enumerate(dets):
            if not (math.isfinite(d.cx) and math.isfinite(d.cy) and math.isfinite(d.r)) or d.r < 0:
                raise ValueError(f"detections[{i}] must have a finite centre and a radius >= 0, got "
                                 f"cx={d.cx!r}, cy={d.cy!r}, r={d.r!r}")
        self._frame += 1
        matched: Optional[int] = None
        if self._axes is None:
            if dets:
                self._start(dets[0])
                matched = 0
        else:
            self._predict(dt)
            for i, d in enumerate(dets):
                if self.gated(d):
                    self._correct(d)
                    matched = i
                    break
            if matched is None:
                self._misses += 1
                if self._misses > self.max_coast:
                    self._axes = None
                    # a detection that failed the gates of the track just dropped starts the next one
                    if dets:
                        self._start(dets[0])
                        matched = 0
        if self._axes is None:
            self._last = Track(LOST, None, None, None, None, None, None, 0, self._misses, self._frame)
            self._misses = 0
        else:
            x, y, vx, vy = self._axes[0].p, self._axes[1].p, self._axes[0].v, self._axes[1].v
            state = TRACKING if matched is not None else COASTING
            self._last = Track(state, x, y, vx, vy, float(self._r), matched, self._hits, self._misses, self._frame)
        return self._last
