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

}  // namespace

TEST_CASE("the periodic wave gait reproduces the McGhee-Frank margin S_L = lambda (beta - 3/4)", "[periodic][theory]") {
  // T = 2h / (v_f (1 - beta) - v), lambda = v T, stroke R = beta lambda <= L.
  const std::vector<Case> cases{{0.75, 0.3, 1.0}, {0.8, 0.2, 1.0}, {0.85, 0.4, 1.2}, {0.9, 0.1, 0.8}, {0.95, 0.1, 2.0},
                                {0.78, 0.5, 1.5}};
  for (const Case& k : cases) {
    const double T = 2 * 0.1 / (5.0 * (1 - k.beta) - k.speed);
    const double lambda = k.speed * T;
    const double stroke = k.beta * lambda;
    REQUIRE(stroke <= k.spacing);
    const RobotModel robot = rectangle_robot(stroke, k.spacing);
    MotionSpec m;
    m.speed = k.speed;
    m.duration = 3 * T;
    GaitParams g;
    g.mode = GaitMode::Periodic;
    g.duty_factor = k.beta;
    SimOptions o;
    o.record = false;
    const RunResult r = Simulator(robot, m, g, o).run();
    INFO("beta " << k.beta << ", v " << k.speed << ", L " << k.spacing << ", lambda " << lambda);
    CHECK(r.periodic.at("period").get<double>() == Approx(T).epsilon(1e-12));
    CHECK(r.periodic.at("stride").get<double>() == Approx(lambda).epsilon(1e-12));
    CHECK(std::abs(r.min_longitudinal_margin - lambda * (k.beta - 0.75)) <= 1e-9);
    if (k.beta > 0.75) {
      CHECK(r.success);  // three full cycles
    } else {
      // S_L = 0: the CoM is on the support boundary at every lift; the exact test then decides on
      // the last bit of the double positions, and at the first such lift this run leaves support.
      CHECK(r.end_time <= T);
    }
  }
}

TEST_CASE("the periodic gait's top speed is the beta = 3/4 limit v = c v_f / (4c + 6h)", "[periodic][theory]") {
  const double c = 0.51, vf = 5.0, h = 0.1;
  CHECK(PeriodicGait::top_speed(c, vf, h) == Approx(0.51 * 5.0 / (4 * 0.51 + 6 * 0.1)));
  // beta from the chord at that speed is 3/4: beta = c (v_f - v) / (2 h v + c v_f)
  const double v = PeriodicGait::top_speed(c, vf, h);
  CHECK(c * (vf - v) / (2 * h * v + c * vf) == Approx(0.75));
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
}  // namespace

TEST_CASE("the periodic gait on the default robot walks and keeps the whole-run invariants", "[periodic][run]") {
  const RunResult r = periodic_forward(default_robot().model);
  CHECK(r.success);
  // The CoM at the centre of the foot rectangle: McGhee and Frank's margin lambda (beta - 3/4).
  const double beta = r.periodic.at("duty_factor").get<double>(), lambda = r.periodic.at("stride").get<double>();
  CHECK(r.min_longitudinal_margin == Approx(lambda * (beta - 0.75)).margin(1e-9));
  for (std::size_t i = 0; i + 4 < r.sequence.size(); ++i) CHECK(r.sequence[i] == r.sequence[i + 4]);
}

TEST_CASE("the periodic gait loses the CoM offset from its margin on the rear-CoM robot", "[periodic][run]") {
  const RunResult r = periodic_forward(
      load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/dresscher2014-rear-com.json").model);
  CHECK(r.success);
  // With the CoM 0.1 m behind the feet's centre the margin is lambda (beta - 3/4) - 0.1.
  const double beta = r.periodic.at("duty_factor").get<double>(), lambda = r.periodic.at("stride").get<double>();
  CHECK(r.min_longitudinal_margin == Approx(lambda * (beta - 0.75) - 0.1).margin(1e-9));
}
