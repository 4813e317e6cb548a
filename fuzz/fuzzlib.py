"""Shared pieces of the atheris fuzz targets in this folder (see fuzz/README.md).

Each target is a script ``fuzz_<name>.py`` with a ``check(data: bytes)`` function: it feeds ``data`` to
one parser or API of the package and raises only when the package misbehaved. What counts as
misbehaving: an exception outside the documented ones (``ALLOWED`` of the target), a result of the
wrong type/shape, or a crash / sanitizer report of the process itself. The same ``check`` runs the
kept regression inputs in ``tests/test_fuzz_regressions.py``, without atheris.

``main(check, allowed)`` hands ``check`` to atheris (libFuzzer flags come from the command line, e.g.
``-runs=1000000``, ``-max_total_time=20``, corpus folders).
"""

from __future__ import annotations

import atexit
import os
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Callable, Tuple, Type

FUZZ = Path(__file__).resolve().parent
CORPUS = FUZZ / "corpus"
REGRESSIONS = FUZZ / "regressions"

#: A scratch folder per process for the files a target writes (a cascade, a .vec, a dataset).
SCRATCH = Path(tempfile.mkdtemp(prefix="ahcc-fuzz-", dir="/dev/shm" if os.access("/dev/shm", os.W_OK) else None))


atexit.register(shutil.rmtree, SCRATCH, True)


def scratch_file(name: str, data: bytes) -> Path:
    p = SCRATCH / name
    p.write_bytes(data)
    return p


def main(check: Callable[[bytes], None], instrument: Tuple[str, ...] = ("ahcc_native",)) -> None:
    """Run ``check`` under atheris with Python coverage of the ``instrument`` packages."""
    import atheris

    with atheris.instrument_imports(include=list(instrument)):
        for name in instrument:
            __import__(name)
            # the submodules the targets reach, so their bytecode is instrumented before first use
            for sub in ("engine.cascade_model", "engine.cascade", "data.datasets", "train.samples", "engine.kernels",
                        "pipeline.field", "pipeline.hough", "pipeline.detector", "_internal.validate",
                        "_internal.validate_hsv", "pipeline.color"):
                try:
                    __import__(f"{name}.{sub}")
                except ImportError:
                    pass
    atheris.Setup(sys.argv, check)
    atheris.Fuzz()


def expect(allowed: Tuple[Type[BaseException], ...]) -> Callable[[Callable[[bytes], None]], Callable[[bytes], None]]:
    """Decorator: exceptions in ``allowed`` are the documented refusals and end the case quietly."""

    def wrap(fn: Callable[[bytes], None]) -> Callable[[bytes], None]:
        def check(data: bytes) -> None:
            try:
                fn(data)
            except allowed as e:
                # numpy's AxisError is a ValueError and an IndexError: a lookup that went wrong, not a refusal
                if isinstance(e, (IndexError, KeyError, AttributeError)):
                    raise

        check.__name__ = fn.__name__
        check.__doc__ = fn.__doc__
        return check

    return wrap


def tiny_positives(greys: list, count: int, crop: int = 24, size: int = 12, mark: bool = True, seed: int = 0) -> "object":
    """uint8 (count, size, size) training positives for quick runs: random ``crop``-pixel squares of
    the grey frames (cycled), shrunk with INTER_AREA, with a bright disc stamped in when ``mark``
    (easy to learn) or plain (hard to tell from the frames: training runs its stages out)."""
    import cv2
    import numpy as np

    rng = np.random.default_rng(seed)
    out = []
    for k in range(count):
        g = greys[k % len(greys)]
        y, x = int(rng.integers(0, g.shape[0] - crop)), int(rng.integers(0, g.shape[1] - crop))
        c = cv2.resize(g[y:y + crop, x:x + crop], (size, size), interpolation=cv2.INTER_AREA).copy()
        if mark:
            cv2.circle(c, (size // 2, size // 2), size // 3, 255, -1)
        out.append(c)
    return np.asarray(out, np.uint8)


def cpu_seconds() -> float:
    t = os.times()
    return t.user + t.system
