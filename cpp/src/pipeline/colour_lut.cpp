#include "ahcc/pipeline/colour_lut.hpp"

#include <stdexcept>

#include "ahcc/engine/cpu_features.hpp"

namespace ahcc {

#if defined(AHCC_HAVE_AVX2)
namespace detail {
// `table`: kColourLutSize bytes of 0 or 255, then 3 readable bytes (its gathers read 4 bytes a cell).
void colour_lut_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, const uint8_t* table, uint8_t* dst,
                          size_t dst_step);
}  // namespace detail
#endif

void colour_lut_mask(const cv::Mat& bgr, const uint8_t* lut, cv::Mat& mask) {
    if (bgr.type() != CV_8UC3 || bgr.empty()) throw std::invalid_argument("frame must be a non-empty uint8 (H, W, 3) image");
    if (!lut) throw std::invalid_argument("colour table is missing");
    mask.create(bgr.rows, bgr.cols, CV_8UC1);
    // one byte per cell, 0 or 255 (and 3 bytes of padding for the vector kernel's 4-byte gathers): the
    // scalar loop is a shift, an or and a load per pixel
    uint8_t table[kColourLutSize + 3] = {};
    for (int i = 0; i < kColourLutSize; ++i) table[i] = lut[i] ? 255 : 0;
#if defined(AHCC_HAVE_AVX2)
    if (simd_at_least(SimdLevel::avx2)) {
        detail::colour_lut_rows_avx2(bgr.data, bgr.step[0], bgr.cols, bgr.rows, table, mask.data, mask.step[0]);
        return;
    }
#endif
    for (int y = 0; y < bgr.rows; ++y) {
        const uint8_t* s = bgr.ptr<uint8_t>(y);
        uint8_t* d = mask.ptr<uint8_t>(y);
        for (int x = 0; x < bgr.cols; ++x, s += 3) d[x] = table[colour_cell(s[0], s[1], s[2])];
    }
}

}  // namespace ahcc
