// hsv_mask_avx2: the fused HSV range mask, 32 pixels per step in 32-bit lanes.
// Compiled with -mavx2; called only when the CPU has it. Integer arithmetic with the scalar path's
// formulas (the tables computed exactly in float, see group()), so results equal it bit for bit.
#include "ahcc/hsv_mask.hpp"

#include <immintrin.h>

#include <cstring>

namespace ahcc {
namespace detail {

namespace {

struct Consts {
    __m256i vlo, vhi, slo, shi, hlo, hhi;  // exclusive bounds for strict compares (S: of d * sdiv, see group())
    bool wrap;
};

// 8 pixels at p; reads bytes p[0..27] (pixels use 0..23). Lanes: -1 inside, 0 outside.
inline __m256i group(const uint8_t* p, const Consts& c) {
    const __m256i raw = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    // low 128-bit lane <- bytes 0..15 (pixels 0-3), high lane <- bytes 12..27 (pixels 4-7)
    const __m256i x = _mm256_permutevar8x32_epi32(raw, _mm256_setr_epi32(0, 1, 2, 3, 3, 4, 5, 6));
    const __m256i kb = _mm256_setr_epi8(0, -1, -1, -1, 3, -1, -1, -1, 6, -1, -1, -1, 9, -1, -1, -1,
                                        0, -1, -1, -1, 3, -1, -1, -1, 6, -1, -1, -1, 9, -1, -1, -1);
    const __m256i one = _mm256_set1_epi32(1);  // byte offsets of g, r after b
    const __m256i b = _mm256_shuffle_epi8(x, kb);
    const __m256i g = _mm256_shuffle_epi8(x, _mm256_add_epi32(kb, one));
    const __m256i r = _mm256_shuffle_epi8(x, _mm256_add_epi32(kb, _mm256_add_epi32(one, one)));
    const __m256i v = _mm256_max_epi32(b, _mm256_max_epi32(g, r));
    const __m256i d = _mm256_sub_epi32(v, _mm256_min_epi32(b, _mm256_min_epi32(g, r)));
    const __m256i half = _mm256_set1_epi32(1 << 11);
    // sdiv[v] = round(1044480 / v) and hdiv[d] = round(122880 / d) by correctly rounded float division:
    // equal to the integer tables for every v, d in 1..255 (tests check all colours). v = 0 or d = 0
    // gives inf -> INT_MIN, only ever multiplied by a zero d or h'.
    const __m256i sdiv = _mm256_cvtps_epi32(_mm256_div_ps(_mm256_set1_ps(1044480.f), _mm256_cvtepi32_ps(v)));
    const __m256i hdiv = _mm256_cvtps_epi32(_mm256_div_ps(_mm256_set1_ps(122880.f), _mm256_cvtepi32_ps(d)));
    // S = (d * sdiv + 2^11) >> 12 in [lo, hi]  <=>  d * sdiv in [lo * 2^12 - 2^11, hi * 2^12 + 2^11)
    const __m256i sp = _mm256_mullo_epi32(d, sdiv);
    const __m256i vr = _mm256_cmpeq_epi32(v, r), vg = _mm256_cmpeq_epi32(v, g);
    const __m256i d2 = _mm256_add_epi32(d, d);
    const __m256i h_r = _mm256_sub_epi32(g, b);
    const __m256i h_g = _mm256_add_epi32(_mm256_sub_epi32(b, r), d2);
    const __m256i h_b = _mm256_add_epi32(_mm256_sub_epi32(r, g), _mm256_add_epi32(d2, d2));
    const __m256i hp = _mm256_blendv_epi8(_mm256_blendv_epi8(h_b, h_g, vg), h_r, vr);
    __m256i h = _mm256_srai_epi32(_mm256_add_epi32(_mm256_mullo_epi32(hp, hdiv), half), 12);
    h = _mm256_add_epi32(h, _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), h), _mm256_set1_epi32(180)));
    const __m256i in_v = _mm256_and_si256(_mm256_cmpgt_epi32(v, c.vlo), _mm256_cmpgt_epi32(c.vhi, v));
    const __m256i in_s = _mm256_and_si256(_mm256_cmpgt_epi32(sp, c.slo), _mm256_cmpgt_epi32(c.shi, sp));
    const __m256i h_ge = _mm256_cmpgt_epi32(h, c.hlo), h_le = _mm256_cmpgt_epi32(c.hhi, h);
    const __m256i in_h = c.wrap ? _mm256_or_si256(h_ge, h_le) : _mm256_and_si256(h_ge, h_le);
    return _mm256_and_si256(_mm256_and_si256(in_v, in_s), in_h);
}

// 32 pixels at p (reads p[0..103]) -> 32 mask bytes at out.
inline void block(const uint8_t* p, uint8_t* out, const Consts& c) {
    const __m256i m0 = group(p, c), m1 = group(p + 24, c);
    const __m256i m2 = group(p + 48, c), m3 = group(p + 72, c);
    // packs interleave per 128-bit lane; dword k of the packed vector is 4 pixels of group k%4, half k/4
    const __m256i packed = _mm256_packs_epi16(_mm256_packs_epi32(m0, m1), _mm256_packs_epi32(m2, m3));
    const __m256i ordered = _mm256_permutevar8x32_epi32(packed, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), ordered);
}

}  // namespace

void hsv_mask_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange& range, uint8_t* dst,
                        size_t dst_step) {
    Consts c;
    c.vlo = _mm256_set1_epi32(range.lower[2] - 1);
    c.vhi = _mm256_set1_epi32(range.upper[2] + 1);
    c.slo = _mm256_set1_epi32(range.lower[1] * 4096 - 2048 - 1);
    c.shi = _mm256_set1_epi32(range.upper[1] * 4096 + 2048);
    c.hlo = _mm256_set1_epi32(range.lower[0] - 1);
    c.hhi = _mm256_set1_epi32(range.upper[0] + 1);
    c.wrap = range.lower[0] > range.upper[0];
    const size_t W = static_cast<size_t>(cols);
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        uint8_t* d = dst + static_cast<size_t>(y) * dst_step;
        size_t x = 0;
        // a block reads 104 bytes: stay 4 bytes inside the row
        for (; 3 * x + 104 <= 3 * W; x += 32) block(s + 3 * x, d + x, c);
        if (x < W) {
            // row tail (1..34 pixels) through zeroed buffers
            alignas(32) uint8_t in[3 * 64 + 8] = {};
            alignas(32) uint8_t out[64];
            const size_t n = W - x;
            std::memcpy(in, s + 3 * x, 3 * n);
            block(in, out, c);
            if (n > 32) block(in + 96, out + 32, c);
            std::memcpy(d + x, out, n);
        }
    }
}

}  // namespace detail
}  // namespace ahcc
