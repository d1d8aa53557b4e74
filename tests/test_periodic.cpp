// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <tuple>

#include "crawlsim/gait/periodic_gait.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/sim/simulator.hpp"

using namespace crawlsim;

namespace {

/// A robot whose four reachable areas are rectangles of length `stroke` along x (plus the
/// periodic gait's 2·1e-12 m edge guard), 0.3 m wide, centred on pivots at (±L/2, ±0.25),
/// so the feet's strokes lie on a rectangle with front–rear spacing L; CoM at the centre.
RobotModel rectangle_robot(double stroke, double spacing) {
  const double half = 0.5 * stroke + 1e-12;
  nlohmann::json legs = nlohmann::json::array();
  const std::vector<std::tuple<std::string, double, double>> corners{{"LF", 1, 1}, {"RF", 1, -1}, {"RR", -1, -1}, {"LR", -1, 1}};
  for (const auto& [name, sx, sy] : corners) {
    const double x = sx * spacing / 2;
    nlohmann::json area;
    area["type"] = "rectangle";
    area["x"] = {x - half, x + half};
    area["y"] = sy > 0 ? nlohmann::json::array({0.40, 0.70}) : nlohmann::json::array({-0.70, -0.40});
    nlohmann::json leg;
    leg["name"] = name;
    leg["pivot"] = {x, sy * 0.25};
    leg["reachable_area"] = area;
    legs.push_back(leg);
  }
  const nlohmann::json doc{{"legs", legs}, {"transfer", {{"foot_speed", 5.0}, {"clearance", 0.1}}}};
  return parse_robot(doc, "rectangle_robot").model;
}

struct Case {
  double beta, speed, spacing;
};

/// One leg's cycle measured from a run's events: its last transfer and the one before it.
struct MeasuredCycle {
  bool found = false;
  double period = 0.0;    ///< time between the two lifts [s]
  double transfer = 0.0;  ///< lift to touchdown of the last transfer [s]
  double stride = 0.0;    ///< how far the last transfer moved the foot [m]
};

MeasuredCycle measure_cycle(const RunResult& r, LegId leg) {
  MeasuredCycle m;
  std::vector<nlohmann::json> lifts;
  for (const auto& e : r.events())
    if (e.at("event") == "lift" && e.at("leg") == std::string(leg_name(leg))) lifts.push_back(e);
  if (lifts.size() < 2) return m;
  const nlohmann::json& last = lifts.back();
  const Vec2 from(last["from"][0].get<double>(), last["from"][1].get<double>());
  const Vec2 to(last["to"][0].get<double>(), last["to"][1].get<double>());
  m.found = true;
  m.period = last["t"].get<double>() - lifts[lifts.size() - 2]["t"].get<double>();
  m.transfer = last["touchdown_t"].get<double>() - last["t"].get<double>();
  m.stride = (to - from).norm();
  return m;
}

}  // namespace

TEST_CASE("the periodic wave gait's measured cycle obeys the rectangular profile and its margin is McGhee-Frank's "
          "S_L = lambda (beta - 3/4)", "[periodic][theory]") {
  const double h = 0.1, vf = 5.0;
  const std::vector<Case> cases{{0.8, 0.2, 1.0}, {0.85, 0.4, 1.2}, {0.9, 0.1, 0.8}, {0.95, 0.1, 2.0}, {0.78, 0.5, 1.5}};
  for (const Case& k : cases) {
    // Set-up only (the oracles below are measured): the stroke R = beta lambda of a gait whose
    // foot flies lambda + 2h in (1 - beta) T at v_f while the body walks lambda = v T.
    const double T_setup = 2 * h / (vf * (1 - k.beta) - k.speed);
    const double stroke = k.beta * k.speed * T_setup;
    REQUIRE(stroke <= k.spacing);
    MotionSpec m;
    m.speed = k.speed;
    m.duration = 3 * T_setup;
    GaitParams g;
    g.mode = GaitMode::Periodic;
    g.duty_factor = k.beta;
    const RobotModel robot = rectangle_robot(stroke, k.spacing);
    const RunResult r = Simulator(robot, m, g).run();
    INFO("beta " << k.beta << ", v " << k.speed << ", L " << k.spacing);
    CHECK(r.success);
    const double T = r.periodic.at("period").get<double>(), lambda = r.periodic.at("stride").get<double>();
    // Invariants of any periodic gait on this profile: the body walks one stride per cycle, and a
    // foot is in the air (1 - beta) of it, rising h, flying its stride and landing h at v_f.
    CHECK(lambda == Approx(k.speed * T).epsilon(1e-12));
    CHECK((1 - k.beta) * T * vf == Approx(lambda + 2 * h).epsilon(1e-12));
    for (LegId leg : kAllLegs) {
      const MeasuredCycle c = measure_cycle(r, leg);
      INFO("leg " << leg_name(leg));
      REQUIRE(c.found);
      CHECK(c.period == Approx(T).epsilon(1e-9));
      CHECK(c.transfer == Approx((1 - k.beta) * T).epsilon(1e-9));
      CHECK(c.stride == Approx(lambda).epsilon(1e-9));
    }
    CHECK(std::abs(r.min_longitudinal_margin - lambda * (k.beta - 0.75)) <= 1e-9);
  }
}

TEST_CASE("at beta = 3/4 the periodic gait's margin is zero and the run leaves support in its first cycle",
          "[periodic][theory]") {
  // S_L = 0: the CoM is on the support boundary at every lift; the exact test then decides on
  // the last bit of the double positions, and at the first such lift this run leaves support.
  const double h = 0.1, vf = 5.0, beta = 0.75, v = 0.3, spacing = 1.0;
  const double T_setup = 2 * h / (vf * (1 - beta) - v);
  MotionSpec m;
  m.speed = v;
  m.duration = 3 * T_setup;
  GaitParams g;
  g.mode = GaitMode::Periodic;
  g.duty_factor = beta;
  SimOptions o;
  o.record = false;
  const RobotModel robot = rectangle_robot(beta * v * T_setup, spacing);
  const RunResult r = Simulator(robot, m, g, o).run();
  const double T = r.periodic.at("period").get<double>();
  CHECK((1 - beta) * T * vf == Approx(v * T + 2 * h).epsilon(1e-12));
  CHECK(std::abs(r.min_longitudinal_margin) <= 1e-9);
  CHECK_FALSE(r.success);
  CHECK(r.end_time <= T);
}

TEST_CASE("the periodic gait's top speed is where the legs stand three times as long as they fly", "[periodic][theory]") {
  // McGhee-Frank: the wave gait keeps a margin only for beta >= 3/4. With stroke c a leg stands
  // c / v and flies (v T + 2h) / v_f of its cycle T, so beta = 3/4 means T = (c / v) / (3/4) and
  // flight = T / 4.
  const double c = 0.51, vf = 5.0, h = 0.1;
  const double v = PeriodicGait::top_speed(c, vf, h);
  const double stance = c / v, T = stance / 0.75;
  CHECK((v * T + 2 * h) / vf == Approx(T / 4).epsilon(1e-12));
  // The gait derives beta = 3/4 itself at that speed on a robot of stroke c.
  MotionSpec m;
  m.speed = v;
  m.duration = 0.5;
  GaitParams g;
  g.mode = GaitMode::Periodic;
  SimOptions o;
  o.record = false;
  const RobotModel robot = rectangle_robot(c, 1.0);
  const RunResult r = Simulator(robot, m, g, o).run();
  CHECK(r.periodic.at("duty_factor").get<double>() == Approx(0.75).epsilon(1e-12));
}

namespace {
/// A periodic forward run at 0.1 m/s for 25 s.
RunResult periodic_forward(const RobotModel& robot) {
  MotionSpec m;
  m.speed = 0.1;
  GaitParams g;
  g.mode = GaitMode::Periodic;
  return Simulator(robot, m, g).run();
}

/// The periodic gait of the default robot at 0.1 m/s, derived by hand: its areas have stroke
/// c = 0.755 - 0.245 m along x, a leg stands c / v and flies (lambda + 2h) / v_f with
/// lambda = v T, so T = c / v + (v T + 2h) / v_f, i.e. T = (c / v + 2h / v_f) / (1 - v / v_f).
struct DefaultCycle {
  double c = 0.755 - 0.245, v = 0.1, vf = 5.0, h = 0.1;
  double T = (c / v + 2 * h / vf) / (1 - v / vf);
  double lambda = v * T;
  double beta = (c / v) / T;
};
}  // namespace

TEST_CASE("the periodic gait on the default robot walks with the hand-derived cycle and McGhee-Frank's margin",
          "[periodic][run]") {
  const RunResult r = periodic_forward(default_robot().model);
  const DefaultCycle d;
  CHECK(r.success);
  CHECK(r.periodic.at("duty_factor").get<double>() == Approx(d.beta).epsilon(1e-9));
  CHECK(r.periodic.at("stride").get<double>() == Approx(d.lambda).epsilon(1e-9));
  // The CoM at the centre of the foot rectangle: McGhee and Frank's margin lambda (beta - 3/4).
  CHECK(r.min_longitudinal_margin == Approx(d.lambda * (d.beta - 0.75)).margin(1e-9));
  for (std::size_t i = 0; i + 4 < r.sequence.size(); ++i) CHECK(r.sequence[i] == r.sequence[i + 4]);
}

TEST_CASE("the periodic gait loses the CoM offset from its margin on the rear-CoM robot", "[periodic][run]") {
  const RunResult r = periodic_forward(
      load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/dresscher2014-rear-com.json").model);
  const DefaultCycle d;
  CHECK(r.success);
  // With the CoM 0.1 m behind the feet's centre the margin is lambda (beta - 3/4) - 0.1.
  CHECK(r.min_longitudinal_margin == Approx(d.lambda * (d.beta - 0.75) - 0.1).margin(1e-9));
}
