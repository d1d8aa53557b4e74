// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The largest files crawlsim reads (and so the largest records a run may write).

#include <cstddef>

namespace crawlsim {

/// Largest file crawlsim reads [bytes] (configs, specs, events.jsonl, CSVs); a run whose
/// records would be larger stops before writing them.
inline constexpr std::size_t kMaxInputBytes = std::size_t{512} << 20;
/// Largest robot, motion, gait or state file [bytes]: they hold a few kB, and parsed JSON takes
/// about 30 times its text.
inline constexpr std::size_t kMaxConfigBytes = std::size_t{4} << 20;

}  // namespace crawlsim
