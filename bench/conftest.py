"""Benchmarks run OpenCV single-threaded, as the native side is (num_threads=1)."""

import cv2
import pytest


@pytest.fixture(autouse=True)
def _single_threaded_opencv():
    cv2.setNumThreads(1)
    yield
