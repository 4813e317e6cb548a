"""Model bundles: one folder with everything a ball detector needs, loaded by name or by path.

A bundle is a folder holding ``model.json`` and the files it names (the cascade, the list of the
images it was fitted on). ``ahcc fit`` writes one; the bundled models are bundles too. Every place
that takes a model (``Detector(model=...)``, ``detect(frame, model=...)``, ``ahcc detect --model``,
``ahcc eval --model``, ``ahcc ros --model``) takes a bundled model's name, a bundle folder (or its
``model.json``), or a bare cascade XML file (run with the default pipeline parameters).

``model.json`` (``"format": "ahcc-model/1"``):

``name``, ``description``
``cascade``        the cascade XML file, relative to the folder; ``cascade_stages``: how many of its
                   stages run (null: all) -- the stage count is part of the operating point
``profiles``       ``ball``: ``"auto"``, a ``PROFILES`` name or ``{"name", "lower", "upper"}``;
                   ``field``: a name or such a box
``colour_model``   null, or ``{"file": "colour.lut", "threshold": t}``: a learned ball colour
                   (``colour_model.ColourModel``) that takes the ball profile's place in the pipeline
``candidates``     the candidate rule: ``colour`` and ``not_field`` (which pixels are candidates),
                   ``density`` (the share of a window that must be candidates), ``enlarge`` (the
                   largest enlargement of crops for balls smaller than the cascade's window),
                   ``max_windows``, ``rank`` and ``tiles`` (``CandidateRule``)
``pipeline``       ``stages`` (a subset of hull, hsv, cascade, hough), ``grouping`` (``"opencv"``:
                   cv2.groupRectangles; ``"greedy"``: groups without chains, and one detection per
                   ball: of two that overlap by IoU >= 0.5, or of which one holds the other's centre, only
                   the better one), ``box`` (with greedy grouping, a ball's box: ``"best"``, its
                   best-scored window, what a bundle without the key means; ``"mean"``, the
                   score-weighted mean of its windows) and the Detector's numbers:
                   scale_factor, min_neighbors, min_radius, max_radius, margin, min_blob_area,
                   hough_param1, hough_param2, tolerance, and ``field_hue_floor`` (0: the field
                   profile as it is; else each frame's field profile starts at the frame's turf
                   hue - 4 when that is lower, but not below this floor: ``Detector.field_profile``),
                   and ``border`` (0: none; else the frame is scanned with this many black pixels
                   around it, so that a ball cut by the frame's edge is found: ``Detector.detect``)
``score``          null (the plain score) or ``{"weights": [10 numbers], "bias": b}``: the learned
                   score ``sigmoid(bias + weights . features)`` over ``SCORE_FEATURES``
``max_balls``      at most this many balls per frame (0: no limit); ``min_score``: the threshold
``data``           what it was trained on: ``sets``, ``licences``, ``split``
``validation``     figures on the validation split carved from the training data
``fit``            the recipe's settings and timings; ``trained_on``: a file listing every image
                   used for training or tuning (``name sha1`` per line), so that ``ahcc eval`` can
                   refuse to score a model on them

Errors: a missing file raises FileNotFoundError naming it; anything malformed raises
:class:`BundleError` (a ValueError) naming the file and the key.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
import tempfile
from dataclasses import dataclass, field as dc_field, replace
from pathlib import Path
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

from .candidates import RANKS
from .color import PROFILES, HsvProfile

__all__ = ["FORMAT", "BUNDLE_FILE", "SCORE_FEATURES", "MAX_BORDER", "BundleError", "CandidateRule", "Scorer", "ModelBundle",
           "load_bundle", "write_bundle", "resolve_model", "file_digest", "read_trained_on"]

FORMAT = "ahcc-model/1"
BUNDLE_FILE = "model.json"
PIPELINE_STAGES = ("hull", "hsv", "cascade", "hough")
GROUPINGS = ("opencv", "greedy")
#: A ball's box with greedy grouping (``pipeline.box``): its best-scored window, or the score-weighted
#: mean of its windows (``detector.mean_window``).
BOXES = ("best", "mean")
#: The features of the learned score, in order (``cpp/include/ahcc/pipeline/pipeline.hpp``, score_features).
SCORE_FEATURES = ("log_neighbours", "ball_disc", "ball_ring", "field_disc", "field_ring", "grey_contrast",
                  "grey_std", "log_width", "centre_y", "hough_support")
#: The widest black border a Detector scans around the frame (``pipeline.border``; plan.cpp's limit too).
MAX_BORDER = 512
#: The Detector's numeric parameters a bundle may set, with their defaults.
PARAM_DEFAULTS: Dict[str, Any] = {"scale_factor": 1.1, "min_neighbors": 3, "min_radius": 6, "max_radius": 160,
                                  "margin": 16, "min_blob_area": 12, "hough_param1": 100.0, "hough_param2": 15.0,
                                  "tolerance": 0.0, "grouping": "opencv", "box": "best",
                                  "field_hue_floor": 0, "border": 0}
PathLike = Union[str, "os.PathLike[str]"]


class BundleError(ValueError):
    """A malformed model bundle; the message names the file and the key."""


@dataclass(frozen=True)
class CandidateRule:
    """Which pixels are candidates and how a window qualifies (``cpp/include/ahcc/pipeline/candidates.hpp``).

    ``colour``: the ball's colour; ``not_field``: anything but the field's colour (white and
    patterned balls); the candidates are their union, inside the field hull when the hull stage runs.
    A window is scanned when at least ``density`` of its pixels (measured per size band on a grid) are
    candidates. Windows smaller than the cascade's window are scanned on crops enlarged up to
    ``enlarge`` times (1: not at all). ``max_windows`` caps the cascade windows a frame may cost (0: no
    cap), so that a frame full of candidate colour stays fast; ``rank`` says which cells a capped band
    keeps: ``"dense"`` (the default, and what a bundle without the key means) the densest, ``"compact"``
    those dense inside and clear around (a ball rather than a field line, a crowd or a shirt).
    ``tiles``: a group of candidate cells whose box is longer than 12 times the largest size an
    enlarged crop serves (a far ball on a field line or a robot joins them into one group) is cut into
    tiles of 4 times that size, each enlarged on its own (``candidates.box_tiles``); without it
    (the default, and what a bundle without the key means) such a group is not enlarged.
    """

    colour: bool = True
    not_field: bool = False
    density: float = 0.05
    enlarge: float = 1.0
    max_windows: float = 0.0
    rank: str = "dense"
    tiles: bool = False

    def __post_init__(self) -> None:
        for k in ("colour", "not_field", "tiles"):
            if not isinstance(getattr(self, k), bool):
                raise TypeError(f"candidates.{k} must be a bool, got {type(getattr(self, k)).__name__}")
        if not (self.colour or self.not_field):
            raise ValueError("candidates: colour or not_field must be true (no pixel would be a candidate)")
        for k, lo, hi in (("density", 0.0, 1.0), ("enlarge", 1.0, 8.0), ("max_windows", 0.0, 1e9)):
            v = getattr(self, k)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not (lo <= float(v) <= hi):
                raise ValueError(f"candidates.{k} must be a number in [{lo}, {hi}], got {v!r}")
            object.__setattr__(self, k, float(v))
        if self.rank not in RANKS:
            raise ValueError(f"candidates.rank must be one of {', '.join(RANKS)}, got {self.rank!r}")

    def as_dict(self) -> Dict[str, Any]:
        return {"colour": self.colour, "not_field": self.not_field, "density": self.density, "enlarge": self.enlarge,
                "max_windows": self.max_windows, "rank": self.rank, "tiles": self.tiles}


@dataclass(frozen=True)
class Scorer:
    """The learned score of a ball: ``sigmoid(bias + sum(weights * features))`` (``SCORE_FEATURES``)."""

    weights: Tuple[float, ...]
    bias: float

    def __post_init__(self) -> None:
        w = tuple(float(v) for v in self.weights)
        if len(w) != len(SCORE_FEATURES) or not all(math.isfinite(v) for v in w) or not math.isfinite(float(self.bias)):
            raise ValueError(f"score must have {len(SCORE_FEATURES)} finite weights and a finite bias, got {self.weights!r}")
        object.__setattr__(self, "weights", w)
        object.__setattr__(self, "bias", float(self.bias))

    def as_dict(self) -> Dict[str, Any]:
        return {"features": list(SCORE_FEATURES), "weights": list(self.weights), "bias": self.bias}


@dataclass(frozen=True)
class ModelBundle:
    """A loaded bundle (see the module docstring). ``path`` is its folder (None for a bare cascade)."""

    name: str
    cascade: Path
    cascade_stages: Optional[int] = None
    ball: Union[str, HsvProfile] = "auto"
    field: HsvProfile = PROFILES["field"]
    candidates: CandidateRule = CandidateRule()
    stages: Tuple[str, ...] = PIPELINE_STAGES
    params: Dict[str, Any] = dc_field(default_factory=lambda: dict(PARAM_DEFAULTS))
    scorer: Optional[Scorer] = None
    colour: Optional[Any] = None
    max_balls: int = 0
    min_score: float = 0.0
    record: Dict[str, Any] = dc_field(default_factory=dict)
    path: Optional[Path] = None

    def with_(self, **changes: Any) -> "ModelBundle":
        """A copy with some fields changed."""
        return replace(self, **changes)


# --- reading --------------------------------------------------------------------------------------

def _profile(where: str, v: Any, allow_auto: bool) -> Union[str, HsvProfile]:
    if isinstance(v, str):
        if (allow_auto and v == "auto") or v in PROFILES:
            return v if v == "auto" else PROFILES[v]
        raise BundleError(f"{where}: unknown profile {v!r} (expected 'auto', one of {', '.join(sorted(PROFILES))}, or a box)")
    if isinstance(v, dict):
        try:
            return HsvProfile(str(v.get("name", "bundle")), tuple(v["lower"]), tuple(v["upper"]))
        except (KeyError, TypeError, ValueError) as e:
            raise BundleError(f"{where}: expected {{'lower': [H, S, V], 'upper': [H, S, V]}} ({e})") from None
    raise BundleError(f"{where}: expected a profile name or a box, got {type(v).__name__}")


def _number(where: str, v: Any, lo: float, hi: float, integer: bool = False) -> Any:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or (integer and not isinstance(v, int)):
        raise BundleError(f"{where}: expected {'an int' if integer else 'a number'}, got {v!r}")
    if not (lo <= v <= hi):
        raise BundleError(f"{where}: must be in [{lo}, {hi}], got {v!r}")
    return int(v) if integer else float(v)


_PARAM_RANGES = {"scale_factor": (1.0001, 10.0, False), "min_neighbors": (0, 1000, True), "min_radius": (1, 100000, True),
                 "max_radius": (1, 1000000, True), "margin": (0, 1024, True), "min_blob_area": (1, 10**9, True),
                 "hough_param1": (1.0, 1e6, False), "hough_param2": (1.0, 1e6, False), "tolerance": (0.0, 1.0, False),
                 "field_hue_floor": (0, 179, True), "border": (0, MAX_BORDER, True)}


def load_bundle(path: PathLike) -> ModelBundle:
    """The bundle in folder ``path`` (or whose ``model.json`` is ``path``), checked (module docstring).

    The cascade file must exist; it is parsed when a Detector loads it.
    """
    p = Path(path)
    f = p / BUNDLE_FILE if p.is_dir() else p
    if not f.is_file():
        raise FileNotFoundError(f"model bundle {p}: {f.name} does not exist" if p.is_dir() else f"model bundle {f} does not exist")
    try:
        doc = json.loads(f.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise BundleError(f"model bundle {f}: not valid JSON ({e})") from None
    if not isinstance(doc, dict):
        raise BundleError(f"model bundle {f}: expected a JSON object")
    if doc.get("format") != FORMAT:
        raise BundleError(f"model bundle {f}: format: expected {FORMAT!r}, got {doc.get('format')!r}")
    w = f"model bundle {f}"

    def need(key: str, kind: Any) -> Any:
        if key not in doc:
            raise BundleError(f"{w}: {key}: missing")
        if not isinstance(doc[key], kind):
            raise BundleError(f"{w}: {key}: expected {getattr(kind, '__name__', kind)}, got {type(doc[key]).__name__}")
        return doc[key]

    name = need("name", str)
    casc = need("cascade", str)
    cascade = (f.parent / casc).resolve()
    if not cascade.is_file():
        raise FileNotFoundError(f"{w}: cascade file {cascade} does not exist")
    stages_n = doc.get("cascade_stages")
    if stages_n is not None:
        stages_n = _number(f"{w}: cascade_stages", stages_n, 1, 100000, integer=True)
    prof = need("profiles", dict)
    ball = _profile(f"{w}: profiles.ball", prof.get("ball", "auto"), True)
    fld = _profile(f"{w}: profiles.field", prof.get("field", "field"), False)
    assert isinstance(fld, HsvProfile)
    cand = need("candidates", dict)
    try:
        rule = CandidateRule(**{k: cand[k] for k in ("colour", "not_field", "density", "enlarge", "max_windows", "rank", "tiles")
                                if k in cand})
    except (TypeError, ValueError) as e:
        raise BundleError(f"{w}: candidates: {e}") from None
    pipe = need("pipeline", dict)
    st = pipe.get("stages", list(PIPELINE_STAGES))
    if not isinstance(st, list) or not all(isinstance(s, str) and s in PIPELINE_STAGES for s in st) or not st:
        raise BundleError(f"{w}: pipeline.stages: expected a list of {', '.join(PIPELINE_STAGES)}, got {st!r}")
    if "cascade" not in st and "hsv" not in st:
        raise BundleError(f"{w}: pipeline.stages: must include 'cascade' or 'hsv', got {st!r}")
    params = dict(PARAM_DEFAULTS)
    for k, v in pipe.items():
        if k == "stages":
            continue
        if k == "grouping":
            if v not in GROUPINGS:
                raise BundleError(f"{w}: pipeline.grouping: expected one of {', '.join(GROUPINGS)}, got {v!r}")
            params[k] = v
            continue
        if k == "box":
            if v not in BOXES:
                raise BundleError(f"{w}: pipeline.box: expected one of {', '.join(BOXES)}, got {v!r}")
            params[k] = v
            continue
        if k not in _PARAM_RANGES:
            raise BundleError(f"{w}: pipeline.{k}: unknown parameter (known: grouping, box, {', '.join(_PARAM_RANGES)})")
        lo, hi, integer = _PARAM_RANGES[k]
        params[k] = _number(f"{w}: pipeline.{k}", v, lo, hi, integer)
    if params["max_radius"] < params["min_radius"]:
        raise BundleError(f"{w}: pipeline.max_radius must be >= min_radius ({params['min_radius']})")
    sc = doc.get("score")
    scorer = None
    if sc is not None:
        if not isinstance(sc, dict) or "weights" not in sc or "bias" not in sc:
            raise BundleError(f"{w}: score: expected null or {{'weights': [...], 'bias': b}}")
        if sc.get("features", list(SCORE_FEATURES)) != list(SCORE_FEATURES):
            raise BundleError(f"{w}: score.features: expected {list(SCORE_FEATURES)}")
        try:
            scorer = Scorer(tuple(sc["weights"]), sc["bias"])
        except (TypeError, ValueError) as e:
            raise BundleError(f"{w}: score: {e}") from None
    colour = None
    cm = doc.get("colour_model")
    if cm is not None:
        from .colour_model import load_colour_model

        if not isinstance(cm, dict) or not isinstance(cm.get("file"), str):
            raise BundleError(f"{w}: colour_model: expected null or {{'file': ..., 'threshold': t}}")
        t = _number(f"{w}: colour_model.threshold", cm.get("threshold"), 1, 255, integer=True)
        colour = load_colour_model(f.parent / cm["file"], t, str(cm.get("name", "learned")))
    max_balls = _number(f"{w}: max_balls", doc.get("max_balls", 0), 0, 10**6, integer=True)
    min_score = _number(f"{w}: min_score", doc.get("min_score", 0.0), -1e12, 1e12)
    record = {k: v for k, v in doc.items() if k in ("description", "data", "validation", "fit", "trained_on")}
    trained = record.get("trained_on")
    if trained is not None and (not isinstance(trained, str) or not (f.parent / trained).is_file()):
        raise FileNotFoundError(f"{w}: trained_on file {f.parent / str(trained)} does not exist")
    return ModelBundle(name, cascade, stages_n, ball, fld, rule, tuple(s for s in PIPELINE_STAGES if s in st), params,
                       scorer, colour, max_balls, min_score, record, f.parent.resolve())


def read_trained_on(bundle: ModelBundle) -> Dict[str, str]:
    """``{sha1: file name}`` of the images the bundle was fitted on (empty when it records none)."""
    name = bundle.record.get("trained_on")
    if not name or bundle.path is None:
        return {}
    out: Dict[str, str] = {}
    f = bundle.path / str(name)
    for n, line in enumerate(f.read_text().splitlines(), 1):
        parts = line.rsplit(" ", 1)
        if len(parts) != 2 or len(parts[1]) != 40:
            raise BundleError(f"{f}:{n}: expected 'name sha1', got {line[:80]!r}")
        out[parts[1]] = parts[0]
    return out


def file_digest(path: PathLike) -> str:
    """The SHA-1 of a file's bytes (how a bundle names the images it was fitted on)."""
    h = hashlib.sha1()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


# --- writing --------------------------------------------------------------------------------------

def _profile_doc(p: Union[str, HsvProfile]) -> Any:
    if isinstance(p, str):
        return p
    return {"name": p.name, "lower": list(p.lower), "upper": list(p.upper)}


def bundle_doc(b: ModelBundle, cascade_name: str = "cascade.xml") -> Dict[str, Any]:
    """The ``model.json`` document of ``b``."""
    doc: Dict[str, Any] = {"format": FORMAT, "name": b.name}
    if "description" in b.record:
        doc["description"] = b.record["description"]
    doc.update({"cascade": cascade_name, "cascade_stages": b.cascade_stages,
                "profiles": {"ball": _profile_doc(b.ball), "field": _profile_doc(b.field)},
                "candidates": b.candidates.as_dict(),
                "pipeline": {"stages": list(b.stages), **b.params},
                "score": None if b.scorer is None else b.scorer.as_dict(),
                "colour_model": None if b.colour is None else {"file": "colour.lut", "threshold": b.colour.threshold,
                                                              "name": b.colour.name},
                "max_balls": b.max_balls, "min_score": b.min_score})
    for k in ("data", "validation", "fit", "trained_on"):
        if k in b.record:
            doc[k] = b.record[k]
    return doc


def write_bundle(out: PathLike, b: ModelBundle, extra_files: Optional[Mapping[str, bytes]] = None) -> Path:
    """Write ``b`` as a bundle folder ``out`` atomically: everything goes to a temporary folder beside
    it, which then replaces ``out`` in one rename (a run that is killed leaves ``out`` as it was).

    The cascade is copied in as ``cascade.xml``; ``extra_files`` (name -> bytes: the report, the
    training list) are written beside it. Returns the folder.
    """
    dst = Path(out)
    parent = dst.resolve().parent
    parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{dst.name}.", suffix=".tmp", dir=str(parent)))
    try:
        shutil.copyfile(b.cascade, tmp / "cascade.xml")
        if b.colour is not None:
            b.colour.save(tmp / "colour.lut")
        for name, data in (extra_files or {}).items():
            target = tmp / name
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
        (tmp / BUNDLE_FILE).write_text(json.dumps(bundle_doc(b), indent=1) + "\n")
        for f in tmp.rglob("*"):
            if f.is_file():
                with open(f, "rb") as fh:
                    os.fsync(fh.fileno())
        os.chmod(tmp, 0o755)
        old = None
        if dst.exists():
            old = parent / f".{dst.name}.old-{os.getpid()}"
            os.replace(dst, old)
        os.replace(tmp, dst)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return dst


# --- by name or path ------------------------------------------------------------------------------

def resolve_model(model: Union[str, PathLike, ModelBundle, None]) -> ModelBundle:
    """A bundle from a bundled model's name (``ahcc_native.models()``), a bundle folder or its
    ``model.json``, or a bare cascade XML file (default pipeline parameters); None: the default model.

    Raises:
        TypeError: not a str, path or ModelBundle.
        FileNotFoundError: neither a bundled name nor an existing file or folder (lists the names).
    """
    from .registry import DEFAULT_MODEL_NAME, model_bundle, models

    if isinstance(model, ModelBundle):
        return model
    if model is None:
        default: ModelBundle = model_bundle(DEFAULT_MODEL_NAME)
        return default
    if not isinstance(model, (str, os.PathLike)):
        raise TypeError(f"model must be a bundled model's name or a path, got {type(model).__name__}")
    s = os.fspath(model)
    known = [m.name for m in models()]
    if isinstance(model, str) and s in known:
        named: ModelBundle = model_bundle(s)
        return named
    p = Path(s)
    if p.is_dir() or p.suffix.lower() == ".json":
        return load_bundle(p)
    if p.is_file():
        if p.suffix.lower() != ".xml":
            raise BundleError(f"model {s}: expected a bundle folder, its {BUNDLE_FILE}, or a cascade .xml file")
        return ModelBundle(p.stem, p.resolve())
    raise FileNotFoundError(f"model {s!r}: neither a bundled model ({', '.join(known)}) nor an existing bundle "
                            "folder or cascade file")
