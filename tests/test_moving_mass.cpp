// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/motion/moving_mass.hpp"
#include "crawlsim/io/command_config.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/sim/body_shift.hpp"
#include "crawlsim/sim/command_recorder.hpp"
#include "crawlsim/sim/motion_guard.hpp"
#include "crawlsim/sim/simulator.hpp"

using namespace crawlsim;

namespace {

/// A straight reference at constant velocity v_W from `start`, at full speed from t = 0.
class ConstantTwist final : public MotionReference {
 public:
  ConstantTwist(const Vec2& start, const Vec2& v_W, double yaw_rate = 0.0) : start_(start), v_(v_W), w_(yaw_rate) {}
  ReferenceSample at(double t) const override {
    ReferenceSample r;
    r.com_W = start_ + t * v_;
    r.v_W = v_;
    r.yaw = w_ * t;
    r.yaw_rate = w_;
    return r;
  }
  double end_time() const override { return std::numeric_limits<double>::infinity(); }

 private:
  Vec2 start_, v_;
  double w_;
};

/// m·v' = f − c·v by classical Runge–Kutta with n steps (an integrator written apart from the closed form).
std::pair<double, double> rk4(double m, double c, double f, double x, double v, double t, int n) {
  const double h = t / n;
  for (int i = 0; i < n; ++i) {
    const auto acc = [&](double vv) { return (f - c * vv) / m; };
    const double k1v = acc(v), k1x = v;
    const double k2v = acc(v + 0.5 * h * k1v), k2x = v + 0.5 * h * k1v;
    const double k3v = acc(v + 0.5 * h * k2v), k3x = v + 0.5 * h * k2v;
    const double k4v = acc(v + h * k3v), k4x = v + h * k3v;
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return {x, v};
}

}  // namespace

TEST_CASE("the moving mass under a constant force follows the closed form", "[motion][mass]") {
  // No drag: x = x0 + v0·t + F·t²/(2m), v = v0 + F·t/m.
  const MovingMass free(4.0, 0.5, 0.0, 0.0);
  BodyState b;
  b.com_W = Eigen::Vector3d(1.0, -2.0, 0.3);
  b.v_com_W = Eigen::Vector3d(0.2, 0.1, 0.0);
  const BodyState after = free.after(b, PlanarWrench{Vec2(2.0, -1.0), 0.25}, 3.0);
  CHECK(after.com_W.x() == Approx(1.0 + 0.2 * 3.0 + 2.0 * 9.0 / 8.0).epsilon(1e-14));
  CHECK(after.com_W.y() == Approx(-2.0 + 0.1 * 3.0 - 1.0 * 9.0 / 8.0).epsilon(1e-14));
  CHECK(after.com_W.z() == 0.3);
  CHECK(after.v_com_W.x() == Approx(0.2 + 2.0 * 3.0 / 4.0).epsilon(1e-14));
  CHECK(after.yaw == Approx(0.25 * 9.0 / (2.0 * 0.5)).epsilon(1e-14));
  CHECK(after.a_com_W.x() == Approx(0.5).epsilon(1e-14));
  // With drag the velocity approaches F/c as e^(−c·t/m): checked against Runge–Kutta.
  const MovingMass damped(4.0, 0.5, 3.0, 0.2);
  for (double t : {0.001, 0.5, 2.0, 10.0}) {
    const BodyState d = damped.after(b, PlanarWrench{Vec2(2.0, -1.0), 0.25}, t);
    const auto [x, v] = rk4(4.0, 3.0, 2.0, 1.0, 0.2, t, 20000);
    CHECK(d.com_W.x() == Approx(x).epsilon(1e-10));
    CHECK(d.v_com_W.x() == Approx(v).epsilon(1e-10));
    const auto [psi, w] = rk4(0.5, 0.2, 0.25, 0.0, 0.0, t, 20000);
    CHECK(d.yaw == Approx(psi).margin(1e-10));
    CHECK(d.yaw_rate == Approx(w).margin(1e-10));
  }
  CHECK(damped.after(b, PlanarWrench{Vec2(2.0, -1.0), 0.0}, 200.0).v_com_W.x() == Approx(2.0 / 3.0).epsilon(1e-12));
}

TEST_CASE("the impedance controller's force stays within its limit, and tracks when not cut", "[motion][controller]") {
  const MovingMass body(10.0, 1.0, 0.0, 0.0);
  ImpedanceParams p;
  p.max_acceleration_mps2 = 0.5;
  const ImpedanceController c(p, body);
  BodyState b;
  ReferenceSample far;
  far.com_W = Vec2(100.0, 0.0);
  const ControlOutput cut = c.command(far, b);
  CHECK(cut.force_limited);
  CHECK(cut.wrench.force_W.norm() == Approx(10.0 * 0.5));
  CHECK(cut.wrench.force_W.y() == 0.0);
  // Small error: F = K·e with K = m·ω² (ω = 4 rad/s), no cut.
  ReferenceSample near;
  near.com_W = Vec2(0.001, 0.0);
  const ControlOutput spring = c.command(near, b);
  CHECK_FALSE(spring.force_limited);
  CHECK(spring.wrench.force_W.x() == Approx(10.0 * 16.0 * 0.001));
  // Every term of F = m·a_ref + c·v_ref + D·(v_ref − v) + K·(x_ref − x), D = 2ζmω, K = mω²,
  // with a drag c = 3 N·s/m (ω = 4 rad/s, ζ = 1, m = 10 kg): small enough not to be cut.
  const MovingMass dragged(10.0, 1.0, 3.0, 0.0);
  ImpedanceParams wide = p;
  wide.max_acceleration_mps2 = 100.0;
  const ImpedanceController all_terms(wide, dragged);
  BodyState moving;
  moving.com_W = Eigen::Vector3d(1.0, 2.0, 0.3);
  moving.v_com_W = Eigen::Vector3d(0.1, -0.05, 0.0);
  ReferenceSample ref;
  ref.com_W = Vec2(1.02, 1.99);
  ref.v_W = Vec2(0.3, 0.0);
  ref.a_W = Vec2(0.0, 0.2);
  const Vec2 f = all_terms.command(ref, moving).wrench.force_W;
  CHECK(f.x() == Approx(10.0 * 0.0 + 3.0 * 0.3 + 2.0 * 10.0 * 4.0 * (0.3 - 0.1) + 10.0 * 16.0 * 0.02));
  CHECK(f.y() == Approx(10.0 * 0.2 + 3.0 * 0.0 + 2.0 * 10.0 * 4.0 * (0.0 + 0.05) + 10.0 * 16.0 * (-0.01)));
  // Yaw error wraps: a reference at +179° seen from −179° is 2° away, not 358°.
  BodyState turned;
  turned.yaw = -179.0 * kPi / 180.0;
  ReferenceSample yaw_ref;
  yaw_ref.yaw = 179.0 * kPi / 180.0;
  CHECK(c.command(yaw_ref, turned).wrench.torque < 0.0);
}

TEST_CASE("a commanded body starts at rest, accelerates within the bound and settles on its reference", "[motion][commanded]") {
  const RobotModel robot = default_robot().model;
  const ConstantTwist ref(robot.com_B, Vec2(0.3, 0.0));
  CommandedMotion m(robot, ref);
  BodyState b = m.advance_to(0.0);
  CHECK(b.v_com_W.norm() == 0.0);
  CHECK(m.pose_at(0.0).origin_W.norm() == 0.0);
  CHECK(m.start_crab_angle_B() == 0.0);
  const double a_max = robot.controller.max_acceleration_mps2;
  double t = 0.0, distance = 0.0, last_x = m.com_at(0.0).x();
  while (t < 8.0) {
    const double next = m.horizon();
    for (int i = 1; i <= 4; ++i) {  // within a period the body moves in closed form
      const double ti = t + (next - t) * i / 4.0;
      CHECK(Vec2(m.state_at(ti).a_com_W.x(), m.state_at(ti).a_com_W.y()).norm() <= a_max * (1.0 + 1e-12));
    }
    b = m.advance_to(next);
    distance += m.com_at(next).x() - last_x;  // a straight walk forward: the path length is Δx
    last_x = m.com_at(next).x();
    t = next;
  }
  CHECK(m.distance_at(t) == Approx(distance).epsilon(1e-9));
  CHECK(b.v_com_W.x() == Approx(0.3).margin(1e-3));
  CHECK(std::abs(b.com_W.x() - ref.at(t).com_W.x()) < 1e-3);
  CHECK(m.limited_periods() > 0);  // 0.3 m/s at once needs more than 1 m/s² at first
  CHECK_THROWS_AS(m.advance_to(m.horizon() + 1.0), std::logic_error);
}

TEST_CASE("a commanded run from rest walks: the gait follows whatever velocity the moving mass has", "[sim][commanded]") {
  const RobotModel robot = default_robot().model;
  const ConstantTwist forward(robot.com_B, Vec2(0.3, 0.0));
  CommandedMotion source(robot, forward);
  GaitParams g;
  const RunResult r = Simulator(robot, source, 20.0, g).run();
  INFO(r.failure_reason << " at " << r.end_time);
  CHECK(r.success);
  CHECK(r.distance == Approx(0.3 * 20.0).margin(0.3));
  CHECK(r.transfers > 8);
}

namespace {

struct GuardedRun {
  RunResult result;
  std::vector<nlohmann::json> events;
};

GuardedRun guarded_mission(GaitMode mode, bool guard) {
  const RobotModel robot = default_robot().model;
  const auto reference = make_reference(load_command_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/motions/mission.json"),
                                        robot.com_B, 0.0);
  CommandedMotion source(robot, *reference);
  MotionGuard planner(robot, source, GaitParams{});
  GaitParams g;
  g.mode = mode;
  SimOptions o;
  if (guard) o.planner = &planner;  // as `simulate --planner guard`
  GuardedRun out{Simulator(robot, source, 25.0, g, o).run(), {}};
  out.events = out.result.events();
  return out;
}

}  // namespace

TEST_CASE("the guard slows or stops a commanded body, and resumes only after a landing", "[sim][guard]") {
  for (GaitMode mode : {GaitMode::Wave, GaitMode::Random}) {
    const GuardedRun run = guarded_mission(mode, true);
    INFO(static_cast<int>(mode) << ": " << run.result.failure_reason << " at " << run.result.end_time);
    CHECK(run.result.success);  // no fall: every stance check of the monitor held for 25 s
    int interventions = 0;
    bool stopped = false, landed = false;
    for (const nlohmann::json& e : run.events) {
      if (e.at("event") == "touchdown" && stopped) landed = true;
      if (e.at("event") != "planner") continue;
      ++interventions;
      const std::string action = e.at("action");
      INFO(action << " at " << e.at("t"));
      if (action == "shift") {
        CHECK(stopped);  // a shift moves a stopped body, with every foot down
      } else if (action == "stop") {
        CHECK_FALSE(stopped);
        stopped = true;
        landed = false;
      } else if (action == "resume") {
        CHECK(stopped);
        CHECK(landed);  // a stop is followed by a landing before the body moves on
        stopped = false;
      } else {
        CHECK((action == "slow" || action == "speed_up"));
        CHECK_FALSE(stopped);  // a stopped body only resumes
      }
    }
    CHECK(interventions > 0);
  }
  // Without the guard the same command makes the random gait fall (the planner's worth).
  CHECK_FALSE(guarded_mission(GaitMode::Random, false).result.success);
}

TEST_CASE("a commanded Simulator with its guard and recorder runs twice with identical results", "[sim][commanded]") {
  const RobotModel robot = default_robot().model;
  const auto reference = make_reference(load_command_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/motions/mission.json"),
                                        robot.com_B, 0.0);
  CommandedMotion source(robot, *reference);
  MotionGuard guard(robot, source, GaitParams{});
  CommandRecorder recorder(source);
  SimOptions o;
  o.planner = &guard;
  o.observers.push_back(&recorder);
  o.timeline_columns.push_back(&recorder);
  Simulator sim(robot, source, 6.0, GaitParams{}, o);
  const RunResult first = sim.run();
  const nlohmann::json first_summary = recorder.summary(first);
  const RunResult second = sim.run();
  CHECK(first.timeline_csv == second.timeline_csv);
  CHECK(first.event_lines == second.event_lines);
  CHECK(first_summary == recorder.summary(second));
  CHECK(first.timeline_csv.find(",ref_x,ref_y,ref_yaw,") != std::string::npos);
  // The periodic gait needs its path in advance: refused for a source with a finite horizon.
  GaitParams periodic;
  periodic.mode = GaitMode::Periodic;
  CHECK_THROWS_AS(Simulator(robot, source, 6.0, periodic), std::invalid_argument);
}

TEST_CASE("a body shift keeps every foot in reach and brings the CoM inside the other feet's triangle", "[sim][guard]") {
  const RobotModel robot = default_robot().model;
  SimState s;
  s.feet_W = robot.initial_feet_B(0.0);  // B = W at the start
  for (LegId leg : kAllLegs) s.contact[leg] = true;
  const double reach_margin = 0.02, support_margin = 0.03;
  for (LegId leg : kAllLegs) {
    const auto target = body_shift_target(robot, s, 0.0, leg, reach_margin, support_margin);
    REQUIRE(target.has_value());
    const Pose2 pose{*target - robot.com_B, 0.0};  // yaw 0: B's origin is the CoM minus com_B
    for (LegId j : kAllLegs)  // every foot at least the margin inside its area (less rounding)
      CHECK(robot.leg(j).area.inner_distance_B(pose.to_body(s.foot_W(j))) >= reach_margin - 1e-12);
    std::vector<Vec2> others;
    for (LegId j : kAllLegs)
      if (j != leg) others.push_back(s.foot_W(j));
    CHECK(supports(others, *target, support_margin - 1e-12));
  }
  // Feet spread so far that no CoM keeps all four in reach: nothing to shift to.
  SimState wide = s;
  wide.feet_W[LegId::LF] += Vec2(0.6, 0.0);
  CHECK_FALSE(body_shift_target(robot, wide, 0.0, LegId::RR, reach_margin, support_margin).has_value());
}
