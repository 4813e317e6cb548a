"""The ``ahcc`` command line."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Callable, Dict, Optional, Sequence, Tuple

import numpy as np

__all__ = ["main"]


def _read(path: str) -> np.ndarray:
    import cv2

    img = cv2.imread(path, cv2.IMREAD_COLOR)
    if img is None:
        raise SystemExit(f"ahcc: cannot read image {path}")
    return img


def _draw(img: np.ndarray, rects: np.ndarray, colour: Tuple[int, int, int] = (0, 255, 0)) -> np.ndarray:
    import cv2

    out = img.copy()
    for x, y, w, h in np.asarray(rects).reshape(-1, 4):
        cv2.rectangle(out, (int(x), int(y)), (int(x + w), int(y + h)), colour, 2)
    return out


def _median_ms(fn: Callable[[], object], repeat: int) -> float:
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return 1000.0 * float(np.median(ts))


def cmd_cascade(args: argparse.Namespace) -> int:
    from ..engine.cascade import CascadeClassifier

    clf = CascadeClassifier(args.cascade)
    out_dir = Path(args.out) if args.out else None
    if out_dir:
        out_dir.mkdir(parents=True, exist_ok=True)
    for path in args.images:
        img = _read(path)
        t = time.perf_counter()
        rects = clf.detect_multi_scale(img, args.scale_factor, args.min_neighbors, tuple(args.min_size), tuple(args.max_size),
                                       num_threads=args.threads)
        ms = 1000.0 * (time.perf_counter() - t)
        print(json.dumps({"image": path, "rects": rects.tolist(), "ms": round(ms, 3)}))
        if out_dir:
            import cv2

            cv2.imwrite(str(out_dir / (Path(path).stem + "_cascade.jpg")), _draw(img, rects))
    return 0


# The bundled model made for each sample folder's ball (data/samples/README.md); the demo runs each
# frame with its folder's model unless --model names one for every frame.
DEMO_MODELS = {"soccer_posneg": "white", "orange_ball": "orange", "robocup_msl": "msl"}


def cmd_demo(args: argparse.Namespace) -> int:
    import cv2

    from ..data import sample_frames
    from ..pipeline.detector import Detector, draw, panel
    from ..pipeline.registry import DEFAULT_MODEL_NAME

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cv2.setNumThreads(1)
    detectors: Dict[str, Detector] = {}
    print(f"AHCC pipeline demo, OpenCV {cv2.__version__}: "
          + (f"model {args.model} on every frame" if args.model else
             "each sample folder with the bundled model made for its ball (--model M: one model for all)"))
    panel_done = False
    for f in sample_frames():
        model = args.model or DEMO_MODELS.get(f.parent.name, DEFAULT_MODEL_NAME)
        if model not in detectors:
            det = detectors[model] = Detector(model=model)
            colour = "learned colour table" if det.colour_model is not None else f"profile {det.profile}"
            print(f"model {det.model} ({det.bundle.path or det.cascade_path}): stages {'+'.join(det.stages)}, {colour}")
        det = detectors[model]
        img = _read(str(f))
        dets, info = det.detect(img, debug=True)
        ms = _median_ms(lambda: det.detect(img), 3)
        name = f"{f.parent.name}/{f.name}" if f.parent.name != "samples" else f.name
        print(f"  {name} [{det.model}]: {img.shape[1]}x{img.shape[0]}, searched {100 * (info.candidates > 0).mean():.1f} % "
              f"of the frame, {len(info.windows)} windows, {len(dets)} balls "
              f"{[(d.x, d.y, d.w, d.h, round(d.score, 2)) for d in dets[:3]]}, {ms:.1f} ms")
        cv2.imwrite(str(out / (f.stem + "_balls.jpg")), draw(img, dets))
        if not panel_done and dets:
            cv2.imwrite(str(out / "panel.jpg"), panel(img, info, dets))
            panel_done = True
    print(f"annotated frames{' and panel.jpg' if panel_done else ''} written to {out}/")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="ahcc", description="Real-time ball detection for humanoid soccer robots.")
    sub = p.add_subparsers(dest="command", required=True)
    d = sub.add_parser("demo", help="run on the bundled sample frames and write annotated images")
    d.add_argument("--out", default="out/demo", help="folder for the annotated images (default out/demo)")
    d.add_argument("--model", default=None,
                   help="a bundled model's name or a bundle folder for every frame (default: each sample folder's own model)")
    d.set_defaults(func=cmd_demo)
    c = sub.add_parser("cascade", help="run an OpenCV cascade XML file on images (one JSON line per image)")
    c.add_argument("cascade", help="cascade XML file (OpenCV's new or old layout)")
    c.add_argument("images", nargs="+")
    c.add_argument("--scale-factor", type=float, default=1.1)
    c.add_argument("--min-neighbors", type=int, default=3)
    c.add_argument("--min-size", type=int, nargs=2, default=(0, 0), metavar=("W", "H"))
    c.add_argument("--max-size", type=int, nargs=2, default=(0, 0), metavar=("W", "H"))
    c.add_argument("--threads", type=int, default=1)
    c.add_argument("--out", help="write annotated images here")
    c.set_defaults(func=cmd_cascade)
    from . import stream as cli_stream
    cli_stream.add_parsers(sub)
    from .tools import add_parsers as add_tool_parsers  # synth, eval, calibrate, bench, models

    add_tool_parsers(sub)
    from .train import add_parsers as add_train_parsers

    add_train_parsers(sub)
    return p


def main(argv: Optional[Sequence[str]] = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except (ValueError, TypeError, FileNotFoundError) as e:
        print(f"ahcc: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
