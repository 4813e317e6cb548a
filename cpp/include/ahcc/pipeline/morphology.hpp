#pragma once
// morphology: erosion and dilation of uint8 images by flat kernels made of one span per row (ellipses,
// rectangles, crosses), exactly as cv::erode / cv::dilate with their default border.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace ahcc {

/**
 * @brief cv::erode (`dilate` false) or cv::dilate (`dilate` true) of a uint8 image with the kernel
 *        anchored at its centre and OpenCV's default border (outside pixels neither erode nor dilate).
 *        A 0/255 image goes through morph_bits (packed, 64 pixels per word); any other through the
 *        row planes below.
 *        Cost O(pixels * kernel rows * log(kernel width)) with vectorisable row loops, against
 *        OpenCV's O(pixels * kernel pixels) for non-rectangular kernels.
 * @param src    CV_8UC1 (any other type falls back to OpenCV); rows may be strided.
 * @param dst    CV_8UC1 of src's size (allocated; may be src).
 * @param kernel CV_8UC1 structuring element, non-zero = member. When a kernel row holds more than one
 *               span, the kernel is empty, or the row planes would pass 64 MiB (a wide kernel on a
 *               big image), this falls back to cv::erode / cv::dilate.
 */
void morph_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel, bool dilate);

/// A mask packed one bit per pixel: bit (x % 64) of word x / 64 of row y is pixel (y, x) != 0. Bits
/// past `cols` in a row's last word are unspecified.
struct BitMask {
    int rows = 0, cols = 0, words = 0;  ///< words per row: ceil(cols / 64)
    std::vector<uint64_t> bits;         ///< rows * words
    uint64_t* row(int y) { return bits.data() + static_cast<size_t>(y) * static_cast<size_t>(words); }
    const uint64_t* row(int y) const { return bits.data() + static_cast<size_t>(y) * static_cast<size_t>(words); }
};

/// Packs `mask` (CV_8UC1, rows may be strided): bit = pixel != 0. Returns whether every pixel was 0 or 255.
bool pack_mask(const cv::Mat& mask, BitMask& out);

/// The packed mask as CV_8UC1 0 / 255 (`out` allocated unless it has the size and type).
void unpack_mask(const BitMask& bits, cv::Mat& out);

/**
 * @brief morph_binary on a packed mask: erosion is an AND and dilation an OR over the kernel, 64
 *        pixels per word, with the same border rule. The result equals morph_binary of the 0/255
 *        image (and so cv::erode / cv::dilate) bit for bit.
 * @param dst may be src.
 * @return false (dst untouched) when the kernel is empty or a kernel row holds more than one span.
 */
bool morph_bits(const BitMask& src, BitMask& dst, const cv::Mat& kernel, bool dilate);

/// cv::morphologyEx(MORPH_OPEN) / (MORPH_CLOSE), one iteration, by morph_binary.
void open_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel);
void close_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel);

}  // namespace ahcc
