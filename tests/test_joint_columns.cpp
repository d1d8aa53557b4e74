// SPDX-License-Identifier: MIT
// The sweep's and the report's actuator columns follow the robot's joint names: one torque
// column per name, in the names' order, whatever their number.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "crawlsim/experiment/sweep_tables.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/report/report_data.hpp"
#include "crawlsim/report/report_sections.hpp"

using namespace crawlsim;

namespace {

SweepSpec one_run_spec() {
  SweepSpec spec;
  spec.gaits = {GaitMode::Wave};
  spec.params = {0.0};
  spec.speeds = {0.2};
  return spec;
}

/// A successful run whose k-th joint peaks at 1.5 + k N·m.
RunRecord run_with_torques(std::size_t joints) {
  RunRecord r;
  r.success = true;
  ActuatorEnvelope e;
  e.forces = e.joints = true;
  e.peak_normal_force_N = 50.0;
  e.max_friction_coefficient = 0.25;
  for (std::size_t k = 0; k < joints; ++k) e.peak_torque_Nm.push_back(1.5 + static_cast<double>(k));
  e.peak_joint_speed_rad_s = 3.0;
  e.peak_power_W = 7.0;
  r.actuators = e;
  return r;
}

std::string max_velocity_text(const std::vector<std::string>& joints, std::optional<RunRecord> record) {
  const SweepSpec spec = one_run_spec();
  const std::vector<RunRecord> records{record ? *record : RunRecord{}};
  return max_velocity_csv(spec, enumerate_runs(spec), records, joints, std::nullopt);
}

std::vector<std::string> cells_after(const CsvTable& csv, const std::string& first_column, std::size_t n) {
  std::vector<std::string> out;
  const std::size_t c = csv.column(first_column);
  for (std::size_t k = 0; k < n; ++k) out.push_back(csv.header().at(c + k) + "=" + csv.text(0, c + k));
  return out;
}

}  // namespace

TEST_CASE("max_velocity.csv has one torque column per joint name, in the names' order", "[sweep][kinematics]") {
  const std::vector<std::string> two{"swivel", "lift"}, four{"a_yaw", "b", "c", "d_knee"};
  const CsvTable csv2 = CsvTable::parse(max_velocity_text(two, run_with_torques(2)), "two.csv");
  CHECK(cells_after(csv2, "max_friction_coefficient", 4) ==
        std::vector<std::string>{"max_friction_coefficient=0.25", "peak_torque_swivel_Nm=1.5", "peak_torque_lift_Nm=2.5",
                                 "peak_joint_speed_rad_s=3"});
  const CsvTable csv4 = CsvTable::parse(max_velocity_text(four, run_with_torques(4)), "four.csv");
  CHECK(cells_after(csv4, "peak_torque_a_yaw_Nm", 5) ==
        std::vector<std::string>{"peak_torque_a_yaw_Nm=1.5", "peak_torque_b_Nm=2.5", "peak_torque_c_Nm=3.5",
                                 "peak_torque_d_knee_Nm=4.5", "peak_joint_speed_rad_s=3"});
  // A run without actuator peaks leaves every actuator cell empty: 2 + 4 + 2 of them.
  const CsvTable empty = CsvTable::parse(max_velocity_text(four, std::nullopt), "empty.csv");
  for (std::size_t k = empty.column("peak_normal_force_N"); k <= empty.column("peak_power_W"); ++k) CHECK(empty.text(0, k).empty());
  CHECK(empty.column("peak_power_W") - empty.column("peak_normal_force_N") == 2 + 4 + 2 - 1);
}

TEST_CASE("a checkpoint line keeps as many torque peaks as the run had joints", "[sweep][kinematics]") {
  for (std::size_t joints : {2u, 4u}) {
    const auto back = RunRecord::from_line(run_with_torques(joints).to_json().dump());
    REQUIRE(back);
    REQUIRE(back->actuators);
    CHECK(back->actuators->peak_torque_Nm == run_with_torques(joints).actuators->peak_torque_Nm);
  }
}

TEST_CASE("the report's actuator requirements name a torque column per joint of max_velocity.csv", "[report][kinematics]") {
  const std::vector<std::string> four{"a_yaw", "b", "c", "d_knee"};
  const std::string path = (std::filesystem::temp_directory_path() / "crawlsim_test_joint_columns.csv").string();
  std::ofstream(path) << max_velocity_text(four, run_with_torques(4));
  const std::vector<MaxVelocityRow> rows = read_max_velocity(path, "crab");
  std::remove(path.c_str());
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].torque_joints == four);
  const std::string md = actuator_section("crab", rows);
  CHECK_THAT(md, Catch::Contains("| friction coefficient needed | peak a-yaw torque [N·m] | peak b torque [N·m] | "
                                 "peak c torque [N·m] | peak d-knee torque [N·m] | peak joint speed [rad/s] |"));
  // gait, curves, fastest run, force, friction, four torques, speed, power: 11 columns.
  CHECK_THAT(md, Catch::Contains("\n|---|---|---|---|---|---|---|---|---|---|---|\n"));
  CHECK_THAT(md, Catch::Contains("| 50.0 | 0.250 | 1.50 | 2.50 | 3.50 | 4.50 | 3.00 | 7.0 |\n"));
}
