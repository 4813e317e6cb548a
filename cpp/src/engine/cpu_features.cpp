#include "ahcc/engine/cpu_features.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace ahcc {
namespace {

SimdLevel detect_best() {
#if defined(AHCC_HAVE_AVX2) && (defined(__GNUC__) || defined(__clang__))
    __builtin_cpu_init();
#if defined(AHCC_HAVE_AVX512)
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl"))
        return SimdLevel::avx512;
#endif
    if (__builtin_cpu_supports("avx2")) return SimdLevel::avx2;
#endif
    return SimdLevel::scalar;
}

SimdLevel initial_level() {
    const char* env = std::getenv("AHCC_SIMD");
    if (env && std::strcmp(env, "scalar") == 0) return SimdLevel::scalar;
    if (env && std::strcmp(env, "avx2") == 0 && static_cast<int>(detect_best()) >= 1) return SimdLevel::avx2;
    return detect_best();
}

std::atomic<int>& current() {
    static std::atomic<int> level{static_cast<int>(initial_level())};
    return level;
}

}  // namespace

SimdLevel best_simd_level() {
    static const SimdLevel best = detect_best();
    return best;
}

SimdLevel simd_level() { return static_cast<SimdLevel>(current().load()); }

SimdLevel set_simd_level(SimdLevel level) {
    if (static_cast<int>(level) > static_cast<int>(best_simd_level())) level = best_simd_level();
    current().store(static_cast<int>(level));
    return level;
}

bool simd_at_least(SimdLevel level) { return current().load() >= static_cast<int>(level); }

std::string simd_level_name(SimdLevel level) {
    switch (level) {
        case SimdLevel::avx512: return "avx512";
        case SimdLevel::avx2: return "avx2";
        default: return "scalar";
    }
}

}  // namespace ahcc
