// SPDX-License-Identifier: MIT
#include "crawlsim/robot/three_dof_leg.hpp"
#include "crawlsim/core/angle.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace crawlsim {

namespace {
bool within(double v, const Eigen::Vector2d& lim) { return v >= lim.x() && v <= lim.y(); }
const std::vector<std::string> kThreeDofJoints{"hip_yaw", "hip_pitch", "knee"};
}  // namespace

const std::vector<std::string>& ThreeDofLeg::joint_names() const { return kThreeDofJoints; }

Eigen::Vector2d ThreeDofLeg::limits(int joint) const {
  return joint == 0 ? p_.hip_yaw_limits : joint == 1 ? p_.hip_pitch_limits : p_.knee_limits;
}

Eigen::Vector3d ThreeDofLeg::forward(const JointVector& q) const {
  const double r = p_.coxa + p_.femur * std::cos(q[1]) + p_.tibia * std::cos(q[1] + q[2]);
  const double z = -p_.femur * std::sin(q[1]) - p_.tibia * std::sin(q[1] + q[2]);
  return Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(r, 0.0, z);
}

std::optional<JointVector> ThreeDofLeg::inverse(const Eigen::Vector3d& foot) const {
  const double yaw = std::atan2(foot.y(), foot.x());
  if (!within(yaw, p_.hip_yaw_limits)) return std::nullopt;
  const double rho = std::hypot(foot.x(), foot.y()) - p_.coxa;
  const double down = -foot.z();
  const double dist2 = rho * rho + down * down;
  const double cos_knee = (dist2 - p_.femur * p_.femur - p_.tibia * p_.tibia) / (2.0 * p_.femur * p_.tibia);
  if (cos_knee < -1.0 || cos_knee > 1.0) return std::nullopt;
  for (double sign : {1.0, -1.0}) {
    const double q3 = sign * std::acos(cos_knee);
    const double q2 = std::atan2(down, rho) - std::atan2(p_.tibia * std::sin(q3), p_.femur + p_.tibia * std::cos(q3));
    if (within(q2, p_.hip_pitch_limits) && within(q3, p_.knee_limits)) return JointVector(Eigen::Vector3d(yaw, q2, q3));
  }
  return std::nullopt;
}

std::optional<JointVector> ThreeDofLeg::inverse_ignoring_limits(const Eigen::Vector3d& foot) const {
  if (auto q = inverse(foot)) return q;
  if (std::hypot(foot.x(), foot.y()) == 0.0) return std::nullopt;
  const double yaw = std::atan2(foot.y(), foot.x());
  const double rho = std::hypot(foot.x(), foot.y()) - p_.coxa;
  const double down = -foot.z();
  const double cos_knee = (rho * rho + down * down - p_.femur * p_.femur - p_.tibia * p_.tibia) / (2.0 * p_.femur * p_.tibia);
  if (cos_knee < -1.0 || cos_knee > 1.0) return std::nullopt;
  const double q3 = std::acos(cos_knee);
  const double q2 = std::atan2(down, rho) - std::atan2(p_.tibia * std::sin(q3), p_.femur + p_.tibia * std::cos(q3));
  return JointVector(Eigen::Vector3d(yaw, q2, q3));
}

FootJacobian ThreeDofLeg::jacobian(const JointVector& q) const {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double r = p_.coxa + p_.femur * std::cos(q[1]) + p_.tibia * std::cos(q[1] + q[2]);
  const double dr2 = -p_.femur * std::sin(q[1]) - p_.tibia * std::sin(q[1] + q[2]);
  const double dz2 = -p_.femur * std::cos(q[1]) - p_.tibia * std::cos(q[1] + q[2]);
  const double dr3 = -p_.tibia * std::sin(q[1] + q[2]);
  const double dz3 = -p_.tibia * std::cos(q[1] + q[2]);
  FootJacobian j(3, 3);
  j << -r * s1, c1 * dr2, c1 * dr3,
        r * c1, s1 * dr2, s1 * dr3,
        0.0, dz2, dz3;
  return j;
}

std::optional<Eigen::Vector2d> ThreeDofLeg::radial_interval() const {
  const double max_r = p_.coxa + p_.femur + p_.tibia;
  const int n = 4000;
  auto ok = [&](double r) { return inverse(Eigen::Vector3d(r, 0.0, -p_.height)).has_value(); };
  int first = -1, last = -1;
  for (int i = 0; i <= n; ++i) {
    const double r = max_r * i / n;
    if (ok(r)) {
      if (first < 0) first = i;
      last = i;
    } else if (first >= 0) {
      break;
    }
  }
  if (first < 0 || last <= first) return std::nullopt;
  const double step = max_r / n;
  const double lo = max_r * first / n + 0.5 * step;
  const double hi = max_r * last / n - 0.5 * step;
  for (int i = 0; i <= 200; ++i)
    if (!ok(lo + (hi - lo) * i / 200.0)) return std::nullopt;
  if (hi <= lo) return std::nullopt;
  return Eigen::Vector2d(lo, hi);
}

std::vector<Vec2> ThreeDofLeg::inner_polygon_relative_B() const {
  const auto interval = radial_interval();
  if (!interval) return {};
  const double lo = p_.hip_yaw_limits.x(), hi = p_.hip_yaw_limits.y();
  const double half = 0.5 * (hi - lo);
  if (!(half > 0.0) || half >= 0.5 * kPi) return {};
  const double inner = interval->x() / std::cos(half);
  const double outer = interval->y();
  if (inner >= outer) return {};
  const auto polar = [&](double r, double a) {
    const double phi = a + p_.mount_yaw;
    return Vec2(r * std::cos(phi), r * std::sin(phi));
  };
  std::vector<Vec2> poly;
  poly.push_back(polar(inner, lo));
  const int n = std::max(1, p_.arc_segments);
  for (int k = 0; k <= n; ++k) poly.push_back(polar(outer, lo + (hi - lo) * k / n));
  poly.push_back(polar(inner, hi));
  return poly;
}

}  // namespace crawlsim
