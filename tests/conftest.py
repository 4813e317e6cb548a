"""Fixtures; the helpers live in support.py (importable from tests and benchmarks alike)."""

from __future__ import annotations

from typing import Dict, Iterator

import numpy as np
import pytest

import ahcc_native as an

from support import *  # noqa: F401,F403 - re-exported for tests that import from conftest
from support import photos


@pytest.fixture(scope="session")
def real_photos() -> Dict[str, np.ndarray]:
    return photos()


SIMD_LEVELS = ["scalar", "avx2", "avx512"]


@pytest.fixture(params=SIMD_LEVELS)
def simd(request: pytest.FixtureRequest) -> Iterator[str]:
    """Every kernel level this CPU runs (a level it lacks would silently test a lower one), set for the test."""
    best = an.simd_level()
    if SIMD_LEVELS.index(request.param) > SIMD_LEVELS.index(best):
        pytest.skip(f"this CPU runs up to {best}")  # pragma: no cover - depends on the machine
    an.set_simd_level(request.param)
    yield an.simd_level()
    an.set_simd_level(best)
