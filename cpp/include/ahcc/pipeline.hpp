#pragma once
/// @file pipeline.hpp
/// The AHCC pipeline (the paper's Algorithm 2) in one call: field hull, ball-colour candidates,
/// masked cascade, Hough-circle check. python/ahcc_native/pipeline.py documents the data flow; its
/// NumPy/reference path (the same steps on the reference kernels) is the specification this follows.

#include <vector>

#include <opencv2/core.hpp>

#include "ahcc/cascade.hpp"
#include "ahcc/field_mask.hpp"
#include "ahcc/hsv_mask.hpp"

namespace ahcc {

/// Parameters of detect_balls; the Python Detector validates them.
struct PipelineParams {
    bool use_hull = true, use_hsv = true, use_cascade = true, use_hough = true;
    HsvRange ball{};                 ///< the ball-colour profile chosen for this frame
    HsvRange field{};                ///< the field-colour profile
    FieldMaskParams field_params;    ///< the hull's cleanup and margin
    int min_radius = 6, max_radius = 160;
    int min_blob_area = 12;
    double scale_factor = 1.1;
    int min_neighbors = 3;
    int num_threads = 1;
    double hough_param1 = 100.0, hough_param2 = 15.0;
    double group_eps = 0.2;
};

/// One ball: the window, the circle (frame coordinates) and the score.
struct BallDetection {
    int x, y, w, h;
    double cx, cy, r, score;
};

/// What detect_balls computed on the way (filled only when asked). Masks are 0/255 CV_8UC1 of the
/// frame's size; `roi_is_full` / `candidates_is_full` say that nothing restricted that stage (the
/// Mats are then left empty).
struct PipelineDebug {
    cv::Mat ball_mask, field_mask, roi, candidates;
    bool roi_is_full = true, candidates_is_full = true;
    std::vector<cv::Rect> blobs, raw_windows, windows;
};

/// @brief Balls in a BGR frame, best first (score descending, then y, then x; stable).
/// @param bgr      CV_8UC3, any row stride.
/// @param cascade  the ball cascade; may be null only when `use_cascade` is false.
/// @param debug    when not null, receives the intermediate results.
/// @throws std::invalid_argument on a wrong image type or inconsistent parameters.
std::vector<BallDetection> detect_balls(const cv::Mat& bgr, const Cascade* cascade, const PipelineParams& params,
                                        PipelineDebug* debug = nullptr);

/// @brief The fraction (k / 64) of 64 points on the circle (cx, cy, r) that lie on a Canny edge of
/// `patch` (thresholds max(param1 / 2, 1) and param1, L1 gradient) dilated by a 3x3 square; point k is
/// (round(cx + r cos t), round(cy + r sin t)), t = k * (2 pi / 64), rounded half to even in double.
double circle_support(const cv::Mat& patch, double cx, double cy, double r, double param1);

}  // namespace ahcc
