// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// The robot with every reachable area eroded by `margin_m` [m] (exact erosion of the convex
/// polygon, vertices rounded to doubles inside it): what a gait plans with when the body may
/// depart from the predicted path by up to the margin during a transfer (commanded motions,
/// docs/model.md). UsageError naming the leg when an area vanishes.
RobotModel with_eroded_reach(const RobotModel& robot, double margin_m);

}  // namespace crawlsim
