#pragma once
/// @file hough.hpp
/// Circle detection with the semantics of OpenCV 4.x `cv::HoughCircles(..., HOUGH_GRADIENT, ...)`.
///
/// Every stage is this library's own code: the edge stage (the 3x3 Sobel gradients with a replicated
/// border and Canny with the L1 magnitude, equal to `cv::Sobel(CV_16S)` + `cv::Canny(dx, dy,
/// max(1, t / 2), t, L1)`), the voting, centre selection and radius estimation, which reproduce
/// OpenCV's fixed-point and float32 arithmetic exactly.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace ahcc {

/// Largest image side and radius accepted (keeps the fixed-point voting inside int32 and the
/// radius histogram small).
constexpr int hough_max_extent = 32767;

/// @brief The edge stage of HOUGH_GRADIENT: Sobel gradients and the Canny edge map.
/// @param gray    CV_8UC1, any row stride, at least 1x1.
/// @param canny_threshold  Canny's high threshold (cvRound(param1)); the low one is max(1, t / 2).
/// @param edges   out: CV_8UC1, 255 on edges, 0 elsewhere.
/// @param dx,dy   out: CV_16SC1 Sobel derivatives (3x3, BORDER_REPLICATE).
/// @throws std::invalid_argument on a wrong type or an empty image.
void hough_edges(const cv::Mat& gray, int canny_threshold, cv::Mat& edges, cv::Mat& dx, cv::Mat& dy);

/// @brief Sobel gradients and Canny edges with integer thresholds (swapped when low > high): an edge
///        is a non-maximum-suppressed pixel with L1 magnitude > low, 8-connected through such pixels
///        to one with magnitude > high. `cv::Canny(gray, low, high)` with L1 for integral thresholds.
void canny_edges(const cv::Mat& gray, int low, int high, cv::Mat& edges, cv::Mat& dx, cv::Mat& dy);

/// @brief The radius histogram size for a radius range, `cvRound((max_r - min_r) / dp * 10)`
/// with OpenCV's float arithmetic and its conventions for the radii applied first.
int hough_radius_bins(float dp, int min_radius, int max_radius, int rows, int cols);

/// @brief `cv::HoughCircles(gray, HOUGH_GRADIENT, dp, min_dist, param1, param2, min_radius, max_radius)`.
///
/// Conventions as OpenCV's: dp < 1 counts as 1; min_radius < 0 as 0; max_radius <= 0 as
/// max(rows, cols), and max_radius < 0 returns centres only (radius 0, no support check);
/// 0 < max_radius <= min_radius as min_radius + 2.
/// @param gray  CV_8UC1, any row stride, at most hough_max_extent on each side.
/// @return circles (x, y, r), strongest first (support, then larger r, smaller x, smaller y).
/// @throws std::invalid_argument on a wrong type, an empty or too large image, non-positive
///         dp/min_dist/param1/param2, radii beyond hough_max_extent, or a dp so large that the
///         radius histogram would be empty (OpenCV's behaviour is undefined there).
std::vector<cv::Vec3f> hough_circles(const cv::Mat& gray, double dp, double min_dist, double param1, double param2,
                                     int min_radius, int max_radius);

}  // namespace ahcc
