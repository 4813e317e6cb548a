// field_mask: cleanup, largest regions, one filled convex hull, margin. The same mask bit for bit as
// python/ahcc_native/reference/field_mask.py (OpenCV's morphology, labelling and contours), by
// cheaper routes: row-span morphology, run labelling, and the hull of each row's extreme pixels.
#include "ahcc/pipeline/field_mask.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "ahcc/pipeline/morphology.hpp"
#include "ahcc/pipeline/run_labels.hpp"

namespace ahcc {

namespace {
cv::Mat ellipse(int size) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size)); }

struct Span {
    int lo, hi;  // inclusive; lo > hi means empty
};

// The one span of non-zero pixels of each row, or false when some row holds more than one span.
bool row_spans(const cv::Mat& m, std::vector<Span>& spans) {
    spans.assign(static_cast<size_t>(m.rows), Span{1, 0});
    for (int y = 0; y < m.rows; ++y) {
        const uint8_t* p = m.ptr<uint8_t>(y);
        int lo = 0;
        while (lo < m.cols && !p[lo]) ++lo;
        if (lo == m.cols) continue;
        int hi = m.cols - 1;
        while (!p[hi]) --hi;
        if (std::memchr(p + lo, 0, static_cast<size_t>(hi - lo + 1))) return false;  // a gap: two spans
        spans[static_cast<size_t>(y)] = Span{lo, hi};
    }
    return true;
}

// cv::dilate(img, img, kernel) (anchor at the centre, default border: outside pixels never dilate)
// for an image whose rows are single spans (a filled convex polygon) and a kernel whose rows are
// single spans (an ellipse): output row y is the union over kernel rows i of the span of source row
// y + i - ay widened by that kernel row. The union is merged exactly (it need not be one span).
// Falls back to cv::dilate when either is not row-convex. Cost O(rows * kernel rows) instead of
// O(pixels * kernel rows).
void dilate_row_convex(cv::Mat& img, const cv::Mat& kernel) {
    std::vector<Span> src, ker;
    if (!row_spans(img, src) || !row_spans(kernel, ker)) {
        cv::dilate(img, img, kernel);
        return;
    }
    const int ay = kernel.rows / 2, ax = kernel.cols / 2;
    std::vector<Span> parts;
    for (int y = 0; y < img.rows; ++y) {
        parts.clear();
        for (int i = 0; i < kernel.rows; ++i) {
            const int sy = y + i - ay;
            const Span k = ker[static_cast<size_t>(i)];
            if (sy < 0 || sy >= img.rows || k.lo > k.hi) continue;
            const Span s = src[static_cast<size_t>(sy)];
            if (s.lo > s.hi) continue;
            const int lo = std::max(s.lo - k.hi + ax, 0), hi = std::min(s.hi - k.lo + ax, img.cols - 1);
            if (lo <= hi) parts.push_back(Span{lo, hi});
        }
        uint8_t* row = img.ptr<uint8_t>(y);
        std::fill(row, row + img.cols, uint8_t{0});
        std::sort(parts.begin(), parts.end(), [](const Span& a, const Span& b) { return a.lo < b.lo; });
        for (const Span& s : parts) std::fill(row + s.lo, row + s.hi + 1, uint8_t{255});
    }
}
}  // namespace

bool field_hull(const cv::Mat& green, cv::Mat& out, const FieldMaskParams& p) {
    if (green.type() != CV_8UC1) throw std::invalid_argument("green must be a uint8 (H, W) mask");
    if (green.empty()) throw std::invalid_argument("green must not be empty");
    if (p.open_size < 0 || p.close_size < 0 || p.min_area < 0 || p.margin < 0 || !(p.keep_fraction >= 0.0 && p.keep_fraction <= 1.0))
        throw std::invalid_argument("field mask parameters out of range");
    // cleanup on the packed mask (bit = green != 0): open, then close, as open_binary / close_binary
    BitMask bits;
    pack_mask(green, bits);
    const auto cleanup = [&bits](int size, bool dilate_first) {
        if (size <= 1) return;
        const cv::Mat k = ellipse(size);
        for (bool dilate : {dilate_first, !dilate_first})
            if (!morph_bits(bits, bits, k, dilate)) throw std::logic_error("field_hull: an ellipse kernel is not row-convex");
    };
    cleanup(p.open_size, false);
    cleanup(p.close_size, true);

    std::vector<Run> runs;
    std::vector<Component> comps;
    run_labels(bits, runs, comps);
    int64_t largest = 0;
    for (const Component& c : comps) largest = std::max(largest, c.area);
    // keep: area >= max(min_area, keep_fraction * largest); compared in double, as the reference does
    const double limit = std::max(static_cast<double>(p.min_area), p.keep_fraction * static_cast<double>(largest));
    out.create(green.size(), CV_8UC1);
    out.setTo(0);
    // The hull of the kept regions' outer contours is the hull of all their pixels, which is the hull
    // of each row's leftmost and rightmost kept pixel (contour points are kept pixels; the extremes
    // of a row lie on an outer contour or inside the hull of one).
    std::vector<Span> extreme(static_cast<size_t>(bits.rows), Span{INT_MAX, -1});
    bool any = false;
    for (const Run& r : runs) {
        if (static_cast<double>(comps[static_cast<size_t>(r.label)].area) < limit) continue;
        Span& e = extreme[static_cast<size_t>(r.y)];
        e.lo = std::min(e.lo, r.x0), e.hi = std::max(e.hi, r.x1);
        any = true;
    }
    if (!any) return false;
    std::vector<cv::Point> pts;
    for (int y = 0; y < bits.rows; ++y) {
        const Span e = extreme[static_cast<size_t>(y)];
        if (e.hi < 0) continue;
        pts.emplace_back(e.lo, y);
        if (e.hi != e.lo) pts.emplace_back(e.hi, y);
    }
    std::vector<cv::Point> hull;
    cv::convexHull(pts, hull);
    cv::fillConvexPoly(out, hull, cv::Scalar(255));
    if (p.margin > 0) dilate_row_convex(out, ellipse(2 * p.margin + 1));
    return true;
}

int turf_hue(const cv::Mat& bgr) {
    if (bgr.type() != CV_8UC3 || bgr.empty()) throw std::invalid_argument("turf_hue: frame must be a non-empty CV_8UC3 image");
    long long count[180] = {};
    long long n = 0;
    for (int y = bgr.rows / 2; y < bgr.rows; y += 4) {
        const uint8_t* row = bgr.ptr<uint8_t>(y);
        for (int x = 0; x < bgr.cols; x += 4) {
            const int b = row[3 * x], g = row[3 * x + 1], r = row[3 * x + 2];
            const int v = std::max({b, g, r});
            const int d = v - std::min({b, g, r});
            if (!(v > 40 && d * 255 > 60 * v)) continue;
            // NumPy's arithmetic (detector.turf_hue): int products, a float64 quotient, half-to-even rounding
            double h;
            if (v == r)
                h = static_cast<double>(60 * (g - b)) / static_cast<double>(d);
            else if (v == g)
                h = 120.0 + static_cast<double>(60 * (b - r)) / static_cast<double>(d);
            else
                h = 240.0 + static_cast<double>(60 * (r - g)) / static_cast<double>(d);
            if (h < 0) h += 360.0;
            ++count[static_cast<int>(std::nearbyint(h / 2.0)) % 180];
            ++n;
        }
    }
    if (n < 100) return -1;
    // the element at index n / 2 of the sorted hues (NumPy's np.sort(h)[len(h) // 2])
    long long seen = 0;
    for (int h = 0; h < 180; ++h)
        if ((seen += count[h]) > n / 2) return h;
    return 179;  // not reached: the counts add up to n
}

}  // namespace ahcc
