// SPDX-License-Identifier: MIT
#include "crawlsim/statics/step_profile.hpp"

#include <algorithm>

namespace crawlsim {

StepProfile::StepProfile(const Vec2& from_W, const Vec2& to_W, double t_lift, double clearance, double foot_speed)
    : from_W_(from_W), to_W_(to_W), t_lift_(t_lift), clearance_(clearance), speed_(foot_speed) {}

Eigen::Vector3d StepProfile::position_W(double t) const {
  const double up = clearance_ / speed_;
  const double move = (to_W_ - from_W_).norm() / speed_;
  double lambda = move > 0.0 ? (t - t_lift_ - up) / move : 1.0;
  lambda = std::clamp(lambda, 0.0, 1.0);
  const Vec2 xy = from_W_ + lambda * (to_W_ - from_W_);
  const double rise = speed_ * (t - t_lift_);
  const double fall = speed_ * (t_touchdown() - t);
  const double z = std::clamp(std::min({clearance_, rise, fall}), 0.0, clearance_);
  return Eigen::Vector3d(xy.x(), xy.y(), z);
}

Eigen::Vector3d StepProfile::velocity_W(double t) const {
  const double up = clearance_ / speed_;
  const double move = (to_W_ - from_W_).norm() / speed_;
  const double tau = t - t_lift_;
  if (tau < 0.0 || t >= t_touchdown()) return Eigen::Vector3d::Zero();
  if (tau < up) return Eigen::Vector3d(0.0, 0.0, speed_);
  if (tau < up + move) {
    const Vec2 d = (to_W_ - from_W_) / (to_W_ - from_W_).norm() * speed_;
    return Eigen::Vector3d(d.x(), d.y(), 0.0);
  }
  return Eigen::Vector3d(0.0, 0.0, -speed_);
}

}  // namespace crawlsim
