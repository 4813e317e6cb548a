#pragma once
/// @file group_rectangles.hpp
/// Grouping of overlapping detections with the semantics of OpenCV's `cv::groupRectangles`.

#include <vector>
#include <opencv2/core.hpp>

namespace ahcc {

/// @brief Cluster similar rectangles and keep the clusters with more than `min_neighbors` members.
///
/// Two rectangles are similar when every edge moves by at most eps * (min widths + min heights) / 2.
/// Clusters are the transitive closure of that relation, numbered by first appearance; each cluster
/// becomes its member average (rounded half to even, through float 1/n), and a cluster that lies inside
/// a stronger kept one (grown by eps of its size) is dropped, exactly as OpenCV does.
/// @param rects          in: candidate rectangles; out: one rectangle per kept cluster, in cluster order.
/// @param min_neighbors  <= 0 leaves `rects` unchanged.
/// @param eps            similarity tolerance, > 0.
void group_rectangles(std::vector<cv::Rect>& rects, int min_neighbors, double eps = 0.2);

/// @brief Greedy grouping (the pipeline's, not OpenCV's): no chains of similar windows.
///
/// With OpenCV's similarity (above), each window's neighbours are the windows similar to it (itself
/// included). Windows are taken by neighbour count, most first (ties in input order); a window whose
/// neighbours still unused number more than `min_neighbors` makes a group of them: their average
/// (std::lrint of sum / n in double), with n as its count; they are used up. A window with too few
/// unused neighbours stays available to others. Groups come out in the order they were made.
/// @param counts  out: the member count of each group.
std::vector<cv::Rect> group_greedy(const std::vector<cv::Rect>& rects, int min_neighbors, double eps, std::vector<int>& counts);

}  // namespace ahcc
