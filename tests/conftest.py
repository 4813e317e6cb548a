"""Fixtures; the helpers live in support.py (importable from tests and benchmarks alike)."""

from __future__ import annotations

from typing import Dict

import numpy as np
import pytest

from support import *  # noqa: F401,F403 - re-exported for tests that import from conftest
from support import photos


@pytest.fixture(scope="session")
def real_photos() -> Dict[str, np.ndarray]:
    return photos()
