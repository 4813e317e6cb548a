// The detection driver: OpenCV 4.x's scale list, pyramid, scan order and grouping, with the window
// work restricted to regions of the mask.
//
// Exactness of masked scans: OpenCV walks each row left to right and, after a window that stage 0
// rejects, skips the next one. Whether a window is scanned therefore depends on the windows to its
// left. After any window whose verdict is not "stage-0 reject" the next window is always scanned, so
// a region's rows are started from such a window found in a left margin (widened to the row start
// when the margin holds none). Work outside the mask is limited to first stages in that margin and
// between mask pixels of one region's bounding box.
#include "ahcc/engine/cascade.hpp"

#include <algorithm>
#include <deque>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <map>
#include <mutex>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>


#include "ahcc/engine/cpu_features.hpp"
#include "ahcc/engine/grid_parts.hpp"
#include "ahcc/engine/group_rectangles.hpp"
#include "ahcc/engine/integral.hpp"
#include "ahcc/engine/resize.hpp"
#include "cascade_kernels.hpp"

namespace ahcc {

using detail::Evaluator;
using detail::LevelBuffers;
using detail::Model;

namespace {
struct Plan;
struct Scratch;
// Resize coefficients by (image width, height) and (level width, height).
using ResizerCache = std::map<std::pair<std::pair<int, int>, std::pair<int, int>>, std::shared_ptr<const LinearExactResize>>;
// Feature offsets by (row stride, Evaluator::half). Strides are rounded up (kStrideQuantum), so that
// the pipeline's crops, whose sizes vary from frame to frame, share a few of them.
using EvaluatorCache = std::map<std::pair<int, int>, std::shared_ptr<const Evaluator>>;
constexpr int kStrideQuantum = 32;
constexpr size_t kMaxCachedEvaluators = 64;
// About 15 MB for 640x480 frames; a VGA pyramid at scale factor 1.1 has 30 levels.
constexpr size_t kMaxCachedResizers = 1024;
}

struct Cascade::Impl {
    Model model;
    // Scale lists and feature offsets for the last few image sizes and parameters: a camera's
    // frames all share one. The pipeline's window-size limits change from frame to frame, and
    // with them the plan, so the resize coefficients (which depend only on the two sizes) are
    // kept apart from the plans, for the last few image sizes. Worker buffers are kept between
    // calls too (one per worker thread of the busiest call so far, up to 32 MB each).
    std::mutex mutex;
    std::vector<std::shared_ptr<const Plan>> plans;
    ResizerCache resizers;
    EvaluatorCache evaluators;
    std::vector<std::unique_ptr<Scratch>> spare;
    ~Impl();
};

namespace {

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("cascade model: " + what); }

// The band of doubt of a stump stage whose leaves the vector kernels sum in float (Stage::sure_below,
// sure_above). Each window adds one leaf of every stump, so with A the sum over the stumps of their
// larger |leaf|, a recursive sum of n leaves is within gamma_n * A of the exact one, gamma_n =
// n u / (1 - n u), with u = 2^-24 in float rounded to nearest (2^-23 under any other rounding mode)
// and 2^-53 in double. E = (n + 1) 2^-22 A is over both errors together for n < 2^20, and
// (n + 1) 2^-100 over what flushing subnormals to zero could add. Where the float sum is below
// threshold - E, the exact sum and hence the double one is below the threshold; above threshold + E,
// neither is. The bounds are rounded outwards to float. The float path is off where its partial sums
// could overflow (A >= 2^100), for huge stages, and where a bound is not finite.
void sure_bounds(detail::Stage& st, const detail::Stump* sp) {
    st.float_sum = false;
    if (st.ntrees >= (1 << 20) || !std::isfinite(st.threshold)) return;
    double A = 0.0;
    for (int t = 0; t < st.ntrees; ++t) A += std::max(std::fabs(static_cast<double>(sp[t].left)), std::fabs(static_cast<double>(sp[t].right)));
    if (!(A < std::ldexp(1.0, 100))) return;  // also NaN
    const double n1 = static_cast<double>(st.ntrees) + 1.0;
    const double E = n1 * std::ldexp(A, -22) + n1 * std::ldexp(1.0, -100);
    const double lo = static_cast<double>(st.threshold) - E, hi = static_cast<double>(st.threshold) + E;
    float flo = static_cast<float>(lo), fhi = static_cast<float>(hi);
    if (static_cast<double>(flo) > lo) flo = std::nextafter(flo, -HUGE_VALF);
    if (static_cast<double>(fhi) < hi) fhi = std::nextafter(fhi, HUGE_VALF);
    if (!std::isfinite(flo) || !std::isfinite(fhi)) return;
    st.sure_below = flo;
    st.sure_above = fhi;
    st.float_sum = true;
}

// Feature f's terms for the int32 kernels (detail::IntTerms): its rectangles' corners with their
// weights, corners shared by two rectangles merged, sorted by |coefficient| and sign into one of the
// shapes of detail::kIntShape. None (shape -1) where the feature is tilted, a weight is not an
// integer, a weighted rectangle sum or their total could reach 2^24 in magnitude (so that a float
// operation could round), or the merged terms match no shape.
detail::IntTerms int_terms(const Model& m, size_t f) {
    detail::IntTerms out;
    if (m.tilted[f]) return out;
    const int nrect = m.weights[f * 3 + 2] != 0.0f ? 3 : 2;
    struct Term {
        int x, y, c;
    };
    std::vector<Term> terms;
    double bound = 0.0;
    for (int r = 0; r < nrect; ++r) {
        const float w = m.weights[f * 3 + static_cast<size_t>(r)];
        if (!(std::fabs(w) <= 16.0f) || w != std::trunc(w)) return out;
        const int* q = &m.rects[f * 12 + static_cast<size_t>(r) * 4];
        bound += std::fabs(static_cast<double>(w)) * 255.0 * static_cast<double>(q[2]) * static_cast<double>(q[3]);
        const int c = static_cast<int>(w);
        const Term corner[4] = {{q[0], q[1], c}, {q[0] + q[2], q[1], -c}, {q[0], q[1] + q[3], -c}, {q[0] + q[2], q[1] + q[3], c}};
        for (const Term& t : corner) {
            auto it = std::find_if(terms.begin(), terms.end(), [&t](const Term& u) { return u.x == t.x && u.y == t.y; });
            if (it == terms.end()) {
                terms.push_back(t);
            } else {
                it->c += t.c;
            }
        }
    }
    if (!(bound < 16777216.0)) return out;
    int pos[4] = {0, 0, 0, 0}, neg[4] = {0, 0, 0, 0};
    for (const Term& t : terms) {
        const int a = std::abs(t.c);
        if (a == 0) continue;
        if (a > 4) return out;
        ++(t.c > 0 ? pos : neg)[a - 1];
    }
    for (int i = 0; i < detail::kIntShapes; ++i) {
        const detail::IntShape& sh = detail::kIntShape[i];
        if (!std::equal(pos, pos + 4, sh.pos) || !std::equal(neg, neg + 4, sh.neg)) continue;
        int k = 0;
        for (int a = 1; a <= 4; ++a)
            for (const int sign : {1, -1})
                for (const Term& t : terms)
                    if (t.c == sign * a) {
                        out.x[k] = t.x;
                        out.y[k] = t.y;
                        ++k;
                    }
        out.shape = i;
        return out;
    }
    return out;
}

Model prepare(CascadeData d) {
    Model m;
    m.type = d.feature_type;
    m.W = d.window_width;
    m.H = d.window_height;
    if (m.W < 1 || m.H < 1 || m.W > 1024 || m.H > 1024) bad("window size out of range");
    if (m.type == FeatureType::haar && (m.W < 3 || m.H < 3)) bad("a HAAR window needs at least 3x3 pixels");
    const size_t nstages = d.stage_thresholds.size();
    if (nstages == 0 || d.stage_tree_counts.size() != nstages) bad("stage arrays disagree");
    const bool lbp = m.type == FeatureType::lbp;
    const size_t per_feature = lbp ? 4 : 12;
    if (d.rects.size() % per_feature) bad("rects size");
    const size_t nfeat = d.rects.size() / per_feature;
    if (!lbp && (d.weights.size() != nfeat * 3 || d.tilted.size() != nfeat)) bad("feature arrays disagree");
    m.num_features = static_cast<int>(nfeat);
    for (size_t f = 0; f < nfeat; ++f) {
        if (lbp) {
            // in 64 bits: a model read from a plan file reaches these checks with any int32 values
            const int* r = &d.rects[f * 4];
            const long long q[4] = {r[0], r[1], r[2], r[3]};
            if (q[2] <= 0 || q[3] <= 0 || q[0] < 0 || q[1] < 0 || q[0] + 3 * q[2] > m.W || q[1] + 3 * q[3] > m.H)
                bad("LBP feature " + std::to_string(f) + " outside the window");
            continue;
        }
        for (int r = 0; r < 3; ++r) {
            const int* q = &d.rects[f * 12 + static_cast<size_t>(r) * 4];
            const long long x = q[0], y = q[1], w = q[2], h = q[3];  // 64 bits: no overflow on any int32
            const bool ok = d.tilted[f] ? (w >= 0 && h >= 0 && x - h >= 0 && y >= 0 && x + w <= m.W && y + w + h <= m.H)
                                        : (w >= 0 && h >= 0 && x >= 0 && y >= 0 && x + w <= m.W && y + h <= m.H);
            if (!ok) bad("feature " + std::to_string(f) + " rectangle " + std::to_string(r) + " outside the window");
        }
        if (d.tilted[f]) m.has_tilted = true;
    }
    const size_t ntrees = d.tree_node_counts.size();
    const size_t nnodes = d.node_left.size();
    if (d.node_right.size() != nnodes || d.node_feature.size() != nnodes) bad("node arrays disagree");
    if (!lbp && d.node_threshold.size() != nnodes) bad("node thresholds");
    if (lbp && d.node_subset.size() != nnodes * detail::kLbpWords) bad("node subsets");
    size_t tree = 0, node = 0, leaf = 0;
    for (size_t s = 0; s < nstages; ++s) {
        const int nt = d.stage_tree_counts[s];
        if (nt < 1 || tree + static_cast<size_t>(nt) > ntrees) bad("stage " + std::to_string(s) + " tree count");
        m.stages.push_back({static_cast<int>(tree), nt, d.stage_thresholds[s] - detail::kStageEps});
        for (int t = 0; t < nt; ++t, ++tree) {
            const int nn = d.tree_node_counts[tree];
            if (nn < 1 || nn > 1024 || node + static_cast<size_t>(nn) > nnodes) bad("tree " + std::to_string(tree) + " node count");
            if (leaf + static_cast<size_t>(nn) + 1 > d.leaf_values.size()) bad("tree " + std::to_string(tree) + " leaves");
            if (nn != 1) m.stumps = false;
            m.trees.push_back({static_cast<int>(node), static_cast<int>(leaf), nn});
            m.max_tree_nodes = std::max(m.max_tree_nodes, nn);
            for (int k = 0; k < nn; ++k) {
                const size_t i = node + static_cast<size_t>(k);
                detail::Node nd{};
                nd.left = d.node_left[i];
                nd.right = d.node_right[i];
                nd.feature = d.node_feature[i];
                if (nd.feature < 0 || static_cast<size_t>(nd.feature) >= nfeat) bad("node feature index");
                for (int c : {nd.left, nd.right}) {
                    if (c > 0 ? !(c > k && c < nn) : -static_cast<long>(c) > nn) bad("tree " + std::to_string(tree) + " child index");
                }
                if (lbp) {
                    for (int w = 0; w < detail::kLbpWords; ++w) nd.subset[w] = d.node_subset[i * detail::kLbpWords + static_cast<size_t>(w)];
                } else {
                    nd.threshold = d.node_threshold[i];
                }
                m.nodes.push_back(nd);
            }
            node += static_cast<size_t>(nn);
            leaf += static_cast<size_t>(nn) + 1;
        }
    }
    if (tree != ntrees || node != nnodes || leaf != d.leaf_values.size()) bad("trailing trees, nodes or leaves");
    m.leaves = std::move(d.leaf_values);
    if (m.stumps) {
        for (const detail::Tree& t : m.trees) {
            const detail::Node& nd = m.nodes[static_cast<size_t>(t.first_node)];
            detail::Stump sp{};
            sp.feature = nd.feature;
            sp.threshold = nd.threshold;
            sp.left = m.leaves[static_cast<size_t>(t.first_leaf - nd.left)];
            sp.right = m.leaves[static_cast<size_t>(t.first_leaf - nd.right)];
            std::copy(nd.subset, nd.subset + detail::kLbpWords, sp.subset);
            m.stump.push_back(sp);
        }
        for (detail::Stage& st : m.stages) sure_bounds(st, &m.stump[static_cast<size_t>(st.first_tree)]);
    }
    m.rects = std::move(d.rects);
    m.weights = std::move(d.weights);
    m.tilted = std::move(d.tilted);
    if (!lbp) {
        m.int_terms.resize(nfeat);
        for (size_t f = 0; f < nfeat; ++f) m.int_terms[f] = int_terms(m, f);
    }
    return m;
}

struct Level {
    float scale;
    cv::Size size;      // level image size
    int step;
    int grid_w, grid_h; // windows per row / column range: x in [0, grid_w), y in [0, grid_h)
    int win_w, win_h;   // window size in image pixels
};

// A guard against scale factors so close to 1 that the pyramid would not fit in memory or time.
constexpr size_t kMaxLevels = 4096;

std::vector<Level> make_levels(cv::Size img, int W, int H, const DetectParams& p) {
    std::vector<Level> out;
    if (img.width < W || img.height < H) return out;
    const cv::Size max_size = (p.max_size.width == 0 || p.max_size.height == 0) ? img : p.max_size;
    std::vector<float> all;
    for (double factor = 1.0;; factor *= p.scale_factor) {
        // (a window wider than the image stops the list before its size could overflow an int)
        if (!(W * factor <= img.width + 1.0) || !(H * factor <= img.height + 1.0)) break;
        const int ww = static_cast<int>(std::lrint(W * factor)), wh = static_cast<int>(std::lrint(H * factor));
        if (ww > img.width || wh > img.height) break;
        all.push_back(static_cast<float>(factor));
        if (all.size() > kMaxLevels)
            throw std::invalid_argument("scale_factor " + std::to_string(p.scale_factor) + " is too close to 1: more than " +
                                        std::to_string(kMaxLevels) + " pyramid levels");
    }
    std::vector<float> scales;
    for (float s : all) {
        const int ww = static_cast<int>(std::lrint(static_cast<float>(W) * s)), wh = static_cast<int>(std::lrint(static_cast<float>(H) * s));
        if (ww > max_size.width || wh > max_size.height) break;
        if (ww < p.min_size.width || wh < p.min_size.height) continue;
        scales.push_back(s);
    }
    if (scales.empty() && !all.empty()) {
        // no scale fits: the one whose window is closest to min_size (L2), as OpenCV 4.x does
        size_t best = 0;
        double best_d = 0;
        for (size_t i = 0; i < all.size(); ++i) {
            const int ww = static_cast<int>(std::lrint(static_cast<float>(W) * all[i])), wh = static_cast<int>(std::lrint(static_cast<float>(H) * all[i]));
            const double d = static_cast<double>((p.min_size.width - ww) * (p.min_size.width - ww) + (p.min_size.height - wh) * (p.min_size.height - wh));
            if (i == 0 || d < best_d) {
                best = i;
                best_d = d;
            }
        }
        scales.push_back(all[best]);
    }
    // OpenCV scans a level's rows in stripes: nstripes = ceil((w0 + 1 - W) / 32) from the first level,
    // each stripe a whole number of steps; rows past nstripes * stripe are never scanned (with step 2
    // and an odd row count that drops the last row).
    const int w0 = scales.empty() ? 0 : static_cast<int>(std::lrint(static_cast<float>(img.width) / scales[0]));
    const int nstripes = std::max(w0 + 1 - W, 0) == 0 ? 0 : (w0 + 1 - W + 31) / 32;
    for (float s : scales) {
        Level L;
        L.scale = s;
        L.size = cv::Size(static_cast<int>(std::lrint(static_cast<float>(img.width) / s)), static_cast<int>(std::lrint(static_cast<float>(img.height) / s)));
        L.step = s >= 2.0f ? 1 : 2;
        L.grid_w = std::max(L.size.width + 1 - W, 0);
        const int hw = std::max(L.size.height + 1 - H, 0);
        const int stripe = std::max((hw / L.step + nstripes - 1) / std::max(nstripes, 1), 1) * L.step;
        L.grid_h = nstripes == 0 ? 0 : std::min(nstripes * stripe, hw);
        L.win_w = static_cast<int>(std::lrint(static_cast<float>(W) * s));
        L.win_h = static_cast<int>(std::lrint(static_cast<float>(H) * s));
        if (L.grid_w > 0 && L.grid_h > 0) out.push_back(L);
    }
    return out;
}

// Everything about a call that depends only on the image size and the parameters.
struct Plan {
    cv::Size image;
    double scale_factor;
    cv::Size min_size, max_size;
    std::vector<Level> levels;
    std::vector<std::shared_ptr<const LinearExactResize>> resizers;  // per level
    std::shared_ptr<const Evaluator> eval;     // plain rows of at least img.width + 1 elements
    std::shared_ptr<const Evaluator> eval_di;  // the step-2 levels: rows split by column parity (Evaluator::half)

    // `resizers` and the evaluators are taken from, and added to, the caches (the caller holds their lock).
    Plan(const Model& m, cv::Size img, const DetectParams& p, ResizerCache& cache, EvaluatorCache& evaluators)
        : image(img), scale_factor(p.scale_factor), min_size(p.min_size), max_size(p.max_size), levels(make_levels(img, m.W, m.H, p)) {
        const auto round_up = [](int v, int q) { return (v + q - 1) / q * q; };
        if (evaluators.size() + 2 > kMaxCachedEvaluators) evaluators.clear();
        const auto get = [&](int stride, int half) {
            std::shared_ptr<const Evaluator>& e = evaluators[{stride, half}];
            if (!e) e = std::make_shared<const Evaluator>(m, stride, half);
            return e;
        };
        eval = get(round_up(img.width + 1, kStrideQuantum), 0);
        const int half = round_up((img.width + 2) / 2, kStrideQuantum / 2);
        eval_di = get(2 * half, half);
        if (cache.size() + levels.size() > kMaxCachedResizers) cache.clear();
        for (const Level& L : levels) {
            std::shared_ptr<const LinearExactResize>& r = cache[{{img.width, img.height}, {L.size.width, L.size.height}}];
            if (!r) r = std::make_shared<const LinearExactResize>(img, L.size);
            resizers.push_back(r);
        }
    }
    bool fits(cv::Size img, const DetectParams& p) const {
        return img == image && p.scale_factor == scale_factor && p.min_size == min_size && p.max_size == max_size;
    }
};

inline int img_coord(int v, float s) { return static_cast<int>(std::lrint(static_cast<float>(v) * s)); }

// A rectangle of grid positions (multiples of the level's step), inclusive bounds.
struct Box {
    int x0, y0, x1, y1;
};

struct Task {
    int level;
    Box box;
    const cv::Mat* mask;  // the mask of this task's level (sized regions), or null for the call's mask
    cv::Point mask_origin;  // image position of that mask's pixel (0, 0)
};

// Pixels and integrals of one region of a level.
struct Planes {
    std::vector<uint8_t> pixels;
    std::vector<int32_t> sum, tilted;
    std::vector<uint32_t> sqsum;
    std::vector<int32_t> dsum, dtilted;  // the integrals split by column parity (step-2 levels)
    std::vector<uint32_t> dsqsum;
};

template <class T>
size_t bytes_of(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

struct Scratch {
    Planes main, ext;            // the task's region; regions left of it for scan-state walks
    std::vector<int8_t> res, ext_res;
    std::vector<float> vnf, ext_vnf;
    std::vector<uint8_t> flags;  // windows to take through the later stages; all zero between rows
    std::vector<int> mask_col;   // the mask column of the clipped centre of each window of a row

    size_t bytes() const {
        size_t n = 0;
        for (const Planes* p : {&main, &ext})
            n += bytes_of(p->pixels) + bytes_of(p->sum) + bytes_of(p->tilted) + bytes_of(p->sqsum) + bytes_of(p->dsum) +
                 bytes_of(p->dtilted) + bytes_of(p->dsqsum);
        return n + bytes_of(res) + bytes_of(ext_res) + bytes_of(vnf) + bytes_of(ext_vnf) + bytes_of(flags) + bytes_of(mask_col);
    }
};

// Buffers larger than this (a 1920x1080 frame's planes take about 25 MB) are freed after the call
// instead of being kept for the next one.
constexpr size_t kMaxSpareScratchBytes = size_t{32} << 20;

struct Job {
    const Model* model;
    const cv::Mat* gray;
    const cv::Mat* mask;         // may be empty; covers the image from mask_origin on
    cv::Point mask_origin;
    int mask_scale;              // image pixel (y, x) reads mask((y - origin.y) / s, (x - origin.x) / s)
    const std::vector<Level>* levels;
    const std::vector<std::shared_ptr<const LinearExactResize>>* resizers;  // per level
    const Evaluator* eval;
    int stride;
    detail::FirstStageFn first_stage;
    detail::DeepFn deep;
    int margin;                  // windows left of a masked region integrated with it, for scan-state walks
    const Evaluator* eval_di;    // for the step-2 levels (rows split by column parity), stride eval_di->stride
    int mstep;                   // buffer elements from one window of a row to the next (set per level)
};

// The job for one level: step-2 levels read integrals split by column parity, where the windows of
// a row (two columns apart) lie one element apart.
Job level_job(const Job& job, const Level& L) {
    Job j = job;
    const bool split = L.step == 2 && job.eval_di;
    if (split) j.eval = job.eval_di, j.stride = job.eval_di->stride;
    j.mstep = split ? 1 : L.step;
    return j;
}

struct TaskResult {
    std::vector<cv::Rect> rects;
    long long pixels = 0, windows = 0, deep = 0;
    double pyramid_seconds = 0;
};

// Resize and integrate the level pixels `roi` into `p`; window offsets are relative to its top-left.
LevelBuffers build_planes(const Job& job, const Level& L, const cv::Rect& roi, Planes& p, TaskResult& out) {
    const Model& m = *job.model;
    const auto t0 = std::chrono::steady_clock::now();
    const size_t pstride = static_cast<size_t>(roi.width);
    p.pixels.resize(pstride * static_cast<size_t>(roi.height));
    (*job.resizers)[static_cast<size_t>(&L - job.levels->data())]->run(*job.gray, roi, p.pixels.data(), pstride);
    const int half = job.eval->half;
    if (half > 0 && !m.has_tilted) {  // integrate straight into rows split by column parity
        const size_t ds = static_cast<size_t>(job.stride);
        // vector kernels read up to 8 elements past a row's last window, plus the window's width
        const size_t dsize = ds * static_cast<size_t>(roi.height + 1) + 64;
        if (p.dsum.size() < dsize) {
            p.dsum.resize(dsize);
            p.dsqsum.resize(dsize);
        }
        integral_split_u32(p.pixels.data(), pstride, roi.width, roi.height, reinterpret_cast<uint32_t*>(p.dsum.data()),
                           p.dsqsum.data(), ds, half);
        out.pixels += static_cast<long long>(roi.width) * roi.height;
        out.pyramid_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return LevelBuffers{p.dsum.data(), p.dsqsum.data(), nullptr};
    }
    if (half > 0) {  // with a tilted sum: integrate in plain rows, then split them by column parity
        const size_t ps = pstride + 1, rows = static_cast<size_t>(roi.height + 1);
        if (p.sum.size() < ps * rows + 64) {
            p.sum.resize(ps * rows + 64);
            p.sqsum.resize(ps * rows + 64);
        }
        if (m.has_tilted && p.tilted.size() < ps * rows + 64) p.tilted.resize(ps * rows + 64);
        integral_u32(p.pixels.data(), pstride, roi.width, roi.height, p.sum.data(), p.sqsum.data(), m.has_tilted ? p.tilted.data() : nullptr, ps);
        const size_t ds = static_cast<size_t>(job.stride);
        // vector kernels read up to 8 elements past a row's last window, plus the window's width
        const size_t dsize = ds * rows + 64;
        if (p.dsum.size() < dsize) {
            p.dsum.resize(dsize);
            p.dsqsum.resize(dsize);
        }
        if (m.has_tilted && p.dtilted.size() < dsize) p.dtilted.resize(dsize);
        const int cols = roi.width + 1;
        const auto split = [&](const auto& from, auto& to) {
            split_columns(reinterpret_cast<const uint32_t*>(from.data()), ps, cols, roi.height + 1, reinterpret_cast<uint32_t*>(to.data()), ds, half);
        };
        split(p.sum, p.dsum);
        split(p.sqsum, p.dsqsum);
        if (m.has_tilted) split(p.tilted, p.dtilted);
        out.pixels += static_cast<long long>(roi.width) * roi.height;
        out.pyramid_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return LevelBuffers{p.dsum.data(), p.dsqsum.data(), m.has_tilted ? p.dtilted.data() : nullptr};
    }
    const size_t istride = static_cast<size_t>(job.stride);
    // vector kernels read up to 16 elements past the last window of a row (lanes that are discarded)
    const size_t isize = istride * static_cast<size_t>(roi.height + 1) + 64;
    if (p.sum.size() < isize) {
        p.sum.resize(isize);
        p.sqsum.resize(isize);
    }
    if (m.has_tilted && p.tilted.size() < isize) p.tilted.resize(isize);
    integral_u32(p.pixels.data(), pstride, roi.width, roi.height, p.sum.data(), p.sqsum.data(), m.has_tilted ? p.tilted.data() : nullptr,
                 istride);
    out.pixels += static_cast<long long>(roi.width) * roi.height;
    out.pyramid_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return LevelBuffers{p.sum.data(), p.sqsum.data(), m.has_tilted ? p.tilted.data() : nullptr};
}

// The largest k in [lo, hi) whose first-stage verdict is not "stage-0 reject", or -1; verdicts are
// computed right to left, eight windows at a time, into res/vnf (indexed like the windows).
int last_non_reject(const Job& job, const LevelBuffers& buf, long row_base, int step, int lo, int hi, int8_t* res, float* vnf,
                    TaskResult& out) {
    // The nearest window often settles it: the scalar kernel tries it alone first (a vector kernel's
    // group of eight costs less than one window of the scalar one, which sums in double).
    if (hi > lo && job.first_stage == detail::first_stage_scalar) {
        job.first_stage(*job.eval, buf, row_base + static_cast<long>(hi - 1) * step, step, 1, res + hi - 1, vnf + hi - 1);
        out.windows++;
        if (res[hi - 1] != 0) return hi - 1;
        --hi;
    }
    while (hi > lo) {
        const int from = std::max(lo, hi - 8);
        job.first_stage(*job.eval, buf, row_base + static_cast<long>(from) * step, step, hi - from, res + from, vnf + from);
        out.windows += hi - from;
        for (int k = hi - 1; k >= from; --k)
            if (res[k] != 0) return k;
        hi = from;
    }
    return -1;
}

// Whether OpenCV's scan reaches the window at grid position x (> 0) in each of `rows`, found by
// walking left through chunks of the rows' band until a verdict other than "stage-0 reject" (after
// which the next window is always scanned) or the row start (always scanned). One band serves all
// the rows, so a walk costs little more than one row's.
std::vector<bool> scanned_at(const Job& job, const Level& L, const std::vector<int>& rows, int x, Scratch& sc, TaskResult& out) {
    const Model& m = *job.model;
    const int step = L.step;
    std::vector<int> known(rows.size(), -1);  // a grid position known to be scanned, per row
    size_t open = rows.size();
    for (int right = x, chunk = 16; right > 0 && open > 0; chunk = std::min(2 * chunk, 256)) {
        const int left = std::max(0, right - chunk * step);
        const int n = (right - left) / step;  // windows left, left + step, ..., right - step
        int y0 = -1, y1 = -1;
        for (size_t r = 0; r < rows.size(); ++r) {
            if (known[r] >= 0) continue;
            y0 = y0 < 0 ? rows[r] : std::min(y0, rows[r]);
            y1 = std::max(y1, rows[r]);
        }
        const LevelBuffers buf = build_planes(job, L, cv::Rect(left, y0, right - step + m.W - left, y1 + m.H - y0), sc.ext, out);
        sc.ext_res.resize(static_cast<size_t>(n));
        sc.ext_vnf.resize(static_cast<size_t>(n));
        for (size_t r = 0; r < rows.size(); ++r) {
            if (known[r] >= 0) continue;
            const long base = static_cast<long>(rows[r] - y0) * job.stride;
            const int k = last_non_reject(job, buf, base, job.mstep, 0, n, sc.ext_res.data(), sc.ext_vnf.data(), out);
            if (k >= 0) {
                known[r] = left + (k + 1) * step;
                --open;
            } else if (left == 0) {
                known[r] = 0;
                --open;
            }
        }
        right = left;
    }
    // every window in [known, x) is a stage-0 reject: scanned ones alternate with skipped ones
    std::vector<bool> out_state(rows.size());
    for (size_t r = 0; r < rows.size(); ++r) out_state[r] = ((x - std::max(known[r], 0)) / step) % 2 == 0;
    return out_state;
}

struct RowScan {
    const Job& job;
    const Level& L;
    const Box& bx;
    int x_start, n, first;
    LevelBuffers buf;
    Scratch& sc;
    TaskResult& out;

    // Scan row y. `at_start` is the scan state at x_start when known (-1: not known). Returns false,
    // having added nothing, when that state turns out to be needed and is not known.
    bool operator()(int y, int at_start) {
        const int step = L.step;
        const long row_base = static_cast<long>(y - bx.y0) * job.stride;
        const int img_w = job.gray->cols, img_h = job.gray->rows;
        const int ry = img_coord(y, L.scale);
        const int cy = ry + (std::min(ry + L.win_h, img_h) - ry) / 2;
        const cv::Mat& mask = *job.mask;
        const cv::Point org = job.mask_origin;
        int8_t* res = sc.res.data();
        float* vnf = sc.vnf.data();
        uint8_t* flags = sc.flags.data();
        const auto in_mask = [&](const uint8_t* mrow, int i) {
            const int c = sc.mask_col[static_cast<size_t>(i)];
            return c >= 0 && c < mask.cols && mrow[c];
        };
        // the row's windows of interest: [a, b]
        int a = first, b = n - 1;
        const uint8_t* mrow = nullptr;
        if (!mask.empty()) {
            if (cy - org.y < 0 || (cy - org.y) / job.mask_scale >= mask.rows) return true;
            mrow = mask.ptr<uint8_t>((cy - org.y) / job.mask_scale);
            while (a <= b && !in_mask(mrow, a)) ++a;
            while (b >= a && !in_mask(mrow, b)) --b;
            if (a > b) return true;
        }
        // Vector kernels take eight windows at a time: the lanes that would be idle at the span's end
        // go to its left instead, where their verdicts usually settle the scan state.
        const int a0 = std::max(0, a - (8 - (b - a + 1) % 8) % 8);
        const int ms = job.mstep;
        job.first_stage(*job.eval, buf, row_base + static_cast<long>(a0) * ms, ms, b - a0 + 1, res + a0, vnf + a0);
        out.windows += b - a0 + 1;
        // The scan state: a window is scanned unless the previous one was scanned and rejected by
        // stage 0, so the window after any other verdict is scanned. Only when the row's first such
        // verdict is a pass does its own state matter; it then follows from the state at a, by
        // parity through the rejects between, and that from a walk to the left.
        int f = a;
        while (f <= b && res[f] == 0) ++f;
        if (f > b) return true;  // only stage-0 rejects: nothing in this row
        int start = f + 1;
        bool scanned = true;
        if (res[f] == 1) {
            int k = a - 1;
            while (k >= a0 && res[k] == 0) --k;
            if (k < a0 && a0 > 0) k = last_non_reject(job, buf, row_base, ms, 0, a0, res, vnf, out);
            bool at_a;
            if (k >= 0) {
                at_a = (a - k - 1) % 2 == 0;
            } else {
                if (x_start > 0 && at_start < 0) return false;
                const bool at_0 = x_start == 0 || at_start == 1;
                at_a = a % 2 == 0 ? at_0 : !at_0;
            }
            start = f;
            scanned = (f - a) % 2 == 0 ? at_a : !at_a;
        }
        for (int i = start; i <= b; ++i) {
            if (!scanned) {
                scanned = true;
                continue;
            }
            const int8_t r = res[i];
            scanned = r != 0;
            if (r != 1 || (mrow && !in_mask(mrow, i))) continue;
            out.deep++;
            flags[i] = 1;
        }
        job.deep(*job.eval, buf, row_base + static_cast<long>(a) * ms, ms, b - a + 1, flags + a, vnf + a);
        for (int i = a; i <= b; ++i) {
            if (!flags[i]) continue;
            flags[i] = 0;
            out.rects.emplace_back(img_coord(x_start + i * step, L.scale), ry, L.win_w, L.win_h);
        }
        return true;
    }
};

// A worker's buffers, taken from the classifier's spares (or new) and given back at the end.
struct BorrowedScratch {
    Cascade::Impl& impl;
    std::unique_ptr<Scratch> sc;
    explicit BorrowedScratch(Cascade::Impl& i) : impl(i) {
        {
            std::lock_guard<std::mutex> lock(impl.mutex);
            if (!impl.spare.empty()) {
                sc = std::move(impl.spare.back());
                impl.spare.pop_back();
            }
        }
        if (!sc) sc = std::make_unique<Scratch>();
    }
    ~BorrowedScratch() {
        if (sc->bytes() > kMaxSpareScratchBytes) return;  // freed with sc
        std::lock_guard<std::mutex> lock(impl.mutex);
        try {
            impl.spare.push_back(std::move(sc));
        } catch (const std::bad_alloc&) {  // not kept: freed here
        }
    }
    BorrowedScratch(const BorrowedScratch&) = delete;
    BorrowedScratch& operator=(const BorrowedScratch&) = delete;
};

// Scan one region of one level. `x_start` is where the first stages begin (<= box.x0, a grid position).
void run_task(const Job& call_job, const Task& task, int x_start, Scratch& sc, TaskResult& out) {
    const Level& L = (*call_job.levels)[static_cast<size_t>(task.level)];
    const Job job = level_job(call_job, L);
    const Model& m = *job.model;
    const Box& bx = task.box;
    const int step = L.step;
    // level pixels needed: columns [x_start, x1 + W), rows [y0, y1 + H)
    const LevelBuffers buf =
        build_planes(job, L, cv::Rect(x_start, bx.y0, bx.x1 + m.W - x_start, bx.y1 + m.H - bx.y0), sc.main, out);
    const int n = (bx.x1 - x_start) / step + 1;
    sc.res.resize(static_cast<size_t>(n));
    sc.vnf.resize(static_cast<size_t>(n));
    sc.flags.assign(static_cast<size_t>(n), 0);
    // the mask column of each window's clipped centre (-1: left of the mask)
    sc.mask_col.resize(static_cast<size_t>(n));
    const int img_w = job.gray->cols;
    for (int i = 0; i < n; ++i) {
        const int rx = img_coord(x_start + i * step, L.scale);
        const int c = rx + (std::min(rx + L.win_w, img_w) - rx) / 2 - job.mask_origin.x;
        sc.mask_col[static_cast<size_t>(i)] = c < 0 ? -1 : c / job.mask_scale;
    }
    RowScan scan{job, L, bx, x_start, n, (bx.x0 - x_start) / step, buf, sc, out};
    std::vector<int> pending;  // rows whose scan state must come from left of the region
    for (int y = bx.y0; y <= bx.y1; y += step)
        if (!scan(y, -1)) pending.push_back(y);
    if (pending.empty()) return;
    const std::vector<bool> state = scanned_at(job, L, pending, x_start, sc, out);
    for (size_t r = 0; r < pending.size(); ++r) scan(pending[r], state[r] ? 1 : 0);
}

// Grid range of windows whose (clipped) centre falls in [c0, c1] along one axis.
bool centre_range(int c0, int c1, int grid, int step, float s, int win, int img, int& g0, int& g1) {
    g0 = -1;
    g1 = -1;
    for (int g = 0; g < grid; g += step) {
        const int r = img_coord(g, s);
        const int c = r + (std::min(r + win, img) - r) / 2;
        if (c < c0) continue;
        if (c > c1) break;
        if (g0 < 0) g0 = g;
        g1 = g;
    }
    return g0 >= 0;
}

// Grid range of windows that (clipped to the image) lie inside [a0, a1) along one axis.
bool inside_range(int a0, int a1, int grid, int step, float s, int win, int img, int& g0, int& g1) {
    g0 = -1;
    g1 = -1;
    for (int g = 0; g < grid; g += step) {
        const int r = img_coord(g, s);
        if (r < a0) continue;
        if (std::min(r + win, img) > a1) break;
        if (g0 < 0) g0 = g;
        g1 = g;
    }
    return g0 >= 0;
}

// Boxes whose windows overlap must merge (a window is scanned once); boxes whose pixel regions
// overlap merge too when the merged region is no larger than the two apart (pixels are the cost
// there, and the windows between them only get their first stage).
std::vector<Box> merge_boxes(std::vector<Box> boxes, int W, int H, int left_margin) {
    const auto area = [&](const Box& b) {
        return static_cast<long long>(b.x1 + W - std::max(0, b.x0 - left_margin)) * (b.y1 + H - b.y0);
    };
    const auto must_merge = [&](const Box& a, const Box& b, Box& u) {
        u = Box{std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
        return (a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1) || area(u) <= area(a) + area(b);
    };
    // Box i takes every later box it must merge with, looking again at the rest each time it grows;
    // passes repeat until one merges nothing (a box grown late may reach an earlier one). Each merge
    // removes a box, so a pass costs O(n^2) checks however many merges it makes.
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t i = 0; i < boxes.size(); ++i) {
            for (size_t j = i + 1; j < boxes.size();) {
                Box u{};
                if (must_merge(boxes[i], boxes[j], u)) {
                    boxes[i] = u;
                    boxes.erase(boxes.begin() + static_cast<long>(j));
                    changed = true;
                    j = i + 1;
                } else {
                    ++j;
                }
            }
        }
    }
    std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.y0 != b.y0 ? a.y0 < b.y0 : a.x0 < b.x0; });
    return boxes;
}

// A mask of more parts than this is scanned as one box around them all. A capped candidate band of a
// large frame holds some tens of scattered parts (a 1920x1080 frame's 50-80, where 640x480 has 15-35);
// one box around them costs the whole frame's pixels at every level. Measured on a 1920x1080 frame
// (a 19-stage cascade, scale factor 1.2): 64 scattered dots cost 4 ms as their own boxes against 39 ms
// as one, 256 dots 16 ms against 41; 1,000 dots, above the limit, 35-39 ms as one box. The limit keeps
// the merging of boxes, quadratic in their number, bounded.
constexpr size_t kMaxMaskRegions = 256;

// Bounding boxes of the mask's 8-connected parts, measured on C x C cells of the mask (so a box may
// exceed its part by up to C - 1 mask pixels; rows are trimmed to the exact mask later). More than
// kMaxMaskRegions parts become one box. C is 4 for a mask at the image's size, less for a coarse one (mask_scale).
std::vector<cv::Rect> mask_regions(const cv::Mat& mask, int C) {
    const int gw = (mask.cols + C - 1) / C, gh = (mask.rows + C - 1) / C;
    std::vector<uint8_t> occ(static_cast<size_t>(gw) * static_cast<size_t>(gh), 0);
    // A cell row is occupied where the OR of its C mask rows is non-zero: the rows are OR-ed into one
    // (a loop the compiler vectorises), which is then read eight columns at a time.
    std::vector<uint8_t> any(static_cast<size_t>(gw) * static_cast<size_t>(C) + 8, 0);
    for (int cy = 0; cy < gh; ++cy) {
        const int y0 = cy * C, y1 = std::min(y0 + C, mask.rows);
        uint8_t* row = any.data();
        std::memcpy(row, mask.ptr<uint8_t>(y0), static_cast<size_t>(mask.cols));
        for (int y = y0 + 1; y < y1; ++y) {
            const uint8_t* r = mask.ptr<uint8_t>(y);
            for (int x = 0; x < mask.cols; ++x) row[x] |= r[x];
        }
        uint8_t* o = &occ[static_cast<size_t>(cy) * static_cast<size_t>(gw)];
        int x = 0;
        if (C == 4) {  // two cells a test
            for (; x + 8 <= mask.cols; x += 8) {
                uint64_t v;
                std::memcpy(&v, row + x, 8);
                if (!v) continue;
                uint32_t lo, hi;
                std::memcpy(&lo, row + x, 4);
                std::memcpy(&hi, row + x + 4, 4);
                o[x / 4] = lo != 0;
                o[x / 4 + 1] = hi != 0;
            }
        }
        for (; x < mask.cols; ++x)
            if (row[x]) o[x / C] = 1;
    }
    std::vector<cv::Rect> out;
    for (const CellBox& c : grid_parts(occ, gw, gh))
        out.emplace_back(c.x0 * C, c.y0 * C, std::min((c.x1 + 1) * C, mask.cols) - c.x0 * C, std::min((c.y1 + 1) * C, mask.rows) - c.y0 * C);
    if (out.size() > kMaxMaskRegions) {
        cv::Rect all = out[0];
        for (const cv::Rect& r : out) all |= r;
        out.assign(1, all);
    }
    return out;
}

void check_params(const cv::Mat& gray, const DetectParams& p, const cv::Mat& mask) {
    if (gray.type() != CV_8UC1) throw std::invalid_argument("image must be CV_8UC1");
    if (gray.empty()) throw std::invalid_argument("image is empty");
    if (!(p.scale_factor > 1.0) || !std::isfinite(p.scale_factor)) throw std::invalid_argument("scale_factor must be > 1");
    if (p.min_neighbors < 0) throw std::invalid_argument("min_neighbors must be >= 0");
    if (p.min_size.width < 0 || p.min_size.height < 0) throw std::invalid_argument("min_size must be >= 0");
    if (p.max_size.width < 0 || p.max_size.height < 0) throw std::invalid_argument("max_size must be >= 0");
    if (p.num_threads < 1) throw std::invalid_argument("num_threads must be >= 1");
    if (p.mask_scale < 1) throw std::invalid_argument("mask_scale must be >= 1");
    const int s = p.mask_scale;
    if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != cv::Size((gray.cols + s - 1) / s, (gray.rows + s - 1) / s)))
        throw std::invalid_argument(s == 1 ? "mask must be CV_8UC1 of the image's size" : "mask must be CV_8UC1 of the image's size / mask_scale (rounded up)");
}

}  // namespace

Cascade::Cascade(CascadeData data) : impl_(new Impl{prepare(std::move(data))}) {}
Cascade::~Cascade() = default;
Cascade::Impl::~Impl() = default;

cv::Size Cascade::window_size() const { return {impl_->model.W, impl_->model.H}; }
FeatureType Cascade::feature_type() const { return impl_->model.type; }
int Cascade::num_stages() const { return static_cast<int>(impl_->model.stages.size()); }

namespace {

std::vector<cv::Rect> run_detect(Cascade::Impl& impl, const cv::Mat& gray, const DetectParams& params, const cv::Mat& mask,
                                 const std::vector<SizedRegion>* sized, DetectStats* stats) {
    check_params(gray, params, mask);
    Cascade::Impl* impl_ = &impl;
    const Model& m = impl_->model;
    std::shared_ptr<const Plan> plan;
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        auto& plans = impl_->plans;
        for (size_t i = 0; i < plans.size() && !plan; ++i) {
            if (plans[i]->fits(gray.size(), params)) {
                plan = plans[i];
                std::rotate(plans.begin(), plans.begin() + static_cast<long>(i), plans.begin() + static_cast<long>(i) + 1);
            }
        }
    }
    if (!plan) {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        plan = std::make_shared<const Plan>(m, gray.size(), params, impl_->resizers, impl_->evaluators);
        impl_->plans.insert(impl_->plans.begin(), plan);
        if (impl_->plans.size() > 16) impl_->plans.pop_back();  // the pipeline uses one per size band
    }
    const std::vector<Level>& levels = plan->levels;
    const Evaluator& eval = *plan->eval;
    const int stride = eval.stride;
    detail::FirstStageFn fs = detail::first_stage_scalar;
    detail::DeepFn deep = detail::deep_scalar;
#if defined(AHCC_HAVE_AVX2)
    const bool vector_trees = m.type == FeatureType::haar && m.max_tree_nodes <= detail::kMaxVectorTreeNodes;
    if ((m.stumps || vector_trees) && simd_at_least(SimdLevel::avx2)) {
        fs = detail::first_stage_avx2;
        deep = detail::deep_avx2;
    }
#endif
    const Job job{&m, &gray, &mask, cv::Point(0, 0), params.mask_scale, &levels, &plan->resizers, &eval, stride, fs, deep, 16,
                  plan->eval_di.get(), 1};

    const bool masked = !mask.empty() || sized;
    // regions on cells of about 4 image pixels
    const int cell = params.mask_scale >= 4 ? 1 : params.mask_scale >= 2 ? 2 : 4;
    std::vector<cv::Rect> regions = mask.empty() ? std::vector<cv::Rect>() : mask_regions(mask, cell);
    if (params.mask_scale > 1) {  // the mask's regions in image pixels
        const int s = params.mask_scale;
        for (cv::Rect& r : regions) {
            const int x1 = std::min((r.x + r.width) * s, gray.cols), y1 = std::min((r.y + r.height) * s, gray.rows);
            r = cv::Rect(r.x * s, r.y * s, x1 - r.x * s, y1 - r.y * s);
        }
    }
    static const cv::Mat no_mask;
    std::deque<cv::Mat> level_masks;  // sized regions whose boxes had to merge: the exact window centres
    std::vector<Task> tasks;
    for (size_t li = 0; li < levels.size(); ++li) {
        const Level& L = levels[li];
        const int gw = L.grid_w - 1 - (L.grid_w - 1) % L.step;  // last grid position
        const int gh = L.grid_h - 1 - (L.grid_h - 1) % L.step;
        if (!masked) {
            tasks.push_back({static_cast<int>(li), {0, 0, gw, gh}, nullptr, cv::Point(0, 0)});
            continue;
        }
        std::vector<Box> boxes;
        if (sized) {
            // The grid positions of the windows inside each admitting region's box, exactly.
            for (const SizedRegion& r : *sized) {
                const bool admits = L.win_w >= r.min_size.width && L.win_h >= r.min_size.height &&
                                    (r.max_size.width == 0 || L.win_w <= r.max_size.width) &&
                                    (r.max_size.height == 0 || L.win_h <= r.max_size.height);
                Box bx{};
                if (!admits || !inside_range(r.box.x, r.box.x + r.box.width, L.grid_w, L.step, L.scale, L.win_w, gray.cols, bx.x0, bx.x1) ||
                    !inside_range(r.box.y, r.box.y + r.box.height, L.grid_h, L.step, L.scale, L.win_h, gray.rows, bx.y0, bx.y1))
                    continue;
                boxes.push_back(bx);
            }
        } else {
            for (const cv::Rect& r : regions) {
                Box bx{};
                if (!centre_range(r.x, r.x + r.width - 1, L.grid_w, L.step, L.scale, L.win_w, gray.cols, bx.x0, bx.x1)) continue;
                if (!centre_range(r.y, r.y + r.height - 1, L.grid_h, L.step, L.scale, L.win_h, gray.rows, bx.y0, bx.y1)) continue;
                boxes.push_back(bx);
            }
        }
        const std::vector<Box> merged = merge_boxes(boxes, m.W, m.H, job.margin * L.step);
        const cv::Mat* level_mask = nullptr;
        cv::Point origin(0, 0);
        if (sized) {
            level_mask = &no_mask;  // unmerged boxes hold exactly the wanted windows
            if (merged.size() != boxes.size()) {
                // A merged box also covers windows of no region: test the centres of the wanted ones
                // on a mask spanning just those centres.
                const auto centre = [&](int g, int win, int img) {
                    const int r = img_coord(g, L.scale);
                    return r + (std::min(r + win, img) - r) / 2;
                };
                std::vector<cv::Rect> centres;
                cv::Rect span;
                for (const Box& bx : boxes) {
                    const int cx0 = centre(bx.x0, L.win_w, gray.cols), cx1 = centre(bx.x1, L.win_w, gray.cols);
                    const int cy0 = centre(bx.y0, L.win_h, gray.rows), cy1 = centre(bx.y1, L.win_h, gray.rows);
                    centres.push_back(cv::Rect(cx0, cy0, cx1 - cx0 + 1, cy1 - cy0 + 1) & cv::Rect(0, 0, gray.cols, gray.rows));
                    span = span.area() ? (span | centres.back()) : centres.back();
                }
                cv::Mat lm(std::max(span.height, 1), std::max(span.width, 1), CV_8UC1, cv::Scalar(0));
                for (const cv::Rect& c : centres)
                    if (c.area()) lm(c - span.tl()).setTo(255);
                level_masks.push_back(lm);
                level_mask = &level_masks.back();
                origin = span.tl();
            }
        }
        for (const Box& bx : merged) tasks.push_back({static_cast<int>(li), bx, level_mask, origin});
    }

    std::vector<TaskResult> results(tasks.size());
    std::atomic<size_t> next{0};
    auto worker = [&]() {
        BorrowedScratch borrowed(*impl_);
        Scratch& sc = *borrowed.sc;
        for (size_t t; (t = next.fetch_add(1)) < tasks.size();) {
            const Task& task = tasks[t];
            const Level& L = levels[static_cast<size_t>(task.level)];
            const int x_start = std::max(0, task.box.x0 - job.margin * L.step);
            Job task_job = job;
            if (task.mask) task_job.mask = task.mask, task_job.mask_origin = task.mask_origin, task_job.mask_scale = 1;
            run_task(task_job, task, x_start, sc, results[t]);
        }
    };
    const int nthreads = std::min<int>(params.num_threads, static_cast<int>(std::max<size_t>(tasks.size(), 1)));
    if (nthreads <= 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (int i = 1; i < nthreads; ++i) pool.emplace_back(worker);
        worker();
        for (std::thread& th : pool) th.join();
    }

    std::vector<cv::Rect> rects;
    DetectStats s;
    s.levels = static_cast<long long>(levels.size());
    for (const TaskResult& r : results) {
        rects.insert(rects.end(), r.rects.begin(), r.rects.end());
        s.pixels += r.pixels;
        s.windows += r.windows;
        s.deep_windows += r.deep;
        s.pyramid_seconds += r.pyramid_seconds;
    }
    if (stats) *stats = s;
    group_rectangles(rects, params.min_neighbors, 0.2);
    const cv::Rect frame(0, 0, gray.cols, gray.rows);
    std::vector<cv::Rect> out;
    out.reserve(rects.size());
    for (const cv::Rect& r : rects) {
        const cv::Rect c = r & frame;
        if (c.area() > 0) out.push_back(c);
    }
    return out;
}

}  // namespace

std::vector<cv::Rect> Cascade::detect_multi_scale(const cv::Mat& gray, const DetectParams& params, const cv::Mat& mask,
                                                  DetectStats* stats) const {
    return run_detect(*impl_, gray, params, mask, nullptr, stats);
}

std::vector<cv::Rect> Cascade::detect_in_regions(const cv::Mat& gray, const DetectParams& params,
                                                 const std::vector<SizedRegion>& regions, DetectStats* stats) const {
    for (const SizedRegion& r : regions) {
        if (r.box.width < 0 || r.box.height < 0 || r.min_size.width < 0 || r.min_size.height < 0 || r.max_size.width < 0 ||
            r.max_size.height < 0)
            throw std::invalid_argument("regions: negative box or size");
    }
    return run_detect(*impl_, gray, params, cv::Mat(), &regions, stats);
}

}  // namespace ahcc
