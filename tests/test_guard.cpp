// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/sim/guard_outlook.hpp"
#include "crawlsim/sim/motion_guard.hpp"
#include "crawlsim/sim/simulator.hpp"

using namespace crawlsim;

TEST_CASE("the guard's travel bound going on is the ramp to the cap, then the cap", "[guard]") {
  TravelBound tb;
  tb.speed = 0.2;
  tb.cap = 0.5;
  tb.accel = 1.0;
  tb.lead = 0.003;
  // Within the ramp (0.3 s to the cap): v·t + a·t²/2.
  CHECK(tb.going_on(0.1) == Approx(0.003 + 0.2 * 0.1 + 0.5 * 1.0 * 0.01));
  // Past it: the ramp's 0.2·0.3 + 0.3²/2 = 0.105 m, then 0.5 m/s for the remaining 0.7 s.
  CHECK(tb.going_on(1.0) == Approx(0.003 + 0.105 + 0.5 * 0.7));
  // Braking after one 10-ms period: v₁ = 0.21 m/s, then at most v₁²/(2·0.5) + 2·v₁·T.
  tb.braking = 0.5;
  tb.period = 0.01;
  const double head = 0.003 + 0.2 * 0.01 + 0.5 * 0.01 * 0.01;
  CHECK(tb.braking_after(0.01, std::numeric_limits<double>::infinity()) ==
        Approx(head + 0.21 * 0.21 / 1.0 + 2.0 * 0.21 * 0.01 + kGuardMargin));
  // Braking now: the lead, 0.2²/(2·0.5) and 2·0.2·0.01.
  CHECK(tb.stopping_distance() == Approx(0.003 + 0.04 + 0.004 + kGuardMargin));
  CHECK(tb.braking_after(0.01, 0.05) == Approx(head + 0.21 * 0.04 + kGuardMargin));
}

TEST_CASE("a ray's stretch inside an eroded triangle matches dense sampling", "[guard]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside_hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec2> tri{Vec2(u(rng), u(rng)), Vec2(u(rng), u(rng)), Vec2(u(rng), u(rng))};
    const Vec2 a = tri[1] - tri[0], b = tri[2] - tri[0];
    if (std::abs(a.x() * b.y() - a.y() * b.x()) < 0.05) continue;
    if (a.x() * b.y() - a.y() * b.x() < 0.0) std::swap(tri[1], tri[2]);
    const Vec2 p(0.5 * u(rng), 0.5 * u(rng));
    const double angle = 3.2 * u(rng), margin = 0.05 * (u(rng) + 1.0);
    const Vec2 dir(std::cos(angle), std::sin(angle));
    const auto r = ray_inside(tri, p, dir, margin);
    for (int i = 0; i <= 3000; ++i) {
      const double s = i * 1e-3;
      const Vec2 q = p + s * dir;
      double depth = std::numeric_limits<double>::infinity();  // distance inside, minus the margin
      for (int e = 0; e < 3; ++e) {
        const Vec2 d = tri[(e + 1) % 3] - tri[e];
        const Vec2 n = Vec2(-d.y(), d.x()).normalized();
        depth = std::min(depth, n.dot(q - tri[e]) - margin);
      }
      if (std::abs(depth) < 1e-9) continue;  // on the eroded boundary: either answer
      const bool in = r && s >= r->first && s <= r->second;
      CHECK(in == (depth > 0.0));
      inside_hits += in;
    }
  }
  CHECK(inside_hits > 1000);  // the sampling met the inside, not only the outside
}

TEST_CASE("the guard's shortfall: the support only until the landing, every stance leg against the stop", "[guard]") {
  StanceOutlook o;
  o.km = {{0.05, LegId::RR}, {0.30, LegId::LF}};
  o.free_in = 0.02;
  o.support_exit = 0.01;
  const auto travel = [](double dt) { return 0.5 * dt; };  // 0.5 m/s: 0.01 m by the landing
  auto s = first_shortfall(o, travel, 0.04);
  REQUIRE(s);  // 0.01 m of room in the triangle, 0.01 m of travel until the foot lands
  CHECK(s->kind == Shortfall::Kind::Support);
  o.support_exit = 0.011;
  CHECK_FALSE(first_shortfall(o, travel, 0.04));  // RR's 0.05 m outlasts the 0.04-m stop
  s = first_shortfall(o, travel, 0.05);
  REQUIRE(s);
  CHECK(s->kind == Shortfall::Kind::Reach);
  CHECK(s->leg == LegId::RR);
  CHECK(s->what().find("RR") != std::string::npos);
}

TEST_CASE("a body braking for the guard comes to rest within the stopping distance it was given", "[guard][motion]") {
  const RobotModel robot = default_robot().model;
  for (const char* json : {R"({"type":"segments","accel_mps2":0.5,"segments":[{"speed":0.5,"duration_s":10}]})",
                           R"({"type":"segments","accel_mps2":0.5,"segments":[{"speed":0.4,"crab_angle_deg":45,"turn_rate_deg_s":10,"duration_s":10}]})"}) {
    for (double t_stop : {0.37, 0.8, 2.3}) {  // in the ramp (the reference still speeding up) and at cruise
      const auto reference = make_reference(parse_command(nlohmann::json::parse(json), "test.json"), robot.com_B, 0.0);
      CommandedMotion m(robot, *reference);
      while (m.horizon() < t_stop) m.advance_to(m.horizon());
      m.advance_to(t_stop);
      TravelBound tb;  // as the guard reads it
      tb.speed = std::max(Vec2(m.state_at(t_stop).v_com_W.x(), m.state_at(t_stop).v_com_W.y()).norm(),
                          m.reference_at(t_stop).v_W.norm());
      tb.cap = std::max(tb.speed, m.commanded_at(t_stop).v_W.norm());
      tb.accel = robot.controller.max_acceleration_mps2;
      tb.braking = m.braking_deceleration();
      tb.period = robot.controller.period_s;
      tb.lead = (m.reference_at(t_stop).com_W - m.com_at(t_stop)).norm();
      const double bound = tb.braking_after(tb.period, std::numeric_limits<double>::infinity());
      m.advance_to(std::min(m.horizon(), t_stop + tb.period));
      m.set_progress_target(0.0);
      const double s0 = m.distance_at(t_stop);
      for (int i = 0; i < 1000; ++i) m.advance_to(m.horizon());
      const BodyState b = m.state_at(m.horizon());
      INFO(json << " stop at " << t_stop);
      CHECK(Vec2(b.v_com_W.x(), b.v_com_W.y()).norm() < kStoppedSpeed);
      CHECK(m.distance_at(m.horizon()) - s0 <= bound);
      CHECK(m.distance_at(m.horizon()) - s0 > 0.5 * (bound - tb.lead - kGuardMargin) - 2.0 * tb.speed * tb.period);
    }
  }
}

TEST_CASE("guarded runs from random stances at 0.5 m/s never fall", "[guard][sim]") {
  const RobotModel base = default_robot().model;
  StartSpec spec;
  spec.count = 16;
  spec.seed = 1;
  const auto command = parse_command(
      nlohmann::json::parse(R"({"type":"segments","accel_mps2":0.5,"segments":[{"speed":0.5,"duration_s":6}]})"), "test.json");
  for (int k : {0, 2, 3, 6}) {  // 2 and 6 fall unguarded (docs/model.md), 3 cannot start
    const RobotModel robot = with_stance(base, start_stance(base, spec, k));
    const auto reference = make_reference(command, robot.com_B, 0.0);
    CommandedMotion source(robot, *reference);
    MotionGuard guard(robot, source, GaitParams{}, nullptr, transfer_deviation_bound(robot), com_deviation_bound(robot));
    SimOptions o;
    o.planner = &guard;
    o.record = false;
    const RunResult r = Simulator(robot, source, 8.0, GaitParams{}, o).run();
    INFO("start " << k << ": " << r.failure_reason << " at " << r.end_time);
    CHECK(r.success);  // the monitor's reach and support checks held at every step for 8 s
  }
}
