"""Reading OpenCV cascade XML files into a flat, validated :class:`CascadeModel`.

Two layouts are understood:

* the *new* layout written by ``opencv_traincascade`` (``<cascade>`` with ``stageType``,
  ``featureType`` HAAR or LBP, ``stages``/``weakClassifiers``/``internalNodes`` and ``features``);
* the *old* layout written by ``opencv_haartraining`` (``type_id="opencv-haar-classifier"``,
  ``size``, ``stages``/``trees`` of nodes with ``left_val``/``left_node``), converted in memory to
  the new one as OpenCV 4.x does (a third rectangle is kept only when ``|weight| >= FLT_EPSILON``).

The model is the single source for both the native engine and the NumPy reference. Everything
that the detector later indexes is checked here, and again in C++, so that no file can make the
engine read out of bounds or loop: feature indices exist, rectangles lie inside the window, tree
children point forward to an existing node or leaf, and every count agrees with the data.

Decisions beyond OpenCV's checks (documented so users know what is refused):

* a weak tree whose child points to its own node or an earlier one is rejected (OpenCV would loop);
* windows are limited to 1 .. 1024 pixels a side, trees to 1024 nodes, files to 100,000 stages;
* ``featureType`` HOG is rejected (OpenCV 4.x dropped HOG cascades too);
* old-layout ``parent``/``next`` links are ignored: stages run in file order, as in OpenCV 4.x.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

import numpy as np

from .._internal.errors import CascadeError

__all__ = ["CascadeModel", "load_cascade"]

FLT_EPSILON = float(np.finfo(np.float32).eps)
FLT_MAX = float(np.finfo(np.float32).max)
MAX_WINDOW = 1024
MAX_TREE_NODES = 1024
MAX_STAGES = 100_000
LBP_SUBSET_WORDS = 8  # (maxCatCount 256 + 31) / 32


@dataclass(frozen=True, eq=False)
class CascadeModel:
    """A boosted cascade, flattened into arrays.

    Attributes:
        path: the file it was read from.
        feature_type: ``"HAAR"`` or ``"LBP"``.
        window_size: ``(width, height)`` of the training window.
        stage_thresholds: float32 (S,), as written in the file (OpenCV subtracts 1e-5f when testing).
        stage_tree_counts: int32 (S,), number of weak trees in each stage.
        tree_node_counts: int32 (T,), internal nodes of each tree; tree t has ``n + 1`` leaves.
        node_left, node_right: int32 (N,), child of each node: ``> 0`` is a node index inside the
            same tree, ``<= 0`` is leaf ``-child`` of that tree.
        node_feature: int32 (N,), index into the features.
        node_threshold: float32 (N,), HAAR split threshold (go left when value < threshold).
        node_subset: int32 (N, 8), LBP category subsets (go left when bit ``code`` is set);
            shape (N, 0) for HAAR.
        leaf_values: float32 (T + N,), leaves of all trees, tree after tree.
        rects: int32 (F, 3, 4) ``x, y, w, h`` of each feature's rectangles (HAAR; unused rows zero),
            or (F, 1, 4) the cell of each LBP feature.
        weights: float32 (F, 3) rectangle weights (HAAR; zero where absent), (F, 0) for LBP.
        tilted: bool (F,), HAAR feature uses 45-degree rectangles.
        old_format: read from the haartraining layout.
    """

    path: str
    feature_type: str
    window_size: Tuple[int, int]
    stage_thresholds: np.ndarray
    stage_tree_counts: np.ndarray
    tree_node_counts: np.ndarray
    node_left: np.ndarray
    node_right: np.ndarray
    node_feature: np.ndarray
    node_threshold: np.ndarray
    node_subset: np.ndarray
    leaf_values: np.ndarray
    rects: np.ndarray
    weights: np.ndarray
    tilted: np.ndarray
    old_format: bool = False
    has_tilted: bool = field(init=False)
    max_nodes_per_tree: int = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "has_tilted", bool(self.tilted.any()))
        object.__setattr__(
            self,
            "max_nodes_per_tree",
            int(self.tree_node_counts.max()) if self.tree_node_counts.size else 0,
        )

    @property
    def num_stages(self) -> int:
        return int(self.stage_thresholds.shape[0])

    @property
    def num_features(self) -> int:
        return int(self.rects.shape[0])

    def truncated(self, stages: int) -> "CascadeModel":
        """The cascade of the first ``stages`` stages (the same model when ``stages`` is its count).

        A cut cascade accepts every window the whole one accepts, and more: a model bundle's stage
        count is part of its operating point. Features are kept as they are (unused ones cost nothing).

        Raises:
            ValueError: ``stages`` is not in ``1 .. num_stages``.
        """
        if isinstance(stages, bool) or not isinstance(stages, (int, np.integer)) or not 1 <= stages <= self.num_stages:
            raise ValueError(f"stages must be an int in 1..{self.num_stages} (the cascade's stage count), got {stages!r}")
        k = int(stages)
        if k == self.num_stages:
            return self
        trees = int(self.stage_tree_counts[:k].sum())
        nodes = int(self.tree_node_counts[:trees].sum())
        leaves = nodes + trees
        return CascadeModel(self.path, self.feature_type, self.window_size, self.stage_thresholds[:k].copy(),
                            self.stage_tree_counts[:k].copy(), self.tree_node_counts[:trees].copy(),
                            self.node_left[:nodes].copy(), self.node_right[:nodes].copy(),
                            self.node_feature[:nodes].copy(), self.node_threshold[:nodes].copy(),
                            self.node_subset[:nodes].copy(), self.leaf_values[:leaves].copy(), self.rects, self.weights,
                            self.tilted, self.old_format)


class _Ctx:
    """Location bookkeeping so every error names the file and the element."""

    def __init__(self, path: str) -> None:
        self.path = path

    def fail(self, where: str, what: str) -> CascadeError:
        return CascadeError(f"{self.path}: <{where}>: {what}")


def _children(node: ET.Element) -> List[ET.Element]:
    return list(node)


def _items(ctx: _Ctx, node: Optional[ET.Element], where: str) -> List[ET.Element]:
    """The ``<_>`` items of a sequence element."""
    if node is None:
        raise ctx.fail(where, "missing element")
    items = _children(node)
    for i, it in enumerate(items):
        if it.tag != "_":
            raise ctx.fail(f"{where}/{it.tag}", f"expected sequence items <_>, got <{it.tag}> at position {i}")
    return items


def _find(ctx: _Ctx, node: ET.Element, tag: str, where: str) -> ET.Element:
    child = node.find(tag)
    if child is None:
        raise ctx.fail(f"{where}/{tag}", "missing element")
    return child


def _tokens(node: ET.Element) -> List[str]:
    return "".join(node.itertext()).split()


def _numbers(ctx: _Ctx, node: ET.Element, where: str) -> List[float]:
    out: List[float] = []
    for tok in _tokens(node):
        try:
            v = float(tok)
        except ValueError:
            raise ctx.fail(where, f"not a number: {tok[:40]!r}") from None
        if not math.isfinite(v):
            raise ctx.fail(where, f"not a finite number: {tok[:40]!r}")
        if abs(v) > FLT_MAX:
            raise ctx.fail(where, f"number out of float32 range: {tok[:40]!r}")
        out.append(v)
    return out


def _as_int(ctx: _Ctx, v: float, where: str, lo: int = -(2**31), hi: int = 2**31 - 1) -> int:
    if v != int(v):
        raise ctx.fail(where, f"expected an integer, got {v!r}")
    i = int(v)
    if not lo <= i <= hi:
        raise ctx.fail(where, f"value {i} outside [{lo}, {hi}]")
    return i


def _scalar(ctx: _Ctx, node: ET.Element, tag: str, where: str) -> float:
    el = _find(ctx, node, tag, where)
    nums = _numbers(ctx, el, f"{where}/{tag}")
    if len(nums) != 1:
        raise ctx.fail(f"{where}/{tag}", f"expected one number, got {len(nums)}")
    return nums[0]


def _int_scalar(ctx: _Ctx, node: ET.Element, tag: str, where: str, lo: int, hi: int) -> int:
    return _as_int(ctx, _scalar(ctx, node, tag, where), f"{where}/{tag}", lo, hi)


def _text(ctx: _Ctx, node: ET.Element, tag: str, where: str) -> str:
    toks = _tokens(_find(ctx, node, tag, where))
    if len(toks) != 1:
        raise ctx.fail(f"{where}/{tag}", f"expected one word, got {len(toks)}")
    return toks[0]


def _f32(v: float) -> float:
    return float(np.float32(v))


def _check_rect(ctx: _Ctx, where: str, x: int, y: int, w: int, h: int, tilted: bool, win: Tuple[int, int]) -> None:
    W, H = win
    if tilted:
        # corners (x, y), (x - h, y + h), (x + w, y + w), (x + w - h, y + w + h) of the tilted integral
        ok = w >= 0 and h >= 0 and x - h >= 0 and y >= 0 and x + w <= W and y + w + h <= H
    else:
        ok = w >= 0 and h >= 0 and x >= 0 and y >= 0 and x + w <= W and y + h <= H
    if not ok:
        kind = "tilted rectangle" if tilted else "rectangle"
        raise ctx.fail(where, f"{kind} {x} {y} {w} {h} does not lie inside the {W}x{H} window")


class _Builder:
    """Accumulates trees and features in the flat layout."""

    def __init__(self, ctx: _Ctx, feature_type: str, window: Tuple[int, int]) -> None:
        self.ctx = ctx
        self.feature_type = feature_type
        self.window = window
        self.stage_thresholds: List[float] = []
        self.stage_tree_counts: List[int] = []
        self.tree_node_counts: List[int] = []
        self.left: List[int] = []
        self.right: List[int] = []
        self.feature: List[int] = []
        self.threshold: List[float] = []
        self.subset: List[List[int]] = []
        self.leaves: List[float] = []

    def add_tree(self, where: str, nodes: Sequence[Tuple[int, int, int, float, List[int]]], leaves: Sequence[float]) -> None:
        n = len(nodes)
        if n == 0:
            raise self.ctx.fail(where, "a weak tree needs at least one node")
        if n > MAX_TREE_NODES:
            raise self.ctx.fail(where, f"{n} nodes in one tree (at most {MAX_TREE_NODES})")
        if len(leaves) != n + 1:
            raise self.ctx.fail(where, f"{n} internal nodes need {n + 1} leaf values, got {len(leaves)}")
        for k, (left, right, feat, thr, sub) in enumerate(nodes):
            for side, child in (("left", left), ("right", right)):
                if child > 0:
                    if not k < child < n:
                        raise self.ctx.fail(where, f"node {k}: {side} child {child} must be a later node of this tree (1..{n - 1})")
                elif -child > n:
                    raise self.ctx.fail(where, f"node {k}: {side} leaf {-child} does not exist ({n + 1} leaves)")
            self.left.append(left)
            self.right.append(right)
            self.feature.append(feat)
            self.threshold.append(thr)
            self.subset.append(sub)
        self.leaves.extend(leaves)
        self.tree_node_counts.append(n)

    def build(self, path: str, rects: np.ndarray, weights: np.ndarray, tilted: np.ndarray, old: bool) -> CascadeModel:
        nfeat = rects.shape[0]
        for i, f in enumerate(self.feature):
            if not 0 <= f < nfeat:
                raise self.ctx.fail("features", f"a tree node uses feature {f}, but the file defines {nfeat} features")
        nnodes = len(self.left)
        if self.feature_type == "LBP":
            words = np.asarray(self.subset, dtype=np.int64).reshape(nnodes, LBP_SUBSET_WORDS)
            subset = (words & 0xFFFFFFFF).astype(np.uint32).view(np.int32)  # the bits as int32, as OpenCV reads them
        else:
            subset = np.zeros((nnodes, 0), np.int32)
        return CascadeModel(
            path=path,
            feature_type=self.feature_type,
            window_size=self.window,
            stage_thresholds=np.asarray(self.stage_thresholds, dtype=np.float32),
            stage_tree_counts=np.asarray(self.stage_tree_counts, dtype=np.int32),
            tree_node_counts=np.asarray(self.tree_node_counts, dtype=np.int32),
            node_left=np.asarray(self.left, dtype=np.int32),
            node_right=np.asarray(self.right, dtype=np.int32),
            node_feature=np.asarray(self.feature, dtype=np.int32),
            node_threshold=np.asarray(self.threshold, dtype=np.float32),
            node_subset=subset,
            leaf_values=np.asarray(self.leaves, dtype=np.float32),
            rects=rects,
            weights=weights,
            tilted=tilted,
            old_format=old,
        )


def _parse_new(ctx: _Ctx, root: ET.Element, where: str) -> CascadeModel:
    stage_type = _text(ctx, root, "stageType", where)
    if stage_type != "BOOST":
        raise ctx.fail(f"{where}/stageType", f"unsupported stage type {stage_type!r} (only BOOST)")
    ftype = _text(ctx, root, "featureType", where)
    if ftype not in ("HAAR", "LBP"):
        raise ctx.fail(f"{where}/featureType", f"unsupported feature type {ftype!r} (HAAR or LBP)")
    W = _int_scalar(ctx, root, "width", where, 1, MAX_WINDOW)
    H = _int_scalar(ctx, root, "height", where, 1, MAX_WINDOW)
    fp = _find(ctx, root, "featureParams", where)
    cat = _int_scalar(ctx, fp, "maxCatCount", f"{where}/featureParams", 0, 1 << 16)
    if ftype == "LBP" and cat != 256:
        raise ctx.fail(f"{where}/featureParams/maxCatCount", f"LBP cascades need maxCatCount 256, got {cat}")
    if ftype == "HAAR" and cat != 0:
        raise ctx.fail(f"{where}/featureParams/maxCatCount", f"HAAR cascades need maxCatCount 0, got {cat}")
    node_step = 3 + (LBP_SUBSET_WORDS if ftype == "LBP" else 1)

    stages_where = f"{where}/stages"
    stages = _items(ctx, root.find("stages"), stages_where)
    if not stages:
        raise ctx.fail(stages_where, "no stages")
    if len(stages) > MAX_STAGES:
        raise ctx.fail(stages_where, f"{len(stages)} stages (at most {MAX_STAGES})")
    if root.find("stageNum") is not None:
        n = _int_scalar(ctx, root, "stageNum", where, 1, MAX_STAGES)
        if n != len(stages):
            raise ctx.fail(f"{where}/stageNum", f"says {n} stages but <stages> holds {len(stages)}")

    b = _Builder(ctx, ftype, (W, H))
    for si, st in enumerate(stages):
        sw = f"{stages_where}/_[{si}]"
        b.stage_thresholds.append(_f32(_scalar(ctx, st, "stageThreshold", sw)))
        weaks = _items(ctx, st.find("weakClassifiers"), f"{sw}/weakClassifiers")
        if not weaks:
            raise ctx.fail(f"{sw}/weakClassifiers", "a stage needs at least one weak classifier")
        if st.find("maxWeakCount") is not None:
            n = _int_scalar(ctx, st, "maxWeakCount", sw, 1, 1 << 20)
            if n != len(weaks):
                raise ctx.fail(f"{sw}/maxWeakCount", f"says {n} weak classifiers but the stage holds {len(weaks)}")
        for wi, wk in enumerate(weaks):
            ww = f"{sw}/weakClassifiers/_[{wi}]"
            vals = _numbers(ctx, _find(ctx, wk, "internalNodes", ww), f"{ww}/internalNodes")
            leaves = _numbers(ctx, _find(ctx, wk, "leafValues", ww), f"{ww}/leafValues")
            if not vals or len(vals) % node_step:
                raise ctx.fail(f"{ww}/internalNodes", f"{len(vals)} numbers is not a whole number of {node_step}-number nodes")
            nodes = []
            for k in range(0, len(vals), node_step):
                nw = f"{ww}/internalNodes"
                left = _as_int(ctx, vals[k], nw)
                right = _as_int(ctx, vals[k + 1], nw)
                feat = _as_int(ctx, vals[k + 2], nw)
                if ftype == "LBP":
                    sub = [_as_int(ctx, v, nw, -(2**31), 2**32 - 1) for v in vals[k + 3 : k + 3 + LBP_SUBSET_WORDS]]
                    nodes.append((left, right, feat, 0.0, sub))
                else:
                    nodes.append((left, right, feat, _f32(vals[k + 3]), []))
            b.add_tree(ww, nodes, [_f32(v) for v in leaves])
        b.stage_tree_counts.append(len(weaks))

    fw = f"{where}/features"
    feats = _items(ctx, root.find("features"), fw)
    if ftype == "LBP":
        rects = np.zeros((len(feats), 1, 4), np.int32)
        for fi, fe in enumerate(feats):
            w_ = f"{fw}/_[{fi}]/rect"
            nums = _numbers(ctx, _find(ctx, fe, "rect", f"{fw}/_[{fi}]"), w_)
            if len(nums) != 4:
                raise ctx.fail(w_, f"expected x y w h, got {len(nums)} numbers")
            x, y, w, h = (_as_int(ctx, v, w_, -MAX_WINDOW, MAX_WINDOW) for v in nums)
            # an LBP feature is a 3x3 grid of w x h cells
            if w <= 0 or h <= 0:
                raise ctx.fail(w_, f"cell {x} {y} {w} {h} must have a positive size")
            _check_rect(ctx, w_, x, y, 3 * w, 3 * h, False, (W, H))
            rects[fi, 0] = (x, y, w, h)
        return b.build(ctx.path, rects, np.zeros((len(feats), 0), np.float32), np.zeros(len(feats), bool), False)

    rects = np.zeros((len(feats), 3, 4), np.int32)
    weights = np.zeros((len(feats), 3), np.float32)
    tilted = np.zeros(len(feats), bool)
    for fi, fe in enumerate(feats):
        few = f"{fw}/_[{fi}]"
        t = False
        if fe.find("tilted") is not None:
            t = bool(_int_scalar(ctx, fe, "tilted", few, 0, 1))
        tilted[fi] = t
        _read_haar_rects(ctx, fe, few, rects[fi], weights[fi], t, (W, H), old=False)
    return b.build(ctx.path, rects, weights, tilted, False)


def _read_haar_rects(
    ctx: _Ctx, fe: ET.Element, where: str, rects: np.ndarray, weights: np.ndarray, tilted: bool, win: Tuple[int, int], old: bool
) -> None:
    items = _items(ctx, fe.find("rects"), f"{where}/rects")
    if not 1 <= len(items) <= 3:
        raise ctx.fail(f"{where}/rects", f"a Haar feature has 1 to 3 rectangles, got {len(items)}")
    for ri, it in enumerate(items):
        rw = f"{where}/rects/_[{ri}]"
        nums = _numbers(ctx, it, rw)
        if len(nums) != 5:
            raise ctx.fail(rw, f"expected x y w h weight, got {len(nums)} numbers")
        x, y, w, h = (_as_int(ctx, v, rw, -MAX_WINDOW, MAX_WINDOW) for v in nums[:4])
        _check_rect(ctx, rw, x, y, w, h, tilted, win)
        wt = _f32(nums[4])
        if old and ri == 2 and abs(wt) < FLT_EPSILON:
            continue
        rects[ri] = (x, y, w, h)
        weights[ri] = wt


def _parse_old(ctx: _Ctx, root: ET.Element, where: str) -> CascadeModel:
    size = _numbers(ctx, _find(ctx, root, "size", where), f"{where}/size")
    if len(size) != 2:
        raise ctx.fail(f"{where}/size", f"expected width height, got {len(size)} numbers")
    W = _as_int(ctx, size[0], f"{where}/size", 1, MAX_WINDOW)
    H = _as_int(ctx, size[1], f"{where}/size", 1, MAX_WINDOW)
    stages_where = f"{where}/stages"
    stages = _items(ctx, root.find("stages"), stages_where)
    if not stages:
        raise ctx.fail(stages_where, "no stages")
    if len(stages) > MAX_STAGES:
        raise ctx.fail(stages_where, f"{len(stages)} stages (at most {MAX_STAGES})")
    b = _Builder(ctx, "HAAR", (W, H))
    feat_rects: List[np.ndarray] = []
    feat_weights: List[np.ndarray] = []
    feat_tilted: List[bool] = []
    for si, st in enumerate(stages):
        sw = f"{stages_where}/_[{si}]"
        b.stage_thresholds.append(_f32(_scalar(ctx, st, "stage_threshold", sw)))
        trees = _items(ctx, st.find("trees"), f"{sw}/trees")
        if not trees:
            raise ctx.fail(f"{sw}/trees", "a stage needs at least one tree")
        for ti, tr in enumerate(trees):
            tw = f"{sw}/trees/_[{ti}]"
            node_els = _items(ctx, tr, tw)
            n = len(node_els)
            nodes: List[Tuple[int, int, int, float, List[int]]] = []
            leaves: List[float] = []
            for ni, ne in enumerate(node_els):
                nw = f"{tw}/_[{ni}]"
                fe = _find(ctx, ne, "feature", nw)
                t = False
                if fe.find("tilted") is not None:
                    t = bool(_int_scalar(ctx, fe, "tilted", f"{nw}/feature", 0, 1))
                r = np.zeros((3, 4), np.int32)
                wts = np.zeros(3, np.float32)
                _read_haar_rects(ctx, fe, f"{nw}/feature", r, wts, t, (W, H), old=True)
                fidx = len(feat_rects)
                feat_rects.append(r)
                feat_weights.append(wts)
                feat_tilted.append(t)
                children = []
                for side in ("left", "right"):
                    if ne.find(f"{side}_node") is not None:
                        children.append(_int_scalar(ctx, ne, f"{side}_node", nw, 1, n - 1))
                    elif ne.find(f"{side}_val") is not None:
                        leaves.append(_f32(_scalar(ctx, ne, f"{side}_val", nw)))
                        children.append(-(len(leaves) - 1))
                    else:
                        raise ctx.fail(f"{nw}/{side}_val", f"node has neither {side}_val nor {side}_node")
                nodes.append((children[0], children[1], fidx, _f32(_scalar(ctx, ne, "threshold", nw)), []))
            b.add_tree(tw, nodes, leaves)
        b.stage_tree_counts.append(len(trees))
    nf = len(feat_rects)
    return b.build(
        ctx.path,
        np.asarray(feat_rects, np.int32).reshape(nf, 3, 4),
        np.asarray(feat_weights, np.float32).reshape(nf, 3),
        np.asarray(feat_tilted, bool).reshape(nf),
        True,
    )


def _top_node(ctx: _Ctx, tree_root: ET.Element) -> ET.Element:
    kids = [k for k in tree_root if isinstance(k.tag, str)]
    if tree_root.tag != "opencv_storage":
        raise ctx.fail(tree_root.tag, "not an OpenCV storage file (root element must be <opencv_storage>)")
    if not kids:
        raise ctx.fail("opencv_storage", "empty: no cascade inside")
    return kids[0]


def load_cascade(path: "str | os.PathLike[str]") -> CascadeModel:
    """Read and validate an OpenCV cascade XML file.

    Raises:
        TypeError: ``path`` is not a string or path.
        FileNotFoundError: no such file.
        CascadeError: the file is not a well-formed, consistent cascade; the message names the
            file and the element.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    p = os.fspath(path)
    if not os.path.isfile(p):
        if os.path.exists(p):
            raise CascadeError(f"{p}: not a regular file")
        raise FileNotFoundError(f"cascade file not found: {p}")
    ctx = _Ctx(p)
    try:
        tree = ET.parse(p)
    except ET.ParseError as e:
        line, col = e.position
        raise CascadeError(f"{p}: line {line}, column {col}: malformed XML ({e})") from None
    except (UnicodeDecodeError, ValueError, LookupError) as e:
        raise CascadeError(f"{p}: unreadable XML ({e})") from None
    top = _top_node(ctx, tree.getroot())
    where = top.tag
    if top.get("type_id") == "opencv-haar-classifier" or (top.find("size") is not None and top.find("stageType") is None):
        return _parse_old(ctx, top, where)
    return _parse_new(ctx, top, where)


def truncate_file(src: "str | os.PathLike[str]", dst: "str | os.PathLike[str]", stages: int) -> str:
    """Write the cascade of ``src`` (new traincascade layout) cut after ``stages`` stages to ``dst``, for
    tools that cannot cut a cascade themselves (``cv2.CascadeClassifier``); features are kept as they are.
    Returns ``dst``.

    Raises:
        CascadeError: ``src`` is not a new-layout cascade file. ValueError: ``stages`` < 1.
    """
    if isinstance(stages, bool) or not isinstance(stages, int) or stages < 1:
        raise ValueError(f"stages must be an int >= 1, got {stages!r}")
    path = os.fspath(src)
    try:
        tree = ET.parse(path)
    except ET.ParseError as e:
        raise CascadeError(f"{path}: not a well-formed XML file ({e})") from None
    casc = tree.getroot().find("cascade")
    seq = casc.find("stages") if casc is not None else None
    num = casc.find("stageNum") if casc is not None else None
    if casc is None or seq is None or num is None:
        raise CascadeError(f"{path}: <cascade>: not a new-layout cascade (stages and stageNum are needed)")
    kids = [k for k in seq if isinstance(k.tag, str)]
    for k in kids[stages:]:
        seq.remove(k)
    num.text = str(min(stages, len(kids)))
    tree.write(os.fspath(dst), xml_declaration=True, encoding="utf-8")
    return os.fspath(dst)
