// The AHCC pipeline in one native call. Every step mirrors Detector._detect_python in
// python/ahcc_native/pipeline.py (the reference pipeline runs that code on the NumPy kernels), so the
// integer rules below (blob growth, size limits, clipping, window order) are exactly the Python ones.
#include "ahcc/pipeline.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "ahcc/group_rectangles.hpp"
#include "ahcc/hough.hpp"
#include "ahcc/run_labels.hpp"

namespace ahcc {
namespace {

// 8-connected blobs of non-zero pixels with at least `min_area` pixels, sorted by (y, x, w, h).
std::vector<cv::Rect> blobs_of(const cv::Mat& cand, int min_area) {
    std::vector<Run> runs;
    std::vector<Component> comps;
    run_labels(cand, runs, comps);
    std::vector<cv::Rect> out;
    for (const Component& c : comps)
        if (c.area >= min_area) out.emplace_back(c.x0, c.y0, c.x1 - c.x0 + 1, c.y1 - c.y0 + 1);
    std::sort(out.begin(), out.end(), [](const cv::Rect& a, const cv::Rect& b) {
        if (a.y != b.y) return a.y < b.y;
        if (a.x != b.x) return a.x < b.x;
        if (a.width != b.width) return a.width < b.width;
        return a.height < b.height;
    });
    return out;
}

// Rectangles clipped to the image; empty ones dropped.
std::vector<cv::Rect> clipped(const std::vector<cv::Rect>& rects, cv::Size size) {
    std::vector<cv::Rect> out;
    for (const cv::Rect& r : rects) {
        const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
        const int x1 = std::min(r.x + r.width, size.width), y1 = std::min(r.y + r.height, size.height);
        if (x1 > x0 && y1 > y0) out.emplace_back(x0, y0, x1 - x0, y1 - y0);
    }
    return out;
}

// For each grouped window, the raw windows similar to it (OpenCV's rule), at least 1.
std::vector<int> similar_counts(const std::vector<cv::Rect>& groups, const std::vector<cv::Rect>& raw, double eps) {
    std::vector<int> counts(groups.size(), 0);
    for (size_t g = 0; g < groups.size(); ++g) {
        const cv::Rect& a = groups[g];
        int c = 0;
        for (const cv::Rect& b : raw) {
            const double delta = eps * (std::min(a.width, b.width) + std::min(a.height, b.height)) * 0.5;
            c += std::abs(a.x - b.x) <= delta && std::abs(a.y - b.y) <= delta &&
                 std::abs(a.x + a.width - b.x - b.width) <= delta && std::abs(a.y + a.height - b.y - b.height) <= delta;
        }
        counts[g] = std::max(c, 1);
    }
    return counts;
}

}  // namespace

double circle_support(const cv::Mat& patch, double cx, double cy, double r, double param1) {
    cv::Mat edges;
    cv::Canny(patch, edges, std::max(param1 / 2.0, 1.0), param1);
    cv::dilate(edges, edges, cv::Mat::ones(3, 3, CV_8U));
    int hits = 0;
    for (int k = 0; k < 64; ++k) {
        const double t = static_cast<double>(k) * (2.0 * M_PI / 64.0);
        const double fx = std::nearbyint(cx + r * std::cos(t)), fy = std::nearbyint(cy + r * std::sin(t));
        if (fx >= 0 && fy >= 0 && fx < patch.cols && fy < patch.rows)
            hits += edges.at<uint8_t>(static_cast<int>(fy), static_cast<int>(fx)) != 0;
    }
    return static_cast<double>(hits) / 64.0;
}

std::vector<BallDetection> detect_balls(const cv::Mat& bgr, const Cascade* cascade, const PipelineParams& p,
                                        PipelineDebug* debug) {
    if (bgr.type() != CV_8UC3 || bgr.empty()) throw std::invalid_argument("frame must be a non-empty uint8 (H, W, 3) image");
    if (!p.use_cascade && !p.use_hsv) throw std::invalid_argument("stages must include 'cascade' or 'hsv'");
    if (p.use_cascade && !cascade) throw std::invalid_argument("the cascade stage needs a cascade");
    const int H = bgr.rows, W = bgr.cols;
    cv::Mat gray;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);

    cv::Mat green, roi;  // roi empty = the whole frame
    cv::Mat ball;
    if (p.use_hull && p.use_hsv)
        hsv_masks(bgr, p.field, green, p.ball, ball);  // one HSV pass for both colours
    else if (p.use_hull)
        hsv_mask(bgr, p.field, green);
    else if (p.use_hsv)
        hsv_mask(bgr, p.ball, ball);
    if (p.use_hull) {
        cv::Mat hull;
        if (field_hull(green, hull, p.field_params)) roi = hull;  // a kept region's hull is never empty
    }
    const int lo_s = 2 * p.min_radius, hi_s = 2 * p.max_radius;
    cv::Mat cand = roi;  // cand empty = no restriction
    std::vector<cv::Rect> blobs;
    std::vector<SizedRegion> regions;  // per blob: its grown box and the window sizes it allows
    bool have_sizes = true;
    int lo = lo_s, hi = hi_s;
    if (p.use_hsv) {
        cv::Mat cmask = roi.empty() ? ball : (ball & roi);
        blobs = blobs_of(cmask, p.min_blob_area);
        // the cascade takes the regions; the union of their boxes is only reported (debug)
        cand = debug ? cv::Mat(H, W, CV_8UC1, cv::Scalar(0)) : cv::Mat();  // a new buffer: cand may share roi's
        int lo_all = INT_MAX, hi_all = 0;
        for (const cv::Rect& b : blobs) {
            const int gx = (b.width + 1) / 2, gy = (b.height + 1) / 2;
            const int x0 = std::max(b.x - gx, 0), y0 = std::max(b.y - gy, 0);
            const int x1 = std::min(b.x + b.width + gx, W), y1 = std::min(b.y + b.height + gy, H);
            const cv::Rect box(x0, y0, x1 - x0, y1 - y0);
            if (debug) cand(box).setTo(255);
            const int lo_b = std::max(static_cast<int>(0.75 * std::min(b.width, b.height)), lo_s);
            const int hi_b = std::min(2 * std::max(b.width, b.height), hi_s);
            if (lo_b > hi_b) continue;
            regions.push_back(SizedRegion{box, cv::Size(lo_b, lo_b), cv::Size(hi_b, hi_b)});
            lo_all = std::min(lo_all, lo_b), hi_all = std::max(hi_all, hi_b);
        }
        have_sizes = !regions.empty();
        if (have_sizes) lo = lo_all, hi = hi_all;
    }
    std::vector<cv::Rect> raw, windows;
    std::vector<int> neigh;
    if (p.use_cascade) {
        if (have_sizes) {
            DetectParams dp;
            dp.scale_factor = p.scale_factor;
            dp.min_neighbors = 0;
            dp.min_size = cv::Size(lo, lo);
            dp.max_size = cv::Size(hi, hi);
            dp.num_threads = p.num_threads;
            raw = p.use_hsv ? cascade->detect_in_regions(gray, dp, regions) : cascade->detect_multi_scale(gray, dp, cand);
            // one order for both paths (the engine's raw order depends on how it splits the work)
            std::sort(raw.begin(), raw.end(), [](const cv::Rect& a, const cv::Rect& b) {
                if (a.width != b.width) return a.width < b.width;
                if (a.height != b.height) return a.height < b.height;
                if (a.y != b.y) return a.y < b.y;
                return a.x < b.x;
            });
            if (!raw.empty()) {
                std::vector<cv::Rect> grouped = raw;
                group_rectangles(grouped, p.min_neighbors, p.group_eps);
                windows = clipped(grouped, bgr.size());
            }
            neigh = similar_counts(windows, raw, p.group_eps);
        }
    } else {
        std::vector<cv::Rect> sq;
        for (const cv::Rect& b : blobs) {
            const int s = std::max(b.width, b.height);
            sq.emplace_back(b.x + b.width / 2 - s / 2, b.y + b.height / 2 - s / 2, s, s);
        }
        windows = clipped(sq, bgr.size());
        neigh.assign(windows.size(), 1);
    }

    std::vector<BallDetection> dets;
    for (size_t i = 0; i < windows.size(); ++i) {
        const cv::Rect& wdw = windows[i];
        const double n = neigh[i];
        const int x = wdw.x, y = wdw.y, w = wdw.width, h = wdw.height;
        if (!p.use_hough) {
            dets.push_back(BallDetection{x, y, w, h, x + w / 2.0, y + h / 2.0, w / 2.0, n});
            continue;
        }
        const int m = std::max(w / 4, 1);
        const int px = std::max(x - m, 0), py = std::max(y - m, 0);
        const cv::Mat patch = gray(cv::Rect(px, py, std::min(x + w + m, W) - px, std::min(y + h + m, H) - py));
        const int side = std::max(patch.rows, patch.cols);
        const std::vector<cv::Vec3f> circles =
            hough_circles(patch, 1.0, static_cast<double>(side), p.hough_param1, p.hough_param2, std::max(w / 4, 1), std::max(3 * w / 4, 2));
        for (const cv::Vec3f& c : circles) {
            const double fx = px + static_cast<double>(c[0]), fy = py + static_cast<double>(c[1]);
            if (x <= fx && fx < x + w && y <= fy && fy < y + h) {
                const double sup = circle_support(patch, c[0], c[1], c[2], p.hough_param1);
                dets.push_back(BallDetection{x, y, w, h, fx, fy, static_cast<double>(c[2]), n * (1.0 + sup)});
                break;
            }
        }
    }
    std::stable_sort(dets.begin(), dets.end(), [](const BallDetection& a, const BallDetection& b) {
        if (a.score != b.score) return a.score > b.score;
        if (a.y != b.y) return a.y < b.y;
        return a.x < b.x;
    });
    if (debug) {
        debug->ball_mask = ball;
        debug->field_mask = green;
        debug->roi_is_full = roi.empty();
        debug->roi = roi;
        debug->candidates_is_full = cand.empty();
        debug->candidates = cand;
        debug->blobs = blobs;
        debug->raw_windows = raw;
        debug->windows = windows;
    }
    return dets;
}

}  // namespace ahcc
