// SPDX-License-Identifier: MIT
#include "crawlsim/sim/free_gait_policy.hpp"

#include <algorithm>

#include "crawlsim/sim/periodic_gait_policy.hpp"

namespace crawlsim {

FreeGaitPolicy::FreeGaitPolicy(const RobotModel& robot, const MotionSource& motion, const GaitParams& params,
                               KernelKind kernel, const Terrain* terrain)
    : motion_(motion), generator_(robot, motion.path_ahead(), params, kernel, terrain),
      control_period_(params.control_period) {}

FreeGaitPolicy::FreeGaitPolicy(const FreeGaitPolicy& other, const MotionSource& motion)
    : motion_(motion), generator_(other.generator_), control_period_(other.control_period_) {
  generator_.follow(motion.path_ahead());
}

std::unique_ptr<GaitPolicy> FreeGaitPolicy::clone_for(const MotionSource& motion) const {
  return std::unique_ptr<GaitPolicy>(new FreeGaitPolicy(*this, motion));
}

GaitAction FreeGaitPolicy::act(const SimState& state) {
  GaitAction a;
  if (!state.tick_due || state.transfer) return a;
  a.decisions = generator_.tick(state.t, state.feet_W, motion_.path_ahead(), motion_.twist_revision());
  if (!a.decisions.empty() && a.decisions.back().found)
    a.lift = LiftCommand{a.decisions.back().lt, a.decisions.back().foothold_W};
  return a;
}

Wakeup FreeGaitPolicy::next_wakeup(const SimState& state, double horizon) const {
  return Wakeup{std::min(tick_instant(state.tick, control_period_), horizon), std::nullopt};
}

std::unique_ptr<GaitPolicy> make_gait_policy(const RobotModel& robot, const MotionSource& motion,
                                             const GaitParams& params, KernelKind kernel, const Terrain* terrain) {
  if (params.mode == GaitMode::Periodic) return std::make_unique<PeriodicGaitPolicy>(robot, motion.path_ahead(), params, terrain);
  return std::make_unique<FreeGaitPolicy>(robot, motion, params, kernel, terrain);
}

}  // namespace crawlsim
