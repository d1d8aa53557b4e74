// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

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

  /// The reference at t and the controller's output held over the current period.
  ReferenceSample reference_at(double t) const { return reference_.at(t); }
  const ControlOutput& control() const { return held_; }
  /// Controller periods so far whose force or torque the limits cut.
  long limited_periods() const { return limited_periods_; }
  const MovingMass& body() const { return body_; }

 private:
  double period_start(long k) const { return static_cast<double>(k) * controller_.params().period_s; }
  void begin_period();
  void predict();

  const MotionReference& reference_;
  MovingMass body_;
  ImpedanceController controller_;
  Vec2 com_B_;
  double com_height_m_;
  double start_crab_B_ = 0.0;
  Vec2 start_heading_W_{1.0, 0.0};

  long k_ = 0;              ///< the current controller period: [k·T, (k + 1)·T)
  BodyState period_state_;  ///< the body at k·T
  double period_distance_ = 0.0;  ///< CoM path length at k·T [m]
  ControlOutput held_;
  long limited_periods_ = 0;
  double now_ = 0.0;
  Vec2 heading_W_{1.0, 0.0};
  std::unique_ptr<ArcPrediction> ahead_;
};

}  // namespace crawlsim
