// SPDX-License-Identifier: MIT
#include "crawlsim/sim/rehearsal.hpp"

#include "crawlsim/core/format.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/sim/simulator.hpp"

namespace crawlsim {

namespace {

bool at_rest(const CommandedMotion& m, const SimState& s) {
  const BodyState b = m.state_at(s.t);
  return !s.transfer && m.progress_rate() == 0.0 && Vec2(b.v_com_W.x(), b.v_com_W.y()).norm() < kStoppedSpeed &&
         (m.reference_at(s.t).com_W - m.com_at(s.t)).norm() < kGuardMargin;
}

}  // namespace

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
  Simulator sim(robot, motion, plan.duration, gait, o);
  sim.continue_with(std::move(copy));
  SimState s = state;
  if (plan.resume) motion.set_progress_target(1.0);
  sim.advance(s);
  bool braking = false;
  while (!s.finished) {
    if (!braking && s.t >= plan.brake_at) {
      motion.set_progress_target(0.0);
      braking = true;
    }
    if (braking && at_rest(motion, s)) return {true, s.t, {}};
    if (s.t > plan.limit) return {false, s.t, "no rest by " + format_double(plan.limit, "%.2f") + " s"};
    sim.step(s);
  }
  const RunResult r = sim.take_result();
  return {r.success, r.end_time, r.failure_reason};
}

}  // namespace crawlsim
