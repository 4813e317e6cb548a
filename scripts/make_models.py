#!/usr/bin/env python3
"""Make the bundled models with ``ahcc fit`` and record their held-out figures (``make models``).

``msl``     ``ahcc fit`` (default preset) on the robocup_msl training split;
``orange``  ``ahcc fit`` on the orange_ball and robocup_msl training splits together (orange_ball has
            19 training frames: too few balls for a cascade alone; both sets show orange or yellow
            balls, and the learned colour table takes both);
``white``   left as it is (the ``ball_haar`` cascade cut after 9 stages with the ``white`` profile; a
            later issue remakes it); its held-out figure is measured again with this pipeline.

Held-out figures (index % 5 == 4 per folder, ``datasets.split``; no model saw them) come from the
same code as ``ahcc eval``: object level (IoU >= 0.5) on robocup_msl and orange_ball, image level on
soccer_posneg, with candidate recall and the searched share, the time per frame (median, p95) on
this machine, into ``models/models.json``.

Usage: python scripts/make_models.py [--only msl orange] [--skip-fit] [--threads 2]
"""

from __future__ import annotations

import argparse
import datetime
import json
import shutil
import sys
from pathlib import Path
from typing import Any, Dict, List

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
MODELS = ROOT / "python" / "ahcc_native" / "models"
LICENCES = {"orange_ball": "MIT (github.com/UMD-cmsc426/orange_ball_detection)",
            "robocup_msl": "Apache-2.0, Copyright 2019-2024 Andre Pool (github.com/andrepool/robocup_ml)",
            "soccer_posneg": "MIT (github.com/ArefMq/SoccerBallDataSet)"}
FITS = {"msl": ["robocup_msl"], "orange": ["orange_ball", "robocup_msl"]}
# the held-out sets each model is scored on, and at which level
SCORED = {"msl": [("robocup_msl", "object")], "orange": [("orange_ball", "object"), ("robocup_msl", "object")],
          "white": [("soccer_posneg", "image"), ("robocup_msl", "object")]}


def held_out(model: str, set_name: str, level: str) -> Dict[str, Any]:
    import cv2

    from ahcc_native import Detector, datasets
    from ahcc_native.bench import machine
    from ahcc_native.evaluate import run, summarise
    from ahcc_native.fit import candidate_stats

    cv2.setNumThreads(1)
    items = datasets.load(DATA / set_name).part("test")
    det = Detector(model=model)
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
    a = ap.parse_args()
    sys.path.insert(0, str(ROOT / "python"))
    from ahcc_native.fit import fit

    index_path = MODELS / "models.json"
    index = json.loads(index_path.read_text())
    entries = {e["name"]: e for e in index["models"]}
    for name in a.only:
        if name in FITS and not a.skip_fit:
            work = ROOT / "out" / "models" / name
            if work.exists():
                shutil.rmtree(work)
            r = fit([DATA / s for s in FITS[name]], work, part="train", name=name, threads=a.threads)
            dst = MODELS / name
            if dst.exists():
                shutil.rmtree(dst)
            shutil.copytree(r.bundle, dst)
        if name in FITS and (not a.skip_fit or name not in entries):
            from ahcc_native.bundle import load_bundle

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
                         "(ahcc_native.datasets.split); the figures come from the held-out part only",
                "figures": []}
        save(index, entries, index_path)  # the registry must know the new bundle before it is scored
        e = entries[name]
        e["figures"] = [held_out(name, s, level) for s, level in SCORED[name]]
        print(json.dumps({name: e["figures"]}, indent=1), flush=True)
        save(index, entries, index_path)


def save(index: Dict[str, Any], entries: Dict[str, Any], path: Path) -> None:
    order = [m["name"] for m in index["models"]]
    index["models"] = [entries[n] for n in order + [n for n in entries if n not in order]]
    path.write_text(json.dumps(index, indent=1) + "\n")


if __name__ == "__main__":
    main()
