#include "ahcc/group_rectangles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace ahcc {
namespace {

bool similar(const cv::Rect& a, const cv::Rect& b, double eps) {
    const double delta = eps * (std::min(a.width, b.width) + std::min(a.height, b.height)) * 0.5;
    return std::abs(a.x - b.x) <= delta && std::abs(a.y - b.y) <= delta &&
           std::abs(a.x + a.width - b.x - b.width) <= delta && std::abs(a.y + a.height - b.y - b.height) <= delta;
}

int round_half_even(float v) { return static_cast<int>(std::lrint(v)); }

// Union-find over the similarity relation. Labels are numbered by the first member of each class
// in input order; which root survives a union does not change the classes.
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
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = i + 1; j < n; ++j) {
            if (!similar(rects[i], rects[j], eps)) continue;
            const int a = find(static_cast<int>(i)), b = find(static_cast<int>(j));
            if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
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
    std::vector<cv::Rect> sums(nc, cv::Rect(0, 0, 0, 0));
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
            const int dx = static_cast<int>(std::lrint(r2.width * eps));  // saturate_cast<int>(double)
            const int dy = static_cast<int>(std::lrint(r2.height * eps));
            inside = r1.x >= r2.x - dx && r1.y >= r2.y - dy && r1.x + r1.width <= r2.x + r2.width + dx &&
                     r1.y + r1.height <= r2.y + r2.height + dy && (n2 > std::max(3, n1) || n1 < 3);
        }
        if (!inside) out.push_back(r1);
    }
    rects.swap(out);
}

}  // namespace ahcc
