"""A learned ball colour: a look-up table over quantised BGR (``cpp/include/ahcc/pipeline/colour_lut.hpp``).

The table has one cell per 32-level quantisation of B, G and R (the top five bits of each, cell
``(b >> 3) * 1024 + (g >> 3) * 32 + (r >> 3)``). A :class:`ColourModel` holds, per cell, the
probability that a pixel of that colour belongs to a ball (0..255, learned from labelled frames by
``calibrate.learn_colour_model``) and a threshold: a pixel is ball-coloured when its cell's
probability is at least the threshold. An HSV box (``HsvProfile``) can only take a convex block of
colours; the table takes the shape the labelled balls have (a yellow ball's lit and shaded sides
without the beige wall between), so the candidates it gives are fewer for the same recall.
A table can also take an HSV box in (:meth:`ColourModel.with_box`): the union of the two, for balls
whose colour is partly their own (a tinted patch) and partly what lines and robots share (white).

On disk (a model bundle's ``colour.lut``): the 32,768 probability bytes, cell order.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Union

import numpy as np

__all__ = ["LUT_CELLS", "ColourModel", "load_colour_model", "colour_cells", "box_cells"]

LUT_CELLS = 32 * 32 * 32
PathLike = Union[str, "os.PathLike[str]"]


def box_cells(box: Any) -> np.ndarray:
    """bool (32768,): the table cells that lie mostly in the HSV box ``box`` (an ``HsvProfile``): at
    least half of the cell's 512 colours inside, by the box's own ``mask``."""
    a = np.arange(1 << 24, dtype=np.uint32)
    every = np.stack([a >> 16, (a >> 8) & 255, a & 255], -1).astype(np.uint8).reshape(4096, 4096, 3)
    inside = (box.mask(every) > 0).reshape(32, 8, 32, 8, 32, 8).sum(axis=(1, 3, 5))  # B, G, R cells
    out: np.ndarray = inside.ravel() >= 256
    return out


def colour_cells(bgr: np.ndarray) -> np.ndarray:
    """The table cell of every pixel of a uint8 (H, W, 3) BGR image: int64 (H, W)."""
    b = bgr.astype(np.int64) >> 3
    out: np.ndarray = (b[..., 0] << 10) | (b[..., 1] << 5) | b[..., 2]
    return out


@dataclass(frozen=True, eq=False)
class ColourModel:
    """Per-cell ball probabilities (uint8 (32768,), 0..255) and the threshold (1..255) of the mask."""

    probabilities: np.ndarray
    threshold: int
    name: str = "learned"

    def __post_init__(self) -> None:
        p = np.asarray(self.probabilities)
        if p.dtype != np.uint8 or p.shape != (LUT_CELLS,):
            raise ValueError(f"probabilities must be uint8 of shape ({LUT_CELLS},), got {p.dtype} {p.shape}")
        if isinstance(self.threshold, bool) or not isinstance(self.threshold, (int, np.integer)) or not 1 <= self.threshold <= 255:
            raise ValueError(f"threshold must be an int in 1..255, got {self.threshold!r}")
        object.__setattr__(self, "probabilities", np.ascontiguousarray(p))
        object.__setattr__(self, "threshold", int(self.threshold))
        table = np.ascontiguousarray((p >= self.threshold).astype(np.uint8))
        table.setflags(write=False)
        object.__setattr__(self, "_table", table)

    @property
    def table(self) -> np.ndarray:
        """uint8 (32768,): 1 where a cell is ball colour."""
        t: np.ndarray = getattr(self, "_table")
        return t

    def with_threshold(self, threshold: int) -> "ColourModel":
        return ColourModel(self.probabilities, threshold, self.name)

    def with_box(self, box: Any, name: str = "") -> "ColourModel":
        """This table joined with an HSV box (an ``HsvProfile``): every cell whose colours lie mostly in
        the box (``box_cells``) gets probability 255, so that it is ball colour at any threshold; the
        other cells keep theirs. The union is in the table itself (``colour.lut`` needs nothing more)."""
        return ColourModel(np.where(box_cells(box), np.uint8(255), self.probabilities), self.threshold,
                           name or self.name)

    def mask(self, frame: np.ndarray) -> np.ndarray:
        """uint8 (H, W), 255 where ``frame`` (BGR) has ball colour."""
        from .. import _core
        from .._internal.layout import rows_contiguous
        from .._internal.validate_hsv import check_frame

        return _core.pipeline.colour_lut_mask(rows_contiguous(check_frame("frame", frame)), self.table)

    def save(self, path: PathLike) -> None:
        Path(path).write_bytes(self.probabilities.tobytes())


def load_colour_model(path: PathLike, threshold: int, name: str = "learned") -> ColourModel:
    """The colour model in ``path`` (32,768 bytes) with ``threshold``.

    Raises:
        FileNotFoundError: no such file. ValueError: not 32,768 bytes, or a bad threshold (naming the file).
    """
    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"colour model {p} does not exist")
    data = p.read_bytes()
    if len(data) != LUT_CELLS:
        raise ValueError(f"colour model {p}: expected {LUT_CELLS} bytes (one per colour cell), got {len(data)}")
    try:
        return ColourModel(np.frombuffer(data, np.uint8).copy(), threshold, name)
    except ValueError as e:
        raise ValueError(f"colour model {p}: {e}") from None
