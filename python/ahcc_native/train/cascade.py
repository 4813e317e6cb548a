"""Cascade training: a replacement for ``opencv_traincascade`` (3.4 semantics), files for OpenCV 4.x.

``train_cascade(pos, neg, out)`` trains a boosted cascade and writes ``out/cascade.xml`` in OpenCV's
new layout (loaded by ``cv2.CascadeClassifier`` 4.x and ``ahcc_native.CascadeClassifier``), plus
``out/params.xml`` and one ``out/stageK.xml`` per finished stage, so that a run that is stopped
(killed, power cut) resumes at the next stage when called again with the same arguments, and ends
with the same cascade as an uninterrupted run. Every file is written atomically (temporary file and
rename): a killed run never leaves a half-written file.

What each stage does (traincascade's semantics, see ``shared/reference/opencv-cascade.md`` 16-24):

1. Positives are read from the start of the positive set; the first ``num_pos`` that the cascade
   so far accepts are kept.
2. Negatives: ``round(num_neg * pos_count / num_pos)`` windows that the cascade so far accepts,
   mined from the background images (half-window steps, scales up by sqrt(2), offsets rotating per
   pass; the reader continues where the previous stage stopped). Training stops early when the
   acceptance ratio falls to ``max_false_alarm ** stages / max_depth`` or below.
3. Boosting (GAB, DAB or RAB) of regression trees of depth ``max_depth`` (nodes need >= 10 samples)
   over every feature of the family; after each tree the stage threshold is the positive stage sum at
   index ``int((1 - min_hit_rate) * pos_count)``; trees are added until the false-alarm rate is at most
   ``max_false_alarm`` or ``max_weak`` trees. Weight trimming keeps the samples holding
   ``weight_trim_rate`` of the weight for the next tree.

A run may begin with the finished stages of another (``start``: bootstrapping, where the first stages
find the hard negatives that the later ones learn): they are taken as trained, and the reader starts
at this run's first background image.

Training feature values are normalised by ``sqrt(area*sqsum - sum^2)`` of the window shrunk by one
pixel; training trees go left when ``value <= threshold`` (the detector: ``value < threshold``).
The leaves and thresholds the trainer uses are the float32 values it writes, so the stage sums it
mines with are the ones a file reader computes. Results do not depend on ``threads``.
"""

from __future__ import annotations

import hashlib
import os
import sys
import time
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, TextIO, Tuple, Union

import numpy as np

from .samples import make_samples, read_vec, write_atomic

__all__ = ["TrainParams", "TrainResult", "StageReport", "PRESETS", "train_cascade", "cascade_xml", "features",
           "needed_positives", "max_num_pos", "load_backgrounds"]

PathLike = Union[str, "os.PathLike[str]"]
FEATURE_TYPES = ("HAAR", "LBP")
MODES = ("BASIC", "CORE", "ALL")
BOOSTS = ("GAB", "DAB", "RAB")

#: The paper's recipe: 20 stages, HAAR, minHitRate 0.995, maxFalseAlarmRate 0.5, maxDepth 3, 24x24.
PRESETS: Dict[str, Dict[str, Any]] = {
    "paper": dict(stages=20, feature="HAAR", mode="BASIC", min_hit_rate=0.995, max_false_alarm=0.5, max_depth=3,
                  width=24, height=24, boost="GAB"),
}


@dataclass(frozen=True)
class TrainParams:
    """traincascade's parameters and defaults (``num_pos`` None: the most the positives allow)."""

    stages: int = 20
    feature: str = "HAAR"
    mode: str = "BASIC"
    width: int = 24
    height: int = 24
    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.5
    weight_trim_rate: float = 0.95
    max_depth: int = 1
    max_weak: int = 100
    num_pos: Optional[int] = None
    num_neg: int = 1000
    boost: str = "GAB"

    def check(self) -> None:
        for name in ("stages", "width", "height", "max_depth", "max_weak", "num_neg"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
                raise TypeError(f"{name} must be an int, got {type(v).__name__}")
            if v < (3 if name in ("width", "height") else 1):
                raise ValueError(f"{name} must be >= {3 if name in ('width', 'height') else 1}, got {v}")
        if (self.width - 2) * (self.height - 2) > MAX_INNER_AREA:
            raise ValueError(f"width x height {self.width}x{self.height} is too large: (width - 2) * (height - 2) must be "
                             f"at most {MAX_INNER_AREA} (a window's squared-pixel sum must fit 32 bits)")
        if self.num_pos is not None and (isinstance(self.num_pos, bool) or not isinstance(self.num_pos, (int, np.integer))
                                         or self.num_pos < 1):
            raise ValueError(f"num_pos must be a positive int, got {self.num_pos!r}")
        for name in ("min_hit_rate", "max_false_alarm"):
            v = getattr(self, name)
            if not (0.0 < float(v) <= 1.0):
                raise ValueError(f"{name} must be in (0, 1], got {v}")
        if not (0.0 <= float(self.weight_trim_rate) <= 1.0):
            raise ValueError(f"weight_trim_rate must be in [0, 1], got {self.weight_trim_rate}")
        if self.feature not in FEATURE_TYPES:
            raise ValueError(f"feature must be one of {', '.join(FEATURE_TYPES)}, got {self.feature!r}")
        if self.mode not in MODES:
            raise ValueError(f"mode must be one of {', '.join(MODES)}, got {self.mode!r}")
        if self.boost not in BOOSTS:
            raise ValueError(f"boost must be one of {', '.join(BOOSTS)}, got {self.boost!r}")


@dataclass
class StageReport:
    stage: int
    weak: int
    hit_rate: float
    false_alarm: float
    acceptance: float
    num_pos: int
    num_neg: int
    seconds: float


@dataclass
class TrainResult:
    cascade: Path
    stages: List[StageReport] = field(default_factory=list)
    stop: str = ""
    seconds: float = 0.0
    resumed_from: int = 0


#: The largest (width - 2) * (height - 2): the trainer sums squared pixels of a window in 32 bits.
MAX_INNER_AREA = (2 ** 32 - 1) // (255 * 255)


def needed_positives(num_pos: int, stages: int, min_hit_rate: float) -> int:
    """Positives a run may consume: ``num_pos + (stages - 1) * (1 - min_hit_rate) * num_pos`` (rounded up),
    and at least ``num_pos + 1`` (traincascade needs numPos below the .vec count)."""
    extra = int(np.ceil((stages - 1) * (1.0 - min_hit_rate) * num_pos - 1e-9))
    return num_pos + max(extra, 1)


def max_num_pos(count: int, stages: int, min_hit_rate: float) -> int:
    """The largest ``num_pos`` that ``count`` positives allow (``needed_positives <= count``)."""
    n = int(count / (1.0 + (stages - 1) * (1.0 - min_hit_rate)))
    while n > 0 and needed_positives(n, stages, min_hit_rate) > count:
        n -= 1
    return n


def features(p: TrainParams) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rects int32 (F, 3, 4), weights float32 (F, 3), tilted bool (F,)): the feature family in traincascade's order."""
    from .. import _core

    if p.feature == "LBP":
        return _core.train.lbp_features(p.width, p.height)
    return _core.train.haar_features(p.width, p.height, MODES.index(p.mode))


# --- inputs ---------------------------------------------------------------------------------------

def _positives(pos: Any, p: TrainParams, seed: int, on_error: str = "raise", log: Optional[TextIO] = None) -> np.ndarray:
    if isinstance(pos, np.ndarray):
        if pos.dtype != np.uint8:
            raise TypeError(f"pos must have dtype uint8, got {pos.dtype}")
        if pos.ndim != 3 or pos.shape[1:] != (p.height, p.width):
            raise ValueError(f"pos must have shape (N, {p.height}, {p.width}) for the {p.width}x{p.height} window, got {pos.shape}")
        return np.ascontiguousarray(pos)
    if not isinstance(pos, (str, Path)):
        raise TypeError(f"pos must be a .vec path, a dataset path or a uint8 (N, H, W) array, got {type(pos).__name__}")
    path = Path(pos)
    if path.suffix.lower() == ".vec":
        return read_vec(path, (p.width, p.height))
    count = None if p.num_pos is None else needed_positives(p.num_pos, p.stages, p.min_hit_rate)
    return make_samples(path, (p.width, p.height), count=count, seed=seed, on_error=on_error, log=log)


def load_backgrounds(neg: Any, on_error: str = "raise", log: Optional[TextIO] = None) -> Tuple[List[np.ndarray], List[str]]:
    """Grey background images and their names from a bg file, a dataset (its ball-free images), a
    folder of images, or a list of paths / uint8 (H, W) arrays. An image that cannot be read
    (missing, truncated, undecodable) names the file (and the bg file's line): fatal with
    ``on_error="raise"``, reported on ``log`` (default stderr) and left out with ``"skip"``."""
    if on_error not in ("raise", "skip"):
        raise ValueError(f"on_error must be 'raise' or 'skip', got {on_error!r}")
    from ..data import datasets

    names: List[str] = []
    where: List[Optional[str]] = []
    arrays: List[np.ndarray] = []
    if isinstance(neg, (str, Path)):
        path = Path(neg)
        if not path.exists():
            raise FileNotFoundError(f"negatives {path} do not exist")
        try:
            ds = datasets.load(path)
        except ValueError:
            if not path.is_dir():
                raise
            files = sorted(f for f in path.iterdir() if f.suffix.lower() in datasets.IMAGE_SUFFIXES)
            if not files:
                raise ValueError(f"negatives {path}: no images in it (and no known dataset layout)") from None
            names = [str(f) for f in files]
            where = [None] * len(files)
        else:
            if ds.kind == "bg":
                lines = [f"{path}:{n}" for n, _ in datasets._data_lines(path)]
                names = [str(it.path) for it in ds.items]
                where = list(lines)
            else:
                sel = [it for it in ds.items if it.label is False or (it.label is None and len(it.boxes) == 0)]
                if not sel:
                    raise ValueError(f"negatives {path} ({ds.kind}): no image without a ball in it")
                names = [str(it.path) for it in sel]
                where = [None] * len(sel)
    else:
        for k, v in enumerate(neg):
            if isinstance(v, np.ndarray):
                if v.dtype != np.uint8 or v.ndim != 2:
                    raise TypeError(f"neg[{k}] must be a uint8 (H, W) array, got {v.dtype} {v.shape}")
                arrays.append(np.ascontiguousarray(v))
                names.append(f"neg[{k}]")
            else:
                names.append(str(v))
                where.append(None)
        if arrays and len(arrays) != len(names):
            raise TypeError("neg must hold only arrays or only paths")
        if arrays:
            return arrays, names
    images, kept = [], []
    for name, w in zip(names, where):
        try:
            images.append(datasets.read_image(name, grey=True))
            kept.append(name)
        except (FileNotFoundError, ValueError) as e:
            if on_error == "raise":
                raise type(e)(f"{w}: {e}" if w else str(e)) from None
            print(f"skipped {w + ': ' if w else ''}{e}", file=log if log is not None else sys.stderr, flush=True)
    if not images:
        raise ValueError("no background images")
    return images, kept


# --- files ----------------------------------------------------------------------------------------

def _f(v: float) -> str:
    """A float32 value as the shortest decimal that reads back to the same float32."""
    x = np.float32(v)
    for digits in range(6, 12):
        s = f"{float(x):.{digits}g}"
        if np.float32(float(s)) == x:
            return s if ("." in s or "e" in s or "n" in s) else s + "."
    return repr(float(x))


def _header_xml(p: TrainParams, stage_count: int) -> List[str]:
    lbp = p.feature == "LBP"
    out = ["  <stageType>BOOST</stageType>", f"  <featureType>{p.feature}</featureType>",
           f"  <height>{p.height}</height>", f"  <width>{p.width}</width>",
           "  <stageParams>", f"    <boostType>{p.boost}</boostType>", f"    <minHitRate>{_f(p.min_hit_rate)}</minHitRate>",
           f"    <maxFalseAlarm>{_f(p.max_false_alarm)}</maxFalseAlarm>",
           f"    <weightTrimRate>{_f(p.weight_trim_rate)}</weightTrimRate>", f"    <maxDepth>{p.max_depth}</maxDepth>",
           f"    <maxWeakCount>{p.max_weak}</maxWeakCount></stageParams>",
           "  <featureParams>", f"    <maxCatCount>{256 if lbp else 0}</maxCatCount>", "    <featSize>1</featSize>"]
    out += ([] if lbp else [f"    <mode>{p.mode}</mode>"]) + ["  </featureParams>"]
    if stage_count >= 0:
        out.append(f"  <stageNum>{stage_count}</stageNum>")
    return out


Stage = Tuple[float, List[Tuple[List[int], List[int], List[int], List[float], List[List[int]], List[float]]]]


def _stage_xml(stage: Stage, remap: Optional[Dict[int, int]], lbp: bool, indent: str) -> List[str]:
    thr, trees = stage
    out = [f"{indent}<maxWeakCount>{len(trees)}</maxWeakCount>", f"{indent}<stageThreshold>{_f(thr)}</stageThreshold>",
           f"{indent}<weakClassifiers>"]
    for left, right, feat, th, subset, leaves in trees:
        nodes = []
        for k in range(len(left)):
            fi = remap[feat[k]] if remap is not None else feat[k]
            tail = " ".join(str(int(v)) for v in subset[k]) if lbp else _f(th[k])
            nodes.append(f"{left[k]} {right[k]} {fi} {tail}")
        out += [f"{indent}  <_>", f"{indent}    <internalNodes>{'  '.join(nodes)}</internalNodes>",
                f"{indent}    <leafValues>{' '.join(_f(v) for v in leaves)}</leafValues></_>"]
    out.append(f"{indent}</weakClassifiers>")
    return out


def cascade_xml(p: TrainParams, stages: Sequence[Stage], rects: np.ndarray, weights: np.ndarray, tilted: np.ndarray) -> str:
    """The new-layout cascade XML: only the features used, renumbered in their original order."""
    lbp = p.feature == "LBP"
    used = sorted({f for _, trees in stages for t in trees for f in t[2]})
    remap = {f: i for i, f in enumerate(used)}
    lines = ['<?xml version="1.0"?>', "<opencv_storage>", '<cascade type_id="opencv-cascade-classifier">']
    lines += _header_xml(p, len(stages)) + ["  <stages>"]
    for k, st in enumerate(stages):
        lines += [f"    <!-- stage {k} -->", "    <_>"] + _stage_xml(st, remap, lbp, "      ") + ["    </_>"]
    lines += ["  </stages>", "  <features>"]
    for f in used:
        if lbp:
            x, y, w, h = (int(v) for v in rects[f, 0])
            lines.append(f"    <_>\n      <rect>{x} {y} {w} {h}</rect></_>")
        else:
            body = "".join(f"<_>{int(r[0])} {int(r[1])} {int(r[2])} {int(r[3])} {_f(wt)}</_>"
                           for r, wt in zip(rects[f], weights[f]) if wt != 0)
            lines.append(f"    <_>\n      <rects>{body}</rects>\n      <tilted>{int(tilted[f])}</tilted></_>")
    lines += ["  </features>", "</cascade>", "</opencv_storage>", ""]
    return "\n".join(lines)


def _params_xml(p: TrainParams, num_pos: int, pos_digest: str, neg_digest: str, start_digest: str = "") -> str:
    lines = ['<?xml version="1.0"?>', "<opencv_storage>", "<params>"] + _header_xml(p, -1)
    lines += ["  <ahcc>", f"    <stages>{p.stages}</stages>", f"    <numPos>{num_pos}</numPos>",
              f"    <numNeg>{p.num_neg}</numNeg>", f"    <positives>{pos_digest}</positives>",
              f"    <negatives>{neg_digest}</negatives>" + (f"<start>{start_digest}</start>" if start_digest else "")
              + "</ahcc>", "</params>", "</opencv_storage>", ""]
    return "\n".join(lines)


def _start_stages(start: Path, p: TrainParams, lbp: bool) -> List[Tuple[Stage, StageReport]]:
    """The finished stages of the run in ``start`` (at most ``p.stages``), which must share ``p``'s
    features and stage parameters."""
    pf = start / "params.xml"
    if not pf.is_file():
        raise ValueError(f"start: {start} holds no cascade run (no params.xml)")
    text = pf.read_text()
    header = "\n".join(_header_xml(p, -1))
    if header not in text:
        raise ValueError(f"start: {pf} was trained with other features or stage parameters than this run")
    out: List[Tuple[Stage, StageReport]] = []
    while (start / f"stage{len(out)}.xml").exists() and len(out) < p.stages:
        st, _, rep = _read_stage_file(start / f"stage{len(out)}.xml", len(out), lbp)
        out.append((st, rep))
    if not out:
        raise ValueError(f"start: {start} has no finished stage")
    return out


def _stage_file_xml(k: int, stage: Stage, lbp: bool, state: Tuple[Any, ...], rep: StageReport) -> str:
    lines = ['<?xml version="1.0"?>', "<opencv_storage>", f"<stage{k}>"] + _stage_xml(stage, None, lbp, "  ")
    lines += [f"</stage{k}>", "<ahccState>", f"  <negReader>{' '.join(_f(v) if isinstance(v, float) else str(v) for v in state)}</negReader>"]
    lines += [f"  <{key}>{val}</{key}>" for key, val in asdict(rep).items()]
    lines += ["</ahccState>", "</opencv_storage>", ""]
    return "\n".join(lines)


def _read_stage_file(path: Path, k: int, lbp: bool) -> Tuple[Stage, Tuple[Any, ...], StageReport]:
    try:
        root = ET.parse(path).getroot()
        st = root.find(f"stage{k}")
        state = root.find("ahccState")
        if st is None or state is None:
            raise ValueError("missing stage or state element")
        thr = float(np.float32(float(st.findtext("stageThreshold") or "")))
        trees = []
        for wc in st.find("weakClassifiers") or []:
            nums = (wc.findtext("internalNodes") or "").split()
            leaves = [float(np.float32(float(v))) for v in (wc.findtext("leafValues") or "").split()]
            per = 11 if lbp else 4
            left, right, feat, th, subset = [], [], [], [], []
            for q in range(0, len(nums), per):
                left.append(int(nums[q]))
                right.append(int(nums[q + 1]))
                feat.append(int(nums[q + 2]))
                if lbp:
                    subset.append([int(v) for v in nums[q + 3:q + 11]])
                    th.append(0.0)
                else:
                    th.append(float(np.float32(float(nums[q + 3]))))
            trees.append((left, right, feat, th, subset, leaves))
        rs = (state.findtext("negReader") or "").split()
        neg = (int(rs[0]), int(rs[1]), *(int(v) for v in rs[2:8]), float(np.float32(float(rs[8]))))
        vals = {f.name: state.findtext(f.name) for f in StageReport.__dataclass_fields__.values()}
        rep = StageReport(**{k2: (int(v) if k2 in ("stage", "weak", "num_pos", "num_neg") else float(v))  # type: ignore[arg-type]
                             for k2, v in vals.items()})
    except (ET.ParseError, ValueError, TypeError, IndexError) as e:
        raise ValueError(f"{path}: not a stage file of this trainer ({e}); delete it (and later stages) to retrain from there") from None
    return (thr, trees), neg, rep


def _digest(*arrays: np.ndarray) -> str:
    h = hashlib.sha1()
    for a in arrays:
        h.update(str(a.shape).encode())
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


# --- progress -------------------------------------------------------------------------------------

class _Progress:
    """The training log on ``stream`` (None: silent): a line per stage, and on a terminal a ``tqdm`` bar
    of the stage's weak classifiers while it trains."""

    def __init__(self, stream: Optional[TextIO], stages: int, max_weak: int) -> None:
        self.stream, self.stages, self.max_weak = stream, stages, max_weak
        self.tty = bool(stream is not None and hasattr(stream, "isatty") and stream.isatty())
        self.t0 = 0.0
        self.k = 0
        self.bar: Any = None

    def say(self, text: str) -> None:
        if self.stream is not None:
            print(text, file=self.stream, flush=True)

    def start(self, k: int) -> None:
        self.k, self.t0 = k, time.perf_counter()
        if self.tty:
            from tqdm import tqdm

            self.bar = tqdm(total=self.max_weak, desc=f"stage {k + 1:2d}/{self.stages}", unit="weak", file=self.stream,
                            leave=False, dynamic_ncols=True)

    def line(self, weak: int, hr: float, fa: float) -> str:
        return (f"stage {self.k + 1:2d}/{self.stages} weak {weak:3d}/{self.max_weak} "
                f"HR {hr:.4f} FA {fa:.4f} {time.perf_counter() - self.t0:6.1f} s")

    def update(self, weak: int, hr: float, fa: float) -> None:
        if self.bar is not None:
            self.bar.update(weak - self.bar.n)
            self.bar.set_postfix_str(f"HR {hr:.4f} FA {fa:.4f}")

    def done(self, text: str) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None
        self.say(text)


# --- training -------------------------------------------------------------------------------------

def _resolve(preset: Optional[str], overrides: Dict[str, Any]) -> TrainParams:
    base: Dict[str, Any] = {}
    if preset is not None:
        if preset not in PRESETS:
            raise ValueError(f"preset must be one of {', '.join(PRESETS)}, got {preset!r}")
        base.update(PRESETS[preset])
    base.update({k: v for k, v in overrides.items() if v is not None})
    for k in ("feature", "mode", "boost"):
        if isinstance(base.get(k), str):
            base[k] = base[k].upper()
    p = TrainParams(**base)
    p.check()
    return p


def train_cascade(pos: Any, neg: Any, out: PathLike, *, preset: Optional[str] = None, stages: Optional[int] = None,
                  feature: Optional[str] = None, mode: Optional[str] = None, width: Optional[int] = None,
                  height: Optional[int] = None, min_hit_rate: Optional[float] = None,
                  max_false_alarm: Optional[float] = None, weight_trim_rate: Optional[float] = None,
                  max_depth: Optional[int] = None, max_weak: Optional[int] = None, num_pos: Optional[int] = None,
                  num_neg: Optional[int] = None, boost: Optional[str] = None, threads: Optional[int] = None,
                  seed: int = 0, progress: Optional[TextIO] = sys.stderr,
                  on_stage: Optional[Callable[[StageReport], None]] = None, on_error: str = "raise",
                  time_budget_s: Optional[float] = None, start: Optional[PathLike] = None) -> TrainResult:
    """Train a cascade into the folder ``out`` (resuming a run found there); see the module docstring.

    Args:
        pos: a ``.vec`` file, a labelled dataset (``datasets.load``: info file, YOLO, VOC, masks; cropped
            by ``samples.make_samples`` with the paper's augmentation, seeded by ``seed``), or uint8
            (N, height, width) samples.
        neg: a bg file, a dataset (its images without balls), a folder of images, or a list of image
            paths / grey uint8 arrays.
        preset: ``"paper"`` for the paper's recipe; explicit arguments override it.
        threads: worker threads (default: all CPUs); the result does not depend on it.
        progress: where the per-stage progress bar and the summary go (None: silent).
        on_error: an input image that is missing, truncated or undecodable: ``"raise"`` (default)
            stops with its name; ``"skip"`` leaves it out and reports it (on ``progress``, or stderr).
        time_budget_s: no new stage is started after this many seconds of this call (None: no limit);
            the stages done so far are the cascade (``stop`` says so).
        start: the folder of an earlier run with the same features and stage parameters (its
            ``params.xml`` header) whose finished stages (at most ``stages``) begin this cascade, as if
            this run had trained them; its negatives' reader position is not kept, mining starts at the
            first of ``neg``. The stages are copied into ``out`` (with the reader's starting position),
            so a stopped run resumes as usual.

    Returns:
        TrainResult with the cascade path, per-stage figures and why training stopped.

    Raises:
        FileNotFoundError: a missing input file or image (named, with its line for info/bg files).
        ValueError: bad parameters, a .vec whose sample size disagrees with the window, too few
            positives for ``num_pos`` over all stages (the message says what to change), or an ``out``
            folder holding a run with other parameters.
    """
    from .. import _core

    t_start = time.perf_counter()
    p = _resolve(preset, dict(stages=stages, feature=feature, mode=mode, width=width, height=height,
                              min_hit_rate=min_hit_rate, max_false_alarm=max_false_alarm,
                              weight_trim_rate=weight_trim_rate, max_depth=max_depth, max_weak=max_weak,
                              num_pos=num_pos, num_neg=num_neg, boost=boost))
    nthreads = (os.cpu_count() or 1) if threads is None else int(threads)
    if nthreads < 1:
        raise ValueError(f"threads must be >= 1, got {threads}")
    log = progress if progress is not None else sys.stderr
    positives = _positives(pos, p, seed, on_error, log)
    count = len(positives)
    npos = p.num_pos if p.num_pos is not None else max_num_pos(count, p.stages, p.min_hit_rate)
    need = needed_positives(npos, p.stages, p.min_hit_rate)
    if npos < 1 or count < need:
        most = max_num_pos(count, p.stages, p.min_hit_rate)
        raise ValueError(
            f"{count} positives are too few for --num-pos {npos} over {p.stages} stages at --min-hit-rate "
            f"{p.min_hit_rate}: a run may consume {need} (num_pos + (stages - 1) * (1 - min_hit_rate) * num_pos); "
            + (f"pass --num-pos {most} or less, or add positives" if most >= 1 else "add positives or lower --stages"))
    backgrounds, bg_names = load_backgrounds(neg, on_error, log)
    small = [n for n, b in zip(bg_names, backgrounds) if b.shape[0] < p.height or b.shape[1] < p.width]
    if len(small) == len(backgrounds):
        raise ValueError(f"no background image is at least {p.width}x{p.height} (e.g. {small[0]})")
    rects, weights, tilted = features(p)
    lbp = p.feature == "LBP"
    trainer = _core.train.CascadeTrainer(rects, weights, tilted, lbp, p.width, p.height, BOOSTS.index(p.boost), p.min_hit_rate,
                                   p.max_false_alarm, p.weight_trim_rate, p.max_depth, p.max_weak, nthreads)
    trainer.set_backgrounds(backgrounds)
    outdir = Path(out)
    outdir.mkdir(parents=True, exist_ok=True)
    first = _start_stages(Path(start), p, lbp) if start is not None else []
    start_digest = hashlib.sha1(repr(first).encode()).hexdigest() if first else ""
    params_text = _params_xml(p, npos, _digest(positives), _digest(*backgrounds) + f"/{len(backgrounds)}", start_digest)
    pf = outdir / "params.xml"
    if pf.exists() and pf.read_text() != params_text:
        raise ValueError(f"{outdir} holds a run with other parameters or data ({pf}): pass another --out, or the same "
                         "arguments to resume it")
    write_atomic(pf, params_text.encode())
    if first and not (outdir / "stage0.xml").exists():  # the reader's position at the start of this run's images
        for k, (st, rep) in enumerate(first):
            write_atomic(outdir / f"stage{k}.xml", _stage_file_xml(k, st, lbp, trainer.neg_state(), rep).encode())
    result = TrainResult(cascade=outdir / "cascade.xml")
    done: List[Stage] = []
    while (outdir / f"stage{len(done)}.xml").exists() and len(done) < p.stages:
        st, state, rep = _read_stage_file(outdir / f"stage{len(done)}.xml", len(done), lbp)
        trainer.add_stage(st)
        trainer.set_neg_state(state)
        done.append(st)
        result.stages.append(rep)
    result.resumed_from = len(done)
    bar = _Progress(progress, p.stages, p.max_weak)
    bar.say(f"ahcc train: {p.feature}{'' if lbp else ' ' + p.mode} {p.width}x{p.height}, {len(rects)} features, "
            f"{p.boost} maxDepth {p.max_depth}, {count} positives (num_pos {npos}), {len(backgrounds)} background images, "
            f"{nthreads} thread(s)" + (f"; resuming after stage {len(done)}" if done else ""))
    min_acceptance = p.max_false_alarm ** p.stages / p.max_depth
    stop = f"{p.stages} stages trained"
    for k in range(len(done), p.stages):
        if time_budget_s is not None and done and time.perf_counter() - t_start > time_budget_s:
            stop = f"time budget: {time.perf_counter() - t_start:.0f} s > {time_budget_s:.0f} s before stage {k}"
            break
        bar.start(k)
        t0 = time.perf_counter()
        ok = np.flatnonzero(trainer.passes(positives))
        take = ok[:npos]
        if len(take) == 0:
            stop = f"stage {k}: no positive passes the cascade"
            break
        nneg = int(np.rint(p.num_neg * len(take) / npos))
        negs, consumed = trainer.mine(nneg, min_acceptance)
        acceptance = len(negs) / consumed if consumed else 0.0
        if consumed and acceptance <= min_acceptance:
            stop = (f"stage {k}: negative acceptance ratio {acceptance:.3g} <= {min_acceptance:.3g} "
                    "(required leaf false-alarm rate reached)")
            break
        if len(negs) == 0:
            stop = f"stage {k}: no negative window passes the cascade (background images exhausted)"
            break
        if len(take) < npos:
            bar.say(f"note: stage {k} has {len(take)} positives, fewer than num_pos {npos} (the positives ran out)")
        state = trainer.neg_state()
        stage, hr, fa = trainer.train_stage(np.ascontiguousarray(positives[take]), negs, bar.update if bar.tty else None)
        rep = StageReport(k, len(stage[1]), float(hr), float(fa), float(acceptance), int(len(take)), int(len(negs)),
                          round(time.perf_counter() - t0, 3))
        bar.done(bar.line(rep.weak, hr, fa) + f"  pos {len(take)}/{int(take[-1]) + 1} "
                 f"neg {len(negs)} acc {acceptance:.3g}")
        write_atomic(outdir / f"stage{k}.xml", _stage_file_xml(k, stage, lbp, state, rep).encode())
        done.append(stage)
        result.stages.append(rep)
        write_atomic(result.cascade, cascade_xml(p, done, rects, weights, tilted).encode())
        if on_stage is not None:
            on_stage(rep)
    if done:
        write_atomic(result.cascade, cascade_xml(p, done, rects, weights, tilted).encode())
    result.stop = stop
    result.seconds = round(time.perf_counter() - t_start, 3)
    _summary(bar, result)
    if not done:
        raise ValueError(f"no stage could be trained: {stop}")
    return result


def _summary(bar: _Progress, r: TrainResult) -> None:
    bar.say(f"summary: {len(r.stages)} stages, {sum(s.weak for s in r.stages)} weak classifiers; stopped: {r.stop}")
    bar.say(" stage  weak  hit rate  false alarm  neg acceptance    seconds")
    for s in r.stages:
        bar.say(f" {s.stage:5d} {s.weak:5d}  {s.hit_rate:8.4f}  {s.false_alarm:11.4f}  {s.acceptance:14.3g} {s.seconds:10.1f}")
    bar.say(f"cascade: {r.cascade} ({r.seconds:.1f} s this run"
            + (f", resumed after stage {r.resumed_from}" if r.resumed_from else "") + ")")
