// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace crawlsim {

/// @brief SplitMix64's finaliser: a bijective 64-bit mix. The random streams of crawlsim (starts,
/// terrain cells) are this function of a counter, so a number depends only on its keys.
std::uint64_t mix64(std::uint64_t z);
/// The golden-ratio increment of SplitMix64.
inline constexpr std::uint64_t kSplitMixGamma = 0x9e3779b97f4a7c15ULL;
/// 53 random bits of `z` as a double in [0, 1).
double unit_double(std::uint64_t z);

}  // namespace crawlsim
