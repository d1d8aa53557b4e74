// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/motion/body_state.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

/// @brief The path ahead predicted from the body's current state alone — the gait
/// generator's inputs in the paper (Sec. 1: the CoM location and velocity) — as if the body
/// kept its speed, its path curvature and its yaw rate: the CoM on a circle of curvature
/// κ = (v × a)/|v|³ (a line when κ = 0) with heading changing by ψ' = ω/|v| per metre.
/// Fig. 12's three motions are such paths (crab: κ = ψ' = 0; normal turn: κ = ψ' = ±1/r;
/// crab turn: κ = ±1/r, ψ' = 0), so the prediction made from any instant of them is their
/// own future (tests compare them). Path length s counts from the prediction's instant t0 on,
/// continuing the source's: s(t) = s0 + |v|(t − t0).
class ArcPrediction final : public MotionProfile {
 public:
  /// From the state `b` at time t0 [s] and path length s0 [m]; `com_B` as for the profiles.
  /// The body must move (|v| > 0).
  ArcPrediction(const BodyState& b, double t0, double s0, const Vec2& com_B);

  Vec2 com_W(double s) const override;
  Vec2 tangent_W(double s) const override;
  double yaw(double s) const override;
  double yaw_rate_per_length() const override { return yaw_per_m_; }
  /// A line walked without turning (a body turning on a line is no translate).
  bool straight() const override { return kappa_ == 0.0 && yaw_per_m_ == 0.0; }
  double crab_angle_B(double s) const override;
  double path_length(double t) const override { return s0_ + speed() * (t - t0_); }
  double curvature() const { return kappa_; }  ///< κ [1/m], positive to the left

 private:
  double t0_, s0_;
  Vec2 com0_W_, u0_W_;  ///< CoM and unit velocity at t0
  double heading0_;     ///< direction of u0 [rad]
  double yaw0_;
  double kappa_, yaw_per_m_;
};

}  // namespace crawlsim
