// hsv_mask_avx512: the fused HSV range mask, 16 pixels per step in 32-bit lanes of AVX-512.
// Compiled with -mavx512f -mavx512bw -mavx512vl; called only when the CPU has them. The same integer
// formulas as the scalar and AVX2 paths (the division tables computed exactly in float, as in
// hsv_mask_avx2.cpp), so results are equal bit for bit.
#include <immintrin.h>

#include <cstring>

#include "ahcc/hsv_mask.hpp"

namespace ahcc {
namespace detail {
namespace {

struct Consts {
    __m512i vlo, vhi, slo, shi, hlo, hhi;  // inclusive bounds (S: of d * sdiv)
    bool wrap;
};

// 16 pixels at p (reads p[0..63], pixels use 0..47) -> their 16 mask bits.
inline __mmask16 group(const uint8_t* p, const Consts& c) {
    const __m512i raw = _mm512_loadu_si512(p);
    // 128-bit lane k <- bytes 12k .. 12k+15 (pixels 4k .. 4k+3)
    const __m512i x = _mm512_permutexvar_epi32(_mm512_setr_epi32(0, 1, 2, 3, 3, 4, 5, 6, 6, 7, 8, 9, 9, 10, 11, 12), raw);
    const __m512i kb = _mm512_set4_epi32(0x80808009, 0x80808006, 0x80808003, 0x80808000);  // byte 3j of each pixel j
    const __m512i one = _mm512_set1_epi32(1);
    const __m512i b = _mm512_shuffle_epi8(x, kb);
    const __m512i g = _mm512_shuffle_epi8(x, _mm512_add_epi32(kb, one));
    const __m512i r = _mm512_shuffle_epi8(x, _mm512_add_epi32(kb, _mm512_add_epi32(one, one)));
    const __m512i v = _mm512_max_epi32(b, _mm512_max_epi32(g, r));
    const __m512i d = _mm512_sub_epi32(v, _mm512_min_epi32(b, _mm512_min_epi32(g, r)));
    __mmask16 in = _mm512_cmpge_epi32_mask(v, c.vlo) & _mm512_cmple_epi32_mask(v, c.vhi);
    // sdiv[v] = round(1044480 / v), hdiv[d] = round(122880 / d): correctly rounded float division equals
    // the integer tables for 1..255; 0 gives inf -> INT_MIN, only ever multiplied by zero.
    const __m512i sdiv = _mm512_cvtps_epi32(_mm512_div_ps(_mm512_set1_ps(1044480.f), _mm512_cvtepi32_ps(v)));
    const __m512i hdiv = _mm512_cvtps_epi32(_mm512_div_ps(_mm512_set1_ps(122880.f), _mm512_cvtepi32_ps(d)));
    const __m512i sp = _mm512_mullo_epi32(d, sdiv);
    in &= _mm512_cmpge_epi32_mask(sp, c.slo) & _mm512_cmple_epi32_mask(sp, c.shi);
    const __mmask16 vr = _mm512_cmpeq_epi32_mask(v, r), vg = _mm512_cmpeq_epi32_mask(v, g);
    const __m512i d2 = _mm512_add_epi32(d, d);
    const __m512i h_r = _mm512_sub_epi32(g, b);
    const __m512i h_g = _mm512_add_epi32(_mm512_sub_epi32(b, r), d2);
    const __m512i h_b = _mm512_add_epi32(_mm512_sub_epi32(r, g), _mm512_add_epi32(d2, d2));
    // V == R takes precedence over V == G, as in OpenCV
    const __m512i hp = _mm512_mask_blend_epi32(vr, _mm512_mask_blend_epi32(vg, h_b, h_g), h_r);
    __m512i h = _mm512_srai_epi32(_mm512_add_epi32(_mm512_mullo_epi32(hp, hdiv), _mm512_set1_epi32(1 << 11)), 12);
    h = _mm512_mask_add_epi32(h, _mm512_cmplt_epi32_mask(h, _mm512_setzero_si512()), h, _mm512_set1_epi32(180));
    const __mmask16 h_ge = _mm512_cmpge_epi32_mask(h, c.hlo), h_le = _mm512_cmple_epi32_mask(h, c.hhi);
    return in & (c.wrap ? (h_ge | h_le) : (h_ge & h_le));
}

inline void store16(uint8_t* out, __mmask16 m) { _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_movm_epi8(m)); }

}  // namespace

void hsv_mask_rows_avx512(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange& range, uint8_t* dst,
                          size_t dst_step) {
    Consts c;
    c.vlo = _mm512_set1_epi32(range.lower[2]);
    c.vhi = _mm512_set1_epi32(range.upper[2]);
    // S = (d * sdiv + 2^11) >> 12 in [lo, hi]  <=>  d * sdiv in [lo * 2^12 - 2^11, hi * 2^12 + 2^11 - 1]
    c.slo = _mm512_set1_epi32(range.lower[1] * 4096 - 2048);
    c.shi = _mm512_set1_epi32(range.upper[1] * 4096 + 2047);
    c.hlo = _mm512_set1_epi32(range.lower[0]);
    c.hhi = _mm512_set1_epi32(range.upper[0]);
    c.wrap = range.lower[0] > range.upper[0];
    const size_t W = static_cast<size_t>(cols);
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        uint8_t* d = dst + static_cast<size_t>(y) * dst_step;
        size_t x = 0;
        // a group reads 64 bytes: stay inside the row
        for (; 3 * x + 64 <= 3 * W; x += 16) store16(d + x, group(s + 3 * x, c));
        if (x < W) {
            // row tail (1..21 pixels) through zeroed buffers
            alignas(64) uint8_t in[3 * 32 + 64] = {};
            alignas(16) uint8_t out[32];
            const size_t n = W - x;
            std::memcpy(in, s + 3 * x, 3 * n);
            store16(out, group(in, c));
            if (n > 16) store16(out + 16, group(in + 48, c));
            std::memcpy(d + x, out, n);
        }
    }
}

}  // namespace detail
}  // namespace ahcc
