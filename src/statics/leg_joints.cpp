// SPDX-License-Identifier: MIT
#include "crawlsim/statics/leg_joints.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/LU>
#include <Eigen/QR>

namespace crawlsim {

LegJoints::LegJoints(std::shared_ptr<const LegKinematics> kinematics, const Vec2& pivot_B)
    : leg_(std::move(kinematics)), pivot_B_(pivot_B) {}

Eigen::Vector3d LegJoints::rotate_to_leg(const Eigen::Vector3d& v_W, double yaw) const {
  const double a = -(yaw + leg_->mount_yaw());
  const double c = std::cos(a), s = std::sin(a);
  return Eigen::Vector3d(c * v_W.x() - s * v_W.y(), s * v_W.x() + c * v_W.y(), v_W.z());
}

Eigen::Vector3d LegJoints::to_leg_frame(const Eigen::Vector3d& foot_W, const Vec2& body_origin_W, double yaw) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Vec2 d = foot_W.head<2>() - body_origin_W;
  const Vec2 foot_B(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const Vec2 rel = foot_B - pivot_B_;
  const double m = leg_->mount_yaw();
  const double cm = std::cos(m), sm = std::sin(m);
  return Eigen::Vector3d(cm * rel.x() + sm * rel.y(), -sm * rel.x() + cm * rel.y(), foot_W.z() - leg_->pivot_height());
}

JointState LegJoints::solve(const Eigen::Vector3d& foot_L, const Eigen::Vector3d& foot_velocity_L,
                            const Eigen::Vector3d& ground_force_L) const {
  const int n = leg_->joint_count();
  JointState j;
  j.q = JointVector::Zero(n);
  j.qd = JointVector::Zero(n);
  j.tau = JointVector::Zero(n);
  j.excess = JointVector::Zero(n);
  j.outside_limits.assign(static_cast<std::size_t>(n), false);
  const auto q = leg_->inverse_ignoring_limits(foot_L);
  if (!q) return j;
  j.reachable = true;
  j.q = *q;
  j.outside_limits = leg_->outside_limits(j.q);
  j.excess = leg_->limit_excess(j.q);
  const FootJacobian jac = leg_->jacobian(j.q);
  if (jac.cols() == 3) {
    const Eigen::Matrix3d square = jac;
    j.tau = -square.transpose() * ground_force_L;
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(square);
    if (lu.isInvertible()) {
      j.qd = lu.solve(foot_velocity_L);
      j.speed_valid = j.qd.allFinite();
    }
    return j;
  }
  j.tau = -jac.transpose() * ground_force_L;
  const Eigen::CompleteOrthogonalDecomposition<FootJacobian> cod(jac);
  if (cod.rank() == std::min(n, 3)) {
    j.qd = cod.solve(foot_velocity_L);
    j.speed_valid = j.qd.allFinite();
  }
  return j;
}

}  // namespace crawlsim
