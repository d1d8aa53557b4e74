// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// @file
/// @brief Which crawl sequence a direction of motion calls for (docs/model.md, "Wave
/// sequence"): a property of the robot's layout, used by the gait (the wave sequence) and by
/// the theory per direction (eq. (4) along a crab angle).

/// Crab-angle sector 0..3 of an angle [rad] (border angles go counter-clockwise).
int crab_sector(double angle);
/// The angle whose crab sector picks the crawl sequence for motion along `angle` [rad]:
/// atan2(l_x sin α, l_y cos α), l_x the front–rear and l_y the left–right distance of the
/// reachable areas' centroids. Its sector borders are the directions of the nominal stance's
/// diagonals (α = ±atan(l_y/l_x), …): the sequence changes where the CoM path runs parallel to a
/// support diagonal (docs/model.md, "Wave sequence"). Equal to α for a square layout.
double sequence_angle(const RobotModel& robot, double angle);
int crawl_sector(const RobotModel& robot, double angle);

}  // namespace crawlsim
