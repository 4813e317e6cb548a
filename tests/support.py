"""Shared test helpers: the cascade files to test against and real photographs."""

from __future__ import annotations

import copy
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TYPE_CHECKING, Dict, List, Tuple

import cv2
import numpy as np
import pytest

if TYPE_CHECKING:
    from ahcc_native.pipeline.colour_model import ColourModel
    from ahcc_native.reference.pipeline import Kernels

ROOT = Path(__file__).resolve().parents[1]
SAMPLES = ROOT / "python" / "ahcc_native" / "data" / "samples"
SHARED_DATA = ROOT.parent / "shared" / "data"

HAS_CV2_CASCADE = hasattr(cv2, "CascadeClassifier")
needs_cv2_cascade = pytest.mark.skipif(
    not HAS_CV2_CASCADE,
    reason=f"cv2 {cv2.__version__} has no CascadeClassifier (OpenCV 5 removed it); equivalence needs a 4.x wheel",
)


needs_shared_data = pytest.mark.skipif(
    not SHARED_DATA.is_dir(), reason=f"needs the project's shared/data beside the checkout ({SHARED_DATA} is absent)"
)

needs_cv2_group = pytest.mark.skipif(
    not hasattr(cv2, "groupRectangles"),
    reason=f"cv2 {cv2.__version__} has no groupRectangles (OpenCV 5 removed it); equivalence needs a 4.x wheel",
)


def cascade_files() -> Dict[str, str]:
    """Every cascade the cv2 wheel and Debian's opencv-data ship, by file name."""
    from ahcc_native.data import opencv_cascades

    return opencv_cascades()


CASCADES = cascade_files()


def cascade(name: str) -> str:
    if name not in CASCADES:
        pytest.fail(f"cascade {name} not installed: install Debian's opencv-data (see README)")
    return CASCADES[name]


def _skimage_photos() -> Dict[str, np.ndarray]:
    from skimage import data as skd

    out: Dict[str, np.ndarray] = {}
    for name in ("astronaut", "coffee", "chelsea", "camera", "rocket", "motorcycle_left"):
        fn = getattr(skd, name, None)
        if fn is None:
            continue
        try:
            img = np.asarray(fn())
        except Exception:  # pragma: no cover - an image the installed release must download
            continue
        if img.ndim == 3:
            img = np.ascontiguousarray(img[..., 2::-1])  # RGB -> BGR
        out[name] = img
    return out


def _sample_frames() -> Dict[str, np.ndarray]:
    out: Dict[str, np.ndarray] = {}
    for f in sorted(SAMPLES.glob("*/*.jpg")):
        img = cv2.imread(str(f), cv2.IMREAD_COLOR)
        assert img is not None, f"cannot read bundled sample {f}"
        out[f"{f.parent.name}/{f.name}"] = img
    return out


_PHOTOS: Dict[str, np.ndarray] = {}


def photos() -> Dict[str, np.ndarray]:
    """Real BGR (or grey) photographs: scikit-image's samples and the bundled frames."""
    if not _PHOTOS:
        _PHOTOS.update(_skimage_photos())
        _PHOTOS.update(_sample_frames())
    return _PHOTOS


def to_gray(img: np.ndarray) -> np.ndarray:
    return img if img.ndim == 2 else cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)


def rect_set(rects: np.ndarray) -> List[tuple]:
    """Rectangles as a sorted list of tuples (order depends on threading, the set does not)."""
    a = np.asarray(rects).reshape(-1, 4)
    # sorted by NumPy first (Python's sort of 10^5 tuples took a third of the OpenCV sweeps' time)
    a = a[np.lexsort(a.T[::-1])]
    return list(map(tuple, a.tolist()))


# --- cascade files derived from the installed ones --------------------------------------------

def _top(tree: ET.ElementTree) -> ET.Element:
    return [k for k in tree.getroot() if isinstance(k.tag, str)][0]


def _write(tree: ET.ElementTree, dst: Path) -> str:
    tree.write(dst, xml_declaration=True, encoding="utf-8")
    return str(dst)


def truncate_cascade(src: str, dst: Path, nstages: int) -> str:
    """``src`` with only its first ``nstages`` stages (either XML layout)."""
    tree = ET.parse(src)
    top = _top(tree)
    stages = top.find("stages")
    assert stages is not None
    for item in [k for k in stages if k.tag == "_"][nstages:]:
        stages.remove(item)
    num = top.find("stageNum")
    if num is not None:
        num.text = str(nstages)
    return _write(tree, dst)


def rounding_cascade(src: str, dst: Path, tiny: int = 8) -> str:
    """One stage of ``src``'s first stump, ``1 + tiny`` times: once worth ``T - u`` on both sides,
    then ``tiny`` times worth ``u / 4``, where ``T`` is the stage threshold the engine derives from
    the file (1.5 - 1e-5 in float) and ``u`` the float spacing just below it. Summed in double (as
    OpenCV does) every window reaches ``T + u`` and passes; summed in float every ``u / 4`` is lost
    to rounding and every window fails. New-layout stump cascades only."""
    tree = ET.parse(src)
    top = _top(tree)
    stages = top.find("stages")
    assert stages is not None
    first = [k for k in stages if k.tag == "_"][0]
    for item in [k for k in stages if k.tag == "_"][1:]:
        stages.remove(item)
    top.find("stageNum").text = "1"  # type: ignore[union-attr]
    thr = np.float32(np.float32(1.5) - np.float32(1e-5))
    below = np.nextafter(thr, np.float32(-np.inf))
    quarter = np.float32((thr - below) / np.float32(4))
    first.find("stageThreshold").text = repr(1.5)  # type: ignore[union-attr]
    weaks = first.find("weakClassifiers")
    assert weaks is not None
    ws = [k for k in weaks if k.tag == "_"]
    for w in ws:
        weaks.remove(w)
    for k in range(1 + tiny):
        w = copy.deepcopy(ws[0])
        v = repr(float(below if k == 0 else quarter))
        w.find("leafValues").text = f"{v} {v}"  # type: ignore[union-attr]
        weaks.append(w)
    mwc = first.find("maxWeakCount")
    if mwc is not None:
        mwc.text = str(1 + tiny)
    return _write(tree, dst)


def lbp_tree_cascade(src: str, dst: Path, nstages: int) -> str:
    """The first stages of an LBP stump cascade, consecutive stumps merged into 2-node trees.

    Tree from stumps A, B: node 0 tests A (left -> node 1, right -> leaf 0 = A's right value),
    node 1 tests B (left -> leaf 1, right -> leaf 2). OpenCV then takes its non-stump path.
    """
    tree = ET.parse(src)
    top = _top(tree)
    stages = top.find("stages")
    assert stages is not None
    items = [k for k in stages if k.tag == "_"]
    for item in items[nstages:]:
        stages.remove(item)
    top.find("stageNum").text = str(nstages)  # type: ignore[union-attr]
    for st in items[:nstages]:
        weaks = st.find("weakClassifiers")
        assert weaks is not None
        ws = [k for k in weaks if k.tag == "_"]
        for a, b in zip(ws[0::2], ws[1::2]):
            na = a.find("internalNodes").text.split()  # type: ignore[union-attr]
            nb = b.find("internalNodes").text.split()  # type: ignore[union-attr]
            la = a.find("leafValues").text.split()  # type: ignore[union-attr]
            lb = b.find("leafValues").text.split()  # type: ignore[union-attr]
            a.find("internalNodes").text = " ".join(["1", "0"] + na[2:] + ["-1", "-2"] + nb[2:])  # type: ignore[union-attr]
            a.find("leafValues").text = " ".join([la[1], lb[0], lb[1]])  # type: ignore[union-attr]
            weaks.remove(b)
        n = len([k for k in weaks if k.tag == "_"])
        mwc = st.find("maxWeakCount")
        if mwc is not None:
            mwc.text = str(n)
    return _write(tree, dst)


def haar_cascade_xml(dst: Path, window: Tuple[int, int], stages: list, features: list) -> str:
    """A new-layout HAAR cascade from ``stages = [(threshold, [(nodes, leaves), ...]), ...]``
    and ``features = [(rects, tilted), ...]`` with ``rects = [(x, y, w, h, weight), ...]``."""
    W, H = window
    parts = [
        '<?xml version="1.0"?>',
        "<opencv_storage>",
        '<cascade type_id="opencv-cascade-classifier">',
        "<stageType>BOOST</stageType><featureType>HAAR</featureType>",
        f"<height>{H}</height><width>{W}</width>",
        "<stageParams><maxWeakCount>10</maxWeakCount></stageParams>",
        "<featureParams><maxCatCount>0</maxCatCount></featureParams>",
        f"<stageNum>{len(stages)}</stageNum><stages>",
    ]
    for thr, weaks in stages:
        parts.append(f"<_><maxWeakCount>{len(weaks)}</maxWeakCount><stageThreshold>{thr!r}</stageThreshold><weakClassifiers>")
        for nodes, leaves in weaks:
            parts.append(
                "<_><internalNodes>" + " ".join(map(repr, nodes)) + "</internalNodes>"
                "<leafValues>" + " ".join(map(repr, leaves)) + "</leafValues></_>"
            )
        parts.append("</weakClassifiers></_>")
    parts.append("</stages><features>")
    for rects, tilted in features:
        body = "".join("<_>" + " ".join(map(repr, r)) + "</_>" for r in rects)
        parts.append(f"<_><rects>{body}</rects><tilted>{int(tilted)}</tilted></_>")
    parts.append("</features></cascade></opencv_storage>")
    dst.write_text("\n".join(parts))
    return str(dst)


def haar_chain_cascade(src: str, dst: Path, nodes: int) -> str:
    """A HAAR stump cascade (new layout) with each run of ``nodes`` stumps in a stage made one tree.

    The tree is a chain whose node i tests stump i; the path continues on the left at even nodes and
    on the right at odd ones, the other branch ends on a leaf worth the stump values summed along the
    path. Lanes of a vector walk then leave the chain at every depth, on both sides.
    """
    tree = ET.parse(src)
    top = _top(tree)
    stages = top.find("stages")
    assert stages is not None
    for st in [k for k in stages if k.tag == "_"]:
        weaks = st.find("weakClassifiers")
        assert weaks is not None
        ws = [k for k in weaks if k.tag == "_"]
        for start in range(0, len(ws), nodes):
            group = ws[start:start + nodes]
            internal: List[str] = []
            leaves: List[float] = []
            path = 0.0
            for i, w in enumerate(group):
                node = w.find("internalNodes").text.split()  # type: ignore[union-attr]
                lv = [float(v) for v in w.find("leafValues").text.split()]  # type: ignore[union-attr]
                go_on, stop = (0, 1) if i % 2 == 0 else (1, 0)  # which branch (0 = left) continues
                last = i == len(group) - 1
                child = ["", ""]
                child[stop] = str(-len(leaves))
                leaves.append(path + lv[stop])
                if last:
                    child[go_on] = str(-len(leaves))
                    leaves.append(path + lv[go_on])
                else:
                    child[go_on] = str(i + 1)
                path += lv[go_on]
                internal += child + node[2:]
            group[0].find("internalNodes").text = " ".join(internal)  # type: ignore[union-attr]
            group[0].find("leafValues").text = " ".join(repr(v) for v in leaves)  # type: ignore[union-attr]
            for w in group[1:]:
                weaks.remove(w)
        mwc = st.find("maxWeakCount")
        if mwc is not None:
            mwc.text = str(len([k for k in weaks if k.tag == "_"]))
    return _write(tree, dst)


def native_kernels() -> "Kernels":
    """The native kernels in the reference pipeline's ``Kernels`` form: ``reference.Detector(kernels=
    native_kernels())`` runs the reference data flow on them, so every stage's output can be compared
    with the one-call C++ pipeline's debug output on frames too large for the NumPy kernels."""
    import ahcc_native as an
    from ahcc_native import _core
    from ahcc_native._internal.layout import rows_contiguous
    from ahcc_native.engine.kernels import group_greedy
    from ahcc_native.pipeline.candidates import band_boxes, candidate_bands
    from ahcc_native.pipeline.masks import colour_lut_mask
    from ahcc_native.reference.pipeline import Kernels

    def support(patch: np.ndarray, cx: float, cy: float, r: float, param1: float) -> float:
        return float(_core.pipeline.circle_support(rows_contiguous(patch), cx, cy, r, param1))

    return Kernels(an.CascadeClassifier, an.hsv_mask, an.field_hull, an.hough_circles, an.bgr_to_gray,
                   an.group_rectangles, an.resize_linear_exact, candidate_bands, band_boxes, colour_lut_mask,
                   group_greedy, support, lambda m: _core.pipeline.run_labels(rows_contiguous(m)), an.median_value)


def orange_table() -> "ColourModel":
    """A colour table that takes orange-ish cells (red above green above blue) as ball colour."""
    from ahcc_native.pipeline.colour_model import LUT_CELLS, ColourModel

    probs = np.zeros(LUT_CELLS, np.uint8)
    b, g, r = np.meshgrid(np.arange(32), np.arange(32), np.arange(32), indexing="ij")
    probs[((r > g + 2) & (r > b + 4)).ravel()] = 250
    return ColourModel(probs, 200)


def orange_strip_frame() -> np.ndarray:
    """A green 480x120 frame with an orange strip 440 pixels long and 10 wide: a far ball's sizes on a
    field line, one group of candidate cells far too long for one enlarged crop."""
    img = np.zeros((120, 480, 3), np.uint8)
    img[:] = (40, 140, 50)
    img[56:66, 20:460] = (0, 120, 250)
    return img
