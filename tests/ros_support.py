"""ROS 1 helpers for tests/test_ros.py and bench/test_bench_ros.py: a real master, the node, a probe.

* :func:`ros_available` -- whether Debian's ROS (roscore, rospy, the message packages) is installed.
* :class:`RosMaster` -- ``rosmaster --core`` on 127.0.0.1 at a free port (ROS_MASTER_URI, ROS_IP set,
  ROS_HOME/ROS_LOG_DIR in a temporary folder), stopped with SIGINT.
* :func:`start_node` -- ``python -m ahcc_native.stream.ros`` as a subprocess of this interpreter (the venv's),
  or with ``--native`` the C++ node that takes its place (``kind``, :data:`NODE_KINDS`).
* the probe (``python tests/ros_support.py PLAN.json RESULT.json``): a separate ROS node that publishes the
  plan's frames as ``sensor_msgs/Image`` and records every ball message (and annotated image) it gets
  back. It runs in its own process so that rospy's global state (one init_node per process, its
  threads and logging) never enters the pytest process.

Plan (JSON): ``image_topic``, ``ball_topic``, ``ack_topic`` (the node's annotated topic, or null),
``mode`` (``"lockstep"``: publish, then wait up to ``timeout`` s for the ack -- or the ball message
without an ack topic -- of that frame; ``"rate"``: publish at ``fps``, then wait ``timeout`` s for
stragglers), ``frames``: a list of ``{"path", "encoding" (bgr8/rgb8/mono8), "rotate" ("cw" or null),
"repeat", "tag", "wait"}`` or ``{"malformed": "short" | "step" | "zero" | "yuv422", "tag", "wait"}`` (``wait``:
this item's lockstep timeout).
Result (JSON): ``sent`` ``[{tag, stamp_ns, t}]``, ``balls`` ``[{stamp_ns, t, x, y, z, frame_id}]``,
``acks`` ``[{stamp_ns, t}]``; times are ``time.time()`` of the probe's process.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

ROOT = Path(__file__).resolve().parents[1]
DIST_PACKAGES = "/usr/lib/python3/dist-packages"


def ros_available() -> Optional[str]:
    """None when ROS 1 is usable here, else the reason it is not."""
    if shutil.which("rosmaster") is None:
        return "ROS 1 is not installed (no rosmaster): apt-get install ros-core python3-rospy python3-sensor-msgs python3-geometry-msgs"
    for pkg in ("rospy", "sensor_msgs", "geometry_msgs"):
        if not (Path(DIST_PACKAGES) / pkg).is_dir():
            return f"ROS 1 Python package {pkg} is not installed in {DIST_PACKAGES} (apt-get install python3-{pkg.replace('_', '-')})"
    return None


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class RosMaster:
    """A ROS master for one test module (use as a context manager); ``env`` is for its clients."""

    def __init__(self) -> None:
        self.tmp = tempfile.mkdtemp(prefix="ahcc_ros_")
        self.port = free_port()
        self.env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{self.port}", ROS_IP="127.0.0.1",
                        ROS_HOSTNAME="127.0.0.1", ROS_HOME=self.tmp, ROS_LOG_DIR=os.path.join(self.tmp, "log"),
                        PYTHONUNBUFFERED="1")
        self.env.pop("ROS_NAMESPACE", None)
        self.proc: Optional[subprocess.Popen] = None

    def __enter__(self) -> "RosMaster":
        self.log = open(os.path.join(self.tmp, "master.log"), "w")
        self.proc = subprocess.Popen(["rosmaster", "--core", "-p", str(self.port)], env=self.env,
                                     stdout=self.log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"rosmaster exited with {self.proc.returncode}: {self.read_log()}")
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=0.5).close()
                return self
            except OSError:
                time.sleep(0.2)
        raise RuntimeError(f"rosmaster did not listen on port {self.port} within 30 s: {self.read_log()}")

    def read_log(self) -> str:
        return Path(self.tmp, "master.log").read_text()[-2000:]

    def __exit__(self, *exc: Any) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        shutil.rmtree(self.tmp, ignore_errors=True)


#: The nodes the tests run: the Python one, and the C++ one that ``--native`` puts in its place
#: (``AHCC_ROS_NODES=python`` runs the first alone: the OpenCV 5 run, where the C++ program, which
#: loads no cv2 wheel, would only repeat itself).
NODE_KINDS = tuple(k for k in os.environ.get("AHCC_ROS_NODES", "python,native").split(",") if k in ("python", "native"))


def native_missing() -> Optional[str]:
    """None when the C++ node was built with the installed package, else why not. With
    ``AHCC_REQUIRE_ROS_NODE=1`` (CI) a missing node is a failure, not a reason to skip."""
    from ahcc_native.stream.ros import NATIVE_HINT, native_node_path

    if native_node_path() is not None:
        return None
    reason = f"the C++ node ahcc_ros_node was not built (roscpp missing): {NATIVE_HINT}"
    if os.environ.get("AHCC_REQUIRE_ROS_NODE") == "1":
        raise AssertionError(reason + " -- and AHCC_REQUIRE_ROS_NODE=1 requires it")
    return reason


def node_command(kind: str) -> List[str]:
    """The command that starts a node of ``kind`` (one of NODE_KINDS) with this interpreter."""
    assert kind in ("python", "native"), kind
    return [sys.executable, "-m", "ahcc_native.stream.ros"] + (["--native"] if kind == "native" else [])


def start_node(master: RosMaster, args: Sequence[str] = (), name: str = "node", kind: str = "python") -> subprocess.Popen:
    """``python -m ahcc_native.stream.ros [--native] ARGS`` (stdout and stderr to files in the master's folder)."""
    with open(os.path.join(master.tmp, f"{name}.out"), "w") as out, open(os.path.join(master.tmp, f"{name}.err"), "w") as err:
        return subprocess.Popen([*node_command(kind), *args], env=master.env, stdout=out, stderr=err)


def node_output(master: RosMaster, name: str = "node") -> Dict[str, str]:
    return {k: Path(master.tmp, f"{name}.{k}").read_text() for k in ("out", "err")}


def stop_node(proc: subprocess.Popen, timeout: float = 20.0) -> int:
    """SIGINT, then the exit status (killed and -9 if it does not end within ``timeout``)."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        return int(proc.wait(timeout=timeout))
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        return -9


def run_probe(master: RosMaster, plan: Dict[str, Any], timeout: float = 300.0) -> Dict[str, Any]:
    """Run the probe on ``plan``; its result (raises with the probe's output when it fails)."""
    pf, rf = os.path.join(master.tmp, "plan.json"), os.path.join(master.tmp, "result.json")
    Path(pf).write_text(json.dumps(plan))
    p = subprocess.run([sys.executable, str(Path(__file__).resolve()), pf, rf], env=master.env, capture_output=True,
                       text=True, timeout=timeout)
    if p.returncode != 0:
        raise RuntimeError(f"probe failed ({p.returncode}):\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    result: Dict[str, Any] = json.loads(Path(rf).read_text())
    return result


# --- the probe process ----------------------------------------------------------------------------

def _image_msg(sensor_msgs: Any, item: Dict[str, Any]) -> Any:
    import cv2
    import numpy as np

    msg = sensor_msgs.Image()
    msg.header.frame_id = "camera"
    bad = item.get("malformed")
    if bad is not None:
        msg.height, msg.width, msg.encoding, msg.step = 4, 4, "bgr8", 12
        msg.data = bytes(48)
        if bad == "short":
            msg.height, msg.width, msg.step = 480, 640, 1920
            msg.data = bytes(1920 * 100)
        elif bad == "step":
            msg.step = 8
            msg.data = bytes(32)
        elif bad == "zero":
            msg.height, msg.width, msg.step, msg.data = 0, 0, 0, b""
        elif bad == "yuv422":
            msg.encoding, msg.step, msg.data = "yuv422", 8, bytes(32)
        else:
            raise ValueError(f"unknown malformed kind {bad!r}")
        return msg
    img = cv2.imread(item["path"], cv2.IMREAD_COLOR)
    if img is None:
        raise FileNotFoundError(item["path"])
    if item.get("rotate") == "cw":
        img = cv2.rotate(img, cv2.ROTATE_90_CLOCKWISE)
    enc = item.get("encoding", "bgr8")
    if enc == "rgb8":
        img = np.ascontiguousarray(img[..., ::-1])
    elif enc == "mono8":
        img = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    msg.height, msg.width = img.shape[:2]
    msg.encoding, msg.is_bigendian = enc, 0
    msg.step = img.shape[1] * (1 if img.ndim == 2 else 3)
    msg.data = img.tobytes()
    return msg


def _probe(plan_file: str, result_file: str) -> int:
    import threading

    from ahcc_native.stream.ros import import_rospy

    rospy, sensor_msgs, geometry_msgs = import_rospy()
    plan = json.loads(Path(plan_file).read_text())
    rospy.init_node("ahcc_probe", disable_signals=True)
    balls: List[Dict[str, Any]] = []
    acks: List[Dict[str, Any]] = []
    got = threading.Condition()

    def on_ball(m: Any) -> None:
        t = time.time()
        with got:
            balls.append({"stamp_ns": m.header.stamp.to_nsec(), "t": t, "x": m.point.x, "y": m.point.y,
                          "z": m.point.z, "frame_id": m.header.frame_id})
            got.notify_all()

    def on_ack(m: Any) -> None:
        t = time.time()
        with got:
            acks.append({"stamp_ns": m.header.stamp.to_nsec(), "t": t, "width": m.width, "height": m.height})
            got.notify_all()

    pub = rospy.Publisher(plan["image_topic"], sensor_msgs.Image, queue_size=10, tcp_nodelay=True)
    subs = [rospy.Subscriber(plan["ball_topic"], geometry_msgs.PointStamped, on_ball, queue_size=100, tcp_nodelay=True)]
    ack_topic = plan.get("ack_topic")
    if ack_topic:
        subs.append(rospy.Subscriber(ack_topic, sensor_msgs.Image, on_ack, queue_size=100, buff_size=1 << 24,
                                     tcp_nodelay=True))
    deadline = time.monotonic() + float(plan.get("wait_connect", 60))
    while time.monotonic() < deadline and (pub.get_num_connections() < 1 or any(s.get_num_connections() < 1 for s in subs)):
        time.sleep(0.1)
    if pub.get_num_connections() < 1 or any(s.get_num_connections() < 1 for s in subs):
        raise RuntimeError("the node did not connect to the probe's topics")
    time.sleep(0.5)
    msgs = []
    for item in plan["frames"]:
        m = _image_msg(sensor_msgs, item)
        msgs += [(item.get("tag", ""), m, float(item.get("wait", plan.get("timeout", 10.0))))] * int(item.get("repeat", 1))
    sent: List[Dict[str, Any]] = []
    period = 1.0 / float(plan.get("fps", 30.0))
    t_next = time.time()
    for tag, m, timeout in msgs:
        if plan["mode"] == "rate":
            delay = t_next - time.time()
            if delay > 0:
                time.sleep(delay)
            t_next += period
        t = time.time()
        m.header.stamp = rospy.Time.from_sec(t)
        stamp = m.header.stamp.to_nsec()
        sent.append({"tag": tag, "stamp_ns": stamp, "t": t})
        pub.publish(m)
        if plan["mode"] == "lockstep":
            watch = acks if ack_topic else balls
            with got:
                got.wait_for(lambda: any(a["stamp_ns"] == stamp for a in watch), timeout=timeout)
    if plan["mode"] == "rate":
        time.sleep(float(plan.get("timeout", 10.0)))
    with got:
        Path(result_file).write_text(json.dumps({"sent": sent, "balls": balls, "acks": acks}))
    rospy.signal_shutdown("probe done")
    return 0


if __name__ == "__main__":
    raise SystemExit(_probe(sys.argv[1], sys.argv[2]))
