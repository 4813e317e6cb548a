"""Tracker on synthetic trajectories: noise, dropouts (occlusions), false detections, reacquisition."""

from __future__ import annotations

import math
from typing import List, Optional, Tuple

import numpy as np
import pytest

from ahcc_native import Detection, Track, Tracker
from ahcc_native.stream.tracker import COASTING, LOST, TRACKING


def det(cx: float, cy: float, r: float = 12.0, score: float = 10.0) -> Detection:
    s = int(round(2 * r))
    return Detection(int(cx - r), int(cy - r), s, s, float(cx), float(cy), float(r), score)


def trajectory(n: int, start: Tuple[float, float] = (100.0, 200.0), v: Tuple[float, float] = (4.0, -1.5)) -> np.ndarray:
    t = np.arange(n, dtype=np.float64)[:, None]
    return np.asarray(start) + t * np.asarray(v)


@pytest.mark.parametrize("accel_std, v_tol", [(1.5, 1.5), (0.2, 0.5)])
def test_noisy_straight_line_converges_to_position_and_velocity(accel_std: float, v_tol: float) -> None:
    rng = np.random.default_rng(1)
    truth = trajectory(80)
    tr = Tracker(accel_std=accel_std)
    errs, vs = [], []
    for p in truth:
        z = p + rng.normal(0, 2.0, 2)
        t = tr.update([det(*z, r=12 + rng.normal(0, 1))])
        assert t.state == TRACKING
        errs.append(math.hypot(t.x - p[0], t.y - p[1]))
        vs.append((t.vx, t.vy))
    meas_err = 2.0 * math.sqrt(2)  # rms of the raw measurement error
    assert np.sqrt(np.mean(np.square(errs[20:]))) < 0.8 * meas_err  # the filter beats the raw detections
    # the default process noise (a ball can be kicked) lets the velocity follow the noise more
    assert t.vx == pytest.approx(4.0, abs=v_tol) and t.vy == pytest.approx(-1.5, abs=v_tol)
    assert np.mean(vs[40:], axis=0) == pytest.approx((4.0, -1.5), abs=0.3)
    assert t.r == pytest.approx(12.0, abs=1.0)
    assert t.hits == 80 and t.misses == 0 and t.frame == 80


def test_coasts_through_a_short_occlusion_and_keeps_the_track() -> None:
    truth = trajectory(40)
    tr = Tracker(max_coast=5)
    states: List[str] = []
    for i, p in enumerate(truth):
        t = tr.update([] if 20 <= i < 25 else [det(*p)])
        states.append(t.state)
        if 20 <= i < 25:
            assert t.matched is None and t.misses == i - 19
            # the prediction follows the motion while nothing is seen
            assert math.hypot(t.x - p[0], t.y - p[1]) < 2.0, (i, t)
    assert states[20:25] == [COASTING] * 5
    assert states[25] == TRACKING and t.hits == 35  # the same track, not a new one


def test_lost_after_max_coast_then_restarted_by_the_next_detection() -> None:
    truth = trajectory(30)
    tr = Tracker(max_coast=3)
    out = [tr.update([det(*p)] if i < 10 or i >= 20 else []) for i, p in enumerate(truth)]
    assert [t.state for t in out[10:13]] == [COASTING] * 3
    assert all(t.state == LOST and t.x is None and t.r is None for t in out[13:20])
    assert out[20].state == TRACKING and out[20].hits == 1  # a new track
    assert (out[20].x, out[20].y) == pytest.approx(tuple(truth[20]))


def test_false_detections_are_gated_out() -> None:
    rng = np.random.default_rng(7)
    truth = trajectory(60)
    tr = Tracker()
    for i, p in enumerate(truth):
        dets = [det(*p, score=5.0)]
        if i >= 10 and i % 3 == 0:  # a stronger false detection far away, listed first
            dets.insert(0, det(*(p + rng.uniform(60, 200, 2) * rng.choice([-1, 1], 2)), score=50.0))
        t = tr.update(dets)
        assert t.state == TRACKING
        if i >= 10:
            assert t.matched == len(dets) - 1, (i, t)
            assert math.hypot(t.x - p[0], t.y - p[1]) < 1.0


def test_false_detection_during_occlusion_does_not_capture_the_track() -> None:
    truth = trajectory(40)
    tr = Tracker(max_coast=5)
    for i, p in enumerate(truth):
        dets = [det(*p)] if not 20 <= i < 24 else [det(p[0] + 150, p[1] + 90)]
        t = tr.update(dets)
        if 20 <= i < 24:
            assert t.state == COASTING and t.matched is None
    assert t.state == TRACKING and t.hits == 36
    assert math.hypot(t.x - truth[-1][0], t.y - truth[-1][1]) < 1.0


def test_radius_gate_and_distance_gate() -> None:
    tr = Tracker(radius_ratio=1.5)
    for i in range(10):
        tr.update([det(100 + i, 100)])
    assert tr.update([det(110, 100, r=40.0)]).state == COASTING  # right place, implausible size
    assert tr.update([det(111, 100, r=13.0)]).state == TRACKING
    tr2 = Tracker(max_distance=3.0, gate=1e6)
    for i in range(10):
        tr2.update([det(100, 100)])
    assert tr2.update([det(105, 100)]).state == COASTING
    assert tr2.update([det(102, 100)]).state == TRACKING


def test_a_teleported_ball_is_reacquired_after_max_coast() -> None:
    tr = Tracker(max_coast=2)
    for _ in range(10):
        tr.update([det(100, 100)])
    out = [tr.update([det(400, 300)]) for _ in range(4)]
    assert [t.state for t in out[:2]] == [COASTING, COASTING]
    assert out[2].state == TRACKING and out[2].hits == 1 and (out[2].x, out[2].y) == (400.0, 300.0)


def test_dt_scales_the_prediction() -> None:
    tr = Tracker()
    for i in range(30):
        tr.update([det(10.0 * i, 50.0)])
    t = tr.update([], dt=3.0)
    assert t.state == COASTING and t.x == pytest.approx(290.0 + 30.0, abs=1.0)


def test_reset_and_track_property() -> None:
    tr = Tracker()
    assert tr.track.state == LOST
    tr.update([det(5, 5)])
    assert tr.track.state == TRACKING
    tr.reset()
    assert tr.track.state == LOST and tr.update([]).state == LOST


def test_to_dict_is_json_ready() -> None:
    import json

    tr = Tracker()
    d = tr.update([det(1, 2)]).to_dict()
    assert json.loads(json.dumps(d))["state"] == "tracking"
    assert json.loads(json.dumps(Tracker().update([]).to_dict()))["x"] is None


@pytest.mark.parametrize("kwargs, exc", [
    ({"max_coast": -1}, ValueError), ({"max_coast": 1.5}, TypeError), ({"gate": 0}, ValueError),
    ({"gate": float("nan")}, ValueError), ({"max_distance": -2.0}, ValueError), ({"radius_ratio": 0.5}, ValueError),
    ({"measurement_std": 0}, ValueError), ({"accel_std": "1"}, TypeError), ({"radius_alpha": 1.5}, ValueError),
    ({"init_velocity_std": True}, TypeError),
])
def test_bad_parameters(kwargs: dict, exc: type) -> None:
    with pytest.raises(exc, match=next(iter(kwargs))):
        Tracker(**kwargs)


@pytest.mark.parametrize("dets, dt, exc", [
    (None, 1.0, TypeError), ([(1, 2, 3)], 1.0, TypeError), ("x", 1.0, TypeError),
    ([Detection(0, 0, 4, 4, float("nan"), 1.0, 2.0, 1.0)], 1.0, ValueError),
    ([Detection(0, 0, 4, 4, 1.0, 1.0, -2.0, 1.0)], 1.0, ValueError),
    ([], 0.0, ValueError), ([], float("inf"), ValueError), ([], "1", TypeError),
])
def test_bad_update_arguments(dets: object, dt: object, exc: type) -> None:
    tr = Tracker()
    with pytest.raises(exc):
        tr.update(dets, dt)  # type: ignore[arg-type]
    assert tr.track.frame == 0  # a refused update changes nothing


def test_track_is_frozen() -> None:
    t: Track = Tracker().update([det(1, 1)])
    with pytest.raises(AttributeError):
        t.x = 3.0  # type: ignore[misc]
    _unused: Optional[float] = t.vx
