#pragma once
/// @file cpu_features.hpp
/// Run-time selection of the vector kernels.

#include <string>

namespace ahcc {

enum class SimdLevel { scalar = 0, avx2 = 1, avx512 = 2 };

/// @brief Whether the kernels in use may use `level`'s instructions (levels are ordered).
bool simd_at_least(SimdLevel level);

/// @brief The best level this build and this CPU support.
SimdLevel best_simd_level();

/// @brief The level the kernels use now (initially best_simd_level(), or `scalar` when the
/// environment variable AHCC_SIMD=scalar is set at load time).
SimdLevel simd_level();

/// @brief Choose the kernels; a level above best_simd_level() is lowered to it. Returns the level set.
SimdLevel set_simd_level(SimdLevel level);

std::string simd_level_name(SimdLevel level);

}  // namespace ahcc
