// AVX2 window kernels (Haar stumps and small trees, LBP stumps): eight neighbouring windows of one row per
// iteration.
//
// Compiled with -mavx2 -mno-fma and -ffp-contract=off; called only when the CPU has AVX2. Every lane
// performs the scalar kernel's operations in the same order and precision (int32 rectangle sums,
// float feature values, double variance rule), so verdicts are identical. Stage sums are the one
// exception, and only in how they get there: stump stages first sum their leaves in float, which
// settles a window whose float sum lies outside the stage's band of doubt (Stage::sure_below and
// sure_above, wider than the rounding error of both sums); a group with a window inside it sums that
// stage again in double, in the scalar kernel's order.
// Lanes past the row's last window read integral memory that the caller pads, and are discarded.
#include <immintrin.h>

#include "cascade_kernels.hpp"

namespace ahcc {
namespace detail {
namespace {

// Eight int32 values at p, p + STEP, ..., p + 7 * STEP.
template <int STEP>
inline __m256i load8(const int32_t* p) {
    if constexpr (STEP == 1) {
        return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    } else {
        const __m256 a = _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
        const __m256 b = _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 8)));
        const __m256 even = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0));  // a0 a2 b0 b2 | a4 a6 b4 b6
        return _mm256_permute4x64_epi64(_mm256_castps_si256(even), _MM_SHUFFLE(3, 1, 2, 0));
    }
}

template <int STEP>
inline __m256i rect8(const int32_t* p, const int* o) {
    return _mm256_add_epi32(_mm256_sub_epi32(_mm256_sub_epi32(load8<STEP>(p + o[0]), load8<STEP>(p + o[1])), load8<STEP>(p + o[2])),
                            load8<STEP>(p + o[3]));
}

// uint32 lanes (low or high half) to double
inline __m256d u32_to_pd(__m128i v) {
    const __m256d d = _mm256_cvtepi32_pd(v);
    const __m256d wrap = _mm256_and_pd(_mm256_cmp_pd(d, _mm256_setzero_pd(), _CMP_LT_OQ), _mm256_set1_pd(4294967296.0));
    return _mm256_add_pd(d, wrap);
}

struct Variance {
    __m256 vnf;
    int fail_bits;  // lane i rejected by the variance rule
};

inline void variance_half(__m128i s, __m128i q, double area, __m128& vnf, int& fail) {
    const __m256d sd = _mm256_cvtepi32_pd(s);
    const __m256d qd = u32_to_pd(q);
    const __m256d nf = _mm256_sub_pd(_mm256_mul_pd(_mm256_set1_pd(area), qd), _mm256_mul_pd(sd, sd));
    const __m256d pos = _mm256_cmp_pd(nf, _mm256_setzero_pd(), _CMP_GT_OQ);
    const __m256d inv = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(nf));
    const __m128 f = _mm256_cvtpd_ps(inv);
    const __m256d ok = _mm256_and_pd(pos, _mm256_cmp_pd(_mm256_mul_pd(_mm256_set1_pd(area), _mm256_cvtps_pd(f)), _mm256_set1_pd(0.1), _CMP_LT_OQ));
    vnf = _mm_blendv_ps(_mm_set1_ps(1.0f), f, _mm256_cvtpd_ps(pos));
    fail = ~_mm256_movemask_pd(ok) & 0xF;
}

template <int STEP>
inline Variance variance8(const Evaluator& e, const LevelBuffers& b, long at) {
    const __m256i s = rect8<STEP>(b.sum + at, e.norm_ofs);
    const __m256i q = rect8<STEP>(reinterpret_cast<const int32_t*>(b.sqsum) + at, e.norm_ofs);
    __m128 lo, hi;
    int flo, fhi;
    variance_half(_mm256_castsi256_si128(s), _mm256_castsi256_si128(q), e.area, lo, flo);
    variance_half(_mm256_extracti128_si256(s, 1), _mm256_extracti128_si256(q, 1), e.area, hi, fhi);
    return {_mm256_set_m128(hi, lo), flo | (fhi << 4)};
}

inline void accumulate(__m256 leaf, __m256d& acc_lo, __m256d& acc_hi) {
    acc_lo = _mm256_add_pd(acc_lo, _mm256_cvtps_pd(_mm256_castps256_ps128(leaf)));
    acc_hi = _mm256_add_pd(acc_hi, _mm256_cvtps_pd(_mm256_extractf128_ps(leaf, 1)));
}

inline int below(const __m256d& acc_lo, const __m256d& acc_hi, float threshold) {
    const __m256d t = _mm256_set1_pd(static_cast<double>(threshold));
    return _mm256_movemask_pd(_mm256_cmp_pd(acc_lo, t, _CMP_LT_OQ)) | (_mm256_movemask_pd(_mm256_cmp_pd(acc_hi, t, _CMP_LT_OQ)) << 4);
}

template <int STEP>
inline __m256 haar_value8(const HaarFeature& f, const LevelBuffers& b, long at, __m256 vnf) {
    const int32_t* p = (f.tilted ? b.tilted : b.sum) + at;
    __m256 v = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(f.weight[0]), _mm256_cvtepi32_ps(rect8<STEP>(p, f.ofs[0]))),
                             _mm256_mul_ps(_mm256_set1_ps(f.weight[1]), _mm256_cvtepi32_ps(rect8<STEP>(p, f.ofs[1]))));
    if (f.third) v = _mm256_add_ps(v, _mm256_mul_ps(_mm256_set1_ps(f.weight[2]), _mm256_cvtepi32_ps(rect8<STEP>(p, f.ofs[2]))));
    return _mm256_mul_ps(v, vnf);
}

// The stage's sum in double, leaf by leaf in the scalar kernel's order.
template <int STEP>
int haar_stump_stage_exact(const Evaluator& e, const Stage& st, const LevelBuffers& b, long at, __m256 vnf) {
    const Stump* sp = &e.m->stump[static_cast<size_t>(st.first_tree)];
    __m256d acc_lo = _mm256_setzero_pd(), acc_hi = _mm256_setzero_pd();
    for (int t = 0; t < st.ntrees; ++t) {
        const __m256 v = haar_value8<STEP>(e.haar[static_cast<size_t>(sp[t].feature)], b, at, vnf);
        const __m256 lt = _mm256_cmp_ps(v, _mm256_set1_ps(sp[t].threshold), _CMP_LT_OQ);
        accumulate(_mm256_blendv_ps(_mm256_set1_ps(sp[t].right), _mm256_set1_ps(sp[t].left), lt), acc_lo, acc_hi);
    }
    return below(acc_lo, acc_hi, st.threshold);
}

// The verdicts of a float sum where it is sure for every lane in `lanes`, else -1.
inline int sure_verdict(__m256 acc, const Stage& st, int lanes) {
    const int lo = _mm256_movemask_ps(_mm256_cmp_ps(acc, _mm256_set1_ps(st.sure_below), _CMP_LT_OQ));
    const int hi = _mm256_movemask_ps(_mm256_cmp_ps(acc, _mm256_set1_ps(st.sure_above), _CMP_GT_OQ));
    return ((lo | hi) & lanes) == lanes ? lo : -1;
}

// One stump's leaf for eight windows, its feature value computed as in the scalar kernel (THIRD: the
// feature has a third rectangle); with TILTED false the model has no tilted feature.
template <int STEP, bool TILTED, bool THIRD>
inline __m256 stump_leaf8(const HaarStump& f, const LevelBuffers& b, long at, __m256 vnf) {
    const int32_t* p = (TILTED && f.tilted ? b.tilted : b.sum) + at;
    __m256 v = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(f.weight[0]), _mm256_cvtepi32_ps(rect8<STEP>(p, f.ofs[0]))),
                             _mm256_mul_ps(_mm256_set1_ps(f.weight[1]), _mm256_cvtepi32_ps(rect8<STEP>(p, f.ofs[1]))));
    if constexpr (THIRD) v = _mm256_add_ps(v, _mm256_mul_ps(_mm256_set1_ps(f.weight[2]), _mm256_cvtepi32_ps(rect8<STEP>(p, f.ofs[2]))));
    v = _mm256_mul_ps(v, vnf);
    const __m256 lt = _mm256_cmp_ps(v, _mm256_set1_ps(f.threshold), _CMP_LT_OQ);
    return _mm256_blendv_ps(_mm256_set1_ps(f.right), _mm256_set1_ps(f.left), lt);
}

// Sum of the eight-lane loads at p + o[0..P-1] minus those at p + o[P..P+N-1].
template <int STEP, int P, int N>
inline __m256i signed_sum8(const int32_t* p, const int* o) {
    __m256i s = _mm256_setzero_si256();
    for (int k = 0; k < P; ++k) s = _mm256_add_epi32(s, load8<STEP>(p + o[k]));
    for (int k = P; k < P + N; ++k) s = _mm256_sub_epi32(s, load8<STEP>(p + o[k]));
    return s;
}

// One int32 stump's leaf for eight windows (IntStump, shape SHAPE): its terms summed by coefficient,
// each distinct corner read once; the integer is the float feature value before normalisation.
template <int STEP, int SHAPE>
inline __m256 int_leaf8(const IntStump& f, const int32_t* p, __m256 vnf) {
    constexpr IntShape sh = kIntShape[SHAPE];
    const int* o = f.ofs;
    __m256i v = signed_sum8<STEP, sh.pos[0], sh.neg[0]>(p, o);
    o += sh.pos[0] + sh.neg[0];
    if constexpr (sh.pos[1] + sh.neg[1] > 0) {
        v = _mm256_add_epi32(v, _mm256_slli_epi32(signed_sum8<STEP, sh.pos[1], sh.neg[1]>(p, o), 1));
        o += sh.pos[1] + sh.neg[1];
    }
    if constexpr (sh.pos[2] + sh.neg[2] > 0) {
        const __m256i t = signed_sum8<STEP, sh.pos[2], sh.neg[2]>(p, o);
        v = _mm256_add_epi32(v, _mm256_add_epi32(t, _mm256_slli_epi32(t, 1)));
        o += sh.pos[2] + sh.neg[2];
    }
    if constexpr (sh.pos[3] + sh.neg[3] > 0) v = _mm256_add_epi32(v, _mm256_slli_epi32(signed_sum8<STEP, sh.pos[3], sh.neg[3]>(p, o), 2));
    const __m256 x = _mm256_mul_ps(_mm256_cvtepi32_ps(v), vnf);
    const __m256 lt = _mm256_cmp_ps(x, _mm256_set1_ps(f.threshold), _CMP_LT_OQ);
    return _mm256_blendv_ps(_mm256_set1_ps(f.right), _mm256_set1_ps(f.left), lt);
}

template <int STEP, int SHAPE>
inline __m256 int_stumps8(const IntStump* sp, int n, const int32_t* p, __m256 vnf, __m256 acc) {
    for (int t = 0; t < n; ++t) acc = _mm256_add_ps(acc, int_leaf8<STEP, SHAPE>(sp[t], p, vnf));
    return acc;
}

// The stumps are read from one record each, kind by kind (Evaluator::stump_layouts: the int32 shapes,
// then the other stumps of two rectangles, then those of three), so the loops have no branch per
// stump. The order of a float sum does not matter to the band of doubt, which bounds the error of any
// order (sure_bounds in cascade.cpp).
template <int STEP, bool TILTED>
int haar_stump_stage_float(const Evaluator& e, const Stage& st, const LevelBuffers& b, long at, __m256 vnf, int lanes) {
    const StumpLayout& L = e.stump_layouts[static_cast<size_t>(&st - e.m->stages.data())];
    const IntStump* ip = e.int_stumps.data() + L.first_int;
    const int32_t* p = b.sum + at;
    __m256 acc = _mm256_setzero_ps();
    acc = int_stumps8<STEP, 0>(ip, L.int_count[0], p, vnf, acc);
    ip += L.int_count[0];
    acc = int_stumps8<STEP, 1>(ip, L.int_count[1], p, vnf, acc);
    ip += L.int_count[1];
    acc = int_stumps8<STEP, 2>(ip, L.int_count[2], p, vnf, acc);
    ip += L.int_count[2];
    acc = int_stumps8<STEP, 3>(ip, L.int_count[3], p, vnf, acc);
    const HaarStump* sp = e.haar_stumps.data() + L.first_generic;
    for (int t = 0; t < L.two; ++t) acc = _mm256_add_ps(acc, stump_leaf8<STEP, TILTED, false>(sp[t], b, at, vnf));
    for (int t = L.two; t < L.two + L.three; ++t) acc = _mm256_add_ps(acc, stump_leaf8<STEP, TILTED, true>(sp[t], b, at, vnf));
    const int sure = sure_verdict(acc, st, lanes);
    return sure >= 0 ? sure : haar_stump_stage_exact<STEP>(e, st, b, at, vnf);
}

// Bit i set: lane i's stage sum is below the stage threshold. Only the lanes in `lanes` count.
template <int STEP>
int haar_stump_stage(const Evaluator& e, const Stage& st, const LevelBuffers& b, long at, __m256 vnf, int lanes) {
    if (!st.float_sum) return haar_stump_stage_exact<STEP>(e, st, b, at, vnf);
    return e.m->has_tilted ? haar_stump_stage_float<STEP, true>(e, st, b, at, vnf, lanes)
                           : haar_stump_stage_float<STEP, false>(e, st, b, at, vnf, lanes);
}

// Trees: the eight windows walk the tree together. Nodes are visited in index order; a child's
// index is always larger than its parent's (the model loader checks it), so when node k comes up,
// every lane whose path passes k is there, and moves on to k's left or right child (an index > k, or
// a leaf <= 0, which no later node matches). A node no lane is at is skipped, its feature unread.
// Each lane ends on the leaf the scalar walk reaches; leaves are summed in tree order, as there.
template <int STEP>
int haar_tree_stage(const Evaluator& e, const Stage& st, const LevelBuffers& b, long at, __m256 vnf) {
    const Model& m = *e.m;
    __m256d acc_lo = _mm256_setzero_pd(), acc_hi = _mm256_setzero_pd();
    const __m256i lane_index = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    for (int t = st.first_tree; t < st.first_tree + st.ntrees; ++t) {
        const Tree& tr = m.trees[static_cast<size_t>(t)];
        const Node* nodes = &m.nodes[static_cast<size_t>(tr.first_node)];
        __m256i cur = _mm256_setzero_si256();  // each lane's node; a leaf l is -l
        for (int k = 0; k < tr.num_nodes; ++k) {
            const __m256i here = _mm256_cmpeq_epi32(cur, _mm256_set1_epi32(k));
            if (k > 0 && _mm256_testz_si256(here, here)) continue;
            const __m256 v = haar_value8<STEP>(e.haar[static_cast<size_t>(nodes[k].feature)], b, at, vnf);
            const __m256i left = _mm256_castps_si256(_mm256_cmp_ps(v, _mm256_set1_ps(nodes[k].threshold), _CMP_LT_OQ));
            const __m256i child = _mm256_blendv_epi8(_mm256_set1_epi32(nodes[k].right), _mm256_set1_epi32(nodes[k].left), left);
            cur = _mm256_blendv_epi8(cur, child, here);
        }
        // leaf l of the tree is leaves[first_leaf + l], l in 0..num_nodes
        const float* leaves = &m.leaves[static_cast<size_t>(tr.first_leaf)];
        const __m256i l = _mm256_sub_epi32(_mm256_setzero_si256(), cur);
        __m256 leaf;
        if (tr.num_nodes < 8) {
            const __m256i present = _mm256_cmpgt_epi32(_mm256_set1_epi32(tr.num_nodes + 1), lane_index);
            leaf = _mm256_permutevar8x32_ps(_mm256_maskload_ps(leaves, present), l);
        } else {
            leaf = _mm256_i32gather_ps(leaves, l, 4);
        }
        accumulate(leaf, acc_lo, acc_hi);
    }
    return below(acc_lo, acc_hi, st.threshold);
}

template <int STEP>
int haar_stage(const Evaluator& e, const Stage& st, const LevelBuffers& b, long at, __m256 vnf, int lanes) {
    return e.m->stumps ? haar_stump_stage<STEP>(e, st, b, at, vnf, lanes) : haar_tree_stage<STEP>(e, st, b, at, vnf);
}

// LBP stumps; with FLOAT the leaves are summed in float first, as for Haar stumps.
template <int STEP, bool FLOAT>
int lbp_stage_sum(const Evaluator& e, const Stage& st, const LevelBuffers& b, long at, int lanes) {
    const Stump* sp = &e.m->stump[static_cast<size_t>(st.first_tree)];
    __m256d acc_lo = _mm256_setzero_pd(), acc_hi = _mm256_setzero_pd();
    __m256 acc = _mm256_setzero_ps();
    const int32_t* p = b.sum + at;
    for (int t = 0; t < st.ntrees; ++t) {
        const int* o = e.lbp[static_cast<size_t>(sp[t].feature)].ofs;
        __m256i P[16];
        for (int k = 0; k < 16; ++k) P[k] = load8<STEP>(p + o[k]);
        const auto cell = [&P](int a, int bb, int c, int d) {
            return _mm256_add_epi32(_mm256_sub_epi32(_mm256_sub_epi32(P[a], P[bb]), P[c]), P[d]);
        };
        const __m256i c = cell(5, 6, 9, 10);
        __m256i code = _mm256_setzero_si256();
        const auto bit = [&](__m256i x, int value) {  // value where x >= c
            code = _mm256_or_si256(code, _mm256_andnot_si256(_mm256_cmpgt_epi32(c, x), _mm256_set1_epi32(value)));
        };
        bit(cell(0, 1, 4, 5), 128);
        bit(cell(1, 2, 5, 6), 64);
        bit(cell(2, 3, 6, 7), 32);
        bit(cell(6, 7, 10, 11), 16);
        bit(cell(10, 11, 14, 15), 8);
        bit(cell(9, 10, 13, 14), 4);
        bit(cell(8, 9, 12, 13), 2);
        bit(cell(4, 5, 8, 9), 1);
        const __m256i subset = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(sp[t].subset));
        const __m256i word = _mm256_permutevar8x32_epi32(subset, _mm256_srli_epi32(code, 5));
        const __m256i set = _mm256_and_si256(_mm256_srlv_epi32(word, _mm256_and_si256(code, _mm256_set1_epi32(31))), _mm256_set1_epi32(1));
        const __m256 left = _mm256_castsi256_ps(_mm256_cmpeq_epi32(set, _mm256_set1_epi32(1)));
        const __m256 leaf = _mm256_blendv_ps(_mm256_set1_ps(sp[t].right), _mm256_set1_ps(sp[t].left), left);
        if constexpr (FLOAT) {
            acc = _mm256_add_ps(acc, leaf);
        } else {
            accumulate(leaf, acc_lo, acc_hi);
        }
    }
    if constexpr (FLOAT) {
        const int sure = sure_verdict(acc, st, lanes);
        return sure >= 0 ? sure : lbp_stage_sum<STEP, false>(e, st, b, at, lanes);
    } else {
        return below(acc_lo, acc_hi, st.threshold);
    }
}

template <int STEP>
int lbp_stage(const Evaluator& e, const Stage& st, const LevelBuffers& b, long at, int lanes) {
    return st.float_sum ? lbp_stage_sum<STEP, true>(e, st, b, at, lanes) : lbp_stage_sum<STEP, false>(e, st, b, at, lanes);
}

template <int STEP>
void run(const Evaluator& e, const LevelBuffers& b, long base, int n, int8_t* res, float* vnf) {
    alignas(32) float lane_vnf[8];
    for (int i = 0; i < n; i += 8) {
        const long at = base + static_cast<long>(i) * STEP;
        const int m = n - i < 8 ? n - i : 8;
        const int lanes = (1 << m) - 1;  // the windows of this group; the rest are padding
        int fail = 0, rej;
        if (e.m->type == FeatureType::haar) {
            const Variance v = variance8<STEP>(e, b, at);
            fail = v.fail_bits;
            _mm256_store_ps(lane_vnf, v.vnf);
            rej = haar_stage<STEP>(e, e.m->stages[0], b, at, v.vnf, lanes & ~fail);
        } else {
            _mm256_store_ps(lane_vnf, _mm256_set1_ps(1.0f));
            rej = lbp_stage<STEP>(e, e.m->stages[0], b, at, lanes);
        }
        for (int k = 0; k < m; ++k) {
            res[i + k] = static_cast<int8_t>((fail >> k) & 1 ? -1 : ((rej >> k) & 1 ? 0 : 1));
            vnf[i + k] = lane_vnf[k];
        }
    }
}

// Stages 1.. for the flagged windows, eight neighbouring windows at a time (a group starts at a
// flagged window, so a run of them is not split across two groups), all lanes at once until none is
// alive. (Measured: even a single live lane costs less here than the scalar path, step 2 included.)
template <int STEP>
void deep(const Evaluator& e, const LevelBuffers& b, long base, int n, uint8_t* flags, const float* vnf) {
    const std::vector<Stage>& stages = e.m->stages;
    const size_t S = stages.size();
    const bool haar = e.m->type == FeatureType::haar;
    for (int i = 0, m = 0; i < n; i += m) {
        if (!flags[i]) {
            m = 1;
            continue;
        }
        m = n - i < 8 ? n - i : 8;
        int alive = 0;
        for (int k = 0; k < m; ++k) alive |= flags[i + k] ? 1 << k : 0;
        const long at = base + static_cast<long>(i) * STEP;
        alignas(32) float lane_vnf[8] = {1, 1, 1, 1, 1, 1, 1, 1};
        for (int k = 0; k < m; ++k) lane_vnf[k] = vnf[i + k];
        const __m256 v = _mm256_load_ps(lane_vnf);
        for (size_t s = 1; s < S && alive; ++s)
            alive &= ~(haar ? haar_stage<STEP>(e, stages[s], b, at, v, alive) : lbp_stage<STEP>(e, stages[s], b, at, alive));
        for (int k = 0; k < m; ++k) flags[i + k] = static_cast<uint8_t>((alive >> k) & 1);
    }
}

}  // namespace

void deep_avx2(const Evaluator& e, const LevelBuffers& b, long base, int step, int n, uint8_t* flags, const float* vnf) {
    if (step == 1) {
        deep<1>(e, b, base, n, flags, vnf);
    } else {
        deep<2>(e, b, base, n, flags, vnf);
    }
}

void first_stage_avx2(const Evaluator& e, const LevelBuffers& b, long base, int step, int n, int8_t* res, float* vnf) {
    if (step == 1) {
        run<1>(e, b, base, n, res, vnf);
    } else {
        run<2>(e, b, base, n, res, vnf);
    }
}

}  // namespace detail
}  // namespace ahcc
