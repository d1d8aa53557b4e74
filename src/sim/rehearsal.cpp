// SPDX-License-Identifier: MIT
#include "crawlsim/sim/rehearsal.hpp"

#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/sim/simulator.hpp"

namespace crawlsim {

RehearsalOutcome rehearse(const RobotModel& robot, const CommandedMotion& source, const GaitPolicy& policy,
                          const SimState& state, const GaitParams& gait, const Terrain* terrain,
                          const RehearsalPlan& plan) {
  CommandedMotion motion(source);
  std::unique_ptr<GaitPolicy> copy = policy.clone_for(motion);
  if (!copy) return {false, state.t, "the gait cannot be rehearsed"};
  SimOptions o;
  o.record = false;
  o.actuators = false;
  if (terrain) o.terrain = std::shared_ptr<const Terrain>(terrain, [](const Terrain*) {});
  Simulator sim(robot, motion, plan.duration_s, gait, o);
  sim.continue_with(std::move(copy));
  SimState s = state;
  if (plan.shift) motion.shift_by(plan.shift->first, plan.shift->second);
  motion.set_progress_target(plan.rate);
  sim.advance(s);
  while (!s.finished) {
    if (s.t >= plan.until_s) return {true, s.t, {}};
    sim.step(s);
  }
  const RunResult r = sim.take_result();
  return {r.success, r.end_time, r.failure_reason};
}

}  // namespace crawlsim
