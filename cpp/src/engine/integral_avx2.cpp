// AVX2 sum and squared-sum integrals (modulo 2^32) and counts of non-zero pixels: eight pixels per step
// with an in-register prefix sum.
// Compiled with -mavx2; called only when the CPU has it. Integer arithmetic, so results equal the scalar path.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "integral_split.hpp"

namespace ahcc {
namespace detail {
namespace {

inline __m256i prefix8(__m256i x) {
    x = _mm256_add_epi32(x, _mm256_slli_si256(x, 4));
    x = _mm256_add_epi32(x, _mm256_slli_si256(x, 8));
    const __m256i low_total = _mm256_shuffle_epi32(x, _MM_SHUFFLE(3, 3, 3, 3));
    return _mm256_add_epi32(x, _mm256_permute2x128_si256(low_total, low_total, 0x08));
}

inline __m256i last_lane(__m256i x) { return _mm256_permutevar8x32_epi32(x, _mm256_set1_epi32(7)); }

}  // namespace

void integral_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, int32_t* sum, uint32_t* sqsum, size_t stride) {
    const size_t W = static_cast<size_t>(cols);
    for (size_t x = 0; x <= W; ++x) {
        sum[x] = 0;
        sqsum[x] = 0;
    }
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        int32_t* so = sum + static_cast<size_t>(y + 1) * stride;
        const int32_t* si = so - stride;
        uint32_t* qo = sqsum + static_cast<size_t>(y + 1) * stride;
        const uint32_t* qi = qo - stride;
        so[0] = 0;
        qo[0] = 0;
        __m256i cs = _mm256_setzero_si256(), cq = _mm256_setzero_si256();
        size_t x = 0;
        for (; x + 8 <= W; x += 8) {
            const __m256i v = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(s + x)));
            const __m256i ps = _mm256_add_epi32(prefix8(v), cs);
            const __m256i pq = _mm256_add_epi32(prefix8(_mm256_mullo_epi32(v, v)), cq);
            cs = last_lane(ps);
            cq = last_lane(pq);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(so + 1 + x),
                                _mm256_add_epi32(ps, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(si + 1 + x))));
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(qo + 1 + x),
                                _mm256_add_epi32(pq, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(qi + 1 + x))));
        }
        int32_t rs = _mm256_cvtsi256_si32(cs);
        uint32_t rq = static_cast<uint32_t>(_mm256_cvtsi256_si32(cq));
        for (; x < W; ++x) {
            const uint32_t p = s[x];
            rs += static_cast<int32_t>(p);
            rq += p * p;
            so[x + 1] = si[x + 1] + rs;
            qo[x + 1] = qi[x + 1] + rq;
        }
    }
}

void count_integral_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, uint32_t* count, size_t stride) {
    const size_t W = static_cast<size_t>(cols);
    for (size_t x = 0; x <= W; ++x) count[x] = 0;
    const __m128i one = _mm_set1_epi8(1);
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        uint32_t* out = count + static_cast<size_t>(y + 1) * stride;
        const uint32_t* up = out - stride;
        out[0] = 0;
        __m256i carry = _mm256_setzero_si256();
        size_t x = 0;
        for (; x + 8 <= W; x += 8) {  // min(p, 1): 1 for every non-zero pixel
            const __m128i p = _mm_min_epu8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(s + x)), one);
            const __m256i run = _mm256_add_epi32(prefix8(_mm256_cvtepu8_epi32(p)), carry);
            carry = last_lane(run);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 1 + x),
                                _mm256_add_epi32(run, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(up + 1 + x))));
        }
        uint32_t r = static_cast<uint32_t>(_mm256_cvtsi256_si32(carry));
        for (; x < W; ++x) {
            r += s[x] != 0;
            out[x + 1] = up[x + 1] + r;
        }
    }
}

// integral_rows_avx2's sum and squared sum with each row written straight into split_columns' layout
// (see integral_split_u32): sixteen pixels a step, their prefix sums split by parity in registers.
// Column j of the plain row is element j / 2 of the row's even half (j even) or of its odd half, which
// starts `half` elements later; pixel x ends plain column x + 1.
void integral_split_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, uint32_t* sum, uint32_t* sqsum,
                              size_t stride, int half) {
    const size_t W = static_cast<size_t>(cols), h = static_cast<size_t>(half);
    split_zero_row(sum, sqsum, W, h);
    const auto odd_lanes = [](__m256i a, __m256i b) {  // lanes 0, 2, 4, 6 of a, then of b
        const __m256 v = _mm256_shuffle_ps(_mm256_castsi256_ps(a), _mm256_castsi256_ps(b), _MM_SHUFFLE(2, 0, 2, 0));
        return _mm256_permute4x64_epi64(_mm256_castps_si256(v), _MM_SHUFFLE(3, 1, 2, 0));
    };
    const auto even_lanes = [](__m256i a, __m256i b) {  // lanes 1, 3, 5, 7 of a, then of b
        const __m256 v = _mm256_shuffle_ps(_mm256_castsi256_ps(a), _mm256_castsi256_ps(b), _MM_SHUFFLE(3, 1, 3, 1));
        return _mm256_permute4x64_epi64(_mm256_castps_si256(v), _MM_SHUFFLE(3, 1, 2, 0));
    };
    const auto add_store = [](uint32_t* out, const uint32_t* up, __m256i v) {
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out),
                            _mm256_add_epi32(v, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(up))));
    };
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        uint32_t* so = sum + static_cast<size_t>(y + 1) * stride;
        uint32_t* qo = sqsum + static_cast<size_t>(y + 1) * stride;
        const uint32_t* si = so - stride;
        const uint32_t* qi = qo - stride;
        so[0] = 0;
        qo[0] = 0;
        __m256i cs = _mm256_setzero_si256(), cq = _mm256_setzero_si256();
        size_t x = 0;
        for (; x + 16 <= W; x += 16) {
            const __m256i va = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(s + x)));
            const __m256i vb = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(s + x + 8)));
            const __m256i sa = _mm256_add_epi32(prefix8(va), cs);
            const __m256i sb = _mm256_add_epi32(prefix8(vb), last_lane(sa));
            const __m256i qa = _mm256_add_epi32(prefix8(_mm256_mullo_epi32(va, va)), cq);
            const __m256i qb = _mm256_add_epi32(prefix8(_mm256_mullo_epi32(vb, vb)), last_lane(qa));
            cs = last_lane(sb);
            cq = last_lane(qb);
            // plain columns x + 1 .. x + 16: the odd ones (x + 1, x + 3, ...) are odd-half elements x / 2 ..,
            // the even ones (x + 2, ..., x + 16) even-half elements x / 2 + 1 ..
            add_store(so + h + x / 2, si + h + x / 2, odd_lanes(sa, sb));
            add_store(qo + h + x / 2, qi + h + x / 2, odd_lanes(qa, qb));
            add_store(so + x / 2 + 1, si + x / 2 + 1, even_lanes(sa, sb));
            add_store(qo + x / 2 + 1, qi + x / 2 + 1, even_lanes(qa, qb));
        }
        split_row_tail(s, x, W, h, static_cast<uint32_t>(_mm256_cvtsi256_si32(cs)), static_cast<uint32_t>(_mm256_cvtsi256_si32(cq)),
                       so, qo, si, qi);
    }
}

// Sixteen columns at a time: the even ones to `even`, the odd ones to `odd`; returns the columns done.
int split_row_avx2(const uint32_t* src, int cols, uint32_t* even, uint32_t* odd) {
    int x = 0;
    for (; x + 16 <= cols; x += 16) {
        const __m256 a = _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + x)));
        const __m256 b = _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + x + 8)));
        // per 128-bit half: a0 a2 b0 b2 | a4 a6 b4 b6, then the 64-bit quarters in order
        const __m256i e = _mm256_castps_si256(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0)));
        const __m256i o = _mm256_castps_si256(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1)));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(even + x / 2), _mm256_permute4x64_epi64(e, _MM_SHUFFLE(3, 1, 2, 0)));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(odd + x / 2), _mm256_permute4x64_epi64(o, _MM_SHUFFLE(3, 1, 2, 0)));
    }
    return x;
}

}  // namespace detail
}  // namespace ahcc
