#pragma once
/// @file latency.hpp
/// Percentiles of a node's per-frame times in fixed memory, however long it runs: a histogram of
/// three significant digits (bins [m, m + 1) x 10^(e - 2) ms for m in 100..999, e in -3..5), so a
/// percentile is within 0.5 % of NumPy's (linear between the two closest ranks, each rank read as
/// its bin's middle). Both ROS nodes keep their timings in one (the Python node through _core.stream).
#include <array>
#include <cstdint>

namespace ahcc {

class LatencyStats {
public:
    /// Count one time in milliseconds (a value below 0.001 counts as 0.0005, one of 10^6 or more as 10^6).
    void add(double ms);
    long long count() const { return n_; }
    /// The q-th percentile (q in [0, 100]) in milliseconds; NaN when nothing was added.
    double percentile(double q) const;

private:
    static constexpr int kDecades = 9;                        // 10^-3 .. 10^6 ms
    static constexpr int kBins = kDecades * 900 + 2;          // + below 10^-3, + from 10^6
    static double middle(int bin);
    double rank(long long k) const;                           // the middle of the bin of the k-th smallest
    std::array<uint64_t, kBins> bins_{};
    long long n_ = 0;
};

}  // namespace ahcc
