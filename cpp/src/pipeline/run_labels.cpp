// run_labels: runs found with word-at-a-time scans, joined by union-find with the runs of the row above.
// Invariants: runs of one row are sorted by x0 and separated by at least one zero pixel; a run's
// parent index is never larger than its own, so a root is its component's first run.
#include "ahcc/pipeline/run_labels.hpp"

#include "ahcc/pipeline/morphology.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace ahcc {
namespace {

constexpr uint64_t kOnes = 0x0101010101010101ULL, kHigh = 0x8080808080808080ULL;

inline uint64_t load8(const uint8_t* p) {
    uint64_t v;
    std::memcpy(&v, p, 8);
    return v;
}

inline bool has_zero_byte(uint64_t v) { return ((v - kOnes) & ~v & kHigh) != 0; }

int find(std::vector<int>& parent, int i) {
    while (parent[static_cast<size_t>(i)] != i) {
        parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
        i = parent[static_cast<size_t>(i)];
    }
    return i;
}

void unite(std::vector<int>& parent, int a, int b) {
    a = find(parent, a), b = find(parent, b);
    if (a < b)
        parent[static_cast<size_t>(b)] = a;
    else if (b < a)
        parent[static_cast<size_t>(a)] = b;
}

// The labelling over the runs that `next_run(y, x, x0, x1)` finds: from column x of row y, the next
// run [x0, x1] (advancing x past it), or false at the row's end.
template <class NextRun>
void label_runs(int rows, NextRun next_run, std::vector<Run>& runs, std::vector<Component>& components) {
    runs.clear();
    components.clear();
    std::vector<int> parent;
    size_t prev_begin = 0, prev_end = 0;  // the runs of the row above
    for (int y = 0; y < rows; ++y) {
        const size_t row_begin = runs.size();
        size_t j = prev_begin;
        int x = 0, x0 = 0, x1 = 0;
        while (next_run(y, x, x0, x1)) {
            const int id = static_cast<int>(runs.size());
            runs.push_back(Run{y, x0, x1, id});
            parent.push_back(id);
            // 8-connected to a run above when their columns, widened by one, overlap
            while (j < prev_end && runs[j].x1 < x0 - 1) ++j;
            for (size_t k = j; k < prev_end && runs[k].x0 <= x1 + 1; ++k) unite(parent, id, static_cast<int>(k));
        }
        prev_begin = row_begin, prev_end = runs.size();
    }
    std::vector<int> label(runs.size(), -1);
    for (size_t i = 0; i < runs.size(); ++i) {
        const int root = find(parent, static_cast<int>(i));
        if (label[static_cast<size_t>(root)] < 0) {
            label[static_cast<size_t>(root)] = static_cast<int>(components.size());
            components.push_back(Component{0, runs[i].x0, runs[i].y, runs[i].x1, runs[i].y});
        }
        Run& r = runs[i];
        r.label = label[static_cast<size_t>(root)];
        Component& c = components[static_cast<size_t>(r.label)];
        c.area += r.x1 - r.x0 + 1;
        c.x0 = std::min(c.x0, r.x0), c.x1 = std::max(c.x1, r.x1);
        c.y0 = std::min(c.y0, r.y), c.y1 = std::max(c.y1, r.y);
    }
}

}  // namespace

void run_labels(const cv::Mat& mask, std::vector<Run>& runs, std::vector<Component>& components) {
    if (mask.type() != CV_8UC1) throw std::invalid_argument("mask must be a uint8 (H, W) image");
    const int W = mask.cols;
    label_runs(mask.rows, [&mask, W](int y, int& x, int& x0, int& x1) {
        const uint8_t* p = mask.ptr<uint8_t>(y);
        while (x + 8 <= W && load8(p + x) == 0) x += 8;
        while (x < W && !p[x]) ++x;
        if (x == W) return false;
        x0 = x;
        while (x + 8 <= W && !has_zero_byte(load8(p + x))) x += 8;
        while (x < W && p[x]) ++x;
        x1 = x - 1;
        return true;
    }, runs, components);
}

void run_labels(const BitMask& mask, std::vector<Run>& runs, std::vector<Component>& components) {
    const int W = mask.cols;
    // bit i of word w is column 64 w + i; bits past W are ignored
    label_runs(mask.rows, [&mask, W](int y, int& x, int& x0, int& x1) {
        const uint64_t* row = mask.row(y);
        const auto word = [row, W](int xx) {  // the bits of columns xx, xx + 1, ... of word xx / 64, as bit 0 up
            const uint64_t w = row[xx >> 6] >> (xx & 63);
            const int left = W - xx;  // columns from xx to the row's end
            return left >= 64 ? w : w & ((uint64_t{1} << left) - 1);
        };
        while (x < W) {  // skip zeros
            const uint64_t w = word(x);
            if (w) {
                x += __builtin_ctzll(w);
                break;
            }
            x = (x | 63) + 1;
        }
        if (x >= W) {
            x = W;
            return false;
        }
        x0 = x;
        while (x < W) {  // skip ones
            const uint64_t w = ~word(x);
            const int room = std::min(64 - (x & 63), W - x);  // columns of this word from x on
            const int ones = w ? __builtin_ctzll(w) : 64;
            if (ones < room) {
                x += ones;
                break;
            }
            x += room;
        }
        x1 = x - 1;
        return true;
    }, runs, components);
}

}  // namespace ahcc
