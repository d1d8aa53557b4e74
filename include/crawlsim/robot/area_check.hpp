// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// @brief The dense check of a robot's reachable areas against its legs' kinematics
/// (`crawlsim robot --check`): per leg with a joint model, the points tried (a grid of
/// `step_m` over the area and its edges) and the first one out of reach inside the limits.
struct RobotCheck {
  PerLeg<bool> has_kinematics;
  PerLeg<long> checked;
  PerLeg<std::optional<Vec2>> unreachable_B;
  bool all_reachable = true;
};

/// Spacing of the check's grid [m].
inline constexpr double kAreaCheckStep = 0.004;

RobotCheck check_robot_areas(const RobotModel& robot, double step_m = kAreaCheckStep);

}  // namespace crawlsim
