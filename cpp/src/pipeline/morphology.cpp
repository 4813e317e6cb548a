// morphology: flat erosion / dilation as a minimum / maximum over the kernel, computed row-wise.
// Invariant: a destination row is the element-wise op over the kernel rows i of the horizontal op of
// source row y + i - ay over that kernel row's span; rows outside the image are skipped and columns
// outside it are the op's neutral value, which is what OpenCV's default border means for erode and dilate.
// A 0/255 mask runs the same algorithm packed 64 pixels to a word (min = AND, max = OR).
#include "ahcc/pipeline/morphology.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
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

// Sort the kernel rows' spans: `which[i]` is -2 for an empty row, -1 for the identity, else the
// index of row i's span in `distinct` (each span needing a horizontal pass, once). Returns the
// reach, the largest horizontal offset of any span.
int classify_spans(const std::vector<Span>& spans, std::vector<Span>& distinct, std::vector<int>& which) {
    int reach = 0;
    distinct.clear();
    which.assign(spans.size(), -2);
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
    return reach;
}

template <bool Max>
bool morph(const cv::Mat& src, cv::Mat& dst, const std::vector<Span>& spans) {
    const int H = src.rows, W = src.cols, ay = static_cast<int>(spans.size()) / 2;
    std::vector<Span> distinct;  // spans needing a horizontal pass (not the identity, not empty)
    std::vector<int> which;      // per kernel row: -2 empty, -1 identity, else index into distinct
    const int reach = classify_spans(spans, distinct, which);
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

// --- packed masks ---------------------------------------------------------------------------------

template <bool Max>
inline uint64_t op_bits(uint64_t a, uint64_t b) {
    return Max ? (a | b) : (a & b);
}

// Bits b .. b + 63 of the padded row a (b >= 0; a holds word (b >> 6) + 1).
inline uint64_t bits_at(const uint64_t* a, int b) {
    const int q = b >> 6, r = b & 63;
    // (hi << 1) << (63 - r) is hi << (64 - r) without the undefined shift by 64 when r == 0
    return (a[q] >> r) | ((a[q + 1] << 1) << (63 - r));
}

// The row-plane algorithm of morph() on packed rows: a horizontal pass per distinct span (doubling
// over a row padded with neutral words, the bits past `cols` set neutral), then the vertical op.
template <bool Max>
void morph_packed(const BitMask& src, BitMask& dst, const std::vector<Span>& spans) {
    const int H = src.rows, nw = src.words, ay = static_cast<int>(spans.size()) / 2;
    const uint64_t neutral = Max ? 0 : ~uint64_t{0};
    std::vector<Span> distinct;  // spans needing a horizontal pass (not the identity, not empty)
    std::vector<int> which;      // per kernel row: -2 empty, -1 identity, else index into distinct
    const int reach = classify_spans(spans, distinct, which);
    // a row of nw words sits at word `pad` of a buffer of neutral words; the doubling computes words
    // [0, n) and reads up to 2 * reach + 1 bits past them, which the last `right` words cover
    const int pad = (reach + 63) / 64 + 1, n = nw + 2 * pad, right = (2 * reach + 1) / 64 + 2;
    const size_t plane = static_cast<size_t>(H) * static_cast<size_t>(nw);
    // every row of every plane is written below: no need to clear them first
    std::unique_ptr<uint64_t[]> planes(new uint64_t[std::max<size_t>(distinct.size() * plane, 1)]);
    std::vector<uint64_t> a(static_cast<size_t>(n + right)), b(a.size(), neutral);
    const uint64_t tail = (src.cols & 63) ? ~uint64_t{0} << (src.cols & 63) : 0;  // bits past cols in the last word
    std::vector<uint64_t> empty_row(static_cast<size_t>(nw));  // a span's result for a row without a pixel
    for (size_t d = 0; d < distinct.size(); ++d) {
        const Span s = distinct[d];
        const int len = s.hi - s.lo + 1;
        for (int y = -1; y < H; ++y) {  // y = -1: the empty row, computed once per span
            const uint64_t* in = y < 0 ? nullptr : src.row(y);
            if (in && std::all_of(in, in + nw - 1, [](uint64_t w) { return w == 0; }) && (in[nw - 1] & ~tail) == 0) {
                std::copy(empty_row.begin(), empty_row.end(), planes.get() + d * plane + static_cast<size_t>(y) * static_cast<size_t>(nw));
                continue;
            }
            std::fill(a.begin(), a.end(), neutral);
            if (in)
                std::copy(in, in + nw, a.begin() + pad);
            else
                std::fill(a.begin() + pad, a.begin() + pad + nw, uint64_t{0});
            a[static_cast<size_t>(pad + nw - 1)] = Max ? a[static_cast<size_t>(pad + nw - 1)] & ~tail : a[static_cast<size_t>(pad + nw - 1)] | tail;
            int p = 1;  // bit j of a = op over padded bits j .. j + p - 1
            for (; 2 * p <= len; p *= 2) {
                for (int i = 0; i < n; ++i) b[static_cast<size_t>(i)] = op_bits<Max>(a[static_cast<size_t>(i)], bits_at(a.data(), 64 * i + p));
                std::swap(a, b);  // both keep neutral words from n on
            }
            uint64_t* out = y < 0 ? empty_row.data() : planes.get() + d * plane + static_cast<size_t>(y) * static_cast<size_t>(nw);
            for (int i = 0; i < nw; ++i) {
                const int x = 64 * (i + pad);
                out[i] = op_bits<Max>(bits_at(a.data(), x + s.lo), bits_at(a.data(), x + s.hi - p + 1));
            }
        }
    }
    std::vector<uint64_t> result(plane);  // src may be dst: its rows stay readable until the end
    for (int y = 0; y < H; ++y) {
        uint64_t* o = result.data() + static_cast<size_t>(y) * static_cast<size_t>(nw);
        std::fill(o, o + nw, neutral);  // no kernel row inside the image: the neutral value, as morph()
        for (size_t i = 0; i < spans.size(); ++i) {
            const int sy = y + static_cast<int>(i) - ay;
            if (which[i] == -2 || sy < 0 || sy >= H) continue;
            const uint64_t* r = which[i] == -1 ? src.row(sy) : planes.get() + static_cast<size_t>(which[i]) * plane + static_cast<size_t>(sy) * static_cast<size_t>(nw);
            for (int w = 0; w < nw; ++w) o[w] = op_bits<Max>(o[w], r[w]);
        }
    }
    dst.rows = src.rows, dst.cols = src.cols, dst.words = nw;
    dst.bits = std::move(result);
}

}  // namespace

bool pack_mask(const cv::Mat& mask, BitMask& out) {
    CV_Assert(mask.type() == CV_8UC1);
    out.rows = mask.rows, out.cols = mask.cols, out.words = (mask.cols + 63) / 64;
    out.bits.assign(static_cast<size_t>(out.rows) * static_cast<size_t>(out.words), 0);
    constexpr uint64_t k7f = 0x7f7f7f7f7f7f7f7full, k80 = 0x8080808080808080ull, k01 = 0x0101010101010101ull;
    bool binary = true;
    for (int y = 0; y < mask.rows; ++y) {
        const uint8_t* p = mask.ptr<uint8_t>(y);
        uint64_t* w = out.row(y);
        int x = 0;
#if defined(__SSE2__)
        for (; x + 64 <= mask.cols; x += 64) {  // 16 bytes per compare: zero bytes -> bits, inverted
            uint64_t zero = 0;
            bool bin = true;
            for (int k = 0; k < 4; ++k) {
                const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + x + 16 * k));
                const __m128i z = _mm_cmpeq_epi8(v, _mm_setzero_si128());
                zero |= static_cast<uint64_t>(static_cast<uint32_t>(_mm_movemask_epi8(z))) << (16 * k);
                bin &= _mm_movemask_epi8(_mm_or_si128(z, _mm_cmpeq_epi8(v, _mm_set1_epi8(-1)))) == 0xffff;
            }
            binary &= bin;
            w[x >> 6] = ~zero;
        }
#endif
        for (; x + 8 <= mask.cols; x += 8) {
            uint64_t v;
            std::memcpy(&v, p + x, 8);
            binary &= v == ((v >> 7) & k01) * 0xff;                // every byte 0x00 or 0xff
            const uint64_t top = (((v & k7f) + k7f) | v) & k80;   // bit 7 of each non-zero byte
            // byte k's bit 7 (bit 8k + 7) -> bit 56 + k; the shifted copies never collide
            const uint64_t byte = ((top >> 7) * 0x0102040810204080ull) >> 56;
            w[x >> 6] |= byte << (x & 63);
        }
        for (; x < mask.cols; ++x) {
            binary &= p[x] == 0 || p[x] == 255;
            w[x >> 6] |= static_cast<uint64_t>(p[x] != 0) << (x & 63);
        }
    }
    return binary;
}

void unpack_mask(const BitMask& bits, cv::Mat& out) {
    static const std::vector<uint64_t> spread = [] {  // byte -> 8 bytes of 0x00 / 0xff
        std::vector<uint64_t> t(256);
        for (int v = 0; v < 256; ++v)
            for (int k = 0; k < 8; ++k)
                if (v >> k & 1) t[static_cast<size_t>(v)] |= uint64_t{0xff} << (8 * k);
        return t;
    }();
    out.create(bits.rows, bits.cols, CV_8UC1);
    for (int y = 0; y < bits.rows; ++y) {
        const uint64_t* w = bits.row(y);
        uint8_t* p = out.ptr<uint8_t>(y);
        int x = 0;
        for (; x + 8 <= bits.cols; x += 8) {
            const uint64_t v = spread[static_cast<size_t>((w[x >> 6] >> (x & 63)) & 0xff)];
            std::memcpy(p + x, &v, 8);
        }
        for (; x < bits.cols; ++x) p[x] = (w[x >> 6] >> (x & 63) & 1) ? 255 : 0;
    }
}

bool morph_bits(const BitMask& src, BitMask& dst, const cv::Mat& kernel, bool dilate) {
    std::vector<Span> spans;
    if (!kernel_spans(kernel, spans)) return false;
    if (dilate)
        morph_packed<true>(src, dst, spans);
    else
        morph_packed<false>(src, dst, spans);
    return true;
}

void morph_binary(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel, bool dilate) {
    std::vector<Span> spans;
    const bool spans_ok = src.type() == CV_8UC1 && !src.empty() && kernel_spans(kernel, spans);
    if (spans_ok) {
        BitMask bits;
        if (pack_mask(src, bits)) {
            if (dilate)
                morph_packed<true>(bits, bits, spans);
            else
                morph_packed<false>(bits, bits, spans);
            cv::Mat out;  // a new buffer, as morph(): dst may share src's
            unpack_mask(bits, out);
            dst = out;
            return;
        }
    }
    const bool done = spans_ok && (dilate ? morph<true>(src, dst, spans) : morph<false>(src, dst, spans));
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
