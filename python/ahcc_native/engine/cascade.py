"""The native cascade classifier: OpenCV's cascade files, OpenCV 4.x's detections."""

from __future__ import annotations

import os
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np

from .. import _core
from .._internal.layout import rows_contiguous
from .._internal.validate import check_image, check_int, check_mask, check_scale_factor, check_size
from .cascade_model import CascadeModel, load_cascade

__all__ = ["CascadeClassifier"]

PathLike = Union[str, "os.PathLike[str]"]


def _core_cascade(m: CascadeModel) -> "_core.engine.Cascade":
    lbp = m.feature_type == "LBP"
    return _core.engine.Cascade(
        m.feature_type,
        m.window_size[0],
        m.window_size[1],
        m.stage_thresholds,
        m.stage_tree_counts,
        m.tree_node_counts,
        m.node_left,
        m.node_right,
        m.node_feature,
        m.node_threshold if not lbp else np.zeros(0, np.float32),
        np.ascontiguousarray(m.node_subset, np.int32).ravel() if lbp else np.zeros(0, np.int32),
        m.leaf_values,
        np.ascontiguousarray(m.rects[:, 0, :] if lbp else m.rects, np.int32).ravel(),
        np.ascontiguousarray(m.weights, np.float32).ravel(),
        np.ascontiguousarray(m.tilted, bool),
    )


class CascadeClassifier:
    """A boosted Haar or LBP cascade read from an OpenCV XML file (new or old layout).

    ``detect_multi_scale`` returns exactly the rectangles of OpenCV 4.x's
    ``cv2.CascadeClassifier.detectMultiScale`` (CPU path) for the same image and parameters,
    as a set; their order may differ. One classifier may be used from several threads at once:
    the GIL is released while pixels are processed.

    Args:
        path: the cascade XML file.
        stages: run only the first ``stages`` stages (None: all of them); a model bundle's stage
            count is part of its operating point (``CascadeModel.truncated``).

    Raises:
        FileNotFoundError: no such file.
        CascadeError: the file is malformed; the message names the file and the element.
        ValueError: ``stages`` outside ``1 ..`` the file's stage count.
    """

    def __init__(self, path: PathLike, stages: Optional[int] = None) -> None:
        model = load_cascade(path)
        self._model = model if stages is None else model.truncated(stages)
        self._impl = _core_cascade(self._model)

    @property
    def path(self) -> str:
        return self._model.path

    @property
    def model(self) -> CascadeModel:
        """The parsed model (flat arrays)."""
        return self._model

    @property
    def window_size(self) -> Tuple[int, int]:
        """The training window ``(width, height)``."""
        return self._model.window_size

    @property
    def feature_type(self) -> str:
        """``"HAAR"`` or ``"LBP"``."""
        return self._model.feature_type

    @property
    def num_stages(self) -> int:
        return self._model.num_stages

    def __repr__(self) -> str:
        w, h = self.window_size
        return f"CascadeClassifier({self.path!r}, {self.feature_type}, {w}x{h}, {self.num_stages} stages)"

    def detect_multi_scale(
        self,
        image: np.ndarray,
        scale_factor: float = 1.1,
        min_neighbors: int = 3,
        min_size: Sequence[int] = (0, 0),
        max_size: Sequence[int] = (0, 0),
        mask: Optional[np.ndarray] = None,
        num_threads: int = 1,
    ) -> np.ndarray:
        """Detect objects at every scale.

        Args:
            image: uint8 grey (H, W) or BGR (H, W, 3); BGR is converted with OpenCV's rounding.
            scale_factor: pyramid step, > 1 (a step so small that the pyramid would exceed 4096
                levels raises ValueError).
            min_neighbors: a detection needs more than this many raw windows; 0 returns the raw windows.
            min_size, max_size: ``(w, h)`` limits of the window; ``(0, 0)`` means none.
            mask: optional uint8 (H, W). A window is evaluated only when the mask is non-zero at the
                centre ``(x + w // 2, y + h // 2)`` of its rectangle (clipped to the image). The result
                is OpenCV's raw windows filtered by that rule, then grouped; no window work is done
                away from the mask's regions.
            num_threads: worker threads (>= 1); the result does not depend on it.

        Returns:
            int32 array (N, 4) of ``x, y, w, h``.
        """
        rects: np.ndarray = self._run(image, scale_factor, min_neighbors, min_size, max_size, mask, num_threads, False)
        return rects

    def detect_with_stats(
        self,
        image: np.ndarray,
        scale_factor: float = 1.1,
        min_neighbors: int = 3,
        min_size: Sequence[int] = (0, 0),
        max_size: Sequence[int] = (0, 0),
        mask: Optional[np.ndarray] = None,
        num_threads: int = 1,
    ) -> "tuple[np.ndarray, dict[str, int]]":
        """``detect_multi_scale`` plus counters of the work done: pyramid ``levels``, level ``pixels``
        resized and integrated, ``windows`` whose first stage ran and ``deep_windows`` that passed it."""
        rects, stats = self._run(image, scale_factor, min_neighbors, min_size, max_size, mask, num_threads, True)
        return rects, dict(stats)

    def _run(
        self,
        image: object,
        scale_factor: object,
        min_neighbors: object,
        min_size: object,
        max_size: object,
        mask: object,
        num_threads: object,
        with_stats: bool,
    ) -> Any:
        img = check_image("image", image)
        sf = check_scale_factor("scale_factor", scale_factor)
        mn = check_int("min_neighbors", min_neighbors, minimum=0)
        mins = check_size("min_size", min_size)
        maxs = check_size("max_size", max_size)
        m = check_mask("mask", mask, img.shape)
        nt = check_int("num_threads", num_threads, minimum=1)
        return self._impl.detect(
            rows_contiguous(img), sf, mn, mins[0], mins[1], maxs[0], maxs[1], None if m is None else rows_contiguous(m), nt, with_stats
        )
