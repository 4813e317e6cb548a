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

}  // namespace ahcc
