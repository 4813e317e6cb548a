#include "ahcc/pipeline/hough.hpp"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>


namespace ahcc {
namespace {

// cvRound: round half to even under the default rounding mode, as OpenCV's x86-64 builds do.
inline int round_even(float v) { return static_cast<int>(std::lrint(v)); }
inline int round_even(double v) { return static_cast<int>(std::lrint(v)); }

constexpr int kBinsPerDr = 10;

struct RadiusRange {
    int min_r, max_r;
    bool centres_only;
};

RadiusRange radius_conventions(int min_radius, int max_radius, int rows, int cols) {
    RadiusRange rr{std::max(0, min_radius), max_radius, max_radius < 0};
    if (rr.max_r <= 0)
        rr.max_r = std::max(rows, cols);
    else if (rr.max_r <= rr.min_r)
        rr.max_r = rr.min_r + 2;
    return rr;
}

// An edge point with a non-zero gradient. Points are in raster order, so each row's run is sorted by x.
struct EdgePoints {
    std::vector<int> xs;
    std::vector<int> row_begin;  // rows + 1 entries
};

struct Candidate {
    float x, y, r;
    int support;
};

// OpenCV's cmpAccum: more support first, then larger r, smaller x, smaller y.
bool stronger(const Candidate& a, const Candidate& b) {
    if (a.support != b.support) return a.support > b.support;
    if (a.r != b.r) return a.r > b.r;
    if (a.x != b.x) return a.x < b.x;
    return a.y < b.y;
}

bool far_from_all(const std::vector<cv::Vec3f>& kept, float x, float y, float min_dist2) {
    for (const cv::Vec3f& c : kept) {
        const float ddx = x - c[0], ddy = y - c[1];
        if (ddx * ddx + ddy * ddy < min_dist2) return false;
    }
    return true;
}

// The largest r with 0 <= v0 + r * s < limit, given that the start v0 lies in [0, limit) (INT_MAX
// when s == 0: the coordinate never leaves).
inline int last_inside(int v0, int s, int limit) {
    if (s > 0) return static_cast<int>((static_cast<int64_t>(limit) - 1 - v0) / s);
    if (s < 0) return static_cast<int>(static_cast<int64_t>(v0) / -static_cast<int64_t>(s));
    return INT_MAX;
}

// Votes along both gradient directions of every edge pixel into `accum` ((arows+2) x astep,
// astep = acols+2; only [0, arows) x [0, acols) receives votes, as in OpenCV). Fixed point with
// 10 fractional bits; a ray stops at the first cell outside. Invariant: |x1| stays below 2^31
// because sides and radii are at most hough_max_extent (2^15) and |sx| <= 1024.
void vote(const cv::Mat& edges, const cv::Mat& dx, const cv::Mat& dy, float idp, int min_r, int max_r, int acols,
          int arows, int astep, int32_t* accum, EdgePoints& pts) {
    pts.xs.clear();
    pts.row_begin.assign(static_cast<size_t>(edges.rows) + 1, 0);
    for (int y = 0; y < edges.rows; ++y) {
        pts.row_begin[static_cast<size_t>(y)] = static_cast<int>(pts.xs.size());
        const uint8_t* e = edges.ptr<uint8_t>(y);
        const int16_t* gx = dx.ptr<int16_t>(y);
        const int16_t* gy = dy.ptr<int16_t>(y);
        for (int x = 0; x < edges.cols; ++x) {
            if (!e[x]) continue;
            const float vx = gx[x], vy = gy[x];
            if (vx == 0 && vy == 0) continue;
            const float mag = std::sqrt(vx * vx + vy * vy);
            if (mag < 1.0f) continue;
            pts.xs.push_back(x);
            int sx = round_even((vx * idp) * 1024 / mag);
            int sy = round_even((vy * idp) * 1024 / mag);
            const int x0 = round_even((static_cast<float>(x) * idp) * 1024);
            const int y0 = round_even((static_cast<float>(y) * idp) * 1024);
            for (int k = 0; k < 2; ++k) {
                // The ray is inside while 0 <= x1 < acols * 1024 and 0 <= y1 < arows * 1024; it starts
                // inside at r = 0 and x1, y1 are monotone in r, so the cells it votes for before the
                // first one outside are the radii [min_r, r_end] (none when r_end < min_r).
                const int r_end = std::min({max_r, last_inside(x0, sx, acols * 1024), last_inside(y0, sy, arows * 1024)});
                int x1 = x0 + min_r * sx, y1 = y0 + min_r * sy;
                for (int r = min_r; r <= r_end; x1 += sx, y1 += sy, ++r) ++accum[(y1 >> 10) * astep + (x1 >> 10)];
                sx = -sx;
                sy = -sy;
            }
        }
    }
    pts.row_begin[static_cast<size_t>(edges.rows)] = static_cast<int>(pts.xs.size());
}

// Cells above the threshold that beat their left and upper neighbours and tie-or-beat the right
// and lower ones, over rows and columns 1 .. n-2 of the padded accumulator; strongest first,
// ties by cell index.
std::vector<int> find_centres(const int32_t* accum, int rows, int cols, int threshold) {
    std::vector<int> centres;
    for (int y = 1; y < rows - 1; ++y) {
        const int32_t* a = accum + y * cols;
        for (int x = 1; x < cols - 1; ++x) {
            const int32_t v = a[x];
            if (v > threshold && v > a[x - 1] && v >= a[x + 1] && v > a[x - cols] && v >= a[x + cols])
                centres.push_back(y * cols + x);
        }
    }
    std::sort(centres.begin(), centres.end(), [accum](int l, int r) {
        return accum[l] > accum[r] || (accum[l] == accum[r] && l < r);
    });
    return centres;
}

// OpenCV's radius choice for one centre: histogram of the edge distances in [min_r, max_r]
// (kBinsPerDr bins per dp), windows of kBinsPerDr bins taken from the top, each window starting
// at the highest non-empty bin left after the previous window and the bin below it; a window's
// radius wins when its support per radius is at least the best so far.
Candidate estimate_radius(const EdgePoints& pts, int rows, int cols, float cx, float cy, float dr, int min_r, int max_r,
                          int nbins, std::vector<int>& bins, const std::vector<int>* lut, std::vector<int>& tri) {
    // Invariant: `bins` (nbins + 1 entries, the last one a dump for the LUT path) is all zero on entry
    // and on return; only [b_lo, b_hi] and the dump are touched.
    int b_lo = nbins, b_hi = -1;
    const float min_r2 = static_cast<float>(min_r) * static_cast<float>(min_r);
    const float max_r2 = static_cast<float>(max_r) * static_cast<float>(max_r);
    const float fmin_r = static_cast<float>(min_r);
    // A box that holds every point closer than max_r + 1 (the rest fail the r2 test anyway), so the
    // result is OpenCV's filter over all edge points.
    const int cxi = static_cast<int>(cx), cyi = static_cast<int>(cy);
    const int x_lo = std::max(cxi - max_r - 2, 0), x_hi = std::min(cxi + max_r + 3, cols);
    const int y_lo = std::max(cyi - max_r - 2, 0), y_hi = std::min(cyi + max_r + 3, rows);
    int count = 0;
    if (lut) {
        // dp == 1: centres sit at (xc + 0.5, yc + 0.5), so 4 d^2 = (2a+1)^2 + (2b+1)^2 exactly in
        // float (sides <= 1400) and the bin depends only on key = a(a+1)/2 + b(b+1)/2. The LUT holds
        // every key of the box and maps those outside [min_r^2, max_r^2] to the dump bin nbins, so
        // the loop has no branch.
        const int xc = cxi, yc = cyi;
        for (int x = x_lo; x < x_hi; ++x) {
            const int aa = x <= xc ? xc - x : x - xc - 1;
            tri[static_cast<size_t>(x)] = aa * (aa + 1) / 2;
        }
        const int* tx = tri.data();
        const int* lt = lut->data();
        int* bn = bins.data();
        int visited = 0;
        for (int y = y_lo; y < y_hi; ++y) {
            const int* b = pts.xs.data() + pts.row_begin[static_cast<size_t>(y)];
            const int* e = pts.xs.data() + pts.row_begin[static_cast<size_t>(y) + 1];
            if (b == e) continue;
            // the box often spans whole rows (a patch is narrower than the largest circle)
            const int* p = x_lo == 0 ? b : std::lower_bound(b, e, x_lo);
            const int* q = x_hi == cols ? e : std::lower_bound(p, e, x_hi);
            const int bb = y <= yc ? yc - y : y - yc - 1;
            const int ky = bb * (bb + 1) / 2;
            visited += static_cast<int>(q - p);
            for (; p < q; ++p) ++bn[lt[ky + tx[*p]]];
        }
        count = visited - bn[nbins];
        bn[nbins] = 0;
        if (count) {
            b_lo = 0;
            b_hi = nbins - 1;
            while (!bn[b_hi]) --b_hi;
        }
    }
    for (int y = lut ? y_hi : y_lo; y < y_hi; ++y) {
        const int* b = pts.xs.data() + pts.row_begin[static_cast<size_t>(y)];
        const int* e = pts.xs.data() + pts.row_begin[static_cast<size_t>(y) + 1];
        if (b == e) continue;
        const float ddy = cy - static_cast<float>(y);
        const float dy2 = ddy * ddy;
        for (const int* p = x_lo == 0 ? b : std::lower_bound(b, e, x_lo); p != e && *p < x_hi; ++p) {
            const float ddx = cx - static_cast<float>(*p);
            const float r2 = ddx * ddx + dy2;
            if (min_r2 <= r2 && r2 <= max_r2) {
                const float d = std::sqrt(r2);
                const int bin = std::max(0, std::min(nbins - 1, round_even((d - fmin_r) / dr * kBinsPerDr)));
                ++bins[static_cast<size_t>(bin)];
                ++count;
                b_lo = std::min(b_lo, bin);
                b_hi = std::max(b_hi, bin);
            }
        }
    }
    int max_count = 0;
    float r_best = 0;
    if (count) {
        // bins above b_hi are empty: starting there is starting at nbins - 1
        for (int j = b_hi; j > 0; j--) {
            if (!bins[static_cast<size_t>(j)]) continue;
            const int upbin = j;
            int cur = 0;
            for (; j > upbin - kBinsPerDr && j >= 0; j--) cur += bins[static_cast<size_t>(j)];
            const float r_cur = static_cast<float>(upbin + j) / 2.f / kBinsPerDr * dr + fmin_r;
            if (static_cast<float>(cur) * r_best >= static_cast<float>(max_count) * r_cur ||
                (r_best < FLT_EPSILON && cur >= max_count)) {
                r_best = r_cur;
                max_count = cur;
            }
        }
    }
    if (count) std::fill(bins.begin() + b_lo, bins.begin() + b_hi + 1, 0);
    return Candidate{cx, cy, r_best, max_count};
}

void check_gray(const cv::Mat& gray, const char* who) {
    if (gray.type() != CV_8UC1) throw std::invalid_argument(std::string(who) + ": gray must be CV_8UC1");
    if (gray.empty()) throw std::invalid_argument(std::string(who) + ": gray is empty");
}

}  // namespace

void hough_edges(const cv::Mat& gray, int canny_threshold, cv::Mat& edges, cv::Mat& dx, cv::Mat& dy) {
    canny_edges(gray, std::max(1, canny_threshold / 2), canny_threshold, edges, dx, dy);
}

void canny_edges(const cv::Mat& gray, int low, int high, cv::Mat& edges, cv::Mat& dx, cv::Mat& dy) {
    check_gray(gray, "canny_edges");
    const int H = gray.rows, W = gray.cols;
    dx.create(H, W, CV_16SC1);
    dy.create(H, W, CV_16SC1);
    edges.create(H, W, CV_8UC1);
    // Sobel 3x3 with replicated border (exact integers, as cv::Sobel(CV_16S, ksize 3)).
    for (int y = 0; y < H; ++y) {
        const uint8_t* u = gray.ptr<uint8_t>(std::max(y - 1, 0));
        const uint8_t* c = gray.ptr<uint8_t>(y);
        const uint8_t* d = gray.ptr<uint8_t>(std::min(y + 1, H - 1));
        int16_t* ox = dx.ptr<int16_t>(y);
        int16_t* oy = dy.ptr<int16_t>(y);
        const auto at = [&](int x, int l, int r) {
            ox[x] = static_cast<int16_t>((u[r] - u[l]) + 2 * (c[r] - c[l]) + (d[r] - d[l]));
            oy[x] = static_cast<int16_t>((d[l] + 2 * d[x] + d[r]) - (u[l] + 2 * u[x] + u[r]));
        };
        at(0, 0, std::min(1, W - 1));
        for (int x = 1; x < W - 1; ++x) at(x, x - 1, x + 1);  // the interior, free of border tests
        if (W > 1) at(W - 1, W - 2, W - 1);
    }
    // Canny with the L1 magnitude |dx| + |dy| (0 outside the image), OpenCV's fixed-point
    // direction sectors (tan 22.5 deg = 13573 / 2^15) and 8-connected hysteresis: an edge is a
    // non-maximum-suppressed pixel with magnitude > low connected to one with magnitude > high.
    if (low > high) std::swap(low, high);
    const int ms = W + 2;
    std::vector<int> mag(static_cast<size_t>(ms) * static_cast<size_t>(H + 2), 0);
    for (int y = 0; y < H; ++y) {
        const int16_t* gx = dx.ptr<int16_t>(y);
        const int16_t* gy = dy.ptr<int16_t>(y);
        int* m = mag.data() + static_cast<size_t>(y + 1) * static_cast<size_t>(ms) + 1;
        for (int x = 0; x < W; ++x) m[x] = std::abs(gx[x]) + std::abs(gy[x]);
    }
    constexpr int kTg22 = 13573;
    std::vector<uint8_t> map(mag.size(), 1);  // 1: not an edge, 0: candidate, 2: edge
    std::vector<int> stack;
    for (int y = 0; y < H; ++y) {
        const int16_t* gx = dx.ptr<int16_t>(y);
        const int16_t* gy = dy.ptr<int16_t>(y);
        const size_t row = static_cast<size_t>(y + 1) * static_cast<size_t>(ms) + 1;
        const int* m = mag.data() + row;
        const int* mp = m - ms;
        const int* mn = m + ms;
        uint8_t* mp_map = map.data() + row;
        for (int x = 0; x < W; ++x) {
            const int v = m[x];
            if (v <= low) continue;
            const int xs = std::abs(gx[x]), ys = std::abs(gy[x]);
            const int tg22x = xs * kTg22, yy = ys << 15;
            bool peak;
            if (yy < tg22x) {
                peak = v > m[x - 1] && v >= m[x + 1];
            } else if (yy > tg22x + (xs << 16)) {
                peak = v > mp[x] && v >= mn[x];
            } else {
                const int sgn = (gx[x] ^ gy[x]) < 0 ? -1 : 1;
                peak = v > mp[x - sgn] && v > mn[x + sgn];
            }
            if (!peak) continue;
            if (v > high) {
                mp_map[x] = 2;
                stack.push_back(static_cast<int>(row) + x);
            } else {
                mp_map[x] = 0;
            }
        }
    }
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        const int nb[8] = {i - ms - 1, i - ms, i - ms + 1, i - 1, i + 1, i + ms - 1, i + ms, i + ms + 1};
        for (int j : nb) {
            if (map[static_cast<size_t>(j)] == 0) {
                map[static_cast<size_t>(j)] = 2;
                stack.push_back(j);
            }
        }
    }
    for (int y = 0; y < H; ++y) {
        const uint8_t* mr = map.data() + static_cast<size_t>(y + 1) * static_cast<size_t>(ms) + 1;
        uint8_t* e = edges.ptr<uint8_t>(y);
        for (int x = 0; x < W; ++x) e[x] = mr[x] == 2 ? 255 : 0;
    }
}

int hough_radius_bins(float dp, int min_radius, int max_radius, int rows, int cols) {
    const RadiusRange rr = radius_conventions(min_radius, max_radius, rows, cols);
    const float dr = std::max(dp, 1.f);
    return round_even(static_cast<float>(rr.max_r - rr.min_r) / dr * kBinsPerDr);
}

std::vector<cv::Vec3f> hough_circles(const cv::Mat& gray, double dp, double min_dist, double param1, double param2,
                                     int min_radius, int max_radius) {
    check_gray(gray, "hough_circles");
    if (gray.rows > hough_max_extent || gray.cols > hough_max_extent)
        throw std::invalid_argument("hough_circles: gray is larger than 32767 on a side");
    if (!(dp > 0) || !(min_dist > 0) || !(param1 > 0) || !(param2 > 0) || !std::isfinite(dp) ||
        !std::isfinite(min_dist) || !std::isfinite(param1) || !std::isfinite(param2))
        throw std::invalid_argument("hough_circles: dp, min_dist, param1 and param2 must be finite and positive");
    if (param1 > 1e9 || param2 > 1e9) throw std::invalid_argument("hough_circles: param1 and param2 must be <= 1e9");
    if (min_radius > hough_max_extent || max_radius > hough_max_extent)
        throw std::invalid_argument("hough_circles: radii must be <= 32767");
    const RadiusRange rr = radius_conventions(min_radius, max_radius, gray.rows, gray.cols);
    const float dr = std::max(static_cast<float>(dp), 1.f);
    const float idp = 1.f / dr;
    const int nbins = hough_radius_bins(static_cast<float>(dp), min_radius, max_radius, gray.rows, gray.cols);
    if (!rr.centres_only && nbins < 1)
        throw std::invalid_argument("hough_circles: dp is too large for the radius range (no radius bins)");
    const int canny_threshold = round_even(param1), acc_threshold = round_even(param2);

    cv::Mat edges, dx, dy;
    hough_edges(gray, canny_threshold, edges, dx, dy);

    const int acols = static_cast<int>(std::ceil(static_cast<float>(gray.cols) * idp));
    const int arows = static_cast<int>(std::ceil(static_cast<float>(gray.rows) * idp));
    const int astep = acols + 2, arows_p = arows + 2;
    std::vector<int32_t> accum(static_cast<size_t>(astep) * static_cast<size_t>(arows_p), 0);
    EdgePoints pts;
    vote(edges, dx, dy, idp, rr.min_r, rr.max_r, acols, arows, astep, accum.data(), pts);
    std::vector<cv::Vec3f> circles;
    if (pts.xs.empty()) return circles;

    const std::vector<int> centres = find_centres(accum.data(), arows_p, astep, acc_threshold);
    const float min_dist_f = static_cast<float>(min_dist);
    const float min_dist2 = min_dist_f * min_dist_f;
    if (rr.centres_only) {
        for (int c : centres) {
            const int y = c / astep, x = c - y * astep;
            const float cx = (static_cast<float>(x) + 0.5f) * dr, cy = (static_cast<float>(y) + 0.5f) * dr;
            if (far_from_all(circles, cx, cy, min_dist2)) circles.emplace_back(cx, cy, 0.f);
        }
        return circles;
    }
    std::vector<Candidate> found;
    std::vector<int> bins(static_cast<size_t>(nbins) + 1, 0), tri(static_cast<size_t>(gray.cols), 0);
    // bin of each key (see estimate_radius), nbins outside [min_r^2, max_r^2]; computed as the direct path
    // does. Keys run to kmax: a box offset is below min(max_r + 2, side). Worth building (one sqrt per
    // key) only when the direct path would take more square roots: many centres times many edge points
    // (small patches have few centres and a LUT as large as the work).
    const auto tri_of = [&](int side) {
        const size_t a = static_cast<size_t>(std::min(rr.max_r + 2, side));
        return a * (a + 1) / 2;
    };
    const size_t kmax = tri_of(gray.cols) + tri_of(gray.rows);
    const bool use_lut = dr == 1.f && std::max(gray.rows, gray.cols) <= 1400 && centres.size() * pts.xs.size() > 2 * kmax;
    std::vector<int> lut;
    if (use_lut) {
        const float min_r2 = static_cast<float>(rr.min_r) * static_cast<float>(rr.min_r);
        const float max_r2 = static_cast<float>(rr.max_r) * static_cast<float>(rr.max_r);
        lut.assign(kmax + 1, nbins);  // nbins: the dump bin
        for (size_t k = 0; k <= kmax; ++k) {
            const float r2 = static_cast<float>(8 * k + 2) * 0.25f;
            if (!(min_r2 <= r2 && r2 <= max_r2)) continue;
            const float d = std::sqrt(r2);
            lut[k] = std::max(0, std::min(nbins - 1, round_even((d - static_cast<float>(rr.min_r)) / dr * kBinsPerDr)));
        }
    }
    for (int c : centres) {
        const int y = c / astep, x = c - y * astep;
        const float cx = (static_cast<float>(x) + 0.5f) * dr, cy = (static_cast<float>(y) + 0.5f) * dr;
        const Candidate cand = estimate_radius(pts, gray.rows, gray.cols, cx, cy, dr, rr.min_r, rr.max_r, nbins, bins,
                                               use_lut ? &lut : nullptr, tri);
        if (cand.support > acc_threshold) found.push_back(cand);
    }
    std::sort(found.begin(), found.end(), stronger);
    for (const Candidate& c : found)
        if (circles.empty() || far_from_all(circles, c.x, c.y, min_dist2)) circles.emplace_back(c.x, c.y, c.r);
    return circles;
}

}  // namespace ahcc
