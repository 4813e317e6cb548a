"""Candidate bands: where, and at which window sizes, the ball cascade runs (``reference/candidates.py``
states the rules; ``cpp/include/ahcc/pipeline/candidates.hpp`` implements them)."""

from __future__ import annotations

import numbers
from typing import List, Sequence, Tuple

import numpy as np

from .. import _core
from .._internal.layout import rows_contiguous
from .._internal.validate import check_image, check_int

__all__ = ["RANKS", "candidate_bands", "band_boxes", "box_tiles"]

Band = Tuple[int, int, int, np.ndarray]
#: How a capped band chooses its cells: "dense" keeps the densest, "compact" those dense inside and
#: clear around (a ball, not a field line, a crowd or a shirt).
RANKS = ("dense", "compact")


def check_band_args(cand: object, min_size: object, max_size: object, density: object) -> Tuple[np.ndarray, int, int, float]:
    """The checks the native and the reference path share."""
    c = check_image("cand", cand, allow_color=False)
    lo = check_int("min_size", min_size, minimum=1)
    hi = check_int("max_size", max_size, minimum=1)
    if hi < lo:
        raise ValueError(f"max_size must be >= min_size ({lo}), got {hi}")
    if isinstance(density, (bool, np.bool_)) or not isinstance(density, (numbers.Real, np.floating, np.integer)):
        raise TypeError(f"density must be a real number, got {type(density).__name__}")
    d = float(density)
    if not 0.0 <= d <= 1.0:
        raise ValueError(f"density must be in [0, 1], got {d!r}")
    return c, lo, hi, d


def candidate_bands(cand: np.ndarray, min_size: int, max_size: int, density: float, window: int = 24,
                    scale_factor: float = 1.1, max_windows: float = 0.0, rank: str = "dense") -> List[Band]:
    """``[(min_size, max_size, step, mask), ...]``: per size band, the 0/255 mask of window centres whose
    grid cell is dense (at least ``density`` of the window around it is non-zero in ``cand``); with
    ``max_windows`` > 0, the bands' estimated cascade windows (for a ``window``-pixel cascade at
    ``scale_factor``) are capped there, each band over its share keeping its best-ranked cells:
    ``rank="dense"`` the densest, ``"compact"`` those dense inside and clear around (``RANKS``;
    ``reference/candidates.py`` states the rules)."""
    c, lo, hi, d = check_band_args(cand, min_size, max_size, density)
    w = check_int("window", window, minimum=1)
    sf = float(scale_factor)
    if not sf > 1.0:
        raise ValueError(f"scale_factor must be > 1, got {scale_factor!r}")
    mw = float(max_windows)
    if not mw >= 0.0:
        raise ValueError(f"max_windows must be >= 0, got {max_windows!r}")
    if rank not in RANKS:
        raise ValueError(f"rank must be one of {', '.join(RANKS)}, got {rank!r}")
    bands = _core.pipeline.candidate_bands(rows_contiguous(c), lo, hi, d, w, sf, mw, rank == "compact")
    return [(int(a), int(b), int(g), m) for a, b, g, m in bands]


def band_boxes(mask: np.ndarray, step: int, grow: int) -> np.ndarray:
    """int32 (N, 4) boxes of the groups of dense cells of a band mask, grown by ``grow`` and merged
    where they overlap."""
    m = check_image("mask", mask, allow_color=False)
    g = check_int("step", step, minimum=1)
    gr = check_int("grow", grow, minimum=0)
    out: np.ndarray = _core.pipeline.band_boxes(rows_contiguous(m), g, gr)
    return out


def box_tiles(mask: np.ndarray, step: int, box: Sequence[int], tile: int, grow: int) -> np.ndarray:
    """int32 (N, 4) tiles of side ``tile`` of a band box (one of :func:`band_boxes`, inside the mask),
    each the box of its own dense cells grown by ``grow`` (``reference/candidates.box_tiles``)."""
    m = check_image("mask", mask, allow_color=False)
    g = check_int("step", step, minimum=1)
    t = check_int("tile", tile, minimum=1)
    gr = check_int("grow", grow, minimum=0)
    b = np.asarray(box)
    if b.shape != (4,) or not np.issubdtype(b.dtype, np.integer):
        raise TypeError(f"box must be 4 integers x, y, w, h, got {box!r}")
    out: np.ndarray = _core.pipeline.box_tiles(rows_contiguous(m), g, b.astype(np.int32), t, gr)
    return out
