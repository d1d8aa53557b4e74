// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <memory>
#include <optional>

#include "crawlsim/motion/arc_prediction.hpp"
#include "crawlsim/motion/impedance_controller.hpp"
#include "crawlsim/motion/motion_source.hpp"
#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// @brief Paper Fig. 1 in the loop: a commanded reference, the impedance controller's wrench
/// (held for one controller period), the moving mass it drives, and the body velocity that
/// results — from rest at the start stance. The gait gets only the CoM location and velocity
/// (Sec. 1): the path ahead is the ArcPrediction of the current state (a body at rest is
/// predicted creeping along its last heading; curvatures cut as core/tolerances.hpp says).
/// The motion is known up to the end of the current controller period (the horizon).
class CommandedMotion final : public MotionSource {
 public:
  /// The reference must start at the robot's start pose (CoM at com_B, yaw 0) and outlive this.
  CommandedMotion(const RobotModel& robot, const MotionReference& reference);

  void reset() override;
  BodyState advance_to(double t) override;
  double horizon() const override { return period_start(k_ + 1); }

  BodyState state_at(double t) const override;
  Pose2 pose_at(double t) const override;
  Vec2 com_at(double t) const override;
  Vec2 heading_at(double t) const override;
  double distance_at(double t) const override;
  const MotionProfile& path_ahead() const override { return *ahead_; }
  double start_crab_angle_B() const override { return start_crab_B_; }
  /// Increases when the body's velocity departs from the revision's predicted arc by more than
  /// kTwistChange [m/s] or its yaw rate by more than kYawRateChange [rad/s].
  long twist_revision() const override { return revision_; }
  /// The reference clock past the command's end, the body slower than kStoppedSpeed and within
  /// kRestLead of the reference.
  bool at_end(double t) const override;

  /// The reference as the controller tracks it at t ∈ [now, horizon]: the commanded one at the
  /// reference clock τ(t), its twist scaled by the progress rate (its acceleration by its square).
  ReferenceSample reference_at(double t) const;
  /// The command itself at the reference clock τ(t), unscaled (what it asks for there).
  ReferenceSample commanded_at(double t) const;
  /// The command at time t as if followed on schedule (no planner): the commanded distance.
  ReferenceSample on_schedule_at(double t) const { return reference_.at(t); }
  /// The body-motion planner's command (paper's future work: a limiter): the reference clock
  /// runs at `rate` ∈ [0, 1] of real time — 0 holds the reference where it is and the body comes
  /// to rest there, 1 follows the command. The rate moves towards it from the next controller
  /// period on: falling, so that the reference's speed falls at a_b = a_max/2 along its own ramp;
  /// rising, by a_b·T/|v_command| per period (a_b more than the command's own acceleration).
  void set_progress_target(double rate);
  double progress_rate() const { return rate_; }
  /// A body shift (a discontinuous gait phase): from the next controller period on, the
  /// reference moves by `offset_W` [m] rest to rest (smoothstep, in `duration_s`) and keeps
  /// the offset after it — the command goes on from where the shift put the body.
  void shift_by(const Vec2& offset_W, double duration_s);
  /// True while a shift moves the reference at t.
  bool shifting(double t) const { return t < shift_end_; }
  /// The reference clock τ at t ∈ [now, horizon] [s] (t itself while the rate stays 1).
  double reference_clock(double t) const { return tau_ + rate_ * std::max(0.0, t - period_start(k_)); }
  /// When the reference comes to rest for good, on its own clock [s] (+inf: never).
  double reference_end() const { return reference_.end_time(); }
  double progress_target() const { return rate_target_; }
  /// The deceleration [m/s²] the rate ramp allows: half the controller's a_max.
  double braking_deceleration() const { return 0.5 * controller_.params().max_acceleration_mps2; }
  const ControlOutput& control() const { return held_; }
  /// Controller periods so far whose force or torque the limits cut.
  long limited_periods() const { return limited_periods_; }
  const MovingMass& body() const { return body_; }

 private:
  double period_start(long k) const { return static_cast<double>(k) * controller_.params().period_s; }
  void begin_period();
  void predict();
  void revise(const BodyState& b, double t);

  const MotionReference& reference_;
  MovingMass body_;
  ImpedanceController controller_;
  Vec2 com_B_;
  double com_height_m_;
  double start_crab_B_ = 0.0;
  Vec2 start_heading_W_{1.0, 0.0};

  long k_ = 0;              ///< the current controller period: [k·T, (k + 1)·T)
  double tau_ = 0.0;        ///< the reference clock at k·T [s]
  double rate_ = 1.0, rate_target_ = 1.0;  ///< dτ/dt over the period, and where it goes
  Vec2 offset_from_W_{0.0, 0.0}, offset_to_W_{0.0, 0.0};  ///< the reference's shift [m]
  double shift_start_ = 0.0, shift_end_ = 0.0;            ///< [s]
  BodyState period_state_;  ///< the body at k·T
  double period_distance_ = 0.0;  ///< CoM path length at k·T [m]
  ControlOutput held_;
  long limited_periods_ = 0;
  double now_ = 0.0;
  Vec2 heading_W_{1.0, 0.0};
  std::optional<ArcPrediction> ahead_;  ///< assigned in place: path_ahead() stays one object
  double rate_dot_ = 0.0;               ///< the rate's change over the period [1/s], fed forward
  double revision_speed_ = 0.0, revision_yaw_rate_ = 0.0;  ///< the body's twist at the last revision
  long revision_ = 0;
  std::optional<ArcPrediction> revision_arc_;  ///< the prediction made at the last revision
};

/// How far [m] a foot of `robot` can be from where a constant-twist prediction puts it at the
/// end of the longest transfer T (the largest area diameter plus 2h, at the foot speed), when
/// the body accelerates at its bound: ½·(a_max + c·v_max/m + α_max·r)·T², r the farthest area
/// vertex from the CoM, v_max 2 m/s. The guard's body shifts keep every foot this far inside
/// its area (SimOptions::gait_reach_margin can make a gait plan with it too).
double transfer_deviation_bound(const RobotModel& robot);
/// The CoM's part of it, ½·(a_max + c·v_max/m)·T² [m]: the guard's body shifts keep the CoM
/// this far inside the support triangle (SimOptions::gait_support_margin can raise a gait's
/// safety margin by it).
double com_deviation_bound(const RobotModel& robot);

}  // namespace crawlsim
