#include "ahcc/pipeline/hsv_mask.hpp"

#include "ahcc/engine/cpu_features.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace ahcc {
namespace detail {

// OpenCV's division tables with a 12-bit fixed point: sdiv[v] = round(255 * 4096 / v),
// hdiv[d] = round(180 * 4096 / (6 d)); entry 0 is 0. No quotient is a tie, so round-half-up in
// integers equals OpenCV's rounding. Entries 0..255 are sdiv, 256..511 hdiv.
const int32_t* hsv_div_tables() {
    static const std::array<int32_t, 512> tables = [] {
        std::array<int32_t, 512> t{};
        for (int i = 1; i < 256; ++i) {
            t[static_cast<size_t>(i)] = (2 * (255 << 12) + i) / (2 * i);
            t[static_cast<size_t>(256 + i)] = (2 * (180 << 12) + 6 * i) / (12 * i);
        }
        return t;
    }();
    return tables.data();
}

#if defined(AHCC_HAVE_AVX512)
void hsv_mask_rows_avx512(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange* ranges, int n,
                          uint8_t* const* dst, const size_t* dst_step);
#endif
#if defined(AHCC_HAVE_AVX2)
void hsv_mask_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange* ranges, int n,
                        uint8_t* const* dst, const size_t* dst_step);
#endif

namespace {

// The n (1 or 2) range masks of the rows, HSV computed once per pixel; the vector kernels when the CPU has them.
void masks_rows(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange* ranges, int n,
                uint8_t* const* dst, const size_t* dst_step) {
    for (int k = 0; k < n; ++k) check_hsv_range(ranges[k]);
#if defined(AHCC_HAVE_AVX512)
    if (simd_at_least(SimdLevel::avx512)) {
        hsv_mask_rows_avx512(src, src_step, cols, rows, ranges, n, dst, dst_step);
        return;
    }
#endif
#if defined(AHCC_HAVE_AVX2)
    if (simd_at_least(SimdLevel::avx2)) {
        hsv_mask_rows_avx2(src, src_step, cols, rows, ranges, n, dst, dst_step);
        return;
    }
#endif
    const int32_t* sdiv = hsv_div_tables();
    const int32_t* hdiv = sdiv + 256;
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        for (int x = 0; x < cols; ++x, s += 3) {
            const int b = s[0], g = s[1], r = s[2];
            const int v = std::max(b, std::max(g, r));
            const int diff = v - std::min(b, std::min(g, r));
            const int sat = (diff * sdiv[v] + (1 << 11)) >> 12;
            const int hp = v == r ? g - b : v == g ? b - r + 2 * diff : r - g + 4 * diff;
            int h = (hp * hdiv[diff] + (1 << 11)) >> 12;  // arithmetic shift: hp may be negative
            if (h < 0) h += 180;
            for (int k = 0; k < n; ++k) {
                const HsvRange& q = ranges[k];
                const bool in_h = q.lower[0] > q.upper[0] ? (h >= q.lower[0] || h <= q.upper[0]) : (h >= q.lower[0] && h <= q.upper[0]);
                const bool in = v >= q.lower[2] && v <= q.upper[2] && sat >= q.lower[1] && sat <= q.upper[1] && in_h;
                dst[k][static_cast<size_t>(y) * dst_step[k] + static_cast<size_t>(x)] = in ? 255 : 0;
            }
        }
    }
}

}  // namespace
}  // namespace detail

void check_hsv_range(const HsvRange& r) {
    if (r.lower[0] > 179) throw std::invalid_argument("lower H must be in 0..179, got " + std::to_string(r.lower[0]));
    if (r.upper[0] > 179) throw std::invalid_argument("upper H must be in 0..179, got " + std::to_string(r.upper[0]));
    if (r.lower[1] > r.upper[1]) throw std::invalid_argument("lower S must not exceed upper S");
    if (r.lower[2] > r.upper[2]) throw std::invalid_argument("lower V must not exceed upper V");
}

void hsv_mask_rows(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange& range, uint8_t* dst,
                   size_t dst_step) {
    detail::masks_rows(src, src_step, cols, rows, &range, 1, &dst, &dst_step);
}

void hsv_mask(const cv::Mat& bgr, const HsvRange& range, cv::Mat& mask) {
    if (bgr.type() != CV_8UC3) throw std::invalid_argument("hsv_mask: image must be CV_8UC3");
    if (bgr.empty()) throw std::invalid_argument("hsv_mask: image is empty");
    check_hsv_range(range);
    mask.create(bgr.rows, bgr.cols, CV_8UC1);
    hsv_mask_rows(bgr.data, bgr.step[0], bgr.cols, bgr.rows, range, mask.data, mask.step[0]);
}

void hsv_masks(const cv::Mat& bgr, const HsvRange& range_a, cv::Mat& mask_a, const HsvRange& range_b, cv::Mat& mask_b) {
    if (bgr.type() != CV_8UC3) throw std::invalid_argument("hsv_masks: image must be CV_8UC3");
    if (bgr.empty()) throw std::invalid_argument("hsv_masks: image is empty");
    check_hsv_range(range_a);
    check_hsv_range(range_b);
    mask_a.create(bgr.rows, bgr.cols, CV_8UC1);
    mask_b.create(bgr.rows, bgr.cols, CV_8UC1);
    if (mask_a.data == mask_b.data) throw std::invalid_argument("hsv_masks: the two masks must not share data");
    const HsvRange ranges[2] = {range_a, range_b};
    uint8_t* const dst[2] = {mask_a.data, mask_b.data};
    const size_t steps[2] = {mask_a.step[0], mask_b.step[0]};
    detail::masks_rows(bgr.data, bgr.step[0], bgr.cols, bgr.rows, ranges, 2, dst, steps);
}

}  // namespace ahcc
