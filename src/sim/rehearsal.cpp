// SPDX-License-Identifier: MIT
#include "crawlsim/sim/rehearsal.hpp"

#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/sim/body_planner.hpp"
#include "crawlsim/sim/simulator.hpp"

namespace crawlsim {

namespace {

class ResumeProbe final : public BodyPlanner {
 public:
  ResumeProbe(const RobotModel& robot, const CommandedMotion& motion, const SimState& at, const GaitParams& gait,
              const Terrain* terrain, double duration_s)
      : robot_(robot), motion_(motion), gait_(gait), terrain_(terrain), duration_s_(duration_s),
        next_check_(at.t + kReplanPeriod), last_lift_(at.transfer ? at.transfer->t_lift : -1.0),
        lifts_(at.transfer ? 1 : 0) {}

  std::optional<PlannerIntervention> plan(const SimState& s, const GaitAction&, const GaitPolicy& policy) override {
    if (resumed || gave_up_) return std::nullopt;
    const bool in_air = s.transfer.has_value();
    if (in_air && s.transfer->t_lift != last_lift_) {
      ++lifts_;
      last_lift_ = s.transfer->t_lift;
    }
    if (!in_air && lifts_ > 0 && !motion_.shifting(s.t) && s.t + kEventTimeSlack >= next_check_) {
      next_check_ = s.t + kReplanPeriod;
      for (double rate : kGuardRates)
        if (rate > 0.0 && rehearse(robot_, motion_, policy, s, gait_, terrain_, {rate, s.t + kRehearsalHorizon, duration_s_}).held) {
          resumed = true;
          return std::nullopt;
        }
    }
    const Eigen::Vector3d& v = s.body.v_com_W;
    if (!in_air && s.tick_due && Vec2(v.x(), v.y()).norm() < kStoppedSpeed && ++rest_ticks_ >= kShiftIdleTicks - 1)
      gave_up_ = true;
    return std::nullopt;
  }
  bool resumed = false;

 private:
  const RobotModel& robot_;
  const CommandedMotion& motion_;
  const GaitParams& gait_;
  const Terrain* terrain_;
  double duration_s_, next_check_, last_lift_;
  int lifts_, rest_ticks_ = 0;
  bool gave_up_ = false;
};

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
  std::optional<ResumeProbe> probe;
  if (plan.resume) o.planner = &probe.emplace(robot, motion, state, gait, terrain, plan.duration_s);
  Simulator sim(robot, motion, plan.duration_s, gait, o);
  sim.continue_with(std::move(copy));
  SimState s = state;
  if (plan.shift) motion.shift_by(plan.shift->first, plan.shift->second);
  motion.set_progress_target(plan.rate);
  sim.advance(s);
  while (!s.finished) {
    if (s.t >= plan.until_s || (probe && probe->resumed)) return {true, s.t, {}};
    sim.step(s);
  }
  const RunResult r = sim.take_result();
  return {r.success, r.end_time, r.failure_reason};
}

}  // namespace crawlsim
