// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <string>
#include <vector>

#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// @brief Top view of a robot in its body frame B (x right = forward, y up = left): the body
/// plate (the polygon through the four pivots), each leg's reachable area, the initial stance
/// (feet, legs, support pattern) and the CoM; `other_stances` (e.g. a sweep's random starts)
/// as small dots. Report figure `robot.svg`.
std::string robot_top_view(const RobotModel& robot, const std::string& title,
                           const std::vector<std::array<Vec2, kLegCount>>& other_stances = {});

}  // namespace crawlsim
