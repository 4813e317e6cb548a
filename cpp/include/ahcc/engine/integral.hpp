#pragma once
/// @file integral.hpp
/// Integral images with the values of OpenCV's `cv::integral` (sum, squared sum, 45-degree tilted sum).

#include <cstdint>
#include <opencv2/core.hpp>

namespace ahcc {

/// @brief Integral images of an 8-bit grey image, equal to `cv::integral(gray, sum, sqsum, tilted)`.
/// @param gray   CV_8UC1, any row stride, at least 1x1.
/// @param sum    out: CV_32SC1 (H+1)x(W+1), sum[y][x] = sum of gray over [0,x) x [0,y).
/// @param sqsum  out: CV_64FC1 (H+1)x(W+1), the same for squared pixels.
/// @param tilted out: CV_32SC1 (H+1)x(W+1), tilted[Y][X] = sum of gray(x, y) over y < Y, |X-1-x| <= Y-1-y.
/// @throws std::invalid_argument on a wrong type or an empty image.
void integral(const cv::Mat& gray, cv::Mat& sum, cv::Mat& sqsum, cv::Mat& tilted);

/// @brief Sum and squared-sum integrals into caller-provided buffers, squared sum modulo 2^32.
///
/// This is the cascade engine's form: rectangle sums of `sqsum` read as unsigned are exact while the
/// rectangle's true sum is below 2^32. Buffers have (rows+1) rows of `stride` elements, stride >= cols+1.
/// @param src,src_step  pixels and the byte distance between rows.
/// @param tilted        may be null; otherwise filled like `tilted` above.
void integral_u32(const uint8_t* src, size_t src_step, int cols, int rows, int32_t* sum, uint32_t* sqsum,
                  int32_t* tilted, size_t stride);

/// @brief Counts of non-zero pixels: count[y][x] = how many of src's pixels in [0,x) x [0,y) are not 0.
///
/// The candidate bands' integral of a mask (any non-zero value counts once). The buffer has (rows+1)
/// rows of `stride` elements, stride >= cols+1; every element of row 0 and column 0 up to cols is set
/// to 0, so the buffer need not be cleared first.
void count_integral_u32(const uint8_t* src, size_t src_step, int cols, int rows, uint32_t* count, size_t stride);

/// @brief Rows of 32-bit values split by column parity (the layout of the cascade's step-2 levels):
/// row r of `dst` holds src[r][0], src[r][2], ... from element 0 and src[r][1], src[r][3], ... from
/// element `half`. Needs half >= (cols + 1) / 2 and dst_stride >= half + cols / 2.
void split_columns(const uint32_t* src, size_t src_stride, int cols, int rows, uint32_t* dst, size_t dst_stride, int half);

/// @brief integral_u32's sum and squared sum (no tilted sum) written straight into split_columns'
/// layout: equal to integral_u32 into plain rows of cols + 1 elements followed by split_columns of
/// those cols + 1 columns and rows + 1 rows, without the plain rows. Needs half >= (cols + 2) / 2
/// and stride >= half + (cols + 1) / 2; elements past those columns are not written.
void integral_split_u32(const uint8_t* src, size_t src_step, int cols, int rows, uint32_t* sum, uint32_t* sqsum,
                        size_t stride, int half);

}  // namespace ahcc
