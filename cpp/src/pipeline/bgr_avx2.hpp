#pragma once
// BGR pixels to 32-bit lanes for the AVX2 pipeline kernels (included only by files built with -mavx2).

#include <immintrin.h>

#include <cstdint>

namespace ahcc {
namespace detail {
namespace {

struct Bgr8 {
    __m256i b, g, r;  // 8 pixels, one channel value per 32-bit lane
};

// 8 pixels at p; reads bytes p[0..27] (pixels use 0..23).
inline Bgr8 load_bgr8(const uint8_t* p) {
    const __m256i raw = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    // low 128-bit lane <- bytes 0..15 (pixels 0-3), high lane <- bytes 12..27 (pixels 4-7)
    const __m256i x = _mm256_permutevar8x32_epi32(raw, _mm256_setr_epi32(0, 1, 2, 3, 3, 4, 5, 6));
    const __m256i kb = _mm256_setr_epi8(0, -1, -1, -1, 3, -1, -1, -1, 6, -1, -1, -1, 9, -1, -1, -1,
                                        0, -1, -1, -1, 3, -1, -1, -1, 6, -1, -1, -1, 9, -1, -1, -1);
    const __m256i one = _mm256_set1_epi32(1);  // byte offsets of g, r after b
    return Bgr8{_mm256_shuffle_epi8(x, kb), _mm256_shuffle_epi8(x, _mm256_add_epi32(kb, one)),
                _mm256_shuffle_epi8(x, _mm256_add_epi32(kb, _mm256_add_epi32(one, one)))};
}

}  // namespace
}  // namespace detail
}  // namespace ahcc
