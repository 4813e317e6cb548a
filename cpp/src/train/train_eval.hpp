#pragma once
// Private to the trainer: one definition of a feature's training value over any integral layout.
// An accessor at(p) returns the integral at corner offset p (p = x + stride * y) of one window.
#include <cstdint>

#include "ahcc/train/train.hpp"

namespace ahcc {
namespace train_detail {

constexpr float kThresholdEps = 1e-5f;

struct Offsets {
    int p[3][4];
    float w[3];
    int nrect;
};

inline Offsets haar_offsets(const TrainFeature& f, int stride) {
    Offsets o{};
    o.nrect = f.weight[2] != 0.f ? 3 : 2;
    for (int k = 0; k < 3; ++k) {
        const auto& r = f.rect[static_cast<size_t>(k)];
        const int x = r[0], y = r[1], w = r[2], h = r[3];
        if (f.tilted) {
            o.p[k][0] = x + stride * y;
            o.p[k][1] = x - h + stride * (y + h);
            o.p[k][2] = x + w + stride * (y + w);
            o.p[k][3] = x + w - h + stride * (y + w + h);
        } else {
            o.p[k][0] = x + stride * y;
            o.p[k][1] = x + w + stride * y;
            o.p[k][2] = x + stride * (y + h);
            o.p[k][3] = x + w + stride * (y + h);
        }
        o.w[k] = f.weight[static_cast<size_t>(k)];
    }
    return o;
}

/// float(w0*S0 + w1*S1 [+ w2*S2]) / nf, 0 when nf is 0 (traincascade's order of operations).
template <class A>
inline float haar_value(const Offsets& o, const A& at, float nf) {
    float r = o.w[0] * static_cast<float>(at(o.p[0][0]) - at(o.p[0][1]) - at(o.p[0][2]) + at(o.p[0][3])) +
              o.w[1] * static_cast<float>(at(o.p[1][0]) - at(o.p[1][1]) - at(o.p[1][2]) + at(o.p[1][3]));
    if (o.nrect == 3) r += o.w[2] * static_cast<float>(at(o.p[2][0]) - at(o.p[2][1]) - at(o.p[2][2]) + at(o.p[2][3]));
    return nf == 0.f ? 0.f : r / nf;
}

inline void lbp_offsets(const TrainFeature& f, int stride, int p[16]) {
    const auto& r = f.rect[0];
    for (int l = 0; l < 4; ++l)
        for (int k = 0; k < 4; ++k) p[l * 4 + k] = (r[0] + k * r[2]) + stride * (r[1] + l * r[3]);
}

/// The 8-bit code: neighbour cell sums compared (>=) with the centre; TL 128 ... L 1.
template <class A>
inline int lbp_code(const int p[16], const A& at) {
    auto S = [&](int a, int b, int c, int d) { return at(p[a]) - at(p[b]) - at(p[c]) + at(p[d]); };
    const int c = S(5, 6, 9, 10);
    return (S(0, 1, 4, 5) >= c ? 128 : 0) | (S(1, 2, 5, 6) >= c ? 64 : 0) | (S(2, 3, 6, 7) >= c ? 32 : 0) |
           (S(6, 7, 10, 11) >= c ? 16 : 0) | (S(10, 11, 14, 15) >= c ? 8 : 0) | (S(9, 10, 13, 14) >= c ? 4 : 0) |
           (S(8, 9, 12, 13) >= c ? 2 : 0) | (S(4, 5, 8, 9) >= c ? 1 : 0);
}

inline bool subset_has(const std::array<int32_t, 8>& s, int code) {
    return (static_cast<uint32_t>(s[static_cast<size_t>(code >> 5)]) >> (code & 31)) & 1u;
}

/// Stage sum of one window (training rule: Haar left when value <= threshold, LBP left when the bit is set).
/// value(feature index) gives the window's training value of that feature.
template <class V>
inline double stage_sum(const TrainStage& st, const V& value) {
    double sum = 0.0;
    for (const TrainTree& t : st.trees) {
        int node = 0;
        for (;;) {
            const size_t k = static_cast<size_t>(node);
            const float v = value(t.feature[k]);
            const bool left = t.subset.empty() ? v <= t.threshold[k] : subset_has(t.subset[k], static_cast<int>(v));
            const int child = left ? t.left[k] : t.right[k];
            if (child <= 0) {
                sum += static_cast<double>(t.leaves[static_cast<size_t>(-child)]);
                break;
            }
            node = child;
        }
    }
    return sum;
}

inline bool stage_accepts(double sum, float threshold) { return !(sum < static_cast<double>(threshold - kThresholdEps)); }

}  // namespace train_detail
}  // namespace ahcc
