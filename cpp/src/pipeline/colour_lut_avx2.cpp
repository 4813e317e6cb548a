// colour_lut_avx2: the colour-table mask, 32 pixels per step: the pixels' cells computed in 32-bit
// lanes, the table read by gathers. Compiled with -mavx2; called only when the CPU has it. The same
// cell rule and table as the scalar loop (colour_lut.cpp), so the results equal it bit for bit.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "bgr_avx2.hpp"

namespace ahcc {
namespace detail {

namespace {

// The table bytes (0 or 255) of 8 pixels at p, one per 32-bit lane; reads p[0..27] (pixels use 0..23)
// and table[cell .. cell + 3] (the table is padded by 3 bytes).
inline __m256i cells8(const uint8_t* p, const uint8_t* table) {
    const Bgr8 px = load_bgr8(p);
    const __m256i b = px.b, g = px.g, r = px.r;
    // (b >> 3) << 10 | (g >> 3) << 5 | (r >> 3)
    const __m256i cell = _mm256_or_si256(_mm256_or_si256(_mm256_slli_epi32(_mm256_srli_epi32(b, 3), 10),
                                                         _mm256_slli_epi32(_mm256_srli_epi32(g, 3), 5)),
                                         _mm256_srli_epi32(r, 3));
    const __m256i t = _mm256_i32gather_epi32(reinterpret_cast<const int*>(table), cell, 1);
    return _mm256_and_si256(t, _mm256_set1_epi32(0xff));
}

// 32 pixels at p (reads p[0..103]) -> 32 mask bytes at out.
inline void block(const uint8_t* p, const uint8_t* table, uint8_t* out) {
    const __m256i a = cells8(p, table), b = cells8(p + 24, table), c = cells8(p + 48, table), d = cells8(p + 72, table);
    // packs interleave per 128-bit lane; dword j of the packed vector is 4 pixels of group j%4, half j/4
    const __m256i packed = _mm256_packus_epi16(_mm256_packus_epi32(a, b), _mm256_packus_epi32(c, d));
    const __m256i ordered = _mm256_permutevar8x32_epi32(packed, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), ordered);
}

}  // namespace

void colour_lut_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, const uint8_t* table, uint8_t* dst,
                          size_t dst_step) {
    const size_t W = static_cast<size_t>(cols);
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        uint8_t* d = dst + static_cast<size_t>(y) * dst_step;
        size_t x = 0;
        // a block reads 104 bytes: stay 4 bytes inside the row
        for (; 3 * x + 104 <= 3 * W; x += 32) block(s + 3 * x, table, d + x);
        if (x < W) {
            // row tail (1..34 pixels) through zeroed buffers
            alignas(32) uint8_t in[3 * 64 + 8] = {};
            alignas(32) uint8_t out[64];
            const size_t n = W - x;
            std::memcpy(in, s + 3 * x, 3 * n);
            block(in, table, out);
            if (n > 32) block(in + 96, table, out + 32);
            std::memcpy(d + x, out, n);
        }
    }
}

}  // namespace detail
}  // namespace ahcc
