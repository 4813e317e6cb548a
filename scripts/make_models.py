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

Usage: python scripts/make_models.py [--skip-training] [--min-stages 8]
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


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--skip-training", action="store_true")
    ap.add_argument("--min-stages", type=int, default=4)
    args = ap.parse_args()
    from ahcc_native import datasets
    from ahcc_native.bench import machine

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
    (MODELS / "models.json").write_text(json.dumps(doc, indent=1) + "\n")
    print(f"chosen stages: {chosen}; python {platform.python_version()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
