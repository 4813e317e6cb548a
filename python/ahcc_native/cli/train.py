"""``ahcc samples``, ``ahcc train`` (opencv_createsamples and opencv_traincascade replacements) and
``ahcc fit`` (the whole recipe, labelled frames to a model bundle)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

__all__ = ["add_parsers"]


def cmd_samples(args: argparse.Namespace) -> int:
    from ..train.samples import Augment, make_samples, write_vec

    aug = Augment.none() if args.no_augment else Augment()
    s = make_samples(args.source, (args.width, args.height), count=args.num, seed=args.seed, augment=aug,
                     part=args.part, min_size=args.min_size)
    write_vec(args.out, s)
    print(json.dumps({"vec": str(args.out), "samples": int(len(s)), "width": args.width, "height": args.height}))
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    from ..train.cascade import train_cascade

    r = train_cascade(args.pos, args.neg, args.out, preset=args.preset, stages=args.stages, feature=args.feature,
                      mode=args.mode, width=args.width, height=args.height, min_hit_rate=args.min_hit_rate,
                      max_false_alarm=args.max_false_alarm, weight_trim_rate=args.weight_trim_rate,
                      max_depth=args.max_depth, max_weak=args.max_weak, num_pos=args.num_pos, num_neg=args.num_neg,
                      boost=args.boost, threads=args.threads, seed=args.seed, on_error=args.on_error)
    print(json.dumps({"cascade": str(r.cascade), "stages": len(r.stages), "weak": sum(s.weak for s in r.stages),
                      "stop": r.stop, "seconds": r.seconds}))
    return 0


def _border_arg(text: str) -> "int | str":
    from ..pipeline.bundle import MAX_BORDER

    if text == "auto":
        return text
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected auto or a number of pixels, got {text!r}") from None
    if not 0 <= v <= MAX_BORDER:
        raise argparse.ArgumentTypeError(f"expected auto or 0..{MAX_BORDER} pixels, got {v}")
    return v


def cmd_fit(args: argparse.Namespace) -> int:
    from ..train.fit import fit

    r = fit(args.datasets, args.out, preset=args.preset, part=args.part, name=args.name, on_error=args.on_error,
            progress=None if args.quiet else sys.stderr, init=args.init, val_fraction=args.val_fraction,
            threads=args.threads, seed=args.seed, border=args.border, colour=args.colour, box=args.box)
    v = r.validation
    print(json.dumps({"bundle": str(r.bundle), "seconds": r.seconds, "validation": {k: v.get(k) for k in
                      ("precision", "recall", "f1", "tp", "fp", "fn")}}))
    return 0


def add_parsers(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    s = sub.add_parser("samples", help="crop labelled objects into an OpenCV .vec file (with the paper's augmentation)")
    s.add_argument("source", help="an OpenCV info file, YOLO folder (images/ + labels/), VOC XML, or images/ + masks/")
    s.add_argument("--out", required=True, type=Path, help="the .vec file to write")
    s.add_argument("--width", type=int, default=24)
    s.add_argument("--height", type=int, default=24)
    s.add_argument("--num", type=int, default=None, help="samples to make (default one per box; more are augmented)")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--no-augment", action="store_true", help="plain crops only")
    s.add_argument("--part", choices=("train", "test", "all"), default="all", help="held-out rule split (default all)")
    s.add_argument("--min-size", type=int, default=8, help="skip boxes whose longer side is below this (pixels)")
    s.set_defaults(func=cmd_samples)

    t = sub.add_parser("train", help="train a Haar/LBP cascade (opencv_traincascade semantics); resumes in --out")
    t.add_argument("--pos", required=True, help="a .vec file, or a dataset to crop (info file, YOLO, VOC, masks)")
    t.add_argument("--neg", required=True, help="a bg file, a folder of images, or a dataset (its ball-free images)")
    t.add_argument("--out", required=True, type=Path, help="folder for cascade.xml, params.xml and stageK.xml")
    t.add_argument("--preset", choices=("paper",), default=None,
                   help="paper: 20 stages, HAAR, min hit 0.995, max false alarm 0.5, maxDepth 3, 24x24")
    t.add_argument("--stages", type=int, default=None, help="default 20")
    t.add_argument("--feature", choices=("HAAR", "LBP"), type=str.upper, default=None, help="default HAAR")
    t.add_argument("--mode", choices=("BASIC", "CORE", "ALL"), type=str.upper, default=None, help="default BASIC")
    t.add_argument("--width", type=int, default=None, help="default 24")
    t.add_argument("--height", type=int, default=None, help="default 24")
    t.add_argument("--min-hit-rate", type=float, default=None, help="default 0.995")
    t.add_argument("--max-false-alarm", type=float, default=None, help="default 0.5")
    t.add_argument("--weight-trim-rate", type=float, default=None, help="default 0.95")
    t.add_argument("--max-depth", type=int, default=None, help="default 1")
    t.add_argument("--max-weak", type=int, default=None, help="default 100")
    t.add_argument("--num-pos", type=int, default=None, help="default: the most the positives allow over all stages")
    t.add_argument("--num-neg", type=int, default=None, help="default 1000")
    t.add_argument("--boost", choices=("GAB", "DAB", "RAB"), type=str.upper, default=None, help="default GAB")
    t.add_argument("--threads", type=int, default=None, help="default: all CPUs (results do not depend on it)")
    t.add_argument("--seed", type=int, default=0, help="seeds the augmentation when --pos is a dataset")
    t.add_argument("--on-error", choices=("raise", "skip"), default="raise",
                   help="an unreadable or truncated image: stop (raise, default) or report it and leave it out (skip)")
    t.set_defaults(func=cmd_train)

    f = sub.add_parser("fit", help="the whole recipe: labelled frames -> a model bundle (profiles, candidates, cascade, "
                                   "score, operating point)")
    f.add_argument("datasets", nargs="+", help="labelled sets (YOLO, VOC, masks or an info file; see ahcc eval)")
    f.add_argument("--out", required=True, type=Path, help="the bundle folder to write (replaced atomically)")
    f.add_argument("--val-fraction", type=float, default=None,
                   help="share of the frames kept for choosing the operating point (default 0.2)")
    f.add_argument("--threads", type=int, default=None, help="training threads (default: all CPUs)")
    f.add_argument("--seed", type=int, default=None, help="seeds the validation split and the augmentation (default 0)")
    f.add_argument("--preset", choices=("default", "fast", "paper"), default="default",
                   help="default: Haar stumps, 20 stages; fast: 10 stages (a first look); paper: depth-3 trees")
    f.add_argument("--part", choices=("all", "train", "test"), default="all",
                   help="which frames of each set (the held-out rule; default all: pass train to keep the "
                        "held-out part for ahcc eval)")
    f.add_argument("--name", default=None, help="the model's name (default: the folder's)")
    f.add_argument("--init", default=None, metavar="MODEL",
                   help="adapt this model (a bundled name, a bundle folder or a cascade XML) to the frames: keep its "
                        "cascade, learn colours, sizes, candidates, score and operating point (minutes, no training)")
    f.add_argument("--on-error", choices=("raise", "skip"), default="raise",
                   help="an unreadable image: stop (raise, default) or report it and leave it out (skip)")
    f.add_argument("--border", type=_border_arg, default=None, metavar="auto|N",
                   help="black pixels scanned around the frame, so that balls cut by its edge are found: N, or auto "
                        "(twice the window when more than 2 %% of the labelled balls are cut; default 0)")
    f.add_argument("--colour", choices=("auto", "table", "box"), default=None,
                   help="the candidates' ball colour: auto (the learned colour table or HSV box, whichever keeps more "
                        "balls within the window budget; default), table, or box (the HSV box alone: a table learns "
                        "the ball colours the background lacks, which for a white ball are its tinted pixels only)")
    f.add_argument("--box", choices=("mean", "best"), default=None,
                   help="a ball's box: mean (the score-weighted mean of the cascade's windows on it; default) or best "
                        "(its best-scored window)")
    f.add_argument("--quiet", action="store_true", help="no progress output")
    f.set_defaults(func=cmd_fit)
