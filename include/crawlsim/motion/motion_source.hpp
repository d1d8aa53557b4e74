// SPDX-License-Identifier: MIT
#pragma once

#include <limits>
#include <memory>

#include "crawlsim/motion/body_state.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

/// @brief Where the body's motion comes from, handed to the simulation loop as data over time
/// (towr's base-motion holder is the model). The source is at one instant, "now" (the last
/// advance_to()); from now up to horizon() the body's motion is known, and the queries below
/// answer for any t in [now, horizon()] — the loop never steps past the horizon without
/// advancing the source. path_ahead() is the path the gait predicts from now.
///
/// Implemented by PrescribedMotion (Fig. 12's closed-form motions: the future is known, the
/// horizon infinite, the path ahead the profile itself). A source whose future is unknown (a
/// commanded moving mass) knows its motion up to its next control update and hands the gait an
/// ArcPrediction built from its current state.
class MotionSource {
 public:
  virtual ~MotionSource() = default;
  /// Back to t = 0 (a new run).
  virtual void reset() = 0;
  /// Moves the source to time t [s] (never earlier than now, never past horizon()) and returns
  /// the body state there.
  virtual BodyState advance_to(double t) = 0;
  /// The latest instant [s] up to which the motion is known now.
  virtual double horizon() const = 0;

  /// The body state at t ∈ [now, horizon()].
  virtual BodyState state_at(double t) const = 0;
  /// The body frame B's pose in W at t [m, rad].
  virtual Pose2 pose_at(double t) const = 0;
  /// The CoM in W at t [m].
  virtual Vec2 com_at(double t) const = 0;
  /// The unit direction of the CoM velocity in W at t (at rest: the last direction of motion).
  virtual Vec2 heading_at(double t) const = 0;
  /// The CoM path length from t = 0 to t [m].
  virtual double distance_at(double t) const = 0;
  /// The mean CoM speed over [0, t] [m/s].
  virtual double mean_speed(double t) const { return t > 0.0 ? distance_at(t) / t : 0.0; }

  /// The path the gait predicts from (PathFrame's motion) at the current instant.
  virtual const MotionProfile& path_ahead() const = 0;
  /// The direction of motion in B at t = 0 [rad]: the start stance is laid out for it.
  virtual double start_crab_angle_B() const = 0;
  /// Counts the changes of velocity so far (paper Sec. 3.1, S0: "if the velocity has changed,
  /// the other legs are considered for lifting in sequence of priority"): it increases when the
  /// body's twist departs from the constant twist of the previous revision. 0 for ever for a
  /// motion of constant twist.
  virtual long twist_revision() const { return 0; }
  /// Whether the motion is over at t (a command at its end, the body at rest on it): the run
  /// then ends there, as at its duration. Never for Fig. 12's profiles.
  virtual bool at_end(double /*t*/) const { return false; }
};

/// @brief The paper's prescribed motions (Sec. 5, Fig. 12) as a motion source: the body
/// follows the profile exactly, at its speed from t = 0, and the path ahead is the profile.
class PrescribedMotion final : public MotionSource {
 public:
  PrescribedMotion(const MotionSpec& spec, const Vec2& com_B, double com_height_m);
  void reset() override {}
  BodyState advance_to(double t) override { return state_at(t); }
  double horizon() const override { return std::numeric_limits<double>::infinity(); }

  BodyState state_at(double t) const override;
  Pose2 pose_at(double t) const override { return profile_->body_pose(profile_->path_length(t)); }
  Vec2 com_at(double t) const override { return profile_->com_W(profile_->path_length(t)); }
  Vec2 heading_at(double t) const override { return profile_->tangent_W(profile_->path_length(t)); }
  double distance_at(double t) const override { return profile_->path_length(t); }
  /// The motion's speed exactly (distance / t would round: 0.29999999999999993).
  double mean_speed(double t) const override { return t > 0.0 ? profile_->speed() : 0.0; }

  const MotionProfile& path_ahead() const override { return *profile_; }
  double start_crab_angle_B() const override { return profile_->crab_angle_B(0.0); }
  const MotionProfile& profile() const { return *profile_; }

 private:
  std::unique_ptr<MotionProfile> profile_;
  double com_height_m_;
};

}  // namespace crawlsim
