// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/sim/motion_guard.hpp"
#include "crawlsim/sim/rehearsal.hpp"
#include "crawlsim/sim/simulator.hpp"

using namespace crawlsim;

namespace {

CommandSpec forward_command(double speed, double crab_deg, double duration) {
  nlohmann::json j = {{"type", "segments"},
                      {"accel_mps2", 0.5},
                      {"segments", {{{"speed", speed}, {"crab_angle_deg", crab_deg}, {"duration_s", duration}}}}};
  return parse_command(j, "test.json");
}

RobotModel start_k(int k) {
  const RobotModel base = default_robot().model;
  StartSpec spec;
  spec.count = 16;
  spec.seed = 1;
  return with_stance(base, start_stance(base, spec, k));
}

/// A planner that only watches: at its first call at or after `at` it rehearses the run ahead.
class Foreteller final : public BodyPlanner {
 public:
  Foreteller(const RobotModel& robot, const CommandedMotion& source, double at) : robot_(robot), source_(source), at_(at) {}
  std::optional<PlannerIntervention> plan(const SimState& s, const GaitAction&, const GaitPolicy& policy) override {
    if (!seen && s.t >= at_)
      seen = rehearse(robot_, source_, policy, s, GaitParams{}, nullptr,
                      RehearsalPlan{1.0, s.t + 5.0, std::numeric_limits<double>::infinity()});
    return std::nullopt;
  }
  std::optional<RehearsalOutcome> seen;

 private:
  const RobotModel& robot_;
  const CommandedMotion& source_;
  double at_;
};

}  // namespace

TEST_CASE("a rehearsal foretells the run: the same failure at the same instant", "[guard][sim]") {
  // Start 2 of seed 1 falls unguarded within 2 s at 0.5 m/s forward (docs/model.md).
  const RobotModel robot = start_k(2);
  const CommandSpec command = forward_command(0.5, 0.0, 6.0);
  const auto reference = make_reference(command, robot.com_B, 0.0);
  for (double at : {0.0, 0.3, 0.77}) {
    CommandedMotion source(robot, *reference);
    Foreteller foreteller(robot, source, at);
    SimOptions o;
    o.record = false;
    o.planner = &foreteller;
    const RunResult r = Simulator(robot, source, 8.0, GaitParams{}, o).run();
    INFO("rehearsed from " << at << " s");
    REQUIRE_FALSE(r.success);
    REQUIRE(foreteller.seen);
    CHECK_FALSE(foreteller.seen->held);
    CHECK(foreteller.seen->failure == r.failure_reason);
    CHECK(foreteller.seen->t_end == r.end_time);  // bit for bit: the run is deterministic
  }
}

TEST_CASE("a body the guard stops decelerates within the bound and comes to rest", "[guard][motion]") {
  const RobotModel robot = default_robot().model;
  for (double crab : {0.0, 45.0}) {
    for (double t_stop : {0.37, 0.8, 2.3}) {  // in the ramp (the reference still speeding up) and at cruise
      const auto reference = make_reference(forward_command(0.5, crab, 10.0), robot.com_B, 0.0);
      CommandedMotion m(robot, *reference);
      while (m.horizon() < t_stop) m.advance_to(m.horizon());
      m.set_progress_target(0.0);
      const double v0 = m.reference_at(m.horizon()).v_W.norm();
      // The reference brakes at a_b along its own ramp: at rest after v/a_b, the body soon after.
      const double t_rest = m.horizon() + v0 / m.braking_deceleration();
      double peak_a = 0.0;
      while (m.horizon() < t_rest + 2.0) {
        m.advance_to(m.horizon());
        const BodyState b = m.state_at(m.horizon());
        peak_a = std::max(peak_a, Vec2(b.a_com_W.x(), b.a_com_W.y()).norm());
      }
      INFO("crab " << crab << " stop at " << t_stop);
      CHECK(m.progress_rate() == 0.0);
      CHECK(m.reference_at(m.horizon()).v_W.norm() == 0.0);
      const BodyState b = m.state_at(m.horizon());
      CHECK(Vec2(b.v_com_W.x(), b.v_com_W.y()).norm() < kStoppedSpeed);
      CHECK(peak_a <= robot.controller.max_acceleration_mps2 * (1.0 + 1e-12));  // the force limit
      CHECK(m.limited_periods() == 0);  // braking at a_b = a_max/2 never needs the limit: fed forward
    }
  }
}

TEST_CASE("guarded runs from random stances at 0.5 m/s forward never fall and reach the speed", "[guard][sim]") {
  const CommandSpec command = forward_command(0.5, 0.0, 4.0);
  for (int k : {0, 2, 6}) {  // 2 and 6 fall unguarded (docs/model.md)
    const RobotModel robot = start_k(k);
    const auto reference = make_reference(command, robot.com_B, 0.0);
    CommandedMotion source(robot, *reference);
    MotionGuard guard(robot, source, GaitParams{}, nullptr, transfer_deviation_bound(robot), com_deviation_bound(robot));
    SimOptions o;
    o.planner = &guard;
    o.record = false;
    const RunResult r = Simulator(robot, source, 6.0, GaitParams{}, o).run();
    INFO("start " << k << ": " << r.failure_reason << " at " << r.end_time);
    CHECK(r.success);  // the monitor's reach and support checks held at every step for 6 s
    CHECK(r.distance > 0.5 * 0.5 * 4.0);  // it walked, at more than half the command
  }
}

namespace {

/// Start k of seed 1, guarded, 45° at 0.4 m/s for 25 s from rest (docs/model.md), as the CLI runs
/// it: the run and its duration [s].
std::pair<RunResult, double> guarded_crab_run(int k, RunObserver* observer = nullptr) {
  const RobotModel robot = start_k(k);
  const auto reference = make_reference(forward_command(0.4, 45.0, 25.0), robot.com_B, 0.0);
  CommandedMotion source(robot, *reference);
  const double duration = reference->end_time() + 0.5 * 25.0;
  MotionGuard guard(robot, source, GaitParams{}, nullptr, transfer_deviation_bound(robot), com_deviation_bound(robot),
                    duration);
  SimOptions o;
  o.planner = &guard;
  o.record = false;
  if (observer) o.observers.push_back(observer);
  return {Simulator(robot, source, duration, GaitParams{}, o).run(), duration};
}

struct PlannerEvents final : RunObserver {
  void on_event(const RunEvent& e) override {
    if (const auto* p = std::get_if<PlannerEvent>(&e)) events.push_back(*p);
  }
  std::vector<PlannerEvent> events;
};

}  // namespace

TEST_CASE("guarded crab walks that a quarter of the command would deadlock find a rate between and walk to the end",
          "[guard][sim]") {
  // Seed 1, 45° at 0.4 m/s (docs/model.md): at a quarter of the command the wave gait of start 11
  // steps only LF and LR until RF leaves its area, and every stop from that walk lands a foot
  // outside its area (a fall at 3.31 s with the rates 1, ½, ¼, 0); start 3 stood from 0.125 s on.
  for (int k : {3, 11}) {
    const auto [r, duration] = guarded_crab_run(k);
    INFO("start " << k << ": " << r.failure_reason << " at " << r.end_time);
    CHECK(r.success);
    CHECK(r.end_time < duration);           // it ended at the command's end, at rest (MotionSource::at_end)
    CHECK(r.distance > 0.99 * 0.4 * 25.0);  // the whole command's distance, less its ramps
  }
}

TEST_CASE("a guard's stop is rehearsed with its resumption: a stop the body resumes from in time holds",
          "[guard][sim]") {
  // Start 11 (45°, 0.4 m/s) stops at 4.375 s: 1.5 s at rest would land a foot outside its area at
  // 4.617 s, but at the first landing (4.507 s) a walk at the full rate holds, and the guard takes
  // it. Rehearsed as a stop alone, no rate held there and the stop was made unverified.
  PlannerEvents seen;
  const RunResult r = guarded_crab_run(11, &seen).first;
  REQUIRE(r.success);
  int stops = 0;
  for (const PlannerEvent& e : seen.events) {
    if (e.action != PlannerAction::Stop) continue;
    ++stops;
    INFO("stop at " << e.t << ": " << e.reason);
    CHECK(e.reason.find("no rate holds") == std::string::npos);
  }
  CHECK(stops > 0);
}
