"""Cascade training speed (group "train").

* ``test_split_search``: one Gentle-AdaBoost stump over every BASIC 24x24 feature (162,336) on N
  windows: the feature values, the per-feature sort and the split search, i.e. one boosting round
  from scratch. Throughput = features x samples / second / thread (``extra_info``).
* ``test_thread_scaling`` (ratio): the same at 1 and 2 threads, alternated, the median of five
  pairs' ratios; target >= 1.7x.
* ``test_rounds_inside_a_stage`` (ratio): the median boosting round of a stage on 8,000 windows,
  2 threads, the sort cache already built (what a late stage's 50-90 rounds cost); no target.
* ``test_wall_time_20_stages`` (ratio, slow): the issue's figure: 20 stages, 24x24 BASIC, maxDepth 1,
  1,000 positives (robocup_msl + orange_ball TRAINING boxes, augmented) and 3,000 negatives per stage
  (soccer_posneg/negative training images and ball-free strips of the training frames), 2 threads;
  target <= 15 minutes. Needs ../shared/data. Figures go to out/bench/train.json.
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path
from typing import Dict, Tuple

import numpy as np
import pytest

from benchlib import RESULTS, ROOT

from ahcc_native import _core
from ahcc_native.train.cascade import TrainParams, features

SHARED = ROOT.parent / "shared" / "data"


def _data(n: int, seed: int = 0) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """n real 24x24 grey windows (the bundled frames at random places), labels, uniform weights."""
    import cv2

    from benchlib import vga_frames

    rng = np.random.default_rng(seed)
    greys = [cv2.cvtColor(f, cv2.COLOR_BGR2GRAY) for f in vga_frames().values()]
    s = np.empty((n, 24, 24), np.uint8)
    for i in range(n):
        g = greys[i % len(greys)]
        y, x = rng.integers(0, g.shape[0] - 24), rng.integers(0, g.shape[1] - 24)
        s[i] = g[y:y + 24, x:x + 24]
    y = np.where(np.arange(n) % 4 == 0, 1.0, -1.0).astype(np.float32)
    return s, y, np.full(n, 1.0 / n)


def _record(key: str, value: Dict[str, object]) -> None:
    RESULTS.mkdir(parents=True, exist_ok=True)
    f = RESULTS / "train.json"
    data = json.loads(f.read_text()) if f.exists() else {}
    data[key] = dict(value, load_average=list(os.getloadavg()), cpus=os.cpu_count())
    f.write_text(json.dumps(data, indent=1))


def test_split_search(benchmark: pytest.FixtureRequest) -> None:
    rects, weights, tilted = features(TrainParams())
    s, y, w = _data(300)
    benchmark.group = "train"
    r = benchmark.pedantic(_core.train.best_split, args=(s, rects, weights, tilted, False, y, w, 1), rounds=1, iterations=1)
    assert r[0] >= 0
    t = benchmark.stats.stats.median if benchmark.stats else None  # type: ignore[union-attr]
    if t:
        benchmark.extra_info["feature_samples_per_s_per_thread"] = len(rects) * len(s) / t


@pytest.mark.ratio
def test_thread_scaling() -> None:
    """1 and 2 threads alternate (five pairs) and the figure is the median of the pairs' ratios: this
    machine's speed drifts by tens of percent within a minute, which blocks of runs would measure."""
    rects, weights, tilted = features(TrainParams())
    s, y, w = _data(2000)
    times: Dict[int, list] = {1: [], 2: []}
    cpu: Dict[int, list] = {1: [], 2: []}
    results = {}
    for _ in range(5):
        for threads in (1, 2):
            t0, c0 = time.perf_counter(), time.process_time()
            results[threads] = _core.train.best_split(s, rects, weights, tilted, False, y, w, threads)
            times[threads].append(time.perf_counter() - t0)
            cpu[threads].append(time.process_time() - c0)
    assert results[1] == results[2]
    speedup = float(np.median(np.array(times[1]) / np.array(times[2])))
    t1, t2 = float(np.median(times[1])), float(np.median(times[2]))
    c1, c2 = float(np.median(cpu[1])), float(np.median(cpu[2]))
    _record("thread_scaling", {"features": len(rects), "samples": len(s), "t1_s": t1, "t2_s": t2,
                               "pair_ratios": [round(a / b, 3) for a, b in zip(times[1], times[2])],
                               "speedup": speedup, "feature_samples_per_s_per_thread": len(rects) * len(s) / t1,
                               "cpu_s_1": c1, "cpu_s_2": c2, "feature_samples_per_cpu_s": len(rects) * len(s) / c1})
    assert speedup >= 1.7, f"1 -> 2 threads: {speedup:.2f}x (target >= 1.7x; the machine's load counts)"


@pytest.mark.ratio
def test_rounds_inside_a_stage() -> None:
    """The cost that grows with the stage count: late stages hold 50-90 boosting rounds over one sort
    cache. Eight rounds on 8,000 windows (a fit's 5,000 positives and 3,000 negatives), 2 threads;
    the median round after the first (the first also builds the cache). No target: the figure goes
    to train.json and docs/training.md."""
    rects, weights, tilted = features(TrainParams())
    s, y, _ = _data(8000)
    pos, neg = s[y > 0], s[y < 0]
    # max_false_alarm 0: the stage never reaches its rate, so it runs its eight rounds
    trainer = _core.train.CascadeTrainer(rects, weights, tilted, False, 24, 24, 0, 0.995, 0.0, 0.95, 1, 8, 2)
    t0, marks = time.perf_counter(), []
    trainer.train_stage(pos, neg, lambda k, hr, fa: marks.append(time.perf_counter() - t0))
    assert len(marks) == 8
    per_round = float(np.median(np.diff(marks)))
    _record("rounds_inside_a_stage", {"features": len(rects), "samples": len(s), "threads": 2,
                                      "first_round_s": marks[0], "median_round_s": per_round,
                                      "feature_samples_per_s_per_thread": len(rects) * len(s) / per_round / 2})


@pytest.mark.ratio
@pytest.mark.slow
@pytest.mark.skipif(not SHARED.is_dir(), reason=f"needs the project's shared/data beside the checkout ({SHARED} is absent)")
def test_wall_time_20_stages(tmp_path: Path) -> None:
    sys.path.insert(0, str(ROOT / "scripts"))
    from train_ball_cascade import training_data

    from ahcc_native.train.cascade import train_cascade

    pos, bgs, info = training_data(SHARED, 1100)
    t0, c0 = time.perf_counter(), time.process_time()

    def partial(rep: object) -> None:  # a run cut short still leaves its figure so far
        _record("wall_20_stages_partial", {"seconds": time.perf_counter() - t0, "stages_done": getattr(rep, "stage") + 1,
                                           "cpu_seconds_all_threads": time.process_time() - c0})

    r = train_cascade(pos, bgs, tmp_path / "run", stages=20, mode="BASIC", max_depth=1, num_pos=1000, num_neg=3000,
                      threads=2, progress=sys.stderr, on_stage=partial)
    wall = time.perf_counter() - t0
    _record("wall_20_stages", {"seconds": wall, "cpu_seconds_all_threads": time.process_time() - c0,
                               "stages": len(r.stages), "weak": sum(s.weak for s in r.stages),
                               "stop": r.stop, "data": info})
    assert len(r.stages) == 20, f"{len(r.stages)} stages trained ({r.stop}): the figure is for 20"
    assert wall <= 15 * 60, f"{wall / 60:.1f} min (target <= 15 min)"
