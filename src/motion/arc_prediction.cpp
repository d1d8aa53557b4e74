// SPDX-License-Identifier: MIT
#include "crawlsim/motion/arc_prediction.hpp"

#include <cmath>

#include "crawlsim/core/direction.hpp"

namespace crawlsim {

namespace {

/// κ = (v × a)/|v|³ of the CoM path [1/m], positive to the left.
double path_curvature(const BodyState& b) {
  const Vec2 v(b.v_com_W.x(), b.v_com_W.y());
  const double speed = v.norm();
  return (v.x() * b.a_com_W.y() - v.y() * b.a_com_W.x()) / (speed * speed * speed);
}

MotionSpec arc_spec(const BodyState& b) {
  const Vec2 v(b.v_com_W.x(), b.v_com_W.y());
  const double speed = v.norm();
  const double kappa = path_curvature(b);
  MotionSpec spec;
  spec.speed = speed;
  spec.crab_angle = std::atan2(v.y(), v.x()) - b.yaw;
  if (kappa != 0.0) {
    spec.type = b.yaw_rate == 0.0 ? MotionType::CrabTurn : MotionType::Turn;
    spec.radius = 1.0 / std::abs(kappa);
    spec.direction = kappa > 0.0 ? 1 : -1;
  }
  return spec;
}

}  // namespace

ArcPrediction::ArcPrediction(const BodyState& b, double t0, double s0, const Vec2& com_B)
    : MotionProfile(arc_spec(b), com_B), t0_(t0), s0_(s0), com0_W_(b.com_W.x(), b.com_W.y()),
      u0_W_(Vec2(b.v_com_W.x(), b.v_com_W.y()).normalized()), heading0_(std::atan2(u0_W_.y(), u0_W_.x())),
      yaw0_(b.yaw) {
  kappa_ = path_curvature(b);
  yaw_per_m_ = b.yaw_rate / spec_.speed;
}

Vec2 ArcPrediction::com_W(double s) const {
  const double sigma = s - s0_;
  if (kappa_ == 0.0) return com0_W_ + sigma * u0_W_;
  const Vec2 n0(-u0_W_.y(), u0_W_.x());
  const double turn = kappa_ * sigma;
  return com0_W_ + (std::sin(turn) / kappa_) * u0_W_ + (2.0 * std::sin(0.5 * turn) * std::sin(0.5 * turn) / kappa_) * n0;
}

Vec2 ArcPrediction::tangent_W(double s) const {
  if (kappa_ == 0.0) return u0_W_;
  return unit_direction(heading0_ + kappa_ * (s - s0_));
}

double ArcPrediction::yaw(double s) const { return yaw0_ + yaw_per_m_ * (s - s0_); }

double ArcPrediction::crab_angle_B(double s) const {
  return heading0_ + kappa_ * (s - s0_) - yaw(s);
}

}  // namespace crawlsim
