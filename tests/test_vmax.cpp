// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "crawlsim/io/robot_config.hpp"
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
