#pragma once
// morphology: erosion and dilation of uint8 images by flat kernels made of one span per row (ellipses,
// rectangles, crosses), exactly as cv::erode / cv::dilate with their default border.
#include <opencv2/core.hpp>

namespace ahcc {

/**
 * @brief cv::erode (`dilate` false) or cv::dilate (`dilate` true) of a uint8 image with the kernel
 *        anchored at its centre and OpenCV's default border (outside pixels neither erode nor dilate).
 *        Cost O(pixels * kernel rows * log(kernel width)) with vectorisable row loops, against
 *        OpenCV's O(pixels * kernel pixels) for non-rectangular kernels.
 * @param src    CV_8UC1 (any other type falls back to OpenCV); rows may be strided.
 * @param dst    CV_8UC1 of src's size (allocated; may be src).
 * @param kernel CV_8UC1 structuring element, non-zero = member. When a kernel row holds more than one
 *               span, the kernel is empty, or the row planes would pass 64 MiB (a wide kernel on a
 *               big image), this falls back to cv::erode / cv::dilate.
 */
void morph_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel, bool dilate);

/// cv::morphologyEx(MORPH_OPEN) / (MORPH_CLOSE), one iteration, by morph_binary.
void open_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel);
void close_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel);

}  // namespace ahcc
