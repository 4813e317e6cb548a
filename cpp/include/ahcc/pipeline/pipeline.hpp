#pragma once
/// @file pipeline.hpp
/// The AHCC pipeline (the paper's Algorithm 2) in one call: field hull, candidate bands, the cascade
/// where they allow it (small sizes on enlarged crops), Hough-circle check, a score per ball.
/// python/ahcc_native/pipeline/detector.py documents the data flow; its reference path (the same steps on
/// the NumPy kernels) is the specification this follows.

#include <vector>

#include <opencv2/core.hpp>

#include "ahcc/pipeline/candidates.hpp"
#include "ahcc/engine/cascade.hpp"
#include "ahcc/pipeline/colour_lut.hpp"
#include "ahcc/pipeline/field_mask.hpp"
#include "ahcc/pipeline/hsv_mask.hpp"

namespace ahcc {

/// Which pixels are candidates (their union), and how a window qualifies (candidates.hpp).
struct CandidateRule {
    bool colour = true;       ///< pixels of the ball's colour
    bool not_field = false;   ///< pixels that are not of the field's colour
    double density = 0.0;     ///< share of a window's pixels that must be candidates, in [0, 1]
    double enlarge = 1.0;     ///< windows smaller than the cascade's are scanned on crops enlarged up to this factor (1: never)
    double max_windows = 0.0; ///< the bands' windows per frame are capped here (candidates.hpp, BandBudget; 0: no cap)
    bool compact = false;     ///< under the cap, keep the most compact cells, not the densest (BandBudget)
    bool tiles = false;       ///< a group of cells too long for one enlarged crop is cut into tiles (box_tiles), else left out
};

/// The learned score of a ball: sigmoid(bias + sum_i weights[i] * feature_i) over score_features().
struct Scorer {
    std::vector<double> weights;  ///< kScoreFeatures weights, or empty for the plain score
    double bias = 0.0;
};

/// Number of score features (see score_features).
constexpr int kScoreFeatures = 10;
/// The score features that read the field-colour mask: its share on the window's disc and around it.
constexpr int kFieldDisc = 3, kFieldRing = 4;

/// Parameters of detect_balls; the Python Detector validates them.
struct PipelineParams {
    bool use_hull = true, use_hsv = true, use_cascade = true, use_hough = true;
    HsvRange ball{};                 ///< the ball-colour profile chosen for this frame (when no colour_lut)
    const uint8_t* colour_lut = nullptr;  ///< a learned ball colour (colour_lut.hpp, kColourLutSize cells), or null
    HsvRange field{};                ///< the field-colour profile
    FieldMaskParams field_params;    ///< the hull's cleanup and margin
    CandidateRule candidates;
    int min_radius = 6, max_radius = 160;  ///< window sizes 2 min_radius .. 2 max_radius
    int min_blob_area = 12;          ///< without the cascade: the smallest candidate blob (pixels)
    double scale_factor = 1.1;
    int min_neighbors = 3;
    int num_threads = 1;
    double hough_param1 = 100.0, hough_param2 = 15.0;
    double group_eps = 0.2;
    bool greedy_groups = false;      ///< group_greedy instead of OpenCV's grouping, and the overlap rule below
    double nms_iou = 0.5;            ///< with greedy groups: a ball overlapping a better one this much (IoU), or
                                     ///< holding its window's centre or held by it, is dropped (one ball, one detection)
    bool one_per_ball = true;        ///< with greedy groups: apply that rule (off: every group, for ahcc fit's search)
    bool mean_box = false;           ///< with that rule: a ball's window and circle are the score-weighted mean of
                                     ///< the windows that are that ball (its best window first), not its best window
    Scorer scorer;
    double min_score = 0.0;          ///< balls scoring below this are dropped
    int max_balls = 0;               ///< at most this many balls, best first (0: no limit)
    /// The colour masks, the field hull and the candidates are computed on the analysis image: every
    /// f-th pixel of every f-th row (analysis_image), f = analysis_scale >= 1; the cascade, the Hough
    /// check and the score's grey features stay at full resolution (detect_balls).
    int analysis_scale = 1;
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
    std::vector<CandidateBand> bands;            ///< with the cascade and "hsv": the candidate bands
    std::vector<cv::Rect> blobs, raw_windows, windows;
    std::vector<std::vector<double>> features;   ///< per ball of the result: score_features
};

/// @brief The analysis image of a frame at scale f >= 1: (ceil(H / f), ceil(W / f)) pixels, pixel
/// (i, j) = frame pixel (min(f i + f / 2, H - 1), min(f j + f / 2, W - 1)); the frame itself when f == 1.
cv::Mat analysis_image(const cv::Mat& frame, int f);

/// @brief Balls in a BGR frame, best first (score descending, then y, then x; stable).
///
/// With analysis_scale f > 1 the ball and field masks, the hull (margin ceil(margin / f)), the
/// candidate mask and its bands are computed on analysis_image(frame, f), sizes
/// [max(1, lo / f), max(that, ceil(hi / f))] for the frame's window sizes [lo, hi], the budget's
/// window width / f and max_windows / f^2 (a cell's estimated windows at full resolution are f^2
/// times the analysis image's). Each band becomes a frame band: sizes [max(lo, f s0), min(hi,
/// f s1 + f - 1)] (dropped when empty), step f g, its mask upsampled (frame pixel (y, x) takes
/// analysis pixel (y / f, x / f)). Without the cascade, blobs of at least ceil(min_blob_area / f^2)
/// analysis pixels, their boxes times f. The score samples the masks at (y / f, x / f).
/// @param bgr      CV_8UC3, any row stride.
/// @param cascade  the ball cascade; may be null only when `use_cascade` is false.
/// @param debug    when not null, receives the intermediate results.
/// @throws std::invalid_argument on a wrong image type or inconsistent parameters.
std::vector<BallDetection> detect_balls(const cv::Mat& bgr, const Cascade* cascade, const PipelineParams& params,
                                        PipelineDebug* debug = nullptr);

/// @brief The fraction (k / 64) of 64 points on the circle (cx, cy, r) that lie on a Canny edge of
/// `patch` (canny_edges with the thresholds floor(max(param1 / 2, 1)) and floor(param1), as cv::Canny
/// takes them) dilated by a 3x3 square; point k is
/// (round(cx + r cos t), round(cy + r sin t)), t = k * (2 pi / 64), rounded half to even in double.
/// @throws std::invalid_argument when param1 is outside [1, 1e6] or patch is not a non-empty CV_8UC1 image.
double circle_support(const cv::Mat& patch, double cx, double cy, double r, double param1);

/// @brief The score features of window `w` (frame coordinates) with `neighbours` raw windows and
/// Hough `support`: log(neighbours); the share of ball-colour pixels on 64 points of the window's
/// inner disc and on 64 points of a ring around it; the same two shares of field-colour pixels;
/// (mean grey on the disc - mean grey on the ring) / 255; the grey standard deviation on the disc
/// / 64; log(window width); window centre y / frame height; support. Disc points lie at 0.15,
/// 0.35, 0.55 and 0.75 of the half width from the centre, ring points at 1.15, 1.3, 1.45 and 1.6,
/// 16 angles each (t = (k + (ring index odd) / 2) 2 pi / 16), pixel (floor(x), floor(y)); points off
/// the frame are left out, and a share or mean over no point is 0. An empty mask counts as no pixel set.
/// The masks may be of an analysis image at scale `mask_scale`: frame pixel (x, y) is then read at
/// (x / mask_scale, y / mask_scale).
std::vector<double> score_features(const cv::Rect& w, int neighbours, double support, const cv::Mat& gray,
                                   const cv::Mat& ball_mask, const cv::Mat& field_mask, int mask_scale = 1);

}  // namespace ahcc
