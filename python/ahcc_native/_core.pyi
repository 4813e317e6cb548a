"""Type stubs of the compiled module (private: use the ahcc_native package)."""

from typing import Any, Callable, Dict, List, Optional, Tuple, Union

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
def simd_level() -> str: ...
def best_simd_level() -> str: ...
def set_simd_level(name: str) -> str: ...
def hsv_mask(frame: npt.NDArray[np.uint8], lower: Tuple[int, int, int], upper: Tuple[int, int, int]) -> npt.NDArray[np.uint8]: ...
def hsv_masks(
    frame: npt.NDArray[np.uint8], lower_a: Tuple[int, int, int], upper_a: Tuple[int, int, int], lower_b: Tuple[int, int, int],
    upper_b: Tuple[int, int, int]
) -> Tuple[npt.NDArray[np.uint8], npt.NDArray[np.uint8]]: ...
def colour_lut_mask(frame: npt.NDArray[np.uint8], lut: npt.NDArray[np.uint8]) -> npt.NDArray[np.uint8]: ...
def median_value(frame: npt.NDArray[np.uint8]) -> int: ...
def hough_circles(
    gray: npt.NDArray[np.uint8], dp: float, min_dist: float, param1: float, param2: float, min_radius: int, max_radius: int
) -> npt.NDArray[np.float32]: ...
def hough_edges(
    gray: npt.NDArray[np.uint8], canny_threshold: int
) -> Tuple[npt.NDArray[np.uint8], npt.NDArray[np.int16], npt.NDArray[np.int16]]: ...
def hough_radius_bins(dp: float, min_radius: int, max_radius: int, rows: int, cols: int) -> int: ...
def field_hull(
    green: npt.NDArray[np.uint8], margin: int, min_area: int, keep_fraction: float, open_size: int, close_size: int
) -> npt.NDArray[np.uint8]: ...
def morph_binary(src: npt.NDArray[np.uint8], kernel: npt.NDArray[np.uint8], dilate: bool) -> npt.NDArray[np.uint8]: ...
def run_labels(mask: npt.NDArray[np.uint8]) -> Tuple[npt.NDArray[np.int32], npt.NDArray[np.int64]]: ...
def detect_balls(
    frame: npt.NDArray[np.uint8],
    cascade: Optional[Cascade],
    use_hull: bool,
    use_hsv: bool,
    use_cascade: bool,
    use_hough: bool,
    ball_lower: Tuple[int, int, int],
    ball_upper: Tuple[int, int, int],
    field_lower: Tuple[int, int, int],
    field_upper: Tuple[int, int, int],
    margin: int,
    min_radius: int,
    max_radius: int,
    min_blob_area: int,
    scale_factor: float,
    min_neighbors: int,
    num_threads: int,
    hough_param1: float,
    hough_param2: float,
    cand_colour: bool,
    cand_not_field: bool,
    density: float,
    enlarge: float,
    max_windows: float,
    cand_compact: bool,
    score_weights: List[float],
    score_bias: float,
    min_score: float,
    max_balls: int,
    colour_lut: Optional[npt.NDArray[np.uint8]],
    greedy_groups: bool,
    analysis_scale: int,
    debug: bool,
) -> Tuple[npt.NDArray[np.float64], Optional[Dict[str, Any]]]: ...
def circle_support(patch: npt.NDArray[np.uint8], cx: float, cy: float, r: float, param1: float) -> float: ...
def candidate_bands(
    cand: npt.NDArray[np.uint8], min_size: int, max_size: int, density: float, window: int = ...,
    scale_factor: float = ..., max_windows: float = ..., compact: bool = ...
) -> List[Tuple[int, int, int, npt.NDArray[np.uint8]]]: ...
def band_boxes(mask: npt.NDArray[np.uint8], step: int, grow: int) -> npt.NDArray[np.int32]: ...

# --- cascade training (train.hpp) ---
_Features = Tuple[npt.NDArray[np.int32], npt.NDArray[np.float32], npt.NDArray[np.bool_]]
_Tree = Tuple[List[int], List[int], List[int], List[float], List[List[int]], List[float]]
_Stage = Tuple[float, List[_Tree]]

def train_haar_features(w: int, h: int, mode: int) -> _Features: ...
def train_lbp_features(w: int, h: int) -> _Features: ...
def train_feature_values(
    samples: npt.NDArray[np.uint8], rects: npt.NDArray[np.int32], weights: npt.NDArray[np.float32],
    tilted: npt.NDArray[np.bool_], lbp: bool, threads: int
) -> npt.NDArray[np.float32]: ...
def train_best_split(
    samples: npt.NDArray[np.uint8], rects: npt.NDArray[np.int32], weights: npt.NDArray[np.float32],
    tilted: npt.NDArray[np.bool_], lbp: bool, y: npt.NDArray[np.float32], w: npt.NDArray[np.float64], threads: int
) -> Tuple[int, float, float, float, float]: ...

class CascadeTrainer:
    def __init__(
        self, rects: npt.NDArray[np.int32], weights: npt.NDArray[np.float32], tilted: npt.NDArray[np.bool_], lbp: bool,
        width: int, height: int, boost: int, min_hit_rate: float, max_false_alarm: float, weight_trim_rate: float,
        max_depth: int, max_weak: int, threads: int
    ) -> None: ...
    def add_stage(self, stage: _Stage) -> None: ...
    def stages(self) -> List[_Stage]: ...
    def passes(self, samples: npt.NDArray[np.uint8]) -> npt.NDArray[np.bool_]: ...
    def set_backgrounds(self, images: List[npt.NDArray[np.uint8]]) -> None: ...
    def neg_state(self) -> Tuple[int, int, int, int, int, int, int, int, float]: ...
    def set_neg_state(self, state: Tuple[int, int, int, int, int, int, int, int, float]) -> None: ...
    def mine(self, count: int, min_acceptance: float) -> Tuple[npt.NDArray[np.uint8], int]: ...
    def train_stage(
        self, pos: npt.NDArray[np.uint8], neg: npt.NDArray[np.uint8],
        progress: Optional[Callable[[int, float, float], None]]
    ) -> Tuple[_Stage, float, float]: ...
