// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/core/angle.hpp"
#include "crawlsim/theory/directional_vmax.hpp"
#include "crawlsim/theory/vmax.hpp"

using namespace crawlsim;

TEST_CASE("vmax with the paper's inputs gives eq. (5) and labels eqs. (1) and (3)", "[vmax]") {
  const VmaxResult r = compute_vmax(VmaxInputs{});
  CHECK(r.vmax == Approx((0.51 - 0.08) / (3 * 0.14)));
  CHECK(r.vmax == Approx(1.0238).margin(5e-5));
  REQUIRE(r.equations.size() == 3);
  CHECK(r.equations[0].label == "(1)");
  CHECK(r.equations[0].value == Approx(0.51 / (4 * 0.14)));
  CHECK(r.equations[1].label == "(3)");
  CHECK(r.equations[1].value == Approx(0.51 / (3 * 0.14)));
  CHECK(r.equations[2].label == "(4)");
}

TEST_CASE("vmax derived from the default robot solves eqs. (2) and (4) together", "[vmax]") {
  const RobotConfig robot = default_robot();
  const VmaxResult r = compute_vmax(vmax_inputs_from_robot(robot.model, robot.file));
  CHECK(r.inputs.l_step == Approx(0.755 - 0.245));
  REQUIRE(r.inputs.d);
  CHECK(*r.inputs.d == Approx(0.245 - (-0.245)));
  CHECK(r.vmax == Approx((0.51 + 0.49) / (7 * 0.14)));
  CHECK(r.vmax == Approx(1.0204).margin(5e-5));
  // Consistency with eq. (4): V = (l_step - a) / (3 t_step) with a = (l - d)/2, l = l_step + t_step V.
  const double l = 0.51 + 0.14 * r.vmax;
  CHECK(r.a_used == Approx((l - 0.49) / 2));
  CHECK(r.vmax == Approx((0.51 - r.a_used) / (3 * 0.14)));
}

TEST_CASE("vmax without a theory t_step derives it from the transfer profile", "[vmax]") {
  RobotConfig robot = default_robot();
  robot.model.transfer.theory_t_step.reset();
  const VmaxInputs in = vmax_inputs_from_robot(robot.model, robot.file);
  CHECK(in.t_step == Approx((0.51 + 2 * 0.1) / 5.0));
}

TEST_CASE("vmax json carries l_step, d and V", "[vmax]") {
  const RobotConfig robot = default_robot();
  const auto j = vmax_to_json(compute_vmax(vmax_inputs_from_robot(robot.model, robot.file)));
  CHECK(j.at("l_step").get<double>() == Approx(0.51));
  CHECK(j.at("d").get<double>() == Approx(0.49));
  CHECK(j.at("V").get<double>() == Approx(1.0 / 0.98));
}

TEST_CASE("vmax says so when d exceeds the step instead of printing a bound", "[vmax]") {
  const RobotModel square = load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/square-diagonal.json").model;
  const VmaxResult r = compute_vmax(vmax_inputs_from_robot(square, "square"));
  // d = 0.35 - (-0.35) = 0.7 m, l = 0.5 + t_step V with t_step = (0.5 + 0.2)/5: a = (l - d)/2 < 0.
  CHECK(r.a_used < 0.0);
  CHECK_FALSE(r.violation.empty());
  CHECK(vmax_to_json(r).at("V").is_null());
  VmaxInputs in;
  in.a = 1.0;
  in.l_step = 0.5;
  CHECK_FALSE(compute_vmax(in).violation.empty());
}

TEST_CASE("V_max along a crab angle is eq. (2)+(4) in closed form forward and backward", "[vmax][direction]") {
  const RobotModel robot = default_robot().model;
  for (double alpha : {0.0, kPi, 2 * kPi, -kPi}) {
    const DirectionalVmax v = directional_vmax(robot, alpha);
    INFO("alpha = " << alpha);
    CHECK(v.l_step == Approx(0.755 - 0.245));
    CHECK(v.d == Approx(0.245 - (-0.245)));
    REQUIRE(v.vmax);
    CHECK(*v.vmax == Approx((0.51 + 0.49) / (7 * 0.14)));
  }
}

namespace {
/// Brute force, independent of the polygon code: the longest chord along u and the extremes of
/// p·u of an axis-aligned rectangle by dense sampling.
struct Sampled {
  double chord = 0.0, lo = 1e9, hi = -1e9;
};
Sampled sample_rectangle(double x0, double x1, double y0, double y1, const Vec2& u) {
  Sampled s;
  const Vec2 n(-u.y(), u.x());
  const Vec2 c(0.5 * (x0 + x1), 0.5 * (y0 + y1));
  const auto inside = [&](const Vec2& p) { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; };
  for (int i = -400; i <= 400; ++i) {
    double first = 1e9, last = -1e9;
    for (int k = -800; k <= 800; ++k) {
      const Vec2 p = c + n * (i * 1e-3) + u * (k * 1e-3);
      if (!inside(p)) continue;
      first = std::min(first, k * 1e-3);
      last = std::max(last, k * 1e-3);
      s.lo = std::min(s.lo, p.dot(u));
      s.hi = std::max(s.hi, p.dot(u));
    }
    s.chord = std::max(s.chord, last - first);
  }
  return s;
}
}  // namespace

TEST_CASE("V_max along oblique crab angles matches a brute-force geometric computation", "[vmax][direction]") {
  const RobotModel robot = default_robot().model;
  for (double deg : {15.0, 30.0, 40.0, 50.0, 60.0, 120.0, 135.0, 160.0, 200.0, 300.0, 330.0}) {
    const double alpha = deg * kPi / 180.0;
    const Vec2 u(std::cos(alpha), std::sin(alpha));
    const Sampled lf = sample_rectangle(0.245, 0.755, 0.40, 0.70, u), rf = sample_rectangle(0.245, 0.755, -0.70, -0.40, u),
                  rr = sample_rectangle(-0.755, -0.245, -0.70, -0.40, u), lr = sample_rectangle(-0.755, -0.245, 0.40, 0.70, u);
    const DirectionalVmax v = directional_vmax(robot, alpha);
    INFO("crab angle " << deg << " deg, sector " << v.sector);
    CHECK(v.l_step == Approx(lf.chord).margin(3e-3));
    // Pairs front/rear: along the body x axis in sectors 0 and 2, across it in 1 and 3.
    const bool along_x = v.sector % 2 == 0;
    const double u_x = u.x(), u_y = u.y();
    double d = 0.0;
    if (along_x) d = u_x > 0 ? std::min(lf.lo - lr.hi, rf.lo - rr.hi) : std::min(lr.lo - lf.hi, rr.lo - rf.hi);
    else d = u_y > 0 ? std::min(lf.lo - rf.hi, lr.lo - rr.hi) : std::min(rf.lo - lf.hi, rr.lo - lr.hi);
    CHECK(v.d == Approx(d).margin(3e-3));
    const double t = 0.14 * (lf.chord + 0.2) / (0.51 + 0.2);
    const double vmax = (lf.chord + d) / (7 * t), l = lf.chord + t * vmax;
    if (d <= 0.0 || d > l) {
      CHECK_FALSE((d > l && v.vmax));
      continue;
    }
    REQUIRE(v.vmax);
    CHECK(*v.vmax == Approx(vmax).epsilon(0.01));
  }
}
