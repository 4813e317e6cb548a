"""The tool subcommands of ``ahcc``: ``synth``, ``eval``, ``calibrate``, ``bench``, ``models``.

Registered by ``cli.build_parser()`` through :func:`add_parsers`.
"""

from __future__ import annotations

import argparse
import datetime
import json
from pathlib import Path
from typing import Any, Dict, List, Optional

import numpy as np

from ..evaluate.bench import DEFAULT_METHODS, METHODS, machine
from ..pipeline.detector import ABLATION

__all__ = ["add_parsers", "resolve_model", "resolve_profile"]


def resolve_model(model: Optional[str]) -> Any:
    """The model bundle of ``--model``: a bundled model's name (``ahcc models``), a bundle folder (or
    its model.json), or a cascade XML file; None is the default bundled model."""
    from ..pipeline.bundle import resolve_model as resolve

    return resolve(model)


def resolve_profile(profile: Optional[str]) -> Any:
    """``"auto"``, a ``PROFILES`` name, or an ``HsvProfile`` loaded from a JSON file; None means the
    model's own profile."""
    from ..pipeline.color import PROFILES, load_profile

    if profile is None:
        return None
    if profile == "auto" or profile in PROFILES:
        return profile
    if Path(profile).suffix.lower() == ".json" or Path(profile).is_file():
        return load_profile(profile)
    raise ValueError(f"--profile {profile!r}: expected 'auto', one of {', '.join(sorted(PROFILES))}, or a JSON file")


def _subset(items: List[Any], limit: Optional[int]) -> List[Any]:
    """``limit`` items spread evenly over ``items`` (keeps their mix of folders), or all of them."""
    if not limit or limit >= len(items):
        return items
    idx = np.unique(np.linspace(0, len(items) - 1, limit).round().astype(int))
    return [items[i] for i in idx]


def _fmt(v: Optional[float]) -> str:
    return "   -" if v is None else f"{100 * v:5.1f}"


def _print_summary(s: Dict[str, Any]) -> None:
    im, ob = s["image"], s["object"]
    if im:
        print(f"  image level ({im['images']} images): TP {im['tp']}  FP {im['fp']}  FN {im['fn']}  TN {im['tn']}  "
              f"accuracy {_fmt(im['accuracy'])} %  precision {_fmt(im['precision'])} %  recall {_fmt(im['recall'])} %  "
              f"F1 {_fmt(im['f1'])} %")
    if ob:
        b = ob["best_f1"]
        print(f"  object level (IoU >= {ob['iou_threshold']}, {ob['balls']} balls): TP {ob['tp']}  FP {ob['fp']}  "
              f"FN {ob['fn']}  precision {_fmt(ob['precision'])} %  recall {_fmt(ob['recall'])} %  F1 {_fmt(ob['f1'])} %  "
              f"FP/image {ob['fp_per_image']:.2f}  AP {_fmt(ob['ap'])} %")
        c = ob["centre_rule"]
        print(f"  diagnostic, centre-in-box matching: TP {c['tp']}  FP {c['fp']}  precision {_fmt(c['precision'])} %  "
              f"recall {_fmt(c['recall'])} %  F1 {_fmt(c['f1'])} %")
        print(f"  best-F1 score threshold {b['threshold']:.2f}: precision {_fmt(b['precision'])} %  recall "
              f"{_fmt(b['recall'])} %  F1 {_fmt(b['f1'])} %  FP/image {b['fp_per_image']:.2f}")
    else:
        print("  object level: not available (the set has image-level labels only)")
    print(f"  detector time per image: mean {s['ms_per_image']['mean']:.1f} ms, median {s['ms_per_image']['median']:.1f} ms")


def cmd_synth(args: argparse.Namespace) -> int:
    from ..data.synth import backdrops, generate, sheet

    if args.n == 0 and args.sheet:  # only the sheet of an existing folder
        print(f"picture sheet of {args.out} written to {sheet(args.out, args.sheet)}")
        return 0
    real = backdrops(args.backgrounds, "train") if args.backgrounds else ()
    out = generate(args.out, args.n, args.ball, args.seed, (args.width, args.height), args.negatives,
                   patterns=args.patterns, backgrounds=real, real_share=args.real_share,
                   keep_balls=not args.clear_of_balls, show_progress=not args.no_progress, max_balls=args.max_balls,
                   on_field=args.on_field)
    where = f", {args.real_share:.0%} of them into {len(real)} real frames" if real else ""
    print(f"{args.n} {args.ball}-ball scenes (seed {args.seed}{where}) written to {out}/images, YOLO labels in {out}/labels")
    if args.sheet:
        print(f"picture sheet: {sheet(out, args.sheet)}")
    return 0


def cmd_eval(args: argparse.Namespace) -> int:
    import cv2

    from ..pipeline.detector import Detector
    from ..data.datasets import load
    from ..evaluate.metrics import run, summarise
    from ..pipeline.detector import STAGES, check_stages

    cv2.setNumThreads(1)
    bundle = resolve_model(args.model)
    profile = resolve_profile(args.profile)
    stage_sets = ABLATION if args.ablation else (check_stages(args.stages) if args.stages else bundle.stages,)
    ds = load(args.dataset)
    part_items = ds.part(args.part)
    items = _subset(part_items, args.limit)
    if not items:
        raise ValueError(f"dataset {args.dataset}: the {args.part!r} part is empty")
    seen = _seen(bundle, items)
    if seen and not args.allow_seen:
        raise ValueError(f"{len(seen)} of the {len(items)} images to score were used to fit model {bundle.name} "
                         f"(its trained_on list), e.g. {seen[0]}: score a part it did not see (--part test after "
                         "ahcc fit --part train), or pass --allow-seen to score them anyway (not a held-out figure)")
    shown = bundle.ball if profile is None else profile
    prof_name = shown if isinstance(shown, str) else f"{shown.name} {shown.lower}..{shown.upper}"
    header = {"dataset": f"{ds.root} ({ds.kind})",
              "split": f"{args.part} ({'held out: index % 5 == 4 per folder' if args.part == 'test' else args.part}), "
                       f"{len(items)} of {len(part_items)} images" + (" (evenly spaced subset)" if len(items) < len(part_items) else ""),
              "model": f"{bundle.name}: {bundle.path or bundle.cascade}", "profile": prof_name, "iou threshold": args.iou,
              "date": datetime.date.today().isoformat(), "machine": machine()}
    print(f"ahcc eval: {header['dataset']}, {header['split']}\n  model {header['model']}, profile {prof_name}")
    rows: List[Dict[str, Any]] = []
    records: List[Any] = []
    for st in stage_sets:
        det = Detector(model=bundle, profile=profile, stages=st)
        recs = run(items, det.detect, desc=f"  {'+'.join(st):<24}", show_progress=not args.no_progress, jobs=args.jobs)
        s = summarise(recs, args.iou)
        rows.append({"stages": st, "summary": s})
        print(f" stages {' + '.join(st)}")
        _print_summary(s)
        records = recs
    cand = None
    last = rows[-1]["stages"]
    if "hsv" in last and "cascade" in last and any(len(it.boxes) for it in items):
        from ..data.datasets import read_image
        from ..train.fit import candidate_stats

        det = Detector(model=bundle, profile=profile, stages=last)
        boxed = [it for it in items if len(it.boxes)]
        cand = candidate_stats([read_image(it.path) for it in boxed], boxed, det)
        print(f"  candidates ({cand['balls']} balls): inside the hull {_fmt(cand['hull_recall'])} % "
              f"(hull {_fmt(cand['roi_share'])} % of the frame); on a candidate band of their size "
              f"{_fmt(cand['candidate_recall'])} % (searched {_fmt(cand['searched_share'])} % of the frame)")
        rows[-1]["summary"]["candidates"] = cand
    if seen:
        print(f"  NOTE: {len(seen)} of these images were used to fit this model: these are not held-out figures")
        header["seen_images"] = len(seen)
    if args.ablation:
        print("\nAblation (the paper's Table 4; image level):")
        print(f"  {'stages':<34} accuracy  recall  precision    F1   object F1  FP/image")
        for r in rows:
            im, ob = r["summary"]["image"] or {}, r["summary"]["object"]
            print(f"  {' + '.join(r['stages']):<34} {_fmt(im.get('accuracy'))}   {_fmt(im.get('recall'))}   "
                  f"{_fmt(im.get('precision'))}    {_fmt(im.get('f1'))}   {_fmt(ob['f1'] if ob else None)}     "
                  f"{format(ob['fp_per_image'], '.2f') if ob else '   -'}")
    if args.report:
        from ..evaluate.report import write_report

        title = f"ahcc eval: {Path(ds.root).name}, {args.part} split"
        path = write_report(Path(args.report), title, header, rows[-1]["summary"], records,
                            rows if args.ablation else None)
        print(f"report written to {path}")
    if args.json:
        doc = {"header": header, "rows": [{"stages": list(r["stages"]),
                                           **{k: v for k, v in r["summary"].items() if not k.startswith("_")}} for r in rows]}
        Path(args.json).write_text(json.dumps(doc, indent=1) + "\n")
    return 0


def _seen(bundle: Any, items: List[Any]) -> List[str]:
    """The images of ``items`` that the bundle lists as used to fit it (by content, SHA-1)."""
    from ..pipeline.bundle import file_digest, read_trained_on

    digests = read_trained_on(bundle)
    if not digests:
        return []
    return [str(it.path) for it in items if file_digest(it.path) in digests]


def cmd_calibrate(args: argparse.Namespace) -> int:
    import cv2

    from ..evaluate.calibrate import calibrate, learn_colour_model, learn_profiles, write_json
    from ..pipeline.color import save_profile
    from ..data.datasets import load, read_image

    cv2.setNumThreads(1)
    if args.part != "train":
        raise ValueError(f"calibrate tunes on the training split only, got part {args.part!r}")
    ds = load(args.dataset)
    train = ds.part("train")
    boxed = [it for it in train if len(it.boxes)]
    method = args.method if args.method != "auto" else ("labels" if boxed else "grid")
    if method == "labels":
        if not boxed:
            raise ValueError(f"dataset {args.dataset} ({ds.kind}) has no ball boxes in its training split: "
                             "--method labels needs them (use --method grid on image-level sets)")
        items = _subset(boxed, args.limit or None)
        frames = [read_image(it.path) for it in items]
        print(f"ahcc calibrate: {ds.root} ({ds.kind}), training split, profiles learned from the labelled pixels of "
              f"{len(items)} of {len(boxed)} frames with balls")
        lp = learn_profiles(items, frames, name=args.name)
        print(f"  ball  HsvProfile({lp.ball.name!r}, {lp.ball.lower}, {lp.ball.upper})  ({lp.kind}; covers "
              f"{100 * lp.recall:.1f} % of the balls and {100 * lp.background:.1f} % of the ball-free pixels)")
        print(f"  field HsvProfile({lp.field.name!r}, {lp.field.lower}, {lp.field.upper})  ({100 * lp.field_leak:.1f} % "
              "of the ball pixels fall in it)")
        for prof, rec, bg in lp.alternatives:
            print(f"  narrower ball box {prof.lower}..{prof.upper}: covers {100 * rec:.1f} % of the balls, "
                  f"{100 * bg:.1f} % of the ball-free pixels")
        if args.json:
            prov = {"dataset": str(ds.root), "kind": ds.kind, "split": "train", "method": "labels",
                    "date": datetime.date.today().isoformat(), "learned": lp.as_dict()}
            save_profile(lp.ball, Path(args.json), **prov)
            field_json = Path(args.json).with_name(Path(args.json).stem + "_field.json")
            save_profile(lp.field, field_json, **prov)
            print(f"profiles written to {args.json} and {field_json} (use: ahcc eval DATASET --profile {args.json})")
        if args.colour_table:
            cm = learn_colour_model(items, frames, name=args.name)
            cm.save(Path(args.colour_table))
            print(f"colour table (32,768 ball probabilities over quantised BGR) written to {args.colour_table}")
        return 0
    items = _subset(train, args.limit or None)
    print(f"ahcc calibrate: {ds.root} ({ds.kind}), training split, {len(items)} of {len(train)} images, "
          f"{args.ball} grid, max false positives {args.max_fp}")
    res = calibrate(items, args.ball, args.max_fp, args.iou, show_progress=not args.no_progress)
    top = sorted(res.table, key=lambda t: (-t[1], t[2]))[:8]
    print(f"  {'profile':<28} {'lower':>15} {'upper':>15} recall %  false positives")
    for p, r, f in top:
        print(f"  {p.name:<28} {str(p.lower):>15} {str(p.upper):>15} {100 * r:7.1f}  {f:.3f}")
    p = res.profile
    state = "meets" if res.met_bound else "NO profile meets"
    print(f"chosen ({state} the bound {res.max_fp} on {res.fp_unit}): HsvProfile({args.name!r}, {p.lower}, {p.upper})"
          f"  recall {100 * res.recall:.1f} %, {res.fp_unit} {res.fp:.3f}")
    if args.json:
        write_json(res, Path(args.json), args.name, {"dataset": str(ds.root), "kind": ds.kind, "split": "train",
                                                     "date": datetime.date.today().isoformat()})
        print(f"profile written to {args.json} (use: ahcc eval DATASET --profile {args.json})")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from ..evaluate.bench import format_table, run_bench

    model = args.model or None
    print(f"ahcc bench: {args.source} frames at 640x480, single thread, {args.warmup} warm-up, "
          f"{args.frames} frames x {args.trials} trials; {machine()}")
    doc = run_bench(args.methods, args.source, args.frames, args.trials, args.warmup, args.budget_s or None, model,
                    out=Path(args.out))
    doc["machine"] = machine()
    doc["date"] = datetime.date.today().isoformat()
    (Path(args.out) / "bench.json").write_text(json.dumps(doc, indent=1) + "\n")
    print(format_table(doc))
    print(f"JSON and latency histogram in {args.out}/")
    return 0


def cmd_models(args: argparse.Namespace) -> int:
    from ..pipeline.registry import models

    for m in models():
        print(f"{m.name}: {m.bundle} ({m.status}, profile {m.profile})")
        if args.verbose:
            print(json.dumps({"training_data": m.training_data, "licences": m.licences, "split": m.split,
                              "figures": m.figures}, indent=1))
    return 0


def add_parsers(sub: Any) -> None:
    """Register ``synth``, ``eval``, ``calibrate``, ``bench`` and ``models`` on ``ahcc``'s subparsers."""
    s = sub.add_parser("synth", help="render synthetic ball scenes with YOLO labels")
    s.add_argument("--out", required=True, help="output folder (images/, labels/, classes.txt)")
    s.add_argument("--n", type=int, required=True, help="number of scenes")
    s.add_argument("--ball", choices=("orange", "white"), default="orange")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--negatives", type=float, default=0.15, help="fraction of scenes without a ball (default 0.15)")
    s.add_argument("--width", type=int, default=640)
    s.add_argument("--height", type=int, default=480)
    s.add_argument("--patterns", nargs="+", default=["pentagons"], metavar="PATTERN",
                   help="what white balls wear, drawn per scene: pentagons, modern, coloured, plain (default pentagons)")
    s.add_argument("--backgrounds", nargs="+", default=[], metavar="DATASET",
                   help="labelled sets whose training-split frames (index %% 5 != 4) the balls are rendered into; "
                        "their labelled balls stay labels")
    s.add_argument("--real-share", type=float, default=0.7,
                   help="share of the scenes rendered into a real frame when --backgrounds is given (default 0.7)")
    s.add_argument("--clear-of-balls", action="store_true",
                   help="crop the real frames clear of their labelled balls: only the rendered balls are labels")
    s.add_argument("--sheet", metavar="PNG", help="also write a picture sheet (frames and ball crops) to this file; "
                                                  "with --n 0, only the sheet of the --out folder")
    s.add_argument("--max-balls", type=int, default=2, help="rendered balls a scene holds at most (default 2)")
    s.add_argument("--on-field", action="store_true",
                   help="balls stand on the turf: real frames' crops without field pixels are drawn again, and scenes "
                        "without a real frame are rendered fields, never clutter")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.set_defaults(func=cmd_synth)

    e = sub.add_parser("eval", help="image- and object-level metrics of the detector on a labelled set")
    e.add_argument("dataset", help="a labelled set (see ahcc_native.data.datasets: YOLO, VOC, info/bg, positive/negative, masks)")
    e.add_argument("--model", help="a bundled model's name (ahcc models), a model bundle folder, or a cascade XML file "
                                   "(default: the default bundled model)")
    e.add_argument("--profile", help="ball colour: auto, a profile name, or a JSON profile (default: the model's)")
    e.add_argument("--part", choices=("test", "train", "all"), default="test",
                   help="which split to score (default test = held out: index %% 5 == 4 per folder)")
    e.add_argument("--ablation", action="store_true", help="the paper's Table 4 rows: cascade; +hsv; +hull; +hough")
    e.add_argument("--stages", nargs="+", help="stages to run (default: the model's)")
    e.add_argument("--report", help="write report.md, PNGs and annotated frames to this folder")
    e.add_argument("--json", help="write the figures as JSON to this file")
    e.add_argument("--limit", type=int, help="score an evenly spaced subset of this many images of the part")
    e.add_argument("--iou", type=float, default=0.5, help="IoU for an object match (default 0.5)")
    e.add_argument("--jobs", type=int, default=1, help="images processed in parallel threads (default 1)")
    e.add_argument("--no-progress", action="store_true", help="no progress bar")
    e.add_argument("--allow-seen", action="store_true",
                   help="score images the model was fitted on (refused by default: such figures are not held out)")
    e.set_defaults(func=cmd_eval)

    m = sub.add_parser("models", help="list the bundled models")
    m.add_argument("-v", "--verbose", action="store_true", help="with training data, licences, split and figures")
    m.set_defaults(func=cmd_models)

    c = sub.add_parser("calibrate", help="ball and field colour profiles from a TRAINING split: learned from the "
                                         "labelled pixels (box sets), or the HSV grid search (image-level sets)")
    c.add_argument("dataset", help="a labelled set (see ahcc eval)")
    c.add_argument("--method", choices=("auto", "labels", "grid"), default="auto",
                   help="labels: learn from the pixels inside the balls' boxes against the rest; grid: the paper's HSV "
                        "grid search with the Hough check; auto (default): labels when the set has boxes")
    c.add_argument("--colour-table", help="with labels: also write the learned colour table (ahcc_native.pipeline.colour_model)")
    c.add_argument("--ball", choices=("orange", "white"), default="orange", help="which grid to search (default orange)")
    c.add_argument("--max-fp", type=float, default=0.5,
                   help="bound on false positives after Hough: per image (box sets) or fraction of negative images (default 0.5)")
    c.add_argument("--limit", type=int, default=0, help="use an evenly spaced subset of this many training images (default 0 = all)")
    c.add_argument("--iou", type=float, default=0.5, help="IoU for an object match (default 0.5)")
    c.add_argument("--name", default="calibrated", help="name of the profile (default calibrated)")
    c.add_argument("--json", help="write the profile as JSON (ahcc_native.pipeline.color.load_profile reads it; --profile of ahcc eval)")
    c.add_argument("--part", default="train", help=argparse.SUPPRESS)
    c.add_argument("--no-progress", action="store_true")
    c.set_defaults(func=cmd_calibrate)

    b = sub.add_parser("bench", help="the paper's latency protocol: HCC, AHCC and the cv2-composed baseline")
    b.add_argument("--methods", nargs="+", default=list(DEFAULT_METHODS), choices=METHODS)
    b.add_argument("--source", default="samples", help="frames: 'samples' (bundled), an image folder or a labelled set")
    b.add_argument("--frames", type=int, default=1000, help="timed frames per trial (default 1000)")
    b.add_argument("--trials", type=int, default=3, help="trials (default 3)")
    b.add_argument("--warmup", type=int, default=30, help="warm-up frames (default 30)")
    b.add_argument("--budget-s", type=float, default=300.0, help="stop a method after this many timed seconds (default 300; 0 = none)")
    b.add_argument("--model", help="a bundled model name or a cascade XML file (default: the pipeline's)")
    b.add_argument("--out", default="out/bench_latency", help="folder for bench.json and latency_hist.png")
    b.set_defaults(func=cmd_bench)
