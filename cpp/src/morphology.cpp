// morphology: flat erosion / dilation as a minimum / maximum over the kernel, computed row-wise.
// Invariant: a destination row is the element-wise op over the kernel rows i of the horizontal op of
// source row y + i - ay over that kernel row's span; rows outside the image are skipped and columns
// outside it are the op's neutral value, which is what OpenCV's default border means for erode and dilate.
#include "ahcc/morphology.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace ahcc {
namespace {

struct Span {
    int lo, hi;  // column offsets from the anchor, inclusive; lo > hi: empty row
};

// One span per kernel row, or false (then the caller falls back to OpenCV).
bool kernel_spans(const cv::Mat& kernel, std::vector<Span>& spans) {
    if (kernel.empty() || kernel.type() != CV_8UC1) return false;
    const int ax = kernel.cols / 2;
    spans.assign(static_cast<size_t>(kernel.rows), Span{1, 0});
    bool any = false;
    for (int i = 0; i < kernel.rows; ++i) {
        const uint8_t* k = kernel.ptr<uint8_t>(i);
        int lo = 0, hi = kernel.cols - 1;
        while (lo < kernel.cols && !k[lo]) ++lo;
        if (lo == kernel.cols) continue;
        while (!k[hi]) --hi;
        for (int x = lo; x <= hi; ++x)
            if (!k[x]) return false;
        spans[static_cast<size_t>(i)] = Span{lo - ax, hi - ax};
        any = true;
    }
    return any;
}

template <bool Max>
inline uint8_t op(uint8_t a, uint8_t b) {
    return Max ? std::max(a, b) : std::min(a, b);
}

// out[x] = op over row[x + lo .. x + hi] (neutral value outside [0, width)), for every distinct span.
template <bool Max>
class RowFilter {
public:
    RowFilter(int width, int reach) : width_(width), reach_(reach), a_(static_cast<size_t>(width + 2 * reach)), b_(a_.size()) {}

    void run(const uint8_t* row, Span s, uint8_t* out) {
        const uint8_t neutral = Max ? 0 : 255;
        const int n = width_ + 2 * reach_, len = s.hi - s.lo + 1;
        uint8_t* a = a_.data();
        std::fill(a, a + reach_, neutral);
        std::copy(row, row + width_, a + reach_);
        std::fill(a + reach_ + width_, a + n, neutral);
        int p = 1;  // a[i] = op over padded[i .. i + p - 1]
        for (; 2 * p <= len; p *= 2) {
            uint8_t* __restrict b = b_.data();
            const uint8_t* __restrict a2 = a + p;
            for (int i = 0; i + p < n; ++i) b[i] = op<Max>(a[i], a2[i]);
            std::swap(a_, b_);
            a = a_.data();
        }
        const uint8_t* __restrict l = a + reach_ + s.lo;
        const uint8_t* __restrict r = a + reach_ + s.hi - p + 1;
        for (int x = 0; x < width_; ++x) out[x] = op<Max>(l[x], r[x]);
    }

private:
    int width_, reach_;
    std::vector<uint8_t> a_, b_;
};

// Planes of horizontal results larger than this go to OpenCV instead (a wide kernel on a big image).
constexpr size_t kMaxPlaneBytes = size_t{64} << 20;

template <bool Max>
bool morph(const cv::Mat& src, cv::Mat& dst, const std::vector<Span>& spans) {
    const int H = src.rows, W = src.cols, ay = static_cast<int>(spans.size()) / 2;
    int reach = 0;
    std::vector<Span> distinct;  // spans needing a horizontal pass (not the identity, not empty)
    std::vector<int> which(spans.size(), -2);  // -2 empty, -1 identity, else index into distinct
    for (size_t i = 0; i < spans.size(); ++i) {
        const Span s = spans[i];
        if (s.lo > s.hi) continue;
        reach = std::max({reach, -s.lo, s.hi});
        if (s.lo == 0 && s.hi == 0) {
            which[i] = -1;
            continue;
        }
        auto it = std::find_if(distinct.begin(), distinct.end(), [&](const Span& d) { return d.lo == s.lo && d.hi == s.hi; });
        which[i] = static_cast<int>(it - distinct.begin());
        if (it == distinct.end()) distinct.push_back(s);
    }
    if (distinct.size() * static_cast<size_t>(H) * static_cast<size_t>(W) > kMaxPlaneBytes) return false;
    // horizontal passes of every source row, one plane per distinct span
    std::unique_ptr<uint8_t[]> planes(new uint8_t[std::max<size_t>(distinct.size() * static_cast<size_t>(H) * static_cast<size_t>(W), 1)]);
    RowFilter<Max> filter(W, reach);
    for (size_t d = 0; d < distinct.size(); ++d)
        for (int y = 0; y < H; ++y)
            filter.run(src.ptr<uint8_t>(y), distinct[d], planes.get() + (d * static_cast<size_t>(H) + static_cast<size_t>(y)) * static_cast<size_t>(W));
    cv::Mat out(H, W, CV_8UC1);  // src may be dst: the source rows stay readable until the end
    for (int y = 0; y < H; ++y) {
        uint8_t* __restrict o = out.ptr<uint8_t>(y);
        bool first = true;
        for (size_t i = 0; i < spans.size(); ++i) {
            const int sy = y + static_cast<int>(i) - ay;
            if (which[i] == -2 || sy < 0 || sy >= H) continue;
            const uint8_t* __restrict r =
                which[i] == -1 ? src.ptr<uint8_t>(sy)
                               : planes.get() + (static_cast<size_t>(which[i]) * static_cast<size_t>(H) + static_cast<size_t>(sy)) * static_cast<size_t>(W);
            if (first)
                std::copy(r, r + W, o);
            else
                for (int x = 0; x < W; ++x) o[x] = op<Max>(o[x], r[x]);
            first = false;
        }
        if (first) std::fill(o, o + W, Max ? uint8_t{0} : uint8_t{255});  // no kernel row inside the image
    }
    dst = out;
    return true;
}

}  // namespace

void morph_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel, bool dilate) {
    std::vector<Span> spans;
    const bool done = src.type() == CV_8UC1 && !src.empty() && kernel_spans(kernel, spans) &&
                      (dilate ? morph<true>(src, dst, spans) : morph<false>(src, dst, spans));
    if (done) return;
    if (dilate)
        cv::dilate(src, dst, kernel);
    else
        cv::erode(src, dst, kernel);
}

void open_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel) {
    morph_binary(src, dst, kernel, false);
    morph_binary(dst, dst, kernel, true);
}

void close_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel) {
    morph_binary(src, dst, kernel, true);
    morph_binary(dst, dst, kernel, false);
}

}  // namespace ahcc
