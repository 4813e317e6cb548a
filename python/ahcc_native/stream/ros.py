"""A ROS 1 node: camera images in, ball positions out (``ahcc ros`` or ``python -m ahcc_native.stream.ros``).

Topics:

* subscribes ``sensor_msgs/Image`` on ``image_topic`` (default ``/camera/image_raw``); encodings
  ``bgr8``, ``rgb8``, ``mono8`` (decoded with NumPy by :func:`ahcc_native.stream.sources.image_from_ros`, no
  cv_bridge);
* publishes ``geometry_msgs/PointStamped`` on ``ball_topic`` (default ``/ahcc/ball``): ``x, y`` = the
  tracked ball centre in pixels, ``z`` = its radius in pixels, ``header`` = the image's header (stamp
  and frame_id; rospy renumbers ``seq``, as it does for every message it publishes). One message per
  processed frame whose track is ``tracking``, and also ``coasting`` unless ``publish_coasting`` is
  false; nothing while the ball is lost;
* with ``annotated_topic`` set, publishes every processed frame annotated (bgr8, the image's header).

Parameters: each is a CLI flag (``--max-coast 3``) and a private ROS parameter (``_max_coast:=3`` or
``rosparam set /ahcc/max_coast 3``); a flag given on the command line wins over the parameter, which
wins over the default. See :data:`PARAMS`.

Threads: the subscriber callback only stores the message as the latest one and returns; one worker
thread decodes, detects, tracks and publishes the latest message (the ball message synchronously,
from the worker; the annotated image through rospy's queue). A message that is replaced before
the worker takes it is dropped and counted (``dropped_stale``); the tracker is told how many camera
frames passed (``dt``). A message that cannot be decoded (unsupported encoding, sizes that do not
match its data) is logged (throttled) and counted (``malformed``); an exception in detection is
logged and counted (``errors``). Neither stops the node. SIGINT and SIGTERM stop it cleanly (exit 0),
printing one JSON line of counters and timings to stdout.

The C++ node: ``--native`` builds the Detector here, writes its plan (``ahcc_native.pipeline.plan``) and
replaces this process with ``ahcc_ros_node`` (``cpp/src/stream/ros_node.cpp``), which runs the same
topics, parameters, track output, counters and shutdown without Python (:func:`run_native`).

Python: rospy comes from Debian (``apt-get install ros-core python3-rospy python3-sensor-msgs
python3-geometry-msgs``) and lives in ``/usr/lib/python3/dist-packages``, while this package runs in
its own virtual environment with NumPy 2. :func:`import_rospy` appends that folder at the END of
``sys.path`` (only when rospy is not importable otherwise, and only in this module), so that
everything the venv has (NumPy above all: Debian's is 1.x) wins and only what the venv lacks (rospy,
genpy, the message packages, PyYAML, rospkg...) comes from Debian. This works because those ROS
packages are pure Python and the venv's interpreter has the same major.minor version as Debian's
``python3`` (3.11 on bookworm; the venv's patch release may differ). With another version the import
is still tried, with a warning on stderr; if it fails, run the node from a venv made with
``/usr/bin/python3 -m venv``.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import threading
import time
import warnings
from typing import Any, Dict, List, Optional, Sequence, Tuple

__all__ = ["DIST_PACKAGES", "PARAMS", "RosUnavailable", "import_rospy", "BallNode", "add_arguments", "main", "native_node_path",
           "run_native"]

DIST_PACKAGES = "/usr/lib/python3/dist-packages"
APT_HINT = "apt-get install ros-core python3-rospy python3-sensor-msgs python3-geometry-msgs"

# name: (type, default, help)
PARAMS: Dict[str, Tuple[type, Any, str]] = {
    "image_topic": (str, "/camera/image_raw", "sensor_msgs/Image topic to subscribe to"),
    "ball_topic": (str, "/ahcc/ball", "geometry_msgs/PointStamped topic to publish (x, y, z = centre, radius)"),
    "annotated_topic": (str, "", "publish annotated frames on this sensor_msgs/Image topic (empty: off)"),
    "publish_coasting": (bool, True, "also publish the predicted position while the track coasts"),
    "model": (str, "", "a bundled model's name, a model bundle folder or a cascade XML file (empty: the default model)"),
    "profile": (str, "", "ball colour profile: auto or a name in ahcc_native.PROFILES (empty: the model's)"),
    "max_coast": (int, 5, "frames a track survives without a detection"),
    "gate": (float, 9.21, "Mahalanobis gate (chi-square, 2 dof)"),
    "max_distance": (float, 0.0, "pixel gate around the prediction (0: off)"),
    "threads": (int, 1, "cascade worker threads"),
}


class RosUnavailable(ImportError):
    """rospy or the message packages cannot be imported."""


def import_rospy() -> Tuple[Any, Any, Any]:
    """``(rospy, sensor_msgs.msg, geometry_msgs.msg)``, with Debian's dist-packages appended to
    ``sys.path`` if needed (see the module docstring).

    Raises:
        RosUnavailable: they are not installed (the message names the Debian packages).
    """
    try:
        import rospy  # noqa: F401
    except ImportError:
        if os.path.isdir(DIST_PACKAGES) and DIST_PACKAGES not in sys.path:
            if not os.path.isdir(f"/usr/lib/python{sys.version_info[0]}.{sys.version_info[1]}"):
                sys.stderr.write(f"ahcc ros: warning: this is Python {sys.version_info[0]}.{sys.version_info[1]}, "
                                 f"but {DIST_PACKAGES} belongs to another Python 3 version; trying anyway\n")
            sys.path.append(DIST_PACKAGES)
    try:
        import rospy
        from geometry_msgs import msg as geometry_msgs
        from sensor_msgs import msg as sensor_msgs
    except ImportError as e:
        raise RosUnavailable(f"ROS 1 Python packages are not importable ({e}); install them with: {APT_HINT}") from e
    return rospy, sensor_msgs, geometry_msgs


class BallNode:
    """The node's work, given an initialised rospy (see the module docstring).

    Args:
        rospy, sensor_msgs, geometry_msgs: from :func:`import_rospy`.
        detector: an :class:`ahcc_native.Detector`; tracker: an :class:`ahcc_native.Tracker`.
        image_topic, ball_topic, annotated_topic ("" for none), publish_coasting: see :data:`PARAMS`.
    """

    def __init__(self, rospy: Any, sensor_msgs: Any, geometry_msgs: Any, detector: Any, tracker: Any,
                 image_topic: str, ball_topic: str, annotated_topic: str = "", publish_coasting: bool = True) -> None:
        self._rospy, self._sm, self._gm = rospy, sensor_msgs, geometry_msgs
        self.detector, self.tracker = detector, tracker
        self.publish_coasting = publish_coasting
        self.stats: Dict[str, int] = {"received": 0, "processed": 0, "dropped_stale": 0, "malformed": 0,
                                      "errors": 0, "published": 0}
        from .. import _core

        # the timings' percentiles in fixed memory, however long the node runs (cpp/include/ahcc/stream/latency.hpp)
        self._detect_ms = _core.stream.LatencyStats()
        self._process_ms = _core.stream.LatencyStats()
        self._cv = threading.Condition()
        self._latest: Optional[Tuple[Any, float, int]] = None
        self._last_received = 0
        self._stop = False
        # Ball messages are written by the worker itself (queue_size=None: rospy's synchronous publisher,
        # which warns that it is). A queued publisher hands each message to a thread of its own, and
        # waking that thread cost about 0.5-0.8 ms of the p95 latency here. A ball message is 60-odd
        # bytes: a subscriber that stopped reading would fill the socket only after minutes, and then
        # the worker would wait while new frames are dropped as stale, never queued.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SyntaxWarning)
            self.pub = rospy.Publisher(ball_topic, geometry_msgs.PointStamped, queue_size=None, tcp_nodelay=True)
        self.pub_img = (rospy.Publisher(annotated_topic, sensor_msgs.Image, queue_size=2, tcp_nodelay=True)
                        if annotated_topic else None)
        self._worker = threading.Thread(target=self._work, name="ahcc-worker", daemon=True)
        self._worker.start()
        # buff_size: rospy's default (64 KiB) makes a 640x480 frame arrive in many reads and adds latency
        self.sub = rospy.Subscriber(image_topic, sensor_msgs.Image, self._callback, queue_size=1,
                                    buff_size=1 << 24, tcp_nodelay=True)

    def _callback(self, msg: Any) -> None:
        t = time.perf_counter()
        with self._cv:
            self.stats["received"] += 1
            if self._latest is not None:
                self.stats["dropped_stale"] += 1
            self._latest = (msg, t, self.stats["received"])
            self._cv.notify()

    def _work(self) -> None:
        while True:
            with self._cv:
                while self._latest is None and not self._stop:
                    self._cv.wait(0.5)
                if self._stop:
                    return
                assert self._latest is not None
                msg, t_in, count = self._latest
                self._latest = None
            dt = max(count - self._last_received, 1)
            self._last_received = count
            try:
                self.process(msg, t_in, dt)
            except Exception as e:  # a bug or a detector failure must not end the node
                self.stats["errors"] += 1
                self._rospy.logerr_throttle(5.0, f"ahcc: frame failed: {type(e).__name__}: {e}")

    def process(self, msg: Any, t_in: float, dt: int = 1) -> None:
        from .sources import annotate, image_from_ros

        try:
            # a view of the message's bytes: detection only reads the frame (the annotation draws on a copy)
            img = image_from_ros(msg.encoding, msg.height, msg.width, msg.step, msg.data, copy=False)
        except (TypeError, ValueError) as e:
            self.stats["malformed"] += 1
            self._rospy.logwarn_throttle(5.0, f"ahcc: image dropped ({self.stats['malformed']} so far): {e}")
            return
        t0 = time.perf_counter()
        dets = self.detector.detect(img)
        self._detect_ms.add(1e3 * (time.perf_counter() - t0))
        track = self.tracker.update(dets, float(dt))
        if track.state == "tracking" or (track.state == "coasting" and self.publish_coasting):
            out = self._gm.PointStamped()
            out.header = msg.header
            out.point.x, out.point.y, out.point.z = track.x, track.y, track.r
            self.pub.publish(out)
            self.stats["published"] += 1
        if self.pub_img is not None:
            ann = annotate(img, dets, track)
            im = self._sm.Image()
            im.header = msg.header
            im.height, im.width = ann.shape[:2]
            im.encoding, im.is_bigendian, im.step = "bgr8", 0, ann.shape[1] * 3
            im.data = ann.tobytes()
            self.pub_img.publish(im)
        self.stats["processed"] += 1
        self._process_ms.add(1e3 * (time.perf_counter() - t_in))

    def close(self) -> None:
        """Stop taking frames and end the worker (it finishes the frame in hand)."""
        self.sub.unregister()
        with self._cv:
            self._stop = True
            self._cv.notify()
        self._worker.join(timeout=10.0)

    def summary(self) -> Dict[str, Any]:
        def q(v: Any, p: float) -> Optional[float]:
            return round(float(v.percentile(p)), 3) if v.count else None

        return dict(self.stats, detect_ms_median=q(self._detect_ms, 50), detect_ms_p95=q(self._detect_ms, 95),
                    receive_to_publish_ms_median=q(self._process_ms, 50), receive_to_publish_ms_p95=q(self._process_ms, 95))


def _bool(text: str) -> bool:
    v = text.strip().lower()
    if v in ("1", "true", "yes", "on"):
        return True
    if v in ("0", "false", "no", "off"):
        return False
    raise argparse.ArgumentTypeError(f"expected true or false, got {text!r}")


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The node's flags (every one defaults to "not given": then the ROS parameter or the default holds)."""
    for name, (typ, default, help_) in PARAMS.items():
        p.add_argument("--" + name.replace("_", "-"), dest=name, type=_bool if typ is bool else typ, default=None,
                       help=f"{help_} (ROS param ~{name}, default {default!r})")
    p.add_argument("--node-name", default="ahcc", help="ROS node name (default ahcc)")
    p.add_argument("--native", action="store_true",
                   help="run the C++ node (ahcc_ros_node) with the same topics, parameters and counters: the model is "
                        "written as a plan and the C++ program replaces this process (model and profile: flags or "
                        "_model:=/_profile:= only)")
    p.add_argument("--write-plan", metavar="FILE", default=None,
                   help="write the plan of the model (and profile) to FILE for ahcc_ros_node --plan FILE, and exit")
    p.add_argument("remappings", nargs="*", metavar="NAME:=VALUE", help="ROS remappings and _param:=value settings")


def _resolve(rospy: Any, args: argparse.Namespace) -> Dict[str, Any]:
    out: Dict[str, Any] = {}
    for name, (typ, default, _) in PARAMS.items():
        v = getattr(args, name, None)
        if v is None:
            v = rospy.get_param("~" + name, default)
        if typ is bool and isinstance(v, str):
            v = _bool(v)
        elif typ is float and isinstance(v, int) and not isinstance(v, bool):
            v = float(v)
        if not isinstance(v, typ) or (typ is int and isinstance(v, bool)):
            raise ValueError(f"parameter {name} must be a {typ.__name__}, got {v!r}")
        out[name] = v
    return out


#: The node process's ``sys.setswitchinterval`` (Python's default is 0.005 s).
SWITCH_INTERVAL_S = 0.0005


NATIVE_NODE = "ahcc_ros_node"
NATIVE_HINT = ("apt-get install libroscpp-dev libsensor-msgs-dev libgeometry-msgs-dev libstd-msgs-dev, then reinstall "
               "the package (pip install .)")


def native_node_path() -> Optional[str]:
    """The C++ node's executable: in this interpreter's scripts folder (a venv's ``bin/``, where the
    package's build installs it when roscpp was found), else on ``PATH``; None when it was not built."""
    import shutil
    import sysconfig

    for folder in (sysconfig.get_path("scripts"), os.path.dirname(sys.executable)):
        exe = os.path.join(folder, NATIVE_NODE)
        if os.path.isfile(exe) and os.access(exe, os.X_OK):
            return exe
    return shutil.which(NATIVE_NODE)


def native_argv(args: argparse.Namespace, exe: str, plan: str) -> List[str]:
    """The C++ node's command line for these arguments: the plan, every flag given, the remappings
    (``_model:=`` and ``_profile:=`` are the plan's business and are left out)."""
    argv = [exe, "--plan", plan, "--delete-plan", "--node-name", args.node_name]
    for name, (typ, _default, _help) in PARAMS.items():
        v = getattr(args, name, None)
        if v is None or name in ("model", "profile"):
            continue
        argv += ["--" + name.replace("_", "-"), ("true" if v else "false") if typ is bool else str(v)]
    return argv + [r for r in args.remappings if r.split(":=", 1)[0] not in ("_model", "_profile")]


def _plan_detector(args: argparse.Namespace) -> Any:
    """The Detector of ``--native`` and ``--write-plan``: model and profile from the flags, else from
    ``_model:=`` / ``_profile:=``."""
    from ..pipeline.detector import Detector

    given = dict(r.split(":=", 1) for r in args.remappings)
    model = args.model if args.model is not None else given.get("_model", "")
    profile = args.profile if args.profile is not None else given.get("_profile", "")
    return Detector(model=model or None, profile=profile or None)


def write_plan_only(args: argparse.Namespace) -> int:
    """``--write-plan FILE``: the plan of the model (and profile) for ``ahcc_ros_node --plan FILE``; no ROS needed."""
    from ..pipeline.plan import write_plan

    path = write_plan(_plan_detector(args), args.write_plan)
    print(f"ahcc ros: plan written to {path} (run: {NATIVE_NODE} --plan {path})")
    return 0


def run_native(args: argparse.Namespace) -> int:
    """``--native``: build the Detector here (every check of the Python node), write its plan
    (``pipeline.plan``) to a temporary file and replace this process with ``ahcc_ros_node``, which reads
    and removes the plan. The model and profile come from the flags or ``_model:=`` / ``_profile:=``
    (the flag wins); a value on the ROS parameter server is not read for these two."""
    import tempfile

    from ..pipeline.plan import write_plan

    exe = native_node_path()
    if exe is None:
        raise RosUnavailable(f"the C++ node {NATIVE_NODE} was not built with this package: {NATIVE_HINT}")
    detector = _plan_detector(args)
    fd, plan = tempfile.mkstemp(prefix="ahcc-plan-", suffix=".txt")
    os.close(fd)
    try:
        write_plan(detector, plan)
        argv = native_argv(args, exe, plan)
        sys.stdout.flush()
        sys.stderr.flush()
        os.execv(exe, argv)
    except BaseException:
        os.unlink(plan)
        raise
    return 0  # pragma: no cover (execv does not return)


def run(args: argparse.Namespace) -> int:
    """Run the node until SIGINT/SIGTERM or a ROS shutdown; returns the exit status (0). With
    ``args.native``, the C++ node replaces this process (:func:`run_native`)."""
    for r in args.remappings:
        if ":=" not in r:
            raise ValueError(f"unexpected argument {r!r} (ROS remappings look like name:=value)")
    if getattr(args, "write_plan", None):
        return write_plan_only(args)
    if getattr(args, "native", False):
        return run_native(args)
    rospy, sensor_msgs, geometry_msgs = import_rospy()
    stop = threading.Event()

    def on_signal(signum: int, _frame: Any) -> None:
        stop.set()
        rospy.signal_shutdown(signal.Signals(signum).name)

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    import rosgraph

    waited = False
    while not stop.is_set() and not rosgraph.is_master_online():
        if not waited:
            sys.stderr.write(f"ahcc ros: waiting for the ROS master at {rosgraph.get_master_uri()}\n")
            waited = True
        stop.wait(0.5)
    if stop.is_set():
        return 0
    try:
        rospy.init_node(args.node_name, argv=[sys.argv[0]] + list(args.remappings), disable_signals=True)
    except rospy.exceptions.ROSException:
        if stop.is_set():  # stopped while registering
            return 0
        raise
    p = _resolve(rospy, args)
    # The worker waits for the GIL whenever rospy's receiving threads run Python; the default switch
    # interval (5 ms) then shows up as latency. The node's own threads are few, so switch sooner.
    sys.setswitchinterval(SWITCH_INTERVAL_S)
    from ..pipeline.detector import Detector
    from .tracker import Tracker

    detector = Detector(model=p["model"] or None, profile=p["profile"] or None, num_threads=p["threads"])
    tracker = Tracker(max_coast=p["max_coast"], gate=p["gate"], max_distance=p["max_distance"] or None)
    node = BallNode(rospy, sensor_msgs, geometry_msgs, detector, tracker, p["image_topic"], p["ball_topic"],
                    p["annotated_topic"], p["publish_coasting"])
    rospy.loginfo(f"ahcc: {p['image_topic']} -> {p['ball_topic']}"
                  + (f" (+ {p['annotated_topic']})" if p["annotated_topic"] else "") + f", {detector!r}")
    while not stop.is_set() and not rospy.is_shutdown():
        stop.wait(0.2)
    node.close()
    summary = node.summary()
    rospy.loginfo(f"ahcc: stopped: {json.dumps(summary)}")
    if not rospy.is_shutdown():
        rospy.signal_shutdown("done")
    print(json.dumps({"ahcc_ros": summary}), flush=True)
    return 0


def main(argv: Optional[Sequence[str]] = None) -> int:
    p = argparse.ArgumentParser(prog="python -m ahcc_native.stream.ros", description="The AHCC ball detector as a ROS 1 node.")
    add_arguments(p)
    args = p.parse_args(sys.argv[1:] if argv is None else list(argv))
    try:
        return run(args)
    except (ValueError, TypeError, FileNotFoundError, RosUnavailable) as e:
        print(f"ahcc ros: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
