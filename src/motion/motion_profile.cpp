// SPDX-License-Identifier: MIT
#include "crawlsim/motion/motion_profile.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

namespace {
constexpr double kMicro = 1e6;
constexpr double kTurnMicro = 360.0 * kMicro;

std::optional<double> micro_degrees(double a) {
  const double deg = a * 180.0 / kPi;
  if (!(std::abs(deg) < kDegreeRecoveryLimit)) return std::nullopt;
  const double micro = std::nearbyint(deg * kMicro);
  if ((micro / kMicro) * kPi / 180.0 != a) return std::nullopt;
  return micro;
}

Vec2 octant_direction(double micro) {
  const double r = std::remainder(micro, kTurnMicro);
  const double m = std::abs(r);
  const bool back = m > kTurnMicro / 4.0;
  const double q = back ? 0.5 * kTurnMicro - m : m;
  const bool steep = q > kTurnMicro / 8.0;
  const double o = steep ? kTurnMicro / 4.0 - q : q;
  const double rad = (o / kMicro) * kPi / 180.0;
  const double c0 = o == 0.0 ? 1.0 : std::cos(rad);
  const double s0 = o == 0.0 ? 0.0 : o == kTurnMicro / 8.0 ? c0 : std::sin(rad);
  const double c = steep ? s0 : c0, s = steep ? c0 : s0;
  return Vec2(back ? -c : c, (r < 0.0 ? -s : s) + 0.0);
}
}  // namespace

double canonical_angle(double a) {
  if (const auto micro = micro_degrees(a)) {
    const double r = std::remainder(*micro, kTurnMicro);
    return ((r == -0.5 * kTurnMicro ? 0.5 * kTurnMicro : r) / kMicro) * kPi / 180.0;
  }
  const double r = std::remainder(a, 2.0 * kPi);
  return r <= -kPi ? r + 2.0 * kPi : r;
}

namespace {
Vec2 rotate_by(const Vec2& d, const Vec2& v) { return Vec2(d.x() * v.x() - d.y() * v.y(), d.y() * v.x() + d.x() * v.y()); }

/// A yaw rotation: (cos, sin), exact on the axes (yaws are path lengths over radii, never typed).
Vec2 yaw_direction(double a) {
  const double quarter = std::nearbyint(a / (0.5 * kPi));
  if (std::abs(a - quarter * 0.5 * kPi) < kAxisSnap) {
    switch (((static_cast<long>(quarter) % 4) + 4) % 4) {
      case 0: return Vec2(1.0, 0.0);
      case 1: return Vec2(0.0, 1.0);
      case 2: return Vec2(-1.0, 0.0);
      default: return Vec2(0.0, -1.0);
    }
  }
  return Vec2(std::cos(a), std::sin(a));
}

Vec2 rotate(double yaw, const Vec2& v) { return rotate_by(yaw_direction(yaw), v); }
}  // namespace

Vec2 unit_direction(double a) {
  if (const auto micro = micro_degrees(a)) return octant_direction(*micro);
  return yaw_direction(a);
}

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
