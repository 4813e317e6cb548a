#pragma once
// median_value: the brightness statistic behind the "auto" HSV profile choice.
#include <opencv2/core.hpp>

namespace ahcc {

/**
 * @brief The lower median of V = max(B, G, R) over the pixels at rows 0, 4, 8, ... and columns
 *        0, 4, 8, ... (element (n - 1) / 2 of the n sampled values, sorted).
 * @param bgr CV_8UC3, non-empty; rows may be strided.
 * @throws std::invalid_argument on a wrong type or an empty image.
 */
int median_value(const cv::Mat& bgr);

}  // namespace ahcc
