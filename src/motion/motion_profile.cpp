// SPDX-License-Identifier: MIT
#include "crawlsim/motion/motion_profile.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

namespace {
Vec2 rotate_by(const Vec2& d, const Vec2& v) { return Vec2(d.x() * v.x() - d.y() * v.y(), d.y() * v.x() + d.x() * v.y()); }
Vec2 rotate(double yaw, const Vec2& v) { return rotate_by(yaw_direction(yaw), v); }
}  // namespace

Vec2 Pose2::to_world(const Vec2& p_B) const { return origin_W + rotate(yaw, p_B); }
Vec2 Pose2::to_body(const Vec2& p_W) const { return rotate(-yaw, p_W - origin_W); }

std::string motion_type_name(MotionType t) {
  switch (t) {
    case MotionType::Crab: return "crab";
    case MotionType::Turn: return "turn";
    case MotionType::CrabTurn: return "crab-turn";
  }
  return "crab";
}

std::optional<MotionType> parse_motion_type(const std::string& name) {
  for (MotionType t : {MotionType::Crab, MotionType::Turn, MotionType::CrabTurn})
    if (motion_type_name(t) == name) return t;
  return std::nullopt;
}

Pose2 MotionProfile::body_pose(double s) const {
  Pose2 p;
  p.yaw = yaw(s);
  p.origin_W = com_W(s) - rotate(p.yaw, com_B_);
  return p;
}

Vec2 CrabMotion::com_W(double s) const {
  return com_B_ + s * crab_u_;
}

Vec2 CrabMotion::tangent_W(double) const { return crab_u_; }

Vec2 CircularMotion::com_W(double s) const {
  const double phi = s / spec_.radius;
  const double sigma = spec_.direction;
  return com_B_ + rotate_by(crab_u_, Vec2(spec_.radius * std::sin(phi), sigma * spec_.radius * (1.0 - std::cos(phi))));
}

Vec2 CircularMotion::tangent_W(double s) const {
  const double phi = s / spec_.radius;
  return rotate_by(crab_u_, Vec2(std::cos(phi), spec_.direction * std::sin(phi)));
}

double CircularMotion::yaw(double s) const { return heading_follows_ ? spec_.direction * s / spec_.radius : 0.0; }

double CircularMotion::yaw_rate_per_length() const { return heading_follows_ ? spec_.direction / spec_.radius : 0.0; }

double CircularMotion::crab_angle_B(double s) const {
  return heading_follows_ ? spec_.crab_angle : spec_.crab_angle + spec_.direction * s / spec_.radius;
}

std::unique_ptr<MotionProfile> make_motion(const MotionSpec& spec, const Vec2& com_B) {
  switch (spec.type) {
    case MotionType::Crab: return std::make_unique<CrabMotion>(spec, com_B);
    case MotionType::Turn: return std::make_unique<CircularMotion>(spec, com_B, true);
    case MotionType::CrabTurn: return std::make_unique<CircularMotion>(spec, com_B, false);
  }
  return nullptr;
}

}  // namespace crawlsim
