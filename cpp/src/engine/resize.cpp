#include "ahcc/engine/resize.hpp"

#include "ahcc/engine/cpu_features.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ahcc {
#if defined(AHCC_HAVE_AVX2)
namespace detail {
int h_pass_avx2(const uint8_t* s, const ResizeAxis& ax, int x, int hi, int gather_end, uint16_t* out);
bool h_block_avx2(const uint8_t* s, const ResizeAxis& ax, int k, uint16_t* out8);
void v_pass_avx2(const uint16_t* l0, const uint16_t* l1, uint32_t c0, uint32_t c1, size_t n, uint8_t* d);
}  // namespace detail
#endif
namespace {

// Horizontal pass of one source row into 8.8 fixed point for destination columns [x0, x1).
void h_pass(const uint8_t* s, const detail::ResizeAxis& ax, int src_w, int x0, int x1, uint16_t* out) {
    const int lo = std::min(std::max(ax.lo, x0), x1), hi = std::max(std::min(ax.hi, x1), lo);
    const uint16_t first = static_cast<uint16_t>(s[0] << 8), last = static_cast<uint16_t>(s[src_w - 1] << 8);
    uint16_t* o = out - x0;
    for (int x = x0; x < lo; ++x) o[x] = first;
    const int* off = ax.offset.data();
    const uint16_t* c0 = ax.c0.data();
    const uint16_t* c1 = ax.c1.data();
    int x = lo;
#if defined(AHCC_HAVE_AVX2)
    if (simd_at_least(SimdLevel::avx2)) {
        // a region's ragged ends: the whole block of eight, keeping the part inside
        uint16_t block[8];
        const auto part = [&](int from, int to) {
            const int k = from / 8;
            if (!detail::h_block_avx2(s, ax, k, block)) return from;
            std::copy(block + (from - 8 * k), block + (to - 8 * k), o + from);
            return to;
        };
        if (x < hi && (x & 7)) x = part(x, std::min(hi, (x | 7) + 1));
        for (; x < hi && (x & 7); ++x) o[x] = static_cast<uint16_t>(s[off[x]] * c0[x] + s[off[x] + 1] * c1[x]);
        int safe = hi;  // the gathers read four bytes from the offset
        while (safe > x && off[safe - 1] + 3 >= src_w) --safe;
        x = detail::h_pass_avx2(s, ax, x, hi, safe, o);
        if (x < hi && !(x & 7) && x / 8 < static_cast<int>(ax.block_base.size())) x = part(x, hi);
    }
#endif
    for (; x < hi; ++x) o[x] = static_cast<uint16_t>(s[off[x]] * c0[x] + s[off[x] + 1] * c1[x]);
    for (int x = hi; x < x1; ++x) o[x] = last;
}

}  // namespace

// One axis of INTER_LINEAR_EXACT. Destination index d samples the source at
//   f = scale * (d + 0.5) - 0.5,   scale = 1 / (dst / src)   (both divisions in double, as OpenCV does),
// i = floor(f); the right weight is round(256 * (f - i)) (half to even), the left one 256 minus it.
// d < lo (f < 0) takes source pixel 0 alone; d >= hi (i >= src - 1) takes the last pixel alone.

namespace {
size_t positive(int v) {
    if (v < 1) throw std::invalid_argument("resize: sizes must be positive");
    return static_cast<size_t>(v);
}
}  // namespace

detail::ResizeAxis::ResizeAxis(int src, int dst) : offset(positive(dst)), c0(positive(dst)), c1(positive(dst)) {
    positive(src);
    const double inv = static_cast<double>(dst) / static_cast<double>(src);
    const double scale = 1.0 / inv;
    lo = 0;
    hi = dst;
    for (int d = 0; d < dst; ++d) {
        const double f = scale * (static_cast<double>(d) + 0.5) - 0.5;
        const int i = static_cast<int>(std::floor(f));
        if (i >= 0 && src > 1) {
            if (i < src - 1) {
                offset[static_cast<size_t>(d)] = i;
                const int w1 = static_cast<int>(std::nearbyint((f - i) * 256.0));
                c1[static_cast<size_t>(d)] = static_cast<uint16_t>(w1);
                c0[static_cast<size_t>(d)] = static_cast<uint16_t>(256 - w1);
            } else if (d < hi) {
                hi = d;
            }
        } else {
            lo = std::max(lo, d + 1);
        }
    }
    c01.resize(static_cast<size_t>(dst));
    for (size_t d = 0; d < c01.size(); ++d) c01[d] = c0[d] | static_cast<uint32_t>(c1[d]) << 16;
    const size_t nb = static_cast<size_t>(dst / 8);
    block_base.assign(nb, -1);
    block_shuffle.assign(nb * 32, 0x80);
    for (size_t k = 0; k < nb; ++k) {
        const int d0 = static_cast<int>(8 * k);
        if (d0 < lo || d0 + 8 > hi) continue;
        const int base = offset[static_cast<size_t>(d0)];
        if (offset[static_cast<size_t>(d0 + 7)] + 1 - base > 15 || base + 16 > src) continue;
        block_base[k] = base;
        for (int j = 0; j < 8; ++j) {
            uint8_t* c = &block_shuffle[k * 32 + static_cast<size_t>((j / 4) * 16 + (j % 4) * 4)];
            const int rel = offset[static_cast<size_t>(d0 + j)] - base;
            c[0] = static_cast<uint8_t>(rel);
            c[2] = static_cast<uint8_t>(rel + 1);
        }
    }
}

LinearExactResize::LinearExactResize(cv::Size src_size, cv::Size dst_size)
    : src_(src_size), dst_(dst_size), ax_(src_size.width, dst_size.width), ay_(src_size.height, dst_size.height) {}

void LinearExactResize::run(const cv::Mat& src, cv::Rect roi, uint8_t* dst, size_t dst_step) const {
    if (src.type() != CV_8UC1 || src.size() != src_) throw std::invalid_argument("resize: src must be CV_8UC1 of the planned size");
    const cv::Size dsize = dst_;
    if (roi.x < 0 || roi.y < 0 || roi.width < 0 || roi.height < 0 || roi.x + roi.width > dsize.width ||
        roi.y + roi.height > dsize.height)
        throw std::invalid_argument("resize: roi outside the destination");
    if (roi.width == 0 || roi.height == 0) return;
    const int sw = src.cols, sh = src.rows;
    if (dsize == src.size()) {
        for (int y = 0; y < roi.height; ++y) {
            const uint8_t* s = src.ptr<uint8_t>(roi.y + y) + roi.x;
            std::copy(s, s + roi.width, dst + static_cast<size_t>(y) * dst_step);
        }
        return;
    }
    const detail::ResizeAxis& ax = ax_;
    const detail::ResizeAxis& ay = ay_;
    const size_t n = static_cast<size_t>(roi.width);
    std::vector<uint16_t> buf(2 * n);
    uint16_t* line0 = buf.data();
    uint16_t* line1 = buf.data() + n;
    int have0 = -1, have1 = -1;  // source rows currently in line0 / line1
    const bool vector = simd_at_least(SimdLevel::avx2);
    (void)vector;
    auto row = [&](int r, uint16_t* out) { h_pass(src.ptr<uint8_t>(r), ax, sw, roi.x, roi.x + roi.width, out); };
    for (int y = roi.y; y < roi.y + roi.height; ++y) {
        uint8_t* d = dst + static_cast<size_t>(y - roi.y) * dst_step;
        if (y < ay.lo || y >= ay.hi) {
            const int r = y < ay.lo ? 0 : sh - 1;
            if (have0 != r) {
                row(r, line0);
                have0 = r;
            }
            for (size_t x = 0; x < n; ++x) d[x] = static_cast<uint8_t>((line0[x] + 128) >> 8);
            continue;
        }
        const size_t k = static_cast<size_t>(y);
        const int r0 = ay.offset[k];
        if (have0 != r0) {
            if (have1 == r0) {
                std::swap(line0, line1);
                std::swap(have0, have1);
            } else {
                row(r0, line0);
                have0 = r0;
            }
        }
        if (have1 != r0 + 1) {
            row(r0 + 1, line1);
            have1 = r0 + 1;
        }
        const uint32_t c0 = ay.c0[k], c1 = ay.c1[k];
#if defined(AHCC_HAVE_AVX2)
        if (vector) {
            detail::v_pass_avx2(line0, line1, c0, c1, n, d);
            continue;
        }
#endif
        for (size_t x = 0; x < n; ++x) {
            const uint32_t v = line0[x] * c0 + line1[x] * c1;
            d[x] = static_cast<uint8_t>((v + (1u << 15)) >> 16);
        }
    }
}

void resize_linear_exact_roi(const cv::Mat& src, cv::Size dsize, cv::Rect roi, uint8_t* dst, size_t dst_step) {
    if (src.type() != CV_8UC1 || src.empty()) throw std::invalid_argument("resize: src must be a non-empty CV_8UC1 image");
    if (dsize.width <= 0 || dsize.height <= 0) throw std::invalid_argument("resize: dsize must be positive");
    LinearExactResize(src.size(), dsize).run(src, roi, dst, dst_step);
}

cv::Mat resize_linear_exact(const cv::Mat& src, cv::Size dsize) {
    if (dsize.width <= 0 || dsize.height <= 0) throw std::invalid_argument("resize: dsize must be positive");
    cv::Mat dst(dsize, CV_8UC1);
    resize_linear_exact_roi(src, dsize, cv::Rect(0, 0, dsize.width, dsize.height), dst.data, dst.step);
    return dst;
}

}  // namespace ahcc
