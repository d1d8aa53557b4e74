// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/core/angle.hpp"
#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/experiment/sweep.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/terrain/terrain.hpp"

using namespace crawlsim;

namespace {
const std::string kSource = CRAWLSIM_SOURCE_DIR;

/// The robot document with the stance's feet as explicit initial feet (the config reader's
/// own validation then judges the stance).
nlohmann::json with_explicit_feet(nlohmann::json doc, const StartStance& s) {
  nlohmann::json feet = nlohmann::json::object();
  const PerLeg<Vec2> stance = s.feet_B;
  for (LegId leg : kAllLegs) {
    const Vec2& f = stance[leg];
    feet[std::string(leg_name(leg))] = {f.x(), f.y()};
  }
  doc["initial_stance"] = {{"feet", feet}};
  return doc;
}

StartSpec random_starts(std::uint64_t seed, int count) {
  StartSpec s;
  s.count = count;
  s.seed = seed;
  return s;
}
}  // namespace

TEST_CASE("start 0 is the robot config's own stance", "[starts]") {
  const RobotModel robot = default_robot().model;
  const StartStance s = start_stance(robot, random_starts(5, 4), 0);
  CHECK(s.kind == "config");
  const PerLeg<Vec2> feet = s.feet_B;
  for (LegId leg : kAllLegs) CHECK(feet[leg] == robot.leg(leg).initial_foot_B);
}

TEST_CASE("a start's stance depends on (seed, start) only, not on which starts were drawn before", "[starts]") {
  const RobotModel robot = default_robot().model;
  const StartStance alone = start_stance(robot, random_starts(11, 100), 37);
  for (int k = 1; k < 37; ++k) start_stance(robot, random_starts(11, 100), k);
  const StartStance after = start_stance(robot, random_starts(11, 40), 37);
  CHECK(alone.feet_B == after.feet_B);
  CHECK(start_stance(robot, random_starts(12, 100), 37).feet_B != alone.feet_B);
  CHECK(start_stance(robot, random_starts(11, 100), 36).feet_B != alone.feet_B);
}

TEST_CASE("every random stance passes the robot config's validation (feet in reach, CoM supported)", "[starts]") {
  for (const std::string file : {"dresscher2014.json", "dresscher2014-rear-com.json", "square-diagonal.json", "three-dof-leg.json"}) {
    const RobotConfig cfg = load_robot_file(kSource + "/configs/robots/" + file);
    for (int k = 1; k < 200; ++k) {
      const StartStance s = start_stance(cfg.model, random_starts(3, 200), k);
      INFO(file << " start " << k);
      CHECK(s.kind == "random");
      CHECK_NOTHROW(parse_robot(with_explicit_feet(cfg.source, s), file));
    }
  }
}

TEST_CASE("with a safety margin, random stances are redrawn until the eroded support pattern holds the CoM", "[starts]") {
  nlohmann::json doc = default_robot().source;
  doc["safety_margin"] = 0.3;
  const RobotConfig cfg = parse_robot(doc, "margin.json");
  int redrawn = 0;
  for (int k = 1; k < 100; ++k) {
    const StartStance s = start_stance(cfg.model, random_starts(9, 100), k);
    redrawn += s.draws > 1;
    CHECK(supports({s.feet_B.begin(), s.feet_B.end()}, cfg.model.com_B, 0.3));
    CHECK_NOTHROW(parse_robot(with_explicit_feet(doc, s), "margin.json"));
  }
  CHECK(redrawn > 0);
}

TEST_CASE("random feet are uniform in their reachable areas (default robot: every draw is accepted)", "[starts]") {
  // LF's area is the rectangle x ∈ [0.245, 0.755], y ∈ [0.40, 0.70]; with one foot in each
  // quadrant the CoM at the origin is always supported, so no draw is rejected.
  const RobotModel robot = default_robot().model;
  const int n = 4000;
  double sum_x = 0.0, sum_y = 0.0;
  int front_half = 0;
  for (int k = 1; k <= n; ++k) {
    const StartStance s = start_stance(robot, random_starts(21, n + 1), k);
    REQUIRE(s.draws == 1);
    const Vec2 f = PerLeg<Vec2>(s.feet_B)[LegId::LF];
    sum_x += f.x();
    sum_y += f.y();
    front_half += f.x() > (0.245 + 0.755) / 2;
  }
  const double sigma_x = 0.51 / std::sqrt(12.0 * n), sigma_y = 0.30 / std::sqrt(12.0 * n);
  CHECK(std::abs(sum_x / n - (0.245 + 0.755) / 2) < 4 * sigma_x);
  CHECK(std::abs(sum_y / n - (0.40 + 0.70) / 2) < 4 * sigma_y);
  CHECK(std::abs(front_half / double(n) - 0.5) < 4 * std::sqrt(0.25 / n));
}

TEST_CASE("random stances keep --start-margin from the area boundary", "[starts]") {
  const RobotModel robot = default_robot().model;
  StartSpec spec = random_starts(4, 50);
  spec.margin = 0.1;
  for (int k = 1; k < 50; ++k) {
    const StartStance s = start_stance(robot, spec, k);
    const PerLeg<Vec2> feet = s.feet_B;
    for (LegId leg : kAllLegs) CHECK(robot.leg(leg).area.inner_distance_B(feet[leg]) >= 0.1);
  }
  spec.margin = 0.2;  // wider than half the 0.30-m area: no stance exists
  CHECK_THROWS_WITH(start_stance(robot, spec, 1), Catch::Contains("no random stance"));
}

TEST_CASE("perturbed stances move each foot of the config's stance by at most E", "[starts]") {
  const RobotModel robot = default_robot().model;
  StartSpec spec = random_starts(8, 30);
  spec.perturb = 1e-3;
  double largest = 0.0;
  for (int k = 1; k < 30; ++k) {
    const StartStance s = start_stance(robot, spec, k);
    CHECK(s.kind == "perturbed");
    const PerLeg<Vec2> feet = s.feet_B;
    for (LegId leg : kAllLegs) {
      const double moved = (feet[leg] - robot.leg(leg).initial_foot_B).norm();
      CHECK(moved <= 1e-3 * (1 + 1e-12));
      largest = std::max(largest, moved);
    }
  }
  CHECK(largest > 0.5e-3);
}

TEST_CASE("perturbed stances of a stance that turns with the motion stay in reach in every direction", "[starts]") {
  // The default robot with the CoM offset 0.1495 m: its turned feet come within 0.5 mm of the
  // 0.30-m wide areas' long edges, so nudges of up to 2 mm must be redrawn where they would leave.
  auto doc = nlohmann::json::parse(embedded_default_robot_json());
  doc["initial_stance"]["com_offset"] = {-0.1495, 0.0};
  const RobotModel robot = parse_robot(doc, "near.json").model;
  StartSpec spec = random_starts(3, 40);
  spec.perturb = 2e-3;
  for (int k = 1; k < 40; ++k) {
    const RobotModel r = with_stance(robot, start_stance(robot, spec, k));
    REQUIRE(r.start_com_offset_motion.has_value());
    for (int deg = 0; deg < 360; deg += 5) {
      const PerLeg<Vec2> feet = r.initial_feet_B(deg * kPi / 180.0);
      for (LegId leg : kAllLegs) CHECK(r.leg(leg).area.contains_B(feet[leg]));
      CHECK(supports({feet.begin(), feet.end()}, r.com_B, r.safety_margin));
    }
  }
}

TEST_CASE("quantiles interpolate linearly between order statistics", "[starts]") {
  CHECK(quantile({3, 1, 2, 0}, 0.0) == 0.0);
  CHECK(quantile({3, 1, 2, 0}, 0.25) == Approx(0 + 0.75 * (1 - 0)));
  CHECK(quantile({3, 1, 2, 0}, 0.5) == Approx(1 + 0.5 * (2 - 1)));
  CHECK(quantile({3, 1, 2, 0}, 1.0) == 3.0);
  CHECK(quantile({0.4}, 0.75) == 0.4);
  CHECK(quantile({}, 0.5) == 0.0);
}

TEST_CASE("the periodic gait runs start 0 only; the free gaits every start", "[starts]") {
  SweepSpec spec;
  spec.params = {0.0, 1.0};
  spec.speeds = {0.1, 0.2, 0.3};
  spec.starts = random_starts(1, 5);
  const auto runs = enumerate_runs(spec);
  CHECK(static_cast<long>(runs.size()) == spec.run_count());
  CHECK(runs.size() == (5 + 5 + 1) * 2 * 3);
  for (const RunSpec& r : runs)
    if (r.gait == GaitMode::Periodic) CHECK(r.start == 0);
}

TEST_CASE("on a terrain, random feet that fall on forbidden ground are redrawn", "[starts][terrain]") {
  // A zone over the rear half of LF's area (x ∈ [0.245, 0.5]); the config's LF foot (0.6, 0.55) is outside it.
  const RobotModel robot = default_robot().model;
  Terrain terrain;
  terrain.zones.push_back({{Vec2(0.2, 0.3), Vec2(0.5, 0.3), Vec2(0.5, 0.8), Vec2(0.2, 0.8)}, {}});
  terrain.decompose();
  int redrawn = 0;
  for (int k = 1; k < 200; ++k) {
    const StartStance free_ground = start_stance(robot, random_starts(6, 200), k);
    const StartStance s = start_stance(robot, random_starts(6, 200), k, &terrain);
    for (const Vec2& f : s.feet_B) CHECK_FALSE(terrain.forbidden(f));
    redrawn += s.feet_B != free_ground.feet_B;
  }
  // LF lands in the zone with probability (0.5 − 0.245) / 0.51 = 1/2 per draw.
  CHECK(redrawn > 60);
}
