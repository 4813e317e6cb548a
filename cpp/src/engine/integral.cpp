#include "ahcc/engine/integral.hpp"

#include "ahcc/engine/cpu_features.hpp"
#include "integral_split.hpp"

#include <stdexcept>
#include <vector>

namespace ahcc {
namespace {

// Tilted integral from the recurrence
//   T(X,Y) = T(X-1,Y-1) + T(X+1,Y-1) - T(X,Y-2) + I(X-1,Y-1) + I(X-1,Y-2)
// over the zero-padded plane, where the plane's values just outside [0, W] fold back onto the
// border columns: T(-1, Y) = T(0, Y-1) and T(W+1, Y) = T(W, Y-1). Rows are `stride` apart.
template <typename T>
void tilted_rows(const uint8_t* src, size_t src_step, int cols, int rows, T* t, size_t stride) {
    const size_t W = static_cast<size_t>(cols);
    for (size_t x = 0; x <= W; ++x) t[x] = 0;
    for (int y = 1; y <= rows; ++y) {
        T* cur = t + static_cast<size_t>(y) * stride;
        const T* up = cur - stride;
        const T* up2 = y >= 2 ? cur - 2 * stride : nullptr;
        const uint8_t* r1 = src + static_cast<size_t>(y - 1) * src_step;          // row Y-1
        const uint8_t* r2 = y >= 2 ? src + static_cast<size_t>(y - 2) * src_step : nullptr;  // row Y-2
        for (size_t X = 0; X <= W; ++X) {
            T left = X == 0 ? (up2 ? up2[0] : 0) : up[X - 1];
            T right = X == W ? (up2 ? up2[W] : 0) : up[X + 1];
            T v = static_cast<T>(left + right - (up2 ? up2[X] : 0));
            if (X >= 1) {
                v = static_cast<T>(v + r1[X - 1] + (r2 ? r2[X - 1] : 0));
            }
            cur[X] = v;
        }
    }
}

}  // namespace

#if defined(AHCC_HAVE_AVX2)
namespace detail {
void integral_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, int32_t* sum, uint32_t* sqsum, size_t stride);
void count_integral_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, uint32_t* count, size_t stride);
int split_row_avx2(const uint32_t* src, int cols, uint32_t* even, uint32_t* odd);
void integral_split_rows_avx2(const uint8_t* src, size_t src_step, int cols, int rows, uint32_t* sum, uint32_t* sqsum,
                              size_t stride, int half);
}
#endif

void count_integral_u32(const uint8_t* src, size_t src_step, int cols, int rows, uint32_t* count, size_t stride) {
#if defined(AHCC_HAVE_AVX2)
    if (simd_at_least(SimdLevel::avx2)) {
        detail::count_integral_rows_avx2(src, src_step, cols, rows, count, stride);
        return;
    }
#endif
    const size_t W = static_cast<size_t>(cols);
    for (size_t x = 0; x <= W; ++x) count[x] = 0;
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        uint32_t* out = count + static_cast<size_t>(y + 1) * stride;
        const uint32_t* up = out - stride;
        uint32_t run = 0;
        out[0] = 0;
        for (size_t x = 0; x < W; ++x) {
            run += s[x] != 0;
            out[x + 1] = up[x + 1] + run;
        }
    }
}

void split_columns(const uint32_t* src, size_t src_stride, int cols, int rows, uint32_t* dst, size_t dst_stride, int half) {
#if defined(AHCC_HAVE_AVX2)
    const bool avx2 = simd_at_least(SimdLevel::avx2);
#endif
    for (int r = 0; r < rows; ++r) {
        const uint32_t* a = src + static_cast<size_t>(r) * src_stride;
        uint32_t* even = dst + static_cast<size_t>(r) * dst_stride;
        uint32_t* odd = even + half;
        int x = 0;
#if defined(AHCC_HAVE_AVX2)
        if (avx2) x = detail::split_row_avx2(a, cols, even, odd);
#endif
        for (; x + 1 < cols; x += 2) {
            even[x / 2] = a[x];
            odd[x / 2] = a[x + 1];
        }
        if (x < cols) even[x / 2] = a[x];
    }
}

void integral_split_u32(const uint8_t* src, size_t src_step, int cols, int rows, uint32_t* sum, uint32_t* sqsum,
                        size_t stride, int half) {
#if defined(AHCC_HAVE_AVX2)
    if (simd_at_least(SimdLevel::avx2)) {
        detail::integral_split_rows_avx2(src, src_step, cols, rows, sum, sqsum, stride, half);
        return;
    }
#endif
    const size_t W = static_cast<size_t>(cols), h = static_cast<size_t>(half);
    detail::split_zero_row(sum, sqsum, W, h);
    for (int y = 0; y < rows; ++y) {
        uint32_t* so = sum + static_cast<size_t>(y + 1) * stride;
        uint32_t* qo = sqsum + static_cast<size_t>(y + 1) * stride;
        so[0] = 0;
        qo[0] = 0;
        detail::split_row_tail(src + static_cast<size_t>(y) * src_step, 0, W, h, 0, 0, so, qo, so - stride, qo - stride);
    }
}

void integral_u32(const uint8_t* src, size_t src_step, int cols, int rows, int32_t* sum, uint32_t* sqsum,
                  int32_t* tilted, size_t stride) {
#if defined(AHCC_HAVE_AVX2)
    if (simd_at_least(SimdLevel::avx2)) {
        detail::integral_rows_avx2(src, src_step, cols, rows, sum, sqsum, stride);
        if (tilted) tilted_rows<int32_t>(src, src_step, cols, rows, tilted, stride);
        return;
    }
#endif
    const size_t W = static_cast<size_t>(cols);
    for (size_t x = 0; x <= W; ++x) {
        sum[x] = 0;
        sqsum[x] = 0;
    }
    for (int y = 0; y < rows; ++y) {
        const uint8_t* s = src + static_cast<size_t>(y) * src_step;
        int32_t* so = sum + static_cast<size_t>(y + 1) * stride;
        const int32_t* si = so - stride;
        uint32_t* qo = sqsum + static_cast<size_t>(y + 1) * stride;
        const uint32_t* qi = qo - stride;
        int32_t rs = 0;
        uint32_t rq = 0;
        so[0] = 0;
        qo[0] = 0;
        for (size_t x = 0; x < W; ++x) {
            const uint32_t p = s[x];
            rs += static_cast<int32_t>(p);
            rq += p * p;
            so[x + 1] = si[x + 1] + rs;
            qo[x + 1] = qi[x + 1] + rq;
        }
    }
    if (tilted) tilted_rows<int32_t>(src, src_step, cols, rows, tilted, stride);
}

void integral(const cv::Mat& gray, cv::Mat& sum, cv::Mat& sqsum, cv::Mat& tilted) {
    if (gray.type() != CV_8UC1) throw std::invalid_argument("integral: gray must be CV_8UC1");
    if (gray.empty()) throw std::invalid_argument("integral: gray is empty");
    const int W = gray.cols, H = gray.rows;
    sum.create(H + 1, W + 1, CV_32SC1);
    sqsum.create(H + 1, W + 1, CV_64FC1);
    tilted.create(H + 1, W + 1, CV_32SC1);
    for (int x = 0; x <= W; ++x) {
        sum.at<int32_t>(0, x) = 0;
        sqsum.at<double>(0, x) = 0.0;
    }
    for (int y = 0; y < H; ++y) {
        const uint8_t* s = gray.ptr<uint8_t>(y);
        const int32_t* si = sum.ptr<int32_t>(y);
        int32_t* so = sum.ptr<int32_t>(y + 1);
        const double* qi = sqsum.ptr<double>(y);
        double* qo = sqsum.ptr<double>(y + 1);
        int32_t rs = 0;
        double rq = 0;
        so[0] = 0;
        qo[0] = 0;
        for (int x = 0; x < W; ++x) {
            const int p = s[x];
            rs += p;
            rq += static_cast<double>(p * p);
            so[x + 1] = si[x + 1] + rs;
            qo[x + 1] = qi[x + 1] + rq;
        }
    }
    tilted_rows<int32_t>(gray.data, gray.step, W, H, tilted.ptr<int32_t>(0), tilted.step1());
}

}  // namespace ahcc
