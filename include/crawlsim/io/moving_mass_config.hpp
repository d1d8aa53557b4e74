// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The robot config's `moving_mass` and `controller` sections (docs/configs.md): the
/// planar rigid body and the impedance controller of commanded motions.

#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// Reads root's optional `moving_mass` and `controller` into `r` (defaults where absent);
/// ConfigError naming the pointer of a bad value.
void read_moving_mass(const JsonNode& root, RobotModel& r);

}  // namespace crawlsim
