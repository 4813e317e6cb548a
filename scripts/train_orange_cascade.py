#!/usr/bin/env python3
"""Train the orange-ball cascade: real orange_ball training frames plus synthetic orange scenes.

The real orange set has 19 training frames, too few for a cascade; ``ahcc_native.data.synth`` renders
orange balls (shading, blur, occlusion, scale) on turf and cluttered backgrounds with round
distractors. Positives: the orange_ball training boxes and the synthetic boxes, cropped to 24x24 with
the paper's augmentation; negatives: soccer_posneg/negative training images, the ball-free strips of
the orange_ball training frames and of the synthetic scenes (their distractors are hard negatives).
HAAR BASIC 24x24, GAB stumps (the engine's fastest kernel), min hit rate 0.995, max false alarm 0.5.
Held-out orange_ball frames (index % 5 == 4) are never used. Seeded and reproducible.

Usage: python scripts/train_orange_cascade.py [--out DIR] [--model FILE] [--synth N] [--stages 14]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from train_ball_cascade import DATA, WIN, ball_free_strips  # noqa: E402  (one definition of the strips)

SEED = 20261212


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "orange_haar")
    ap.add_argument("--model", type=Path, default=ROOT / "out" / "orange_haar.xml")
    ap.add_argument("--synth", type=int, default=400)
    ap.add_argument("--positives", type=int, default=1400)
    ap.add_argument("--num-pos", type=int, default=1200)
    ap.add_argument("--num-neg", type=int, default=2000)
    ap.add_argument("--stages", type=int, default=14)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    from ahcc_native.data import datasets, synth
    from ahcc_native.train.samples import make_samples
    from ahcc_native.train.cascade import train_cascade

    scenes = a.out.parent / "orange_synth"
    if not (scenes / "labels").is_dir():
        synth.generate(scenes, a.synth, ball="orange", seed=SEED)
    real = datasets.split(datasets.load(DATA / "orange_ball").items, "train")
    fake = datasets.load(scenes).items
    pos = make_samples(real + [it for it in fake if len(it.boxes)], (WIN, WIN), count=a.positives, seed=SEED, min_size=12)
    bgs = [datasets.read_image(it.path, grey=True)
           for it in datasets.split(datasets.load(DATA / "soccer_posneg").items, "train") if it.label is False]
    for it in real + fake:
        bgs += ball_free_strips(datasets.read_image(it.path, grey=True), it.boxes)
    print(json.dumps({"real_frames": len(real), "synthetic_scenes": len(fake), "positives": len(pos), "backgrounds": len(bgs)}),
          flush=True)
    r = train_cascade(pos, bgs, a.out, preset="paper", stages=a.stages, max_depth=1, num_pos=a.num_pos, num_neg=a.num_neg,
                      threads=a.threads, seed=SEED)
    a.model.parent.mkdir(parents=True, exist_ok=True)
    a.model.write_bytes(r.cascade.read_bytes())
    print(json.dumps({"stages": len(r.stages), "weak": sum(s.weak for s in r.stages), "stop": r.stop, "seconds": r.seconds}))


if __name__ == "__main__":
    main()
