"""Stubs of ``_core.engine``: the cascade engine's kernels (cpp/src/engine/, bindings in bind_cascade and bind_image)."""

from typing import Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

class Cascade:
    def __init__(
        self,
        feature_type: str,
        width: int,
        height: int,
        stage_thresholds: npt.NDArray[np.float32],
        stage_tree_counts: npt.NDArray[np.int32],
        tree_node_counts: npt.NDArray[np.int32],
        node_left: npt.NDArray[np.int32],
        node_right: npt.NDArray[np.int32],
        node_feature: npt.NDArray[np.int32],
        node_threshold: npt.NDArray[np.float32],
        node_subset: npt.NDArray[np.int32],
        leaf_values: npt.NDArray[np.float32],
        rects: npt.NDArray[np.int32],
        weights: npt.NDArray[np.float32],
        tilted: npt.NDArray[np.bool_],
    ) -> None: ...
    @property
    def window_size(self) -> Tuple[int, int]: ...
    @property
    def num_stages(self) -> int: ...
    def detect_in_regions(
        self,
        gray: npt.NDArray[np.uint8],
        scale_factor: float,
        min_neighbors: int,
        min_w: int,
        min_h: int,
        max_w: int,
        max_h: int,
        regions: npt.NDArray[np.int32],
        num_threads: int,
    ) -> npt.NDArray[np.int32]: ...
    def detect(
        self,
        image: npt.NDArray[np.uint8],
        scale_factor: float,
        min_neighbors: int,
        min_w: int,
        min_h: int,
        max_w: int,
        max_h: int,
        mask: Optional[npt.NDArray[np.uint8]],
        num_threads: int,
        with_stats: bool = ...,
    ) -> Union[npt.NDArray[np.int32], Tuple[npt.NDArray[np.int32], dict[str, Union[int, float]]]]: ...

def group_rectangles(rects: npt.NDArray[np.int32], min_neighbors: int, eps: float) -> npt.NDArray[np.int32]: ...
def group_greedy(
    rects: npt.NDArray[np.int32], min_neighbors: int, eps: float
) -> Tuple[npt.NDArray[np.int32], npt.NDArray[np.int64]]: ...
def integral(gray: npt.NDArray[np.uint8]) -> Tuple[npt.NDArray[np.int32], npt.NDArray[np.float64], npt.NDArray[np.int32]]: ...
def resize_linear_exact(gray: npt.NDArray[np.uint8], width: int, height: int) -> npt.NDArray[np.uint8]: ...
def bgr_to_gray(bgr: npt.NDArray[np.uint8]) -> npt.NDArray[np.uint8]: ...
