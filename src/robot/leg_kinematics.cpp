// SPDX-License-Identifier: MIT
#include "crawlsim/robot/leg_kinematics.hpp"

#include <algorithm>

namespace crawlsim {

std::vector<bool> LegKinematics::outside_limits(const JointVector& q) const {
  std::vector<bool> out(static_cast<std::size_t>(joint_count()));
  for (int k = 0; k < joint_count(); ++k) {
    const Eigen::Vector2d lim = limits(k);
    out[static_cast<std::size_t>(k)] = !(q[k] >= lim.x() && q[k] <= lim.y());
  }
  return out;
}

JointVector LegKinematics::limit_excess(const JointVector& q) const {
  JointVector e = JointVector::Zero(joint_count());
  for (int k = 0; k < joint_count(); ++k) {
    const Eigen::Vector2d lim = limits(k);
    e[k] = std::max({lim.x() - q[k], q[k] - lim.y(), 0.0});
  }
  return e;
}

bool reaches(const LegKinematics& leg, const Eigen::Vector3d& foot_L) {
  if (leg.inverse(foot_L)) return true;
  const auto q = leg.inverse_ignoring_limits(foot_L);
  return q && leg.limit_excess(*q).maxCoeff() <= kJointLimitSlack;
}

}  // namespace crawlsim
