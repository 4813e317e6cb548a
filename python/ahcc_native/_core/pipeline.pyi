"""Stubs of ``_core.pipeline``: the pipeline's kernels and its whole data flow (cpp/src/pipeline/)."""

from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

from .engine import Cascade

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
def turf_hue(frame: npt.NDArray[np.uint8]) -> int: ...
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
    cand_tiles: bool,
    score_weights: List[float],
    score_bias: float,
    min_score: float,
    max_balls: int,
    colour_lut: Optional[npt.NDArray[np.uint8]],
    greedy_groups: bool,
    analysis_scale: int,
    debug: bool,
    one_per_ball: bool = ...,
    mean_box: bool = ...,
) -> Tuple[npt.NDArray[np.float64], Optional[Dict[str, Any]]]: ...
def circle_support(patch: npt.NDArray[np.uint8], cx: float, cy: float, r: float, param1: float) -> float: ...
def candidate_bands(
    cand: npt.NDArray[np.uint8], min_size: int, max_size: int, density: float, window: int = ...,
    scale_factor: float = ..., max_windows: float = ..., compact: bool = ...
) -> List[Tuple[int, int, int, npt.NDArray[np.uint8]]]: ...
def band_boxes(mask: npt.NDArray[np.uint8], step: int, grow: int) -> npt.NDArray[np.int32]: ...
def box_tiles(mask: npt.NDArray[np.uint8], step: int, box: npt.NDArray[np.int32], tile: int, grow: int) -> npt.NDArray[np.int32]: ...
