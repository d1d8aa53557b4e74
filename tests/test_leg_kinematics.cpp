// SPDX-License-Identifier: MIT
// The statics and the actuator outputs take the joints from the legs' LegKinematics: a
// test-only two-joint leg with its own joint names replaces the three-dof legs.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/report/actuator_table.hpp"
#include "crawlsim/report/run_drawing.hpp"
#include "crawlsim/robot/leg_kinematics.hpp"
#include "crawlsim/robot/three_dof_leg.hpp"
#include "crawlsim/io/run_writer.hpp"
#include "crawlsim/sim/simulator.hpp"
#include "sim_fixture.hpp"

using namespace crawlsim;

namespace {

/// @brief A test-only leg of two joints: "swivel" turns a rigid strut of length `length` about
/// z, "lift" pitches it down. It reaches only its sphere; inverse kinematics ignoring limits
/// gives the angles pointing the strut at the foot.
class SwivelLiftLeg final : public LegKinematics {
 public:
  SwivelLiftLeg(double length, double height, double mount_yaw) : length_(length), height_(height), mount_yaw_(mount_yaw) {}

  const std::vector<std::string>& joint_names() const override { return names_; }
  Eigen::Vector2d limits(int joint) const override { return joint == 0 ? Eigen::Vector2d(-0.5, 0.5) : Eigen::Vector2d(0.4, 0.45); }
  double pivot_height() const override { return height_; }
  double mount_yaw() const override { return mount_yaw_; }
  Eigen::Vector3d forward(const JointVector& q) const override {
    return Eigen::Vector3d(length_ * std::cos(q[1]) * std::cos(q[0]), length_ * std::cos(q[1]) * std::sin(q[0]),
                           -length_ * std::sin(q[1]));
  }
  FootJacobian jacobian(const JointVector& q) const override {
    FootJacobian j(3, 2);
    j << -length_ * std::cos(q[1]) * std::sin(q[0]), -length_ * std::sin(q[1]) * std::cos(q[0]),
          length_ * std::cos(q[1]) * std::cos(q[0]), -length_ * std::sin(q[1]) * std::sin(q[0]),
          0.0, -length_ * std::cos(q[1]);
    return j;
  }
  std::optional<JointVector> inverse(const Eigen::Vector3d& foot_L) const override {
    auto q = inverse_ignoring_limits(foot_L);
    if (!q) return std::nullopt;
    for (bool out : outside_limits(*q))
      if (out) return std::nullopt;
    return q;
  }
  std::optional<JointVector> inverse_ignoring_limits(const Eigen::Vector3d& foot_L) const override {
    const double rho = std::hypot(foot_L.x(), foot_L.y());
    if (rho == 0.0) return std::nullopt;
    return JointVector(Eigen::Vector2d(std::atan2(foot_L.y(), foot_L.x()), std::atan2(-foot_L.z(), rho)));
  }

 private:
  std::vector<std::string> names_{"swivel", "lift"};
  double length_, height_, mount_yaw_;
};

RobotModel swivel_lift_robot() {
  RobotModel robot = load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/three-dof-leg.json").model;
  for (LegModel& leg : robot.legs) {
    const ThreeDofLegParams p = leg.three_dof.value();
    leg.three_dof.reset();
    leg.kinematics = std::make_shared<const SwivelLiftLeg>(0.6, p.height, p.mount_yaw);
  }
  return robot;
}

RunResult walk(const RobotModel& robot) {
  SimOptions o;
  o.record = true;
  return test::run_motion(robot, MotionType::Crab, 0.3, GaitMode::Wave, 0.0, 2.0, 2.0, o);
}

}  // namespace

TEST_CASE("the three-dof leg is a LegKinematics naming hip_yaw, hip_pitch and knee with its limits", "[statics][kinematics]") {
  ThreeDofLegParams p;
  p.hip_yaw_limits = {-0.4, 0.3};
  p.hip_pitch_limits = {-0.9, 0.8};
  p.knee_limits = {0.1, 2.2};
  const ThreeDofLeg leg(p);
  const LegKinematics& k = leg;
  CHECK(k.joint_names() == std::vector<std::string>{"hip_yaw", "hip_pitch", "knee"});
  CHECK(k.joint_count() == 3);
  CHECK(k.limits(0) == p.hip_yaw_limits);
  CHECK(k.limits(1) == p.hip_pitch_limits);
  CHECK(k.limits(2) == p.knee_limits);
  // q = (0.5, -1.0, 0.1): hip yaw 0.1 above 0.3, hip pitch 0.1 below −0.9, knee on its limit.
  const JointVector q = Eigen::Vector3d(0.5, -1.0, 0.1);
  CHECK(k.outside_limits(q) == std::vector<bool>{true, true, false});
  CHECK(k.limit_excess(q)[0] == Approx(0.5 - 0.3));
  CHECK(k.limit_excess(q)[1] == Approx(-0.9 - -1.0));
  CHECK(k.limit_excess(q)[2] == 0.0);
}

TEST_CASE("a run with two-joint legs names its joints in the actuator JSON, the table and the timeline",
          "[statics][kinematics][run]") {
  const RobotModel robot = swivel_lift_robot();
  CHECK(robot.has_leg_kinematics());
  CHECK(robot.joint_names() == std::vector<std::string>{"swivel", "lift"});
  const RunResult r = walk(robot);
  REQUIRE(r.actuators);
  const nlohmann::json a = r.actuators->to_json();
  for (const char* leg : {"LF", "RF", "RR", "LR"}) {
    INFO(leg);
    REQUIRE(a["legs"].contains(leg));
    CHECK(a["legs"][leg].size() == 2);
    CHECK(a["legs"][leg].contains("swivel"));
    CHECK(a["legs"][leg].contains("lift"));
  }
  CHECK(a["joints"].size() == 2);
  CHECK(a["joints"]["lift"]["peak_abs_torque_Nm"].is_object());
  CHECK(a["joint_limits"]["largest_excess_rad"].size() == 2);

  const std::string text = actuator_table(a, "two-joint legs", TableFormat::Text, robot.joint_names());
  CHECK_THAT(text, Catch::Contains("  LF   swivel"));
  CHECK_THAT(text, Catch::Contains("  all  lift"));
  CHECK_THAT(text, !Catch::Contains("knee"));
  CHECK_THAT(text, !Catch::Contains("hip_yaw"));
  const std::string md = actuator_table(a, "two-joint legs", TableFormat::Markdown, robot.joint_names());
  CHECK_THAT(md, Catch::Contains("| all | swivel |"));

  const test::TimelineTable tl = test::TimelineTable::parse(r.timeline_csv);
  for (const char* column : {"LF_q1", "LF_q2", "LF_qd1", "LF_qd2", "LF_tau1", "LF_tau2"}) CHECK(tl.has(column));
  CHECK_FALSE(tl.has("LF_q3"));
  CHECK_FALSE(tl.has("LF_tau3"));

  // The lift joint's limits [0.4, 0.45] rad are narrower than the walk's pitch, so it leaves them;
  // every joint_limit event names one of the model's joints (or the reach).
  int lift_events = 0;
  for (const auto& e : r.events()) {
    if (e.at("event") != "joint_limit") continue;
    const std::string joint = e.at("joint");
    CHECK((joint == "swivel" || joint == "lift" || joint == "reach"));
    lift_events += joint == "lift";
  }
  CHECK(lift_events > 0);
  // The sweep's envelope has one torque per joint of the robot, in the robot's order.
  REQUIRE(envelope_joint_names(robot) == std::vector<std::string>{"swivel", "lift"});
  const ActuatorEnvelope e = r.actuators->envelope(envelope_joint_names(robot));
  REQUIRE(e.peak_torque_Nm.size() == 2);
  CHECK(e.peak_torque_Nm[0] == a["joints"]["swivel"]["peak_abs_torque_Nm"]["value"].get<double>());
  CHECK(e.peak_torque_Nm[1] == a["joints"]["lift"]["peak_abs_torque_Nm"]["value"].get<double>());
}

TEST_CASE("the two-joint leg's torques are J^T of the foot force, each joint from its own Jacobian column",
          "[statics][kinematics]") {
  // τ = −Jᵀ f: with the strut pointing straight out (q = 0) a vertical ground force f_z on the
  // foot at distance L loads the lift joint by −(−L)·f_z = L f_z and the swivel not at all.
  const SwivelLiftLeg leg(0.6, 0.3, 0.0);
  const JointVector q = Eigen::Vector2d(0.0, 0.0);
  const Eigen::Vector3d f(0.0, 0.0, 50.0);
  const Eigen::VectorXd tau = -leg.jacobian(q).transpose() * f;
  CHECK(tau.size() == 2);
  CHECK(tau[0] == 0.0);
  CHECK(tau[1] == Approx(0.6 * 50.0));
}

TEST_CASE("gait.svg draws one torque panel per joint of the timeline, named from the robot config or by number",
          "[statics][kinematics][run]") {
  const RobotModel swivel = swivel_lift_robot();
  const RunResult two = walk(swivel);
  const nlohmann::json no_robot{{"motion", {{"type", "crab"}, {"speed", 0.3}}}, {"gait", {{"mode", "wave"}}}};
  std::string events;
  for (const std::string& line : two.event_lines) events += line + "\n";
  const auto files = run_drawings("two", {two.timeline_csv, events, run_summary(two, no_robot).dump()});
  const std::string& gait = files.at(1).second;
  // The test-only model is in no config, so its two panels are numbered.
  CHECK_THAT(gait, Catch::Contains("id=\"torque-joint-1\""));
  CHECK_THAT(gait, Catch::Contains("id=\"torque-joint-2\""));
  CHECK_THAT(gait, !Catch::Contains("id=\"torque-joint-3\""));
  CHECK_THAT(gait, !Catch::Contains("torque-knee"));
  // The three-dof robot's config names them.
  const RobotConfig three = load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/three-dof-leg.json");
  const RunResult r = walk(three.model);
  events.clear();
  for (const std::string& line : r.event_lines) events += line + "\n";
  nlohmann::json config = no_robot;
  config["robot"] = three.source;
  const std::string gait3 = run_drawings("three", {r.timeline_csv, events, run_summary(r, config).dump()}).at(1).second;
  for (const char* id : {"torque-hip-yaw", "torque-hip-pitch", "torque-knee"}) CHECK_THAT(gait3, Catch::Contains(id));
  CHECK_THAT(gait3, Catch::Contains("knee τ3 [N·m]"));
}
