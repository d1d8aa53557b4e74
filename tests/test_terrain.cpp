// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/core/angle.hpp"
#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/sim/simulator.hpp"
#include "sim_fixture.hpp"

using namespace crawlsim;

namespace {

/// Random cells of 0.1 m at `density` (seed `seed`), the default robot's start area kept free.
std::shared_ptr<const Terrain> cells(double density, std::uint64_t seed, const RobotModel& robot) {
  Terrain t;
  t.cells = CellField{0.1, density, seed, start_clear_box(robot, 0.1)};
  return std::make_shared<const Terrain>(t);
}

/// Distance from p to the closed square [x0, x0 + s] × [y0, y0 + s] (0 inside), in double.
double distance_to_square(const Vec2& p, double x0, double y0, double s) {
  const double dx = std::max({x0 - p.x(), 0.0, p.x() - (x0 + s)});
  const double dy = std::max({y0 - p.y(), 0.0, p.y() - (y0 + s)});
  return std::hypot(dx, dy);
}

/// Brute force over the cells around p: the distance to the nearest forbidden one (capped at 1 m).
double distance_to_forbidden(const Vec2& p, const CellField& c) {
  double best = 1.0;
  const long i0 = static_cast<long>(std::floor(p.x() / c.size)), j0 = static_cast<long>(std::floor(p.y() / c.size));
  for (long i = i0 - 3; i <= i0 + 3; ++i)
    for (long j = j0 - 3; j <= j0 + 3; ++j)
      if (c.forbidden_cell(i, j))
        best = std::min(best, distance_to_square(p, static_cast<double>(i) * c.size, static_cast<double>(j) * c.size, c.size));
  return best;
}

/// A 12-s run on `terrain` (events recorded, one timeline sample a minute).
RunResult run_on(const RobotModel& robot, std::shared_ptr<const Terrain> terrain, MotionType type, double speed, GaitMode mode,
                 double crab_angle = 0.0, double radius = 2.0) {
  SimOptions o;
  o.sample_period = 60.0;
  o.terrain = std::move(terrain);
  return test::run_motion(robot, type, speed, mode, crab_angle, radius, 12.0, o);
}

}  // namespace

TEST_CASE("no touchdown of the free gaits is ever on forbidden ground, nor closer to it than the clearance", "[terrain][run]") {
  const RobotModel robot = default_robot().model;
  struct Motion {
    MotionType type;
    double crab_angle, radius;
  };
  int touchdowns = 0, runs_walking = 0;
  for (const Motion& m : {Motion{MotionType::Crab, 0.0, 0}, Motion{MotionType::Crab, 0.7853981633974483, 0},
                          Motion{MotionType::Crab, 1.5707963267948966, 0}, Motion{MotionType::Turn, 0.0, 1.5},
                          Motion{MotionType::CrabTurn, 0.0, 2.0}})
    for (GaitMode mode : {GaitMode::Wave, GaitMode::Random})
      for (double density : {0.15, 0.35})
        for (std::uint64_t seed : {1u, 2u}) {
          const auto terrain = cells(density, seed, robot);
          const RunResult r = run_on(robot, terrain, m.type, 0.15, mode, m.crab_angle, m.radius);
          INFO(motion_type_name(m.type) << " " << gait_mode_name(mode) << " density " << density << " seed " << seed);
          CHECK_FALSE(test::failed_with(r, test::failure::kFootInForbiddenZone));
          runs_walking += r.success;
          for (const auto& e : r.events())
            if (e.at("event") == "touchdown") {
              const Vec2 at(e.at("at")[0].get<double>(), e.at("at")[1].get<double>());
              ++touchdowns;
              CHECK_FALSE(terrain->forbidden(at));
              CHECK(distance_to_forbidden(at, *terrain->cells) >= terrain->clearance * (1 - 1e-9));
            }
        }
  CHECK(touchdowns > 500);
  CHECK(runs_walking > 10);
}

TEST_CASE("a zone over LF's whole reachable area but a 2-mm hole at its foot makes LF's decision fail, naming the terrain",
          "[terrain]") {
  // LF's area: x ∈ [0.245, 0.755], y ∈ [0.40, 0.70]; its initial foot (0.6, 0.55) stays allowed
  // in a 2-mm hole, narrower than twice the 1-mm clearance, so no foothold of LF is left.
  const RobotConfig robot = default_robot();
  const nlohmann::json doc = {{"zones", {{{"outer", {{0.2, 0.35}, {1.2, 0.35}, {1.2, 0.8}, {0.2, 0.8}}},
                                          {"holes", {{{0.599, 0.549}, {0.601, 0.549}, {0.601, 0.551}, {0.599, 0.551}}}}}}}};
  const TerrainConfig t = parse_terrain(doc, "zone.json");
  REQUIRE_NOTHROW(check_terrain_for_robot(t.terrain, robot.model, "zone.json"));
  CHECK(t.terrain.forbidden(Vec2(0.3, 0.5)));
  CHECK_FALSE(t.terrain.forbidden(Vec2(0.6, 0.55)));
  const auto motion = make_motion(MotionSpec{MotionType::Crab, 0.3}, robot.model.com_B);
  PerLeg<Vec2> stance;
  for (LegId leg : kAllLegs) stance[leg] = robot.model.leg(leg).initial_foot_B;
  const auto& feet = stance.array();
  const GaitGenerator free_ground(robot.model, *motion, GaitParams{});
  REQUIRE(free_ground.calculate(0.0, LegId::LF, feet).found);
  const GaitGenerator on_zone(robot.model, *motion, GaitParams{}, KernelKind::Filtered, &t.terrain);
  const FootholdDecision d = on_zone.calculate(0.0, LegId::LF, feet);
  CHECK_FALSE(d.found);
  CHECK_THAT(d.reason, Catch::Contains("forbidden"));
  const FootholdDecision exact = GaitGenerator(robot.model, *motion, GaitParams{}, KernelKind::Exact, &t.terrain).calculate(0.0, LegId::LF, feet);
  CHECK(exact.reason == d.reason);
  // The other legs are untouched by the zone.
  CHECK(on_zone.calculate(0.0, LegId::RR, feet).found == free_ground.calculate(0.0, LegId::RR, feet).found);
}

TEST_CASE("the periodic gait fails where its schedule puts a foot on forbidden ground; the free gaits do not", "[terrain][run]") {
  const RobotModel robot = default_robot().model;
  const auto terrain = cells(0.3, 4, robot);
  const RunResult periodic = run_on(robot, terrain, MotionType::Crab, 0.2, GaitMode::Periodic);
  CHECK(test::failed_with(periodic, test::failure::kPeriodicFootholdForbidden));
  const RunResult wave = run_on(robot, terrain, MotionType::Crab, 0.2, GaitMode::Wave);
  CHECK(wave.success);
}

TEST_CASE("random cells are a function of (seed, i, j) only and cover the density's fraction of the ground", "[terrain]") {
  const CellField a{0.1, 0.3, 11, {Vec2(0, 0), Vec2(0, 0)}}, b{0.1, 0.3, 12, {Vec2(0, 0), Vec2(0, 0)}};
  long forbidden = 0, differ = 0;
  const long n = 200;
  for (long i = -n; i < n; ++i)
    for (long j = -n / 4; j < n / 4; ++j) {
      forbidden += a.forbidden_cell(i, j);
      differ += a.forbidden_cell(i, j) != b.forbidden_cell(i, j);
      CHECK(a.forbidden_cell(i, j) == CellField{0.1, 0.3, 11, {Vec2(0, 0), Vec2(0, 0)}}.forbidden_cell(i, j));
    }
  const double cells_n = 2.0 * n * (n / 2.0);
  CHECK(std::abs(forbidden / cells_n - 0.3) < 4 * std::sqrt(0.3 * 0.7 / cells_n));
  CHECK(differ > 0.3 * cells_n);  // independent seeds: 2 · 0.3 · 0.7 = 42 % of the cells differ
}

TEST_CASE("terrain configs refuse self-crossing zones, holes outside them and stances on forbidden ground", "[terrain][config]") {
  const auto fails = [](const nlohmann::json& doc, const std::string& fragment) {
    CHECK_THROWS_WITH(parse_terrain(doc, "t.json"), Catch::Contains(fragment));
  };
  fails({{"zones", {{{"outer", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}}}}}, "/zones/0: outer: not a simple polygon");
  fails({{"zones", {{{"outer", {{0, 0}, {1, 0}, {1, 1}}}, {"holes", {{{5, 5}, {6, 5}, {6, 6}}}}}}}}, "holes/0: not strictly inside");
  fails({{"cells", {{"size", 0.1}, {"density", 1.5}, {"seed", 1}}}}, "/cells/density");
  fails({{"zones", {}}, {"hills", 1}}, "hills");
  const RobotConfig robot = default_robot();
  const TerrainConfig under_lf = parse_terrain({{"zones", {{{"outer", {{0.5, 0.5}, {0.7, 0.5}, {0.7, 0.6}, {0.5, 0.6}}}}}}}, "t.json");
  CHECK_THROWS_WITH(check_terrain_for_robot(under_lf.terrain, robot.model, "t.json"), Catch::Contains("LF is on forbidden ground"));
}

TEST_CASE("a stance that turns with the motion is checked for forbidden ground in each direction it starts in", "[terrain][config]") {
  // LF's area centre is (0.5, 0.55); its foot starts 0.1 m ahead of it along the motion:
  // (0.6, 0.55) forward, (0.5, 0.65) at 90 deg. The zone covers the second only.
  const RobotConfig robot = default_robot();
  const TerrainConfig zone = parse_terrain({{"zones", {{{"outer", {{0.45, 0.6}, {0.55, 0.6}, {0.55, 0.7}, {0.45, 0.7}}}}}}}, "t.json");
  CHECK_NOTHROW(check_terrain_for_robot(zone.terrain, robot.model, "t.json", {0.0, kPi}));
  CHECK_THROWS_WITH(check_terrain_for_robot(zone.terrain, robot.model, "t.json", {0.0, kPi / 2}),
                    Catch::Contains("LF is on forbidden ground when the stance turns to 90 deg"));
}

TEST_CASE("the zones' bucket index gives the answers of testing every zone", "[terrain]") {
  Terrain indexed;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) {
      const double x = -3.0 + 0.1 * i, y = -3.0 + 0.1 * j, s = (i + j) % 3 == 0 ? 0.35 : 0.04;
      ZonePolygon z;
      z.outer_W = {Vec2(x, y), Vec2(x + s, y), Vec2(x + s, y + s), Vec2(x, y + s)};
      if (i % 7 == 0 && s > 0.1) z.holes_W = {{Vec2(x + 0.1, y + 0.1), Vec2(x + 0.2, y + 0.1), Vec2(x + 0.2, y + 0.2), Vec2(x + 0.1, y + 0.2)}};
      indexed.zones.push_back(z);
    }
  indexed.zones.push_back(ZonePolygon{{Vec2(-10, -10), Vec2(10, -10), Vec2(10, -9), Vec2(-10, -9)}, {}});
  Terrain linear = indexed;  // without decompose(): every zone is tested
  indexed.decompose();
  StartRandom rng(7, 1);
  long hits = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p(-11.0 + 22.0 * rng.uniform(), -11.0 + 22.0 * rng.uniform());
    REQUIRE(indexed.forbidden(p) == linear.forbidden(p));
    hits += indexed.forbidden(p);
  }
  for (const ZonePolygon& z : indexed.zones)
    for (const Vec2& v : z.outer_W) {
      REQUIRE(indexed.forbidden(v));
      REQUIRE(linear.forbidden(v));
    }
  CHECK(hits > 0);
}
