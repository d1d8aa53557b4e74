// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/sim/body_planner.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/sim/stability_monitor.hpp"

namespace crawlsim {

struct KernelAreas;


/// @brief The run-time guard of a commanded motion (docs/model.md, "Body-motion planner"): the
/// room ahead is the smallest kinematic margin of the stance feet along the predicted path and
/// the CoM's distance to the support boundary; the body's stopping distance is the reference's
/// lead over the CoM plus v²/(2·a_b) + v·(2/ω + 2·T) + kGuardMargin with v = max(|v_body|,
/// |v_ref|) (a_b the source's braking deceleration, fed forward to the controller; ω its
/// natural frequency: v·2/ω bounds the body's lag behind a braking reference with room to
/// spare; T its period). Conservative: it stops early rather than late. It stops the body (the reference clock held, CommandedMotion::set_progress_target)
/// when the room is within the stopping distance and either a leg is in the air — the margins
/// would run out before it lands — or the gait found no leg to lift at this tick; it resumes
/// once a leg has landed since the stop and the room exceeds the stopping distance at the
/// commanded speed.
class MotionGuard final : public BodyPlanner {
 public:
  /// The robot and the source (and the terrain, when given) must outlive the guard.
  MotionGuard(const RobotModel& robot, CommandedMotion& source, const GaitParams& gait, const Terrain* terrain = nullptr);
  ~MotionGuard() override;
  void reset() override;
  std::optional<PlannerIntervention> plan(const SimState& state, const GaitAction& gait) override;

 private:
  /// The smallest margin ahead [m] and the leg it belongs to (none: the support boundary).
  std::pair<double, std::optional<LegId>> room(const SimState& state) const;
  /// How far the body may travel from t on when the reference clock is held now [m], the
  /// reference moving at `ref_speed`.
  double stopping_distance(double t, double ref_speed) const;

  const RobotModel& robot_;
  CommandedMotion& source_;
  StabilityMonitor monitor_;
  double arc_step_;
  std::shared_ptr<const KernelAreas> areas_;
  bool stopped_ = false;
  int lifts_seen_ = 0, landings_at_stop_ = 0;
  double last_lift_t_ = -1.0;  ///< the lift instant of the last transfer seen [s]
};

}  // namespace crawlsim
