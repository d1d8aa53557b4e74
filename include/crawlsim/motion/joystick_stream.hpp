// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief A seeded joystick-like command stream (`crawlsim commands`, docs/cli.md).

#include <cstdint>

#include "crawlsim/motion/command_spec.hpp"

namespace crawlsim {

/// @brief Parameters of the generated stream; defaults in one place (docs/configs.md).
struct JoystickStreamParams {
  std::uint64_t seed = 0;
  double duration = 120.0;   ///< [s]; a last row of zero twist at t = duration
  double max_speed = 0.8;    ///< each command's speed is uniform in [0, max_speed] [m/s]
  double max_yaw_rate = 0.5;  ///< each command's yaw rate is uniform in [−max, max] [rad/s]
  double min_hold = 1.0;     ///< each command holds for a time uniform in [min_hold, max_hold] [s]
  double max_hold = 4.0;
};

/// The stream: command k draws its hold time, speed, direction of motion in B (uniform over
/// the full turn) and yaw rate from counter-based random numbers of (seed, k), so a seed always
/// gives the same stream. Times are rounded to 1 ms, twists toward zero to 1e-4.
StreamCommand joystick_stream(const JoystickStreamParams& params);

}  // namespace crawlsim
