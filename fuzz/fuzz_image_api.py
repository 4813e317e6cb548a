"""Fuzz target: the public image API with random shapes, strides, dtypes and parameters.

Input: bytes read by ``atheris.FuzzedDataProvider``: the function, the array's dtype, ndim, shape
(0-48 a side), layout (C order, Fortran order, a strided or negatively strided view into a larger
buffer, a channel-reversed view, read-only) and every parameter (ints near the limits, floats incl.
NaN, infinities and huge values, bools, None, strings); the rest fills the pixels. Functions:
``detect`` (``Detector`` options from a small set, so the cached detectors are reused),
``hsv_mask``, ``field_hull``, ``field_mask``, ``hough_circles``, ``integral``, ``group_rectangles``,
``resize_linear_exact``, ``bgr_to_gray`` and ``CascadeClassifier.detect_multi_scale`` (bundled ball
model and an OpenCV LBP cascade).

A call may only refuse with ``TypeError`` or ``ValueError``; what it returns must have the documented
type, dtype and shape, and for a strided view it must equal the result on a contiguous copy.

Seeds (fuzz/corpus/image_api/): a parameter prefix for each function followed by the pixels of a
small crop of a bundled sample frame (an orange ball, turf, a white ball).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Callable, Dict, List, Tuple

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fuzzlib import expect, main  # noqa: E402

FUNCS = ("detect", "hsv_mask", "field_hull", "field_mask", "hough_circles", "integral", "group_rectangles",
         "resize_linear_exact", "bgr_to_gray", "detect_multi_scale")
DTYPES = (np.uint8,) * 5 + (np.int8, np.uint16, np.float32, np.bool_, np.int32, np.float64)
INTS = (0, 1, 2, 3, 5, -1, -2, 255, 256, 1024, 1025, 32767, 32768, 2**31 - 1, 2**31, -(2**31), 2**63 - 1)
FLOATS = (0.0, -0.0, 0.5, 1.0, 1.0000001, 1.1, 1.5, 2.0, 3.0, 100.0, 1e9, 1e30, 1e308,
          float("inf"), float("-inf"), float("nan"), -1.0, 5e-324)
ODD = (None, True, False, "1", b"x", 1j, [], (1, 2), np.int64(3), np.float32(1.2), np.uint8(7))
MAX_SIDE = 48


class Gen:
    def __init__(self, data: bytes) -> None:
        import atheris

        self.p = atheris.FuzzedDataProvider(data)

    def pick(self, seq: Any) -> Any:
        return seq[self.p.ConsumeIntInRange(0, len(seq) - 1)]

    def int(self, lo: int, hi: int) -> Any:
        """Mostly an int in [lo, hi]; sometimes an edge value or a wrong type."""
        k = self.p.ConsumeIntInRange(0, 15)
        if k == 0:
            return self.pick(INTS)
        if k == 1:
            return self.pick(ODD)
        return self.p.ConsumeIntInRange(lo, hi)

    def real(self, lo: float, hi: float) -> Any:
        k = self.p.ConsumeIntInRange(0, 15)
        if k == 0:
            return self.pick(FLOATS)
        if k == 1:
            return self.pick(ODD)
        if k == 2:
            return self.p.ConsumeIntInRange(int(lo), int(hi))
        return self.p.ConsumeFloatInRange(lo, hi)

    def triple(self, lo: int, hi: int) -> Any:
        k = self.p.ConsumeIntInRange(0, 15)
        if k == 0:
            return self.pick(ODD)
        n = 3 if k > 1 else self.p.ConsumeIntInRange(0, 4)
        return tuple(self.int(lo, hi) for _ in range(n))

    def array(self, channels: Tuple[int, ...]) -> np.ndarray:
        """An array of a (mostly) image-like shape, in one of several memory layouts."""
        p = self.p
        dtype = self.pick(DTYPES)
        k = p.ConsumeIntInRange(0, 15)
        if k == 0:
            shape: Tuple[int, ...] = tuple(p.ConsumeIntInRange(0, 6) for _ in range(p.ConsumeIntInRange(0, 4)))
        else:
            h, w = p.ConsumeIntInRange(1 if k > 1 else 0, MAX_SIDE), p.ConsumeIntInRange(1 if k > 1 else 0, MAX_SIDE)
            c = self.pick(channels)
            shape = (h, w) if c == 0 else (h, w, c)
        layout = p.ConsumeIntInRange(0, 7)
        sy, sx = p.ConsumeIntInRange(1, 3), p.ConsumeIntInRange(1, 3)
        if layout == 2 and len(shape) >= 2:  # a strided view into a larger buffer, possibly reversed
            big = (shape[0] * sy, shape[1] * sx) + shape[2:]
            base = self._fill(big, dtype)
            a = base[::sy, ::sx]
            if p.ConsumeBool():
                a = a[::-1]
            if p.ConsumeBool():
                a = a[:, ::-1]
        elif layout == 3 and len(shape) >= 2:  # Fortran order
            a = np.asfortranarray(self._fill(shape, dtype))
        elif layout == 4 and len(shape) == 3:  # channel-reversed view (negative last stride)
            a = self._fill(shape, dtype)[..., ::-1]
        elif layout == 5 and len(shape) >= 2:  # rows padded: a sub-rectangle of a wider image
            base = self._fill((shape[0] + 2, shape[1] + 5) + shape[2:], dtype)
            a = base[1:1 + shape[0], 2:2 + shape[1]]
        elif layout == 6 and len(shape) == 2 and shape[0] == shape[1]:
            a = self._fill(shape, dtype).T
        else:
            a = self._fill(shape, dtype)
        if p.ConsumeIntInRange(0, 7) == 0:
            a.flags.writeable = False
        return a

    def _fill(self, shape: Tuple[int, ...], dtype: Any) -> np.ndarray:
        n = int(np.prod(shape)) * np.dtype(dtype).itemsize
        raw = self.p.ConsumeBytes(n)
        buf = np.zeros(n, np.uint8)
        if raw:
            src = np.frombuffer(raw, np.uint8)
            buf[:] = np.resize(src, n)  # repeat the supplied bytes over the array
        return buf.view(dtype).reshape(shape).copy() if n else np.zeros(shape, dtype)


_CACHE: Dict[str, Any] = {}


def _classifier(name: str) -> Any:
    import ahcc_native as an
    from ahcc_native.data import opencv_cascade
    from ahcc_native.pipeline.detector import DEFAULT_MODEL

    if name not in _CACHE:
        _CACHE[name] = an.CascadeClassifier(DEFAULT_MODEL if name == "ball" else opencv_cascade(name))
    return _CACHE[name]


def _rects(r: Any, n: int = -1) -> None:
    assert isinstance(r, np.ndarray) and r.dtype == np.int32 and r.ndim == 2 and r.shape[1] == 4, r
    if n >= 0:
        assert len(r) <= n


def _same_on_copy(fn: Callable[[Any], Any], a: Any, first: Any) -> None:
    """A strided / read-only view gives the result of its contiguous copy."""
    if isinstance(a, np.ndarray) and not (a.flags.c_contiguous and a.flags.writeable):
        again = fn(np.ascontiguousarray(a).copy())
        if isinstance(first, tuple):
            for x, y in zip(first, again):
                np.testing.assert_array_equal(x, y)
        elif isinstance(first, list):
            assert first == again
        else:
            np.testing.assert_array_equal(first, again)


@expect((TypeError, ValueError))
def check(data: bytes) -> None:
    import ahcc_native as an

    g = Gen(data)
    fn = g.pick(FUNCS)
    call: Callable[[Any], Any]
    if fn == "detect":
        a = g.array((3, 3, 3, 0, 1, 4))
        opts: Dict[str, Any] = {}
        if g.p.ConsumeBool():
            opts["stages"] = g.pick((("cascade",), ("hsv", "cascade"), ("hull", "hsv"), ("hull", "hsv", "cascade", "hough"),
                                     ("hough",), "hsv", ()))
        if g.p.ConsumeBool():
            opts["profile"] = g.pick(("auto", "indoor", "outdoor", "white", "nope", 3))
        if g.p.ConsumeBool():
            opts["min_radius"], opts["max_radius"] = g.pick(((2, 8), (6, 160), (1, 1), (5, 4), (0, 3), (4, 2_000_000)))
        if g.p.ConsumeBool():
            opts["tolerance"] = g.pick((0.0, 0.1, 1.0, 1.5, -0.1, float("nan")))
        if g.p.ConsumeBool():
            opts["scale_factor"] = g.pick((1.1, 1.5, 1.0, 0.9, float("inf")))
        if g.p.ConsumeBool():
            opts["num_threads"] = g.pick((1, 2, 0))
        call = lambda x: an.detect(x, **opts)  # noqa: E731
        r = call(a)
        assert isinstance(r, list) and all(isinstance(d, an.Detection) for d in r)
        for d in r:
            assert 0 <= d.x and 0 <= d.y and d.x + d.w <= a.shape[1] and d.y + d.h <= a.shape[0], d
            assert np.isfinite([d.cx, d.cy, d.r, d.score]).all(), d
    elif fn in ("hsv_mask", "field_mask"):
        a = g.array((3, 3, 0, 1, 4))
        if fn == "hsv_mask":
            lo, hi = g.triple(0, 255), g.triple(0, 255)
            call = lambda x: an.hsv_mask(x, lo, hi)  # noqa: E731
        else:
            m, ma, kf, o, c = g.int(0, 40), g.int(0, 600), g.real(0.0, 1.0), g.int(0, 9), g.int(0, 9)
            call = lambda x: an.field_mask(x, "field", m, ma, kf, o, c)  # noqa: E731
        r = call(a)
        assert r.dtype == np.uint8 and r.shape == a.shape[:2], (r.dtype, r.shape)
        assert np.isin(r, (0, 255)).all()
    elif fn == "field_hull":
        a = g.array((0, 0, 3))
        m, ma, kf, o, c = g.int(0, 40), g.int(0, 600), g.real(0.0, 1.0), g.int(0, 9), g.int(0, 9)
        call = lambda x: an.field_hull(x, m, ma, kf, o, c)  # noqa: E731
        r = call(a)
        assert r.dtype == np.uint8 and r.shape == a.shape and np.isin(r, (0, 255)).all()
    elif fn == "hough_circles":
        a = g.array((0, 0, 3))
        args = (g.real(1.0, 4.0), g.real(0.5, 60.0), g.real(1.0, 300.0), g.real(1.0, 60.0), g.int(0, 30), g.int(-2, 40))
        call = lambda x: an.hough_circles(x, *args)  # noqa: E731
        r = call(a)
        assert r.dtype == np.float32 and r.ndim == 2 and r.shape[1] == 3, r
    elif fn == "integral":
        a = g.array((0, 0, 3))
        call = an.integral
        s, q, t = r = call(a)
        hw = (a.shape[0] + 1, a.shape[1] + 1)
        assert s.shape == q.shape == t.shape == hw and s.dtype == np.int32 and q.dtype == np.float64 and t.dtype == np.int32
    elif fn == "group_rectangles":
        k = g.p.ConsumeIntInRange(0, 7)
        n = g.p.ConsumeIntInRange(0, 40)
        if k == 0:
            rects: Any = g.array((4, 4, 3))
        else:
            vals = [g.p.ConsumeIntInRange(-5, 120) if g.p.ConsumeIntInRange(0, 31) else g.pick(INTS) for _ in range(4 * n)]
            rects = np.asarray(vals, np.int64).reshape(n, 4) if k != 1 else [tuple(vals[i:i + 4]) for i in range(0, len(vals), 4)]
        mn, eps = g.int(0, 5), g.real(0.01, 2.0)
        call = lambda x: an.group_rectangles(x, mn, eps)  # noqa: E731
        r = call(rects)
        _rects(r, max(n, 0) if k else -1)
        a = rects
    elif fn == "resize_linear_exact":
        a = g.array((0, 0, 3))
        size = (g.int(1, 80), g.int(1, 80))
        call = lambda x: an.resize_linear_exact(x, size)  # noqa: E731
        if all(type(v) is int and v > 0 for v in size) and size[0] * size[1] > 2**24:
            # huge outputs: refused past 2**31 - 1 pixels; below that legal but too slow to fuzz
            if size[0] * size[1] > 2**31 - 1 and isinstance(a, np.ndarray) and a.dtype == np.uint8 and a.ndim == 2 and a.size:
                try:
                    call(a)
                except ValueError:
                    return
                raise AssertionError(f"resize to {size} was not refused")
            return
        r = call(a)
        assert r.dtype == np.uint8 and r.shape == (size[1], size[0]), r.shape
    elif fn == "bgr_to_gray":
        a = g.array((3, 3, 0, 1))
        call = an.bgr_to_gray
        r = call(a)
        assert r.dtype == np.uint8 and r.shape == a.shape[:2]
    else:
        a = g.array((0, 0, 3, 3, 1))
        clf = _classifier(g.pick(("ball", "lbpcascade_frontalface_improved.xml")))
        mask: Any = None
        if g.p.ConsumeBool():
            mask = g.array((0,))
        sf, mn = g.real(1.01, 3.0), g.int(0, 5)
        mins, maxs = (g.int(0, 60), g.int(0, 60)), (g.int(0, 60), g.int(0, 60))
        nt = g.int(1, 3)
        call = lambda x: clf.detect_multi_scale(x, sf, mn, mins, maxs, mask, nt)  # noqa: E731
        r = call(a)
        _rects(r)
        if mn == 0 and len(r):
            assert (r[:, :2] >= 0).all() and (r[:, 0] + r[:, 2] <= a.shape[1]).all() and (r[:, 1] + r[:, 3] <= a.shape[0]).all()
    _same_on_copy(call, a, r)


if __name__ == "__main__":
    main(check)
