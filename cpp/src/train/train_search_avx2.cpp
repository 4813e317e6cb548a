// search_root with AVX2: eight features side by side, two 4-double halves per lane set.
// Per step j every lane takes its feature's j-th sample, tests the split before it exactly as the
// scalar search does, and adds the sample's weights when it is active. The weights come as one
// 16-byte (w, wy) load per sample: on the 2-core AMD EPYC of 2026-12-21 four vgatherdpd per step made
// a boosting round 1.65x slower (bench/test_bench_train.py::test_rounds_inside_a_stage).
#include <immintrin.h>

#include "train_search.hpp"

namespace ahcc {
namespace train_detail {

void search_root_avx2(const RootSearch& a, int gb, int ge, RootBest lanes[kCacheGroup]) {
    const __m256d margin = _mm256_set1_pd(1.0 - 1e-12), zero = _mm256_setzero_pd();
    const __m256d tw = _mm256_set1_pd(a.totw), twy = _mm256_set1_pd(a.totwy);
    const __m256i low15 = _mm256_set1_epi32(0x7fff), minus1 = _mm256_set1_epi32(-1);
    alignas(32) double bs[kCacheGroup], Ls[kCacheGroup], Ys[kCacheGroup], Ns[kCacheGroup], Ds[kCacheGroup];
    alignas(32) int Ps[kCacheGroup], Is[kCacheGroup];
    for (int g = gb; g < ge; ++g) {
        lane_bests(a, g, lanes, bs);
        __m256d bs0 = _mm256_load_pd(bs), bs1 = _mm256_load_pd(bs + 4);
        __m256d wl0 = zero, wl1 = zero, yl0 = zero, yl1 = zero;
        __m256i prev = minus1, lastd = _mm256_setzero_si256(), dcount = _mm256_setzero_si256();
        const uint16_t* o = a.order + static_cast<size_t>(g) * static_cast<size_t>(a.n) * kCacheGroup;
        for (int j = 0; j < a.n; ++j) {
            const uint16_t* oj = o + static_cast<size_t>(j) * kCacheGroup;
            const __m256i e = _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(oj)));
            dcount = _mm256_add_epi32(dcount, _mm256_srli_epi32(e, 15));
            const __m256i idx = _mm256_and_si256(e, low15);
            // sample (w, wy) pairs of lanes l and l + 2 share a register; unpacking two such registers
            // gives four lanes' w and four lanes' wy in lane order
            const auto pair = [&](int l) { return _mm_load_pd(a.pairs + 2 * (oj[l] & 0x7fffu)); };
            const auto two = [&](int l) { return _mm256_insertf128_pd(_mm256_castpd128_pd256(pair(l)), pair(l + 2), 1); };
            const __m256d p0 = two(0), p1 = two(1), p4 = two(4), p5 = two(5);
            const __m256d w0 = _mm256_unpacklo_pd(p0, p1), y0 = _mm256_unpackhi_pd(p0, p1);
            const __m256d w1 = _mm256_unpacklo_pd(p4, p5), y1 = _mm256_unpackhi_pd(p4, p5);
            const __m256d act0 = _mm256_cmp_pd(w0, zero, _CMP_GE_OQ), act1 = _mm256_cmp_pd(w1, zero, _CMP_GE_OQ);
            // the split before this sample: a previous active sample with a smaller value
            const __m256i cand = _mm256_andnot_si256(_mm256_cmpeq_epi32(lastd, dcount), _mm256_cmpgt_epi32(prev, minus1));
            const __m256d c0 = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(cand)));
            const __m256d c1 = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_extracti128_si256(cand, 1)));
            const __m256d R0 = _mm256_sub_pd(tw, wl0), R1 = _mm256_sub_pd(tw, wl1);
            const __m256d yr0 = _mm256_sub_pd(twy, yl0), yr1 = _mm256_sub_pd(twy, yl1);
            const __m256d n0 = _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(yl0, yl0), R0), _mm256_mul_pd(_mm256_mul_pd(yr0, yr0), wl0));
            const __m256d n1 = _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(yl1, yl1), R1), _mm256_mul_pd(_mm256_mul_pd(yr1, yr1), wl1));
            const __m256d d0 = _mm256_mul_pd(wl0, R0), d1 = _mm256_mul_pd(wl1, R1);
            __m256d ok0 = _mm256_cmp_pd(n0, _mm256_mul_pd(_mm256_mul_pd(bs0, d0), margin), _CMP_GE_OQ);
            __m256d ok1 = _mm256_cmp_pd(n1, _mm256_mul_pd(_mm256_mul_pd(bs1, d1), margin), _CMP_GE_OQ);
            ok0 = _mm256_and_pd(_mm256_and_pd(ok0, _mm256_and_pd(act0, c0)),
                                _mm256_and_pd(_mm256_cmp_pd(wl0, zero, _CMP_GT_OQ), _mm256_cmp_pd(R0, zero, _CMP_GT_OQ)));
            ok1 = _mm256_and_pd(_mm256_and_pd(ok1, _mm256_and_pd(act1, c1)),
                                _mm256_and_pd(_mm256_cmp_pd(wl1, zero, _CMP_GT_OQ), _mm256_cmp_pd(R1, zero, _CMP_GT_OQ)));
            const int m = _mm256_movemask_pd(ok0) | (_mm256_movemask_pd(ok1) << 4);
            if (m) {
                _mm256_store_pd(Ls, wl0), _mm256_store_pd(Ls + 4, wl1);
                _mm256_store_pd(Ys, yl0), _mm256_store_pd(Ys + 4, yl1);
                _mm256_store_pd(Ns, n0), _mm256_store_pd(Ns + 4, n1);
                _mm256_store_pd(Ds, d0), _mm256_store_pd(Ds + 4, d1);
                _mm256_store_si256(reinterpret_cast<__m256i*>(Ps), prev);
                _mm256_store_si256(reinterpret_cast<__m256i*>(Is), idx);
                record_lanes(m, g, a.nfeat, Ls, Ys, Ns, Ds, Ps, Is, lanes, bs);
                bs0 = _mm256_load_pd(bs);
                bs1 = _mm256_load_pd(bs + 4);
            }
            wl0 = _mm256_blendv_pd(wl0, _mm256_add_pd(wl0, w0), act0);
            wl1 = _mm256_blendv_pd(wl1, _mm256_add_pd(wl1, w1), act1);
            yl0 = _mm256_blendv_pd(yl0, _mm256_add_pd(yl0, y0), act0);
            yl1 = _mm256_blendv_pd(yl1, _mm256_add_pd(yl1, y1), act1);
            // the 64-bit lane masks as eight 32-bit ones: high halves, back in lane order
            const __m256 hi = _mm256_shuffle_ps(_mm256_castpd_ps(act0), _mm256_castpd_ps(act1), _MM_SHUFFLE(3, 1, 3, 1));
            const __m256i act = _mm256_permute4x64_epi64(_mm256_castps_si256(hi), _MM_SHUFFLE(3, 1, 2, 0));
            prev = _mm256_blendv_epi8(prev, idx, act);
            lastd = _mm256_blendv_epi8(lastd, dcount, act);
        }
    }
}

}  // namespace train_detail
}  // namespace ahcc
