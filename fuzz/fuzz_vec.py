"""Fuzz target: the ``.vec`` reader (``ahcc_native.train.samples.read_vec`` / ``vec_count``).

Input: the bytes of a ``.vec`` file. The first byte picks the window passed: none (the reader infers a
square), the header's square, or a fixed non-square 24x12. The reader may only refuse with
``ValueError``; what it accepts is uint8 (N, H, W) with N the header's count, and it reads back to
its pixels are the file's int16 values clipped to 0..255.

Seeds (fuzz/corpus/vec/): .vec files of real crops (bundled sample frames) written by
``samples.write_vec`` in opencv_createsamples' layout, 12x12, 24x24 and 24x12.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fuzzlib import expect, main, scratch_file  # noqa: E402


@expect((ValueError,))
def check(data: bytes) -> None:
    from ahcc_native.train import samples

    if not data:
        return
    choice, body = data[0] % 3, data[1:]
    path = scratch_file("input.vec", body)
    window = None
    if choice == 1 and len(body) >= 8:
        size = int.from_bytes(body[4:8], "little", signed=True)
        side = int(np.sqrt(max(size, 0)))
        window = (side, side)
    elif choice == 2:
        window = (24, 12)
    n = samples.vec_count(path, window)
    s = samples.read_vec(path, window)
    assert s.dtype == np.uint8 and s.ndim == 3 and s.shape[0] == n, (s.dtype, s.shape, n)
    if window is not None:
        assert s.shape[1:] == (window[1], window[0]), (s.shape, window)
    if n:
        # the pixels are the file's int16 values clipped to 0..255, sample after sample
        rec = 1 + 2 * s.shape[1] * s.shape[2]
        raw = np.frombuffer(body, np.uint8, n * rec, 12).reshape(n, rec)[:, 1:].copy().view("<i2")
        np.testing.assert_array_equal(s.reshape(n, -1), np.clip(raw, 0, 255))

if __name__ == "__main__":
    main(check)
