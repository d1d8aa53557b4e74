// SPDX-License-Identifier: MIT
#include "crawlsim/sim/simulator.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/robot/eroded_reach.hpp"
#include "crawlsim/sim/recorders.hpp"
#include "crawlsim/statics/step_profile.hpp"

namespace crawlsim {

/// The records of one run: its gait policy, its result so far and the observers that write it.
struct Simulator::Run {
  std::unique_ptr<GaitPolicy> policy;
  RunResult out;
  long sample_index = 0;
  std::unique_ptr<ActuatorRecorder> actuators;
  std::unique_ptr<TimelineRecorder> timeline;
  std::unique_ptr<EventLog> events;
  std::vector<RunObserver*> observers;  ///< in this order: a sample's joint_limit events precede the next lift
};

Simulator::Simulator(const RobotModel& robot, const MotionSpec& motion, const GaitParams& gait, SimOptions options)
    : Simulator(robot, std::make_unique<PrescribedMotion>(motion, robot.com_B, robot.body.com_height_m), nullptr,
                motion.duration, gait, std::move(options)) {}

Simulator::Simulator(const RobotModel& robot, MotionSource& motion, double duration, const GaitParams& gait,
                     SimOptions options)
    : Simulator(robot, nullptr, &motion, duration, gait, std::move(options)) {}

Simulator::Simulator(const RobotModel& robot, std::unique_ptr<PrescribedMotion> owned, MotionSource* motion,
                     double duration, const GaitParams& gait, SimOptions options)
    : robot_(robot), owned_source_(std::move(owned)), source_(motion ? *motion : *owned_source_), duration_(duration),
      gait_(gait), options_(std::move(options)), areas_(std::make_shared<KernelAreas>(robot)),
      monitor_(robot, source_, options_.terrain.get()) {
  if (gait.mode == GaitMode::Periodic && std::isfinite(source_.horizon()))
    throw std::invalid_argument("Simulator: the periodic gait plans its schedule along a path known in advance; this "
                                "motion source knows its motion only up to its horizon");
  if (options_.gait_reach_margin > 0.0 || options_.gait_support_margin > 0.0) {
    gait_robot_ = with_eroded_reach(robot, options_.gait_reach_margin);
    gait_robot_->safety_margin += options_.gait_support_margin;
  }
  const bool forces = robot.body.mass_kg.has_value();
  if (options_.actuators && (forces || (options_.record && robot.has_three_dof_legs())))
    actuators_ = std::make_unique<ActuatorSampler>(robot, source_);
}

Simulator::~Simulator() = default;

PerLeg<FootInput> Simulator::foot_inputs(const SimState& s, double t) const {
  PerLeg<FootInput> in;
  for (LegId leg : kAllLegs) {
    in[leg].contact = s.contact[leg];
    in[leg].p_W = Eigen::Vector3d(s.feet_W[leg].x(), s.feet_W[leg].y(), 0.0);
  }
  if (s.transfer) {
    const StepProfile step(s.transfer->from_W, s.transfer->to_W, s.transfer->t_lift, robot_.transfer.clearance,
                           robot_.transfer.foot_speed);
    FootInput& f = in[s.transfer->leg];
    f.p_W = step.position_W(t);
    f.v_W = step.velocity_W(t);
  }
  return in;
}

SimState Simulator::start() {
  run_ = std::make_unique<Run>();
  Run& r = *run_;
  source_.reset();
  r.policy = make_gait_policy(gait_robot_ ? *gait_robot_ : robot_, source_, gait_, options_.kernel, options_.terrain.get());
  if (actuators_) {
    r.actuators = std::make_unique<ActuatorRecorder>(
        ActuatorPeaks(actuators_->has_forces(), actuators_->has_joints(), robot_.body.mass_kg.value_or(0.0),
                      robot_.body.com_height_m, options_.sample_period),
        [this](const RunEvent& e) { emit(e); });
    r.observers.push_back(r.actuators.get());
  }
  if (options_.record) {
    const double rows = duration_ / options_.sample_period + 2.0;
    r.timeline = std::make_unique<TimelineRecorder>(robot_, source_, monitor_, areas_, gait_.arc_sample_step,
                                                    actuators_.get(), options_.timeline_columns,
                                                    static_cast<std::size_t>(rows));
    r.events = std::make_unique<EventLog>();
    r.observers.push_back(r.timeline.get());
    r.observers.push_back(r.events.get());
  }
  for (RunObserver* o : options_.observers) r.observers.push_back(o);
  for (RunObserver* o : r.observers) o->on_start();
  if (options_.planner) options_.planner->reset();
  SimState s;
  s.body = source_.advance_to(0.0);
  s.feet_W = robot_.initial_feet_B(source_.start_crab_angle_B());
  for (LegId leg : kAllLegs) s.contact[leg] = true;
  r.out.periodic = r.policy->summary();
  r.out.min_margin = std::numeric_limits<double>::infinity();
  if (auto f = r.policy->start(s)) {
    fail(s, 0.0, *f);
    return s;
  }
  r.out.min_longitudinal_margin = std::numeric_limits<double>::infinity();
  if (auto v = monitor_.violation(s, 0.0)) fail(s, 0.0, *v);
  return s;
}

void Simulator::continue_with(std::unique_ptr<GaitPolicy> policy) {
  run_ = std::make_unique<Run>();
  run_->policy = std::move(policy);
  run_->out.min_margin = std::numeric_limits<double>::infinity();
  run_->out.min_longitudinal_margin = std::numeric_limits<double>::infinity();
}

Simulator::Run& Simulator::current() {
  if (!run_) throw std::logic_error("Simulator: no run under way (call start() first)");
  return *run_;
}

void Simulator::step(SimState& s) {
  if (s.finished) return;
  plan(s);
  if (!s.finished) advance(s);
}

void Simulator::plan(SimState& s) {
  Run& r = current();
  if (s.finished) return;
  GaitAction a;
  if (options_.time_decisions) {
    const auto t0 = std::chrono::steady_clock::now();
    a = r.policy->act(s);
    const auto t1 = std::chrono::steady_clock::now();
    if (!a.decisions.empty()) {
      const double us = std::chrono::duration<double, std::micro>(t1 - t0).count() / a.decisions.size();
      r.out.decision_us.insert(r.out.decision_us.end(), a.decisions.size(), us);
    }
  } else {
    a = r.policy->act(s);
  }
  r.out.decisions += static_cast<int>(a.decisions.size());
  for (const FootholdDecision& d : a.decisions) emit(DecisionEvent{&d});
  if (!a.decisions.empty()) s.terrain_blocked = !a.decisions.back().found && a.decisions.back().blocked_by_terrain;
  s.scheduled_lift.reset();
  if (a.failure) {
    fail(s, s.t, *a.failure);
    return;
  }
  if (a.lift) lift(s, *a.lift);
  if (options_.planner)
    if (auto i = options_.planner->plan(s, a, *r.policy))
      emit(PlannerEvent{s.t, i->action, i->reason});
}

void Simulator::advance(SimState& s) {
  Run& r = current();
  if (s.finished) return;
  const double t = s.t;
  r.out.min_longitudinal_margin = std::min(r.out.min_longitudinal_margin, monitor_.longitudinal_margin(s, t));
  if (auto v = monitor_.violation(s, t)) {
    fail(s, t, *v);
    return;
  }
  r.out.min_margin = std::min(r.out.min_margin, monitor_.margin(s, t));
  const Wakeup w = r.policy->next_wakeup(s, std::min(duration_, source_.horizon()));
  double t_end = w.t;
  std::optional<LegId> lift_leg = w.leg;
  const bool touchdown = s.transfer && s.transfer->t_touchdown <= t_end + r.policy->touchdown_slack();
  if (touchdown) {
    if (lift_leg && s.transfer->t_touchdown < t_end) lift_leg.reset();
    t_end = std::max(t, s.transfer->t_touchdown);
  }
  if (monitor_.violation(s, t_end)) {
    const double hi = monitor_.first_violation(s, t, t_end);
    fail(s, hi, *monitor_.violation(s, hi));
    return;
  }
  sample_until(s, t_end - kSampleTimeSlack);
  r.out.min_longitudinal_margin = std::min(r.out.min_longitudinal_margin, monitor_.longitudinal_margin(s, t_end));
  s.t = t_end;
  s.body = source_.advance_to(s.t);
  if (touchdown) {
    land(s);
    if (s.finished) return;
  }
  if (lift_leg && s.t < duration_) s.scheduled_lift = lift_leg;
  if (s.t >= duration_ || (!s.transfer && source_.at_end(s.t))) {
    succeed(s, std::min(s.t, duration_));
    return;
  }
  s.tick_due = s.t >= tick_instant(s.tick, gait_.control_period);
  if (s.tick_due) ++s.tick;
}

void Simulator::lift(SimState& s, const LiftCommand& cmd) {
  Run& r = *run_;
  const double travel = (cmd.to_W - s.feet_W[cmd.leg]).norm();
  s.transfer = Transfer{cmd.leg, s.feet_W[cmd.leg], cmd.to_W, s.t, s.t + robot_.transfer.duration(travel)};
  s.contact[cmd.leg] = false;
  r.out.transfers += 1;
  r.out.sequence.push_back(cmd.leg);
  emit(LiftEvent{s.t, cmd.leg, s.transfer->from_W, s.transfer->to_W, s.transfer->t_touchdown});
}

void Simulator::land(SimState& s) {
  const Transfer tr = *s.transfer;
  s.transfer.reset();
  s.feet_W[tr.leg] = tr.to_W;
  if (auto f = monitor_.landing(tr, s.t, run_->policy->forbidden_landing())) {
    fail(s, s.t, *f);
    return;
  }
  s.contact[tr.leg] = true;
  emit(TouchdownEvent{s.t, tr.leg, tr.to_W});
}

void Simulator::sample_until(const SimState& s, double t_end) {
  Run& r = *run_;
  if (r.observers.empty()) return;
  const auto next = [&] { return static_cast<double>(r.sample_index) * options_.sample_period; };
  while (next() <= t_end + kSampleTimeSlack && next() <= duration_ + kSampleTimeSlack) {
    const double t = next();
    std::optional<ActuatorSample> a;
    if (actuators_) a = actuators_->sample(t, foot_inputs(s, t));
    const RunSample sample{t, s, a ? &*a : nullptr};
    for (RunObserver* o : r.observers) o->on_sample(sample);
    ++r.sample_index;
  }
}

void Simulator::emit(const RunEvent& e) {
  for (RunObserver* o : run_->observers) o->on_event(e);
}

void Simulator::fail(SimState& s, double t, Failure f) {
  Run& r = *run_;
  sample_until(s, t);
  f.terrain_blocked = s.terrain_blocked;
  r.out.kernel = r.policy->stats();
  r.out.success = false;
  r.out.end_time = t;
  r.out.failure_reason = f.reason();
  r.out.failure_kind = f.kind;
  r.out.failure_leg = f.leg;
  emit(EndEvent{t, false, r.out.failure_reason, f.leg});
  r.out.distance = source_.distance_at(t);
  r.out.mean_speed = source_.mean_speed(t);
  s.finished = true;
}

void Simulator::succeed(SimState& s, double t) {
  Run& r = *run_;
  sample_until(s, t);
  r.out.kernel = r.policy->stats();
  r.out.success = true;
  r.out.end_time = t;
  r.out.distance = source_.distance_at(t);
  r.out.mean_speed = source_.mean_speed(t);
  emit(EndEvent{t, true, {}, std::nullopt});
  s.finished = true;
}

RunResult Simulator::take_result() {
  Run& r = current();
  if (r.timeline) r.out.timeline_csv = r.timeline->take_csv();
  if (r.events) {
    r.out.event_bytes = r.events->bytes();
    r.out.event_lines = r.events->take_lines();
  }
  if (r.actuators) r.out.actuators = r.actuators->take_peaks();
  RunResult out = std::move(r.out);
  run_.reset();
  return out;
}

RunResult Simulator::run() {
  SimState s = start();
  while (!s.finished) step(s);
  return take_result();
}

std::vector<nlohmann::json> RunResult::events() const {
  std::vector<nlohmann::json> out;
  for (const std::string& line : event_lines) out.push_back(nlohmann::json::parse(line));
  return out;
}

}  // namespace crawlsim
