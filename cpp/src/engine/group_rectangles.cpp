#include "ahcc/engine/group_rectangles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

namespace ahcc {
namespace {

// Sums and differences of coordinates are taken in 64 bits (and sizes summed as doubles): any int32
// rectangle is accepted, and for those whose sums fit in 32 bits (every window) the results are
// OpenCV's, whose int arithmetic overflows beyond them.
using Wide = long long;

// OpenCV's delta: eps * (min w + min h) / 2.
double similarity_delta(const cv::Rect& a, const cv::Rect& b, double eps) {
    return eps * (static_cast<double>(std::min(a.width, b.width)) + std::min(a.height, b.height)) * 0.5;
}

// OpenCV's SimilarRects: every edge within delta of the other's.
bool similar(const cv::Rect& a, const cv::Rect& b, double eps) {
    const double delta = similarity_delta(a, b, eps);
    const auto off = [](Wide u, Wide v) { return static_cast<double>(std::llabs(u - v)); };
    return off(a.x, b.x) <= delta && off(a.y, b.y) <= delta && off(Wide{a.x} + a.width, Wide{b.x} + b.width) <= delta &&
           off(Wide{a.y} + a.height, Wide{b.y} + b.height) <= delta;
}

// cvRound of a float, saturated to int32 (OpenCV's turns a value past it, a coordinate within 64 of
// 2^31 that float rounds up, into INT_MIN)
int round_half_even(float v) {
    return static_cast<int>(std::clamp<long long>(std::llrint(v), std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

// Union-find over the similarity relation. Labels are numbered by the first member of each class
// in input order; which root survives a union, and the order in which similar pairs are found, do not
// change the classes (the transitive closure), so the pairs may be searched in any order.
//
// Pair search: similar rectangles a, b satisfy |a.w - b.w| <= 2 delta and |a.h - b.h| <= 2 delta, where
// delta = eps * (min(a.w, b.w) + min(a.h, b.h)) / 2 depends only on the two sizes. So the rectangles are
// grouped by size (w, h); for each pair of size groups that can hold similar rectangles, each member of
// the first is compared only with the members of the second whose (x, y) lie within delta: the second's
// members are sorted by (x, y), each run of equal x in [x - delta, x + delta] is entered by binary search
// on y. Cascade windows (one lattice per pyramid level, a few compatible levels) then cost about
// O(n log n) instead of O(n^2).
int partition(const std::vector<cv::Rect>& rects, double eps, std::vector<int>& labels) {
    const size_t n = rects.size();
    std::vector<int> parent(n);
    for (size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);
    auto find = [&](int i) {
        int r = i;
        while (parent[static_cast<size_t>(r)] != r) r = parent[static_cast<size_t>(r)];
        while (parent[static_cast<size_t>(i)] != r) {
            const int next = parent[static_cast<size_t>(i)];
            parent[static_cast<size_t>(i)] = r;
            i = next;
        }
        return r;
    };
    auto rect = [&](int i) -> const cv::Rect& { return rects[static_cast<size_t>(i)]; };
    std::vector<int> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const cv::Rect &p = rect(a), &q = rect(b);
        if (p.width != q.width) return p.width < q.width;
        if (p.height != q.height) return p.height < q.height;
        if (p.x != q.x) return p.x < q.x;
        return p.y < q.y;
    });
    // Size groups: [start[g], start[g + 1]) of `order`, ascending (w, h).
    std::vector<size_t> start;
    for (size_t k = 0; k < n; ++k)
        if (k == 0 || rect(order[k]).width != rect(order[k - 1]).width || rect(order[k]).height != rect(order[k - 1]).height)
            start.push_back(k);
    start.push_back(n);
    const size_t groups = start.size() - 1;
    using It = std::vector<int>::const_iterator;
    for (size_t ga = 0; ga < groups; ++ga) {
        const cv::Rect& sa = rect(order[start[ga]]);
        // Compatible groups gb >= ga have w_b - w_a <= 2 delta <= eps * (w_a + h_a).
        const double w_reach = eps * (static_cast<double>(sa.width) + static_cast<double>(sa.height));
        for (size_t gb = ga; gb < groups; ++gb) {
            const cv::Rect& sb = rect(order[start[gb]]);
            if (static_cast<double>(sb.width) - static_cast<double>(sa.width) > w_reach) break;
            const double delta = similarity_delta(sa, sb, eps);
            if (!(delta >= 0.0) || std::abs(static_cast<double>(sa.width) - sb.width) > 2.0 * delta ||
                std::abs(static_cast<double>(sa.height) - sb.height) > 2.0 * delta)
                continue;
            const It b_begin = order.begin() + static_cast<std::ptrdiff_t>(start[gb]);
            const It b_end = order.begin() + static_cast<std::ptrdiff_t>(start[gb + 1]);
            for (size_t ka = start[ga]; ka < start[ga + 1]; ++ka) {
                const int i = order[ka];
                const cv::Rect& a = rect(i);
                const double x_lo = a.x - delta, x_hi = a.x + delta, y_lo = a.y - delta, y_hi = a.y + delta;
                It run = std::lower_bound(b_begin, b_end, x_lo, [&](int j, double x) { return rect(j).x < x; });
                while (run != b_end && rect(*run).x <= x_hi) {
                    const int run_x = rect(*run).x;
                    const It run_end = std::upper_bound(run, b_end, run_x, [&](int x, int j) { return x < rect(j).x; });
                    It it = std::lower_bound(run, run_end, y_lo, [&](int j, double y) { return rect(j).y < y; });
                    for (; it != run_end && rect(*it).y <= y_hi; ++it) {
                        const int j = *it;
                        if (j == i || !similar(a, rect(j), eps)) continue;
                        const int ra = find(i), rb = find(j);
                        if (ra != rb) parent[static_cast<size_t>(std::max(ra, rb))] = std::min(ra, rb);
                    }
                    run = run_end;
                }
            }
        }
    }
    labels.assign(n, -1);
    std::vector<int> class_of_root(n, -1);
    int nclasses = 0;
    for (size_t i = 0; i < n; ++i) {
        const size_t r = static_cast<size_t>(find(static_cast<int>(i)));
        if (class_of_root[r] < 0) class_of_root[r] = nclasses++;
        labels[i] = class_of_root[r];
    }
    return nclasses;
}

}  // namespace

void group_rectangles(std::vector<cv::Rect>& rects, int min_neighbors, double eps) {
    if (min_neighbors <= 0 || rects.empty()) return;
    std::vector<int> labels;
    const int nclasses = partition(rects, eps, labels);
    const size_t nc = static_cast<size_t>(nclasses);
    struct Sum {
        Wide x = 0, y = 0, width = 0, height = 0;
    };
    std::vector<Sum> sums(nc);
    std::vector<int> counts(nc, 0);
    for (size_t i = 0; i < rects.size(); ++i) {
        const size_t c = static_cast<size_t>(labels[i]);
        sums[c].x += rects[i].x;
        sums[c].y += rects[i].y;
        sums[c].width += rects[i].width;
        sums[c].height += rects[i].height;
        counts[c]++;
    }
    std::vector<cv::Rect> avg(nc);
    for (size_t c = 0; c < nc; ++c) {
        const float s = 1.f / static_cast<float>(counts[c]);
        avg[c] = cv::Rect(round_half_even(static_cast<float>(sums[c].x) * s), round_half_even(static_cast<float>(sums[c].y) * s),
                          round_half_even(static_cast<float>(sums[c].width) * s),
                          round_half_even(static_cast<float>(sums[c].height) * s));
    }
    std::vector<cv::Rect> out;
    for (size_t i = 0; i < nc; ++i) {
        const int n1 = counts[i];
        if (n1 <= min_neighbors) continue;
        const cv::Rect r1 = avg[i];
        bool inside = false;
        for (size_t j = 0; j < nc && !inside; ++j) {
            const int n2 = counts[j];
            if (j == i || n2 <= min_neighbors) continue;
            const cv::Rect r2 = avg[j];
            // cvRound(w * eps), bounded so that it stays a 64-bit number for any eps
            const auto grow = [eps](int w) { return std::llrint(std::clamp(w * eps, -4e18, 4e18)); };
            const Wide dx = grow(r2.width), dy = grow(r2.height);
            inside = r1.x >= r2.x - dx && r1.y >= r2.y - dy && Wide{r1.x} + r1.width <= Wide{r2.x} + r2.width + dx &&
                     Wide{r1.y} + r1.height <= Wide{r2.y} + r2.height + dy && (n2 > std::max(3, n1) || n1 < 3);
        }
        if (!inside) out.push_back(r1);
    }
    rects.swap(out);
}

std::vector<cv::Rect> group_greedy(const std::vector<cv::Rect>& rects, int min_neighbors, double eps, std::vector<int>& counts) {
    const size_t n = rects.size();
    // neighbour lists: rectangles sorted by width; a similar one's width differs by at most 2 delta,
    // and delta <= eps * (w + h) / 2 of either, so only a window of widths is looked at
    std::vector<size_t> by_w(n);
    for (size_t i = 0; i < n; ++i) by_w[i] = i;
    std::sort(by_w.begin(), by_w.end(), [&](size_t a, size_t b) { return rects[a].width < rects[b].width; });
    std::vector<int> widths(n);
    for (size_t k = 0; k < n; ++k) widths[k] = rects[by_w[k]].width;
    std::vector<std::vector<int>> nb(n);
    for (size_t i = 0; i < n; ++i) {
        const cv::Rect& a = rects[i];
        const double reach = eps * (static_cast<double>(a.width) + a.height) + 1.0;
        const double w_lo = std::floor(a.width - reach), w_hi = std::ceil(a.width + reach);
        const auto lo = std::lower_bound(widths.begin(), widths.end(), w_lo, [](int w, double v) { return w < v; });
        const auto hi = std::upper_bound(widths.begin(), widths.end(), w_hi, [](double v, int w) { return v < w; });
        for (auto it = lo; it != hi; ++it) {
            const size_t j = by_w[static_cast<size_t>(it - widths.begin())];
            if (similar(a, rects[j], eps)) nb[i].push_back(static_cast<int>(j));
        }
        std::sort(nb[i].begin(), nb[i].end());
    }
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return nb[a].size() > nb[b].size(); });
    std::vector<uint8_t> used(n, 0);
    std::vector<cv::Rect> out;
    counts.clear();
    for (size_t i : order) {
        if (used[i]) continue;
        int m = 0;
        double sx = 0, sy = 0, sw = 0, sh = 0;
        for (int j : nb[i])
            if (!used[static_cast<size_t>(j)]) {
                const cv::Rect& r = rects[static_cast<size_t>(j)];
                sx += r.x, sy += r.y, sw += r.width, sh += r.height;
                ++m;
            }
        if (m <= min_neighbors) continue;
        for (int j : nb[i]) used[static_cast<size_t>(j)] = 1;
        out.emplace_back(static_cast<int>(std::lrint(sx / m)), static_cast<int>(std::lrint(sy / m)), static_cast<int>(std::lrint(sw / m)),
                         static_cast<int>(std::lrint(sh / m)));
        counts.push_back(m);
    }
    return out;
}

}  // namespace ahcc
