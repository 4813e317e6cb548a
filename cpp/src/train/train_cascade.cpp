// The cascade trainer's state: the stages so far, positive filtering, and negative mining from
// background images with traincascade's reader (item 22 of the reference notes).
//
// Invariants: the reader state always names the next window to yield; windows of a level are
// evaluated in parallel but consumed strictly in reader order, so the windows mined and the state
// after mining do not depend on the thread count.
#include <algorithm>
#include <array>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>


#include "ahcc/engine/integral.hpp"
#include "ahcc/engine/resize.hpp"
#include "ahcc/train/train.hpp"
#include "train_eval.hpp"

namespace ahcc {

using namespace train_detail;

namespace {

constexpr float kScaleFactor = 1.4142135623730950488016887242097f;
constexpr float kStepFactor = 0.5f;


// The cascade so far in flat arrays, with the corner offsets of its features for one integral
// stride. accepts() is stage_sum() and stage_accepts() of every stage, in the same order of operations.
class FlatCascade {
public:
    FlatCascade(const std::vector<TrainStage>& stages, const std::vector<TrainFeature>& feats, bool lbp)
        : feats_(&feats), lbp_(lbp) {
        for (const TrainStage& st : stages) {
            const int t0 = static_cast<int>(trees_.size());
            for (const TrainTree& t : st.trees) {
                trees_.push_back({static_cast<int>(proto_.size()), static_cast<int>(leaves_.size())});
                for (size_t k = 0; k < t.feature.size(); ++k) {
                    Node nd;
                    nd.feature = t.feature[k];
                    nd.tilted = feats[static_cast<size_t>(nd.feature)].tilted ? 1 : 0;
                    nd.threshold = t.threshold[k];
                    nd.left = t.left[k];
                    nd.right = t.right[k];
                    if (lbp) nd.subset = t.subset[k];
                    proto_.push_back(nd);
                }
                leaves_.insert(leaves_.end(), t.leaves.begin(), t.leaves.end());
            }
            stages_.push_back({t0, static_cast<int>(trees_.size()), st.threshold});
        }
    }

    // A copy for another thread: the same cascade, its own offsets.
    FlatCascade(const FlatCascade& o)
        : feats_(o.feats_), lbp_(o.lbp_), proto_(o.proto_), trees_(o.trees_), stages_(o.stages_), leaves_(o.leaves_) {}
    FlatCascade& operator=(const FlatCascade&) = delete;

    // Offsets for `stride` (kept per stride: the levels of same-sized images repeat them).
    void set_stride(int stride) {
        if (stride == stride_) return;
        auto it = by_stride_.find(stride);
        if (it == by_stride_.end()) {
            if (by_stride_.size() >= 256) by_stride_.clear();
            std::vector<Node> nodes = proto_;
            for (Node& nd : nodes) {
                const TrainFeature& f = (*feats_)[static_cast<size_t>(nd.feature)];
                if (lbp_)
                    lbp_offsets(f, stride, nd.lbp);
                else
                    nd.haar = haar_offsets(f, stride);
            }
            it = by_stride_.emplace(stride, std::move(nodes)).first;
        }
        nodes_ = &it->second;
        stride_ = stride;
    }

    // The window whose integral corner (0, 0) is at sum (and tilted); norm: its normalisation factor.
    bool accepts(const int32_t* sum, const int32_t* tilted, float norm) const {
        const std::vector<Node>& nodes = *nodes_;
        for (const FlatStage& st : stages_) {
            double total = 0.0;
            for (int t = st.tree0; t < st.tree1; ++t) {
                const FlatTree& tr = trees_[static_cast<size_t>(t)];
                int node = 0;
                for (;;) {
                    const Node& nd = nodes[static_cast<size_t>(tr.node0 + node)];
                    bool left;
                    if (lbp_) {
                        left = subset_has(nd.subset, lbp_code(nd.lbp, [&](int q) { return sum[q]; }));
                    } else {
                        const int32_t* b = nd.tilted ? tilted : sum;
                        left = haar_value(nd.haar, [&](int q) { return b[q]; }, norm) <= nd.threshold;
                    }
                    const int child = left ? nd.left : nd.right;
                    if (child <= 0) {
                        total += static_cast<double>(leaves_[static_cast<size_t>(tr.leaf0 - child)]);
                        break;
                    }
                    node = child;
                }
            }
            if (!stage_accepts(total, st.threshold)) return false;
        }
        return true;
    }

private:
    struct Node {
        Offsets haar{};
        float threshold = 0.f;
        int left = 0, right = 0, tilted = 0, feature = 0;
        int lbp[16] = {};
        std::array<int32_t, 8> subset{};
    };
    struct FlatTree {
        int node0, leaf0;
    };
    struct FlatStage {
        int tree0, tree1;
        float threshold;
    };
    const std::vector<TrainFeature>* feats_;
    bool lbp_;
    std::vector<Node> proto_;
    std::vector<FlatTree> trees_;
    std::vector<FlatStage> stages_;
    std::vector<float> leaves_;
    std::unordered_map<int, std::vector<Node>> by_stride_;
    const std::vector<Node>* nodes_ = nullptr;
    int stride_ = -1;
};


// A worker's integral buffers, reused from level to level.
struct LevelIntegrals {
    std::vector<int32_t> sum, tilted;
    std::vector<uint32_t> sq;  // modulo 2^32: exact over any window of the trainer (checked at set-up)
    int stride = 0;

    void compute(const cv::Mat& img, bool with_tilted) {
        stride = img.cols + 1;
        const size_t cells = static_cast<size_t>(stride) * static_cast<size_t>(img.rows + 1);
        if (sum.size() < cells) {
            sum.resize(cells);
            sq.resize(cells);
        }
        if (with_tilted && tilted.size() < cells) tilted.resize(cells);
        integral_u32(img.ptr<uint8_t>(), img.step[0], img.cols, img.rows, sum.data(), sq.data(),
                     with_tilted ? tilted.data() : nullptr, static_cast<size_t>(stride));
    }
    // float(sqrt(area*sqsum - sum^2)) over the window at (x, y) shrunk by one pixel
    float norm(int x, int y, int W, int H) const {
        const size_t a = static_cast<size_t>(x + 1) + static_cast<size_t>(y + 1) * static_cast<size_t>(stride);
        const size_t b = a + static_cast<size_t>(W - 2), c = a + static_cast<size_t>(H - 2) * static_cast<size_t>(stride);
        const size_t d = c + static_cast<size_t>(W - 2);
        const int64_t s = static_cast<int64_t>(sum[a]) - sum[b] - sum[c] + sum[d];
        const double q = static_cast<double>(static_cast<uint32_t>(sq[a] - sq[b] - sq[c] + sq[d]));
        const double area = static_cast<double>((W - 2) * (H - 2));
        return static_cast<float>(std::sqrt(area * q - static_cast<double>(s) * static_cast<double>(s)));
    }
};

}  // namespace

CascadeTrainer::CascadeTrainer(std::vector<TrainFeature> features, bool lbp, int width, int height, BoostParams params,
                               int threads)
    : features_(std::move(features)), lbp_(lbp), w_(width), h_(height), p_(params), threads_(std::max(1, threads)) {
    if (width < 3 || height < 3) throw std::invalid_argument("window must be at least 3x3");
    if (static_cast<int64_t>(width - 2) * (height - 2) * 255 * 255 >= (int64_t(1) << 32))
        throw std::invalid_argument("window too large: (width - 2) * (height - 2) must be at most 66051 "
                                    "(a window's squared-pixel sum must fit 32 bits)");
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
    const FlatCascade proto(stages_, features_, lbp_);
    parallel_chunks(count, threads_, [&](int b, int e) {
        FlatCascade fc(proto);
        fc.set_stride(w_ + 1);
        LevelIntegrals li;
        for (int i = b; i < e; ++i) {
            const cv::Mat img(h_, w_, CV_8UC1, const_cast<uint8_t*>(pixels) + static_cast<size_t>(i) * static_cast<size_t>(w_ * h_));
            li.compute(img, tilted);
            out[static_cast<size_t>(i)] =
                fc.accepts(li.sum.data(), tilted ? li.tilted.data() : nullptr, lbp_ ? 0.f : li.norm(0, 0, w_, h_)) ? 1 : 0;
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
}

// The level image of state s: the background image resized to (level_w, level_h).
void CascadeTrainer::make_level(const NegReaderState& s, cv::Mat& out) const {
    const cv::Mat& src = bg_[static_cast<size_t>(s.image)];
    if (s.level_w == src.cols && s.level_h == src.rows)
        out = src;  // read only
    else {  // cv::resize(..., INTER_LINEAR_EXACT), bit for bit
        out.create(s.level_h, s.level_w, CV_8UC1);
        LinearExactResize(src.size(), out.size()).run(src, cv::Rect(0, 0, out.cols, out.rows), out.ptr<uint8_t>(), out.step[0]);
    }
}

void CascadeTrainer::set_neg_state(const NegReaderState& st) {
    if (st.image >= static_cast<int64_t>(bg_.size()) || st.image < -1) throw std::invalid_argument("negative reader state: image out of range");
    if (st.image >= 0 && (st.level_w < w_ || st.level_h < h_))
        throw std::invalid_argument("negative reader state: level smaller than the window");
    neg_ = st;
}

// traincascade's NegReader::nextImg on state s: the next image with room for the rotating offset.
bool CascadeTrainer::next_image_state(NegReaderState& s) const {
    const int64_t count = static_cast<int64_t>(bg_.size());
    if (count == 0) return false;
    int64_t last = s.image + 1;  // the image after the current one (the list wraps)
    for (int64_t i = 0; i < count; ++i) {
        const int64_t cur = last++;
        s.round += last / count;
        s.round = s.round % (static_cast<int64_t>(w_) * h_);
        last %= count;
        const cv::Mat& src = bg_[static_cast<size_t>(cur % count)];
        const int ox = std::min(static_cast<int>(s.round % w_), src.cols - w_);
        const int oy = std::min(static_cast<int>(s.round / w_), src.rows - h_);
        if (ox >= 0 && oy >= 0) {
            s.image = cur % count;
            s.offset_x = s.point_x = ox;
            s.offset_y = s.point_y = oy;
            s.scale = std::max((static_cast<float>(w_) + static_cast<float>(ox)) / static_cast<float>(src.cols),
                               (static_cast<float>(h_) + static_cast<float>(oy)) / static_cast<float>(src.rows));
            s.level_w = static_cast<int>(s.scale * static_cast<float>(src.cols) + 0.5f);
            s.level_h = static_cast<int>(s.scale * static_cast<float>(src.rows) + 0.5f);
            return true;
        }
    }
    return false;
}

// The state after a whole level: up by sqrt(2) while the scale stays <= 1, else the next image.
bool CascadeTrainer::next_level_state(NegReaderState& s) const {
    s.point_x = s.offset_x;
    s.point_y = s.offset_y;
    s.scale *= kScaleFactor;
    if (s.scale <= 1.0f) {
        const cv::Mat& src = bg_[static_cast<size_t>(s.image)];
        s.level_w = static_cast<int>(s.scale * static_cast<float>(src.cols));
        s.level_h = static_cast<int>(s.scale * static_cast<float>(src.rows));
        return true;
    }
    return next_image_state(s);
}

namespace {

// One level of the reader: the state at its first window and, once evaluated, its windows.
struct LevelJob {
    NegReaderState st;   // st.point_*: the first window to yield
    bool exists = true;  // false: the images ran out before this level (st: the reader's state then)
    bool done = false;
    std::vector<cv::Point> pts;  // the windows from st.point_* on, in reader order
    std::vector<uint8_t> ok;     // pts[k] passes the cascade
    cv::Mat image;
};

// The windows of a level from (x, y) on, in reader order (half-window steps).
void level_windows(int x, int y, int offset_x, int cols, int rows, int w, int h, std::vector<cv::Point>& pts) {
    const int stepx = static_cast<int>(kStepFactor * static_cast<float>(w));
    const int stepy = static_cast<int>(kStepFactor * static_cast<float>(h));
    pts.clear();
    for (;;) {
        pts.emplace_back(x, y);
        if (static_cast<int>(static_cast<float>(x) + (1.0f + kStepFactor) * static_cast<float>(w)) < cols) {
            x += stepx;
        } else {
            x = offset_x;
            if (static_cast<int>(static_cast<float>(y) + (1.0f + kStepFactor) * static_cast<float>(h)) < rows)
                y += stepy;
            else
                break;
        }
    }
}


}  // namespace

// Levels are evaluated ahead by `threads_` workers (a few levels at most) and consumed strictly in
// reader order by the calling thread, so what is mined and the state after it do not depend on the
// thread count; levels evaluated past the stopping point are dropped.
int CascadeTrainer::mine(int count, double min_acceptance, std::vector<uint8_t>& out, int64_t& consumed) {
    consumed = 0;
    if (count <= 0) return 0;
    if (bg_.empty()) throw std::invalid_argument("no background images");
    if (neg_.image < 0 && !next_image_state(neg_))
        throw std::invalid_argument("no background image is at least as large as the window");
    bool tilted = false;
    for (const auto& f : features_) tilted = tilted || f.tilted;
    const size_t area = static_cast<size_t>(w_ * h_);
    const FlatCascade cascade(stages_, features_, lbp_);

    std::mutex m;
    std::condition_variable changed;
    std::deque<std::unique_ptr<LevelJob>> jobs;  // jobs[i] is level base + i
    int64_t base = 0, claimed = 0;
    bool stop = false, ended = false;
    std::exception_ptr error;
    const int64_t ahead = 4 * static_cast<int64_t>(threads_);
    auto first = std::make_unique<LevelJob>();
    first->st = neg_;
    jobs.push_back(std::move(first));
    auto job = [&](int64_t level) -> LevelJob& {  // under m; creates the levels up to `level`
        while (base + static_cast<int64_t>(jobs.size()) <= level) {
            auto next = std::make_unique<LevelJob>();
            next->st = jobs.back()->st;
            next->exists = jobs.back()->exists && next_level_state(next->st);
            next->done = !next->exists;
            jobs.push_back(std::move(next));
        }
        return *jobs[static_cast<size_t>(level - base)];
    };
    auto evaluate = [&](LevelJob& j, FlatCascade& fc, LevelIntegrals& li) {
        make_level(j.st, j.image);
        level_windows(j.st.point_x, j.st.point_y, j.st.offset_x, j.image.cols, j.image.rows, w_, h_, j.pts);
        j.ok.assign(j.pts.size(), 1);
        if (stages_.empty()) return;
        li.compute(j.image, tilted);
        fc.set_stride(li.stride);
        for (size_t k = 0; k < j.pts.size(); ++k) {
            const cv::Point p = j.pts[k];
            const size_t at = static_cast<size_t>(p.x) + static_cast<size_t>(p.y) * static_cast<size_t>(li.stride);
            j.ok[k] = fc.accepts(li.sum.data() + at, tilted ? li.tilted.data() + at : nullptr,
                                 lbp_ ? 0.f : li.norm(p.x, p.y, w_, h_)) ? 1 : 0;
        }
    };
    auto fail = [&](std::exception_ptr e) {  // a worker's exception: stop, and rethrow it from mine()
        {
            std::lock_guard<std::mutex> lk(m);
            if (!error) error = e;
            stop = true;
        }
        changed.notify_all();
    };
    auto work = [&]() {
        try {
            FlatCascade fc(cascade);
            LevelIntegrals li;
            for (;;) {
                LevelJob* j = nullptr;
                {
                    std::unique_lock<std::mutex> lk(m);
                    changed.wait(lk, [&] { return stop || (!ended && claimed < base + ahead); });
                    if (stop) return;
                    j = &job(claimed++);
                    if (!j->exists) {
                        ended = true;  // no level follows
                        continue;
                    }
                }
                evaluate(*j, fc, li);
                {
                    std::lock_guard<std::mutex> lk(m);
                    j->done = true;
                }
                changed.notify_all();
            }
        } catch (...) {
            fail(std::current_exception());
        }
    };
    std::vector<std::thread> pool;
    auto finish = [&]() {
        {
            std::lock_guard<std::mutex> lk(m);
            stop = true;
        }
        changed.notify_all();
        for (auto& th : pool) th.join();
    };
    try {
        for (int t = 0; t < threads_; ++t) pool.emplace_back(work);
    } catch (...) {
        finish();
        throw;
    }

    int got = 0;
    try {
        for (;;) {
            LevelJob* j = nullptr;
            {
                std::unique_lock<std::mutex> lk(m);
                changed.wait(lk, [&] { return error || jobs.front()->done; });
                if (error) break;
                j = jobs.front().get();
            }
            bool whole = true;  // the level's windows were all consumed
            for (size_t k = 0; k < j->pts.size(); ++k) {
                if (consumed != 0 && (static_cast<double>(got) + 1.0) / static_cast<double>(consumed) <= min_acceptance) {
                    neg_ = j->st;
                    neg_.point_x = j->pts[k].x;
                    neg_.point_y = j->pts[k].y;
                    whole = false;
                    break;
                }
                ++consumed;
                if (j->ok[k]) {
                    const size_t at = out.size();
                    out.resize(at + area);
                    for (int r = 0; r < h_; ++r)
                        std::copy(j->image.ptr<uint8_t>(j->pts[k].y + r) + j->pts[k].x,
                                  j->image.ptr<uint8_t>(j->pts[k].y + r) + j->pts[k].x + w_,
                                  out.begin() + static_cast<std::ptrdiff_t>(at + static_cast<size_t>(r * w_)));
                    ++got;
                }
                if (got == count && k + 1 < j->pts.size()) {
                    neg_ = j->st;
                    neg_.point_x = j->pts[k + 1].x;
                    neg_.point_y = j->pts[k + 1].y;
                    whole = false;
                    break;
                }
            }
            if (!whole) break;
            // the level is done: the reader moves to the next one (or has no more images)
            bool more = false;
            {
                std::lock_guard<std::mutex> lk(m);
                const LevelJob& next = job(base + 1);
                neg_ = next.st;
                more = next.exists;
                jobs.pop_front();
                ++base;
            }
            changed.notify_all();
            if (!more || got == count) break;
        }
    } catch (...) {
        finish();
        throw;
    }
    finish();
    if (error) std::rethrow_exception(error);
    return got;
}

}  // namespace ahcc
