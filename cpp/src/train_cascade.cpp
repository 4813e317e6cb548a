// The cascade trainer's state: the stages so far, positive filtering, and negative mining from
// background images with traincascade's reader (item 22 of the reference notes).
//
// Invariants: the reader state always names the next window to yield; windows of a level are
// evaluated in parallel but consumed strictly in reader order, so the windows mined and the state
// after mining do not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "ahcc/train.hpp"
#include "train_eval.hpp"

namespace ahcc {

using namespace train_detail;

namespace {

constexpr float kScaleFactor = 1.4142135623730950488016887242097f;
constexpr float kStepFactor = 0.5f;

// Does the cascade accept the window whose integral corner (0, 0) is at sum[base] (and tilted[base])?
struct WindowView {
    const int32_t* sum;
    const int32_t* tilted;
    int stride;
    float norm;
};

bool cascade_accepts(const std::vector<TrainStage>& stages, const std::vector<TrainFeature>& feats, bool lbp,
                     const WindowView& wv) {
    auto value = [&](int fi) -> float {
        const TrainFeature& f = feats[static_cast<size_t>(fi)];
        if (lbp) {
            int p[16];
            lbp_offsets(f, wv.stride, p);
            return static_cast<float>(lbp_code(p, [&](int q) { return wv.sum[q]; }));
        }
        const Offsets o = haar_offsets(f, wv.stride);
        const int32_t* b = f.tilted ? wv.tilted : wv.sum;
        return haar_value(o, [&](int q) { return b[q]; }, wv.norm);
    };
    for (const TrainStage& st : stages)
        if (!stage_accepts(stage_sum(st, value), st.threshold)) return false;
    return true;
}

// float(sqrt(area*sqsum - sum^2)) over the window shrunk by one pixel, from the image's integrals.
float norm_factor(const cv::Mat& sum, const cv::Mat& sq, int x, int y, int W, int H) {
    const int x0 = x + 1, y0 = y + 1, x1 = x + W - 1, y1 = y + H - 1;
    const int64_t s = static_cast<int64_t>(sum.at<int32_t>(y0, x0)) - sum.at<int32_t>(y0, x1) - sum.at<int32_t>(y1, x0) +
                      sum.at<int32_t>(y1, x1);
    const double q = sq.at<double>(y0, x0) - sq.at<double>(y0, x1) - sq.at<double>(y1, x0) + sq.at<double>(y1, x1);
    const double area = static_cast<double>((W - 2) * (H - 2));
    return static_cast<float>(std::sqrt(area * q - static_cast<double>(s) * static_cast<double>(s)));
}

}  // namespace

CascadeTrainer::CascadeTrainer(std::vector<TrainFeature> features, bool lbp, int width, int height, BoostParams params,
                               int threads)
    : features_(std::move(features)), lbp_(lbp), w_(width), h_(height), p_(params), threads_(std::max(1, threads)) {
    if (width < 3 || height < 3) throw std::invalid_argument("window must be at least 3x3");
    if (features_.empty()) throw std::invalid_argument("no features");
    if (p_.max_depth < 1) throw std::invalid_argument("max_depth must be >= 1");
    if (p_.max_weak < 1) throw std::invalid_argument("max_weak must be >= 1");
}

void CascadeTrainer::add_stage(TrainStage st) {
    for (const auto& t : st.trees) {
        const size_t nn = t.left.size();
        if (t.right.size() != nn || t.feature.size() != nn || t.threshold.size() != nn || (lbp_ && t.subset.size() != nn))
            throw std::invalid_argument("stage: tree arrays of different lengths");
        for (size_t k = 0; k < nn; ++k) {
            if (t.feature[k] < 0 || static_cast<size_t>(t.feature[k]) >= features_.size())
                throw std::invalid_argument("stage: feature index out of range");
            for (int c : {t.left[k], t.right[k]})
                if (c > 0 ? static_cast<size_t>(c) >= nn || static_cast<size_t>(c) <= k : static_cast<size_t>(-c) >= t.leaves.size())
                    throw std::invalid_argument("stage: child index out of range");
        }
    }
    stages_.push_back(std::move(st));
}

std::vector<uint8_t> CascadeTrainer::passes(const uint8_t* pixels, int count) const {
    std::vector<uint8_t> out(static_cast<size_t>(std::max(count, 0)), 1);
    if (stages_.empty()) return out;
    bool tilted = false;
    for (const auto& f : features_) tilted = tilted || f.tilted;
    parallel_chunks(count, threads_, [&](int b, int e) {
        cv::Mat sum, sq, tl;
        for (int i = b; i < e; ++i) {
            const cv::Mat img(h_, w_, CV_8UC1, const_cast<uint8_t*>(pixels) + static_cast<size_t>(i) * static_cast<size_t>(w_ * h_));
            if (tilted)
                cv::integral(img, sum, sq, tl, CV_32S, CV_64F);
            else
                cv::integral(img, sum, sq, CV_32S, CV_64F);
            const WindowView wv{sum.ptr<int32_t>(), tilted ? tl.ptr<int32_t>() : nullptr, w_ + 1,
                                lbp_ ? 0.f : norm_factor(sum, sq, 0, 0, w_, h_)};
            out[static_cast<size_t>(i)] = cascade_accepts(stages_, features_, lbp_, wv) ? 1 : 0;
        }
    });
    return out;
}

void CascadeTrainer::set_backgrounds(const std::vector<cv::Mat>& images) {
    bg_.clear();
    for (const auto& m : images) {
        if (m.type() != CV_8UC1 || m.empty()) throw std::invalid_argument("background images must be non-empty CV_8UC1");
        bg_.push_back(m.clone());
    }
    neg_ = NegReaderState{};
    level_.release();
}

void CascadeTrainer::resize_level(int w, int h) {
    const cv::Mat& src = bg_[static_cast<size_t>(neg_.image)];
    if (w == src.cols && h == src.rows)
        src.copyTo(level_);
    else
        cv::resize(src, level_, cv::Size(w, h), 0, 0, cv::INTER_LINEAR_EXACT);
    neg_.level_w = w;
    neg_.level_h = h;
}

void CascadeTrainer::set_neg_state(const NegReaderState& st) {
    if (st.image >= static_cast<int64_t>(bg_.size()) || st.image < -1) throw std::invalid_argument("negative reader state: image out of range");
    neg_ = st;
    level_.release();
    if (st.image >= 0) {
        if (st.level_w < w_ || st.level_h < h_) throw std::invalid_argument("negative reader state: level smaller than the window");
        resize_level(st.level_w, st.level_h);
    }
}

// traincascade's NegReader::nextImg: the next image with room for the rotating offset.
bool CascadeTrainer::next_image() {
    const int64_t count = static_cast<int64_t>(bg_.size());
    if (count == 0) return false;
    int64_t last = neg_.image + 1;  // the image after the current one (the list wraps)
    for (int64_t i = 0; i < count; ++i) {
        const int64_t cur = last++;
        neg_.round += last / count;
        neg_.round = neg_.round % (static_cast<int64_t>(w_) * h_);
        last %= count;
        const cv::Mat& src = bg_[static_cast<size_t>(cur % count)];
        const int ox = std::min(static_cast<int>(neg_.round % w_), src.cols - w_);
        const int oy = std::min(static_cast<int>(neg_.round / w_), src.rows - h_);
        if (ox >= 0 && oy >= 0) {
            neg_.image = cur % count;
            neg_.offset_x = neg_.point_x = ox;
            neg_.offset_y = neg_.point_y = oy;
            neg_.scale = std::max((static_cast<float>(w_) + static_cast<float>(ox)) / static_cast<float>(src.cols),
                                  (static_cast<float>(h_) + static_cast<float>(oy)) / static_cast<float>(src.rows));
            resize_level(static_cast<int>(neg_.scale * static_cast<float>(src.cols) + 0.5f),
                         static_cast<int>(neg_.scale * static_cast<float>(src.rows) + 0.5f));
            return true;
        }
    }
    return false;
}

int CascadeTrainer::mine(int count, double min_acceptance, std::vector<uint8_t>& out, int64_t& consumed) {
    consumed = 0;
    if (count <= 0) return 0;
    if (bg_.empty()) throw std::invalid_argument("no background images");
    if (neg_.image < 0 && !next_image())
        throw std::invalid_argument("no background image is at least as large as the window");
    bool tilted = false;
    for (const auto& f : features_) tilted = tilted || f.tilted;
    const size_t area = static_cast<size_t>(w_ * h_);
    const int stepx = static_cast<int>(kStepFactor * static_cast<float>(w_));
    const int stepy = static_cast<int>(kStepFactor * static_cast<float>(h_));
    int got = 0;
    cv::Mat sum, sq, tl;
    std::vector<cv::Point> pts;
    for (;;) {
        // the remaining windows of this level, in reader order
        pts.clear();
        {
            int x = neg_.point_x, y = neg_.point_y;
            for (;;) {
                pts.emplace_back(x, y);
                if (static_cast<int>(static_cast<float>(x) + (1.0f + kStepFactor) * static_cast<float>(w_)) < level_.cols) {
                    x += stepx;
                } else {
                    x = neg_.offset_x;
                    if (static_cast<int>(static_cast<float>(y) + (1.0f + kStepFactor) * static_cast<float>(h_)) < level_.rows)
                        y += stepy;
                    else
                        break;
                }
            }
        }
        if (tilted)
            cv::integral(level_, sum, sq, tl, CV_32S, CV_64F);
        else
            cv::integral(level_, sum, sq, CV_32S, CV_64F);
        std::vector<uint8_t> ok(pts.size(), 0);
        if (stages_.empty()) {
            std::fill(ok.begin(), ok.end(), uint8_t(1));
        } else {
            parallel_chunks(static_cast<int>(pts.size()), threads_, [&](int b, int e) {
                for (int k = b; k < e; ++k) {
                    const cv::Point p = pts[static_cast<size_t>(k)];
                    const WindowView wv{sum.ptr<int32_t>(p.y) + p.x, tilted ? tl.ptr<int32_t>(p.y) + p.x : nullptr,
                                        static_cast<int>(sum.step1()), lbp_ ? 0.f : norm_factor(sum, sq, p.x, p.y, w_, h_)};
                    ok[static_cast<size_t>(k)] = cascade_accepts(stages_, features_, lbp_, wv) ? 1 : 0;
                }
            });
        }
        for (size_t k = 0; k < pts.size(); ++k) {
            if (consumed != 0 && (static_cast<double>(got) + 1.0) / static_cast<double>(consumed) <= min_acceptance) {
                neg_.point_x = pts[k].x;
                neg_.point_y = pts[k].y;
                return got;
            }
            ++consumed;
            if (ok[k]) {
                const size_t at = out.size();
                out.resize(at + area);
                for (int r = 0; r < h_; ++r)
                    std::copy(level_.ptr<uint8_t>(pts[k].y + r) + pts[k].x, level_.ptr<uint8_t>(pts[k].y + r) + pts[k].x + w_,
                              out.begin() + static_cast<std::ptrdiff_t>(at + static_cast<size_t>(r * w_)));
                ++got;
            }
            if (got == count) {
                if (k + 1 < pts.size()) {
                    neg_.point_x = pts[k + 1].x;
                    neg_.point_y = pts[k + 1].y;
                    return got;
                }
                break;  // the level is done: advance below, then stop
            }
        }
        // next level: up by sqrt(2) while the scale stays <= 1, else the next image
        neg_.point_x = neg_.offset_x;
        neg_.point_y = neg_.offset_y;
        neg_.scale *= kScaleFactor;
        const cv::Mat& src = bg_[static_cast<size_t>(neg_.image)];
        if (neg_.scale <= 1.0f) {
            resize_level(static_cast<int>(neg_.scale * static_cast<float>(src.cols)), static_cast<int>(neg_.scale * static_cast<float>(src.rows)));
        } else if (!next_image()) {
            return got;
        }
        if (got == count) return got;
    }
}

}  // namespace ahcc
