// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/robot/three_dof_leg.hpp"

using namespace crawlsim;

namespace {
std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
const std::string kSource = CRAWLSIM_SOURCE_DIR;
}  // namespace

TEST_CASE("the embedded default robot is the shipped config file, byte for byte", "[config]") {
  CHECK(std::string(embedded_default_robot_json()) == read_text(kSource + "/configs/robots/dresscher2014.json"));
}

TEST_CASE("the default robot reads Fig. 14 as the initial condition: CoM at the body origin, feet 0.1 m forward",
          "[config]") {
  const RobotModel r = default_robot().model;
  CHECK(r.stroke_x() == Approx(0.51));
  CHECK(r.gap_d() == Approx(0.49));
  CHECK(r.com_B.x() == 0.0);
  CHECK(r.com_B.y() == 0.0);
  CHECK(r.leg(LegId::LF).initial_foot_B.x() == Approx((0.245 + 0.755) / 2 + 0.1));
  CHECK(r.leg(LegId::RR).initial_foot_B.x() == Approx((-0.755 - 0.245) / 2 + 0.1));
  CHECK(r.leg(LegId::LF).initial_foot_B.y() == Approx((0.40 + 0.70) / 2));
  Vec2 centroid(0.0, 0.0);
  for (const LegModel& m : r.legs) centroid += m.initial_foot_B / 4.0;
  CHECK(r.com_B.x() - centroid.x() == Approx(-0.1));
}

TEST_CASE("the default robot's initial condition turns with the motion: the CoM starts 0.1 m behind the feet along it",
          "[config][stance]") {
  const RobotModel r = default_robot().model;
  REQUIRE(r.start_com_offset_motion.has_value());
  for (double deg : {0.0, 45.0, 90.0, 180.0, 233.0, 360.0}) {
    INFO("direction " << deg << " deg");
    const double a = deg * kPi / 180.0;
    const PerLeg<Vec2> feet = r.initial_feet_B(a);
    Vec2 centroid(0.0, 0.0);
    for (const Vec2& f : feet) centroid += f / 4.0;
    CHECK(r.com_B.x() - centroid.x() == Approx(-0.1 * std::cos(a)).margin(1e-12));
    CHECK(r.com_B.y() - centroid.y() == Approx(-0.1 * std::sin(a)).margin(1e-12));
    for (const LegModel& m : r.legs) {
      const Vec2& f = feet[m.id];
      CHECK(m.area.contains_B(f));
      CHECK((f - m.area.centroid_B()).norm() == Approx(0.1));
    }
  }
  const PerLeg<Vec2> forward = r.initial_feet_B(0.0);
  for (const LegModel& m : r.legs) CHECK(forward[m.id] == m.initial_foot_B);
}

TEST_CASE("an initial condition that turns with the motion must keep the CoM supported in every direction",
          "[config][stance]") {
  // Areas 0.3 m wide whose centroids are 0.1 m apart across (y = ±0.05): the CoM is 0.05 m
  // inside the support pattern sideways, so a 0.1-m offset turned to 90 deg leaves it.
  auto doc = nlohmann::json::parse(embedded_default_robot_json());
  for (auto& leg : doc["legs"]) {
    const double side = leg["reachable_area"]["y"][0].get<double>() > 0 ? 1.0 : -1.0;
    leg["reachable_area"]["y"] = side > 0 ? nlohmann::json{-0.10, 0.20} : nlohmann::json{-0.20, 0.10};
    leg["pivot"][1] = side * 0.05;
  }
  CHECK_THROWS_WITH(parse_robot(doc, "thin.json"), Catch::Contains("/initial_stance/com_offset") && Catch::Contains("support pattern"));
  doc["initial_stance"]["frame"] = "body";
  CHECK_NOTHROW(parse_robot(doc, "thin.json"));
}

TEST_CASE("a body-frame initial condition does not turn with the motion", "[config][stance]") {
  const RobotModel r = load_robot_file(kSource + "/configs/robots/three-dof-leg.json").model;
  CHECK_FALSE(r.start_com_offset_motion.has_value());
  const PerLeg<Vec2> feet = r.initial_feet_B(kPi / 2);
  for (const LegModel& m : r.legs) CHECK(feet[m.id] == m.initial_foot_B);
}

TEST_CASE("the rear-CoM robot keeps the earlier reading: CoM 0.1 m behind, feet at the area centres", "[config]") {
  const RobotModel r = load_robot_file(kSource + "/configs/robots/dresscher2014-rear-com.json").model;
  CHECK(r.com_B.x() == Approx(-0.1));
  CHECK(r.leg(LegId::LF).initial_foot_B.x() == Approx((0.245 + 0.755) / 2));
  CHECK(r.leg(LegId::LR).initial_foot_B.y() == Approx((0.40 + 0.70) / 2));
}

TEST_CASE("com_offset cannot be combined with explicit feet", "[config]") {
  auto doc = nlohmann::json::parse(embedded_default_robot_json());
  doc["initial_stance"]["feet"] = {{"LF", {0.5, 0.55}}, {"RF", {0.5, -0.55}}, {"RR", {-0.5, -0.55}}, {"LR", {-0.5, 0.55}}};
  CHECK_THROWS_WITH(parse_robot(doc, "r.json"), Catch::Contains("/initial_stance/com_offset"));
}

TEST_CASE("a clockwise polygon is accepted and normalised to counter-clockwise", "[config]") {
  auto doc = nlohmann::json::parse(embedded_default_robot_json());
  doc["legs"][0]["reachable_area"] = {{"type", "polygon"},
                                      {"vertices", {{0.245, 0.40}, {0.245, 0.70}, {0.755, 0.70}, {0.755, 0.40}}}};
  const RobotModel r = parse_robot(doc, "cw.json").model;
  CHECK(r.leg(LegId::LF).area.area() == Approx(0.51 * 0.30));
}

TEST_CASE("every bad-input corpus file is refused with its expected message", "[config][bad-input]") {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource + "/tests/data/bad")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const std::string path = entry.path().string();
    std::string expect = read_text(entry.path().string().substr(0, path.size() - 5) + ".expect");
    expect.erase(expect.find_last_not_of("\n") + 1);
    INFO(path);
    try {
      load_robot_file(path);
      FAIL("accepted " << path);
    } catch (const ConfigError& e) {
      CHECK(e.file() == path);
      CHECK_THAT(std::string(e.what()), Catch::Contains(expect));
    }
  }
  CHECK(files >= 15);
}

TEST_CASE("motion and gait files are validated with JSON pointers", "[config]") {
  CHECK_THROWS_WITH(parse_motion(nlohmann::json::parse(R"({"type": "hop"})"), "m.json"),
                    Catch::Contains("m.json: /type: expected one of crab, turn, crab-turn"));
  CHECK_THROWS_WITH(parse_motion(nlohmann::json::parse(R"({"type": "crab", "speed": 0})"), "m.json"),
                    Catch::Contains("/speed: must be between 0.0001 and 10"));
  const MotionSpec m = parse_motion(nlohmann::json::parse(R"({"type": "crab", "crab_angle": "90deg"})"), "m.json");
  CHECK(m.crab_angle == Approx(3.14159265358979323846 / 2));
  CHECK_THROWS_WITH(parse_gait(nlohmann::json::parse(R"({"mode": "wave", "lift_samples": 2.5})"), "g.json"),
                    Catch::Contains("g.json: /lift_samples: expected an integer"));
}

TEST_CASE("the 3-DOF leg's derived polygon lies inside the true reachable area", "[config][kinematics]") {
  const RobotConfig cfg = load_robot_file(kSource + "/configs/robots/three-dof-leg.json");
  const auto& leg_json = cfg.source["legs"][0]["reachable_area"];
  ThreeDofLegParams p;
  p.coxa = leg_json["coxa"];
  p.femur = leg_json["femur"];
  p.tibia = leg_json["tibia"];
  p.height = leg_json["height"];
  p.mount_yaw = 3.14159265358979323846 / 2;
  p.hip_yaw_limits = Eigen::Vector2d(leg_json["hip_yaw_limits"][0].get<double>(), leg_json["hip_yaw_limits"][1].get<double>());
  p.hip_pitch_limits = Eigen::Vector2d(leg_json["hip_pitch_limits"][0].get<double>(), leg_json["hip_pitch_limits"][1].get<double>());
  p.knee_limits = Eigen::Vector2d(leg_json["knee_limits"][0].get<double>(), leg_json["knee_limits"][1].get<double>());
  const ThreeDofLeg kin(p);
  const LegModel& lf = cfg.model.leg(LegId::LF);
  const auto& verts = lf.area.vertices_B();
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const Vec2& v : verts) {
    xmin = std::min(xmin, v.x()); xmax = std::max(xmax, v.x());
    ymin = std::min(ymin, v.y()); ymax = std::max(ymax, v.y());
  }
  int inside = 0;
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 60; ++j) {
      const Vec2 q(xmin + (xmax - xmin) * i / 60.0, ymin + (ymax - ymin) * j / 60.0);
      if (!lf.area.contains_B(q)) continue;
      ++inside;
      const Vec2 rel = q - lf.pivot_B;
      // leg frame: rotate by -mount_yaw
      const Eigen::Vector3d foot_L(rel.y(), -rel.x(), -p.height);
      const auto qsol = kin.inverse(foot_L);
      INFO("point " << q.transpose());
      REQUIRE(qsol);
      const Eigen::Vector3d back = kin.forward(*qsol);
      CHECK((back - foot_L).norm() == Approx(0.0).margin(1e-9));
    }
  CHECK(inside > 500);
}

TEST_CASE("a robot's moving mass and controller are read with their defaults where absent", "[config][commanded]") {
  auto doc = nlohmann::json::parse(embedded_default_robot_json());
  const RobotModel plain = parse_robot(doc, "r.json").model;
  CHECK(plain.moving_mass_kg() == 10.0);  // body.mass
  // The pivots at (±0.5, ±0.25) around a CoM at the origin: ρ² = (0.25 + 0.0625)/3.
  CHECK(plain.moving_mass_yaw_inertia() == Approx(10.0 * (0.25 + 0.0625) / 3.0));
  doc["body"].erase("mass");
  CHECK(parse_robot(doc, "r.json").model.moving_mass_kg() == 1.0);
  CHECK(plain.controller.natural_frequency_rad_s == ImpedanceParams{}.natural_frequency_rad_s);
  doc["moving_mass"] = {{"mass", 12.0}, {"damping", 3.0}};
  doc["controller"] = {{"max_acceleration", 0.4}, {"period", 0.02}};
  const RobotModel set = parse_robot(doc, "r.json").model;
  CHECK(set.moving_mass_kg() == 12.0);
  CHECK(set.moving_mass_yaw_inertia() == Approx(12.0 * (0.25 + 0.0625) / 3.0));
  CHECK(set.moving_mass.damping_Ns_per_m == 3.0);
  CHECK(set.controller.max_acceleration_mps2 == 0.4);
  CHECK(set.controller.period_s == 0.02);
  CHECK(set.controller.damping_ratio == 1.0);
  // A loop sampled too slowly for its stiffness or its damping is refused, naming the field.
  doc["controller"] = {{"natural_frequency", 100.0}, {"period", 0.006}};
  CHECK_THROWS_WITH(parse_robot(doc, "r.json"), Catch::Contains("r.json: /controller/period: natural_frequency × period"));
  doc["controller"] = {{"natural_frequency", 100.0}, {"period", 0.005}, {"damping_ratio", 10.0}};  // ωT = 0.5, 2ζωT = 10
  CHECK_THROWS_WITH(parse_robot(doc, "r.json"), Catch::Contains("r.json: /controller/damping_ratio: 2 × damping_ratio"));
  doc["controller"] = {{"natural_frequency", 100.0}, {"period", 0.005}, {"damping_ratio", 1.0}};  // 2ζωT = 1: the limit
  CHECK(parse_robot(doc, "r.json").model.controller.damping_ratio == 1.0);
}
