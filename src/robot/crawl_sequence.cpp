// SPDX-License-Identifier: MIT
#include "crawlsim/robot/crawl_sequence.hpp"

#include <cmath>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/direction.hpp"
#include "crawlsim/core/tolerances.hpp"

namespace crawlsim {

int crab_sector(double angle) {
  const double quarter = angle / (0.5 * kPi) + 0.5;
  const long k = static_cast<long>(std::floor(quarter + kSectorBorder));
  return static_cast<int>(((k % 4) + 4) % 4);
}

double sequence_angle(const RobotModel& robot, double angle) {
  const auto c = [&](LegId leg) { return robot.leg(leg).area.centroid_B(); };
  const double lx = 0.5 * ((c(LegId::LF) - c(LegId::LR)).x() + (c(LegId::RF) - c(LegId::RR)).x());
  const double ly = 0.5 * ((c(LegId::LF) - c(LegId::RF)).y() + (c(LegId::LR) - c(LegId::RR)).y());
  if (!(lx > 0.0) || !(ly > 0.0) || lx == ly) return angle;
  const Vec2 u = unit_direction(angle);
  return std::atan2(lx * u.y(), ly * u.x());
}

int crawl_sector(const RobotModel& robot, double angle) { return crab_sector(sequence_angle(robot, angle)); }

}  // namespace crawlsim
