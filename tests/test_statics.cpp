// SPDX-License-Identifier: MIT
// Fig. 4's forces, joint angles, speeds and torques, checked along real runs against truth
// computed here from first principles (not by the code under test): Newton–Euler balance,
// barycentric weights, finite-difference Jacobians of the forward kinematics.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>

#include <Eigen/Geometry>

#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/robot/three_dof_leg.hpp"
#include "crawlsim/sim/simulator.hpp"
#include "crawlsim/statics/actuator_peaks.hpp"
#include "crawlsim/statics/force_distribution.hpp"
#include "crawlsim/statics/step_profile.hpp"
#include "timeline_table.hpp"

using namespace crawlsim;

namespace {

const std::string kSource = CRAWLSIM_SOURCE_DIR;
constexpr double g0 = 9.80665;  // standard gravity [m/s²]

using Table = test::TimelineTable;

RobotConfig three_dof_robot() { return load_robot_file(kSource + "/configs/robots/three-dof-leg.json"); }

MotionSpec motion(MotionType type, double speed, double duration) {
  MotionSpec m;
  m.type = type;
  m.speed = speed;
  m.duration = duration;
  m.radius = 2.0;
  return m;
}

struct Run {
  RunResult result;
  Table table;
};

Run simulate(const RobotModel& robot, const MotionSpec& m, double sample_period = 0.01) {
  SimOptions options;
  options.sample_period = sample_period;
  Simulator sim(robot, m, GaitParams{}, options);
  Run r{sim.run(), {}};
  r.table = Table::parse(r.result.timeline_csv);
  return r;
}

/// The CoM acceleration of the motion at a sample, derived from the path's geometry: zero on a
/// line; on a circle of radius r about its centre C, v²/r towards C (C = c0 + σ r ŷ for crab
/// angle 0, c0 the initial CoM).
Eigen::Vector3d expected_acceleration(const MotionSpec& m, const Vec2& com0, const Vec2& com) {
  if (m.type == MotionType::Crab) return Eigen::Vector3d::Zero();
  const Vec2 centre = com0 + Vec2(0.0, m.direction * m.radius);
  const Vec2 a = (centre - com) * (m.speed * m.speed / (m.radius * m.radius));
  return Eigen::Vector3d(a.x(), a.y(), 0.0);
}

Eigen::Vector3d rotate_z(double a, const Eigen::Vector3d& v) {
  return Eigen::Vector3d(std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y(), v.z());
}

}  // namespace

TEST_CASE("at every sample of crab, turn and crab-turn runs the feet carry m(a + g z) with zero moment about the CoM",
          "[statics]") {
  for (const RobotModel& robot : {three_dof_robot().model, default_robot().model}) {
    const double m_kg = *robot.body.mass_kg;
    for (MotionType type : {MotionType::Crab, MotionType::Turn, MotionType::CrabTurn}) {
      const MotionSpec spec = motion(type, type == MotionType::Crab ? 0.3 : 0.1, 6.0);
      const Run run = simulate(robot, spec);
      REQUIRE(run.table.rows.size() > 100);
      int three = 0, four = 0;
      for (std::size_t r = 0; r < run.table.rows.size(); ++r) {
        const Eigen::Vector3d c(run.table.at(r, "com_x"), run.table.at(r, "com_y"), robot.body.com_height_m);
        const Eigen::Vector3d F = m_kg * (expected_acceleration(spec, robot.com_B, c.head<2>()) + Eigen::Vector3d(0, 0, g0));
        Eigen::Vector3d sum_f = Eigen::Vector3d::Zero(), sum_m = Eigen::Vector3d::Zero();
        int stance = 0;
        for (LegId leg : kAllLegs) {
          const std::string n(leg_name(leg));
          const Eigen::Vector3d f(run.table.at(r, n + "_fx"), run.table.at(r, n + "_fy"), run.table.at(r, n + "_fz"));
          if (run.table.at(r, n + "_contact") == 0.0) {
            CHECK(f.norm() == 0.0);
            continue;
          }
          ++stance;
          const Eigen::Vector3d p(run.table.at(r, n + "_x"), run.table.at(r, n + "_y"), 0.0);
          sum_f += f;
          sum_m += (p - c).cross(f);
        }
        (stance == 3 ? three : four) += 1;
        CHECK((sum_f - F).norm() <= 1e-9 * F.norm());
        CHECK(sum_m.norm() <= 1e-9 * F.norm() * 1.0);  // lever scale 1 m
      }
      CHECK(three > 0);
      CHECK(four > 0);
    }
  }
}

TEST_CASE("with three stance feet on a straight path the vertical forces are m g times the CoM's barycentric coordinates",
          "[statics]") {
  const RobotModel robot = three_dof_robot().model;
  const double mg = *robot.body.mass_kg * g0;
  const Run run = simulate(robot, motion(MotionType::Crab, 0.3, 6.0));
  int checked = 0;
  for (std::size_t r = 0; r < run.table.rows.size(); ++r) {
    std::vector<std::string> legs;
    for (LegId leg : kAllLegs)
      if (run.table.at(r, std::string(leg_name(leg)) + "_contact") == 1.0) legs.emplace_back(leg_name(leg));
    if (legs.size() != 3) continue;
    std::array<Vec2, 3> p;
    for (int i = 0; i < 3; ++i) p[i] = Vec2(run.table.at(r, legs[i] + "_x"), run.table.at(r, legs[i] + "_y"));
    const Vec2 c(run.table.at(r, "com_x"), run.table.at(r, "com_y"));
    // Cramer's rule: λ_i = area(c, p_j, p_k) / area(p_i, p_j, p_k).
    auto area = [](const Vec2& a, const Vec2& b, const Vec2& d) { return (b - a).x() * (d - a).y() - (d - a).x() * (b - a).y(); };
    const double total = area(p[0], p[1], p[2]);
    const std::array<double, 3> lambda{area(c, p[1], p[2]) / total, area(p[0], c, p[2]) / total, area(p[0], p[1], c) / total};
    for (int i = 0; i < 3; ++i) {
      CHECK(std::abs(run.table.at(r, legs[i] + "_fz") - mg * lambda[i]) <= 1e-9 * mg);
      CHECK(std::abs(run.table.at(r, legs[i] + "_fx")) <= 1e-9 * mg);
      CHECK(std::abs(run.table.at(r, legs[i] + "_fy")) <= 1e-9 * mg);
    }
    ++checked;
  }
  CHECK(checked > 50);
}

TEST_CASE("four feet at the corners of a rectangle centred under the CoM each carry a quarter of the weight", "[statics]") {
  // Symmetry: the minimum-norm split of a symmetric problem is symmetric, so each foot takes mg/4
  // and no horizontal force.
  const double h = 0.3, mg = 10.0 * g0;
  const std::vector<Eigen::Vector3d> feet{{0.6, 0.5, -h}, {0.6, -0.5, -h}, {-0.6, -0.5, -h}, {-0.6, 0.5, -h}};
  Wrench w = Wrench::Zero();
  w(2) = mg;
  const auto f = ForceDistribution::distribute(feet, w);
  for (const auto& fi : f) CHECK((fi - Eigen::Vector3d(0, 0, mg / 4)).norm() <= 1e-12 * mg);
}

TEST_CASE("the four-foot split has the smallest norm among all force sets that balance the wrench", "[statics]") {
  // Any balancing set differs from it by an internal force in the null space of G: here a pair of
  // opposite forces along the line of two feet, which adds neither force nor moment.
  const std::vector<Eigen::Vector3d> feet{{0.7, 0.45, -0.3}, {0.4, -0.6, -0.3}, {-0.6, -0.5, -0.3}, {-0.5, 0.55, -0.3}};
  Wrench w;
  w << 3.0, -2.0, 98.0, 0.0, 0.0, 0.0;
  const auto f = ForceDistribution::distribute(feet, w);
  double base = 0.0;
  for (const auto& fi : f) base += fi.squaredNorm();
  const Eigen::Vector3d d = (feet[0] - feet[2]).normalized();
  for (double s : {-5.0, -0.1, 0.1, 5.0}) {
    double n = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector3d fi = f[i] + (i == 0 ? s * d : i == 2 ? Eigen::Vector3d(-s * d) : Eigen::Vector3d::Zero());
      n += fi.squaredNorm();
    }
    CHECK(n > base);
  }
}

TEST_CASE("joint angles reproduce every foot position by forward kinematics, on the ground and on the swing profile",
          "[statics][kinematics]") {
  const RobotModel robot = three_dof_robot().model;
  for (MotionType type : {MotionType::Crab, MotionType::Turn, MotionType::CrabTurn}) {
    const Run run = simulate(robot, motion(type, type == MotionType::Crab ? 0.3 : 0.1, 5.0));
    int swing = 0;
    for (std::size_t r = 0; r < run.table.rows.size(); ++r) {
      const Vec2 c(run.table.at(r, "com_x"), run.table.at(r, "com_y"));
      const double yaw = run.table.at(r, "yaw");
      for (LegId leg : kAllLegs) {
        const std::string n(leg_name(leg));
        if (run.table.empty(r, n + "_q1")) continue;
        const LegModel& lm = robot.leg(leg);
        const ThreeDofLeg kin(*lm.three_dof);
        const Eigen::Vector3d q(run.table.at(r, n + "_q1"), run.table.at(r, n + "_q2"), run.table.at(r, n + "_q3"));
        const Eigen::Vector3d p_L = kin.forward(q);
        // leg frame -> B (mount yaw, pivot) -> W (CoM position and yaw; the CoM is com_B in B)
        const Eigen::Vector3d p_B = rotate_z(lm.three_dof->mount_yaw, p_L) + Eigen::Vector3d(lm.pivot_B.x(), lm.pivot_B.y(), lm.three_dof->height);
        const Eigen::Vector3d rel_B = p_B - Eigen::Vector3d(robot.com_B.x(), robot.com_B.y(), 0.0);
        const Eigen::Vector3d p_W = rotate_z(yaw, rel_B) + Eigen::Vector3d(c.x(), c.y(), 0.0);
        const Eigen::Vector3d foot(run.table.at(r, n + "_x"), run.table.at(r, n + "_y"), run.table.at(r, n + "_z"));
        CHECK((p_W - foot).norm() <= 1e-9);
        swing += run.table.at(r, n + "_contact") == 0.0;
      }
    }
    CHECK(swing > 10);
  }
}

TEST_CASE("joint torques are the finite-difference Jacobian of the forward kinematics times the force on the ground",
          "[statics][kinematics]") {
  // Virtual work on a massless leg: τ·δq = (−f)·δp with δp = J δq, so τ = Jᵀ(−f) in the leg frame.
  const RobotModel robot = three_dof_robot().model;
  for (MotionType type : {MotionType::Crab, MotionType::Turn, MotionType::CrabTurn}) {
    const Run run = simulate(robot, motion(type, type == MotionType::Crab ? 0.3 : 0.1, 4.0));
    int checked = 0;
    for (std::size_t r = 0; r < run.table.rows.size(); r += 3) {
      const double yaw = run.table.at(r, "yaw");
      for (LegId leg : kAllLegs) {
        const std::string n(leg_name(leg));
        if (run.table.at(r, n + "_contact") == 0.0) continue;
        const LegModel& lm = robot.leg(leg);
        const ThreeDofLeg kin(*lm.three_dof);
        const Eigen::Vector3d q(run.table.at(r, n + "_q1"), run.table.at(r, n + "_q2"), run.table.at(r, n + "_q3"));
        Eigen::Matrix3d J;
        const double h = 1e-6;
        for (int k = 0; k < 3; ++k) {
          Eigen::Vector3d dq = Eigen::Vector3d::Zero();
          dq[k] = h;
          J.col(k) = (kin.forward(q + dq) - kin.forward(q - dq)) / (2 * h);
        }
        const Eigen::Vector3d f_W(run.table.at(r, n + "_fx"), run.table.at(r, n + "_fy"), run.table.at(r, n + "_fz"));
        const Eigen::Vector3d f_L = rotate_z(-(yaw + lm.three_dof->mount_yaw), f_W);
        const Eigen::Vector3d tau(run.table.at(r, n + "_tau1"), run.table.at(r, n + "_tau2"), run.table.at(r, n + "_tau3"));
        CHECK((tau - J.transpose() * (-f_L)).norm() <= 1e-7 * f_W.norm());
        ++checked;
      }
    }
    CHECK(checked > 100);
  }
}

TEST_CASE("joint speeds of stance legs match the finite difference of the joint angles between samples", "[statics][kinematics]") {
  const RobotModel robot = three_dof_robot().model;
  for (MotionType type : {MotionType::Crab, MotionType::Turn}) {
    const Run run = simulate(robot, motion(type, type == MotionType::Crab ? 0.3 : 0.1, 2.0), 0.001);
    int checked = 0;
    for (std::size_t r = 1; r + 1 < run.table.rows.size(); ++r) {
      const double dt = run.table.at(r + 1, "t") - run.table.at(r - 1, "t");
      for (LegId leg : kAllLegs) {
        const std::string n(leg_name(leg));
        bool stance = true;
        for (std::size_t k = r - 1; k <= r + 1; ++k) stance = stance && run.table.at(k, n + "_contact") == 1.0;
        if (!stance || run.table.at(r - 1, n + "_x") != run.table.at(r + 1, n + "_x")) continue;
        for (int j = 1; j <= 3; ++j) {
          const std::string qj = n + "_q" + std::to_string(j);
          const double fd = (run.table.at(r + 1, qj) - run.table.at(r - 1, qj)) / dt;
          CHECK(std::abs(run.table.at(r, n + "_qd" + std::to_string(j)) - fd) <= 1e-4 * (1.0 + std::abs(fd)));
        }
        ++checked;
      }
    }
    CHECK(checked > 100);
  }
}

TEST_CASE("the step profile rises, moves and lands at the foot speed and lasts (|P - f0| + 2h)/v_f", "[statics]") {
  const Vec2 from(0.0, 0.0), to(0.3, 0.4);  // 0.5 m apart
  const double h = 0.1, v = 5.0, t0 = 2.0;
  const StepProfile step(from, to, t0, h, v);
  CHECK(step.t_touchdown() == Approx(t0 + (0.5 + 0.2) / 5.0));
  CHECK((step.position_W(t0) - Eigen::Vector3d(0, 0, 0)).norm() == Approx(0.0).margin(1e-15));
  CHECK(step.position_W(t0 + 0.01).z() == Approx(0.05));                 // rising at 5 m/s
  CHECK((step.position_W(t0 + 0.02 + 0.05) - Eigen::Vector3d(0.15, 0.2, h)).norm() == Approx(0.0).margin(1e-12));
  CHECK((step.position_W(step.t_touchdown()) - Eigen::Vector3d(0.3, 0.4, 0)).norm() == Approx(0.0).margin(1e-12));
  for (double t : {t0 + 0.005, t0 + 0.06, t0 + 0.13}) {
    const Eigen::Vector3d fd = (step.position_W(t + 1e-7) - step.position_W(t - 1e-7)) / 2e-7;
    CHECK((step.velocity_W(t) - fd).norm() <= 1e-6);
    CHECK(step.velocity_W(t).norm() == Approx(v));
  }
}

TEST_CASE("a robot without a body mass gets no forces; a three-dof robot still gets its joint angles", "[statics][config]") {
  auto doc = three_dof_robot().source;
  doc.erase("body");
  const RobotModel robot = parse_robot(doc, "no-mass.json").model;
  CHECK_FALSE(robot.body.mass_kg.has_value());
  CHECK(robot.body.com_height_m == Approx(0.30));  // the legs' walking height
  const Run run = simulate(robot, motion(MotionType::Crab, 0.3, 2.0));
  CHECK_FALSE(run.table.has("LF_fz"));
  CHECK_FALSE(run.table.has("LF_tau1"));
  CHECK(run.table.has("LF_q1"));
  CHECK(run.table.has("LF_qd3"));
  SimOptions quiet;
  quiet.record = false;
  CHECK_FALSE(Simulator(robot, motion(MotionType::Crab, 0.3, 2.0), GaitParams{}, quiet).run().actuators.has_value());
}

TEST_CASE("the summary's peaks are the largest values of the timeline", "[statics]") {
  const RobotModel robot = three_dof_robot().model;
  const Run run = simulate(robot, motion(MotionType::Crab, 0.3, 5.0));
  REQUIRE(run.result.actuators.has_value());
  const ActuatorEnvelope e = run.result.actuators->envelope(envelope_joint_names(robot));
  double fz = 0.0, knee = 0.0, speed = 0.0;
  for (std::size_t r = 0; r < run.table.rows.size(); ++r)
    for (LegId leg : kAllLegs) {
      const std::string n(leg_name(leg));
      fz = std::max(fz, run.table.at(r, n + "_fz"));
      knee = std::max(knee, std::abs(run.table.at(r, n + "_tau3")));
      for (int j = 1; j <= 3; ++j)
        if (!run.table.empty(r, n + "_qd" + std::to_string(j)))
          speed = std::max(speed, std::abs(run.table.at(r, n + "_qd" + std::to_string(j))));
    }
  // A peak is the first sample within kPeakTieTolerance of the largest one.
  CHECK(e.peak_normal_force_N == Approx(fz).epsilon(kPeakTieTolerance));
  CHECK(e.peak_torque_Nm[2] == Approx(knee).epsilon(kPeakTieTolerance));
  CHECK(e.peak_joint_speed_rad_s == Approx(speed).epsilon(kPeakTieTolerance));
  // Straight motion without acceleration: no horizontal forces, so no friction is needed, and
  // none is reported (not the split's rounding noise), nor a hip-yaw torque.
  CHECK(e.max_friction_coefficient == 0.0);
  CHECK(e.peak_torque_Nm[0] == 0.0);
}

TEST_CASE("a peak's instant is the first of equal samples; a later one larger only by rounding does not move it",
          "[statics]") {
  const double w = 49.03325;  // a quarter of 20 kg under g, sampled several times
  Peak p;
  p.offer(w, 0.34, LegId::RF);
  p.offer(w * (1 + 1e-13), 0.42, LegId::RF);  // rounding noise of the split, ~1e-14 relative
  p.offer(w, 0.50, LegId::LF);
  CHECK(p.t == 0.34);
  CHECK(p.leg == LegId::RF);
  p.offer(w * (1 + 1e-6), 0.61, LegId::LR);  // a real increase, far above kPeakTieTolerance
  CHECK(p.t == 0.61);
  CHECK(p.value == w * (1 + 1e-6));
  // Merging peaks of different legs: of equal peaks the earlier instant wins, whatever the order.
  Peak early, late;
  early.offer(w, 0.2, LegId::LR);
  late.offer(w * (1 + 1e-13), 0.9, LegId::LF);
  Peak a = late, b = early;
  a.merge(early);
  b.merge(late);
  CHECK(a.t == 0.2);
  CHECK(b.t == 0.2);
}

TEST_CASE("the force split of a weight on three feet has exactly zero horizontal force and barycentric vertical loads",
          "[statics]") {
  // Feet RF (0.6, -0.55), RR (-0.4, -0.55), LR (-0.4, 0.55), CoM (0, 0) 0.3 m above them. The
  // CoM's barycentric coordinates: LR's is y-share 0.55 / 1.1 = 1/2; RF and RR share the rest so
  // that x = 0: 0.6 l_RF - 0.4 l_RR - 0.4 / 2 = 0 with l_RF + l_RR = 1/2, so l_RF = 0.4, l_RR = 0.1.
  const double m = 10.0;
  const std::vector<Eigen::Vector3d> feet{{0.6, -0.55, -0.3}, {-0.4, -0.55, -0.3}, {-0.4, 0.55, -0.3}};
  Wrench w = Wrench::Zero();
  w[2] = m * g0;
  const auto f = ForceDistribution::distribute(feet, w);
  const std::vector<double> share{0.4, 0.1, 0.5};
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(f[i].x() == 0.0);
    CHECK(f[i].y() == 0.0);
    CHECK(f[i].z() == Approx(share[i] * m * g0).epsilon(1e-12));
  }
}

TEST_CASE("a horizontal force the wrench asks for survives the split's resolution", "[statics]") {
  // A centripetal 0.05 N on 10 kg (v = 0.1 m/s on r = 2 m: m v² / r) spread over four feet: far
  // above kForceResolution · |F| ≈ 1e-10 N, so the feet's x forces still add up to it.
  const std::vector<Eigen::Vector3d> feet{{0.5, 0.5, -0.3}, {0.5, -0.5, -0.3}, {-0.5, -0.5, -0.3}, {-0.5, 0.5, -0.3}};
  Wrench w = Wrench::Zero();
  w[0] = 10.0 * 0.1 * 0.1 / 2.0;
  w[2] = 10.0 * g0;
  double fx = 0.0;
  for (const Eigen::Vector3d& f : ForceDistribution::distribute(feet, w)) fx += f.x();
  CHECK(fx == Approx(w[0]).epsilon(1e-12));
}

TEST_CASE("on a turn the feet need friction for the centripetal force", "[statics]") {
  const RobotModel robot = three_dof_robot().model;
  const Run run = simulate(robot, motion(MotionType::Turn, 0.1, 4.0));
  REQUIRE(run.result.actuators.has_value());
  // Σ f_t = m v²/r while Σ f_n = m g, so some foot needs at least μ = v²/(r g).
  CHECK(run.result.actuators->envelope(envelope_joint_names(robot)).max_friction_coefficient >= 0.1 * 0.1 / (2.0 * g0) * (1 - 1e-9));
}

TEST_CASE("body.com_height is required with a mass when no leg is three-dof", "[statics][config]") {
  auto doc = default_robot().source;
  doc["body"].erase("com_height");
  CHECK_THROWS_WITH(parse_robot(doc, "r.json"), Catch::Contains("/body/com_height"));
  doc["body"] = {{"mass", -1.0}, {"com_height", 0.3}};
  CHECK_THROWS_WITH(parse_robot(doc, "r.json"), Catch::Contains("/body/mass: must be between 1e-06 and 1e+06"));
}

TEST_CASE("on a straight path a stance leg does no net work: hip pitch and knee powers cancel", "[statics][kinematics]") {
  // Σ τ_i q̇_i = (−f)·ṗ_L; on a straight path f is vertical and the stance foot moves
  // horizontally relative to the body, so the sum is zero while each term is not.
  const RobotModel robot = three_dof_robot().model;
  const Run run = simulate(robot, motion(MotionType::Crab, 0.3, 3.0));
  int checked = 0;
  for (std::size_t r = 0; r < run.table.rows.size(); ++r)
    for (LegId leg : kAllLegs) {
      const std::string n(leg_name(leg));
      if (run.table.at(r, n + "_contact") == 0.0 || run.table.empty(r, n + "_qd1")) continue;
      double sum = 0.0, scale = 0.0;
      for (int j = 1; j <= 3; ++j) {
        const double p = run.table.at(r, n + "_tau" + std::to_string(j)) * run.table.at(r, n + "_qd" + std::to_string(j));
        sum += p;
        scale = std::max(scale, std::abs(p));
      }
      CHECK(std::abs(sum) <= 1e-9 * (1.0 + scale));
      checked += scale > 0.1;
    }
  CHECK(checked > 100);
}

TEST_CASE("a stance foot whose normal force turns negative is flagged, exactly where the timeline shows it", "[statics]") {
  // Crab turn r = 0.75 m at 0.5 m/s: the centripetal force at CoM height shifts the zero-moment
  // point by h v²/(r g) = 0.3 · 0.25 / (0.75 · 9.81) ≈ 10 mm outwards, more than the support
  // margin at some lift-offs.
  const RobotModel robot = three_dof_robot().model;
  MotionSpec spec = motion(MotionType::CrabTurn, 0.5, 6.0);
  spec.radius = 0.75;
  const Run run = simulate(robot, spec);
  const double eps = 1e-9 * *robot.body.mass_kg * g0;
  long negative = 0;
  for (std::size_t r = 0; r < run.table.rows.size(); ++r)
    for (LegId leg : kAllLegs) {
      const std::string n(leg_name(leg));
      negative += run.table.at(r, n + "_contact") == 1.0 && run.table.at(r, n + "_fz") < -eps;
    }
  long events = 0;
  for (const auto& e : run.result.events()) events += e.at("event") == "negative_normal_force";
  REQUIRE(run.result.actuators.has_value());
  CHECK(negative > 0);
  CHECK(events > 0);
  CHECK(run.result.actuators->to_json()["negative_normal_force"]["samples"].get<long>() == negative);
}
