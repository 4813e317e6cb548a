// field_mask: cleanup, largest regions, one filled convex hull, margin. Same steps and OpenCV calls as
// python/ahcc_native/reference/field_mask.py, so both give the same mask bit for bit.
#include "ahcc/field_mask.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace ahcc {

namespace {
cv::Mat ellipse(int size) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size)); }
}  // namespace

void field_hull(const cv::Mat& green, cv::Mat& out, const FieldMaskParams& p) {
    if (green.type() != CV_8UC1) throw std::invalid_argument("green must be a uint8 (H, W) mask");
    if (green.empty()) throw std::invalid_argument("green must not be empty");
    if (p.open_size < 0 || p.close_size < 0 || p.min_area < 0 || p.margin < 0 || !(p.keep_fraction >= 0.0 && p.keep_fraction <= 1.0))
        throw std::invalid_argument("field mask parameters out of range");
    cv::Mat m = green != 0;  // 0/255, contiguous
    if (p.open_size > 1) cv::morphologyEx(m, m, cv::MORPH_OPEN, ellipse(p.open_size));
    if (p.close_size > 1) cv::morphologyEx(m, m, cv::MORPH_CLOSE, ellipse(p.close_size));

    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(m, labels, stats, centroids, 8, CV_32S);
    int largest = 0;
    for (int i = 1; i < n; ++i) largest = std::max(largest, stats.at<int>(i, cv::CC_STAT_AREA));
    // keep: area >= max(min_area, keep_fraction * largest); compared in double, as the reference does
    const double limit = std::max(static_cast<double>(p.min_area), p.keep_fraction * static_cast<double>(largest));
    std::vector<uint8_t> keep(static_cast<size_t>(n), 0);
    bool any = false;
    for (int i = 1; i < n; ++i) {
        const int a = stats.at<int>(i, cv::CC_STAT_AREA);
        if (a > 0 && static_cast<double>(a) >= limit) keep[static_cast<size_t>(i)] = 1, any = true;
    }
    out.create(green.size(), CV_8UC1);
    out.setTo(0);
    if (!any) return;
    cv::Mat kept(m.size(), CV_8UC1);
    for (int y = 0; y < m.rows; ++y) {
        const int* l = labels.ptr<int>(y);
        uint8_t* k = kept.ptr<uint8_t>(y);
        for (int x = 0; x < m.cols; ++x) k[x] = keep[static_cast<size_t>(l[x])] ? 255 : 0;
    }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(kept, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    std::vector<cv::Point> pts;
    for (const auto& c : contours) pts.insert(pts.end(), c.begin(), c.end());
    std::vector<cv::Point> hull;
    cv::convexHull(pts, hull);
    cv::fillConvexPoly(out, hull, cv::Scalar(255));
    if (p.margin > 0) cv::dilate(out, out, ellipse(2 * p.margin + 1));
}

}  // namespace ahcc
