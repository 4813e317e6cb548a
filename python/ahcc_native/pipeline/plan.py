"""A Detector's whole configuration as one text file (a *plan*), for programs without Python.

The C++ ROS node (``ahcc_ros_node``; ``ahcc ros --native`` writes its plan and starts it) reads a plan
with ``cpp/src/stream/plan.cpp`` and makes the Detector's per-frame choices itself: the ball colour
(a fixed range, the learned colour table, or indoor/outdoor by the frame's median V), the field's
lowest hue following the turf (``field_hue_floor``) and the analysis scale. The model's files are read
here, once, by the same Python code that ``Detector`` uses; the plan holds their result, so the node
runs exactly the detector that wrote it (``tests/test_plan.py`` holds the two equal frame by frame).

Format (``ahcc-plan 1``): the header line, then one ``key value ...`` line per key, ``#`` comment lines.
Arrays are ``key count v0 v1 ...``; floats are Python's ``repr`` of the value (a float32 as the double
of its exact value), which the C++ reader parses back exactly. Every key appears once:

``name`` (the rest of the line), ``stages`` (of hull hsv cascade hough), ``cascade`` (``none`` or
``HAAR|LBP WIDTH HEIGHT``, then the flat arrays of ``engine.cascade_model.CascadeModel``, truncated to
the model's stage count), ``ball`` (``fixed`` and six bounds, or ``auto SWITCH_V`` and the indoor and
outdoor bounds, widened by the tolerance), ``colour_lut`` (``none`` or ``hex`` and 32768 cells),
``field`` (six bounds), ``field_hue_floor``, the pipeline's numbers (``margin`` ... ``hough_param2``),
``candidates`` (colour not_field density enlarge max_windows compact tiles; a plan without ``tiles``
reads as 0), ``scorer`` (count, weights,
bias), ``min_score``, ``max_balls``, ``grouping``, ``box`` (``best`` or ``mean``; a plan without it
reads as ``best``), ``analysis_scale`` (0: chosen per frame size) and ``border`` (black pixels around
the frame, ``Detector(border=...)``).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any, Iterable, List, Union

import numpy as np

from .color import SWITCH_V, HsvProfile, get_profile

__all__ = ["PLAN_HEADER", "plan_text", "write_plan"]

PLAN_HEADER = "ahcc-plan 1"


def _nums(values: Iterable[Any]) -> str:
    return " ".join(repr(float(v)) if isinstance(v, (float, np.floating)) else str(int(v)) for v in values)


def _array(key: str, arr: Any, kind: str) -> str:
    a = np.asarray(arr).ravel()
    vals = [float(v) for v in a.astype(np.float64)] if kind == "f" else [int(v) for v in a.astype(np.int64)]
    return f"{key} {len(vals)}" + (" " + _nums(vals) if vals else "")


def _bounds(p: HsvProfile) -> str:
    return _nums(list(p.lower) + list(p.upper))


def plan_text(detector: Any) -> str:
    """The plan of a :class:`~ahcc_native.pipeline.detector.Detector` (see the module docstring)."""
    from .detector import Detector

    if not isinstance(detector, Detector):
        raise TypeError(f"detector must be a Detector, got {type(detector).__name__}")
    d = detector
    name = (d.model or Path(d.cascade_path).stem).replace("\n", " ")
    lines: List[str] = [PLAN_HEADER, f"# {d!r}", f"name {name}", "stages " + " ".join(d.stages)]
    clf = d._clf  # the pipeline layer's own cascade (truncated to the model's stage count)
    if clf is None:
        lines.append("cascade none")
    else:
        m = clf.model
        lbp = m.feature_type == "LBP"
        lines.append(f"cascade {m.feature_type} {m.window_size[0]} {m.window_size[1]}")
        lines += [_array("stage_thresholds", m.stage_thresholds, "f"), _array("stage_tree_counts", m.stage_tree_counts, "i"),
                  _array("tree_node_counts", m.tree_node_counts, "i"), _array("node_left", m.node_left, "i"),
                  _array("node_right", m.node_right, "i"), _array("node_feature", m.node_feature, "i"),
                  _array("node_threshold", np.zeros(0) if lbp else m.node_threshold, "f"),
                  _array("node_subset", m.node_subset if lbp else np.zeros(0), "i"),
                  _array("leaf_values", m.leaf_values, "f"),
                  _array("rects", m.rects[:, 0, :] if lbp else m.rects, "i"),
                  _array("weights", m.weights, "f"), _array("tilted", np.asarray(m.tilted, bool), "i")]
    if d.profile == "auto":
        lines.append(f"ball auto {SWITCH_V} {_bounds(get_profile('indoor', d.tolerance))} "
                     f"{_bounds(get_profile('outdoor', d.tolerance))}")
    else:
        prof = d.profile.widened(d.tolerance) if isinstance(d.profile, HsvProfile) else get_profile(d.profile, d.tolerance)
        lines.append(f"ball fixed {_bounds(prof)}")
    if d.colour_model is None:
        lines.append("colour_lut none")
    else:
        lines.append("colour_lut hex " + np.ascontiguousarray(d.colour_model.table, np.uint8).tobytes().hex())
    c, sc = d.candidates, d.scorer
    lines += [f"field {_bounds(d.field)}", f"field_hue_floor {d.field_hue_floor}", f"margin {d.margin}",
              f"min_radius {d.min_radius}", f"max_radius {d.max_radius}", f"min_blob_area {d.min_blob_area}",
              f"scale_factor {float(d.scale_factor)!r}", f"min_neighbors {d.min_neighbors}", f"num_threads {d.num_threads}",
              f"hough_param1 {float(d.hough_param1)!r}", f"hough_param2 {float(d.hough_param2)!r}",
              f"candidates {int(c.colour)} {int(c.not_field)} {float(c.density)!r} {float(c.enlarge)!r} "
              f"{float(c.max_windows)!r} {int(c.rank == 'compact')} {int(c.tiles)}",
              "scorer 0 0.0" if sc is None else f"scorer {len(sc.weights)} {_nums(float(w) for w in sc.weights)} {float(sc.bias)!r}",
              f"min_score {float(d.min_score)!r}", f"max_balls {d.max_balls}", f"grouping {d.grouping}", f"box {d.box}",
              f"analysis_scale {0 if d.analysis_scale is None else d.analysis_scale}", f"border {d.border}"]
    return "\n".join(lines) + "\n"


def write_plan(detector: Any, path: Union[str, "os.PathLike[str]"]) -> Path:
    """Write ``plan_text(detector)`` to ``path`` atomically (a temporary file beside it, then renamed)."""
    out = Path(path)
    text = plan_text(detector)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", dir=str(out.parent) or ".")
    try:
        with os.fdopen(fd, "w", encoding="ascii") as f:
            f.write(text)
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return out
