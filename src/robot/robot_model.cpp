// SPDX-License-Identifier: MIT
#include "crawlsim/robot/robot_model.hpp"

#include "crawlsim/core/per_leg.hpp"

#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/core/direction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crawlsim {

double RobotModel::moving_mass_kg() const {
  if (moving_mass.mass_kg) return *moving_mass.mass_kg;
  return body.mass_kg.value_or(1.0);
}

double RobotModel::moving_mass_yaw_inertia() const {
  if (moving_mass.yaw_inertia_kgm2) return *moving_mass.yaw_inertia_kgm2;
  double r2 = 0.0;
  for (const LegModel& l : legs) r2 += (l.pivot_B - com_B).squaredNorm();
  return moving_mass_kg() * r2 / (3.0 * kLegCount);
}

double RobotModel::stroke_x() const {
  double s = std::numeric_limits<double>::infinity();
  for (const LegModel& l : legs) s = std::min(s, l.area.extent_along(Vec2::UnitX()));
  return s;
}

std::shared_ptr<const LegKinematics> LegModel::joint_model() const {
  if (kinematics) return kinematics;
  if (three_dof) return std::make_shared<const ThreeDofLeg>(*three_dof);
  return nullptr;
}

bool RobotModel::has_leg_kinematics() const {
  return std::any_of(legs.begin(), legs.end(), [](const LegModel& l) { return l.kinematics || l.three_dof; });
}

std::vector<std::string> RobotModel::joint_names() const {
  std::vector<std::string> names;
  for (const LegModel& l : legs) {
    const auto model = l.joint_model();
    if (!model) continue;
    for (const std::string& n : model->joint_names())
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  return names;
}

std::array<Vec2, kLegCount> RobotModel::initial_feet_B(double direction_B) const {
  PerLeg<Vec2> feet;
  for (const LegModel& l : legs) feet[l.id] = l.initial_foot_B;
  if (!start_com_offset_motion) return feet.array();
  const Vec2& o = *start_com_offset_motion;
  const Vec2 d = unit_direction(direction_B);
  const Vec2 turned(d.x() * o.x() - d.y() * o.y(), d.y() * o.x() + d.x() * o.y());
  for (const LegModel& l : legs) feet[l.id] = l.start_pivot_B - turned;
  return feet.array();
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
