"""Bad input to the cascade engine: every line of the error contract, for both implementations.

Contract (DESIGN.md, Contracts): wrong dtype -> ``TypeError``; wrong ndim / shape, empty image
and bad parameters -> ``ValueError`` naming the argument; a missing file -> ``FileNotFoundError``;
a malformed model file -> ``ahcc_native.CascadeError`` (a ``ValueError``) naming the file and the
element.  Strided views and read-only arrays work and give what a contiguous copy gives.

Malformed files are real OpenCV cascades edited in ``tmp_path``: one per layout (LBP, old
haartraining HAAR, new HAAR with tilted features, HAAR two-node trees).  File-level tests also
run against ``cascade_model.load_cascade`` directly, so a failure shows whether the loader or a
wrapper is at fault.
"""

from __future__ import annotations

import importlib
import re
from pathlib import Path
from types import ModuleType
from typing import Any, Callable, Iterator, List, Tuple

import cv2
import numpy as np
import pytest

from ahcc_native._internal.errors import CascadeError
from support import HAS_CV2_CASCADE, cascade

IMPLS = ["ahcc_native", "ahcc_native.reference"]

LBP = "lbpcascade_frontalface.xml"  # 24x24, 20 stages, 136 features
OLD = "haarcascade_licence_plate_rus_16stages.xml"  # old layout, 64x16, 16 stages
TILTED = "haarcascade_russian_plate_number.xml"  # 60x20, 20 stages, 208 features, tilted ones
TREES = "haarcascade_lefteye_2splits.xml"  # 20x20, 20 stages, two-node trees


def _import(name: str) -> ModuleType:
    # imported here, not at module level: a missing module fails each test loudly, never skips
    mod = importlib.import_module(name)
    for attr in ("CascadeClassifier", "integral", "group_rectangles"):
        assert hasattr(mod, attr), f"{name} has no {attr}"
    return mod


@pytest.fixture(params=IMPLS)
def impl(request: pytest.FixtureRequest) -> ModuleType:
    return _import(request.param)


@pytest.fixture
def load() -> Callable[[Any], Any]:
    """The one cascade loader; both classifiers open files through it (test_classifiers_use_the_loader)."""
    from ahcc_native.engine.cascade_model import load_cascade

    return load_cascade


def test_classifiers_use_the_loader(impl: ModuleType, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Each classifier opens its file with ``cascade_model.load_cascade`` and passes its errors on
    unchanged, so the error tests below run the loader once instead of once per classifier."""
    import ahcc_native.engine.cascade_model as cm

    calls: List[Any] = []
    real = cm.load_cascade

    def spy(path: Any) -> Any:
        calls.append(path)
        return real(path)

    where = {"ahcc_native": "ahcc_native.engine.cascade", "ahcc_native.reference": "ahcc_native.reference.cascade"}
    module = importlib.import_module(where[impl.__name__])
    monkeypatch.setattr(module, "load_cascade", spy)
    impl.CascadeClassifier(cascade(LBP))
    assert calls == [cascade(LBP)]
    bad = tmp_path / "bad.xml"
    bad.write_text("<opencv_storage><cascade><stageType>BOOST</stageType></cascade></opencv_storage>")
    with pytest.raises(CascadeError) as theirs:
        impl.CascadeClassifier(bad)
    with pytest.raises(CascadeError) as mine:
        real(bad)
    assert str(theirs.value) == str(mine.value) and len(calls) == 2


# ---------------------------------------------------------------------------------------------
# editing real files


def src(name: str) -> str:
    return Path(cascade(name)).read_text(encoding="ascii")


def spans(text: str, tag: str) -> List[Tuple[int, int]]:
    """Spans of the text of every ``<tag>text</tag>`` (tags that do not nest)."""
    return [m.span(1) for m in re.finditer(rf"<{tag}>([^<]*)</{tag}>", text)]


def set_text(text: str, tag: str, n: int, new: str) -> str:
    """Replace the text of the ``n``-th ``<tag>`` element."""
    s, e = spans(text, tag)[n]
    return text[:s] + new + text[e:]


def get_text(text: str, tag: str, n: int) -> str:
    s, e = spans(text, tag)[n]
    return text[s:e]


def set_number(text: str, tag: str, n: int, k: int, new: str) -> str:
    """Replace the ``k``-th number inside the ``n``-th ``<tag>``."""
    toks = get_text(text, tag, n).split()
    toks[k] = new
    return set_text(text, tag, n, " ".join(toks))


def first_rect(text: str, n: int) -> Tuple[int, int]:
    """Span of the first ``x y w h weight`` of the ``n``-th ``<rects>``."""
    m = list(re.finditer(r"<rects>\s*<_>([^<]*)</_>", text))[n]
    return m.span(1)


def set_first_rect(text: str, n: int, new: str) -> str:
    s, e = first_rect(text, n)
    return text[:s] + new + text[e:]


def cut_before(text: str, needle: str, n: int) -> str:
    """The text up to the ``n``-th occurrence of ``needle``, then closing tags for what is open."""
    pos = [m.start() for m in re.finditer(re.escape(needle), text)][n]
    head = text[:pos]
    stack: List[str] = []
    for m in re.finditer(r"<(/?)([A-Za-z_][\w.-]*)[^>]*?(/?)>", head):
        if head[m.start() + 1] in "?!":
            continue
        close, tag, empty = m.groups()
        if empty:
            continue
        if close:
            assert stack.pop() == tag
        else:
            stack.append(tag)
    return head + "".join(f"</{t}>" for t in reversed(stack))


def write(tmp_path: Path, text: "str | bytes", name: str = "edited.xml") -> Path:
    p = tmp_path / name
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text, encoding="ascii")
    return p


def at(path: Path, element: str, what: str = "") -> str:
    """``match=`` pattern for ``"<path>: <element>: what"`` (``what`` is a regular expression)."""
    return re.escape(f"{path}: <{element}>") + (f": .*{what}" if what else "")


def raises_cascade(load: Callable[[Any], Any], path: Path, pattern: str) -> CascadeError:
    with pytest.raises(CascadeError, match=pattern) as info:
        load(path)
    assert isinstance(info.value, ValueError)
    assert str(path) in str(info.value)
    return info.value


def feature_index_of_first_tilted(text: str) -> int:
    pos = text.index("<tilted>1</tilted>")
    return text[:pos].count("<rects>") - 1


# ---------------------------------------------------------------------------------------------
# the path argument


def test_missing_file(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = tmp_path / "no_such_cascade.xml"
    with pytest.raises(FileNotFoundError, match=re.escape(str(p))):
        load(p)
    with pytest.raises(FileNotFoundError, match=re.escape(str(p))):
        load(str(p))


@pytest.mark.parametrize("bad", [None, 42, 1.5, ["a.xml"], object()], ids=lambda v: type(v).__name__ if type(v) is object else repr(v))
def test_path_of_wrong_type(load: Callable[[Any], Any], bad: Any) -> None:
    with pytest.raises(TypeError, match="path"):
        load(bad)


def test_directory_as_path(load: Callable[[Any], Any], tmp_path: Path) -> None:
    d = tmp_path / "a_directory.xml"
    d.mkdir()
    raises_cascade(load, d, re.escape(str(d)) + ".*not a regular file")


def test_str_and_pathlib_path_accepted(load: Callable[[Any], Any]) -> None:
    p = cascade(LBP)
    for arg in (p, Path(p)):
        m = load(arg)
        assert tuple(m.window_size) == (24, 24)


# ---------------------------------------------------------------------------------------------
# not XML, not a cascade


def test_empty_file(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, b"")
    raises_cascade(load, p, re.escape(str(p)) + r": line 1, column 0: malformed XML")


@pytest.mark.parametrize(
    "blob",
    [
        b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00\x10",
        bytes(np.random.default_rng(7).integers(0, 256, 4096, dtype=np.uint8)),
        b"\x00" * 100,
        b"\xff\xfe<\x00o\x00p\x00",  # a UTF-16 byte order mark then half a tag
        "<?xml version='1.0'?><opencv_storage>\u00e9\u20ac</opencv_storage>".encode("latin-1", "replace"),
    ],
    ids=["png", "random", "zeros", "utf16-half", "latin1"],
)
def test_binary_garbage(load: Callable[[Any], Any], tmp_path: Path, blob: bytes) -> None:
    p = write(tmp_path, blob)
    raises_cascade(load, p, re.escape(str(p)))


def test_unknown_encoding(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(LBP).replace('<?xml version="1.0"?>', '<?xml version="1.0" encoding="no-such-codec"?>', 1)
    p = write(tmp_path, text)
    raises_cascade(load, p, re.escape(str(p)) + ".*(encoding|codec)")


def test_entity_expansion_bomb(load: Callable[[Any], Any], tmp_path: Path) -> None:
    lol = '<!ENTITY a0 "lollollollollollollollollollol">' + "".join(
        f'<!ENTITY a{i} "{("&a" + str(i - 1) + ";") * 10}">' for i in range(1, 10)
    )
    text = f'<?xml version="1.0"?><!DOCTYPE opencv_storage [{lol}]><opencv_storage><cascade>' \
        "<stageType>&a9;</stageType></cascade></opencv_storage>"
    p = write(tmp_path, text)
    raises_cascade(load, p, re.escape(str(p)))


def test_wrong_root_element(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(LBP).replace("<opencv_storage>", "<storage>").replace("</opencv_storage>", "</storage>")
    p = write(tmp_path, text)
    raises_cascade(load, p, at(p, "storage", "opencv_storage"))


def test_empty_storage(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, '<?xml version="1.0"?>\n<opencv_storage>\n</opencv_storage>\n')
    raises_cascade(load, p, at(p, "opencv_storage", "empty"))


def test_unclosed_storage(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(LBP).replace("</opencv_storage>", "")
    p = write(tmp_path, text)
    raises_cascade(load, p, re.escape(str(p)) + r": line \d+, column \d+: malformed XML")


# ---------------------------------------------------------------------------------------------
# truncation


@pytest.mark.parametrize("name", [LBP, OLD, TILTED, TREES])
@pytest.mark.parametrize("fraction", [0.001, 0.1, 0.5, 0.9, 0.999])
def test_truncated_bytes(load: Callable[[Any], Any], tmp_path: Path, name: str, fraction: float) -> None:
    data = Path(cascade(name)).read_bytes()
    p = write(tmp_path, data[: int(len(data) * fraction)])
    raises_cascade(load, p, re.escape(str(p)) + r": line \d+, column \d+: malformed XML")


# cut at an element boundary and close what is open: well-formed XML that lacks data
TRUNCATED_WELLFORMED = [
    (LBP, "<stages>", 0, "cascade/stages", "missing element"),
    (LBP, "<features>", 0, "cascade/features", "missing element"),
    # stageNum is checked before the stages are read
    (LBP, "<leafValues>", 4, "cascade/stageNum", "says 20 stages but <stages> holds 2"),
    (LBP, "<stageThreshold>", 3, "cascade/stageNum", "says 20 stages but <stages> holds 4"),
    (LBP, "<!-- stage 5 -->", 0, "cascade/stageNum", "says 20 stages but <stages> holds 5"),
    (TREES, "<internalNodes>", 7, "cascade/stageNum", "says 20 stages but <stages> holds 2"),
    (LBP, "<rect>", 100, "cascade/features/_[100]/rect", "missing element"),
    (LBP, "<_>\n      <rect>", 100, "features", "uses feature 1\\d\\d, but the file defines 100 features"),
    (TILTED, "<rects>", 150, "cascade/features/_[150]/rects", "missing element"),
    (TILTED, "<_>\n      <rects>", 150, "features", "but the file defines 150 features"),
    # the old layout writes a stage's threshold after its trees
    (OLD, "<right_val>", 2, "haarcascade_pltzzz64x16_16STG/stages/_[0]/stage_threshold", "missing element"),
    (OLD, "<stage_threshold>", 3, "haarcascade_pltzzz64x16_16STG/stages/_[3]/stage_threshold", "missing element"),
]


@pytest.mark.parametrize("name,needle,n,element,what", TRUNCATED_WELLFORMED, ids=lambda v: str(v)[:40])
def test_truncated_wellformed(
    load: Callable[[Any], Any], tmp_path: Path, name: str, needle: str, n: int, element: str, what: str
) -> None:
    p = write(tmp_path, cut_before(src(name), needle, n))
    raises_cascade(load, p, at(p, element, what))


DELETED_ELEMENTS = [
    (LBP, "leafValues", 4, "cascade/stages/_[1]/weakClassifiers/_[1]/leafValues", "missing element"),
    (LBP, "internalNodes", 0, "cascade/stages/_[0]/weakClassifiers/_[0]/internalNodes", "missing element"),
    (LBP, "stageThreshold", 19, "cascade/stages/_[19]/stageThreshold", "missing element"),
    (LBP, "featureType", 0, "cascade/featureType", "missing element"),
    (LBP, "width", 0, "cascade/width", "missing element"),
    (LBP, "maxCatCount", 0, "cascade/featureParams/maxCatCount", "missing element"),
    (LBP, "rect", 135, "cascade/features/_[135]/rect", "missing element"),
    (TREES, "leafValues", 30, "cascade/stages/_[4]/weakClassifiers/_[1]/leafValues", "missing element"),
    (OLD, "threshold", 5, "haarcascade_pltzzz64x16_16STG/stages/_[1]/trees/_[1]/_[0]/threshold", "missing"),
    (OLD, "size", 0, "haarcascade_pltzzz64x16_16STG/size", "missing"),
]


@pytest.mark.parametrize("name,tag,n,element,what", DELETED_ELEMENTS, ids=[f"{d[0][:12]}-{d[1]}{d[2]}" for d in DELETED_ELEMENTS])
def test_deleted_element(
    load: Callable[[Any], Any], tmp_path: Path, name: str, tag: str, n: int, element: str, what: str
) -> None:
    text = src(name)
    s, e = spans(text, tag)[n]
    text = text[: s - len(f"<{tag}>")] + text[e + len(f"</{tag}>") :]
    p = write(tmp_path, text)
    raises_cascade(load, p, at(p, element, what))


def test_stages_cut_to_nothing(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(LBP)
    s, e = text.index("<stages>") + len("<stages>"), text.index("</stages>")
    text = text[:s] + text[e:]
    p = write(tmp_path, text)
    raises_cascade(load, p, at(p, "cascade/stages", "no stages"))


# ---------------------------------------------------------------------------------------------
# rectangles outside the window


def test_rect_outside_window(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, set_first_rect(src(TILTED), 0, "55 0 10 6 -1."))  # 60x20 window
    raises_cascade(load, p, at(p, "cascade/features/_[0]/rects/_[0]", "rectangle 55 0 10 6 .*60x20 window"))


@pytest.mark.parametrize("rect", ["-1 0 4 4 -1.", "0 -1 4 4 -1.", "0 0 -4 4 -1.", "0 0 4 21 -1.", "0 0 61 1 -1."])
def test_rect_outside_window_each_side(load: Callable[[Any], Any], tmp_path: Path, rect: str) -> None:
    p = write(tmp_path, set_first_rect(src(TILTED), 3, rect))
    raises_cascade(load, p, at(p, "cascade/features/_[3]/rects/_[0]", "does not lie inside"))


def test_second_rect_outside_window(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(TREES)  # 20x20
    m = list(re.finditer(r"<rects>\s*<_>[^<]*</_>\s*<_>([^<]*)</_>", text))[5]
    text = text[: m.start(1)] + "10 10 11 5 2." + text[m.end(1) :]
    p = write(tmp_path, text)
    raises_cascade(load, p, at(p, "cascade/features/_[5]/rects/_[1]", "10 10 11 5 .*20x20"))


def test_tilted_rect_outside_window(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(TILTED)
    fi = feature_index_of_first_tilted(text)
    # a tilted rectangle reaches x - h to the left: x=1, h=2 leaves the window, though x >= 0
    p = write(tmp_path, set_first_rect(text, fi, "1 0 2 2 -1."))
    raises_cascade(load, p, at(p, f"cascade/features/_[{fi}]/rects/_[0]", "tilted rectangle 1 0 2 2"))


def test_tilted_rect_outside_window_bottom(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(TILTED)
    fi = feature_index_of_first_tilted(text)
    # reaches y + w + h = 21 > 20 at the bottom
    p = write(tmp_path, set_first_rect(text, fi, "10 1 10 10 -1."))
    raises_cascade(load, p, at(p, f"cascade/features/_[{fi}]/rects/_[0]", "tilted rectangle"))


def test_lbp_cell_grid_outside_window(load: Callable[[Any], Any], tmp_path: Path) -> None:
    # an LBP feature is 3x3 cells: x=20, w=3 spans 20..29 of the 24-wide window
    p = write(tmp_path, set_text(src(LBP), "rect", 0, "20 0 3 5"))
    raises_cascade(load, p, at(p, "cascade/features/_[0]/rect", "24x24 window"))


@pytest.mark.parametrize("rect", ["0 0 0 5", "0 0 3 -1", "0 0 3", "0 0 3 5 1"])
def test_lbp_bad_cell(load: Callable[[Any], Any], tmp_path: Path, rect: str) -> None:
    p = write(tmp_path, set_text(src(LBP), "rect", 7, rect))
    raises_cascade(load, p, at(p, "cascade/features/_[7]/rect"))


def test_old_format_rect_outside_window(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, set_first_rect(src(OLD), 0, "60 2 8 6 -1."))  # 64x16 window
    raises_cascade(
        load, p, at(p, "haarcascade_pltzzz64x16_16STG/stages/_[0]/trees/_[0]/_[0]/feature/rects/_[0]", "64x16")
    )


def test_rect_with_four_numbers(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, set_first_rect(src(TILTED), 2, "0 0 4 4"))
    raises_cascade(load, p, at(p, "cascade/features/_[2]/rects/_[0]", "expected x y w h weight"))


def test_four_rects_in_a_feature(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(TILTED)
    s, e = first_rect(text, 0)
    have = text[s : text.index("</rects>", s)].count("</_>")
    extra = "</_><_>0 0 1 1 1." * (4 - have)
    p = write(tmp_path, text[:e] + extra + text[e:])
    raises_cascade(load, p, at(p, "cascade/features/_[0]/rects", "1 to 3 rectangles, got 4"))


def test_tilted_flag_not_boolean(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, set_text(src(TILTED), "tilted", 0, "2"))
    raises_cascade(load, p, at(p, "cascade/features/_[0]/tilted", "outside \\[0, 1\\]"))


# ---------------------------------------------------------------------------------------------
# counts


def test_stage_num_too_large(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, set_text(src(LBP), "stageNum", 0, "21"))
    raises_cascade(load, p, at(p, "cascade/stageNum", "says 21 stages but <stages> holds 20"))


def test_stage_num_too_small(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, set_text(src(TREES), "stageNum", 0, "3"))
    raises_cascade(load, p, at(p, "cascade/stageNum", "says 3 stages"))


@pytest.mark.parametrize("value", ["1000000000", "-1", "0", "1e30", "99999999999999999999999"])
def test_stage_num_absurd(load: Callable[[Any], Any], tmp_path: Path, value: str) -> None:
    p = write(tmp_path, set_text(src(LBP), "stageNum", 0, value))
    raises_cascade(load, p, at(p, "cascade/stageNum", "outside"))


def test_max_weak_count_mismatch(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(LBP)
    assert get_text(text, "maxWeakCount", 1).strip() == "3"  # index 0 is stageParams
    p = write(tmp_path, set_text(text, "maxWeakCount", 1, "4"))
    raises_cascade(load, p, at(p, "cascade/stages/_[0]/maxWeakCount", "says 4 weak classifiers but the stage holds 3"))


@pytest.mark.parametrize("value", ["2147483648", "-3", "0", "1e12"])
def test_max_weak_count_absurd(load: Callable[[Any], Any], tmp_path: Path, value: str) -> None:
    p = write(tmp_path, set_text(src(TILTED), "maxWeakCount", 3, value))
    raises_cascade(load, p, at(p, "cascade/stages/_[2]/maxWeakCount", "outside"))


@pytest.mark.parametrize("tag,value", [("width", "100000"), ("height", "0"), ("width", "-24"), ("height", "1e9")])
def test_window_size_absurd(load: Callable[[Any], Any], tmp_path: Path, tag: str, value: str) -> None:
    p = write(tmp_path, set_text(src(LBP), tag, 0, value))
    raises_cascade(load, p, at(p, f"cascade/{tag}", "outside \\[1, 1024\\]"))


@pytest.mark.parametrize("value", ["64 100000", "0 16", "64", "64 16 3"])
def test_old_format_size_absurd(load: Callable[[Any], Any], tmp_path: Path, value: str) -> None:
    p = write(tmp_path, set_text(src(OLD), "size", 0, value))
    raises_cascade(load, p, at(p, "haarcascade_pltzzz64x16_16STG/size"))


def test_window_smaller_than_a_feature(load: Callable[[Any], Any], tmp_path: Path) -> None:
    # shrinking the window makes existing rectangles fall outside it
    p = write(tmp_path, set_text(src(TILTED), "width", 0, "10"))
    raises_cascade(load, p, at(p, "cascade/features/_[1]/rects/_[0]", "rectangle 0 0 12 16 .*10x20 window"))


def test_empty_weak_classifiers(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(LBP)
    s = text.index("<weakClassifiers>") + len("<weakClassifiers>")
    e = text.index("</weakClassifiers>")
    text = text[:s] + text[e:]
    text = set_text(text, "maxWeakCount", 1, "1")
    p = write(tmp_path, text)
    raises_cascade(load, p, at(p, "cascade/stages/_[0]/weakClassifiers", "at least one"))


# ---------------------------------------------------------------------------------------------
# trees: leaves, feature indices, children


def test_leaf_values_too_few(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(LBP)
    # stage 0 has 3 weak classifiers, so the 5th <leafValues> is stage 1's second
    leaves = get_text(text, "leafValues", 4).split()
    p = write(tmp_path, set_text(text, "leafValues", 4, leaves[0]))
    raises_cascade(load, p, at(p, "cascade/stages/_[1]/weakClassifiers/_[1]", "need 2 leaf values, got 1"))


@pytest.mark.parametrize("count", [0, 2, 4])
def test_tree_leaf_count_wrong(load: Callable[[Any], Any], tmp_path: Path, count: int) -> None:
    text = src(TREES)
    p = write(tmp_path, set_text(text, "leafValues", 0, " ".join(["0.5"] * count)))
    raises_cascade(load, p, at(p, "cascade/stages/_[0]/weakClassifiers/_[0]", f"need 3 leaf values, got {count}"))


def test_internal_nodes_not_whole(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(TREES)
    toks = get_text(text, "internalNodes", 0).split()
    p = write(tmp_path, set_text(text, "internalNodes", 0, " ".join(toks[:-1])))
    raises_cascade(load, p, at(p, "cascade/stages/_[0]/weakClassifiers/_[0]/internalNodes", "4-number nodes"))


def test_lbp_internal_nodes_not_whole(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(LBP)
    toks = get_text(text, "internalNodes", 2).split()
    p = write(tmp_path, set_text(text, "internalNodes", 2, " ".join(toks + ["7"])))
    raises_cascade(load, p, at(p, "cascade/stages/_[0]/weakClassifiers/_[2]/internalNodes", "11-number nodes"))


@pytest.mark.parametrize("name,nfeat", [(LBP, 136), (TILTED, 208), (TREES, 732)])
@pytest.mark.parametrize("which", ["count", "huge", "negative"])
def test_feature_index_out_of_range(load: Callable[[Any], Any], tmp_path: Path, name: str, nfeat: int, which: str) -> None:
    value = {"count": str(nfeat), "huge": "2147483647", "negative": "-1"}[which]
    p = write(tmp_path, set_number(src(name), "internalNodes", 3, 2, value))
    raises_cascade(load, p, at(p, "features", f"uses feature {value}, but the file defines {nfeat} features"))


def test_feature_index_beyond_int32(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, set_number(src(LBP), "internalNodes", 0, 2, "4294967296"))
    raises_cascade(load, p, at(p, "cascade/stages/_[0]/weakClassifiers/_[0]/internalNodes", "outside"))


def test_feature_index_not_integer(load: Callable[[Any], Any], tmp_path: Path) -> None:
    p = write(tmp_path, set_number(src(TILTED), "internalNodes", 0, 2, "3.5"))
    raises_cascade(load, p, at(p, "cascade/stages/_[0]/weakClassifiers/_[0]/internalNodes", "integer"))


def _tree_nodes(text: str, n: int, nodes: str) -> str:
    """Replace the n-th two-node tree of TREES with the given internalNodes (leaves adjusted)."""
    count = len(nodes.split()) // 4
    text = set_text(text, "internalNodes", n, nodes)
    return set_text(text, "leafValues", n, " ".join(["0.25"] * (count + 1)))


# node 0: feature 0, node 1: feature 1; children > 0 are nodes, <= 0 are leaves
TREE_EDITS = [
    ("0 1 0 0.1 -1 1 1 0.1", "node 1: right child 1 must be a later node"),  # self loop
    ("0 1 0 0.1 1 -2 1 0.1", "node 1: left child 1 must be a later node"),  # self loop, left side
    ("0 1 0 0.1 2 -1 1 0.1 -2 1 2 0.1", "node 2: right child 1 must be a later node"),  # cycle 1 -> 2 -> 1
    ("0 2 0 0.1 -1 -2 1 0.1 -3 1 2 0.1", "node 2: right child 1 must be a later node"),  # backwards
    ("0 5 0 0.1 -1 -2 1 0.1", "node 0: right child 5 must be a later node"),  # beyond the tree
    ("0 1 0 0.1 -1 -7 1 0.1", "node 1: right leaf 7 does not exist"),  # dangling leaf
    ("0 -2147483648 0 0.1 -1 -2 1 0.1", "node 0: right leaf 2147483648 does not exist"),
]


@pytest.mark.parametrize("nodes,what", TREE_EDITS, ids=[f"tree{i}" for i in range(len(TREE_EDITS))])
def test_tree_children(load: Callable[[Any], Any], tmp_path: Path, nodes: str, what: str) -> None:
    p = write(tmp_path, _tree_nodes(src(TREES), 0, nodes))
    raises_cascade(load, p, at(p, "cascade/stages/_[0]/weakClassifiers/_[0]", what))


def test_three_node_tree_loads(load: Callable[[Any], Any], tmp_path: Path) -> None:
    # the positive control of the edits above: every child points forward, leaves 0..3 all used
    p = write(tmp_path, _tree_nodes(src(TREES), 0, "1 2 0 0.1 -1 -2 1 0.1 -3 0 2 0.1"))
    load(p)


def test_old_format_child_node_dangling(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(OLD)
    s, e = spans(text, "left_val")[0]
    s -= len("<left_val>")
    e += len("</left_val>")
    p = write(tmp_path, text[:s] + "<left_node>0</left_node>" + text[e:])
    raises_cascade(load, p, at(p, "haarcascade_pltzzz64x16_16STG/stages/_[0]/trees/_[0]/_[0]/left_node", "outside"))


def test_old_format_node_without_children(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(OLD)
    s, e = spans(text, "right_val")[0]
    s -= len("<right_val>")
    e += len("</right_val>")
    p = write(tmp_path, text[:s] + text[e:])
    raises_cascade(load, p, at(p, "haarcascade_pltzzz64x16_16STG/stages/_[0]/trees/_[0]/_[0]/right_val", "neither"))


# ---------------------------------------------------------------------------------------------
# numbers: garbage, NaN, infinity, float32 overflow


NUMBER_EDITS = [
    (LBP, "stageThreshold", 0, None, "abc", "cascade/stages/_[0]/stageThreshold", "not a number"),
    (LBP, "stageThreshold", 2, None, "NaN", "cascade/stages/_[2]/stageThreshold", "not a finite number"),
    (LBP, "stageThreshold", 2, None, "-inf", "cascade/stages/_[2]/stageThreshold", "not a finite number"),
    (LBP, "stageThreshold", 2, None, "1 2", "cascade/stages/_[2]/stageThreshold", "expected one number, got 2"),
    (LBP, "stageThreshold", 2, None, "", "cascade/stages/_[2]/stageThreshold", "expected one number, got 0"),
    (LBP, "leafValues", 1, 0, "nan", "cascade/stages/_[0]/weakClassifiers/_[1]/leafValues", "not a finite"),
    (LBP, "leafValues", 1, 1, "1e39", "cascade/stages/_[0]/weakClassifiers/_[1]/leafValues", "float32"),
    (LBP, "internalNodes", 0, 4, "0x1F", "cascade/stages/_[0]/weakClassifiers/_[0]/internalNodes", "not a number"),
    (LBP, "internalNodes", 0, 4, "1.5", "cascade/stages/_[0]/weakClassifiers/_[0]/internalNodes", "integer"),
    (LBP, "internalNodes", 0, 4, "8589934592", "cascade/stages/_[0]/weakClassifiers/_[0]/internalNodes", "outside"),
    (LBP, "rect", 3, 1, "1e400", "cascade/features/_[3]/rect", "not a finite"),
    (LBP, "width", 0, None, "24.5", "cascade/width", "integer"),
    (LBP, "maxCatCount", 0, None, "0", "cascade/featureParams/maxCatCount", "256"),
    (TILTED, "internalNodes", 5, 3, "nan", "cascade/stages/_[0]/weakClassifiers/_[5]/internalNodes", "finite"),
    (TILTED, "internalNodes", 5, 3, "3.5e38", "cascade/stages/_[0]/weakClassifiers/_[5]/internalNodes", "float32"),
    (TILTED, "maxCatCount", 0, None, "256", "cascade/featureParams/maxCatCount", "0"),
    (TILTED, "stageType", 0, None, "GAB", "cascade/stageType", "BOOST"),
    (TILTED, "featureType", 0, None, "HOG", "cascade/featureType", "HOG"),
    (TILTED, "featureType", 0, None, "", "cascade/featureType", "one word"),
    (TREES, "leafValues", 3, 2, "Infinity", "cascade/stages/_[0]/weakClassifiers/_[3]/leafValues", "finite"),
    (TREES, "stageThreshold", 19, None, "-1e39", "cascade/stages/_[19]/stageThreshold", "float32"),
    (OLD, "threshold", 0, None, "nan", "haarcascade_pltzzz64x16_16STG/stages/_[0]/trees/_[0]/_[0]/threshold", "finite"),
    (OLD, "left_val", 1, None, "--1", "haarcascade_pltzzz64x16_16STG/stages/_[0]/trees/_[1]/_[0]/left_val", "number"),
    (OLD, "right_val", 2, None, "4e38", "haarcascade_pltzzz64x16_16STG/stages/_[0]/trees/_[2]/_[0]/right_val", "float32"),
    (OLD, "stage_threshold", 1, None, "inf", "haarcascade_pltzzz64x16_16STG/stages/_[1]/stage_threshold", "finite"),
    (OLD, "tilted", 0, None, "-1", "haarcascade_pltzzz64x16_16STG/stages/_[0]/trees/_[0]/_[0]/feature/tilted", "outside"),
]


@pytest.mark.parametrize(
    "name,tag,n,k,value,element,what", NUMBER_EDITS, ids=[f"{e[1]}={e[4]!r}" for e in NUMBER_EDITS]
)
def test_bad_numbers(
    load: Callable[[Any], Any], tmp_path: Path, name: str, tag: str, n: int, k: "int | None", value: str, element: str, what: str
) -> None:
    text = src(name)
    text = set_text(text, tag, n, value) if k is None else set_number(text, tag, n, k, value)
    p = write(tmp_path, text)
    raises_cascade(load, p, at(p, element, what))


def test_old_format_third_rect_weight_nan(load: Callable[[Any], Any], tmp_path: Path) -> None:
    text = src(OLD)
    s, e = first_rect(text, 0)
    toks = text[s:e].split()
    p = write(tmp_path, text[:s] + " ".join(toks[:4] + ["nan"]) + text[e:])
    raises_cascade(
        load, p, at(p, "haarcascade_pltzzz64x16_16STG/stages/_[0]/trees/_[0]/_[0]/feature/rects/_[0]", "finite")
    )


# ---------------------------------------------------------------------------------------------
# good files: properties


GOOD = [
    ("haarcascade_frontalface_default.xml", (24, 24), "HAAR", 25),
    ("lbpcascade_frontalface_improved.xml", (45, 45), "LBP", 19),
    (LBP, (24, 24), "LBP", 20),
    (OLD, (64, 16), "HAAR", 16),
    (TILTED, (60, 20), "HAAR", 20),
    (TREES, (20, 20), "HAAR", 20),
]


@pytest.mark.parametrize("name,window,ftype,stages", GOOD, ids=[g[0] for g in GOOD])
def test_properties_of_real_files(impl: ModuleType, name: str, window: Tuple[int, int], ftype: str, stages: int) -> None:
    clf = impl.CascadeClassifier(cascade(name))
    assert tuple(clf.window_size) == window
    assert all(isinstance(v, int) for v in clf.window_size)
    assert clf.feature_type == ftype
    assert clf.num_stages == stages
    if HAS_CV2_CASCADE:
        ref = cv2.CascadeClassifier(cascade(name))
        assert tuple(ref.getOriginalWindowSize()) == window


def test_wrapped_errors_are_cascade_errors(impl: ModuleType) -> None:
    assert issubclass(CascadeError, ValueError)
    exported = getattr(impl, "CascadeError", None) or importlib.import_module("ahcc_native").CascadeError
    assert exported is CascadeError


# ---------------------------------------------------------------------------------------------
# detect_multi_scale arguments

IMG_SIDE = 160  # small enough for the NumPy reference


@pytest.fixture(scope="module")
def photo() -> np.ndarray:
    """A BGR photograph of a face (scikit-image's astronaut, cropped), IMG_SIDE x IMG_SIDE.

    Both cascades used below find raw windows in it (cv2 4.x: 22 LBP face, 16 left-eye)."""
    from skimage import data as skd

    rgb = np.asarray(skd.astronaut())[20:260, 130:370]
    return np.ascontiguousarray(cv2.resize(rgb, (IMG_SIDE, IMG_SIDE), interpolation=cv2.INTER_AREA)[..., ::-1])


@pytest.fixture
def clf(impl: ModuleType) -> Any:
    return impl.CascadeClassifier(cascade(LBP))


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.int16, np.uint16, np.int8, np.bool_, np.int64])
@pytest.mark.parametrize("color", [False, True])
def test_image_dtype(clf: Any, dtype: Any, color: bool) -> None:
    img = np.zeros((40, 40, 3) if color else (40, 40), dtype)
    with pytest.raises(TypeError, match="image"):
        clf.detect_multi_scale(img)


def test_image_not_an_array(clf: Any) -> None:
    with pytest.raises(TypeError, match="image"):
        clf.detect_multi_scale(None)


@pytest.mark.parametrize(
    "shape", [(40,), (40, 40, 3, 1), (2, 40, 40, 3), (40, 40, 1), (40, 40, 2), (40, 40, 4), (), (3, 40, 40)]
)
def test_image_shape(clf: Any, shape: Tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match="image"):
        clf.detect_multi_scale(np.zeros(shape, np.uint8))


@pytest.mark.parametrize("shape", [(0, 40), (40, 0), (0, 0), (0, 40, 3), (40, 0, 3)])
def test_image_empty(clf: Any, shape: Tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match="image"):
        clf.detect_multi_scale(np.zeros(shape, np.uint8))


@pytest.mark.parametrize("value", [1.0, 0.99, 0.5, 0.0, -1.1, float("nan"), float("inf"), float("-inf")])
def test_scale_factor(clf: Any, value: float) -> None:
    with pytest.raises(ValueError, match="scale_factor"):
        clf.detect_multi_scale(np.zeros((40, 40), np.uint8), scale_factor=value)


@pytest.mark.parametrize("value", [-1, -100])
def test_min_neighbors(clf: Any, value: int) -> None:
    with pytest.raises(ValueError, match="min_neighbors"):
        clf.detect_multi_scale(np.zeros((40, 40), np.uint8), min_neighbors=value)


@pytest.mark.parametrize("arg", ["min_size", "max_size"])
@pytest.mark.parametrize("value", [(-1, 0), (0, -1), (-24, -24)])
def test_negative_sizes(clf: Any, arg: str, value: Tuple[int, int]) -> None:
    with pytest.raises(ValueError, match=arg):
        clf.detect_multi_scale(np.zeros((40, 40), np.uint8), **{arg: value})


@pytest.mark.parametrize("value", [0, -1])
def test_num_threads(clf: Any, value: int) -> None:
    with pytest.raises(ValueError, match="num_threads"):
        clf.detect_multi_scale(np.zeros((40, 40), np.uint8), num_threads=value)


@pytest.mark.parametrize("shape", [(41, 40), (40, 39), (40, 40, 3), (40,), (0, 0)])
def test_mask_shape(clf: Any, shape: Tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match="mask"):
        clf.detect_multi_scale(np.zeros((40, 40), np.uint8), mask=np.ones(shape, np.uint8))


@pytest.mark.parametrize("dtype", [np.bool_, np.float32, np.int32, np.uint16])
def test_mask_dtype(clf: Any, dtype: Any) -> None:
    with pytest.raises(TypeError, match="mask"):
        clf.detect_multi_scale(np.zeros((40, 40), np.uint8), mask=np.ones((40, 40), dtype))


def test_mask_of_color_image_is_2d(clf: Any) -> None:
    img = np.zeros((40, 40, 3), np.uint8)
    clf.detect_multi_scale(img, mask=np.ones((40, 40), np.uint8))
    with pytest.raises(ValueError, match="mask"):
        clf.detect_multi_scale(img, mask=np.ones((40, 40, 3), np.uint8))


def test_image_smaller_than_window(clf: Any) -> None:
    for shape in [(10, 10), (23, 100), (100, 23), (1, 1, 3)]:
        out = clf.detect_multi_scale(np.full(shape, 128, np.uint8), min_neighbors=0)
        assert out.dtype == np.int32 and out.shape == (0, 4)


def test_good_arguments_accepted(clf: Any) -> None:
    img = np.random.default_rng(3).integers(0, 256, (50, 60), dtype=np.uint8)
    for kw in [
        dict(scale_factor=1.0001 + 0.5),
        dict(min_neighbors=0),
        dict(min_size=(0, 0), max_size=(0, 0)),
        dict(min_size=(30, 30), max_size=(10, 10)),  # nothing in range: the closest scale runs
        dict(min_size=(1000, 1000)),
        dict(mask=np.zeros((50, 60), np.uint8)),
        dict(num_threads=3),
    ]:
        out = clf.detect_multi_scale(img, **kw)
        assert out.dtype == np.int32 and out.ndim == 2 and out.shape[1] == 4, kw


# ---------------------------------------------------------------------------------------------
# integral and group_rectangles arguments


@pytest.mark.parametrize("dtype", [np.float32, np.int32, np.uint16, np.bool_])
def test_integral_dtype(impl: ModuleType, dtype: Any) -> None:
    with pytest.raises(TypeError, match="gray"):
        impl.integral(np.zeros((8, 8), dtype))


@pytest.mark.parametrize("shape", [(8,), (8, 8, 3), (8, 8, 1), (0, 8), (8, 0), ()])
def test_integral_shape(impl: ModuleType, shape: Tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match="gray"):
        impl.integral(np.zeros(shape, np.uint8))


@pytest.mark.parametrize("dtype", [np.float64, np.float32, np.complex64])
def test_group_rectangles_dtype(impl: ModuleType, dtype: Any) -> None:
    with pytest.raises(TypeError, match="rects"):
        impl.group_rectangles(np.ones((3, 4), dtype), 1)


@pytest.mark.parametrize("shape", [(4,), (3, 3), (3, 5), (3, 4, 1)])
def test_group_rectangles_shape(impl: ModuleType, shape: Tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match="rects"):
        impl.group_rectangles(np.ones(shape, np.int32), 1)


def test_group_rectangles_min_neighbors(impl: ModuleType) -> None:
    with pytest.raises(ValueError, match="min_neighbors"):
        impl.group_rectangles(np.ones((3, 4), np.int32), -1)


@pytest.mark.parametrize("eps", [float("nan"), float("inf"), -0.5])
def test_group_rectangles_eps(impl: ModuleType, eps: float) -> None:
    with pytest.raises(ValueError, match="eps"):
        impl.group_rectangles(np.ones((3, 4), np.int32), 1, eps)


def test_group_rectangles_empty(impl: ModuleType) -> None:
    out = impl.group_rectangles(np.zeros((0, 4), np.int32), 2)
    assert out.dtype == np.int32 and out.shape == (0, 4)


# ---------------------------------------------------------------------------------------------
# strided views and read-only arrays give what a contiguous copy gives


def _views(photo: np.ndarray) -> Iterator[Tuple[str, np.ndarray]]:
    """Views of ``photo`` (or of its grey version) that hold exactly the same pixels."""
    H, W = photo.shape[:2]
    gray = cv2.cvtColor(photo, cv2.COLOR_BGR2GRAY)
    ro = photo.copy()
    ro.flags.writeable = False
    yield "read-only", ro
    pad = np.zeros((H + 20, W + 30, 4), np.uint8)
    pad[7 : 7 + H, 11 : 11 + W, :3] = photo
    yield "channel-last crop of BGRA", pad[7 : 7 + H, 11 : 11 + W, :3]
    rgb = np.ascontiguousarray(photo[..., ::-1])
    yield "reversed channels", rgb[..., ::-1]
    yield "fortran order", np.asfortranarray(photo)
    flipped = np.ascontiguousarray(photo[::-1, ::-1])
    yield "negative strides", flipped[::-1, ::-1]
    wide = np.zeros((H * 2, W * 3, 3), np.uint8)
    wide[::2, 1::3] = photo
    yield "every 2nd row, 3rd column", wide[::2, 1::3]
    g = np.zeros((H, W * 2), np.uint8)
    g[:, ::2] = gray
    yield "grey every 2nd column", g[:, ::2]
    gro = gray.copy()
    gro.flags.writeable = False
    yield "grey read-only", gro


@pytest.mark.parametrize("name", [LBP, TREES])
def test_strided_and_read_only_images(impl: ModuleType, photo: np.ndarray, name: str) -> None:
    clf = impl.CascadeClassifier(cascade(name))
    base = {False: photo, True: cv2.cvtColor(photo, cv2.COLOR_BGR2GRAY)}
    expected = {k: clf.detect_multi_scale(v, min_neighbors=0) for k, v in base.items()}
    assert len(expected[False]) > 0, "the photo must give raw windows, or this test compares nothing"
    for label, view in _views(photo):
        assert not view.flags.c_contiguous or not view.flags.writeable, label
        got = clf.detect_multi_scale(view, min_neighbors=0)
        np.testing.assert_array_equal(got, expected[view.ndim == 2], err_msg=label)
        np.testing.assert_array_equal(got, clf.detect_multi_scale(np.ascontiguousarray(view), min_neighbors=0), err_msg=label)


def test_strided_and_read_only_mask(impl: ModuleType, photo: np.ndarray) -> None:
    clf = impl.CascadeClassifier(cascade(LBP))
    H, W = photo.shape[:2]
    mask = np.zeros((H, W), np.uint8)
    mask[: H // 2 + 10] = 255
    expected = clf.detect_multi_scale(photo, min_neighbors=0, mask=mask)
    big = np.zeros((H * 2, W * 2), np.uint8)
    big[::2, ::2] = mask
    ro = mask.copy()
    ro.flags.writeable = False
    for label, m in [("strided", big[::2, ::2]), ("read-only", ro), ("fortran", np.asfortranarray(mask))]:
        np.testing.assert_array_equal(clf.detect_multi_scale(photo, min_neighbors=0, mask=m), expected, err_msg=label)


def test_integral_strided_and_read_only(impl: ModuleType, photo: np.ndarray) -> None:
    gray = cv2.cvtColor(photo, cv2.COLOR_BGR2GRAY)[:37, :53]  # odd sizes
    expected = impl.integral(np.ascontiguousarray(gray))
    wide = np.zeros((74, 159), np.uint8)
    wide[::2, 2::3] = gray
    ro = gray.copy()
    ro.flags.writeable = False
    for label, g in [("strided", wide[::2, 2::3]), ("read-only", ro), ("reversed", gray[::-1].copy()[::-1])]:
        for a, b in zip(impl.integral(g), expected):
            np.testing.assert_array_equal(a, b, err_msg=label)


def test_group_rectangles_strided_and_read_only(impl: ModuleType) -> None:
    rng = np.random.default_rng(11)
    base = rng.integers(0, 50, (6, 4)).astype(np.int32) + np.array([0, 0, 10, 10], np.int32)
    rects = np.repeat(base, 5, axis=0) + rng.integers(-1, 2, (30, 4)).astype(np.int32)
    expected = impl.group_rectangles(rects, 2)
    assert len(expected) > 0
    wide = np.zeros((60, 8), np.int32)
    wide[::2, ::2] = rects
    ro = rects.copy()
    ro.flags.writeable = False
    for label, r in [("strided", wide[::2, ::2]), ("read-only", ro), ("fortran", np.asfortranarray(rects))]:
        np.testing.assert_array_equal(impl.group_rectangles(r, 2), expected, err_msg=label)


def _length_one_views() -> Iterator[Tuple[str, np.ndarray]]:
    """Valid uint8 arrays with a dimension of length 1 whose stride is not the canonical one.

    NumPy calls them C-contiguous (a length-1 dimension's stride never matters), so
    ``np.ascontiguousarray`` returns them unchanged, strides and all.
    """
    base = np.random.default_rng(5).integers(0, 256, (60, 90), dtype=np.uint8)
    yield "column, fortran", np.asfortranarray(base[:, ::3][:, :1])  # (60, 1), strides (1, 60)
    yield "row, transposed", np.ascontiguousarray(base[:, :1]).T  # (1, 60), strides (1, 1)
    yield "row of a column-strided view", base[:1, ::2].copy()[:, :]  # canonical: a control


@pytest.mark.parametrize("use", ["integral", "image", "mask", "color image"])
@pytest.mark.parametrize("label,view", list(_length_one_views()), ids=lambda v: v if isinstance(v, str) else "")
def test_length_one_dimension_views(impl: ModuleType, label: str, view: np.ndarray, use: str) -> None:
    assert view.flags.c_contiguous
    if use == "integral":
        for a, b in zip(impl.integral(view), impl.integral(np.array(view, order="C", copy=True))):
            np.testing.assert_array_equal(a, b)
        return
    clf = impl.CascadeClassifier(cascade(LBP))
    if use == "image":
        out = clf.detect_multi_scale(view, min_neighbors=0)  # smaller than the window: nothing found
    elif use == "mask":
        out = clf.detect_multi_scale(np.zeros(view.shape, np.uint8), min_neighbors=0, mask=view)
    else:
        color = np.repeat(view[..., None], 3, axis=2)
        color = np.ascontiguousarray(color.transpose(1, 0, 2)).transpose(1, 0, 2)  # (H, W, 3), odd strides
        out = clf.detect_multi_scale(color, min_neighbors=0)
    assert out.dtype == np.int32 and out.shape == (0, 4)
