"""Fuzz tests: mutated cascade files and random arguments must never crash the process.

Two families:

* ``test_mutated_cascade``: real, small cascade files (one per layout: LBP, old haartraining
  HAAR, new HAAR with tilted features, HAAR trees) mutated by byte flips, number replacement
  (huge, negative, NaN, garbage), element deletion and duplication, and truncation, then
  loaded.  A load may only fail with ``CascadeError`` / ``ValueError``; a load that succeeds
  is followed by ``detect_multi_scale`` on a small random image whose result must be an
  ``(N, 4) int32`` array of rectangles inside the image.
* ``test_random_*``: random shapes, dtypes, strides and parameter values thrown at
  ``detect_multi_scale``, ``integral`` and ``group_rectangles``; bad input may only raise
  ``TypeError`` / ``ValueError``, good input gives well-formed output, equal for a strided view
  and its contiguous copy.

Everything is derandomised and database-free, so CI sees the same cases on every run.  The
mutation tests total 4 files x 5 mutation kinds x 200 = 4,000 cases, the random-argument
tests 3 x 2,000.

``AHCC_FUZZ_IMPL`` picks the implementation: ``ahcc_native`` (default, the C++ engine),
``ahcc_native.reference`` (the NumPy reference; slow) or ``loader`` (only
``cascade_model.load_cascade``, no detection; for working on the loader).
``AHCC_FUZZ_REPORT=1`` (with ``-s``) prints how many mutants loaded and how many were rejected.
``AHCC_FUZZ_CASES=N`` runs N cases per mutation kind instead of 200 (most of a case's time is the
Python XML parser: 500 took about 165 of the suite's 1,140 worker-seconds of ``make test`` on 2026-12-21;
``AHCC_FUZZ_CASES=2000 .venv/bin/python -m pytest tests/test_fuzz_cascade.py -n 2`` is a longer sweep,
and ``make fuzz`` runs the coverage-guided ``cascade_xml`` target in every CI run). Neither the
sanitizer subset of CI (``make test-sanitize-ci``) nor the OpenCV 5 run (``make test-cv5``) runs the
mutation tests: ``make fuzz`` replays the coverage-guided ``cascade_xml``
inputs, which reach further, under the sanitizer, and this module imports no cv2 and feeds only the
engine, which imports none either.
"""

from __future__ import annotations

import functools
import importlib
import os
import re
import xml.parsers.expat
from pathlib import Path
from types import ModuleType
from typing import Any, List, Tuple

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ahcc_native._internal.errors import CascadeError
from support import cascade

IMPL_NAME = os.environ.get("AHCC_FUZZ_IMPL", "ahcc_native")

# small files only: parse time is what bounds the number of cases (3-13 ms each here)
FUZZ_FILES = [
    "lbpcascade_frontalface.xml",  # LBP, 52 KB
    "haarcascade_licence_plate_rus_16stages.xml",  # old haartraining layout, 48 KB
    "haarcascade_russian_plate_number.xml",  # new layout, tilted features, 75 KB
    "haarcascade_lefteye_2splits.xml",  # two-node trees, 195 KB
]
MUTATIONS = ["flip", "numbers", "delete", "duplicate", "truncate"]
CASES_PER_MUTATION = int(os.environ.get("AHCC_FUZZ_CASES", "200"))  # x 4 files x 5 mutations = 4,000
RANDOM_CASES = 2000  # per random-argument test

LOAD_ERRORS = (CascadeError, ValueError)  # FileNotFoundError cannot happen: the file is written
ARG_ERRORS = (TypeError, ValueError)

FUZZ_SETTINGS = settings(
    max_examples=CASES_PER_MUTATION,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
)


# ---------------------------------------------------------------------------------------------
# the implementation under test


def _impl_module() -> ModuleType:
    name = "ahcc_native" if IMPL_NAME == "loader" else IMPL_NAME
    mod = importlib.import_module(name)  # a missing module is an error, never a skip
    return mod


def _load(path: str) -> Any:
    if IMPL_NAME == "loader":
        from ahcc_native.engine.cascade_model import load_cascade

        return load_cascade(path)
    return _impl_module().CascadeClassifier(path)


@pytest.fixture(scope="module")
def impl() -> ModuleType:
    mod = _impl_module()
    if IMPL_NAME != "loader":
        for attr in ("CascadeClassifier", "integral", "group_rectangles"):
            assert hasattr(mod, attr), f"{IMPL_NAME} has no {attr}"
    return mod


@pytest.fixture(scope="module")
def scratch(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


# ---------------------------------------------------------------------------------------------
# file mutation helpers (byte level, against a cached original)


@functools.lru_cache(maxsize=None)
def source(name: str) -> bytes:
    return Path(cascade(name)).read_bytes()


@functools.lru_cache(maxsize=None)
def element_spans(name: str) -> List[Tuple[int, int]]:
    """Byte spans ``[start, end)`` of every element of the original file (ASCII files)."""
    data = source(name)
    spans: List[Tuple[int, int]] = []
    stack: List[int] = []
    p = xml.parsers.expat.ParserCreate()

    def start(tag: str, attrs: Any) -> None:
        stack.append(p.CurrentByteIndex)

    def end(tag: str) -> None:
        s = stack.pop()
        e = p.CurrentByteIndex
        # the end tag starts at e (the files write "</tag>" without spaces)
        close = b"</" + tag.encode() + b">"
        e = e + len(close) if data.startswith(close, e) else data.index(b">", e) + 1
        spans.append((s, e))

    p.StartElementHandler = start
    p.EndElementHandler = end
    p.Parse(data, True)
    spans.sort()
    return spans


_NUMBER = re.compile(rb"(?<=[\s>])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?=[\s<])")


@functools.lru_cache(maxsize=None)
def number_spans(name: str) -> List[Tuple[int, int]]:
    return [m.span() for m in _NUMBER.finditer(source(name))]


def flip_bytes(data: bytes, edits: List[Tuple[int, int]]) -> bytes:
    """XOR byte ``pos % len`` with ``x`` (1..255) for each ``(pos, x)``."""
    b = bytearray(data)
    for pos, x in edits:
        b[pos % len(b)] ^= x
    return bytes(b)


def replace_spans(data: bytes, spans: List[Tuple[int, int]], values: List[bytes]) -> bytes:
    """Replace non-overlapping spans with values (applied right to left)."""
    out = data
    for (s, e), v in sorted(zip(spans, values), key=lambda sv: sv[0][0], reverse=True):
        out = out[:s] + v + out[e:]
    return out


def delete_span(data: bytes, span: Tuple[int, int]) -> bytes:
    s, e = span
    return data[:s] + data[e:]


def duplicate_span(data: bytes, span: Tuple[int, int], times: int = 1) -> bytes:
    s, e = span
    return data[:e] + data[s:e] * times + data[e:]


# replacement numbers: small ints (indices, counts, children), 32-bit edges, huge values,
# any float (incl. NaN / inf / subnormal) and words that are not numbers at all
NUMBER_TOKENS = st.one_of(
    st.integers(-4, 4).map(str),
    st.integers(-(2**31) - 2, 2**32 + 2).map(str),
    st.integers(-(10**40), 10**40).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(allow_nan=False, allow_infinity=False, width=32).map(repr),
    st.sampled_from(
        [
            "nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e39", "-1e39", "3.4028236e38",
            "1e309", "-1e309", "1e-50", "2147483647", "2147483648", "-2147483649", "4294967295",
            "4294967296", "1025", "-1025", "1e400", "0x10", "1_0", "--1", "1e", ".", "abc", "",
            "1 2", "0.5", "-0", "-0.0", "1.5", "99999999999999999999",
        ]
    ),
).map(str.encode)


@st.composite
def mutations(draw: st.DrawFn, name: str, kind: str) -> Tuple[Any, ...]:
    """A small description of one mutation of ``name`` (readable when hypothesis reports it)."""
    n = len(source(name))
    if kind == "flip":
        return (kind, draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(1, 255)), min_size=1, max_size=8)))
    if kind == "numbers":
        m = len(number_spans(name))
        idx = draw(st.lists(st.integers(0, m - 1), min_size=1, max_size=6, unique=True))
        return (kind, list(zip(idx, draw(st.lists(NUMBER_TOKENS, min_size=len(idx), max_size=len(idx))))))
    if kind == "delete":
        return (kind, draw(st.integers(0, len(element_spans(name)) - 1)))
    if kind == "duplicate":
        return (kind, draw(st.integers(0, len(element_spans(name)) - 1)), draw(st.integers(1, 3)))
    if kind == "truncate":
        return (kind, draw(st.integers(0, n - 1)))
    raise AssertionError(kind)


def mutate(name: str, mutation: Tuple[Any, ...]) -> bytes:
    data = source(name)
    kind = mutation[0]
    if kind == "flip":
        return flip_bytes(data, mutation[1])
    if kind == "numbers":
        spans = number_spans(name)
        return replace_spans(data, [spans[i] for i, _ in mutation[1]], [v for _, v in mutation[1]])
    if kind == "delete":
        return delete_span(data, element_spans(name)[mutation[1]])
    if kind == "duplicate":
        return duplicate_span(data, element_spans(name)[mutation[1]], mutation[2])
    if kind == "truncate":
        return data[: mutation[1]]
    raise AssertionError(kind)


# ---------------------------------------------------------------------------------------------
# checks


def check_rects(rects: Any, shape: Tuple[int, ...]) -> None:
    assert isinstance(rects, np.ndarray), type(rects)
    assert rects.dtype == np.int32, rects.dtype
    assert rects.ndim == 2 and rects.shape[1] == 4, rects.shape
    H, W = shape[:2]
    if rects.size:
        x, y, w, h = rects.T.astype(np.int64)
        bad = (x < 0) | (y < 0) | (w <= 0) | (h <= 0) | (x + w > W) | (y + h > H)
        assert not bad.any(), f"rectangles outside the {W}x{H} image: {rects[bad][:5].tolist()}"


def random_image(seed: int, h: int, w: int, color: bool) -> np.ndarray:
    rng = np.random.default_rng(seed)
    shape = (h, w, 3) if color else (h, w)
    return rng.integers(0, 256, size=shape, dtype=np.uint8)


# ---------------------------------------------------------------------------------------------
# mutated cascade files


@pytest.mark.parametrize("kind", MUTATIONS)
@pytest.mark.parametrize("name", FUZZ_FILES)
def test_mutated_cascade(impl: ModuleType, scratch: Path, name: str, kind: str) -> None:
    path = scratch / f"{Path(name).stem}-{kind}.xml"
    outcome = {"loaded": 0, "rejected": 0}

    @FUZZ_SETTINGS
    @given(
        mutation=mutations(name, kind),
        size=st.tuples(st.integers(40, 64), st.integers(40, 64)),
        color=st.booleans(),
        seed=st.integers(0, 2**32 - 1),
        scale=st.sampled_from([1.1, 1.25, 1.5]),
    )
    def run(mutation: Tuple[Any, ...], size: Tuple[int, int], color: bool, seed: int, scale: float) -> None:
        path.write_bytes(mutate(name, mutation))
        try:
            clf = _load(str(path))
        except LOAD_ERRORS as e:
            outcome["rejected"] += 1
            if isinstance(e, CascadeError):
                assert str(path) in str(e), f"CascadeError does not name the file: {e}"
            return
        outcome["loaded"] += 1
        if IMPL_NAME == "loader":
            return
        w, h = clf.window_size
        assert isinstance(w, int) and isinstance(h, int) and 1 <= w <= 1024 and 1 <= h <= 1024
        assert clf.feature_type in ("HAAR", "LBP")
        assert clf.num_stages >= 1
        img = random_image(seed, size[0], size[1], color)
        rects = clf.detect_multi_scale(img, scale_factor=scale, min_neighbors=0)
        check_rects(rects, img.shape)

    run()
    if os.environ.get("AHCC_FUZZ_REPORT"):
        print(f"\n{name} {kind}: {outcome}")
    # the mutations must exercise both paths, or the test is not testing what it says
    if kind != "truncate":
        assert outcome["loaded"] > 0, outcome
    assert outcome["rejected"] > 0, outcome


# ---------------------------------------------------------------------------------------------
# random arguments

DTYPES = [np.uint8, np.int8, np.uint16, np.int16, np.int32, np.int64, np.float32, np.float64, np.bool_, np.complex64]


@st.composite
def arrays(draw: st.DrawFn, max_side: int = 48) -> np.ndarray:
    """Arrays of any small ndim / dtype, often a strided, reversed or Fortran-ordered view."""
    dtype = draw(st.sampled_from(DTYPES)) if draw(st.integers(0, 3)) == 0 else np.uint8
    ndim = draw(st.sampled_from([0, 1, 2, 2, 2, 3, 3, 3, 4]))
    shape = [draw(st.integers(0, max_side)) for _ in range(min(ndim, 2))]
    shape += [draw(st.sampled_from([0, 1, 2, 3, 3, 3, 4])) for _ in range(ndim - 2)]
    steps = [draw(st.sampled_from([1, 1, 2, 3, -1, -2])) for _ in shape]
    starts = [draw(st.integers(0, 2)) for _ in shape]
    seed = draw(st.integers(0, 2**31))
    base_shape = [n * abs(k) + o + 1 for n, k, o in zip(shape, steps, starts)]
    base = np.random.default_rng(seed).integers(0, 256, size=base_shape, dtype=np.int64).astype(dtype)
    index = tuple(slice(o, None, k) if k > 0 else slice(-1 - o, None, k) for k, o in zip(steps, starts))
    a = base[index][tuple(slice(0, n) for n in shape)] if ndim else base
    assert a.shape == tuple(shape)
    if ndim and draw(st.booleans()):
        a = np.asfortranarray(a)
    if draw(st.booleans()):
        a.flags.writeable = False
    return a


def _good_image(a: np.ndarray) -> bool:
    return (
        a.dtype == np.uint8
        and (a.ndim == 2 or (a.ndim == 3 and a.shape[2] == 3))
        and a.shape[0] > 0
        and a.shape[1] > 0
    )


FLOATS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(1.05, 3.0),
    st.sampled_from([1.0, 1.0 + 1e-12, 0.0, -1.1, float("nan"), float("inf")]),
)
INTS = st.one_of(st.integers(-3, 6), st.integers(-(2**40), 2**40))
SIZES = st.one_of(
    st.tuples(st.integers(-3, 80), st.integers(-3, 80)),
    st.tuples(INTS, INTS),
    st.sampled_from([(0, 0), (24, 24), (-1, 0), (0, -1), (2**31, 2**31)]),
)


@settings(FUZZ_SETTINGS, max_examples=RANDOM_CASES)
@given(
    img=arrays(),
    scale=FLOATS,
    neighbors=INTS,
    min_size=SIZES,
    max_size=SIZES,
    use_mask=st.integers(0, 3),
    threads=st.one_of(st.integers(-2, 4), st.sampled_from([64, 2**31 - 1, 2**31, 2**40])),
    name=st.sampled_from(["lbpcascade_frontalface.xml", "haarcascade_russian_plate_number.xml"]),
)
def test_random_detect_arguments(
    impl: ModuleType,
    img: np.ndarray,
    scale: float,
    neighbors: int,
    min_size: Tuple[int, int],
    max_size: Tuple[int, int],
    use_mask: int,
    threads: int,
    name: str,
) -> None:
    if IMPL_NAME == "loader":
        pytest.skip("needs an engine")
    clf = _classifier(impl.__name__, name)
    mask = None
    if use_mask == 1 and img.ndim >= 2:
        mask = np.ones(img.shape[:2], np.uint8)
    elif use_mask == 2 and img.ndim >= 2:
        mask = np.ones((img.shape[0] + 1, img.shape[1]), np.uint8)  # wrong shape
    elif use_mask == 3 and img.ndim >= 2:
        mask = np.ones(img.shape[:2], np.float32)  # wrong dtype
    good = (
        _good_image(img)
        and np.isfinite(scale)
        and scale > 1
        and neighbors >= 0
        and min(min_size) >= 0
        and min(max_size) >= 0
        and threads >= 1
        and use_mask in (0, 1)
        and max(max(min_size), max(max_size)) < 2**31
        and neighbors < 2**31
        and threads < 2**31
    )
    # keep valid calls cheap: scale factors near 1 on big images are many pyramid levels
    if good and scale < 1.05:
        scale = 1.05
    kw = dict(scale_factor=scale, min_neighbors=neighbors, min_size=min_size, max_size=max_size, mask=mask, num_threads=threads)
    try:
        rects = clf.detect_multi_scale(img, **kw)
    except ARG_ERRORS:
        if good:
            raise
        return
    # beyond the contract's list (e.g. a huge thread count) an implementation may accept
    check_rects(rects, img.shape)
    if _good_image(img):
        again = clf.detect_multi_scale(np.ascontiguousarray(img), **kw)
        np.testing.assert_array_equal(rects, again)


@functools.lru_cache(maxsize=None)
def _classifier(module: str, name: str) -> Any:
    return importlib.import_module(module).CascadeClassifier(cascade(name))


@settings(FUZZ_SETTINGS, max_examples=RANDOM_CASES)
@given(img=arrays(max_side=64))
def test_random_integral_arguments(impl: ModuleType, img: np.ndarray) -> None:
    if IMPL_NAME == "loader":
        pytest.skip("needs an engine")
    good = img.dtype == np.uint8 and img.ndim == 2 and img.size > 0
    try:
        out = impl.integral(img)
    except ARG_ERRORS:
        if good:
            raise
        return
    assert img.dtype == np.uint8 and img.ndim == 2, f"accepted {img.dtype} {img.shape}"
    s, sq, t = out
    H, W = img.shape
    assert s.dtype == np.int32 and s.shape == (H + 1, W + 1)
    assert sq.dtype == np.float64 and sq.shape == (H + 1, W + 1)
    assert t.dtype == np.int32 and t.shape == (H + 1, W + 1)
    if img.size:
        ref = img.astype(np.int64)
        np.testing.assert_array_equal(s[1:, 1:], ref.cumsum(0).cumsum(1))
        np.testing.assert_array_equal(sq[1:, 1:], (ref * ref).cumsum(0).cumsum(1).astype(np.float64))
        c = np.ascontiguousarray(img)
        for a, b in zip(out, impl.integral(c)):
            np.testing.assert_array_equal(a, b)


@st.composite
def rect_arrays(draw: st.DrawFn) -> Any:
    kind = draw(st.integers(0, 5))
    n = draw(st.integers(0, 40))
    seed = draw(st.integers(0, 2**31))
    rng = np.random.default_rng(seed)
    xy = rng.integers(0, 60, size=(n, 2))
    wh = rng.integers(1, 30, size=(n, 2))
    base = np.concatenate([xy, wh], axis=1)
    # clusters: repeat rectangles with jitter so that grouping has something to merge
    if n and draw(st.booleans()):
        base = np.repeat(base[: max(1, n // 4)], 4, axis=0) + rng.integers(-2, 3, size=(max(1, n // 4) * 4, 4))
    if kind == 0:
        return base.astype(np.int32)
    if kind == 1:
        return base.astype(draw(st.sampled_from(DTYPES)))
    if kind == 2:
        return base.astype(np.int32).reshape(-1)  # wrong ndim
    if kind == 3:
        return np.ascontiguousarray(base[:, :3]).astype(np.int32)  # wrong width
    if kind == 4:
        big = np.zeros((base.shape[0] * 2, 8), np.int32)
        big[::2, ::2] = base
        return big[::2, ::2]  # strided view
    return draw(st.sampled_from([None, [], [[1, 2, 3, 4]], "abc", np.zeros((0, 4), np.int32), np.zeros((3, 4, 1), np.int32)]))


@settings(FUZZ_SETTINGS, max_examples=RANDOM_CASES)
@given(rects=rect_arrays(), neighbors=INTS, eps=FLOATS)
def test_random_group_rectangles_arguments(impl: ModuleType, rects: Any, neighbors: int, eps: float) -> None:
    if IMPL_NAME == "loader":
        pytest.skip("needs an engine")
    good = (
        isinstance(rects, np.ndarray)
        and rects.dtype == np.int32
        and rects.ndim == 2
        and rects.shape[1] == 4
        and 0 <= neighbors < 2**31
        and np.isfinite(eps)
        and 0 < eps < 1e6
    )
    try:
        out = impl.group_rectangles(rects, neighbors, eps)
    except ARG_ERRORS:
        if good:
            raise
        return
    assert isinstance(out, np.ndarray) and out.dtype == np.int32 and out.ndim == 2 and out.shape[1] == 4
    if good:
        assert out.shape[0] <= rects.shape[0]
        again = impl.group_rectangles(np.ascontiguousarray(rects), neighbors, eps)
        np.testing.assert_array_equal(out, again)
