#pragma once
// Private to integral_split_u32 (integral.cpp) and its AVX2 kernel: the element a plain integral
// column lands on in a row split by column parity, row 0, and the scalar end of a row.
#include <cstddef>
#include <cstdint>

namespace ahcc {
namespace detail {
namespace {  // internal linkage: the AVX2 file's copies are built for AVX2, the scalar file's are not

/// Plain column j of a split row: element j / 2 of the even half (j even) or of the odd half at `half`.
inline size_t split_at(size_t j, size_t half) { return (j & 1) * half + j / 2; }

/// Row 0 of both integrals: zeros in the cols + 1 columns.
inline void split_zero_row(uint32_t* sum, uint32_t* sqsum, size_t cols, size_t half) {
    for (size_t j = 0; j <= cols; ++j) {
        sum[split_at(j, half)] = 0;
        sqsum[split_at(j, half)] = 0;
    }
}

/// Pixels x..cols-1 of a row: rs and rq are the row's sums of its pixels and squares before x; so, qo
/// the row's integrals, si, qi those of the row above.
inline void split_row_tail(const uint8_t* s, size_t x, size_t cols, size_t half, uint32_t rs, uint32_t rq, uint32_t* so,
                           uint32_t* qo, const uint32_t* si, const uint32_t* qi) {
    for (; x < cols; ++x) {
        const uint32_t p = s[x];
        rs += p;
        rq += p * p;
        const size_t k = split_at(x + 1, half);
        so[k] = si[k] + rs;
        qo[k] = qi[k] + rq;
    }
}

}  // namespace
}  // namespace detail
}  // namespace ahcc
