// LatencyStats (latency.hpp): a three-digit histogram and percentiles read from it.
#include "ahcc/stream/latency.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ahcc {

void LatencyStats::add(double ms) {
    int bin;
    if (!(ms >= 1e-3)) {
        bin = 0;  // also NaN
    } else if (ms >= 1e6) {
        bin = kBins - 1;
    } else {
        const int e = std::clamp(static_cast<int>(std::floor(std::log10(ms))), -3, 5);
        const int m = std::clamp(static_cast<int>(std::floor(ms / std::pow(10.0, e - 2))), 100, 999);
        bin = 1 + (e + 3) * 900 + (m - 100);
    }
    ++bins_[static_cast<size_t>(bin)];
    ++n_;
}

double LatencyStats::middle(int bin) {
    if (bin == 0) return 0.0005;
    if (bin == kBins - 1) return 1e6;
    const int e = (bin - 1) / 900 - 3, m = (bin - 1) % 900 + 100;
    return (m + 0.5) * std::pow(10.0, e - 2);
}

double LatencyStats::rank(long long k) const {
    long long seen = 0;
    for (int b = 0; b < kBins; ++b) {
        seen += static_cast<long long>(bins_[static_cast<size_t>(b)]);
        if (seen > k) return middle(b);
    }
    return middle(kBins - 1);
}

double LatencyStats::percentile(double q) const {
    if (!(q >= 0.0 && q <= 100.0)) throw std::invalid_argument("percentile: q must be in [0, 100]");
    if (n_ == 0) return NAN;
    const double pos = q / 100.0 * static_cast<double>(n_ - 1);
    const long long lo = static_cast<long long>(std::floor(pos));
    const long long hi = std::min(lo + 1, n_ - 1);
    const double a = rank(lo), b = rank(hi);
    return a + (b - a) * (pos - static_cast<double>(lo));
}

}  // namespace ahcc
