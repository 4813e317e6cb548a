// AVX2 passes of the exact bilinear resize. Integer arithmetic identical to the scalar passes.
// Compiled with -mavx2; called only when the CPU has it.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "ahcc/engine/resize.hpp"

namespace ahcc {
namespace detail {

namespace {

inline void store8(uint16_t* out, __m256i v) {  // eight int32 (< 2^16) as uint16
    const __m256i p = _mm256_permute4x64_epi64(_mm256_packus_epi32(v, v), 0xD8);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_castsi256_si128(p));
}

}  // namespace

// out[d] = s[off[d]] * c0[d] + s[off[d] + 1] * c1[d] for whole blocks of eight d from x (a multiple of
// 8) while d + 8 <= hi; returns where it stopped. A block whose sources fit in 16 bytes takes one
// byte shuffle; another takes four-byte gathers, allowed only below gather_end.
int h_pass_avx2(const uint8_t* s, const ResizeAxis& ax, int x, int hi, int gather_end, uint16_t* out) {
    const __m256i byte = _mm256_set1_epi32(0xFF);
    const int* off = ax.offset.data();
    const uint32_t* c01 = ax.c01.data();
    for (; x + 8 <= hi; x += 8) {
        const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(c01 + x));
        const int base = ax.block_base[static_cast<size_t>(x / 8)];
        __m256i pair;
        if (base >= 0) {
            const __m256i src16 = _mm256_broadcastsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(s + base)));
            pair = _mm256_shuffle_epi8(src16, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&ax.block_shuffle[static_cast<size_t>(x / 8) * 32])));
        } else if (x + 8 <= gather_end) {
            const __m256i g = _mm256_i32gather_epi32(reinterpret_cast<const int*>(s), _mm256_loadu_si256(reinterpret_cast<const __m256i*>(off + x)), 1);
            pair = _mm256_or_si256(_mm256_and_si256(g, byte), _mm256_slli_epi32(_mm256_and_si256(_mm256_srli_epi32(g, 8), byte), 16));
        } else {
            break;
        }
        store8(out + x, _mm256_madd_epi16(pair, c));
    }
    return x;
}

// Block k (destinations 8k..8k+7) into out8, when its sources fit one 16-byte shuffle.
bool h_block_avx2(const uint8_t* s, const ResizeAxis& ax, int k, uint16_t* out8) {
    // k may name a block past the last whole one (a destination row narrower than 8, or its tail)
    if (k < 0 || static_cast<size_t>(k) >= ax.block_base.size()) return false;
    const int base = ax.block_base[static_cast<size_t>(k)];
    if (base < 0) return false;
    const __m256i src16 = _mm256_broadcastsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(s + base)));
    const __m256i pair = _mm256_shuffle_epi8(src16, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&ax.block_shuffle[static_cast<size_t>(k) * 32])));
    store8(out8, _mm256_madd_epi16(pair, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ax.c01.data() + 8 * k))));
    return true;
}

// d[x] = (l0[x] * c0 + l1[x] * c1 + 2^15) >> 16
void v_pass_avx2(const uint16_t* l0, const uint16_t* l1, uint32_t c0, uint32_t c1, size_t n, uint8_t* d) {
    size_t x = 0;
    const __m256i k0 = _mm256_set1_epi32(static_cast<int>(c0)), k1 = _mm256_set1_epi32(static_cast<int>(c1));
    const __m256i half = _mm256_set1_epi32(1 << 15);
    for (; x + 16 <= n; x += 16) {
        __m256i r[2];
        for (int h = 0; h < 2; ++h) {
            const __m256i a = _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(l0 + x + 8 * h)));
            const __m256i b = _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(l1 + x + 8 * h)));
            r[h] = _mm256_srli_epi32(_mm256_add_epi32(_mm256_add_epi32(_mm256_mullo_epi32(a, k0), _mm256_mullo_epi32(b, k1)), half), 16);
        }
        const __m256i w = _mm256_permute4x64_epi64(_mm256_packus_epi32(r[0], r[1]), 0xD8);  // 16 x u16 in order
        const __m128i bytes = _mm_packus_epi16(_mm256_castsi256_si128(w), _mm256_extracti128_si256(w, 1));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d + x), bytes);
    }
    for (; x < n; ++x) d[x] = static_cast<uint8_t>((l0[x] * c0 + l1[x] * c1 + (1u << 15)) >> 16);
}

}  // namespace detail
}  // namespace ahcc
