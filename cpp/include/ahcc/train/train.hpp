#pragma once
/// @file train.hpp
/// Cascade training with opencv_traincascade (3.4) semantics: Haar/LBP feature enumeration, feature
/// values over training windows, boosted regression trees (Gentle, Discrete and Real AdaBoost), the
/// stage threshold from the hit rate, weight trimming, and negative mining from background images
/// with the cascade trained so far. Results never depend on the thread count.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace ahcc {

enum class HaarMode { basic = 0, core = 1, all = 2 };
enum class BoostType { gab = 0, dab = 1, rab = 2 };

/// One candidate feature. HAAR: up to 3 weighted rectangles (weight 0 = unused), upright or 45-degree
/// tilted. LBP: rect[0] is one cell (x, y, w, h) of the 3x3 grid, weights unused.
struct TrainFeature {
    std::array<std::array<int, 4>, 3> rect{};
    std::array<float, 3> weight{};
    bool tilted = false;
};

/// @brief OpenCV traincascade's Haar feature set, in its order (x, y, dx, dy, then family).
/// BASIC: x2, y2, x3, y3, x2y2; CORE adds x4, y4, 3x3 centre; ALL adds tilted x2, y2, x3, y3, x4, y4.
std::vector<TrainFeature> haar_features(int width, int height, HaarMode mode);

/// @brief OpenCV traincascade's LBP feature set: every 3x3 grid of w x h cells inside the window.
std::vector<TrainFeature> lbp_features(int width, int height);

/// Training windows in the layout the trainer reads: integrals stored position-major ([corner][sample])
/// so that one feature over all samples reads contiguous memory.
class TrainSamples {
public:
    /// @param pixels count windows of width x height uint8, row-major, one after the other.
    /// @param lbp    LBP codes instead of normalised Haar values.
    TrainSamples(const uint8_t* pixels, int count, int width, int height, bool lbp, bool tilted);
    int count() const { return n_; }
    bool lbp() const { return lbp_; }
    /// Haar: float(sum of weight * rectangle sum) / normfactor (0 when normfactor is 0), normfactor =
    /// float(sqrt(area*sqsum - sum^2)) over the window shrunk by one pixel. LBP: the 8-bit code.
    float value(const TrainFeature& f, int i) const;
    /// value(f, i) for every sample i into out[0..count).
    void values(const TrainFeature& f, float* out) const;

    /// value(f, i) for i in [begin, end) into out[0..end-begin).
    void values_range(const TrainFeature& f, int begin, int end, float* out) const;
    bool has_tilted() const { return !tilted_.empty(); }

private:
    int n_, w_, h_;
    bool lbp_;
    std::vector<int32_t> sum_, tilted_;
    std::vector<float> norm_;
};

/// @brief value(f, i) for every feature and sample: out is features.size() x count, row-major.
void train_feature_values(const std::vector<TrainFeature>& features, const TrainSamples& s, float* out, int threads);

/// A split found by the search: the feature, the threshold (left when value <= threshold), the score
/// sum_L(wy)^2/sum_L(w) + sum_R(wy)^2/sum_R(w), and the weighted means of y on each side.
struct TrainSplit {
    int feature = -1;
    float threshold = 0.f;
    double score = -1.0;
    double left = 0.0, right = 0.0;
};

/// @brief Best single split (stump) over all features for labels y (+-1) and weights w (0 = excluded).
/// Thresholds are midpoints (in float) of consecutive distinct sorted values; ties go to the lower
/// feature index, then the lower threshold.
TrainSplit train_best_split(const std::vector<TrainFeature>& features, const TrainSamples& s, const float* y,
                            const double* w, int threads);

/// A regression tree: node i tests feature[i] (Haar: left when value <= threshold; LBP: left when the
/// code's bit is set in subset[i]); a child > 0 is a node index, <= 0 is leaf -child. Breadth-first.
struct TrainTree {
    std::vector<int> left, right, feature;
    std::vector<float> threshold;
    std::vector<std::array<int32_t, 8>> subset;
    std::vector<float> leaves;
};

struct TrainStage {
    std::vector<TrainTree> trees;
    float threshold = 0.f;
};

struct BoostParams {
    BoostType boost = BoostType::gab;
    double min_hit_rate = 0.995;
    double max_false_alarm = 0.5;
    double weight_trim_rate = 0.95;
    int max_depth = 1;
    int max_weak = 100;
    int min_node_samples = 10;
};

/// Called after each weak classifier: (weak count, hit rate, false-alarm rate).
using StageProgress = std::function<void(int, double, double)>;

/// Negative windows from background images, walked as traincascade does: from the smallest scale at
/// which the image holds a window up by sqrt(2) while the scale stays <= 1, half-window steps, the
/// start offset rotating every pass over the image list. The state is plain numbers so a run resumes.
struct NegReaderState {
    int64_t image = -1;  ///< index of the current image (-1: none yet)
    int64_t round = 0;
    int offset_x = 0, offset_y = 0, point_x = 0, point_y = 0;
    int level_w = 0, level_h = 0;  ///< size of the current resized level
    float scale = 0.f;
};

class CascadeTrainer {
public:
    CascadeTrainer(std::vector<TrainFeature> features, bool lbp, int width, int height, BoostParams params, int threads);

    const std::vector<TrainFeature>& features() const { return features_; }
    int width() const { return w_; }
    int height() const { return h_; }
    const std::vector<TrainStage>& stages() const { return stages_; }
    void add_stage(TrainStage st);

    /// 1 where the cascade so far (training rule) accepts the window.
    std::vector<uint8_t> passes(const uint8_t* pixels, int count) const;

    /// Background images (CV_8UC1); copied.
    void set_backgrounds(const std::vector<cv::Mat>& images);
    NegReaderState neg_state() const { return neg_; }
    void set_neg_state(const NegReaderState& st);

    /// Up to `count` windows that pass the cascade so far, appended to out (count x w*h); stops early
    /// when (got + 1) / consumed <= min_acceptance. Returns windows got; consumed is set.
    int mine(int count, double min_acceptance, std::vector<uint8_t>& out, int64_t& consumed);

    /// Trains one stage on pos (npos windows) and neg (nneg windows) and appends it. Returns it with
    /// the final hit and false-alarm rates.
    TrainStage train_stage(const uint8_t* pos, int npos, const uint8_t* neg, int nneg, const StageProgress& progress,
                           double& hit_rate, double& false_alarm);

private:
    bool next_image_state(NegReaderState& s) const;
    bool next_level_state(NegReaderState& s) const;
    void make_level(const NegReaderState& s, cv::Mat& out) const;

    std::vector<TrainFeature> features_;
    bool lbp_;
    int w_, h_;
    BoostParams p_;
    int threads_;
    std::vector<TrainStage> stages_;
    std::vector<cv::Mat> bg_;
    NegReaderState neg_;
};

/// Stage sum of one tree-cascade stage on sample i (training rule).
double train_stage_sum(const TrainStage& st, const std::vector<TrainFeature>& features, const TrainSamples& s, int i);

/// Runs fn(begin, end) over [0, n) split into `threads` contiguous chunks (fn must write disjoint output).
void parallel_chunks(int n, int threads, const std::function<void(int, int)>& fn);

}  // namespace ahcc
