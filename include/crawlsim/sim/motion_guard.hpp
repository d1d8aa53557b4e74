// SPDX-License-Identifier: MIT
#pragma once

#include <limits>
#include <memory>

#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/sim/body_planner.hpp"
#include "crawlsim/sim/rehearsal.hpp"
#include "crawlsim/core/tolerances.hpp"

namespace crawlsim {

struct KernelAreas;


/// @brief The run-time guard of a commanded motion (docs/model.md, "Body-motion planner"): a
/// receding-horizon planner over the reference clock's rate. Every kReplanPeriod it rehearses
/// (sim/rehearsal.hpp) the next kRehearsalHorizon at each rate of kGuardRates (1, ¾, ½, ⅜, ¼, ⅛, 0)
/// in turn and sets the first that holds; when none holds, the last plan that did goes on until
/// its horizon, then the body stops. Rate 0 is rehearsed with the resumption that may follow it
/// (RehearsalPlan::resume). A stopped body resumes only once a leg has landed since the stop; it
/// shifts (sim/body_shift.hpp; up to kMaxShiftsPerStop per stop) when it has stood at rest
/// kShiftIdleTicks control ticks without resuming. Every change is a planner event.
class MotionGuard final : public BodyPlanner {
 public:
  /// The robot and the source (and the terrain, when given) must outlive the guard.
  /// `reach_margin_m` and `support_margin_m`: the margins the gait plans with (a body shift keeps
  /// every foot that far inside its area and the CoM that far inside the support triangle).
  MotionGuard(const RobotModel& robot, CommandedMotion& source, const GaitParams& gait, const Terrain* terrain = nullptr,
              double reach_margin_m = 0.0, double support_margin_m = 0.0,
              double run_duration_s = std::numeric_limits<double>::infinity());
  ~MotionGuard() override;
  void reset() override;
  std::optional<PlannerIntervention> plan(const SimState& state, const GaitAction& gait,
                                          const GaitPolicy& policy) override;

 private:
  /// The stance legs by rising kinematic margin at state.t: along the body's predicted path,
  /// or, for a body at rest that is commanded to move, along the command's direction.
  std::vector<LegId> legs_by_margin(const SimState& state) const;

  /// Rehearses from `state` at reference-clock rate `rate` for kRehearsalHorizon.
  RehearsalOutcome rehearse_from(const SimState& state, const GaitPolicy& policy, double rate) const;
  /// Sets the rate target; the event that says so, when it changed.
  std::optional<PlannerIntervention> change_rate(double rate, int landings, const std::string& why);
  /// A body shift when the stopped body has stood at rest kShiftIdleTicks ticks.
  std::optional<PlannerIntervention> shift(const SimState& state, const GaitPolicy& policy);
  /// The shift that frees `leg` with these margins [m], if there is one and its rehearsal holds.
  std::optional<PlannerIntervention> try_shift(const SimState& state, const GaitPolicy& policy, LegId leg, double reach_m,
                                               double support_m);

  const RobotModel& robot_;
  CommandedMotion& source_;
  double arc_step_;
  std::shared_ptr<const KernelAreas> areas_;
  GaitParams gait_;
  const Terrain* terrain_;
  double reach_margin_m_, support_margin_m_;
  double run_duration_s_;  ///< rehearsals end there, as the run does [s]
  double rate_ = 1.0;           ///< the reference clock's rate target now
  double next_check_ = 0.0;     ///< the next rehearsal [s]
  double verified_until_ = 0.0;  ///< the last rehearsal that held covers the run until here [s]
  int blocked_ticks_ = 0;       ///< ticks stopped at rest, since the stop or the last shift
  int shifts_ = 0;              ///< shifts since the stop
  int lifts_seen_ = 0, landings_at_stop_ = 0;
  double last_lift_t_ = -1.0;  ///< the lift instant of the last transfer seen [s]
};

}  // namespace crawlsim
