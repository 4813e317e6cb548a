#pragma once
/// @file colour_lut.hpp
/// A learned colour model as a look-up table over quantised BGR: the ball-colour mask of a model
/// bundle (reference/colour_lut.py is the NumPy specification).

#include <cstdint>

#include <opencv2/core.hpp>

namespace ahcc {

/// Cells of the table: 32 levels per channel (the top five bits of B, G and R).
constexpr int kColourLutSize = 32 * 32 * 32;

/// @brief The cell of a BGR pixel: (b >> 3) * 1024 + (g >> 3) * 32 + (r >> 3).
inline int colour_cell(uint8_t b, uint8_t g, uint8_t r) { return (b >> 3) << 10 | (g >> 3) << 5 | (r >> 3); }

/// @brief 255 where the pixel's cell holds a non-zero entry of `lut`, else 0.
/// @param bgr  CV_8UC3, any row stride.
/// @param lut  kColourLutSize bytes.
/// @param mask (re)allocated as CV_8UC1 of the frame's size unless it already is.
/// @throws std::invalid_argument on a wrong type or an empty image.
void colour_lut_mask(const cv::Mat& bgr, const uint8_t* lut, cv::Mat& mask);

}  // namespace ahcc
