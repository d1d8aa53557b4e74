// SPDX-License-Identifier: MIT
#include "crawlsim/robot/robot_model.hpp"

#include <algorithm>
#include <limits>

namespace crawlsim {

double RobotModel::stroke_x() const {
  double s = std::numeric_limits<double>::infinity();
  for (const LegModel& l : legs) s = std::min(s, l.area.extent_along(Vec2::UnitX()));
  return s;
}

bool RobotModel::has_three_dof_legs() const {
  return std::any_of(legs.begin(), legs.end(), [](const LegModel& l) { return l.three_dof.has_value(); });
}

double RobotModel::gap_d() const {
  const Vec2 x = Vec2::UnitX();
  const double left = leg(LegId::LF).area.min_along(x) - leg(LegId::LR).area.max_along(x);
  const double right = leg(LegId::RF).area.min_along(x) - leg(LegId::RR).area.max_along(x);
  return std::max(left, right);
}

}  // namespace crawlsim
