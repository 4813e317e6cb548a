"""``ahcc detect`` and ahcc_native.stream.sources: images, folders, a video written here, a ROS 1 bag written here."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any, Dict, List

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.cli.main import main
from ahcc_native.data import SAMPLES
from ahcc_native.stream.sources import DisplayUnavailable, check_display, image_from_ros, run

ORANGE = sorted((SAMPLES / "orange_ball").glob("*.jpg"))  # 640 (H) x 480 (W) NAO frames with an orange ball


def _lines(text: str) -> List[Dict[str, Any]]:
    return [json.loads(s) for s in text.splitlines() if s.strip()]


def _same(dets: List[Dict[str, Any]], ref: List[an.Detection]) -> None:
    assert [(d["x"], d["y"], d["w"], d["h"]) for d in dets] == [(d.x, d.y, d.w, d.h) for d in ref]


# --- image_from_ros --------------------------------------------------------------------------------

@pytest.mark.parametrize("pad", [0, 5])
def test_image_from_ros_encodings(pad: int) -> None:
    img = cv2.imread(str(ORANGE[0]))[:37, :23]  # odd sizes
    h, w = img.shape[:2]

    def payload(a: np.ndarray) -> bytes:
        rows = a.reshape(h, -1)
        return np.hstack([rows, np.full((h, pad), 7, np.uint8)]).tobytes()

    np.testing.assert_array_equal(image_from_ros("bgr8", h, w, 3 * w + pad, payload(img)), img)
    rgb = np.ascontiguousarray(img[..., ::-1])
    np.testing.assert_array_equal(image_from_ros("rgb8", h, w, 3 * w + pad, bytearray(payload(rgb))), img)
    grey = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    out = image_from_ros("mono8", h, w, w + pad, np.frombuffer(payload(grey), np.uint8))
    assert out.shape == (h, w, 3) and all((out[..., c] == grey).all() for c in range(3))
    buf = bytearray(payload(img))
    out = image_from_ros("bgr8", h, w, 3 * w + pad, memoryview(buf))
    buf[0] ^= 0xFF
    assert out[0, 0, 0] == img[0, 0, 0]  # a copy, not a view of the message buffer
    data = payload(img)
    view = image_from_ros("bgr8", h, w, 3 * w + pad, data, copy=False)  # the ROS node's call
    np.testing.assert_array_equal(view, img)
    assert np.shares_memory(view, np.frombuffer(data, np.uint8)) and not view.flags.writeable
    assert not np.shares_memory(image_from_ros("rgb8", h, w, 3 * w + pad, data, copy=False), np.frombuffer(data, np.uint8))
    with pytest.raises(TypeError, match="copy"):
        image_from_ros("bgr8", h, w, 3 * w + pad, data, copy=1)  # type: ignore[arg-type]


@pytest.mark.parametrize("args, exc, match", [
    (("yuv422", 2, 2, 4, bytes(8)), ValueError, "encoding"),
    (("bgr16", 2, 2, 12, bytes(24)), ValueError, "encoding"),
    ((b"bgr8", 2, 2, 6, bytes(12)), TypeError, "encoding"),
    (("bgr8", 0, 2, 6, b""), ValueError, "height"),
    (("bgr8", 2, -1, 6, bytes(12)), ValueError, "width"),
    (("bgr8", 2, 2, 5, bytes(10)), ValueError, "step"),
    (("bgr8", 2, 2, 6, bytes(11)), ValueError, "data"),
    (("bgr8", 2, 2, 6, bytes(13)), ValueError, "data"),
    (("bgr8", 2, 2, 6, [0] * 12), TypeError, "data"),
    (("bgr8", 2, 2, 6, np.zeros(12, np.uint16)), TypeError, "data"),
    (("bgr8", 2.0, 2, 6, bytes(12)), TypeError, "height"),
])
def test_image_from_ros_refuses(args: tuple, exc: type, match: str) -> None:
    with pytest.raises(exc, match=match):
        image_from_ros(*args)


# --- images and folders ------------------------------------------------------------------------------

def test_detect_images_json_and_annotated_out(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "out"
    assert main(["detect", *map(str, ORANGE), "--json", "--out", str(out)]) == 0
    cap = capsys.readouterr()
    recs = _lines(cap.out)
    assert [r["name"] for r in recs] == [f.stem for f in ORANGE]
    for r, f in zip(recs, ORANGE):
        img = cv2.imread(str(f))
        ref = an.detect(img)
        _same(r["detections"], ref)
        assert (r["width"], r["height"]) == (480, 640) and r["kind"] == "image"
        # each image file is its own stream: the track starts at its best detection
        assert r["track"]["state"] == ("tracking" if ref else "lost")
        if ref:
            assert (r["track"]["x"], r["track"]["y"]) == pytest.approx((ref[0].cx, ref[0].cy), abs=1e-3)
        assert set(r["ms"]) == {"read", "detect", "track", "total"} and r["ms"]["detect"] > 0
        written = cv2.imread(str(out / f"{f.stem}_ahcc.jpg"))
        assert written is not None and written.shape == img.shape
    assert "fps" in cap.err


def test_detect_folder_is_one_tracked_sequence(tmp_path: Path) -> None:
    seq = tmp_path / "seq"
    seq.mkdir()
    for i in range(3):
        shutil.copy(ORANGE[1], seq / f"{i:02d}.jpg")
    (seq / "notes.txt").write_text("not an image")
    jl = tmp_path / "frames.jsonl"
    assert main(["detect", str(seq), "--json", str(jl)]) == 0
    recs = _lines(jl.read_text())
    assert [r["frame"] for r in recs] == [0, 1, 2] and {r["stream"] for r in recs} == {"seq"}
    assert [r["track"]["hits"] for r in recs] == [1, 2, 3]  # one track across the folder
    assert all(r["track"]["state"] == "tracking" for r in recs)


# --- video -----------------------------------------------------------------------------------------

def _write_video(path: Path, frames: List[np.ndarray], fps: float = 10.0) -> None:
    h, w = frames[0].shape[:2]
    vw = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), fps, (w, h))
    assert vw.isOpened(), "this OpenCV cannot write MJPG .avi"
    for f in frames:
        vw.write(f)
    vw.release()


def test_detect_video_file_and_video_out(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    frames = [cv2.imread(str(f)) for f in ORANGE for _ in range(2)]
    clip = tmp_path / "clip.avi"
    _write_video(clip, frames)
    cap = cv2.VideoCapture(str(clip))
    decoded = []
    while True:
        ok, img = cap.read()
        if not ok:
            break
        decoded.append(img)
    cap.release()
    assert len(decoded) == len(frames)
    out = tmp_path / "annotated.avi"
    assert main(["detect", str(clip), "--json", "--out", str(out)]) == 0
    recs = _lines(capsys.readouterr().out)
    assert len(recs) == len(frames) and all(r["kind"] == "video" and r["stream"] == "clip" for r in recs)
    for r, img in zip(recs, decoded):
        _same(r["detections"], an.detect(img))  # the JPEG-decoded frame, as read back
    assert recs[1]["stamp"] == pytest.approx(0.1, abs=1e-3)  # 10 fps
    back = cv2.VideoCapture(str(out))
    n = 0
    while back.read()[0]:
        n += 1
    back.release()
    assert n == len(frames)


def test_max_frames_and_output_folder_for_video(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    clip = tmp_path / "c.avi"
    _write_video(clip, [cv2.imread(str(ORANGE[0]))] * 5)
    assert main(["detect", str(clip), "--json", "--max-frames", "2", "--out", str(tmp_path / "o")]) == 0
    assert len(_lines(capsys.readouterr().out)) == 2
    assert (tmp_path / "o" / "c_ahcc.avi").is_file()


# --- ROS bags --------------------------------------------------------------------------------------

def _write_bag(path: Path, items: List[tuple]) -> None:
    """A ROS 1 bag: items of (topic, BGR image, encoding, stamp seconds)."""
    from rosbags.rosbag1 import Writer
    from rosbags.typesys import Stores, get_typestore

    ts = get_typestore(Stores.ROS1_NOETIC)
    Image, Header, Time = (ts.types[k] for k in ("sensor_msgs/msg/Image", "std_msgs/msg/Header", "builtin_interfaces/msg/Time"))
    with Writer(path) as w:
        conns: Dict[str, Any] = {}
        for i, (topic, img, enc, t) in enumerate(items):
            if topic not in conns:
                conns[topic] = w.add_connection(topic, Image.__msgtype__, typestore=ts)
            a = img[..., ::-1] if enc == "rgb8" else img
            a = np.ascontiguousarray(a)
            sec = int(t)
            msg = Image(header=Header(seq=i, stamp=Time(sec=sec, nanosec=int(round((t - sec) * 1e9))), frame_id="cam"),
                        height=a.shape[0], width=a.shape[1], encoding=enc, is_bigendian=0, step=a.shape[1] * 3,
                        data=a.reshape(-1))
            w.write(conns[topic], int(t * 1e9), ts.serialize_ros1(msg, Image.__msgtype__))


def test_detect_bag_topics_by_name(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    a, b = (cv2.imread(str(f)) for f in ORANGE)
    bag = tmp_path / "run.bag"
    _write_bag(bag, [("/camera/image_raw", a, "bgr8", 10.0), ("/other/image", b, "rgb8", 10.02),
                     ("/camera/image_raw", a, "bgr8", 10.05), ("/camera/image_raw", b, "rgb8", 10.1)])
    assert main(["detect", str(bag), "--json", "--topic", "/camera/image_raw"]) == 0
    recs = _lines(capsys.readouterr().out)
    assert [r["stream"] for r in recs] == ["run.bag/camera/image_raw"] * 3
    assert [r["stamp"] for r in recs] == pytest.approx([10.0, 10.05, 10.1])
    for r, img in zip(recs, (a, a, b)):
        _same(r["detections"], an.detect(img))  # raw bgr8/rgb8: lossless
    assert main(["detect", str(bag), "--json"]) == 0  # all image topics, each its own stream
    recs = _lines(capsys.readouterr().out)
    assert sorted({r["stream"] for r in recs}) == ["run.bag/camera/image_raw", "run.bag/other/image"]
    assert len(recs) == 4
    assert [r["track"]["hits"] for r in recs if r["stream"].endswith("other/image")] == [1]


def test_bag_unknown_topic_is_a_clear_error(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bag = tmp_path / "x.bag"
    _write_bag(bag, [("/camera/image_raw", cv2.imread(str(ORANGE[0])), "bgr8", 1.0)])
    assert main(["detect", str(bag), "--topic", "/nope"]) == 2
    err = capsys.readouterr().err
    assert "/nope" in err and "/camera/image_raw" in err


# --- errors ----------------------------------------------------------------------------------------

def test_show_without_display_is_a_clear_error(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(DisplayUnavailable, match="display"):
        check_display()
    assert main(["detect", str(ORANGE[0]), "--show"]) == 2
    assert "--show needs a display" in capsys.readouterr().err


def test_show_with_headless_opencv_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    try:
        cv2.namedWindow("probe")
        cv2.destroyAllWindows()
        pytest.skip("this cv2 has highgui (not the headless wheel)")
    except cv2.error:
        pass
    monkeypatch.setenv("DISPLAY", ":0")
    with pytest.raises(DisplayUnavailable, match="highgui"):
        check_display()


@pytest.mark.parametrize("argv, match", [
    (["detect", "/nonexistent/x.jpg"], "does not exist"),
    (["detect", "99"], "camera 99 cannot be opened"),
    (["detect", "SAMPLE", "--model", "/nonexistent/m.xml"], "m.xml"),
    (["detect", "SAMPLE", "--max-coast", "-1"], "max_coast"),
    (["detect", "SAMPLE", "--max-frames", "0"], "max_frames"),
    (["detect", "TXT"], "cannot open"),
    (["detect", "EMPTY"], "holds no images"),
])
def test_detect_errors(argv: List[str], match: str, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "a.txt").write_text("x")
    (tmp_path / "empty").mkdir()
    sub = {"SAMPLE": str(ORANGE[0]), "TXT": str(tmp_path / "a.txt"), "EMPTY": str(tmp_path / "empty")}
    assert main([sub.get(a, a) for a in argv]) == 2
    assert match in capsys.readouterr().err


def test_run_api_returns_a_summary(tmp_path: Path) -> None:
    s = run([str(ORANGE[0])], log=None)
    assert s["frames"] == 1 and s["fps"] > 0 and s["written"] == []
    with pytest.raises(TypeError):
        run(str(ORANGE[0]), log=None)  # type: ignore[arg-type]
