"""Fuzz target: the plan reader of the C++ ROS node (``cpp/src/stream/plan.cpp``) and the detector on
what it accepts.

Input: the bytes of a plan file. ``_core.stream.PlanDetector(path)`` may only refuse it with
``ValueError`` (a malformed line, or a cascade whose arrays the engine's own checks reject: a plan
reaches the engine without the Python loader's checks in front). A plan it accepts must run:
``detect`` on a small BGR frame returns float64 (N, 8) balls, or refuses the parameters with
``ValueError``. Coverage feedback comes from the Python side only (the extension is not built for
libFuzzer), so this is mutation fuzzing of the seeds; ``make fuzz`` replays what it kept under ASan/UBSan.

Seeds (fuzz/corpus/plan/): plans written by ``pipeline.plan.plan_text`` for the one- and two-stage
cascades of fuzz/corpus/cascade_xml (HAAR, tilted HAAR, LBP, the old layout) and for a colour-only
pipeline (``cascade none``, with an 8-pixel border), each with a fixed ball profile (the colour table's 65 KB line is longer
than the fuzzer's inputs).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fuzzlib import expect, main, scratch_file  # noqa: E402

_rng = np.random.default_rng(0)
FRAME = _rng.integers(0, 256, (48, 64, 3), dtype=np.uint8)
FRAME[10:34, 20:44] = (0, 140, 255)  # an orange square: colour candidates and some windows


@expect((ValueError,))
def check(data: bytes) -> None:
    from ahcc_native import _core

    path = scratch_file("input.plan", data)
    det = _core.stream.PlanDetector(str(path))
    out = det.detect(FRAME)
    assert out.dtype == np.float64 and out.ndim == 2 and out.shape[1] == 8, (out.dtype, out.shape)


if __name__ == "__main__":
    main(check)
