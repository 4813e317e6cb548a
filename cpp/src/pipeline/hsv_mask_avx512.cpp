// hsv_mask_avx512: the fused HSV range mask (one or two ranges per pass), 16 pixels per step in 32-bit lanes of AVX-512.
// Compiled with -mavx512f -mavx512bw -mavx512vl; called only when the CPU has them. The same integer
// formulas as the scalar and AVX2 paths (the division tables computed exactly in float, as in
// hsv_mask_avx2.cpp), so results are equal bit for bit.
#include <immintrin.h>

#include <cstring>

#include "ahcc/pipeline/hsv_mask.hpp"
#include "hsv_rows.hpp"

namespace ahcc {
namespace detail {
namespace {

struct Consts {
    __m512i vlo, vhi, slo, shi, hlo, hhi;  // inclusive bounds (S: of d * sdiv)
    bool wrap;
};

// The HSV values of 16 pixels that a range test needs: V, d * sdiv[V] (S before its rounding) and H.
struct Hsv {
    __m512i v, sp, h;
};

// 16 pixels at p (reads p[0..63], pixels use 0..47).
inline Hsv hsv16(const uint8_t* p) {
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
    // sdiv[v] = round(1044480 / v), hdiv[d] = round(122880 / d): correctly rounded float division equals
    // the integer tables for 1..255; 0 gives inf -> INT_MIN, only ever multiplied by zero.
    const __m512i sdiv = _mm512_cvtps_epi32(_mm512_div_ps(_mm512_set1_ps(1044480.f), _mm512_cvtepi32_ps(v)));
    const __m512i hdiv = _mm512_cvtps_epi32(_mm512_div_ps(_mm512_set1_ps(122880.f), _mm512_cvtepi32_ps(d)));
    const __m512i sp = _mm512_mullo_epi32(d, sdiv);
    const __mmask16 vr = _mm512_cmpeq_epi32_mask(v, r), vg = _mm512_cmpeq_epi32_mask(v, g);
    const __m512i d2 = _mm512_add_epi32(d, d);
    const __m512i h_r = _mm512_sub_epi32(g, b);
    const __m512i h_g = _mm512_add_epi32(_mm512_sub_epi32(b, r), d2);
    const __m512i h_b = _mm512_add_epi32(_mm512_sub_epi32(r, g), _mm512_add_epi32(d2, d2));
    // V == R takes precedence over V == G, as in OpenCV
    const __m512i hp = _mm512_mask_blend_epi32(vr, _mm512_mask_blend_epi32(vg, h_b, h_g), h_r);
    __m512i h = _mm512_srai_epi32(_mm512_add_epi32(_mm512_mullo_epi32(hp, hdiv), _mm512_set1_epi32(1 << 11)), 12);
    h = _mm512_mask_add_epi32(h, _mm512_cmplt_epi32_mask(h, _mm512_setzero_si512()), h, _mm512_set1_epi32(180));
    return Hsv{v, sp, h};
}

// The 16 mask bits of one range.
inline __mmask16 test(const Hsv& x, const Consts& c) {
    const __mmask16 in = _mm512_cmpge_epi32_mask(x.v, c.vlo) & _mm512_cmple_epi32_mask(x.v, c.vhi) &
                         _mm512_cmpge_epi32_mask(x.sp, c.slo) & _mm512_cmple_epi32_mask(x.sp, c.shi);
    const __mmask16 h_ge = _mm512_cmpge_epi32_mask(x.h, c.hlo), h_le = _mm512_cmple_epi32_mask(x.h, c.hhi);
    return in & (c.wrap ? (h_ge | h_le) : (h_ge & h_le));
}

inline void store16(uint8_t* out, __mmask16 m) { _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_movm_epi8(m)); }

Consts consts(const HsvRange& range) {
    Consts c;
    c.vlo = _mm512_set1_epi32(range.lower[2]);
    c.vhi = _mm512_set1_epi32(range.upper[2]);
    // S = (d * sdiv + 2^11) >> 12 in [lo, hi]  <=>  d * sdiv in [lo * 2^12 - 2^11, hi * 2^12 + 2^11 - 1]
    c.slo = _mm512_set1_epi32(range.lower[1] * 4096 - 2048);
    c.shi = _mm512_set1_epi32(range.upper[1] * 4096 + 2047);
    c.hlo = _mm512_set1_epi32(range.lower[0]);
    c.hhi = _mm512_set1_epi32(range.upper[0]);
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
        // a group reads 64 bytes: stay inside the row
        for (; 3 * x + 64 <= 3 * W; x += 16) {
            const Hsv px = hsv16(s + 3 * x);
            for (int k = 0; k < N; ++k) store16(d[k] + x, test(px, c[k]));
        }
        if (x < W) {
            // row tail (1..21 pixels) through zeroed buffers
            alignas(64) uint8_t in[3 * 32 + 64] = {};
            alignas(16) uint8_t out[32];
            const size_t n = W - x;
            std::memcpy(in, s + 3 * x, 3 * n);
            const Hsv lo = hsv16(in), hi = hsv16(in + 48);
            for (int k = 0; k < N; ++k) {
                store16(out, test(lo, c[k]));
                store16(out + 16, test(hi, c[k]));
                std::memcpy(d[k] + x, out, n);
            }
        }
    });
}

}  // namespace

void hsv_mask_rows_avx512(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange* ranges, int n,
                          uint8_t* const* dst, const size_t* dst_step) {
    if (n == 2)
        rows_n<2>(src, src_step, cols, rows, ranges, dst, dst_step);
    else
        rows_n<1>(src, src_step, cols, rows, ranges, dst, dst_step);
}

}  // namespace detail
}  // namespace ahcc
