"""``ahcc detect`` (streams: images, folders, videos, cameras, ROS bags) and ``ahcc ros`` (the ROS 1 node)."""

from __future__ import annotations

import argparse
import sys
from typing import Any

__all__ = ["add_parsers"]


def cmd_detect(args: argparse.Namespace) -> int:
    from ..pipeline.detector import Detector
    from ..stream.sources import DisplayUnavailable, run
    from ..stream.tracker import Tracker

    det = Detector(model=args.model, profile=args.profile, num_threads=args.threads)
    Tracker(max_coast=args.max_coast)  # parameters checked before any input is opened
    json_out: Any = None
    try:
        if args.json == "-":
            json_out = sys.stdout
        elif args.json is not None:
            json_out = open(args.json, "w")
        run(args.inputs, det, lambda: Tracker(max_coast=args.max_coast), out=args.out, json_out=json_out,
            show=args.show, topics=args.topic or (), max_frames=args.max_frames, log=sys.stderr)
    except DisplayUnavailable as e:
        print(f"ahcc detect: {e}", file=sys.stderr)
        return 2
    finally:
        if json_out is not None and json_out is not sys.stdout:
            json_out.close()
    return 0


def cmd_ros(args: argparse.Namespace) -> int:
    from ..stream.ros import RosUnavailable, run

    try:
        return run(args)
    except RosUnavailable as e:
        print(f"ahcc ros: {e}", file=sys.stderr)
        return 2


def add_parsers(sub: Any) -> None:
    d = sub.add_parser("detect", help="detect and track the ball in images, folders, videos, a camera or ROS bags")
    d.add_argument("inputs", nargs="+", metavar="INPUT",
                   help="image file, folder of images, video file, camera index (0, 1, ...) or ROS bag (.bag, or a ROS 2 bag folder)")
    d.add_argument("--model", help="a bundled model's name (ahcc models), a model bundle folder, or a cascade XML file "
                                   "(default: the default bundled model)")
    d.add_argument("--profile", default=None, help="ball colour profile: auto or a name (default: the model's)")
    d.add_argument("--out", help="annotated output: a video file (.avi, .mp4) or a folder (images, one .avi per video stream)")
    d.add_argument("--json", nargs="?", const="-", metavar="PATH",
                   help="one JSON line per frame (detections, track, timing) to stdout, or to PATH")
    d.add_argument("--show", action="store_true", help="show the annotated frames (needs a display and OpenCV with highgui)")
    d.add_argument("--topic", action="append", metavar="NAME", help="bag image topic to read (repeatable; default: all image topics)")
    d.add_argument("--max-frames", type=int, help="stop after this many frames")
    d.add_argument("--max-coast", type=int, default=5, help="frames the track coasts without a detection (default 5)")
    d.add_argument("--threads", type=int, default=1, help="cascade worker threads (default 1)")
    d.set_defaults(func=cmd_detect)
    from ..stream.ros import add_arguments

    r = sub.add_parser("ros", help="run the ROS 1 node (sensor_msgs/Image in, geometry_msgs/PointStamped out)")
    add_arguments(r)
    r.set_defaults(func=cmd_ros)
