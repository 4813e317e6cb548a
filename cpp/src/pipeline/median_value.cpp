// median_value: a 256-bin histogram of the sampled V values, read up to the lower median.
#include "ahcc/pipeline/median_value.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>

namespace ahcc {

int median_value(const cv::Mat& bgr) {
    if (bgr.type() != CV_8UC3) throw std::invalid_argument("median_value: image must be CV_8UC3");
    if (bgr.empty()) throw std::invalid_argument("median_value: image is empty");
    std::array<int64_t, 256> hist{};
    int64_t n = 0;
    for (int y = 0; y < bgr.rows; y += 4) {
        const uint8_t* p = bgr.ptr<uint8_t>(y);
        for (int x = 0; x < bgr.cols; x += 4, ++n) {
            const uint8_t* q = p + 3 * static_cast<size_t>(x);
            ++hist[std::max({q[0], q[1], q[2]})];
        }
    }
    const int64_t k = (n - 1) / 2;  // the lower median's rank
    int64_t seen = 0;
    for (int v = 0; v < 256; ++v) {
        seen += hist[static_cast<size_t>(v)];
        if (seen > k) return v;
    }
    return 255;  // not reached: seen ends at n > k
}

}  // namespace ahcc
