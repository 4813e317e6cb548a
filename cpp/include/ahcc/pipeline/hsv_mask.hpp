#pragma once
/// @file hsv_mask.hpp
/// Fused BGR -> HSV colour-range mask, bit-exact to `cv::inRange(cv::cvtColor(bgr, COLOR_BGR2HSV), lo, hi)`.

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>

namespace ahcc {

/// Bounds of an HSV box in OpenCV's 8-bit HSV (H in 0..179, S and V in 0..255), inclusive.
/// When `lower[0] > upper[0]` the hue range wraps: H >= lower[0] or H <= upper[0].
struct HsvRange {
    uint8_t lower[3];
    uint8_t upper[3];
};

/// @brief Checks the bounds: H <= 179, lower S <= upper S, lower V <= upper V.
/// @throws std::invalid_argument naming the bad bound.
void check_hsv_range(const HsvRange& range);

/// @brief 255 where the pixel's 8-bit HSV lies in `range`, 0 elsewhere, in one pass (no HSV image).
///
/// HSV is OpenCV's 8-bit rule: V = max(B, G, R), d = V - min(B, G, R),
/// S = (d * sdiv[V] + 2^11) >> 12 with sdiv[V] = round(255 * 2^12 / V) (sdiv[0] = 0),
/// H = (h' * hdiv[d] + 2^11) >> 12 (arithmetic shift) plus 180 when negative, with
/// hdiv[d] = round(180 * 2^12 / (6 d)) (hdiv[0] = 0) and h' = G - B if V == R, else
/// B - R + 2d if V == G, else R - G + 4d.
/// @param src,src_step  BGR pixels (3 bytes each, contiguous in a row) and the byte distance between rows.
/// @param dst,dst_step  the mask, one byte per pixel; rows `dst_step` bytes apart.
void hsv_mask_rows(const uint8_t* src, size_t src_step, int cols, int rows, const HsvRange& range, uint8_t* dst,
                   size_t dst_step);

/// @brief The same on matrices: `bgr` CV_8UC3 (any row stride), `mask` (re)allocated as CV_8UC1 unless it
/// already has the size and type.
/// @throws std::invalid_argument on a wrong type, an empty image or bad bounds.
void hsv_mask(const cv::Mat& bgr, const HsvRange& range, cv::Mat& mask);

/// @brief hsv_mask for two ranges in one pass (each pixel's HSV computed once): `mask_a` as
/// `hsv_mask(bgr, range_a, mask_a)` and `mask_b` as `hsv_mask(bgr, range_b, mask_b)`.
/// @throws std::invalid_argument as hsv_mask, or when the two masks would share their data.
void hsv_masks(const cv::Mat& bgr, const HsvRange& range_a, cv::Mat& mask_a, const HsvRange& range_b, cv::Mat& mask_b);

}  // namespace ahcc
