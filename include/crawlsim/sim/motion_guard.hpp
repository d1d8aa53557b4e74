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


/// @brief The run-time guard of a commanded motion (docs/model.md, "Body-motion planner").
/// Room: the smallest kinematic margin of the stance feet along the predicted path, and the
/// CoM's distance to the support boundary. Stopping distance: the reference's lead over the
/// CoM plus v²/(2·a_b) + v·(2/ω + 2·T) + kGuardMargin, v = max(|v_body|, |v_ref|), a_b the
/// source's braking deceleration (fed forward to the controller), ω the controller's natural
/// frequency (v·2/ω bounds the body's lag behind a braking reference, with room to spare), T
/// its period — conservative: it stops early rather than late.
/// Stop (the reference clock held, CommandedMotion::set_progress_target) when the room is
/// within the stopping distance and a leg is in the air (the margins would run out before it
/// lands) or the gait lifted no leg at this tick. Resume once a leg has landed since the stop
/// and the room exceeds the stopping distance from rest by kGuardMargin. Shift once per stop
/// (sim/body_shift.hpp) when the body has stood kShiftIdleTicks ticks with no leg lifted.
class MotionGuard final : public BodyPlanner {
 public:
  /// The robot and the source (and the terrain, when given) must outlive the guard.
  /// `reach_margin_m` and `support_margin_m`: the margins the gait plans with (a body shift keeps
  /// every foot that far inside its area and the CoM that far inside the support triangle).
  MotionGuard(const RobotModel& robot, CommandedMotion& source, const GaitParams& gait, const Terrain* terrain = nullptr,
              double reach_margin_m = 0.0, double support_margin_m = 0.0);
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
  /// A body shift when the body has stood still this long with no leg lifted.
  std::optional<PlannerIntervention> shift(const SimState& state);

  double reach_margin_m_, support_margin_m_;
  bool stopped_ = false;
  bool shifted_ = false;  ///< a shift since the stop
  int idle_ticks_ = 0;    ///< ticks stopped at rest with no lift
  int lifts_seen_ = 0, landings_at_stop_ = 0;
  double last_lift_t_ = -1.0;  ///< the lift instant of the last transfer seen [s]
};

}  // namespace crawlsim
