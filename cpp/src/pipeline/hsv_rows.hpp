#pragma once
// Row set-up shared by the vector HSV kernels (included by each ISA's file, which has its own copy).

#include <cstddef>
#include <cstdint>

namespace ahcc {
namespace detail {
namespace {

// row(s, d, W): source row s (3 * W bytes of BGR), destination rows d[0..N) (W bytes each).
template <int N, class Row>
inline void for_each_row(const uint8_t* src, size_t src_step, int cols, int rows, uint8_t* const* dst, const size_t* dst_step,
                         Row row) {
    const size_t W = static_cast<size_t>(cols);
    for (int y = 0; y < rows; ++y) {
        uint8_t* d[N];
        for (int k = 0; k < N; ++k) d[k] = dst[k] + static_cast<size_t>(y) * dst_step[k];
        row(src + static_cast<size_t>(y) * src_step, d, W);
    }
}

}  // namespace
}  // namespace detail
}  // namespace ahcc
