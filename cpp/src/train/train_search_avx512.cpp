// search_root with AVX-512: the AVX2 kernel's steps on one 8-double register per quantity, with
// mask registers for the active samples and the candidate splits.
#include <immintrin.h>

#include "train_search.hpp"

namespace ahcc {
namespace train_detail {

void search_root_avx512(const RootSearch& a, int gb, int ge, RootBest lanes[kCacheGroup]) {
    const __m512d margin = _mm512_set1_pd(1.0 - 1e-12), zero = _mm512_setzero_pd();
    const __m512d tw = _mm512_set1_pd(a.totw), twy = _mm512_set1_pd(a.totwy);
    const __m256i low15 = _mm256_set1_epi32(0x7fff), minus1 = _mm256_set1_epi32(-1);
    alignas(64) double bs[kCacheGroup], Ls[kCacheGroup], Ys[kCacheGroup], Ns[kCacheGroup], Ds[kCacheGroup];
    alignas(32) int Ps[kCacheGroup], Is[kCacheGroup];
    for (int g = gb; g < ge; ++g) {
        lane_bests(a, g, lanes, bs);
        __m512d best = _mm512_load_pd(bs);
        __m512d wl = zero, yl = zero;
        __m256i prev = minus1, lastd = _mm256_setzero_si256(), dcount = _mm256_setzero_si256();
        const uint16_t* o = a.order + static_cast<size_t>(g) * static_cast<size_t>(a.n) * kCacheGroup;
        for (int j = 0; j < a.n; ++j) {
            const __m256i e = _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(o + static_cast<size_t>(j) * kCacheGroup)));
            dcount = _mm256_add_epi32(dcount, _mm256_srli_epi32(e, 15));
            const __m256i idx = _mm256_and_si256(e, low15);
            const __m512d w = _mm512_i32gather_pd(idx, a.wsel, 8), y = _mm512_i32gather_pd(idx, a.wy, 8);
            const __mmask8 act = _mm512_cmp_pd_mask(w, zero, _CMP_GE_OQ);
            const __mmask8 cand = _mm256_cmpneq_epi32_mask(lastd, dcount) & _mm256_cmpgt_epi32_mask(prev, minus1);
            const __m512d R = _mm512_sub_pd(tw, wl), yr = _mm512_sub_pd(twy, yl);
            const __m512d num = _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(yl, yl), R), _mm512_mul_pd(_mm512_mul_pd(yr, yr), wl));
            const __m512d den = _mm512_mul_pd(wl, R);
            const __mmask8 ok = act & cand & _mm512_cmp_pd_mask(num, _mm512_mul_pd(_mm512_mul_pd(best, den), margin), _CMP_GE_OQ) &
                                _mm512_cmp_pd_mask(wl, zero, _CMP_GT_OQ) & _mm512_cmp_pd_mask(R, zero, _CMP_GT_OQ);
            if (ok) {
                _mm512_store_pd(Ls, wl);
                _mm512_store_pd(Ys, yl);
                _mm512_store_pd(Ns, num);
                _mm512_store_pd(Ds, den);
                _mm256_store_si256(reinterpret_cast<__m256i*>(Ps), prev);
                _mm256_store_si256(reinterpret_cast<__m256i*>(Is), idx);
                record_lanes(ok, g, a.nfeat, Ls, Ys, Ns, Ds, Ps, Is, lanes, bs);
                best = _mm512_load_pd(bs);
            }
            wl = _mm512_mask_add_pd(wl, act, wl, w);
            yl = _mm512_mask_add_pd(yl, act, yl, y);
            prev = _mm256_mask_mov_epi32(prev, act, idx);
            lastd = _mm256_mask_mov_epi32(lastd, act, dcount);
        }
    }
}

}  // namespace train_detail
}  // namespace ahcc
