#!/usr/bin/env python3
"""Make the bundled models with ``ahcc fit`` and record their held-out figures (``make models``).

``msl``     ``ahcc fit`` (default preset) on the robocup_msl training split;
``orange``  ``ahcc fit`` on three sets built under ``out/models/orange-data`` (:func:`orange_sets`): the
            orange_ball and robocup_msl training splits (orange_ball has 19 training frames: too few
            balls for a cascade alone; robocup_msl's are mostly yellow) and 600 rendered orange-ball
            scenes (``ahcc synth``, seed 23, 70 % rendered into training frames of those two sets),
            ``--part all``; the candidate window budget is then lowered to ``ORANGE_MAX_WINDOWS``;
``white``   ``ahcc fit`` on three sets built under ``out/models/white-data`` (:func:`white_sets`): the 207
            soccer_posneg training images whose balls have boxes in ``scripts/data/soccer_posneg_train_balls.txt``
            plus that set's 130 negative training images, the robocup_msl training split, and 400 rendered
            white-ball scenes (``ahcc synth``, seed 22, 32-panel, modern and coloured patterns, 70 % rendered
            into training frames of the three sets clear of their balls); all with ``--part all`` (every
            frame there is already a training frame). The candidate window budget is then lowered to
            ``WHITE_MAX_WINDOWS``, its capped frames keeping their ``WHITE_RANK`` cells, and the field
            profile's lowest hue follows each frame's turf down to ``WHITE_FIELD_HUE_FLOOR``, and the colour
            table is joined with the bright neutral whites of ``WHITE_NEUTRAL`` (see there).

Held-out figures (index % 5 == 4 per folder, ``datasets.split``; no model saw them) come from the
same code as ``ahcc eval``: object level (IoU >= 0.5) on robocup_msl and orange_ball, image level on
soccer_posneg, with candidate recall and the searched share, the time per frame (median, p95) on
this machine, into ``models/models.json``.

After each fit of ``msl`` and ``orange`` (and with ``--skip-fit --balls-again``), their ``max_balls`` and
``min_score`` are chosen again on their validation part (:func:`choose_balls_again`, ``BALLS_AGAIN``).

With ``--skip-fit --box-again`` the bundles fitted before the mean box take it (:func:`mean_box_again`,
``BOX_AGAIN``); with ``--balls-again`` too, ``msl`` and ``orange`` then choose their points with it.

Usage: python scripts/make_models.py [--only msl orange] [--skip-fit [--box-again] [--balls-again]] [--threads 2]
"""

from __future__ import annotations

import argparse
import datetime
import json
import shutil
from pathlib import Path
from typing import Any, Dict, List

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
MODELS = ROOT / "python" / "ahcc_native" / "models"
LICENCES = {"orange_ball": "MIT (github.com/UMD-cmsc426/orange_ball_detection)",
            "robocup_msl": "Apache-2.0, Copyright 2019-2024 Andre Pool (github.com/andrepool/robocup_ml)",
            "soccer_posneg": "MIT (github.com/ArefMq/SoccerBallDataSet)"}
FITS = {"msl": ["robocup_msl"]}
# `white`: the fit chose max_windows 120,000 (2x its window budget); with it the median per bundled 640x480
# frame was 9.5 ms, over issue 16's 6 ms. Of 20,000 / 30,000 / 40,000 only 20,000 kept the median under
# 6 ms (3.8-4.6 ms); it cost 0.3 points of validation F1 (49.5 % against 49.8 %, the fit's validation part).
# At that budget most soccer_posneg photos are capped, and which cells they keep matters (2026-12-20): the
# "compact" rank (cells dense inside and clear around) finds balls the "dense" one leaves out, but its
# windows look like balls and run deeper into the cascade, so a capped frame costs more per window.
# Chosen with the speed held: the largest compact budget of 5,000 / 8,000 / 10,000 / 12,000 / 20,000 whose
# median per bundled frame stays within 1.30x of "dense" at 20,000 (6 ms over the 4.6 ms of 2026-12-18):
# 10,000 (1.26x; 12,000 was 1.39x). Against "dense" at 20,000 on the fit's validation part (275 frames)
# it scored F1 50.0 % against 49.5 %, and on the 290 soccer_posneg training photos with a ball that the
# fit never used (not among the boxed ones) it found a ball in 66.2 % of them, against 60.3 %.
# Raised to 15,000 on 2026-12-24 (sixth session), when the cascade's stump stages summed in float made
# `white` about 15 % faster: chosen on sets no fit used and none held out, the largest of 10,000 / 15,000 /
# 20,000 that leaves about a millisecond under issue 16's 6 ms a bundled frame (medians of four rounds
# that day: 4.1-4.4 / 4.9-5.4 / 5.5-5.6 ms; 20,000 leaves half of that). At 15,000 against 10,000: the fit's validation part F1 55.1 against
# 54.6 %; the 290 unused soccer_posneg training photos, image level, P 93.3 R 81.0 F1 86.7 % against
# 93.8 / 78.6 / 85.6 %; rendered on-field white balls, object F1 71.9 against 68.4 % (seed 73) and 69.1
# against 67.9 % (seed 74). docs/models.md has the held-out figures.
WHITE_MAX_WINDOWS = 15000.0
WHITE_RANK = "compact"
# The fit's field profile starts at hue 52, but a quarter of the soccer_posneg training photos have a
# yellow-green turf (median hue 30-39 among their saturated lower-half pixels; 161 of 627), where the
# field hull then covers a sliver of the frame and the ball lies outside it. On the 290 soccer_posneg
# training photos with a ball that the fit never used and its 130 negative training photos (2026-12-21),
# a fixed lowest field hue of 52 / 42 / 35 / 28 / 22 found a ball in 66.2 / 70.3 / 71.4 / 76.2 / 54.8 % of
# the positives and in 16 / 16 / 12 / 14 / 9 of the negatives (without the hull stage: 61.0 % and 17);
# but 28 for every frame cut white's object F1 on the robocup_msl training frames from 52.6 % to 16.5 %.
# So the lowest hue follows each frame's turf (Detector.field_profile: its median saturated hue - 4, not
# below this floor): 79.0 % of those positives, 13 of the negatives, and 52.6 % on robocup_msl unchanged.
WHITE_FIELD_HUE_FLOOR = 28
# The fit's colour table takes the ball's tinted pixels (soccer_posneg's daylight photos taught it that
# neutral white is mostly lines and background): on rendered shaded white balls it passes 4 % of the
# ball's pixels and puts 21 % of the balls on a candidate band, so a white ball of plain neutral
# panels, on a field the fit never saw, goes unscanned. The table is therefore joined with the bright
# neutral whites of this box (ColourModel.with_box). Chosen 2026-12-23 on training frames and rendered
# scenes only, among the three boxes (S <= 47 / 30 / 20, V >= 88 / 130 / 150) and none, by the mean of
# two F1s: image level on the soccer_posneg training photos the fit never used as positives (290) and
# its 130 negative training photos, and object level on 300 rendered white-ball scenes on training-split
# frames (ahcc synth --seed 61 --patterns pentagons modern, never used by the fit): none 86.1 / 25.5 %,
# S <= 47 81.5 / 53.0 %, S <= 30 84.4 / 52.8 %, S <= 20 85.3 / 54.0 % (robocup_msl training frames,
# fitted, object F1 52.6 / 36.0 / 40.7 / 44.1 %; those three boxes joined cells by 8 sample colours, the
# cell rule as shipped, half of a cell's 512, gave 85.6 / 53.3 % and 44.8 %). docs/models.md has the
# held-out figures.
WHITE_NEUTRAL = ((0, 0, 150), (179, 20, 255))
RENDERED = ["--n", "400", "--ball", "white", "--seed", "22", "--patterns", "pentagons", "pentagons", "modern", "modern",
            "coloured", "--clear-of-balls", "--no-progress"]


def white_sets(work: Path) -> List[Path]:
    """The three YOLO folders ``white`` is fitted on (see the module docstring), made under ``work``."""
    from ahcc_native.data import datasets
    from ahcc_native.cli.main import main as ahcc

    def yolo(name: str, frames: List[Any], source: str) -> Path:
        return _yolo_folder(work / name, frames, source)

    if work.exists():
        shutil.rmtree(work)
    spn = DATA / "soccer_posneg"
    rows = [ln.split() for ln in (ROOT / "scripts" / "data" / "soccer_posneg_train_balls.txt").read_text().splitlines()
            if ln.strip() and not ln.startswith("#")]
    negatives = [it.path for it in datasets.load(spn).part("train") if not it.label]
    a = yolo("soccer_posneg_boxes", [(spn / "positive" / r[0], r[0], [tuple(int(v) for v in r[1:5])]) for r in rows]
             + [(p, "neg_" + p.name, []) for p in negatives],
             f"soccer_posneg training images, boxes from scripts/data/soccer_posneg_train_balls.txt; licence: "
             f"{LICENCES['soccer_posneg']}\n")
    b = yolo("robocup_msl_train", [(it.path, it.path.name, [tuple(v) for v in it.boxes.tolist()])
                                   for it in datasets.load(DATA / "robocup_msl").part("train")],
             f"robocup_msl training split; licence: {LICENCES['robocup_msl']}\n")
    c = work / "rendered"
    if ahcc(["synth", "--out", str(c), *RENDERED, "--backgrounds",
             *(str(DATA / s) for s in ("soccer_posneg", "robocup_msl", "orange_ball"))]) != 0:
        raise RuntimeError("ahcc synth failed")
    (c / "SOURCE.md").write_text("rendered by ahcc synth " + " ".join(RENDERED) + " into training-split frames of "
                                 "soccer_posneg, robocup_msl, orange_ball; licence: as those sets (MIT, Apache-2.0)\n")
    return [a, b, c]


# `orange` with the real sets alone learned their balls' colours: robocup_msl's yellow balls dominate its
# 656 training frames, and on orange balls rendered into soccer_posneg frames (a field it never saw) it
# found 4-5 % of those with a hue of 5-15 (docs/models.md, "orange on fields it never saw").
ORANGE_RENDERED = ["--n", "600", "--ball", "orange", "--seed", "23", "--clear-of-balls", "--no-progress"]
ORANGE_BACKDROPS = ("robocup_msl", "orange_ball")  # soccer_posneg stays unseen: its frames test the field it never saw
# The fit kept max_windows 120,000 (2x its budget), "compact" cells: validation F1 72.1 %, but the median per
# bundled 640x480 frame doubled against the `orange` fitted on the real sets alone (14.7 against 7.1 ms: the
# soccer_posneg photos light up the wider colour table). `python scripts/tune_budget.py orange` (2026-12-22,
# the fit's validation part, 251 frames, 322 balls): 60,000 / 30,000 / 20,000 / 10,000 / 8,000 / 5,000 compact
# cells scored F1 72.1 / 71.7 / 72.2 / 72.4 / 72.0 / 70.7 %, "dense" cells 70.7 / 68.2 / 64.9 / 61.0 / 58.2 /
# 55.9 %. 10,000 compact is the best F1 there, at 6.0-8.2 ms a bundled frame.
ORANGE_MAX_WINDOWS = 10000.0
ORANGE_RANK = "compact"


def orange_sets(work: Path) -> List[Path]:
    """The three YOLO folders ``orange`` is fitted on, made under ``work``: the orange_ball and robocup_msl
    training splits and 600 rendered orange-ball scenes (70 % into training frames of those two sets)."""
    from ahcc_native.cli.main import main as ahcc

    if work.exists():
        shutil.rmtree(work)
    out = [_yolo_split(work, s) for s in ORANGE_BACKDROPS]
    c = work / "rendered"
    if ahcc(["synth", "--out", str(c), *ORANGE_RENDERED, "--backgrounds", *(str(DATA / s) for s in ORANGE_BACKDROPS)]) != 0:
        raise RuntimeError("ahcc synth failed")
    (c / "SOURCE.md").write_text("rendered by ahcc synth " + " ".join(ORANGE_RENDERED) + " into training-split frames of "
                                 + ", ".join(ORANGE_BACKDROPS) + "; licence: as those sets\n")
    return out + [c]


def _yolo_folder(d: Path, frames: List[Any], source: str) -> Path:
    """A YOLO folder ``d`` of links to images: ``frames`` are ``(image path, link name, boxes)``."""
    import os

    from ahcc_native.data import datasets

    (d / "images").mkdir(parents=True)
    (d / "labels").mkdir()
    (d / "classes.txt").write_text("ball\n")
    (d / "SOURCE.md").write_text(source)
    for path, dst, boxes in frames:
        os.symlink(Path(path).resolve(), d / "images" / dst)
        if boxes:
            H, W = datasets.read_image(path).shape[:2]
            (d / "labels" / (Path(dst).stem + ".txt")).write_text("".join(
                f"0 {(x + w / 2) / W:.6f} {(y + h / 2) / H:.6f} {w / W:.6f} {h / H:.6f}\n" for x, y, w, h in boxes))
    return d


def _yolo_split(work: Path, set_name: str) -> Path:
    """A YOLO folder of links to ``set_name``'s training split, each named ``<its folder>_<its name>``
    (the fit's split hashes these names: the bundled ``orange`` was fitted on them)."""
    from ahcc_native.data import datasets

    frames = [(it.path, it.path.parent.name + "_" + it.path.name, [tuple(v) for v in it.boxes.tolist()])
              for it in datasets.load(DATA / set_name).part("train")]
    return _yolo_folder(work / (set_name + "_train"), frames,
                        f"{set_name} training split; licence: {LICENCES[set_name]}\n")


def fitted_items(model: str) -> List[Any]:
    """The frames ``make models`` fitted ``model`` on (the fit splits them 80 / 20 with ``fit.fit_split``):
    the sets' training splits, or the folders ``white_sets`` / ``orange_sets`` made (already built)."""
    from ahcc_native.data import datasets

    if model in FITS:
        return [it for s in FITS[model] for it in datasets.load(DATA / s).part("train")]
    work = ROOT / "out" / "models" / f"{model}-data"
    if not work.is_dir():
        raise FileNotFoundError(f"{work} is absent: run make models (or make_models.py --only {model}) first")
    return [it for d in sorted(p for p in work.iterdir() if p.is_dir()) for it in datasets.load(d).part("all")]


# the held-out sets each model is scored on, and at which level
SCORED = {"msl": [("robocup_msl", "object")], "orange": [("orange_ball", "object"), ("robocup_msl", "object")],
          "white": [("soccer_posneg", "image"), ("robocup_msl", "object")]}


def held_out(model: str, set_name: str, level: str) -> Dict[str, Any]:
    import cv2

    from ahcc_native import Detector
    from ahcc_native.data import datasets
    from ahcc_native.evaluate.bench import machine
    from ahcc_native.evaluate.metrics import run, summarise
    from ahcc_native.train.fit import candidate_stats

    cv2.setNumThreads(1)
    items = datasets.load(DATA / set_name).part("test")
    det = Detector(model=MODELS / model)  # the bundle written here (the installed copy is the one before)
    recs = run(items, det.detect, show_progress=False)
    s = summarise(recs)
    ms = np.asarray([r.ms for r in recs])
    fig: Dict[str, Any] = {"data": set_name, "split": "held-out (index % 5 == 4 per folder)", "images": len(items),
                           "level": level, "iou": 0.5, "median_ms": round(float(np.median(ms)), 2),
                           "p95_ms": round(float(np.percentile(ms, 95)), 2),
                           "date": datetime.date.today().isoformat(), "machine": machine()}
    if level == "object" and s["object"]:
        o = s["object"]
        fig.update({k: round(float(o[k]), 4) for k in ("precision", "recall", "f1", "fp_per_image")})
        fig.update({k: int(o[k]) for k in ("tp", "fp", "fn")})
        boxed = [it for it in items if len(it.boxes)]
        if "hsv" in det.stages and "cascade" in det.stages:
            c = candidate_stats([datasets.read_image(it.path) for it in boxed], boxed, det)
            fig["candidates"] = {k: round(float(v), 4) if isinstance(v, float) else v for k, v in c.items()}
    else:
        im = s["image"]
        fig.update({k: round(float(im[k]), 4) for k in ("precision", "recall", "f1", "accuracy")})
        fig.update({k: int(im[k]) for k in ("tp", "fp", "fn", "tn")})
    return fig


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", nargs="+", default=["msl", "orange", "white"])
    ap.add_argument("--skip-fit", action="store_true", help="keep the bundles, only measure them again")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--balls-again", action="store_true", help=f"with --skip-fit: choose max_balls and min_score of "
                    f"{' and '.join(BALLS_AGAIN)} again on their validation part (choose_balls_again)")
    ap.add_argument("--box-again", action="store_true", help=f"with --skip-fit: give {', '.join(BOX_AGAIN)} the mean "
                    "box (mean_box_again; then --balls-again chooses their points with it)")
    a = ap.parse_args()

    index_path = MODELS / "models.json"
    index = json.loads(index_path.read_text())
    entries = {e["name"]: e for e in index["models"]}
    for name in a.only:
        if not a.skip_fit:
            data = ROOT / "out" / "models" / f"{name}-data"
            if name in FITS:
                _fit_bundle(name, [DATA / s for s in FITS[name]], "train", a.threads, {})
            elif name == "orange":
                _fit_bundle(name, orange_sets(data), "all", a.threads,
                            {"candidates": {"max_windows": ORANGE_MAX_WINDOWS, "rank": ORANGE_RANK}})
            elif name == "white":
                _fit_bundle(name, white_sets(data), "all", a.threads,
                            {"candidates": {"max_windows": WHITE_MAX_WINDOWS, "rank": WHITE_RANK},
                             "pipeline": {"field_hue_floor": WHITE_FIELD_HUE_FLOOR}})
                join_neutral_whites(MODELS / name)
        if name in BOX_AGAIN and a.skip_fit and a.box_again:
            print(json.dumps({name: {"box_again": mean_box_again(name, a.threads)}}), flush=True)
        if name in BALLS_AGAIN and (not a.skip_fit or a.balls_again):
            print(json.dumps({name: {"operating_again": choose_balls_again(name, a.threads)}}), flush=True)
        if name in FITS and (not a.skip_fit or name not in entries):
            from ahcc_native.pipeline.bundle import load_bundle

            v = load_bundle(MODELS / name).record["validation"]
            entries[name] = {
                "name": name, "bundle": name, "status": "release",
                "description": f"ahcc fit (default preset) on the training splits of {', '.join(FITS[name])}: learned colour "
                               "table and field profile, candidate bands, Haar cascade, learned score and operating point "
                               f"(validation part of the training frames: precision {v['precision']:.3f}, recall "
                               f"{v['recall']:.3f}, F1 {v['f1']:.3f}).",
                "training_data": [{"set": s, "use": "training split (index % 5 != 4): 80 % to fit, 20 % to choose the "
                                   "operating point; positives from the ball boxes, negatives from the ball-free frames "
                                   "and the ball-free parts of every frame"} for s in FITS[name]],
                "licences": {s: LICENCES[s] for s in FITS[name]},
                "split": "held out in each set (per folder, files sorted by name): index % 5 == 4 "
                         "(ahcc_native.data.datasets.split); the figures come from the held-out part only",
                "figures": []}
        if name == "orange":  # the record follows from the bundle, so it is written again with --skip-fit too
            from ahcc_native.pipeline.bundle import load_bundle

            v = load_bundle(MODELS / name).record["validation"]
            rendered = " ".join(ORANGE_RENDERED)
            entries[name] = {
                "name": name, "bundle": name, "status": "release",
                "description": "ahcc fit (default preset) on the orange_ball and robocup_msl training splits and 600 "
                               "rendered orange-ball scenes: learned colour table and field profile, candidate bands, "
                               f"Haar cascade, learned score and operating point; the candidate window budget lowered to "
                               f"{ORANGE_MAX_WINDOWS:,.0f} for speed, capped frames keeping their {ORANGE_RANK} cells "
                               "(validation part of the fitted frames at the fit's budget: "
                               f"precision {v['precision']:.3f}, recall {v['recall']:.3f}, F1 {v['f1']:.3f}).",
                "training_data": [{"set": s, "use": "training split (index % 5 != 4)"} for s in ORANGE_BACKDROPS]
                + [{"set": "rendered", "use": f"ahcc synth {rendered}, into training-split frames of "
                    + " and ".join(ORANGE_BACKDROPS) + " clear of their balls"}],
                "licences": {**{s: LICENCES[s] for s in ORANGE_BACKDROPS},
                             "rendered": "ours; backdrops from the sets above"},
                "split": "held out in each set (per folder, files sorted by name): index % 5 == 4 "
                         "(ahcc_native.data.datasets.split); 80 % of the fitted frames to fit, 20 % to choose the operating "
                         "point; the figures come from the held-out part only",
                "figures": []}
        if name == "white":  # the record follows from the bundle, so it is written again with --skip-fit too
            from ahcc_native.pipeline.bundle import load_bundle

            v = load_bundle(MODELS / name).record["validation"]
            entries[name] = {
                "name": name, "bundle": name, "status": "release",
                "description": "ahcc fit (default preset) on soccer_posneg training images with boxes (207 balls, "
                               "scripts/data/soccer_posneg_train_balls.txt) and its negative training images, the "
                               "robocup_msl training split and 400 rendered white-ball scenes; the candidate window "
                               f"budget lowered to {WHITE_MAX_WINDOWS:,.0f} for speed, capped frames keeping their "
                               f"{WHITE_RANK} cells, the field's lowest hue following each frame's turf down to {WHITE_FIELD_HUE_FLOOR}, the colour "
                               f"table joined with the neutral whites {WHITE_NEUTRAL[0]}..{WHITE_NEUTRAL[1]} (validation part of the fitted frames at the fit's budget: "
                               f"precision {v['precision']:.3f}, recall {v['recall']:.3f}, F1 {v['f1']:.3f}).",
                "training_data": [
                    {"set": "soccer_posneg", "use": "207 training-split positives with boxes (how they were made: the "
                     "header of scripts/data/soccer_posneg_train_balls.txt) and the 130 negative training images"},
                    {"set": "robocup_msl", "use": "training split (index % 5 != 4)"},
                    {"set": "rendered", "use": "ahcc synth " + " ".join(RENDERED) + ", into training-split frames of "
                     "soccer_posneg, robocup_msl and orange_ball clear of their balls"}],
                "licences": {"soccer_posneg": LICENCES["soccer_posneg"], "robocup_msl": LICENCES["robocup_msl"],
                             "rendered": "ours; backdrops from the MIT and Apache-2.0 sets above and orange_ball ("
                                         + LICENCES["orange_ball"] + ")"},
                "split": "held out in each set (per folder, files sorted by name): index % 5 == 4 "
                         "(ahcc_native.data.datasets.split); 80 % of the fitted frames to fit, 20 % to choose the operating "
                         "point; the figures come from the held-out part only",
                "figures": []}
        save(index, entries, index_path)  # the registry must know the new bundle before it is scored
        e = entries[name]
        e["figures"] = [held_out(name, s, level) for s, level in SCORED[name]]
        print(json.dumps({name: e["figures"]}, indent=1), flush=True)
        save(index, entries, index_path)


# One ball, one detection (2026-12-24): greedy grouping began to drop a window that holds a better one's
# centre or whose centre a better one holds, not only one overlapping it by IoU >= 0.5 (a window on part of
# a ball, or one around it, had counted as a second ball). A fit made since chooses max_balls and min_score
# with the rule; the bundles fitted before it have theirs chosen again on their validation part by the fit's
# own rule (`choose_balls_again`). `msl` (2026-12-24, 127 frames, 131 balls): max_balls 3 at min_score 0.398,
# P 95.4 R 63.4 F1 76.1 % (max_balls 1, as fitted: 95.1 / 59.5 / 73.2 %); `orange` (251 frames, 322 balls,
# at its 10,000-window budget): max_balls 3 at min_score 0.211, P 92.1 R 68.3 F1 78.4 %. `white` keeps
# max_balls 1 and its min_score, which the rule leaves as they were (its first ball is always kept): its
# validation part is mostly rendered scenes of two balls and robocup_msl frames of several, and `white` is
# the model for a match, one ball on the field, so the rule's choice there (max_balls 3) would count
# practice scenes as matches.
BALLS_AGAIN = ("msl", "orange")


def choose_balls_again(name: str, threads: int = 2) -> Dict[str, Any]:
    """``max_balls`` and ``min_score`` of the bundled ``name`` chosen again on the validation part of its
    fitted frames by the fit's own rule (``fit._operating``: the best F1 at precision >= 0.95 where that
    costs at most 0.05 of F1, else the best F1; max_balls among 1 and the 99th percentile of the balls a
    labelled fitting frame holds), everything else kept; written into its ``model.json``."""
    from ahcc_native.data.datasets import read_image
    from ahcc_native.pipeline.bundle import load_bundle
    from ahcc_native.pipeline.detector import Detector
    from ahcc_native.train import fit as F

    folder = MODELS / name
    b = load_bundle(folder)
    opt = F.FitOptions()
    fit_items, val = F.fit_split(fitted_items(name), opt.val_fraction, opt.seed)
    counts = [len(it.boxes) for it in fit_items if len(it.boxes)]
    many = int(np.searchsorted(np.cumsum(np.bincount(counts)) / max(len(counts), 1), 0.99))
    runs = F._run(Detector(model=b.with_(max_balls=0, min_score=-1e12)), [read_image(it.path) for it in val], threads)
    op = F._operating(runs, val, None, 0.0, sorted({1, max(1, many)}), opt.min_precision, opt.max_f1_cost, box=None)
    record = json.loads((folder / "model.json").read_text())
    record["max_balls"], record["min_score"] = int(op["max_balls"]), float(op["min_score"])
    record["operating_again"] = {
        "why": "greedy grouping's one-ball-one-detection rule (2026-12-24); chosen again by the fit's rule on the "
               "validation part, everything else as fitted",
        "split": record["validation"]["split"], "level": "object", "iou": 0.5,
        **{k: op[k] for k in ("max_balls", "min_score", "precision", "recall", "f1", "tp", "fp", "fn", "fp_per_image",
                              "meets_precision")}}
    (folder / "model.json").write_text(json.dumps(record, indent=1) + "\n")
    # the report's figures at the operating point follow it; the fit's own part (the points it tried, its log) stays
    old = (folder / "report.md").read_text()
    fit_part = old[old.index(f"# Model `{name}` (ahcc fit)"):] if f"# Model `{name}` (ahcc fit)" in old else ""
    again = (f"After the fit, max_balls and min_score were chosen again on the validation part by the fit's own "
             f"rule (`scripts/make_models.py`, `choose_balls_again`: greedy grouping's one detection per ball, "
             f"2026-12-24): max_balls {op['max_balls']}, min_score {op['min_score']:.4f}; the fit's own choice follows.\n\n")
    if "box_again" in record:
        ba = record["box_again"]
        again = ("After the fit, a ball's box became the score-weighted mean of its windows (`scripts/make_models.py`, "
                 f"`mean_box_again`, 2026-12-24): validation F1 at the point then {100 * ba['best']['f1']:.1f} % with its "
                 f"best window, {100 * ba['mean']['f1']:.1f} % with the mean. " + again)
    files = F.validation_report(load_bundle(folder), val, ROOT / "out" / "models" / f"{name}-report", again + fit_part,
                                jobs=threads)
    for fname, data in files.items():
        (folder / fname).write_bytes(data)
    return record["operating_again"]


# A ball's box, the score-weighted mean of its windows (2026-12-24): a fit made since writes `box` "mean"
# (fit.FitOptions.box); the bundles fitted before it take it here (`mean_box_again`), their validation figures
# with either box recorded, and `msl` and `orange` then have max_balls and min_score chosen again by the
# fit's rule (`choose_balls_again`). On the validation parts, at the points the bundles had: `msl` F1 76.1 ->
# 77.1 %, `orange` 78.4 -> 79.9 %, `white` 53.7 -> 54.6 %.
BOX_AGAIN = ("msl", "orange", "white")


def mean_box_again(name: str, threads: int = 2) -> Dict[str, Any]:
    """The bundled ``name`` with ``pipeline.box`` "mean", everything else kept; its validation part's
    object figures at its operating point with either box are recorded in ``model.json``
    (``box_again``), and (unless ``name`` is in ``BALLS_AGAIN``, whose report ``choose_balls_again`` writes)
    its report is written again."""
    from ahcc_native.data.datasets import read_image
    from ahcc_native.evaluate.metrics import object_metrics
    from ahcc_native.pipeline.bundle import load_bundle
    from ahcc_native.pipeline.detector import Detector
    from ahcc_native.train import fit as F

    folder = MODELS / name
    b = load_bundle(folder)
    opt = F.FitOptions()
    _, val = F.fit_split(fitted_items(name), opt.val_fraction, opt.seed)
    frames = [read_image(it.path) for it in val]
    figs: Dict[str, Any] = {}
    for box in ("best", "mean"):
        det = Detector(model=b.with_(params=dict(b.params, box=box)))
        found = [det.detect(f) for f in frames]
        om = object_metrics([it.boxes for it in val],
                            [np.asarray([(d.x, d.y, d.w, d.h) for d in ds], np.float64).reshape(-1, 4) for ds in found],
                            [np.asarray([d.score for d in ds], np.float64) for ds in found]).at(-1e18)
        figs[box] = {k: (round(float(om[k]), 4) if isinstance(om[k], float) else om[k])
                     for k in ("precision", "recall", "f1", "tp", "fp", "fn")}
    record = json.loads((folder / "model.json").read_text())
    record["pipeline"]["box"] = "mean"
    record["box_again"] = {"why": "a ball's box is the score-weighted mean of its windows (2026-12-24); the "
                                  "validation part's figures at the operating point with either box",
                           "split": record["validation"]["split"], "level": "object", "iou": 0.5, **figs}
    (folder / "model.json").write_text(json.dumps(record, indent=1) + "\n")
    if name not in BALLS_AGAIN:
        old = (folder / "report.md").read_text()
        fit_part = old[old.index(f"# Model `{name}` (ahcc fit)"):] if f"# Model `{name}` (ahcc fit)" in old else old
        again = ("After the fit, a ball's box became the score-weighted mean of its windows (`scripts/make_models.py`, "
                 f"`mean_box_again`, 2026-12-24): validation F1 {100 * figs['best']['f1']:.1f} % with its best window, "
                 f"{100 * figs['mean']['f1']:.1f} % with the mean; the fit's own report follows.\n\n")
        files = F.validation_report(load_bundle(folder), val, ROOT / "out" / "models" / f"{name}-report", again + fit_part,
                                    jobs=threads)
        for fname, data in files.items():
            (folder / fname).write_bytes(data)
    return record["box_again"]


def join_neutral_whites(folder: Path) -> None:
    """The bundle's colour table joined with the ``WHITE_NEUTRAL`` box (see there), in place."""
    from ahcc_native.pipeline.bundle import load_bundle
    from ahcc_native.pipeline.color import HsvProfile

    b = load_bundle(folder)
    if b.colour is None:
        raise ValueError(f"{folder}: the bundle has no colour table to join the neutral whites to")
    b.colour.with_box(HsvProfile("neutral_white", *WHITE_NEUTRAL)).save(folder / "colour.lut")  # joining twice changes nothing
    record = json.loads((folder / "model.json").read_text())
    box = f"{WHITE_NEUTRAL[0]}..{WHITE_NEUTRAL[1]}"
    record["colour_model"]["name"] = f"{b.colour.name.split('+')[0]}+neutral_white {box}"
    note = "; the colour table joined with the bright neutral whites"
    record["description"] = (record["description"].split(note)[0] +
                             f"{note} {box} (WHITE_NEUTRAL in scripts/make_models.py)")
    (folder / "model.json").write_text(json.dumps(record, indent=1))


def _fit_bundle(name: str, sets: List[Path], part: str, threads: int, settings: Dict[str, Dict[str, Any]]) -> None:
    """``ahcc fit`` of ``sets`` into the bundled model ``name``, with ``settings`` (a section of
    ``model.json`` -> its keys to set) written over what the fit chose."""
    from ahcc_native.train.fit import fit

    work = ROOT / "out" / "models" / name
    if work.exists():
        shutil.rmtree(work)
    r = fit(sets, work, part=part, name=name, threads=threads)
    if settings:
        record = json.loads((r.bundle / "model.json").read_text())
        for section, values in settings.items():
            record[section].update(values)
        (r.bundle / "model.json").write_text(json.dumps(record, indent=1))
    dst = MODELS / name
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(r.bundle, dst)


def save(index: Dict[str, Any], entries: Dict[str, Any], path: Path) -> None:
    order = [m["name"] for m in index["models"]]
    index["models"] = [entries[n] for n in order + [n for n in entries if n not in order]]
    path.write_text(json.dumps(index, indent=1) + "\n")


if __name__ == "__main__":
    main()
