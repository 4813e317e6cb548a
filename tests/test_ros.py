"""The ROS 1 node end to end: a real rosmaster on 127.0.0.1, the node as a subprocess, real frames.

Frames (data: held-out robocup_msl frames, index % 5 == 4 in name order, YOLO labels), model ``msl``
(``ahcc fit`` on the robocup_msl training split). Its best detection lies inside the labelled ball box
in 72 of the 128 held-out frames with one ball (measured 2026-12-18). The test publishes five of those
and says so; it does not use frames where the model misses, because this test checks the node, not
the model (models.json has the model's figures). Each frame is published ``REPEAT`` times (a still camera),
more than ``--max-coast`` + 1, so the track has moved to the new scene by its last copy.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any, Dict, List, Tuple

import pytest

from ros_support import NODE_KINDS, RosMaster, native_missing, node_command, node_output, ros_available, run_probe, start_node, stop_node
from support import SHARED_DATA, needs_shared_data

_reason = ros_available()
pytestmark = pytest.mark.skipif(_reason is not None, reason=_reason or "")

MSL = SHARED_DATA / "robocup_msl"
FRAMES = ["20190606_r2_cam3_20190606_204352", "20190606_r4_cam0_20190606_211950", "20220715_r7_cam0_20220715_174616",
          "20220715_r7_cam2_20220715_171331", "20220715_r7_cam0_20220715_171335"]
REPEAT = 4
MAX_COAST = 2
TOPICS = {"image_topic": "/camera/image_raw", "ball_topic": "/ahcc/ball", "ack_topic": "/ahcc/annotated"}


def _label(name: str) -> Tuple[float, float, float, float]:
    """The ball box (cx, cy, w, h) in pixels of a 608x800 frame."""
    rows = [line.split() for line in (MSL / "labels" / f"{name}.txt").read_text().splitlines() if line.strip()]
    balls = [tuple(map(float, r[1:])) for r in rows if r[0] == "0"]
    assert len(balls) == 1, f"{name}: expected one labelled ball, got {len(balls)}"
    x, y, w, h = balls[0]
    return x * 608, y * 800, w * 608, h * 800


def _by_stamp(result: Dict[str, Any]) -> Dict[int, Dict[str, Any]]:
    return {b["stamp_ns"]: b for b in result["balls"]}


@pytest.fixture(scope="module")
def master():
    with RosMaster() as m:
        yield m


@pytest.fixture(params=NODE_KINDS)
def kind(request: pytest.FixtureRequest) -> str:
    """Each test runs with the Python node and with the C++ node (``--native``) in its place."""
    if request.param == "native":
        reason = native_missing()
        if reason:
            pytest.skip(reason)
    return str(request.param)


#: The probe's results of the first test, per node kind, for the comparison of the two nodes.
RESULTS: Dict[str, Dict[str, Any]] = {}


def _node(master: RosMaster, kind: str, *extra: str, name: str = "node"):
    return start_node(master, ["--annotated-topic", TOPICS["ack_topic"], "--max-coast", str(MAX_COAST), *extra], name, kind)


def _summary(master: RosMaster, name: str = "node") -> Dict[str, Any]:
    out = node_output(master, name)
    lines = [json.loads(s) for s in out["out"].splitlines() if s.startswith('{"ahcc_ros"')]
    assert len(lines) == 1, f"node printed no summary: {out}"
    summary: Dict[str, Any] = lines[0]["ahcc_ros"]
    return summary


@needs_shared_data
def test_positions_against_labels_malformed_and_shutdown(master: RosMaster, kind: str) -> None:
    from ahcc_native.data import split_of

    names = sorted(p.stem for p in (MSL / "images").glob("*.jpg"))
    for f in FRAMES:
        assert split_of(names.index(f)) == "heldout", f"{f} is not a held-out frame"
    path = {f: str(MSL / "images" / f"{f}.jpg") for f in FRAMES}
    items: List[Dict[str, Any]] = []
    for f in FRAMES[:2]:
        items.append({"path": path[f], "repeat": REPEAT, "tag": f})
    for bad in ("short", "step", "zero", "yuv422"):
        items.append({"malformed": bad, "tag": "bad", "wait": 0.3})
    for f in FRAMES[2:]:
        items.append({"path": path[f], "repeat": REPEAT, "tag": f})
    # the same scene as rgb8 gives the same answer; mono8 is decoded and processed (no colour: no ball expected)
    items.append({"path": path[FRAMES[-1]], "repeat": 1, "tag": "rgb8", "encoding": "rgb8"})
    items.append({"path": path[FRAMES[-1]], "repeat": 1, "tag": "mono8", "encoding": "mono8"})
    node = _node(master, kind, "--model", "msl")
    try:
        result = run_probe(master, dict(TOPICS, mode="lockstep", timeout=20.0, frames=items))
    finally:
        rc = stop_node(node)
    out = node_output(master)
    assert rc == 0, f"node exit status {rc} after SIGINT: {out}"
    summary = _summary(master)
    sent, balls = result["sent"], _by_stamp(result)
    acked = {a["stamp_ns"] for a in result["acks"]}
    good = [s for s in sent if s["tag"] != "bad"]
    assert all(s["stamp_ns"] in acked for s in good), "a frame was not processed (lockstep: none may be dropped)"
    assert not any(s["stamp_ns"] in acked for s in sent if s["tag"] == "bad"), "a malformed frame was processed"
    assert summary["malformed"] == 4 and summary["errors"] == 0, summary
    assert summary["received"] == len(sent) and summary["processed"] == len(good), summary
    assert all(a["width"] == 608 and a["height"] == 800 for a in result["acks"])
    assert "image dropped" in out["err"], "malformed frames must be logged"
    for f in FRAMES:
        last = [s for s in sent if s["tag"] == f][-1]
        b = balls.get(last["stamp_ns"])
        assert b is not None, f"{f}: no ball message for its last frame"
        cx, cy, w, h = _label(f)
        assert b["frame_id"] == "camera"
        assert abs(b["x"] - cx) <= w / 2 and abs(b["y"] - cy) <= h / 2, f"{f}: ball at ({b['x']}, {b['y']}), label box {cx, cy, w, h}"
        r_label = (w + h) / 4
        assert r_label / 3 <= b["z"] <= 3 * r_label, f"{f}: radius {b['z']}, label radius {r_label:.1f}"
    bgr = balls[[s for s in sent if s["tag"] == FRAMES[-1]][-1]["stamp_ns"]]
    rgb = balls[[s for s in sent if s["tag"] == "rgb8"][-1]["stamp_ns"]]
    assert (rgb["x"], rgb["y"], rgb["z"]) == pytest.approx((bgr["x"], bgr["y"], bgr["z"]), abs=0.5)
    RESULTS[kind] = result


@needs_shared_data
def test_native_node_publishes_what_the_python_node_publishes() -> None:
    """The C++ node runs the Python Detector's plan and the same tracker: on the frames of the test
    above, message for message, the same ball (x, y, z to 1e-9 px) for the same frame."""
    if "native" not in NODE_KINDS:
        pytest.skip("AHCC_ROS_NODES leaves the C++ node out")
    reason = native_missing()
    if reason:
        pytest.skip(reason)
    assert set(RESULTS) == {"python", "native"}, f"the test above must have run with both nodes first, ran with {sorted(RESULTS)}"

    def balls(result: Dict[str, Any]) -> List[Tuple[str, Tuple[float, float, float]]]:
        tag = {s["stamp_ns"]: (i, s["tag"]) for i, s in enumerate(result["sent"])}
        return sorted((tag[b["stamp_ns"]], (b["x"], b["y"], b["z"])) for b in result["balls"])

    py, cc = balls(RESULTS["python"]), balls(RESULTS["native"])
    assert [t for t, _ in py] == [t for t, _ in cc], "the two nodes answered different frames"
    assert len(py) >= len(FRAMES) * REPEAT
    for (t, a), (_, b) in zip(py, cc):
        assert a == pytest.approx(b, abs=1e-9), f"frame {t}: Python node {a}, C++ node {b}"


@needs_shared_data
def test_slow_frames_are_dropped_not_queued(master: RosMaster, kind: str) -> None:
    """Frames at 60 fps while detection takes far longer than 1/60 s (the permissive prototype model on a
    cluttered photo: about 0.5 s a frame): the callback takes every frame, the worker processes only the
    latest, every frame is accounted for, and the node still stops cleanly."""
    from ahcc_native import model_path
    from ahcc_native.data import sample_frames

    f = str(next(p for p in sample_frames() if p.name == "astronaut.jpg"))
    node = _node(master, kind, "--ball-topic", "/ahcc/ball2", "--model", str(model_path("proto")), name="node2")
    try:
        result = run_probe(master, dict(TOPICS, ball_topic="/ahcc/ball2", mode="rate", fps=60.0, timeout=2.0,
                                        frames=[{"path": f, "repeat": 60}]))
        time.sleep(0.5)
    finally:
        rc = stop_node(node)
    assert rc == 0, node_output(master, "node2")
    s = _summary(master, "node2")
    n = len(result["sent"])
    assert s["received"] >= 0.9 * n, s
    assert s["dropped_stale"] >= 1 and s["processed"] < s["received"], s
    assert s["processed"] + s["dropped_stale"] == s["received"], s
    assert len(result["acks"]) == s["processed"]


def test_node_without_master_stops_on_sigint(tmp_path: Path, kind: str) -> None:
    """No master at the URI: rospy waits for one; SIGINT must still end the node with status 0."""
    import os
    import signal
    import subprocess
    import sys

    from ros_support import free_port

    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{free_port()}", ROS_IP="127.0.0.1", ROS_HOME=str(tmp_path),
               ROS_LOG_DIR=str(tmp_path / "log"))
    p = subprocess.Popen(node_command(kind), env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(4.0)
    assert p.poll() is None, p.communicate()
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail("node did not stop on SIGINT while waiting for the master")
    assert p.returncode == 0, (out, err)


def test_bad_parameter_is_a_clear_error(kind: str) -> None:
    import subprocess

    p = subprocess.run([*node_command(kind), "--max-coast", "x"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and "--max-coast" in p.stderr


@pytest.mark.parametrize("args, says", [(["--max-coast", "x"], "--max-coast"), (["--gate"], "--gate"),
                                        (["--model", "msl"], "--model"), (["--plan", "/nonexistent.plan"], "/nonexistent.plan")])
def test_cpp_node_rejects_bad_arguments(args: List[str], says: str) -> None:
    """The C++ program itself (not behind ``--native``, whose Python parser sees the flags first):
    exit status 2 and a message naming the argument or the file, before any ROS master is needed."""
    import subprocess

    from ahcc_native.stream.ros import native_node_path

    reason = native_missing()
    if reason:
        pytest.skip(reason)
    exe = native_node_path()
    assert exe is not None
    p = subprocess.run([exe, *args], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and says in p.stderr, (p.returncode, p.stderr)


@needs_shared_data
def test_ahcc_ros_command_takes_ros_parameters(master: RosMaster, kind: str) -> None:
    """``ahcc ros`` with private parameters given the ROS way (``_name:=value``) instead of flags."""
    import subprocess
    import sys

    f = str(MSL / "images" / f"{FRAMES[3]}.jpg")
    with open(Path(master.tmp) / "node3.out", "w") as out, open(Path(master.tmp) / "node3.err", "w") as err:
        native = ["--native"] if kind == "native" else []
        node = subprocess.Popen([sys.executable, "-m", "ahcc_native.cli.main", "ros", *native, "_ball_topic:=/ahcc/ball3",
                                 "_annotated_topic:=/ahcc/annotated3", "__name:=ahcc3"], env=master.env, stdout=out, stderr=err)
    try:
        result = run_probe(master, dict(TOPICS, ball_topic="/ahcc/ball3", ack_topic="/ahcc/annotated3", mode="lockstep",
                                        timeout=20.0, frames=[{"path": f, "repeat": 2}]))
    finally:
        rc = stop_node(node)
    assert rc == 0, node_output(master, "node3")
    assert len(result["acks"]) == 2 and len(result["balls"]) == 2
    cx, cy, w, h = _label(FRAMES[3])
    b = result["balls"][-1]
    assert abs(b["x"] - cx) <= w / 2 and abs(b["y"] - cy) <= h / 2
