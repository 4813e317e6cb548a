#!/usr/bin/env python3
"""Make the bundled ``orange`` and ``white`` models from the trained ball cascade (``make models``).

1. The cascade: ``scripts/train_ball_cascade.py`` (the paper's preset, seeded; robocup_msl and
   orange_ball training splits) writes ``models/ball_haar.xml``, the base of both models;
   ``--skip-training`` reuses it. (``scripts/train_orange_cascade.py``, orange_ball training frames
   plus 400 synthetic orange scenes, was tried as the base of ``orange``: 14 stages in 24 minutes, the
   selection chose 9, and the held-out orange_ball F1 stayed 0 with 0.75 false positives per frame;
   not bundled.)
2. Per model, the number of stages kept (a cascade cut after stage N is a cascade) is chosen on the
   TRAINING split only: ``orange`` maximises object-level F1 (IoU >= 0.5) of the full pipeline with the
   ``auto`` profile on the orange_ball training frames; ``white`` maximises image-level F1 with the
   ``white`` profile on every 4th soccer_posneg training image. Ties go to the better centre-rule F1
   (object level), then to more stages.
3. Held-out figures (index % 5 == 4 per folder, never trained or tuned on) are measured and written
   into ``models/models.json``.
4. Per set, the paper's HSV grid search (``ahcc calibrate``) on that set's TRAINING split gives a
   profile for the set (``models/profile_<set>.json``); the held-out figures with that profile are
   recorded beside the default-profile ones (a team calibrates its ball and lighting this way). The
   models keep their default profiles (the paper's ``auto`` for ``orange``, ``white``).

Usage: python scripts/make_models.py [--skip-training] [--min-stages 8] [--only-calibration]
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any, Dict, List

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
MODELS = ROOT / "python" / "ahcc_native" / "models"


def cut(src: Path, dst: Path, n: int) -> Path:
    """``src`` keeping its first ``n`` stages (unused features stay; both engines accept that)."""
    tree = ET.parse(src)
    casc = tree.getroot().find("cascade")
    assert casc is not None, f"{src}: no <cascade>"
    stages = casc.find("stages")
    assert stages is not None
    kids = [k for k in stages if isinstance(k.tag, str)]
    for k in kids[n:]:
        stages.remove(k)
    num = casc.find("stageNum")
    assert num is not None
    num.text = str(min(n, len(kids)))
    tree.write(dst, xml_declaration=True, encoding="utf-8")
    return dst


def num_stages(src: Path) -> int:
    casc = ET.parse(src).getroot().find("cascade")
    assert casc is not None
    return int(casc.findtext("stageNum", "0"))


def evaluate(cascade: Path, profile: str, items: List[Any]) -> Dict[str, Any]:
    import ahcc_native as an
    from ahcc_native import evaluate as ev

    det = an.Detector(cascade=str(cascade), profile=profile)
    return ev.summarise(ev.run(items, det.detect, show_progress=False))


# model -> (set, grid, level) of the calibrated figures. Not white on robocup_msl: there the white
# grid's check (hull + HSV + Hough on every colour blob) runs Hough on the long white line blobs and
# the search did not end in 20 minutes here.
CALIBRATED = {"orange": [("orange_ball", "orange", "object")]}


def calibrated_figures(doc: Dict[str, Any], day: str, where: str) -> None:
    """Step 4: calibrate a profile per set on its training split, record the held-out figures."""
    import ahcc_native as an
    from ahcc_native import datasets
    from ahcc_native import evaluate as ev
    from ahcc_native.calibrate import calibrate, write_json
    from ahcc_native.color import load_profile

    for entry in doc["models"]:
        keep = [f for f in entry.get("figures", []) if "profile_file" not in f]
        for set_name, ball, level in CALIBRATED.get(entry["name"], []):
            items = datasets.load(DATA / set_name).items
            train = datasets.split(items, "train")
            res = calibrate(train, ball, show_progress=False)
            path = MODELS / f"profile_{set_name}.json"
            write_json(res, path, f"calibrated_{set_name}", {"dataset": set_name, "split": "train", "date": day})
            prof = load_profile(path)
            test = datasets.split(items, "test")
            det = an.Detector(cascade=str(MODELS / entry["file"]), profile=prof)
            m = ev.summarise(ev.run(test, det.detect, show_progress=False))
            o = m[level]
            fig = {"data": set_name, "split": "held-out (index % 5 == 4)", "images": len(test),
                   "profile": f"{prof.name} {list(prof.lower)}..{list(prof.upper)} (ahcc calibrate on the training split)",
                   "profile_file": path.name, "level": level, "precision": round(o["precision"], 3),
                   "recall": round(o["recall"], 3), "f1": round(o["f1"], 3), "fp_per_image": round(o["fp_per_image"], 3),
                   "iou": 0.5, "median_ms": round(m["ms_per_image"]["median"], 2), "date": day, "machine": where}
            print(json.dumps({"model": entry["name"], **fig}), flush=True)
            keep.append(fig)
        entry["figures"] = keep


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--skip-training", action="store_true")
    ap.add_argument("--min-stages", type=int, default=4)
    ap.add_argument("--only-calibration", action="store_true", help="step 4 alone, on the bundled models")
    args = ap.parse_args()
    from ahcc_native import datasets
    from ahcc_native.bench import machine

    if args.only_calibration:
        doc = json.loads((MODELS / "models.json").read_text())
        calibrated_figures(doc, time.strftime("%Y-%m-%d"), machine())
        (MODELS / "models.json").write_text(json.dumps(doc, indent=1) + "\n")
        return 0

    bases = {"white": MODELS / "ball_haar.xml", "orange": MODELS / "ball_haar.xml"}
    if not args.skip_training:
        subprocess.run([sys.executable, str(ROOT / "scripts" / "train_ball_cascade.py"), "--out", str(ROOT / "out" / "ball_haar"),
                        "--model", str(bases["white"])], check=True)
    orange = datasets.load(DATA / "orange_ball").items
    msl = datasets.load(DATA / "robocup_msl").items
    posneg = datasets.load(DATA / "soccer_posneg").items
    tune = {"orange": ("auto", datasets.split(orange, "train"), "object"),
            "white": ("white", datasets.split(posneg, "train")[::4], "image")}
    chosen: Dict[str, int] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, (profile, items, level) in tune.items():
            base = bases[name]
            best = (-1.0, -1.0, 0)
            for n in range(args.min_stages, num_stages(base) + 1):
                s = evaluate(cut(base, Path(tmp) / f"{name}{n}.xml", n), profile, items)
                f1 = float(s[level]["f1"]) if s[level] else 0.0
                # the centre rule (a window whose centre is on the ball) breaks ties, e.g. when every
                # cut finds the balls with windows of the wrong size (IoU F1 0 everywhere)
                cf1 = float(s[level]["centre_rule"]["f1"]) if level == "object" else 0.0
                print(f"{name}: {n} stages, training-split {level} F1 {f1:.3f} (centre rule {cf1:.3f})", flush=True)
                best = max(best, (f1, cf1, n))
            chosen[name] = best[2]
            cut(base, MODELS / f"ball_{name}.xml", best[2])
    day, where = time.strftime("%Y-%m-%d"), machine()
    held = {"orange": [("orange_ball", "auto", orange, "object")],
            "white": [("soccer_posneg", "white", posneg, "image"), ("robocup_msl", "white", msl, "object"),
                      ("robocup_msl", "auto", msl, "object")]}
    doc = json.loads((MODELS / "models.json").read_text())
    for entry in doc["models"]:
        if entry["name"] not in chosen:
            continue
        name = entry["name"]
        entry["file"] = f"ball_{name}.xml"
        entry["stages"] = chosen[name]
        entry["cut_from"] = bases[name].name
        figs = []
        for set_name, profile, items, level in held[name]:
            test = datasets.split(items, "test")
            s = evaluate(MODELS / f"ball_{name}.xml", profile, test)
            m = s[level]
            fig = {"data": set_name, "split": "held-out (index % 5 == 4)", "images": len(test), "profile": profile, "level": level,
                   "precision": round(m["precision"], 3), "recall": round(m["recall"], 3), "f1": round(m["f1"], 3),
                   "median_ms": round(s["ms_per_image"]["median"], 2), "date": day, "machine": where}
            if level == "object":
                fig["fp_per_image"] = round(m["fp_per_image"], 3)
                fig["iou"] = 0.5
            else:
                fig["accuracy"] = round(m["accuracy"], 3)
            print(json.dumps({"model": name, **fig}), flush=True)
            figs.append(fig)
        entry["figures"] = figs
    calibrated_figures(doc, day, where)
    (MODELS / "models.json").write_text(json.dumps(doc, indent=1) + "\n")
    print(f"chosen stages: {chosen}; python {platform.python_version()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
