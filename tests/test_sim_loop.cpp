// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/motion/arc_prediction.hpp"
#include "crawlsim/motion/motion_source.hpp"
#include "crawlsim/sim/free_gait_policy.hpp"
#include "crawlsim/sim/periodic_gait_policy.hpp"
#include "crawlsim/sim/simulator.hpp"
#include "sim_fixture.hpp"

using namespace crawlsim;

namespace {

MotionSpec motion(MotionType type, double speed, double duration, double radius = 2.0, double crab_angle = 0.0) {
  return test::motion_spec(type, speed, crab_angle, radius, duration);
}

GaitParams gait(GaitMode mode) {
  GaitParams g;
  g.mode = mode;
  return g;
}

void require_same(const RunResult& a, const RunResult& b) {
  CHECK(a.success == b.success);
  CHECK(a.end_time == b.end_time);
  CHECK(a.transfers == b.transfers);
  CHECK(a.sequence == b.sequence);
  CHECK(a.timeline_csv == b.timeline_csv);
  CHECK(a.event_lines == b.event_lines);
  CHECK(a.min_margin == b.min_margin);
}

double angle_gap(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

/// A Fig. 12 motion that hides its future: the body follows the profile, but the gait gets
/// only what a commanded source could give it, the ArcPrediction from the body state at the
/// last instant the loop advanced to — and the source says its motion is known only up to
/// the next control update (`update` [s] apart), as a moving mass under a held force.
class HiddenFutureMotion final : public MotionSource {
 public:
  HiddenFutureMotion(const MotionSpec& spec, const RobotModel& robot, double update)
      : known_(spec, robot.com_B, robot.body.com_height_m), com_B_(robot.com_B), update_(update) { reset(); }
  void reset() override { predict(0.0); }
  BodyState advance_to(double t) override {
    REQUIRE(t >= now_);
    REQUIRE(t <= horizon());
    predict(t);
    return known_.state_at(t);
  }
  double horizon() const override { return (std::floor(now_ / update_ + 1e-9) + 1.0) * update_; }
  BodyState state_at(double t) const override { return known_.state_at(t); }
  Pose2 pose_at(double t) const override { return known_.pose_at(t); }
  Vec2 com_at(double t) const override { return known_.com_at(t); }
  Vec2 heading_at(double t) const override { return known_.heading_at(t); }
  double distance_at(double t) const override { return known_.distance_at(t); }
  const MotionProfile& path_ahead() const override { return *ahead_; }
  double start_crab_angle_B() const override { return known_.start_crab_angle_B(); }
  int predictions = 0;

 private:
  void predict(double t) {
    now_ = t;
    ahead_ = std::make_unique<ArcPrediction>(known_.state_at(t), t, known_.distance_at(t), com_B_);
    ++predictions;
  }
  PrescribedMotion known_;
  Vec2 com_B_;
  double update_, now_ = 0.0;
  std::unique_ptr<ArcPrediction> ahead_;
};

std::vector<Vec2> footholds(const RunResult& r) {
  std::vector<Vec2> out;
  for (const nlohmann::json& e : r.events())
    if (e.at("event") == "lift") out.emplace_back(e.at("to").at(0).get<double>(), e.at("to").at(1).get<double>());
  return out;
}

}  // namespace

TEST_CASE("a Simulator runs twice in one process with identical results", "[sim][loop]") {
  const RobotModel robot = load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/three-dof-leg.json").model;
  for (GaitMode mode : {GaitMode::Wave, GaitMode::Random, GaitMode::Periodic}) {
    Simulator sim(robot, motion(MotionType::Crab, 0.2, 4.0), gait(mode));
    const RunResult first = sim.run();
    const RunResult second = sim.run();
    REQUIRE(first.success);  // the comparison is about a run that walks, not one that stops at once
    // 0.8 m of CoM path is longer than any leg's 0.51-m stroke: every leg steps at least once.
    CHECK(first.transfers >= kLegCount);
    require_same(first, second);
    REQUIRE(first.actuators.has_value());
    CHECK(first.actuators->to_json() == second.actuators->to_json());
  }
}

TEST_CASE("run() is start() then plan() and advance() until the state is finished", "[sim][loop]") {
  const RobotModel robot = default_robot().model;
  const MotionSpec m = motion(MotionType::Turn, 0.1, 6.0, 1.5);
  Simulator sim(robot, m, gait(GaitMode::Wave));
  const RunResult whole = sim.run();
  SimState s = sim.start();
  double last_t = -1.0;
  int steps = 0;
  while (!s.finished) {
    sim.plan(s);
    // The control gap: the state is consistent before the body moves on.
    CHECK(s.t >= last_t);
    if (s.transfer) CHECK_FALSE(s.in_contact(s.transfer->leg));
    int airborne = 0;
    for (LegId leg : kAllLegs) airborne += s.in_contact(leg) ? 0 : 1;
    CHECK(airborne <= 1);
    const BodyState b = PrescribedMotion(m, robot.com_B, robot.body.com_height_m).advance_to(s.t);
    CHECK(s.body.com_W == b.com_W);
    last_t = s.t;
    if (!s.finished) sim.advance(s);
    ++steps;
  }
  const RunResult stepped = sim.take_result();
  REQUIRE(whole.success);
  CHECK(steps > whole.transfers);
  require_same(whole, stepped);
}

TEST_CASE("the free and the periodic gaits are both gait policies of the loop", "[sim][policy]") {
  const RobotModel robot = default_robot().model;
  const PrescribedMotion source(motion(MotionType::Crab, 0.1, 5.0), robot.com_B, robot.body.com_height_m);
  const auto wave = make_gait_policy(robot, source, gait(GaitMode::Wave), KernelKind::Filtered, nullptr);
  const auto random = make_gait_policy(robot, source, gait(GaitMode::Random), KernelKind::Filtered, nullptr);
  const auto periodic = make_gait_policy(robot, source, gait(GaitMode::Periodic), KernelKind::Filtered, nullptr);
  CHECK(dynamic_cast<const FreeGaitPolicy*>(wave.get()) != nullptr);
  CHECK(dynamic_cast<const FreeGaitPolicy*>(random.get()) != nullptr);
  CHECK(dynamic_cast<const PeriodicGaitPolicy*>(periodic.get()) != nullptr);
  // The periodic gait's schedule, not the control clock, wakes it: its first lift is a phase
  // of its period, not a multiple of the 5-ms control period.
  SimState s;
  for (LegId leg : kAllLegs) s.contact[leg] = true;
  REQUIRE_FALSE(periodic->start(s).has_value());
  const Wakeup w = periodic->next_wakeup(s, 5.0);
  REQUIRE(w.leg.has_value());
  CHECK(w.t > 0.0);
  CHECK(w.t < 5.0);
  const Wakeup tick = wave->next_wakeup(s, 5.0);
  CHECK(tick.t == gait(GaitMode::Wave).control_period);
  CHECK_FALSE(tick.leg.has_value());
}

TEST_CASE("a failed run carries its kind, and its reason is the kind's message", "[sim][failure]") {
  const RobotModel robot = default_robot().model;
  const RunResult fast = Simulator(robot, motion(MotionType::Crab, 1.0, 5.0), gait(GaitMode::Wave)).run();
  REQUIRE_FALSE(fast.success);
  REQUIRE(fast.failure_kind.has_value());
  CHECK(fast.failure_reason == failure_message(*fast.failure_kind));
  const RunResult periodic = Simulator(robot, motion(MotionType::Crab, 5.0, 5.0), gait(GaitMode::Periodic)).run();
  REQUIRE_FALSE(periodic.success);
  CHECK(periodic.failure_kind == FailureKind::PeriodicInfeasible);
  CHECK(periodic.end_time == 0.0);
  CHECK(periodic.failure_reason.find("no period") != std::string::npos);
  const RunResult walks = Simulator(robot, motion(MotionType::Crab, 0.1, 3.0), gait(GaitMode::Wave)).run();
  CHECK(walks.success);
  CHECK_FALSE(walks.failure_kind.has_value());
}

TEST_CASE("the path predicted from the body state at any instant of a Fig. 12 motion is its future", "[motion][prediction]") {
  const RobotModel robot = default_robot().model;
  const MotionSpec specs[] = {motion(MotionType::Crab, 0.3, 25.0, 2.0, 0.6),
                              motion(MotionType::Turn, 0.2, 25.0, 1.5),
                              [] { MotionSpec m = motion(MotionType::Turn, 0.2, 25.0, 0.75); m.direction = -1; return m; }(),
                              motion(MotionType::CrabTurn, 0.1, 25.0, 2.0, 0.3)};
  for (const MotionSpec& spec : specs) {
    const auto profile = make_motion(spec, robot.com_B);
    for (double t0 : {0.0, 3.7, 12.25}) {
      const double s0 = profile->path_length(t0);
      const ArcPrediction ahead(body_state(*profile, t0, robot.body.com_height_m), t0, s0, robot.com_B);
      CHECK(ahead.straight() == profile->straight());
      CHECK(ahead.path_length(t0 + 1.0) == Approx(profile->path_length(t0 + 1.0)).margin(1e-12));
      for (double sigma = 0.0; sigma <= 2.0; sigma += 0.125) {
        const double s = s0 + sigma;
        CHECK((ahead.com_W(s) - profile->com_W(s)).norm() < 1e-9);
        CHECK((ahead.tangent_W(s) - profile->tangent_W(s)).norm() < 1e-9);
        CHECK(angle_gap(ahead.yaw(s), profile->yaw(s)) < 1e-9);
        CHECK(angle_gap(ahead.crab_angle_B(s), profile->crab_angle_B(s)) < 1e-9);
        CHECK((ahead.body_pose(s).origin_W - profile->body_pose(s).origin_W).norm() < 1e-9);
      }
      // The gait's kinematic margins seen from the prediction are those seen from the profile.
      const BasicPathFrame<exact::FT> from_profile(robot, *profile, s0);
      const BasicPathFrame<exact::FT> from_state(robot, ahead, s0);
      const Pose2 pose = profile->body_pose(s0);
      for (LegId leg : kAllLegs) {
        const Vec2 foot = pose.to_world(robot.leg(leg).area.centroid_B());
        CHECK(from_state.km_double(leg, foot) == Approx(from_profile.km_double(leg, foot)).margin(1e-6));
      }
    }
  }
}

// Fig. 12's motions are constant-twist arcs, so the prediction from any instant is their future
// (the test above): a gait that predicts from the state alone must make the profile's run.
TEST_CASE("a source whose future is unknown drives the same gait: predicted arcs give the profile's run", "[sim][motion]") {
  const RobotModel robot = default_robot().model;
  const MotionSpec specs[] = {motion(MotionType::Crab, 0.3, 8.0, 2.0, 0.6), motion(MotionType::Turn, 0.2, 8.0, 1.5),
                              motion(MotionType::CrabTurn, 0.1, 8.0, 2.0, 0.3)};
  for (const MotionSpec& spec : specs) {
    for (GaitMode mode : {GaitMode::Wave, GaitMode::Random}) {
      const RunResult known = Simulator(robot, spec, gait(mode)).run();
      // Updates 13 ms apart, off the 5-ms control clock: the loop must stop at each horizon.
      HiddenFutureMotion hidden(spec, robot, 0.013);
      const RunResult predicted = Simulator(robot, hidden, spec.duration, gait(mode)).run();
      INFO(motion_type_name(spec.type) << " " << static_cast<int>(mode));
      REQUIRE(known.success);
      CHECK(predicted.success);
      // The loop advanced the source at every control update at least: 8 s / 0.013 s.
      CHECK(hidden.predictions >= 615);
      CHECK(predicted.sequence == known.sequence);
      const std::vector<Vec2> a = footholds(known), b = footholds(predicted);
      REQUIRE(a.size() == b.size());
      for (std::size_t k = 0; k < a.size(); ++k) CHECK((a[k] - b[k]).norm() < 1e-9);
      CHECK(predicted.min_margin == Approx(known.min_margin).margin(1e-9));
    }
  }
}
