#pragma once
// Private to the trainer: the split search of a tree's root over the sort cache, eight features at a
// time (one per vector lane). The lanes reproduce the scalar search in train_boost.cpp step for
// step: the same additions in the same order, the same candidate test, so every figure is bit-equal.
#include <cstdint>
#include <limits>

namespace ahcc {
namespace train_detail {

/// Features per group of the sort cache: entry (f, j) lives at order[(f / 8) * n * 8 + j * 8 + f % 8].
constexpr int kCacheGroup = 8;

struct RootBest {
    double score = -std::numeric_limits<double>::infinity();
    int feature = -1;
    int prev = -1, cur = -1;  // the active samples on either side of the threshold
    double wl = 0, wyl = 0;
};

/// One node holding every active sample: its sort cache and this round's weights.
struct RootSearch {
    const uint16_t* order;  // the sort cache (16-bit entries: index | 0x8000 where the value rises)
    int n;                  // samples
    int nfeat;              // features (the last group may be padded)
    const double* wsel;     // w[i] for active samples, -1 for the others
    const double* wy;       // w[i] * y[i]
    const double* pairs;    // wsel[i] and wy[i] side by side (16-byte aligned): one load per sample
    double totw, totwy;     // totals over the active samples
};

namespace {  // internal linkage: each kernel file keeps its own copy, built for its instruction set

/// The rare path of both kernels: lanes (bits of `mask`) whose pre-test passed get the exact test and,
/// when they win, the record, as in the scalar search; bs[l] follows lanes[l].score.
inline void record_lanes(int mask, int g, int nfeat, const double* L, const double* yl, const double* num,
                         const double* den, const int* prev, const int* cur, RootBest* lanes, double* bs) {
    for (int l = 0; l < kCacheGroup; ++l) {
        if (!((mask >> l) & 1)) continue;
        const int f = g * kCacheGroup + l;
        if (f >= nfeat) continue;
        RootBest& b = lanes[l];
        const double score = num[l] / den[l];
        if (score > b.score || (score == b.score && b.feature < 0)) {
            b.score = bs[l] = score;
            b.feature = f;
            b.prev = prev[l];
            b.cur = cur[l];
            b.wl = L[l];
            b.wyl = yl[l];
        }
    }
}

/// bs[l] = lane l's best score for group g; +inf on padding lanes, so that they never pass the pre-test.
inline void lane_bests(const RootSearch& a, int g, const RootBest* lanes, double* bs) {
    for (int l = 0; l < kCacheGroup; ++l)
        bs[l] = g * kCacheGroup + l < a.nfeat ? lanes[l].score : std::numeric_limits<double>::infinity();
}

}  // namespace

/// Searches groups [gb, ge); lanes[l] keeps lane l's best so far (features g * 8 + l).
void search_root_avx2(const RootSearch& a, int gb, int ge, RootBest lanes[kCacheGroup]);
void search_root_avx512(const RootSearch& a, int gb, int ge, RootBest lanes[kCacheGroup]);

}  // namespace train_detail
}  // namespace ahcc
