// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/gait/foothold_areas.hpp"
#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/sim/simulator.hpp"
#include "crawlsim/theory/vmax.hpp"
#include "sim_fixture.hpp"

using namespace crawlsim;
using exact::FT;

namespace {

/// Independent whole-run checker: reads timeline.csv text and the robot, and checks at every
/// sample before the end that the CoM is inside the convex hull of the contact feet (by
/// Carathéodory: inside some triangle of them, exact orientation tests) and every contact foot
/// is inside its rectangle/polygon in the body frame rebuilt from (com, yaw).
struct CheckStats {
  int rows = 0;
};

/// CGAL's own orientation predicate, an independent check of the project's geometry.
CGAL::Orientation cgal_orientation(const exact::Point& a, const exact::Point& b, const exact::Point& c) {
  using P = exact::Kernel::Point_2;
  return CGAL::orientation(P(a.x(), a.y()), P(b.x(), b.y()), P(c.x(), c.y()));
}

bool in_triangle(const exact::Point& p, const exact::Point& a, const exact::Point& b, const exact::Point& c) {
  const auto t = cgal_orientation(a, b, c);
  if (t == CGAL::COLLINEAR) return false;
  return cgal_orientation(a, b, p) != -t && cgal_orientation(b, c, p) != -t && cgal_orientation(c, a, p) != -t;
}

bool in_polygon_tol(const std::vector<Vec2>& poly, const Vec2& p, double tol) {
  double signed_area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    signed_area += a.x() * b.y() - b.x() * a.y();
  }
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const Vec2 e = b - a;
    const double cross = (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / e.norm();
    if ((signed_area > 0 ? cross : -cross) < -tol) return false;
  }
  return true;
}

CheckStats check_timeline(const std::string& csv, const RobotModel& robot, double end_time) {
  CheckStats st;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  REQUIRE(line.rfind("t,state,transfer_leg,com_x,com_y,yaw,LF_x,LF_y,LF_contact", 0) == 0);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) f.push_back(cell);
    const double t = std::stod(f[0]);
    if (t >= end_time - 1e-9) continue;
    const Vec2 com(std::stod(f[3]), std::stod(f[4]));
    const double yaw = std::stod(f[5]);
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Vec2 origin = com - Vec2(c * robot.com_B.x() - s * robot.com_B.y(), s * robot.com_B.x() + c * robot.com_B.y());
    std::vector<exact::Point> contact;
    for (LegId leg : kAllLegs) {
      const std::size_t k = 6 + 3 * static_cast<std::size_t>(index(leg));
      const Vec2 p(std::stod(f[k]), std::stod(f[k + 1]));
      if (f[k + 2] != "1") continue;
      contact.push_back(exact::to_exact(p));
      const Vec2 d = p - origin;
      const Vec2 p_B(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      INFO("t = " << t << " leg " << leg_name(leg));
      CHECK(in_polygon_tol(robot.leg(leg).area.vertices_B(), p_B, 1e-9));
    }
    bool supported = false;
    for (std::size_t i = 0; i < contact.size(); ++i)
      for (std::size_t j = i + 1; j < contact.size(); ++j)
        for (std::size_t k = j + 1; k < contact.size(); ++k)
          supported = supported || in_triangle(exact::to_exact(com), contact[i], contact[j], contact[k]);
    INFO("t = " << t);
    CHECK(contact.size() >= 3);
    CHECK(supported);
    ++st.rows;
  }
  return st;
}

void check_transfers(const RunResult& r, const RobotModel& robot) {
  for (const auto& e : r.events()) {
    if (e.at("event") != "lift") continue;
    const Vec2 from(e["from"][0].get<double>(), e["from"][1].get<double>());
    const Vec2 to(e["to"][0].get<double>(), e["to"][1].get<double>());
    const double expected = ((to - from).norm() + 2 * robot.transfer.clearance) / robot.transfer.foot_speed;
    CHECK(e["touchdown_t"].get<double>() - e["t"].get<double>() == Approx(expected).margin(1e-12));
  }
}

/// A normal left turn of `radius` [m] at `speed` [m/s], 25 s.
MotionSpec left_turn(double radius, double speed) {
  MotionSpec m;
  m.type = MotionType::Turn;
  m.radius = radius;
  m.speed = speed;
  return m;
}

RunResult run(const RobotModel& robot, MotionType type, double speed, GaitMode mode, double crab = 0.0,
              double radius = 2.0, double duration = 25.0) {
  return test::run_motion(robot, type, speed, mode, crab, radius, duration);
}

/// The default robot at its Fig. 14 stance (feet 0.1 m forward of their area centres, CoM at
/// the body origin), walking forward at 0.3 m/s, LF about to be transferred.
struct Fig14Forward {
  RobotModel robot = default_robot().model;
  std::unique_ptr<MotionProfile> motion = make_motion(MotionSpec{MotionType::Crab, 0.3}, robot.com_B);
  PathFrame frame{robot, *motion, 0.0};
  std::array<Vec2, kLegCount> feet = initial_feet(robot);
  StepContext c = StepContext::make(frame, LegId::LF, feet);

  static std::array<Vec2, kLegCount> initial_feet(const RobotModel& r) {
    std::array<Vec2, kLegCount> f;
    for (LegId leg : kAllLegs) f[static_cast<std::size_t>(index(leg))] = r.leg(leg).initial_foot_B;
    return f;
  }
};

}  // namespace

TEST_CASE("the wave gait walks straight forward for 25 s at 0.3 m/s on the default robot", "[gait][run]") {
  const RobotModel robot = default_robot().model;
  const RunResult r = run(robot, MotionType::Crab, 0.3, GaitMode::Wave);
  CHECK(r.success);
  CHECK(r.distance == Approx(0.3 * 25));
  CHECK(r.transfers > 40);
  // the crawl sequence LF-RR-RF-LR holds throughout a forward run
  for (std::size_t i = 0; i + 4 < r.sequence.size(); ++i) CHECK(r.sequence[i] == r.sequence[i + 4]);
  const CheckStats st = check_timeline(r.timeline_csv, robot, r.end_time);
  CHECK(st.rows == 2500);
  check_transfers(r, robot);
}

TEST_CASE("the wave gait holds a normal turn of radius 2 m at 0.1 m/s for 25 s", "[gait][run]") {
  const RobotModel robot = default_robot().model;
  const RunResult r = run(robot, MotionType::Turn, 0.1, GaitMode::Wave, 0.0, 2.0);
  CHECK(r.success);
  CHECK(r.distance == Approx(0.1 * 25));
  const CheckStats st = check_timeline(r.timeline_csv, robot, r.end_time);
  CHECK(st.rows == 2500);
  check_transfers(r, robot);
}

TEST_CASE("whole-run invariants hold over runs of both modes and all motion types", "[gait][run]") {
  const RobotModel robot = default_robot().model;
  const std::vector<RunResult> runs{
      run(robot, MotionType::Crab, 0.5, GaitMode::Wave, 0.0, 2.0, 6.0),
      run(robot, MotionType::Crab, 0.1, GaitMode::Random, 0.0, 2.0, 6.0),
      run(robot, MotionType::Crab, 0.2, GaitMode::Wave, 3.14159265358979323846 / 2, 2.0, 6.0),
      run(robot, MotionType::Crab, 0.1, GaitMode::Wave, 3.14159265358979323846, 2.0, 6.0),
      run(robot, MotionType::Turn, 0.1, GaitMode::Wave, 0.0, 1.0, 6.0),
      run(robot, MotionType::Turn, 0.1, GaitMode::Random, 0.0, 2.0, 6.0),
      run(robot, MotionType::CrabTurn, 0.1, GaitMode::Wave, 0.0, 2.0, 6.0),
      run(robot, MotionType::CrabTurn, 0.1, GaitMode::Random, 0.0, 1.0, 6.0),
      run(robot, MotionType::Crab, 0.1, GaitMode::Periodic, 0.0, 2.0, 6.0),
      run(robot, MotionType::Crab, 0.2, GaitMode::Periodic, 3.14159265358979323846, 2.0, 6.0),
      run(robot, MotionType::Turn, 0.1, GaitMode::Periodic, 0.0, 2.0, 6.0)};
  for (const RunResult& r : runs) {
    const CheckStats st = check_timeline(r.timeline_csv, robot, r.end_time);
    CHECK(st.rows > 0);
    check_transfers(r, robot);
    if (!r.success) CHECK(!r.failure_reason.empty());
  }
}

TEST_CASE("no straight run succeeds above the eq. (4) bound of its geometry", "[gait][theory]") {
  const RobotConfig cfg = default_robot();
  RobotModel robot = cfg.model;
  robot.transfer.theory_t_step.reset();
  const double bound = compute_vmax(vmax_inputs_from_robot(robot, cfg.file)).vmax;  // (0.51 + 0.49) / (7 * 0.142)
  CHECK(bound == Approx((0.51 + 0.49) / (7 * (0.51 + 0.2) / 5)));
  for (double factor : {1.01, 1.1, 1.3}) {
    INFO("speed " << factor * bound);
    for (GaitMode mode : {GaitMode::Wave, GaitMode::Random}) CHECK_FALSE(run(robot, MotionType::Crab, factor * bound, mode).success);
  }
}

TEST_CASE("a run is deterministic: same inputs, identical timeline and events", "[gait][run]") {
  const RobotModel robot = default_robot().model;
  const RunResult a = run(robot, MotionType::Crab, 0.4, GaitMode::Wave, 0.0, 2.0, 3.0);
  const RunResult b = run(robot, MotionType::Crab, 0.4, GaitMode::Wave, 0.0, 2.0, 3.0);
  CHECK(a.timeline_csv == b.timeline_csv);
  CHECK(a.event_lines == b.event_lines);
}

TEST_CASE_METHOD(Fig14Forward, "area D is sound and covers most of its exact set at the Fig. 14 stance", "[gait][areas]") {
  FT td_d, exit_sp;
  const ConvexRegion D = area_D(c, feet, 16, td_d, exit_sp);
  REQUIRE_FALSE(D.empty());
  // Every stance foot sits 0.1 m forward of its area's centre x, 0.5 + 0.1 - 0.245 m ahead of the rear edge.
  CHECK(exact::to_double(c.km_min) == Approx(0.5 + 0.1 - 0.245));
  const Vec2 f = feet[0];
  const double v = 0.3, vf = 5.0, h = 0.1;
  // Independent brute force: step the CoM forward in 0.1 mm and find how far it can travel with
  // the CoM in triangle(S) and every stance foot in reach; P passes when TD(P) is within it.
  double sigma_ok = 0.0;
  for (int k = 0; k <= 10000; ++k) {
    const double sigma = k * 1e-4;
    const Vec2 com = robot.com_B + Vec2(sigma, 0);
    bool ok = support_pattern<exact::FT>({feet[1], feet[2], feet[3]}, 0).contains(exact::to_exact(com));
    for (int leg = 1; leg < 4 && ok; ++leg)
      ok = robot.legs[static_cast<std::size_t>(leg)].area.contains_B(feet[static_cast<std::size_t>(leg)] - Vec2(sigma, 0));
    if (!ok) break;
    sigma_ok = sigma;
  }
  int in_computed = 0, in_exact = 0;
  for (int i = -80; i <= 80; ++i)
    for (int j = -80; j <= 80; ++j) {
      const Vec2 p = f + Vec2(i, j) * 0.015;
      const double td = v * ((p - f).norm() + 2 * h) / vf;
      const bool ok = td <= sigma_ok;
      const bool computed = D.contains(exact::to_exact(p));
      if (computed) {
        INFO("P = " << p.transpose());
        CHECK(ok);
        ++in_computed;
      }
      in_exact += ok;
    }
  CHECK(in_computed > 0);
  CHECK(static_cast<double>(in_computed) / in_exact >= 0.9);
}

TEST_CASE_METHOD(Fig14Forward, "area O is an exact translate intersection for a rectangle on a straight path", "[gait][areas]") {
  const FT td = FT(1) / FT(10);
  const ConvexRegion O = area_O(c, td);
  // in reach for sigma in [TD_min, KM_min + td]: x in [0.245 + KM_min + td, 0.755 + TD_min]
  const double td_min = 0.3 * 0.2 / 5;
  const double km_min = 0.5 + 0.1 - 0.245;
  CHECK(O.area() == Approx((0.755 + td_min - (0.245 + km_min + 0.1)) * 0.30));
  for (const auto& p : O.vertices()) {
    const Vec2 q = exact::to_double(p);
    CHECK((q.x() == Approx(0.755 + td_min) || q.x() == Approx(0.245 + km_min + 0.1)));
  }
}

TEST_CASE_METHOD(Fig14Forward, "area D is empty when a stance leg is about to reach its limit", "[gait][areas]") {
  // Move RR's foot to 1 mm in front of its area's rear edge: KM_RR = 0.001 m < TD_min = 0.3 * 0.2 / 5,
  // so no transfer of LF, however short, ends before RR runs out of reach.
  feet[static_cast<std::size_t>(index(LegId::RR))] = Vec2(-0.755 + 0.001, -0.55);
  const StepContext near_limit = StepContext::make(frame, LegId::LF, feet);
  CHECK(exact::to_double(near_limit.km_min) == Approx(0.001));
  FT td_d, exit_sp;
  CHECK(area_D(near_limit, feet, 16, td_d, exit_sp).empty());
  CHECK(exact::to_double(td_d) == Approx(0.001));
}

TEST_CASE_METHOD(Fig14Forward, "every piece of A ∩ B ∩ C passes a direct check of its conditions", "[gait][areas]") {
  // LT = LF, NLT = RR, {a, b} = {RF, LR}: for sampled P in a piece at lift instant s_L, check directly
  // that TD(P) <= s_L, that the CoM at s_L and s_L + TD_min lies in triangle(P, RF, LR), and that P is
  // in LF's reach (rectangle translated by sigma) for sigma in [s_L, s_L + 3 TD_min].
  FT td_d, exit_sp;
  const ConvexRegion D = area_D(c, feet, 16, td_d, exit_sp);
  const ConvexRegion OD = area_O(c, td_d).intersected(D);
  REQUIRE_FALSE(OD.empty());
  const auto instants = lift_instants(c, LegId::RR, 7);
  REQUIRE(instants.size() == 7);
  const Vec2 rf = feet[1], lr = feet[3], lf = feet[0];
  int checked = 0;
  for (const LiftInstant<FT>& lift : instants) {
    const ConvexRegion piece = abc_piece(c, LegId::RR, lift, 3, &OD, 16, 0.02);
    if (piece.empty()) continue;
    const double sl = exact::to_double(lift.s), td_min = 0.3 * 0.2 / 5;
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        const Vec2 p = Vec2(0.0, 0.2) + Vec2(i * 0.03, j * 0.015);
        if (!piece.contains(exact::to_exact(p))) continue;
        ++checked;
        CHECK(0.3 * ((p - lf).norm() + 0.2) / 5 <= sl + 1e-12);
        for (double sigma : {sl, sl + td_min}) {
          const Vec2 com = robot.com_B + Vec2(sigma, 0);
          CHECK(support_pattern<exact::FT>({p, rf, lr}, 0).contains(exact::to_exact(com)));
        }
        for (int k = 0; k <= 20; ++k) {
          const double sigma = sl + 3 * td_min * k / 20;
          CHECK(robot.leg(LegId::LF).area.contains_B(p - Vec2(sigma, 0)));
        }
      }
  }
  CHECK(checked > 20);
}

TEST_CASE("on a circular path KM matches a brute-force march and area_over is an inner approximation", "[gait][areas]") {
  // Default robot in a normal left turn of radius 1 m (yaw rate 1 rad/m), decision at s0 = 0.3 m.
  const RobotModel robot = default_robot().model;
  const MotionSpec m = left_turn(1.0, 0.1);
  const auto motion = make_motion(m, robot.com_B);
  const double s0 = 0.3;
  const PathFrame frame(robot, *motion, s0);
  for (LegId leg : kAllLegs) {
    const Vec2 foot = motion->body_pose(s0).to_world(robot.leg(leg).area.centroid_B());
    double brute = 0.0;
    for (int k = 1; k <= 200000; ++k) {
      const double sigma = k * 1e-5;
      if (!robot.leg(leg).area.contains_B(motion->body_pose(s0 + sigma).to_body(foot))) break;
      brute = sigma;
    }
    INFO(leg_name(leg));
    const double km = frame.km_double(leg, foot);
    CHECK(km == Approx(brute).margin(2e-5));
    CHECK(exact::to_double(frame.km(leg, exact::to_exact(foot))) <= brute + 1e-5);
    // every vertex (and the centroid) of the area over [0.05, 0.25] stays in reach over that interval
    const ConvexRegion over = frame.area_over(leg, exact::FT(0.05), exact::FT(0.25));
    REQUIRE_FALSE(over.empty());
    std::vector<Vec2> probes{over.centroid()};
    for (const auto& v : over.vertices()) probes.push_back(exact::to_double(v));
    for (const Vec2& p : probes)
      for (int k = 0; k <= 400; ++k) {
        const double sigma = 0.05 + 0.2 * k / 400;
        CHECK(robot.leg(leg).area.inner_distance_B(motion->body_pose(s0 + sigma).to_body(p)) >= -1e-9);
      }
  }
}

namespace {
RunResult quiet_run(const RobotModel& robot, double speed, double crab_angle) {
  MotionSpec m;
  m.speed = speed;
  m.crab_angle = crab_angle;
  SimOptions o;
  o.record = false;
  return Simulator(robot, m, GaitParams{}, o).run();
}

double max_speed(const RobotModel& robot, double crab_angle) {
  double best = 0.0;
  for (int k = 1; k <= 22; ++k)
    if (quiet_run(robot, 0.05 * k, crab_angle).success) best = 0.05 * k;
  return best;
}
}  // namespace

TEST_CASE("the same direction gives the same answer, and a 1e-15 rad nudge does not change it", "[gait][continuity]") {
  const RobotModel robot = default_robot().model;
  for (double v : {0.3, 0.5, 0.7}) {
    const RunResult ref = quiet_run(robot, v, 0.0);
    for (double alpha : {2 * kPi, 1e-15, -1e-15, 1e-3, -1e-3}) {
      INFO("speed " << v << ", crab angle " << alpha << " rad");
      const RunResult r = quiet_run(robot, v, alpha);
      CHECK(r.success == ref.success);
      if (std::abs(alpha) < 1e-9 || alpha == 2 * kPi) CHECK(r.transfers == ref.transfers);
    }
  }
}

TEST_CASE("a direction typed in degrees is the same vector however it is spelled, and mirrors exactly", "[motion][continuity]") {
  // "Ddeg" parses to D * pi / 180 with D the double nearest the decimal; D = micro / 1e6 for
  // a spelling with six decimals, so the mirrored spellings are built from micro-degrees.
  const auto rad = [](double micro) { return (micro / 1e6) * kPi / 180.0; };
  for (double micro : {0.0, 5e6, 10e6, 12.5e6, 30e6, 33333333.0, 44e6, 45e6, 46e6, 60e6, 89999999.0, 90e6, 135e6, 170e6, 180e6}) {
    INFO(micro / 1e6 << " deg");
    const Vec2 u = unit_direction(rad(micro));
    CHECK(u.x() == Approx(std::cos(rad(micro))).margin(1e-15));
    CHECK(u.y() == Approx(std::sin(rad(micro))).margin(1e-15));
    CHECK(unit_direction(rad(micro - 360e6)) == u);
    CHECK(unit_direction(rad(micro + 360e6)) == u);
    CHECK(unit_direction(rad(-micro)) == Vec2(u.x(), -u.y() + 0.0));
    CHECK(unit_direction(rad(180e6 - micro)) == Vec2(-u.x(), u.y()));
    CHECK(unit_direction(rad(180e6 + micro)) == Vec2(-u.x(), -u.y() + 0.0));
    CHECK(unit_direction(rad(90e6 - micro)) == Vec2(u.y(), u.x()));
  }
  CHECK(*parse_angle("33.333333deg") == rad(33333333.0));
  CHECK(unit_direction(*parse_angle("-326.666667deg")) == unit_direction(*parse_angle("33.333333deg")));
  CHECK(unit_direction(*parse_angle("350deg")) == unit_direction(*parse_angle("-10deg")));
  CHECK(unit_direction(1e-3) == Vec2(std::cos(1e-3), std::sin(1e-3)));  // radians not from degrees: cos, sin
  CHECK(canonical_angle(*parse_angle("-270deg")) == *parse_angle("90deg"));
  CHECK(canonical_angle(*parse_angle("-180deg")) == *parse_angle("180deg"));
  CHECK(canonical_angle(*parse_angle("350deg")) == *parse_angle("-10deg"));
  CHECK(canonical_angle(2.0) == 2.0);
  CHECK(canonical_angle(-4.0) == Approx(2 * kPi - 4.0));
}

TEST_CASE("mirror directions on the front-rear and left-right symmetric default robot give the same run", "[gait][symmetry]") {
  const RobotModel robot = default_robot().model;
  const auto rad = [](double deg) { return deg * kPi / 180.0; };
  for (double v : {0.5, 0.8}) {  // 0.8 m/s is the edge at 10 deg: 350 deg walked while 10 deg fell
    const RunResult ref = quiet_run(robot, v, rad(10.0));
    for (double deg : {-10.0, 350.0, 170.0, 190.0, -170.0}) {
      INFO(v << " m/s at " << deg << " deg");
      const RunResult r = quiet_run(robot, v, rad(deg));
      CHECK(r.success == ref.success);
      CHECK(r.end_time == ref.end_time);
      CHECK(r.transfers == ref.transfers);
      CHECK(r.min_margin == ref.min_margin);
    }
  }
}

TEST_CASE("a 4-fold symmetric robot walks as fast at a crab angle as 90 deg further", "[gait][symmetry][slow]") {
  const RobotModel square = load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/square-diagonal.json").model;
  for (double deg : {0.0, 30.0}) {
    INFO("crab angle " << deg << " deg");
    const double a = max_speed(square, deg * kPi / 180.0);
    CHECK(a > 0.0);
    CHECK(max_speed(square, (deg + 90.0) * kPi / 180.0) == Approx(a));
  }
}

namespace {
/// The feet just before time t of a recorded run: the start stance, then every touchdown before t.
std::array<Vec2, kLegCount> feet_before(const RunResult& r, const RobotModel& robot, double t) {
  std::array<Vec2, kLegCount> feet;
  for (LegId leg : kAllLegs) feet[static_cast<std::size_t>(index(leg))] = robot.leg(leg).initial_foot_B;
  for (const auto& e : r.events()) {
    if (e.at("t").get<double>() >= t) break;
    if (e.at("event") != "touchdown") continue;
    const auto leg = parse_leg(e.at("leg").get<std::string>());
    feet[static_cast<std::size_t>(index(*leg))] = Vec2(e["at"][0].get<double>(), e["at"][1].get<double>());
  }
  return feet;
}
}  // namespace

TEST_CASE("a soft area O steps where the strict one has no foothold, and only there", "[gait][run][area-o]") {
  // Random gait, normal left turn r = 1 m at 0.1 m/s: the outer legs (RF, RR) can reach at most
  // about 0.3 m of CoM path, while area O asks for KM_min + TD over the other legs.
  const RobotModel robot = default_robot().model;
  const MotionSpec m = left_turn(1.0, 0.1);
  GaitParams soft;
  soft.mode = GaitMode::Random;
  GaitParams strict = soft;
  strict.area_o = AreaOMode::Strict;
  const RunResult walked = Simulator(robot, m, soft).run();
  CHECK(walked.success);
  CHECK(check_timeline(walked.timeline_csv, robot, walked.end_time).rows == 2500);
  check_transfers(walked, robot);
  CHECK_FALSE(Simulator(robot, m, strict).run().success);

  const auto motion = make_motion(m, robot.com_B);
  const GaitGenerator soft_gen(robot, *motion, soft), strict_gen(robot, *motion, strict);
  int relaxed = 0, checked = 0;
  for (const auto& e : walked.events()) {
    if (e.at("event") != "decision" || !e.at("found").get<bool>()) continue;
    const double t = e.at("t").get<double>();
    const LegId lt = *parse_leg(e.at("LT").get<std::string>());
    const bool was_relaxed = e.at("area_o") == "relaxed";
    relaxed += was_relaxed;
    if (checked >= 12 || (!was_relaxed && checked % 2 == 1)) continue;
    ++checked;
    INFO("decision at t = " << t << " for " << leg_name(lt));
    const auto feet = feet_before(walked, robot, t);
    const FootholdDecision again = soft_gen.calculate(t, lt, feet);
    REQUIRE(again.found);
    CHECK(again.o_relaxed == was_relaxed);
    CHECK(again.foothold_W.x() == e["P"][0].get<double>());
    CHECK(again.foothold_W.y() == e["P"][1].get<double>());
    CHECK(strict_gen.calculate(t, lt, feet).found == !was_relaxed);
  }
  CHECK(relaxed > 0);
  CHECK(checked == 12);
}

TEST_CASE("the runs of the whole-run invariants walk their whole 6 s, stepping every leg, read by column name; "
          "the periodic gait's turn fails", "[gait][run]") {
  const RobotModel robot = default_robot().model;
  const double duration = 6.0, pi = 3.14159265358979323846;
  struct Walk {
    MotionType type;
    double speed;
    GaitMode mode;
    double crab, radius;
    bool walks = true;
  };
  const std::vector<Walk> walks{
      {MotionType::Crab, 0.5, GaitMode::Wave, 0.0, 2.0},       {MotionType::Crab, 0.1, GaitMode::Random, 0.0, 2.0},
      {MotionType::Crab, 0.2, GaitMode::Wave, pi / 2, 2.0},    {MotionType::Crab, 0.1, GaitMode::Wave, pi, 2.0},
      {MotionType::Turn, 0.1, GaitMode::Wave, 0.0, 1.0},       {MotionType::Turn, 0.1, GaitMode::Random, 0.0, 2.0},
      {MotionType::CrabTurn, 0.1, GaitMode::Wave, 0.0, 2.0},   {MotionType::CrabTurn, 0.1, GaitMode::Random, 0.0, 1.0},
      {MotionType::Crab, 0.1, GaitMode::Periodic, 0.0, 2.0},   {MotionType::Crab, 0.2, GaitMode::Periodic, pi, 2.0},
      {MotionType::Turn, 0.1, GaitMode::Periodic, 0.0, 2.0, false}};
  for (const Walk& w : walks) {
    const RunResult r = run(robot, w.type, w.speed, w.mode, w.crab, w.radius, duration);
    INFO(motion_type_name(w.type) << " " << gait_mode_name(w.mode) << " at " << w.speed << " m/s, crab " << w.crab);
    if (!w.walks) {
      // docs/model.md: the periodic gait's footholds are planned for a straight path, so on a
      // turn its stance feet drift out of reach before its first transfer.
      CHECK(test::failed_with(r, test::failure::kStanceFootOutOfReach));
      CHECK(r.transfers == 0);
      continue;
    }
    CHECK(r.success);
    CHECK(r.end_time == Approx(duration));
    CHECK(r.distance == Approx(w.speed * duration));
    // Every leg steps at least once: an area's extent is at most 0.51 m and the body travels
    // 0.6 m or more, while each foot starts inside its area.
    CHECK(r.transfers >= kLegCount);
    if (w.type == MotionType::Crab) {
      // A straight crab: a foot moves through its area at the body speed, so between two of its
      // transfers the body travels at most the area's extent along the motion.
      const Vec2 u(std::cos(w.crab), std::sin(w.crab));
      double extent = 0.0;
      for (LegId leg : kAllLegs) extent = std::max(extent, robot.leg(leg).area.extent_along(u));
      CHECK(r.transfers >= kLegCount * static_cast<int>(std::floor(w.speed * duration / extent)));
    }
    const test::TimelineTable tl = test::TimelineTable::parse(r.timeline_csv);
    REQUIRE(tl.rows.size() > 0);
    const SimOptions defaults;
    CHECK(tl.at(tl.rows.size() - 1, "t") >= duration - 1.5 * defaults.sample_period);
    for (std::size_t row = 0; row < tl.rows.size(); ++row) {
      int contact = 0;
      for (LegId leg : kAllLegs) contact += tl.at(row, std::string(leg_name(leg)) + "_contact") == 1.0;
      CHECK(contact >= 3);
    }
  }
}
