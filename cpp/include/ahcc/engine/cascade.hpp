#pragma once
/// @file cascade.hpp
/// A boosted Haar/LBP cascade that detects exactly what OpenCV 4.x `CascadeClassifier::detectMultiScale`
/// detects (CPU path), faster, with an optional mask of window centres.

#include <cstdint>
#include <memory>
#include <vector>
#include <opencv2/core.hpp>

namespace ahcc {

enum class FeatureType { haar, lbp };

/// The flat model, as read from an OpenCV cascade file (the Python loader fills it).
///
/// Tree t owns `tree_node_counts[t]` consecutive nodes and that many + 1 consecutive leaves. A node's child
/// `c > 0` is node `c` of the same tree, `c <= 0` is leaf `-c` of the same tree.
struct CascadeData {
    FeatureType feature_type = FeatureType::haar;
    int window_width = 0;
    int window_height = 0;
    std::vector<float> stage_thresholds;    ///< as in the file (1e-5f is subtracted when testing)
    std::vector<int> stage_tree_counts;
    std::vector<int> tree_node_counts;
    std::vector<int> node_left, node_right, node_feature;
    std::vector<float> node_threshold;      ///< HAAR only
    std::vector<int32_t> node_subset;       ///< LBP only: 8 words per node
    std::vector<float> leaf_values;
    std::vector<int> rects;                 ///< HAAR: 12 per feature (3 x {x,y,w,h}); LBP: 4 per feature (the cell)
    std::vector<float> weights;             ///< HAAR: 3 per feature (0 = rectangle absent)
    std::vector<uint8_t> tilted;            ///< HAAR: 1 per feature
};

struct DetectParams {
    double scale_factor = 1.1;
    int min_neighbors = 3;
    cv::Size min_size{0, 0};
    cv::Size max_size{0, 0};   ///< 0 x 0 = the image size
    int num_threads = 1;
    /// A mask given with the call covers the image at 1 / mask_scale: image pixel (y, x) reads
    /// mask(y / mask_scale, x / mask_scale), and the mask is ceil(H / s) x ceil(W / s) (the pipeline's
    /// candidate bands, found on its analysis image). The results are those of the mask upsampled so.
    int mask_scale = 1;
};

/// A box that windows must lie in, with the window sizes allowed there (see Cascade::detect_in_regions).
struct SizedRegion {
    cv::Rect box;
    cv::Size min_size{0, 0};
    cv::Size max_size{0, 0};  ///< 0 = no upper limit
};

/// Counters of one detection call (what work was done), for tests and benchmarks.
struct DetectStats {
    long long levels = 0;          ///< pyramid levels scanned
    long long pixels = 0;          ///< level pixels resized and integrated
    long long windows = 0;         ///< windows whose first stage was evaluated
    long long deep_windows = 0;    ///< windows that passed the first stage
    double pyramid_seconds = 0;    ///< time spent resizing and integrating (summed over threads)
};

class Cascade {
public:
    /// @brief Validate and prepare a model.
    /// @throws std::invalid_argument naming the offending field when an index, count or rectangle is invalid.
    explicit Cascade(CascadeData data);
    ~Cascade();
    Cascade(const Cascade&) = delete;
    Cascade& operator=(const Cascade&) = delete;

    /// @brief OpenCV-compatible multi-scale detection.
    /// @param gray   CV_8UC1 image, any row stride.
    /// @param params scale factor (> 1), grouping threshold (0 = raw windows), size limits, threads (>= 1).
    /// @param mask   empty, or CV_8UC1 of the image's size: a window is evaluated only when the mask is
    ///               non-zero at the centre (x + w/2, y + h/2) of its image rectangle clipped to the image.
    ///               Windows are grouped as OpenCV groups them, then clipped to the image.
    /// @param stats  optional work counters.
    /// @throws std::invalid_argument on bad parameters.
    std::vector<cv::Rect> detect_multi_scale(const cv::Mat& gray, const DetectParams& params,
                                             const cv::Mat& mask = cv::Mat(), DetectStats* stats = nullptr) const;

    /// @brief The raw windows of detect_multi_scale (no mask) that, clipped to the image, lie inside a
    /// region's box and whose size is within that region's limits (max 0 = none), then grouped with
    /// params.min_neighbors: what running the cascade on each region's crop would scan, in one
    /// pyramid (each level is built only where its windows are wanted). Levels outside params'
    /// min/max size are skipped as usual.
    /// @throws std::invalid_argument as detect_multi_scale, or for negative box or size values.
    std::vector<cv::Rect> detect_in_regions(const cv::Mat& gray, const DetectParams& params,
                                            const std::vector<SizedRegion>& regions, DetectStats* stats = nullptr) const;

    cv::Size window_size() const;
    FeatureType feature_type() const;
    int num_stages() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace ahcc
