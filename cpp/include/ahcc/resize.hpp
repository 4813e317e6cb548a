#pragma once
/// @file resize.hpp
/// Bit-exact bilinear resize, `cv::resize(..., INTER_LINEAR_EXACT)` for 8-bit grey images.

#include <cstdint>
#include <opencv2/core.hpp>

namespace ahcc {

/// @brief Resize `src` to `dsize` with the fixed-point rules of OpenCV's INTER_LINEAR_EXACT.
/// @param src   CV_8UC1, any row stride.
/// @param dsize destination size, both sides >= 1.
/// @return a new CV_8UC1 image equal bit for bit to `cv::resize(src, dsize, 0, 0, INTER_LINEAR_EXACT)`.
/// @throws std::invalid_argument on a wrong type, an empty image or a non-positive size.
cv::Mat resize_linear_exact(const cv::Mat& src, cv::Size dsize);

/// @brief Only the part `roi` of the resized image: equals `resize_linear_exact(src, dsize)(roi)`.
/// @param dst      out: roi.height rows of roi.width pixels, `dst_step` bytes apart.
/// @throws std::invalid_argument when roi does not lie inside dsize.
void resize_linear_exact_roi(const cv::Mat& src, cv::Size dsize, cv::Rect roi, uint8_t* dst, size_t dst_step);

}  // namespace ahcc
