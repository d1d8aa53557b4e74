// SPDX-License-Identifier: MIT
// The URDF importer against the robots the project wrote by hand: the three-dof robot's URDF
// imports to three-dof-leg.json's areas and walks; a mammal-style quadruped imports and walks.
#include <catch2/catch.hpp>

#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/urdf_import.hpp"
#include "crawlsim/robot/joint_chain.hpp"
#include "crawlsim/theory/vmax.hpp"
#include "sim_fixture.hpp"

using namespace crawlsim;

namespace {

const std::string kUrdfDir = std::string(CRAWLSIM_SOURCE_DIR) + "/configs/urdf/";

RobotModel imported(const std::string& urdf, double height, std::optional<Vec2> com_offset = std::nullopt) {
  UrdfImportOptions o;
  o.height_m = height;
  o.com_offset_m = com_offset;
  return parse_robot(import_urdf_file(kUrdfDir + urdf, o).robot, urdf).model;
}

double vmax_of(const RobotModel& r) { return compute_vmax(vmax_inputs_from_robot(r, "")).vmax; }

}  // namespace

TEST_CASE("the three-dof robot's URDF imports to the areas of three-dof-leg.json", "[urdf][heavy]") {
  const RobotModel urdf = imported("three-dof-leg.urdf", 0.30, Vec2(-0.1, 0.0));
  const RobotModel json = load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/three-dof-leg.json").model;
  for (LegId id : kAllLegs) {
    INFO(leg_name(id));
    const auto& a = urdf.leg(id).area.vertices_B();
    const auto& b = json.leg(id).area.vertices_B();
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK((a[i] - b[i]).norm() < 1e-12);
    CHECK((urdf.leg(id).pivot_B - json.leg(id).pivot_B).norm() < 1e-15);
    CHECK((urdf.leg(id).initial_foot_B - json.leg(id).initial_foot_B).norm() < 1e-12);
  }
  CHECK(std::abs(vmax_of(urdf) - vmax_of(json)) < 1e-9);
  CHECK(urdf.joint_names() == std::vector<std::string>{"hip_yaw", "hip_pitch", "knee"});
  // body + 4 × (coxa 0.2 + femur 0.5 + tibia 0.4) kg, as the URDF's inertials say
  REQUIRE(urdf.body.mass_kg);
  CHECK(*urdf.body.mass_kg == Approx(10.0 + 4 * (0.2 + 0.5 + 0.4)).epsilon(1e-12));
}

TEST_CASE("the imported three-dof robot walks forward as fast as three-dof-leg.json, and fails where it fails", "[urdf][heavy]") {
  const RobotModel urdf = imported("three-dof-leg.urdf", 0.30, Vec2(-0.1, 0.0));
  const RobotModel json = load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/three-dof-leg.json").model;
  for (double speed : {0.85, 0.9}) {
    INFO("speed " << speed);
    const RunResult a = test::run_motion(urdf, MotionType::Crab, speed, GaitMode::Wave);
    const RunResult b = test::run_motion(json, MotionType::Crab, speed, GaitMode::Wave);
    CHECK(a.success == (speed < 0.875));  // three-dof-leg.json's forward maximum on the 0.05 grid is 0.85 m/s
    CHECK(a.success == b.success);
    CHECK(a.end_time == b.end_time);
    CHECK(a.distance == b.distance);
  }
}

TEST_CASE("a mammal-style quadruped imports with its rotors folded in and walks forward and sideways", "[urdf][heavy]") {
  const RobotModel m = imported("mammal.urdf", 0.40);
  CHECK(m.joint_names() == std::vector<std::string>{"hip_abduct", "thigh", "knee"});
  // trunk 12 + imu 0.05 + 4 × (hip 0.6 + thigh rotor 0.1 + thigh 1.0 + knee rotor 0.1 + calf 0.3 + foot 0.05) kg
  REQUIRE(m.body.mass_kg);
  CHECK(*m.body.mass_kg == Approx(12.05 + 4 * 2.15).epsilon(1e-12));
  const auto* lf = dynamic_cast<const JointChainLeg*>(m.leg(LegId::LF).kinematics.get());
  REQUIRE(lf);
  CHECK_FALSE(as_three_dof(lf->params()));
  REQUIRE(lf->params().joints[0].link);
  CHECK(lf->params().joints[0].link->mass_kg == Approx(0.6 + 0.1));  // the hip with its thigh rotor
  CHECK(lf->params().joints[1].link->mass_kg == Approx(1.0 + 0.1));  // the thigh with its knee rotor
  CHECK(lf->params().joints[2].link->mass_kg == Approx(0.3 + 0.05));  // the calf with its foot
  for (double angle : {0.0, 0.5 * M_PI}) {
    INFO("crab angle " << angle);
    const RunResult r = test::run_motion(m, MotionType::Crab, 0.1, GaitMode::Wave, angle);
    CHECK(r.success);
    CHECK(r.end_time == Approx(25.0));
  }
}

TEST_CASE("importing the same URDF twice gives the same document", "[urdf][heavy]") {
  UrdfImportOptions o;
  o.height_m = 0.4;
  CHECK(import_urdf_file(kUrdfDir + "mammal.urdf", o).robot.dump() == import_urdf_file(kUrdfDir + "mammal.urdf", o).robot.dump());
}

TEST_CASE("the legs' joints share the common suffix of their URDF names", "[urdf]") {
  using Names = std::vector<std::array<std::string, 3>>;
  CHECK(role_names(Names{{"LF_hip_yaw", "LF_hip_pitch", "LF_knee"}, {"RF_hip_yaw", "RF_hip_pitch", "RF_knee"}}) ==
        std::array<std::string, 3>{"hip_yaw", "hip_pitch", "knee"});
  CHECK(role_names(Names{{"FL_hip_joint", "FL_thigh_joint", "FL_calf_joint"}, {"RR_hip_joint", "RR_thigh_joint", "RR_calf_joint"}}) ==
        std::array<std::string, 3>{"hip_joint", "thigh_joint", "calf_joint"});
  // "lhaa"/"rhaa" share "haa" but not after a separator: no role name, numbered joints
  CHECK(role_names(Names{{"lhaa", "lhfe", "lkfe"}, {"rhaa", "rhfe", "rkfe"}}) == std::array<std::string, 3>{"joint1", "joint2", "joint3"});
  CHECK(role_names(Names{{"a", "b", "c"}, {"a", "b", "c"}}) == std::array<std::string, 3>{"a", "b", "c"});
}

TEST_CASE("a massless world root joined to the base by a floating or fixed joint is not the base", "[urdf][heavy]") {
  const std::string mammal = read_input_file(kUrdfDir + "mammal.urdf");
  UrdfImportOptions o;
  o.height_m = 0.4;
  const nlohmann::json plain = import_urdf_text(mammal, "mammal.urdf", o).robot;
  for (const char* type : {"floating", "fixed"}) {
    INFO(type);
    std::string xml = mammal;
    const std::string robot = "<robot name=\"mammal\">";
    xml.replace(xml.find(robot), robot.size(),
                robot + "<link name=\"world\"/><joint name=\"w\" type=\"" + type +
                    "\"><parent link=\"world\"/><child link=\"trunk\"/><origin xyz=\"0 0 0.5\" rpy=\"0 0 0.3\"/></joint>");
    const nlohmann::json r = import_urdf_text(xml, "mammal.urdf", o).robot;
    CHECK(r["imported_from"]["base_link"] == "trunk");
    CHECK(r["legs"] == plain["legs"]);
    CHECK(r["body"] == plain["body"]);
  }
}
