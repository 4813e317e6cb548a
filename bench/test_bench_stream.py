"""Streams, tracking and the ROS node: decoding, tracking, video throughput and end-to-end ROS latency.

* ``stream`` / ``tracker`` groups (quick, part of ``make test``'s bench smoke): ``image_from_ros`` on a
  640x480 frame, one ``Tracker.update``.
* ``test_video_throughput`` (``ratio``): a 640x480 MJPG clip recorded here from the 23 orange_ball
  frames (rotated to landscape, each used 4 times), read from disk and detected frame by frame with
  ``ahcc_native.stream.sources.run`` (detector + tracker, no output), single-threaded. Target (issue 6):
  >= 100 frames per second. Records ``out/bench/video_throughput.json``.
* ``test_ros_latency`` (``ratio``): a real rosmaster on 127.0.0.1, the node (``python -m
  ahcc_native.stream.ros``, defaults), and a probe node that publishes the same frames as ``sensor_msgs/Image``
  bgr8 at 30 fps for 10 s (the 23 orange_ball frames upright, 480x640: a 640x480 frame's pixels) and
  timestamps every ``/ahcc/ball`` message it gets back. Latency =
  receive time - publish time (same clock, matched by header stamp); dropped = frames without a ball
  message. Target (issue 6): p95 < 10 ms. Records ``out/bench/ros_latency.json``. The same with the
  C++ node (``--native``; issue 17's target: p95 <= 4 ms, nothing dropped): ``out/bench/ros_latency_native.json``.
* ``test_native_node_survives_malformed_messages`` (``ratio``): 1,000 malformed messages (four
  kinds) at 200 per second to the C++ node, then real frames in lockstep: every real frame is
  answered, every message is counted, SIGTERM ends it with status 0 and its counters.
* ``test_native_node_rss_over_100k_frames`` (``ratio``): the C++ node's RSS after 1,000 frames and
  after 110,000 more (80x60 frames at 2,500 per second): growth within 1 MB (issue 17).
  Records ``out/bench/ros_native_rss.json``.

These frames are used for speed only (no accuracy is scored on them).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import List

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.stream.sources import image_from_ros, run
from benchlib import ROOT, record, vga_frames

sys.path.insert(0, str(ROOT / "tests"))
from support import SHARED_DATA, needs_shared_data  # noqa: E402

ORANGE = SHARED_DATA / "orange_ball" / "images"


def orange_vga() -> List[Path]:
    return sorted(ORANGE.glob("*.jpg"))


@pytest.mark.parametrize("encoding", ["bgr8", "rgb8", "mono8"])
def test_image_from_ros(benchmark, encoding: str) -> None:
    benchmark.group = "stream"
    img = next(iter(vga_frames().values()))
    if encoding == "rgb8":
        img = np.ascontiguousarray(img[..., ::-1])
    elif encoding == "mono8":
        img = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    data = img.tobytes()
    out = benchmark(lambda: image_from_ros(encoding, 480, 640, 640 * (1 if img.ndim == 2 else 3), data))
    assert out.shape == (480, 640, 3)


def test_tracker_update(benchmark) -> None:
    benchmark.group = "tracker"
    tr = an.Tracker()
    dets = [an.Detection(90, 90, 20, 20, 100.0, 100.0, 10.0, 5.0), an.Detection(300, 90, 20, 20, 310.0, 100.0, 10.0, 9.0)]
    out = benchmark(lambda: tr.update(dets))
    assert out.state == "tracking"


def _clip(path: Path, repeat: int = 4) -> int:
    vw = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"MJPG"), 30.0, (640, 480))
    assert vw.isOpened()
    n = 0
    for _ in range(repeat):
        for f in orange_vga():
            vw.write(cv2.rotate(cv2.imread(str(f)), cv2.ROTATE_90_CLOCKWISE))
            n += 1
    vw.release()
    return n


@needs_shared_data
@pytest.mark.ratio
def test_video_throughput(tmp_path: Path) -> None:
    clip = tmp_path / "orange_640x480.avi"
    n = _clip(clip)
    det = an.Detector(num_threads=1)
    t = time.perf_counter()
    cap = cv2.VideoCapture(str(clip))
    k = 0
    while cap.read()[0]:
        k += 1
    cap.release()
    read_fps = k / (time.perf_counter() - t)
    run([str(clip)], det, max_frames=10, log=None)  # warm-up
    s = run([str(clip)], det, log=None)
    assert s["frames"] == n == k
    fps = float(s["fps"])
    record("video_throughput", {
        "data": "orange_ball, all 23 frames (speed only), rotated to 640x480, MJPG .avi, each frame 4 times",
        "frames": n, "fps": round(fps, 1), "read_only_fps": round(read_fps, 1),
        "median_ms": s["median_ms"], "model": Path(det.cascade_path).name, "threads": 1, "target_fps": 100,
        "note": "reading (JPEG decode) and detect() share the time"})
    assert fps >= 100, f"{fps:.1f} frames per second (read + detect + track), target 100"


@needs_shared_data
@pytest.mark.ratio
@pytest.mark.parametrize("kind", ["python", "native"])
def test_ros_latency(kind: str) -> None:
    from ros_support import RosMaster, native_missing, node_output, ros_available, run_probe, start_node, stop_node

    reason = ros_available() or (native_missing() if kind == "native" else None)
    if reason:
        pytest.skip(reason)
    target = 10.0 if kind == "python" else 4.0
    # upright, as the camera took them (480x640: the pixels of a 640x480 frame); the default model's
    # cascade, trained on upright balls, finds almost none of them turned by 90 degrees
    frames = [{"path": str(f), "rotate": None, "tag": f.name} for f in orange_vga()]
    n = 300
    plan_frames = (frames * (n // len(frames) + 1))[:n]
    with RosMaster() as m:
        node = start_node(m, [], kind=kind)
        try:
            res = run_probe(m, {"image_topic": "/camera/image_raw", "ball_topic": "/ahcc/ball", "ack_topic": None,
                                "mode": "rate", "fps": 30.0, "timeout": 3.0, "frames": plan_frames})
        finally:
            rc = stop_node(node)
        out = node_output(m)
    assert rc == 0, out
    import json

    summary = [json.loads(s)["ahcc_ros"] for s in out["out"].splitlines() if s.startswith('{"ahcc_ros"')][0]
    sent = {s["stamp_ns"]: s["t"] for s in res["sent"]}
    lat = [1e3 * (b["t"] - sent[b["stamp_ns"]]) for b in res["balls"] if b["stamp_ns"] in sent]
    answered = len({b["stamp_ns"] for b in res["balls"]})
    span = res["sent"][-1]["t"] - res["sent"][0]["t"]
    p50, p95 = (float(np.percentile(lat, q)) for q in (50, 95)) if lat else (float("nan"),) * 2
    record("ros_latency" if kind == "python" else "ros_latency_native", {"node": kind,
        "data": "orange_ball, all 23 frames (speed only), upright 480x640, bgr8, cycled",
        "frames_sent": len(sent), "publish_fps": round((len(sent) - 1) / span, 2), "ball_messages": len(lat),
        "latency_ms_median": round(p50, 2), "latency_ms_p95": round(p95, 2),
        "dropped_share": round(1 - answered / len(sent), 3), "counters": summary, "target_p95_ms": target,
        "note": "the node's detect_ms is the detector's time per frame; latency - receive_to_publish = transport"})
    assert lat, "no ball message received"
    # the percentiles cover answered frames only: every frame sent must have reached the detector
    assert summary["received"] == len(sent) and summary["dropped_stale"] == 0 and summary["errors"] == 0, summary
    assert p95 <= target, f"p95 latency {p95:.1f} ms (median {p50:.1f} ms, dropped {1 - answered / len(sent):.0%}), target {target} ms"


@needs_shared_data
@pytest.mark.ratio
def test_native_node_survives_malformed_messages() -> None:
    import json
    import signal

    from ros_support import RosMaster, native_missing, node_output, ros_available, run_probe, start_node, stop_node

    reason = ros_available() or native_missing()
    if reason:
        pytest.skip(reason)
    bad = [{"malformed": k, "tag": "bad"} for k in ("short", "step", "zero", "yuv422")] * 250
    good = [{"path": str(f), "rotate": "cw", "tag": f.name} for f in orange_vga()[:5]]
    topics = {"image_topic": "/camera/image_raw", "ball_topic": "/ahcc/ball", "ack_topic": "/ahcc/annotated"}
    with RosMaster() as m:
        node = start_node(m, ["--annotated-topic", "/ahcc/annotated"], kind="native")
        try:
            flood = run_probe(m, dict(topics, mode="rate", fps=200.0, timeout=2.0, frames=bad))
            after = run_probe(m, dict(topics, mode="lockstep", timeout=20.0, frames=good))
            alive = node.poll() is None
        finally:
            node.send_signal(signal.SIGTERM)  # SIGTERM here; tests/test_ros.py stops the nodes with SIGINT
            rc = stop_node(node)
        out = node_output(m)
    summary = [json.loads(s)["ahcc_ros"] for s in out["out"].splitlines() if s.startswith('{"ahcc_ros"')][0]
    record("ros_native_malformed", {"malformed_sent": len(flood["sent"]), "frames_after": len(after["sent"]),
                                    "answered_after": len(after["acks"]), "exit_status": rc, "counters": summary})
    assert alive and rc == 0, out
    assert len(after["acks"]) == len(good), "a real frame after the flood was not processed"
    assert summary["processed"] == len(good) and summary["errors"] == 0, summary
    assert summary["malformed"] + summary["dropped_stale"] + summary["processed"] == summary["received"], summary
    assert summary["received"] >= 0.9 * (len(flood["sent"]) + len(good)), summary


def _rss_bytes(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
    raise RuntimeError(f"no VmRSS for process {pid}")


@needs_shared_data
@pytest.mark.ratio
def test_native_node_rss_over_100k_frames(tmp_path: Path) -> None:
    """Issue 17's memory line: the C++ node's RSS after 1,000 frames and after 100,000 more, within
    1 MB. Small frames (an orange_ball frame shrunk to 80x60) at 2,500 per second, so that the run
    takes a minute and the node, not the transport, is what runs 100,000 times."""
    import json

    from ros_support import RosMaster, native_missing, node_output, ros_available, run_probe, start_node, stop_node

    reason = ros_available() or native_missing()
    if reason:
        pytest.skip(reason)
    small = tmp_path / "small.png"
    cv2.imwrite(str(small), cv2.resize(cv2.imread(str(orange_vga()[0])), (80, 60), interpolation=cv2.INTER_AREA))
    topics = {"image_topic": "/camera/image_raw", "ball_topic": "/ahcc/ball", "ack_topic": None}
    with RosMaster() as m:
        node = start_node(m, [], kind="native")
        try:
            run_probe(m, dict(topics, mode="rate", fps=2500.0, timeout=1.0, frames=[{"path": str(small), "repeat": 1000}]))
            rss_1k = _rss_bytes(node.pid)
            run_probe(m, dict(topics, mode="rate", fps=2500.0, timeout=2.0, frames=[{"path": str(small), "repeat": 110_000}]),
                      timeout=900.0)
            rss_end = _rss_bytes(node.pid)
        finally:
            rc = stop_node(node)
        out = node_output(m)
    assert rc == 0, out
    summary = [json.loads(s)["ahcc_ros"] for s in out["out"].splitlines() if s.startswith('{"ahcc_ros"')][0]
    growth = rss_end - rss_1k
    record("ros_native_rss", {"frames_sent": 111_000, "counters": summary, "rss_after_1k_mb": round(rss_1k / 2**20, 2),
                              "rss_at_end_mb": round(rss_end / 2**20, 2), "growth_kb": round(growth / 1024, 1),
                              "target_growth_kb": 1024})
    assert summary["processed"] >= 101_000, f"only {summary['processed']} frames processed: {summary}"
    assert growth <= 2**20, f"RSS grew by {growth / 1024:.0f} KB between 1,000 and {summary['processed']} frames"
