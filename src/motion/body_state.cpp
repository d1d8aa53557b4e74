// SPDX-License-Identifier: MIT
#include "crawlsim/motion/body_state.hpp"

namespace crawlsim {

Eigen::Vector3d BodyState::body_point_velocity_W(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d r = p_W - com_W;
  return v_com_W + Eigen::Vector3d(-yaw_rate * r.y(), yaw_rate * r.x(), 0.0);
}

BodyState body_state(const MotionProfile& motion, double t, double com_height_m) {
  const double s = motion.path_length(t);
  const double v = motion.speed();
  const Vec2 c = motion.com_W(s);
  const Vec2 tangent = motion.tangent_W(s);
  BodyState b;
  b.com_W = Eigen::Vector3d(c.x(), c.y(), com_height_m);
  b.yaw = motion.yaw(s);
  b.v_com_W = Eigen::Vector3d(v * tangent.x(), v * tangent.y(), 0.0);
  b.yaw_rate = v * motion.yaw_rate_per_length();
  if (!motion.straight()) {
    const MotionSpec& spec = motion.spec();
    const double a = spec.direction * v * v / spec.radius;
    b.a_com_W = Eigen::Vector3d(-a * tangent.y(), a * tangent.x(), 0.0);
  }
  return b;
}

}  // namespace crawlsim
