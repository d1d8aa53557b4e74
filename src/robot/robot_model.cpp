// SPDX-License-Identifier: MIT
#include "crawlsim/robot/robot_model.hpp"

#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/core/direction.hpp"

#include <algorithm>
#include <cmath>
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

std::array<Vec2, kLegCount> RobotModel::initial_feet_B(double direction_B) const {
  std::array<Vec2, kLegCount> feet{};
  for (const LegModel& l : legs) feet[static_cast<std::size_t>(index(l.id))] = l.initial_foot_B;
  if (!start_com_offset_motion) return feet;
  const Vec2& o = *start_com_offset_motion;
  const Vec2 d = unit_direction(direction_B);
  const Vec2 turned(d.x() * o.x() - d.y() * o.y(), d.y() * o.x() + d.x() * o.y());
  for (const LegModel& l : legs) feet[static_cast<std::size_t>(index(l.id))] = l.start_pivot_B - turned;
  return feet;
}

double RobotModel::turned_reach_slack(LegId id, const Vec2& foot_B) const {
  const Vec2 o = start_com_offset_motion.value_or(Vec2(0.0, 0.0));
  return leg(id).area.inner_distance_B(foot_B + o) - o.norm();
}

double RobotModel::turned_support_slack(const std::vector<Vec2>& feet_B) const {
  const Vec2 o = start_com_offset_motion.value_or(Vec2(0.0, 0.0));
  return support_margin(feet_B, com_B - o) - o.norm() - safety_margin;
}

double RobotModel::gap_d() const {
  const Vec2 x = Vec2::UnitX();
  const double left = leg(LegId::LF).area.min_along(x) - leg(LegId::LR).area.max_along(x);
  const double right = leg(LegId::RF).area.min_along(x) - leg(LegId::RR).area.max_along(x);
  return std::max(left, right);
}

}  // namespace crawlsim
