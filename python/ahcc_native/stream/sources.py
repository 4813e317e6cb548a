"""Frame streams for ``ahcc detect``: images, folders, video files, cameras and ROS bags.

Inputs (:func:`open_input`, decided in this order):

* a string of digits: a camera index (``cv2.VideoCapture(index)``);
* a folder holding a ROS 2 bag (``metadata.yaml``) or a file ending ``.bag`` (ROS 1): a bag, read with
  the ``rosbags`` library; its ``sensor_msgs/Image`` and ``sensor_msgs/CompressedImage`` topics, or
  only the ones named in ``topics``; each topic is its own stream;
* another folder: its image files (``IMAGE_SUFFIXES``), sorted by name, as one sequence;
* a file with an image suffix: one frame; any other file: a video (``cv2.VideoCapture``).

Every stream is tracked on its own (a fresh :class:`~ahcc_native.stream.tracker.Tracker` per stream; two image
files given separately are two streams, a folder is one). Raw ``sensor_msgs/Image`` data is decoded with
NumPy by :func:`image_from_ros` (``bgr8``, ``rgb8``, ``mono8``), the same function the ROS node uses.

Output of :func:`run`: per frame one JSON object (:func:`frame_record`: source, frame index, name,
stamp, size, detections, track, timings in ms); annotated frames (:func:`ahcc_native.draw` plus the
track) go to a video file when ``out`` ends with a video suffix (all streams, resized to the first
frame's size), else into the folder ``out``: ``<stem>_ahcc.jpg`` per image frame and
``<stream>_ahcc.avi`` (MJPG, which the opencv-python-headless wheels can write) per video, camera or
bag topic.
"""

from __future__ import annotations

import json
import os
import re
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence, Set, TextIO, Tuple

import cv2
import numpy as np

from ..pipeline.detector import Detection, Detector, draw
from .tracker import COASTING, TRACKING, Track, Tracker

__all__ = [
    "IMAGE_SUFFIXES", "VIDEO_SUFFIXES", "ROS_ENCODINGS", "Frame", "DisplayUnavailable", "image_from_ros",
    "open_input", "frames", "frame_record", "annotate", "check_display", "run",
]

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp", ".ppm", ".pgm")
VIDEO_SUFFIXES = (".avi", ".mp4", ".mkv", ".mov", ".m4v", ".webm", ".mpg", ".mpeg")
ROS_ENCODINGS = ("bgr8", "rgb8", "mono8")
IMAGE_TYPES = ("sensor_msgs/msg/Image", "sensor_msgs/msg/CompressedImage")
_FOURCC = {".avi": "MJPG", ".mkv": "MJPG", ".mp4": "mp4v", ".m4v": "mp4v", ".mov": "mp4v"}


@dataclass(frozen=True)
class Frame:
    """One BGR uint8 frame of stream ``stream`` (``kind``: image, video, camera or bag); ``stamp`` in
    seconds (bag message time, video position) or None."""

    image: np.ndarray
    stream: str
    kind: str
    index: int
    name: str
    stamp: Optional[float]
    fps: Optional[float] = None


class DisplayUnavailable(RuntimeError):
    """``--show`` was asked for where no window can be opened."""


def image_from_ros(encoding: str, height: int, width: int, step: int, data: Any, copy: bool = True) -> np.ndarray:
    """A ``sensor_msgs/Image`` payload as a BGR uint8 (H, W, 3) array: a new array, never a view of
    ``data``, unless ``copy`` is False: then a ``bgr8`` payload comes back as a view of ``data`` (no
    copy of the 921,600 bytes of a VGA frame; read-only for ``bytes``), strided when rows are padded.
    The other encodings always convert into a new array.

    ``encoding`` is one of ``ROS_ENCODINGS``; rows are ``step`` bytes apart (``step >= width * channels``,
    padding ignored) and ``data`` (bytes, bytearray, memoryview or a uint8 array) holds exactly
    ``step * height`` bytes, as the message definition requires. ``mono8`` is expanded to three equal
    channels (the detector takes BGR).

    Raises:
        TypeError: ``data`` is not a byte buffer, or a size is not an int.
        ValueError: an unsupported encoding, a size < 1, a ``step`` too small, or a buffer of another length.
    """
    if not isinstance(encoding, str):
        raise TypeError(f"encoding must be a str, got {type(encoding).__name__}")
    if encoding not in ROS_ENCODINGS:
        raise ValueError(f"encoding {encoding!r} is not supported (supported: {', '.join(ROS_ENCODINGS)})")
    if not isinstance(copy, (bool, np.bool_)):
        raise TypeError(f"copy must be a bool, got {type(copy).__name__}")
    from .._internal.validate import check_int

    height = check_int("height", height, minimum=1)
    width = check_int("width", width, minimum=1)
    step = check_int("step", step, minimum=1)
    ch = 1 if encoding == "mono8" else 3
    if step < width * ch:
        raise ValueError(f"step must be >= width * {ch} = {width * ch} for {encoding}, got {step}")
    if isinstance(data, np.ndarray):
        if data.dtype != np.uint8:
            raise TypeError(f"data must hold uint8, got dtype {data.dtype}")
        buf = np.ascontiguousarray(data).reshape(-1)
    elif isinstance(data, (bytes, bytearray, memoryview)):
        buf = np.frombuffer(data, np.uint8)
    else:
        raise TypeError(f"data must be bytes or a uint8 array, got {type(data).__name__}")
    if buf.size != step * height:
        raise ValueError(f"data must hold step * height = {step * height} bytes, got {buf.size}")
    rows = buf.reshape(height, step)[:, :width * ch]
    if ch == 1:
        return cv2.cvtColor(np.ascontiguousarray(rows), cv2.COLOR_GRAY2BGR)
    img = rows.reshape(height, width, 3)
    if encoding == "rgb8":
        return cv2.cvtColor(img, cv2.COLOR_RGB2BGR)  # a new array; 10x faster than a NumPy channel flip
    return np.array(img, order="C", copy=True) if copy else img


def _compressed(data: Any) -> np.ndarray:
    img = cv2.imdecode(np.frombuffer(bytes(data), np.uint8), cv2.IMREAD_COLOR)
    if img is None:
        raise ValueError("CompressedImage data cannot be decoded")
    return img


def _is_bag(p: Path) -> bool:
    return (p.is_file() and p.suffix == ".bag") or (p.is_dir() and (p / "metadata.yaml").is_file())


def _bag_frames(path: Path, topics: Sequence[str]) -> Iterator[Frame]:
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    with AnyReader([path], default_typestore=get_typestore(Stores.ROS1_NOETIC)) as reader:
        conns = [c for c in reader.connections if c.msgtype in IMAGE_TYPES]
        found = sorted({c.topic for c in conns})
        if topics:
            missing = [t for t in topics if t not in found]
            if missing:
                raise ValueError(f"topics: {', '.join(missing)} not in bag {path} (image topics: {', '.join(found) or 'none'})")
            conns = [c for c in conns if c.topic in topics]
        if not conns:
            raise ValueError(f"bag {path} has no sensor_msgs/Image or CompressedImage topic")
        counts: Dict[str, int] = {}
        for conn, t_ns, raw in reader.messages(connections=conns):
            msg: Any = reader.deserialize(raw, conn.msgtype)
            if conn.msgtype.endswith("CompressedImage"):
                img = _compressed(msg.data)
            else:
                img = image_from_ros(msg.encoding, msg.height, msg.width, msg.step, msg.data)
            i = counts.get(conn.topic, 0)
            counts[conn.topic] = i + 1
            stamp = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
            yield Frame(img, f"{path.name}{conn.topic}", "bag", i, f"{i:06d}", stamp if stamp > 0 else t_ns * 1e-9)


def _capture_frames(cap: "cv2.VideoCapture", stream: str, kind: str) -> Iterator[Frame]:
    fps = float(cap.get(cv2.CAP_PROP_FPS)) or None
    i = 0
    try:
        while True:
            ok, img = cap.read()
            if not ok:
                break
            pos = cap.get(cv2.CAP_PROP_POS_MSEC) if kind == "video" else None
            yield Frame(img, stream, kind, i, f"{i:06d}", None if pos is None else pos / 1000.0, fps)
            i += 1
    finally:
        cap.release()


def _image_frames(files: Sequence[Path], stream: str) -> Iterator[Frame]:
    for i, f in enumerate(files):
        img = cv2.imread(str(f), cv2.IMREAD_COLOR)
        if img is None:
            raise ValueError(f"cannot read image {f}")
        yield Frame(img, stream, "image", i, f.stem, None)


def open_input(spec: str, topics: Sequence[str] = ()) -> Iterator[Frame]:
    """The frames of one input (see the module docstring for how ``spec`` is read).

    Raises:
        FileNotFoundError: no such file or folder.
        ValueError: a camera or video that cannot be opened, an unreadable image, a folder without
            images, a bag without (the named) image topics.
    """
    if not isinstance(spec, str):
        raise TypeError(f"input must be a str, got {type(spec).__name__}")
    if spec.isdigit():
        cap = cv2.VideoCapture(int(spec))
        if not cap.isOpened():
            raise ValueError(f"camera {spec} cannot be opened")
        return _capture_frames(cap, f"camera{spec}", "camera")
    p = Path(spec)
    if not p.exists():
        raise FileNotFoundError(f"input {spec} does not exist")
    if _is_bag(p):
        return _bag_frames(p, topics)
    if p.is_dir():
        files = sorted(f for f in p.iterdir() if f.is_file() and f.suffix.lower() in IMAGE_SUFFIXES)
        if not files:
            raise ValueError(f"folder {spec} holds no images ({', '.join(IMAGE_SUFFIXES)})")
        return _image_frames(files, p.name or str(p))
    if p.suffix.lower() in IMAGE_SUFFIXES:
        return _image_frames([p], p.stem)
    cap = cv2.VideoCapture(str(p))
    if not cap.isOpened():
        cap.release()
        raise ValueError(f"cannot open {spec} as a video (nor is it an image: {', '.join(IMAGE_SUFFIXES)})")
    return _capture_frames(cap, p.stem, "video")


def frames(inputs: Sequence[str], topics: Sequence[str] = ()) -> Iterator[Frame]:
    """The frames of every input in turn. All inputs are checked (opened) before the first frame."""
    if isinstance(inputs, str):
        raise TypeError("inputs must be a sequence of str, got a str")
    if topics and not all(isinstance(t, str) for t in topics):
        raise TypeError("topics must be a sequence of str")
    for spec in inputs:
        if not isinstance(spec, str):
            raise TypeError(f"inputs must hold str, got {type(spec).__name__}")
        if not spec.isdigit() and not Path(spec).exists():
            raise FileNotFoundError(f"input {spec} does not exist")
    for spec in inputs:
        yield from open_input(spec, topics)


def _det_dict(d: Detection) -> Dict[str, Any]:
    return {"x": d.x, "y": d.y, "w": d.w, "h": d.h, "cx": round(d.cx, 2), "cy": round(d.cy, 2), "r": round(d.r, 2),
            "score": round(d.score, 3)}


def frame_record(frame: Frame, dets: Sequence[Detection], track: Track, ms: Dict[str, float]) -> Dict[str, Any]:
    """The JSON object written for one frame."""
    return {"stream": frame.stream, "kind": frame.kind, "frame": frame.index, "name": frame.name,
            "stamp": None if frame.stamp is None else round(frame.stamp, 6),
            "width": int(frame.image.shape[1]), "height": int(frame.image.shape[0]),
            "detections": [_det_dict(d) for d in dets], "track": track.to_dict(),
            "ms": {k: round(v, 3) for k, v in ms.items()}}


def annotate(image: np.ndarray, dets: Sequence[Detection], track: Track) -> np.ndarray:
    """``draw(image, dets)`` plus the track: a cross at its position (yellow tracking, magenta coasting),
    a line along its velocity (10 frames ahead) and its state."""
    out = draw(image, list(dets))
    if track.state in (TRACKING, COASTING) and track.x is not None and track.y is not None:
        colour = (0, 255, 255) if track.state == TRACKING else (255, 0, 255)
        c = (int(round(track.x)), int(round(track.y)))
        cv2.drawMarker(out, c, colour, cv2.MARKER_CROSS, 16, 2)
        if track.vx is not None and track.vy is not None:
            cv2.line(out, c, (int(round(track.x + 10 * track.vx)), int(round(track.y + 10 * track.vy))), colour, 1)
    cv2.putText(out, track.state, (4, out.shape[0] - 6), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1)
    return out


def check_display() -> None:
    """Raise :class:`DisplayUnavailable` unless a window can be shown (a display and an OpenCV with highgui).

    ``opencv-python-headless`` has no highgui: every window call fails there, whatever the display.
    """
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise DisplayUnavailable("--show needs a display, but neither DISPLAY nor WAYLAND_DISPLAY is set; "
                                 "use --out to write annotated frames instead")
    try:
        cv2.namedWindow("ahcc")
    except cv2.error:
        raise DisplayUnavailable(f"--show needs OpenCV with highgui (the opencv-python wheel), but cv2 "
                                 f"{cv2.__version__} here has none (opencv-python-headless?); use --out to "
                                 f"write annotated frames instead") from None


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_") or "stream"


class _Sink:
    """Where annotated frames go (see the module docstring)."""

    def __init__(self, out: Optional[str]) -> None:
        self.path = None if out is None else Path(out)
        self.single = self.path is not None and self.path.suffix.lower() in VIDEO_SUFFIXES
        if self.path is not None:
            (self.path.parent if self.single else self.path).mkdir(parents=True, exist_ok=True)
        self.writers: Dict[str, "cv2.VideoWriter"] = {}
        self.sizes: Dict[str, Tuple[int, int]] = {}
        self.names: Set[str] = set()
        self.written: List[str] = []

    def _writer(self, key: str, path: Path, size: Tuple[int, int], fps: float) -> "cv2.VideoWriter":
        w = self.writers.get(key)
        if w is None:
            cc = _FOURCC.get(path.suffix.lower(), "MJPG")
            w = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*cc), fps, size)
            if not w.isOpened():
                raise ValueError(f"out: cannot write video {path} (codec {cc}); try a .avi file")
            self.writers[key], self.sizes[key] = w, size
            self.written.append(str(path))
        return w

    def put(self, frame: Frame, img: np.ndarray) -> None:
        if self.path is None:
            return
        fps = frame.fps if frame.fps and frame.fps > 0 else 30.0
        if self.single or frame.kind != "image":
            key = "" if self.single else frame.stream
            path = self.path if self.single else self.path / f"{_safe(frame.stream)}_ahcc.avi"
            w = self._writer(key, path, (img.shape[1], img.shape[0]), fps)
            size = self.sizes[key]
            if (img.shape[1], img.shape[0]) != size:
                img = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
            w.write(img)
            return
        name = f"{_safe(frame.name)}_ahcc.jpg"
        if name in self.names:
            name = f"{_safe(frame.stream)}_{frame.index:06d}_{name}"
        self.names.add(name)
        cv2.imwrite(str(self.path / name), img)
        self.written.append(str(self.path / name))

    def close(self) -> None:
        for w in self.writers.values():
            w.release()
        self.writers.clear()


def run(
    inputs: Sequence[str],
    detector: Optional[Detector] = None,
    make_tracker: Callable[[], Tracker] = Tracker,
    out: Optional[str] = None,
    json_out: Optional[TextIO] = None,
    show: bool = False,
    topics: Sequence[str] = (),
    max_frames: Optional[int] = None,
    log: Optional[TextIO] = None,
    fps_every: float = 1.0,
) -> Dict[str, Any]:
    """Detect and track in every frame of ``inputs``; returns a summary (frames, seconds, fps, per-stage
    median ms, files written). ``json_out`` gets one JSON line per frame; ``log`` (None: silent) gets a frames-per-second
    line every ``fps_every`` seconds and a final one; ``show`` displays each annotated frame (``q`` stops).

    Raises:
        DisplayUnavailable: ``show`` where no window can be opened (checked before any work).
        FileNotFoundError, ValueError: see :func:`open_input`.
    """
    if show:
        check_display()
    if max_frames is not None:
        from .._internal.validate import check_int

        max_frames = check_int("max_frames", max_frames, minimum=1)
    det = detector if detector is not None else Detector()
    sink = _Sink(out)
    trackers: Dict[str, Tracker] = {}
    times: Dict[str, List[float]] = {"read": [], "detect": [], "track": [], "total": []}
    n = 0
    t_start = t_last = time.perf_counter()
    n_last = 0
    it = frames(inputs, topics)
    try:
        while max_frames is None or n < max_frames:
            t0 = time.perf_counter()
            frame = next(it, None)
            if frame is None:
                break
            t1 = time.perf_counter()
            dets = det.detect(frame.image)
            t2 = time.perf_counter()
            tracker = trackers.get(frame.stream)
            if tracker is None:
                tracker = trackers[frame.stream] = make_tracker()
            track = tracker.update(dets)
            t3 = time.perf_counter()
            ms = {"read": 1e3 * (t1 - t0), "detect": 1e3 * (t2 - t1), "track": 1e3 * (t3 - t2), "total": 1e3 * (t3 - t0)}
            for k, v in ms.items():
                times[k].append(v)
            n += 1
            if json_out is not None:
                json_out.write(json.dumps(frame_record(frame, dets, track, ms)) + "\n")
                json_out.flush()
            if out is not None or show:
                img = annotate(frame.image, dets, track)
                sink.put(frame, img)
                if show:
                    cv2.imshow("ahcc", img)
                    if cv2.waitKey(1) & 0xFF == ord("q"):
                        break
            now = time.perf_counter()
            if log is not None and now - t_last >= fps_every:
                log.write(f"ahcc detect: {n} frames, {(n - n_last) / (now - t_last):.1f} fps\n")
                log.flush()
                t_last, n_last = now, n
    finally:
        sink.close()
        if show:
            cv2.destroyAllWindows()
    elapsed = time.perf_counter() - t_start
    median_ms = {k: round(float(np.median(v)), 3) for k, v in times.items() if v}
    summary: Dict[str, Any] = {"frames": n, "seconds": round(elapsed, 3), "fps": round(n / elapsed, 2) if elapsed > 0 else None,
               "median_ms": median_ms,
               "written": sink.written}
    if log is not None:
        log.write(f"ahcc detect: {n} frames in {elapsed:.2f} s, {summary['fps']} fps "
                  f"(detect median {median_ms.get('detect', 0)} ms)\n")
        log.flush()
    return summary
