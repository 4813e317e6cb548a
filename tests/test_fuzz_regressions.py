"""Every input that ever crashed a fuzz target (fuzz/), replayed, plus the same bugs as readable cases.

``fuzz/regressions/<target>/`` holds the raw inputs (libFuzzer's crash files, renamed for what they
hit); each is run through that target's ``check`` (the harness itself, without atheris), which raises
on anything but a documented refusal. The readable tests below pin what each fix promises.

Found so far (all by ``fuzz_datasets.py``, all fixed in ``ahcc_native.data.datasets``):

* a bg/info line, or a VOC ``<filename>``, naming a path longer than the system allows raised
  ``OSError: File name too long`` from ``Path.is_file``; now the image is reported missing
  (``FileNotFoundError`` naming the file and line);
* an info line with a box value beyond int32 raised ``OverflowError`` from NumPy; YOLO values far
  outside the normalised range and VOC values beyond int32 did the same: now ``ValueError`` naming
  the file and line / object.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path
from types import ModuleType
from typing import List, Tuple

import pytest

from ahcc_native.data import datasets

FUZZ = Path(__file__).resolve().parents[1] / "fuzz"


def _target(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"fuzz_{name}", FUZZ / f"fuzz_{name}.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


def _cases() -> List[Tuple[str, Path]]:
    out = []
    for d in sorted((FUZZ / "regressions").iterdir()):
        for f in sorted(d.iterdir()):
            out.append((d.name, f))
    assert out, "fuzz/regressions/ holds the inputs that crashed a target"
    return out


@pytest.mark.parametrize("target, path", _cases(), ids=lambda v: v.name if isinstance(v, Path) else v)
def test_crash_input_replays_cleanly(target: str, path: Path) -> None:
    if target == "image_api":
        pytest.importorskip("atheris", reason="the image_api harness decodes its input with atheris")
    _target(target).check(path.read_bytes())


def test_seed_corpora_run_cleanly() -> None:
    # the harnesses themselves: every seed goes through its target's check without a report
    for name in ("cascade_xml", "vec", "datasets", "plan"):
        check = _target(name).check
        seeds = sorted((FUZZ / "corpus" / name).iterdir())
        assert seeds, name
        for f in seeds:
            check(f.read_bytes())


def test_too_long_image_name_is_reported_missing(tmp_path: Path) -> None:
    bg = tmp_path / "bg.txt"
    bg.write_text("x" * 300 + ".jpg\n")
    with pytest.raises(FileNotFoundError, match=r"bg\.txt:1: image .* does not exist"):
        datasets.read_bg(bg)
    info = tmp_path / "info.txt"
    info.write_text("y" * 300 + ".jpg 1 0 0 4 4\n")
    with pytest.raises(FileNotFoundError, match=r"info\.txt:1"):
        datasets.read_info(info)
    (tmp_path / "a.xml").write_text(f"<annotation><filename>{'z' * 300}.jpg</filename></annotation>")
    with pytest.raises(FileNotFoundError, match=r"a\.xml: image"):
        datasets.read_voc(tmp_path / "a.xml")


def test_box_values_beyond_int32_are_value_errors(tmp_path: Path) -> None:
    import cv2
    import numpy as np

    cv2.imwrite(str(tmp_path / "a.png"), np.zeros((8, 8, 3), np.uint8))
    info = tmp_path / "info.txt"
    info.write_text("a.png 1 8 4 31111111111111111111111111111111112 32\n")
    with pytest.raises(ValueError, match=r"info\.txt:1: box values must fit in int32"):
        datasets.read_info(info)
    (tmp_path / "images").mkdir()
    (tmp_path / "labels").mkdir()
    cv2.imwrite(str(tmp_path / "images" / "a.png"), np.zeros((8, 8, 3), np.uint8))
    for line in ("0 0.5 0.5 1e300 0.2", "0 1e20 0.5 0.1 0.1"):
        (tmp_path / "labels" / "a.txt").write_text(line + "\n")
        with pytest.raises(ValueError, match=r"a\.txt:1: cx cy w h must be normalised"):
            datasets.read_yolo(tmp_path)
    for v in ("1e400", "99999999999", "nan"):
        (tmp_path / "b.xml").write_text(f"<annotation><filename>a.png</filename><object><name>ball</name><bndbox>"
                                        f"<xmin>1</xmin><ymin>1</ymin><xmax>{v}</xmax><ymax>4</ymax></bndbox></object>"
                                        "</annotation>")
        with pytest.raises(ValueError, match=r"object\[0\]/bndbox must hold numeric"):
            datasets.read_voc(tmp_path / "b.xml")


def test_resize_upscale_to_a_row_narrower_than_8() -> None:
    # fuzz_image_api crash1: resize_linear_exact((8, 4) -> (5, 255)) read block 0 of a 5-wide row,
    # which has no whole block of eight (AVX2 path): a null-pointer read
    import cv2
    import numpy as np

    import ahcc_native as an

    rng = np.random.default_rng(1)
    for sw in (1, 2, 3, 4, 7, 9):
        g = rng.integers(0, 256, (6, sw), dtype=np.uint8)
        for dw in range(1, 20):
            for dh in (1, 5, 255):
                np.testing.assert_array_equal(an.resize_linear_exact(g, (dw, dh)),
                                              cv2.resize(g, (dw, dh), interpolation=cv2.INTER_LINEAR_EXACT),
                                              err_msg=f"{g.shape} -> {(dw, dh)}")


@pytest.mark.parametrize("impl", ["ahcc_native", "ahcc_native.reference"])
def test_resize_to_more_than_int32_pixels_is_refused(impl: str) -> None:
    # fuzz_image_api crash2: dsize (65, 2**31 - 1) asked NumPy for 130 GiB (MemoryError, or an
    # out-of-memory kill where memory is overcommitted); now refused like OpenCV (int area)
    import numpy as np

    mod = importlib.import_module(impl)
    g = np.zeros((8, 4), np.uint8)
    for size in ((65, 2**31 - 1), (2**16, 2**16), (2**31 - 1, 2)):
        with pytest.raises(ValueError, match=r"dsize must have at most 2\*\*31 - 1 pixels"):
            mod.resize_linear_exact(g, size)


def test_grouping_rectangles_near_the_int32_limits() -> None:
    # fuzz_image_api crash3 (UBSan): group_rectangles summed two heights of 2**31 - 1 in int (OpenCV's
    # arithmetic; signed overflow). Sums and differences are now 64-bit and the averages saturate to
    # int32, natively as in the NumPy reference; rectangles whose sums fit in int32 group as before.
    import importlib

    import numpy as np

    import ahcc_native as an
    from ahcc_native import reference as ref
    from ahcc_native.engine import kernels

    rg = importlib.import_module("ahcc_native.reference.group_rectangles")
    top = 2**31 - 1
    cases = [
        [[0, 0, 101, top], [0, 0, 102, top]],                    # the crash: 101 + (2**31 - 1)
        [[top - 5, 0, 10, 10], [top - 6, 0, 10, 10], [top - 5, 1, 10, 10]],  # x + w past int32
        [[-2**31, -2**31, top, top], [-2**31 + 1, -2**31, top, top]],
        [[top, top, top, top]] * 3,                               # an average float rounds past 2**31
        [[5, 5, 20, 20], [6, 5, 20, 20], [5, 6, 21, 20], [200, 200, 30, 30]],
    ]
    want = {0: [[0, 0, 102, top]], 3: [[top, top, top, top]], 4: [[5, 5, 20, 20]]}
    for k, rects in enumerate(cases):
        for mn in (1, 2):
            got = an.group_rectangles(rects, mn, 0.2)
            np.testing.assert_array_equal(got, ref.group_rectangles(rects, mn, 0.2), err_msg=f"case {k}")
            if k in want and mn == 1:
                assert got.tolist() == want[k], k
            g, c = kernels.group_greedy(rects, mn - 1, 0.2)
            rg_g, rg_c = rg.group_greedy(np.asarray(rects, np.int64), mn - 1, 0.2)
            np.testing.assert_array_equal(g, rg_g)
            np.testing.assert_array_equal(c, rg_c)
    # an eps so large that every rectangle is similar: one class, natively and in the reference
    assert an.group_rectangles([[0, 0, 10, 10]] * 3, 1, 1e308).tolist() == [[0, 0, 10, 10]]
    assert ref.group_rectangles([[0, 0, 10, 10]] * 3, 1, 1e308).tolist() == [[0, 0, 10, 10]]
