#pragma once
/// @file resize.hpp
/// Bit-exact bilinear resize, `cv::resize(..., INTER_LINEAR_EXACT)` for 8-bit grey images.

#include <cstdint>
#include <vector>
#include <opencv2/core.hpp>

namespace ahcc {

namespace detail {
/// One axis of INTER_LINEAR_EXACT: per destination index, the source offset and 8-bit weights.
struct ResizeAxis {
    std::vector<int> offset;
    std::vector<uint16_t> c0, c1;
    std::vector<uint32_t> c01;  ///< c0 | c1 << 16
    int lo = 0, hi = 0;         ///< d < lo takes the first source pixel alone, d >= hi the last one
    /// Blocks of 8 destinations d = 8k..8k+7 whose sources fit in 16 bytes from block_base[k]
    /// (-1 where they do not): one byte shuffle then serves the whole block.
    std::vector<int> block_base;
    std::vector<uint8_t> block_shuffle;  ///< 32 bytes per block
    ResizeAxis(int src, int dst);
};
}  // namespace detail

/// @brief A resize from one size to another with its coefficients computed once, for repeated
/// region-of-interest calls (the cascade pyramid resizes many regions of each level).
class LinearExactResize {
public:
    /// @throws std::invalid_argument when a size is not positive.
    LinearExactResize(cv::Size src_size, cv::Size dst_size);
    /// @brief Part `roi` of the resized `src` (which must have src_size) into `dst`, rows `dst_step` bytes apart.
    /// @throws std::invalid_argument on a wrong image type or size, or a roi outside dst_size.
    void run(const cv::Mat& src, cv::Rect roi, uint8_t* dst, size_t dst_step) const;
    cv::Size dst_size() const { return dst_; }

private:
    cv::Size src_, dst_;
    detail::ResizeAxis ax_, ay_;
};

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
