// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The guard's rehearsal (docs/model.md, "Body-motion planner"): the run ahead, simulated
/// on copies of the moving mass and the gait, to see whether the body can go on for a while and
/// then stop without a fall. Everything in a run is deterministic, so the run itself does what
/// its rehearsal did for as long as the planner does not change course.

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/sim/gait_policy.hpp"
#include "crawlsim/sim/sim_state.hpp"

namespace crawlsim {

class Terrain;

/// @brief What a rehearsal asks: from the state the planner sees now, (shift the body,) set the
/// reference clock's rate target to `rate` and go on until `until_s`.
struct RehearsalPlan {
  double rate = 1.0;        ///< CommandedMotion::set_progress_target
  double until_s = 0.0;     ///< [s]
  double duration_s = 0.0;  ///< the run's duration [s]: reaching it (or the command's end) holds
  /// A body shift to rehearse first (CommandedMotion::shift_by): offset [m] and duration [s].
  std::optional<std::pair<Vec2, double>> shift;
  /// A stop (rate 0) rehearsed with the guard's resumption (sim/motion_guard.hpp): at the first
  /// check (every kReplanPeriod from the start) at which a leg has landed since the start, none
  /// is in the air and no shift moves the body, the rates of kGuardRates above 0 are rehearsed
  /// for kRehearsalHorizon in turn; the plan holds there when one does (the run's guard will
  /// then resume with the same rehearsals). Not after the body has stood kShiftIdleTicks - 1
  /// control ticks at rest (the guard may shift it next): then the plan goes on to `until_s`.
  bool resume = false;
};

/// @brief How a rehearsal ended: held (`until_s`, the run's duration or the command's end
/// reached, every check of the stability monitor passed) or not, when, and why not.
struct RehearsalOutcome {
  bool held = false;
  double t_end = 0.0;   ///< [s]
  std::string failure;  ///< Failure::reason() or "no rest by …"
};

/// Rehearses `plan` from `state` (as the loop has it after the gait acted at state.t, before it
/// advances), on copies of `source` and `policy`; `robot` and `terrain` (may be null) as the
/// run's.
RehearsalOutcome rehearse(const RobotModel& robot, const CommandedMotion& source, const GaitPolicy& policy,
                          const SimState& state, const GaitParams& gait, const Terrain* terrain,
                          const RehearsalPlan& plan);

}  // namespace crawlsim
