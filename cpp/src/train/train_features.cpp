// Training features: enumeration in traincascade's order and values over training windows.
#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "ahcc/train/train.hpp"
#include "train_eval.hpp"

namespace ahcc {

namespace {

TrainFeature haar(bool tilted, std::array<int, 4> r0, float w0, std::array<int, 4> r1, float w1,
                  std::array<int, 4> r2 = {0, 0, 0, 0}, float w2 = 0.f) {
    TrainFeature f;
    f.tilted = tilted;
    f.rect = {r0, r1, r2};
    f.weight = {w0, w1, w2};
    return f;
}

}  // namespace

std::vector<TrainFeature> haar_features(int W, int H, HaarMode mode) {
    if (W < 3 || H < 3) throw std::invalid_argument("window must be at least 3x3");
    std::vector<TrainFeature> out;
    const bool core = mode != HaarMode::basic, all = mode == HaarMode::all;
    for (int x = 0; x < W; ++x)
        for (int y = 0; y < H; ++y)
            for (int dx = 1; dx <= W; ++dx)
                for (int dy = 1; dy <= H; ++dy) {
                    if (x + dx * 2 <= W && y + dy <= H) out.push_back(haar(false, {x, y, dx * 2, dy}, -1, {x + dx, y, dx, dy}, 2));
                    if (x + dx <= W && y + dy * 2 <= H) out.push_back(haar(false, {x, y, dx, dy * 2}, -1, {x, y + dy, dx, dy}, 2));
                    if (x + dx * 3 <= W && y + dy <= H) out.push_back(haar(false, {x, y, dx * 3, dy}, -1, {x + dx, y, dx, dy}, 3));
                    if (x + dx <= W && y + dy * 3 <= H) out.push_back(haar(false, {x, y, dx, dy * 3}, -1, {x, y + dy, dx, dy}, 3));
                    if (core) {
                        if (x + dx * 4 <= W && y + dy <= H)
                            out.push_back(haar(false, {x, y, dx * 4, dy}, -1, {x + dx, y, dx * 2, dy}, 2));
                        if (x + dx <= W && y + dy * 4 <= H)
                            out.push_back(haar(false, {x, y, dx, dy * 4}, -1, {x, y + dy, dx, dy * 2}, 2));
                    }
                    if (x + dx * 2 <= W && y + dy * 2 <= H)
                        out.push_back(haar(false, {x, y, dx * 2, dy * 2}, -1, {x, y, dx, dy}, 2, {x + dx, y + dy, dx, dy}, 2));
                    if (core && x + dx * 3 <= W && y + dy * 3 <= H)
                        out.push_back(haar(false, {x, y, dx * 3, dy * 3}, -1, {x + dx, y + dy, dx, dy}, 9));
                    if (all) {
                        if (x + 2 * dx <= W && y + 2 * dx + dy <= H && x - dy >= 0)
                            out.push_back(haar(true, {x, y, dx * 2, dy}, -1, {x, y, dx, dy}, 2));
                        if (x + dx <= W && y + dx + 2 * dy <= H && x - 2 * dy >= 0)
                            out.push_back(haar(true, {x, y, dx, 2 * dy}, -1, {x, y, dx, dy}, 2));
                        if (x + 3 * dx <= W && y + 3 * dx + dy <= H && x - dy >= 0)
                            out.push_back(haar(true, {x, y, dx * 3, dy}, -1, {x + dx, y + dx, dx, dy}, 3));
                        if (x + dx <= W && y + dx + 3 * dy <= H && x - 3 * dy >= 0)
                            out.push_back(haar(true, {x, y, dx, 3 * dy}, -1, {x - dy, y + dy, dx, dy}, 3));
                        if (x + 4 * dx <= W && y + 4 * dx + dy <= H && x - dy >= 0)
                            out.push_back(haar(true, {x, y, dx * 4, dy}, -1, {x + dx, y + dx, dx * 2, dy}, 2));
                        if (x + dx <= W && y + dx + 4 * dy <= H && x - 4 * dy >= 0)
                            out.push_back(haar(true, {x, y, dx, 4 * dy}, -1, {x - dy, y + dy, dx, 2 * dy}, 2));
                    }
                }
    return out;
}

std::vector<TrainFeature> lbp_features(int W, int H) {
    if (W < 3 || H < 3) throw std::invalid_argument("window must be at least 3x3");
    std::vector<TrainFeature> out;
    for (int x = 0; x < W; ++x)
        for (int y = 0; y < H; ++y)
            for (int w = 1; w <= W / 3; ++w)
                for (int h = 1; h <= H / 3; ++h)
                    if (x + 3 * w <= W && y + 3 * h <= H) {
                        TrainFeature f;
                        f.rect[0] = {x, y, w, h};
                        out.push_back(f);
                    }
    return out;
}

void parallel_chunks(int n, int threads, const std::function<void(int, int)>& fn) {
    const int t = std::max(1, std::min(threads, n));
    if (t <= 1) {
        if (n > 0) fn(0, n);
        return;
    }
    std::vector<std::thread> pool;
    std::vector<std::exception_ptr> errors(static_cast<size_t>(t));
    auto run = [&](int k) {
        try {
            fn(static_cast<int>(static_cast<int64_t>(n) * k / t), static_cast<int>(static_cast<int64_t>(n) * (k + 1) / t));
        } catch (...) {
            errors[static_cast<size_t>(k)] = std::current_exception();
        }
    };
    for (int k = 1; k < t; ++k) pool.emplace_back(run, k);
    run(0);
    for (auto& th : pool) th.join();
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
}

TrainSamples::TrainSamples(const uint8_t* pixels, int count, int width, int height, bool lbp, bool tilted)
    : n_(count), w_(width), h_(height), lbp_(lbp) {
    if (count < 0 || width < 3 || height < 3) throw std::invalid_argument("samples: bad count or window");
    const int S = (w_ + 1) * (h_ + 1);
    sum_.assign(static_cast<size_t>(S) * static_cast<size_t>(n_), 0);
    if (tilted) tilted_.assign(sum_.size(), 0);
    norm_.assign(static_cast<size_t>(n_), 0.f);
    const double area = static_cast<double>((w_ - 2) * (h_ - 2));
    cv::Mat sum, sq, tl;
    for (int i = 0; i < n_; ++i) {
        const cv::Mat img(h_, w_, CV_8UC1, const_cast<uint8_t*>(pixels) + static_cast<size_t>(i) * static_cast<size_t>(w_ * h_));
        if (tilted)
            cv::integral(img, sum, sq, tl, CV_32S, CV_64F);
        else
            cv::integral(img, sum, CV_32S);
        const int32_t* ps = sum.ptr<int32_t>();
        for (int p = 0; p < S; ++p) sum_[static_cast<size_t>(p) * static_cast<size_t>(n_) + static_cast<size_t>(i)] = ps[p];
        if (tilted) {
            const int32_t* pt = tl.ptr<int32_t>();
            for (int p = 0; p < S; ++p) tilted_[static_cast<size_t>(p) * static_cast<size_t>(n_) + static_cast<size_t>(i)] = pt[p];
        }
        // inner window (1, 1, w-2, h-2): exact integer sums
        int64_t s = 0, q = 0;
        for (int y = 1; y < h_ - 1; ++y)
            for (int x = 1; x < w_ - 1; ++x) {
                const int v = img.at<uint8_t>(y, x);
                s += v;
                q += v * v;
            }
        norm_[static_cast<size_t>(i)] =
            static_cast<float>(std::sqrt(area * static_cast<double>(q) - static_cast<double>(s) * static_cast<double>(s)));
    }
}

float TrainSamples::value(const TrainFeature& f, int i) const {
    float v;
    values_range(f, i, i + 1, &v);
    return v;
}

void TrainSamples::values(const TrainFeature& f, float* out) const { values_range(f, 0, n_, out); }

void TrainSamples::values_range(const TrainFeature& f, int b, int e, float* out) const {
    using namespace train_detail;
    const int stride = w_ + 1;
    const size_t n = static_cast<size_t>(n_);
    if (lbp_) {
        int p[16];
        lbp_offsets(f, stride, p);
        for (int i = b; i < e; ++i) {
            const int32_t* s = sum_.data() + i;
            out[i - b] = static_cast<float>(lbp_code(p, [&](int q) { return s[static_cast<size_t>(q) * n]; }));
        }
        return;
    }
    if (f.tilted && tilted_.empty()) throw std::invalid_argument("samples were prepared without the tilted integral");
    // haar_value's arithmetic, unrolled over contiguous corner rows so that it vectorises
    const Offsets o = haar_offsets(f, stride);
    const int32_t* base = f.tilted ? tilted_.data() : sum_.data();
    const int32_t* a[3][4];
    for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 4; ++c) a[k][c] = base + static_cast<size_t>(k < o.nrect ? o.p[k][c] : 0) * n;
    const float w0 = o.w[0], w1 = o.w[1], w2 = o.w[2];
    const float* nf = norm_.data();
    float* dst = out - b;
    if (o.nrect == 2) {
        for (int i = b; i < e; ++i) {
            const float r = w0 * static_cast<float>(a[0][0][i] - a[0][1][i] - a[0][2][i] + a[0][3][i]) +
                            w1 * static_cast<float>(a[1][0][i] - a[1][1][i] - a[1][2][i] + a[1][3][i]);
            const float q = r / (nf[i] == 0.f ? 1.f : nf[i]);
            dst[i] = nf[i] == 0.f ? 0.f : q;
        }
    } else {
        for (int i = b; i < e; ++i) {
            float r = w0 * static_cast<float>(a[0][0][i] - a[0][1][i] - a[0][2][i] + a[0][3][i]) +
                      w1 * static_cast<float>(a[1][0][i] - a[1][1][i] - a[1][2][i] + a[1][3][i]);
            r += w2 * static_cast<float>(a[2][0][i] - a[2][1][i] - a[2][2][i] + a[2][3][i]);
            const float q = r / (nf[i] == 0.f ? 1.f : nf[i]);
            dst[i] = nf[i] == 0.f ? 0.f : q;
        }
    }
}

void train_feature_values(const std::vector<TrainFeature>& features, const TrainSamples& s, float* out, int threads) {
    const size_t n = static_cast<size_t>(s.count());
    parallel_chunks(static_cast<int>(features.size()), threads, [&](int b, int e) {
        for (int f = b; f < e; ++f) s.values(features[static_cast<size_t>(f)], out + static_cast<size_t>(f) * n);
    });
}

}  // namespace ahcc
