// hsv_mask_avx2: the fused HSV range mask (one or two ranges per pass), 32 pixels per step in 32-bit lanes.
// Compiled with -mavx2; called only when the CPU has it. Integer arithmetic with the scalar path's
// formulas (the tables computed exactly in float, see hsv8()), so results equal it bit for bit.
#include "ahcc/pipeline/hsv_mask.hpp"
#include "bgr_avx2.hpp"
#include "hsv_rows.hpp"

#include <immintrin.h>

#include <cstring>

namespace ahcc {
namespace detail {

namespace {

struct Consts {
    __m256i vlo, vhi, slo, shi, hlo, hhi;  // exclusive bounds for strict compares (S: of d * sdiv, see group())
    bool wrap;
};

// The HSV values of 8 pixels that a range test needs: V, d * sdiv[V] (S before its rounding) and H.
struct Hsv {
    __m256i v, sp, h;
};

// 8 pixels at p; reads bytes p[0..27] (pixels use 0..23).
inline Hsv hsv8(const uint8_t* p) {
    const Bgr8 px = load_bgr8(p);
    const __m256i b = px.b, g = px.g, r = px.r;
    const __m256i v = _mm256_max_epi32(b, _mm256_max_epi32(g, r));
    const __m256i d = _mm256_sub_epi32(v, _mm256_min_epi32(b, _mm256_min_epi32(g, r)));
    const __m256i half = _mm256_set1_epi32(1 << 11);
    // sdiv[v] = round(1044480 / v) and hdiv[d] = round(122880 / d) by correctly rounded float division:
    // equal to the integer tables for every v, d in 1..255 (tests check all colours). v = 0 or d = 0
    // gives inf -> INT_MIN, only ever multiplied by a zero d or h'.
    const __m256i sdiv = _mm256_cvtps_epi32(_mm256_div_ps(_mm256_set1_ps(1044480.f), _mm256_cvtepi32_ps(v)));
    const __m256i hdiv = _mm256_cvtps_epi32(_mm256_div_ps(_mm256_set1_ps(122880.f), _mm256_cvtepi32_ps(d)));
    const __m256i sp = _mm256_mullo_epi32(d, sdiv);
    const __m256i vr = _mm256_cmpeq_epi32(v, r), vg = _mm256_cmpeq_epi32(v, g);
    const __m256i d2 = _mm256_add_epi32(d, d);
    const __m256i h_r = _mm256_sub_epi32(g, b);
    const __m256i h_g = _mm256_add_epi32(_mm256_sub_epi32(b, r), d2);
    const __m256i h_b = _mm256_add_epi32(_mm256_sub_epi32(r, g), _mm256_add_epi32(d2, d2));
    const __m256i hp = _mm256_blendv_epi8(_mm256_blendv_epi8(h_b, h_g, vg), h_r, vr);
    __m256i h = _mm256_srai_epi32(_mm256_add_epi32(_mm256_mullo_epi32(hp, hdiv), half), 12);
    h = _mm256_add_epi32(h, _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), h), _mm256_set1_epi32(180)));
    return Hsv{v, sp, h};
}

// One range's lanes: -1 inside, 0 outside.
// S = (d * sdiv + 2^11) >> 12 in [lo, hi]  <=>  d * sdiv in [lo * 2^12 - 2^11, hi * 2^12 + 2^11)
inline __m256i test(const Hsv& x, const Consts& c) {
    const __m256i in_v = _mm256_and_si256(_mm256_cmpgt_epi32(x.v, c.vlo), _mm256_cmpgt_epi32(c.vhi, x.v));
    const __m256i in_s = _mm256_and_si256(_mm256_cmpgt_epi32(x.sp, c.slo), _mm256_cmpgt_epi32(c.shi, x.sp));
    const __m256i h_ge = _mm256_cmpgt_epi32(x.h, c.hlo), h_le = _mm256_cmpgt_epi32(c.hhi, x.h);
    const __m256i in_h = c.wrap ? _mm256_or_si256(h_ge, h_le) : _mm256_and_si256(h_ge, h_le);
    return _mm256_and_si256(_mm256_and_si256(in_v, in_s), in_h);
}

// 32 pixels at p (reads p[0..103]) -> 32 mask bytes at out[k] for each of the N ranges.
template <int N>
inline void block(const uint8_t* p, uint8_t* const* out, size_t x, const Consts* c) {
    const Hsv g0 = hsv8(p), g1 = hsv8(p + 24), g2 = hsv8(p + 48), g3 = hsv8(p + 72);
    for (int k = 0; k < N; ++k) {
        // packs interleave per 128-bit lane; dword j of the packed vector is 4 pixels of group j%4, half j/4
        const __m256i packed = _mm256_packs_epi16(_mm256_packs_epi32(test(g0, c[k]), test(g1, c[k])),
                                                  _mm256_packs_epi32(test(g2, c[k]), test(g3, c[k])));
        const __m256i ordered = _mm256_permutevar8x32_epi32(packed, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out[k] + x), ordered);
    }
}

Consts consts(const HsvRange& range) {
    Consts c;
    c.vlo = _mm256_set1_epi32(range.lower[2] - 1);
    c.vhi = _mm256_set1_epi32(range.upper[2] + 1);
    c.slo = _mm256_set1_epi32(range.lower[1] * 4096 - 2048 - 1);
    c.shi = _mm256_set1_epi32(range.upper[1] * 4096 + 2048);
    c.hlo = _mm256_set1_epi32(range.lower[0] - 1);
    c.hhi = _mm256_set1_epi32(range.upper[0] + 1);
    c.wrap = range.lower[0] > range.upper[0];
    return c;
}

template <int N>
void rows_n(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange* ranges, uint8_t* const* dst,
            const size_t* dst_step) {
    Consts c[N];
    for (int k = 0; k < N; ++k) c[k] = consts(ranges[k]);
    for_each_row<N>(src, src_step, cols, rows, dst, dst_step, [&](const uint8_t* s, uint8_t* const* d, size_t W) {
        size_t x = 0;
        // a block reads 104 bytes: stay 4 bytes inside the row
        for (; 3 * x + 104 <= 3 * W; x += 32) block<N>(s + 3 * x, d, x, c);
        if (x < W) {
            // row tail (1..34 pixels) through zeroed buffers
            alignas(32) uint8_t in[3 * 64 + 8] = {};
            alignas(32) uint8_t out[N][64];
            uint8_t* o[N];
            for (int k = 0; k < N; ++k) o[k] = out[k];
            const size_t n = W - x;
            std::memcpy(in, s + 3 * x, 3 * n);
            block<N>(in, o, 0, c);
            if (n > 32) block<N>(in + 96, o, 32, c);
            for (int k = 0; k < N; ++k) std::memcpy(d[k] + x, out[k], n);
        }
    });
}

}  // namespace

void hsv_mask_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange* ranges, int n,
                        uint8_t* const* dst, const size_t* dst_step) {
    if (n == 2)
        rows_n<2>(src, src_step, cols, rows, ranges, dst, dst_step);
    else
        rows_n<1>(src, src_step, cols, rows, ranges, dst, dst_step);
}

}  // namespace detail
}  // namespace ahcc
