// SPDX-License-Identifier: MIT
#include "crawlsim/sim/periodic_gait_policy.hpp"

#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

PeriodicGaitPolicy::PeriodicGaitPolicy(const RobotModel& robot, const MotionProfile& motion, const GaitParams& params,
                                       const Terrain* terrain)
    : plan_(robot, motion, params), terrain_(terrain) {}

std::optional<Failure> PeriodicGaitPolicy::start(SimState& state) {
  if (!plan_.feasible()) return Failure{FailureKind::PeriodicInfeasible, std::nullopt, plan_.why_infeasible(), false};
  state.feet_W = plan_.initial_feet();
  for (LegId leg : kAllLegs)
    if (terrain_ && terrain_->forbidden(state.foot_W(leg)))
      return Failure{FailureKind::PeriodicForbidden, leg, {}, false};
  return std::nullopt;
}

GaitAction PeriodicGaitPolicy::act(const SimState& state) {
  GaitAction a;
  if (!state.scheduled_lift) return a;
  const LegId leg = *state.scheduled_lift;
  if (state.transfer) {
    a.failure = Failure{FailureKind::PeriodicTwoInAir, leg, {}, false};
    return a;
  }
  a.lift = LiftCommand{leg, plan_.foothold_at(leg, state.t + (1.0 - plan_.duty_factor()) * plan_.period())};
  return a;
}

Wakeup PeriodicGaitPolicy::next_wakeup(const SimState& state, double horizon) const {
  Wakeup w{horizon, std::nullopt};
  for (LegId leg : kAllLegs) {
    if (!state.in_contact(leg)) continue;
    const double tl = plan_.next_lift(leg, state.t);
    if (tl < w.t) w = Wakeup{tl, leg};
  }
  return w;
}

double PeriodicGaitPolicy::touchdown_slack() const { return kPeriodicScheduleSlack; }

nlohmann::json PeriodicGaitPolicy::summary() const {
  return nlohmann::json{{"duty_factor", plan_.duty_factor()}, {"period", plan_.period()}, {"stride", plan_.stride()},
                        {"stroke", plan_.stroke()}, {"chord", plan_.chord()}};
}

}  // namespace crawlsim
