// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/experiment/sweep_envelope.hpp"
#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/envelope_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/motion/motion_reference.hpp"
#include "crawlsim/motion/velocity_limiter.hpp"

using namespace crawlsim;

namespace {

constexpr double kDeg = kPi / 180.0;
const std::string kFixture = std::string(CRAWLSIM_SOURCE_DIR) + "/tests/data/envelope/reproduce";

/// The wave table that tests/data/envelope/reproduce gives at quantile 0.25, derived by hand:
/// crab rows' first quartiles at curvature 0 (0.4, 0.3, 0.4, 0.2 at 0°, 90°, 180°, −90° = 270°);
/// turn rows at 0°: 0.3 (r = 1 left) and crab-turn's 0.2 there (the lower), 0.5 (r = 2 left),
/// 0.25 (r = 1 right); every other node the lowest measured value of its angle or curvature.
EnvelopeTable hand_table() {
  EnvelopeTable t;
  t.gait = "wave";
  t.crab_angles_deg = {0, 90, 180, 270};
  t.curvatures = {-1, 0, 0.5, 1};
  t.speeds = {{0.25, 0.4, 0.5, 0.2}, {0.25, 0.3, 0.3, 0.2}, {0.25, 0.4, 0.4, 0.2}, {0.2, 0.2, 0.2, 0.2}};
  return t;
}

EnvelopeTable random_table(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  EnvelopeTable t;
  t.gait = "wave";
  const int na = 1 + static_cast<int>(u(rng) * 8), nc = 1 + static_cast<int>(u(rng) * 6);
  double a = u(rng) * 40.0;
  for (int i = 0; i < na && a < 360.0; ++i, a += 1.0 + u(rng) * 60.0) t.crab_angles_deg.push_back(a);
  double k = -3.0 * u(rng);
  for (int j = 0; j < nc; ++j, k += 0.1 + u(rng)) t.curvatures.push_back(k);
  for (std::size_t i = 0; i < t.crab_angles_deg.size(); ++i) {
    t.speeds.emplace_back();
    for (std::size_t j = 0; j < t.curvatures.size(); ++j) t.speeds.back().push_back(u(rng) < 0.1 ? 0.0 : u(rng) * 0.8);
  }
  return t;
}

VelocityEnvelope parse(const std::string& json) { return parse_envelope(parse_json_text(json, "e.json"), "e.json"); }

}  // namespace

TEST_CASE("an envelope built from a hand-written reproduce folder is the table derived by hand", "[envelope]") {
  const VelocityEnvelope env = build_envelope(kFixture, EnvelopeBuildParams{});
  REQUIRE(env.tables.size() == 2);
  const EnvelopeTable hand = hand_table();
  const EnvelopeTable& wave = env.tables[0];
  CHECK(wave.gait == "wave");
  CHECK(wave.crab_angles_deg == hand.crab_angles_deg);
  CHECK(wave.curvatures == hand.curvatures);
  for (std::size_t i = 0; i < hand.speeds.size(); ++i)
    for (std::size_t j = 0; j < hand.speeds[i].size(); ++j) CHECK(wave.speeds[i][j] == Approx(hand.speeds[i][j]).margin(1e-12));
  CHECK(env.tables[1].gait == "random");
  CHECK(env.tables[1].crab_angles_deg == std::vector<double>{0, 180});
  CHECK(env.tables[1].speeds == std::vector<std::vector<double>>{{0.3}, {0.25}});
  CHECK(env.quantile == 0.25);
  CHECK(env.source == kFixture);
  const VelocityEnvelope median = build_envelope(kFixture, EnvelopeBuildParams{0.5});
  CHECK(median.tables[1].speeds == std::vector<std::vector<double>>{{0.4}, {0.4}});
  // the file written and read back is the same envelope; the same inputs give the same bytes
  const std::string text = envelope_text(env);
  CHECK(envelope_text(parse_envelope(parse_json_text(text, "e.json"), "e.json")) == text);
  CHECK(envelope_text(build_envelope(kFixture, EnvelopeBuildParams{})) == text);
}

TEST_CASE("a quantile over starts interpolates the five columns as R's type 7 does", "[envelope]") {
  MaxVelocityRow row;
  row.max_success = 0.7;
  CHECK(row_quantile(row, 0.1) == 0.7);
  row.spread = std::array<double, 5>{0.1, 0.4, 0.5, 0.6, 0.8};
  CHECK(row_quantile(row, 0.0) == 0.1);
  CHECK(row_quantile(row, 0.25) == 0.4);
  CHECK(row_quantile(row, 0.375) == Approx(0.45));
  CHECK(row_quantile(row, 0.9) == Approx(0.72));  // h = 3.6: 0.6 + 0.6·(0.8 − 0.6)
  CHECK(row_quantile(row, 1.0) == 0.8);
}

TEST_CASE("the envelope interpolates linearly in crab angle (periodic) and curvature (clamped)", "[envelope]") {
  const EnvelopeTable t = hand_table();
  CHECK(t.speed_at(0.0, 0.0) == 0.4);
  CHECK(t.speed_at(90 * kDeg, 0.0) == Approx(0.3));
  CHECK(t.speed_at(45 * kDeg, 0.0) == Approx(0.35));
  CHECK(t.speed_at(315 * kDeg, 0.0) == Approx(0.3));   // between 270° (0.2) and 360° = 0° (0.4)
  CHECK(t.speed_at(-45 * kDeg, 0.0) == Approx(0.3));
  CHECK(t.speed_at(2 * kPi, 0.0) == Approx(0.4));
  CHECK(t.speed_at(-1e-12, 0.0) == Approx(0.4));
  CHECK(t.speed_at(1e-12, 0.0) == Approx(0.4));
  CHECK(t.speed_at(0.0, 0.25) == Approx(0.45));
  CHECK(t.speed_at(0.0, 0.75) == Approx(0.35));
  CHECK(t.speed_at(0.0, -0.5) == Approx(0.325));
  CHECK(t.speed_at(45 * kDeg, 0.25) == Approx(0.375));  // (0.45 + 0.3) / 2
  CHECK(t.speed_at(0.0, 5.0) == Approx(0.2));           // clamped to the largest curvature, 1
  CHECK(t.speed_at(0.0, -5.0) == Approx(0.25));         // and to the smallest, −1
  CHECK(t.min_speed_between(30 * kDeg, 100 * kDeg, 0.0) == Approx(0.3));       // the node at 90°
  CHECK(t.min_speed_between(20 * kDeg, -60 * kDeg, 0.0) == Approx(0.2 + 0.2 / 3));  // the end at 300°
  CHECK(t.min_speed_between(0.0, 3 * kPi, 0.0) == Approx(0.2));                 // every angle
  EnvelopeTable left = t;  // measured left turns only: a right turn is looked up at its mirror
  left.curvatures = {0, 1};
  left.speeds = {{0.4, 0.2}, {0.3, 0.3}, {0.4, 0.2}, {0.2, 0.2}};
  CHECK(left.speed_at(0.0, -0.5) == Approx(0.3));
  EnvelopeTable one;
  one.crab_angles_deg = {10};
  one.curvatures = {0};
  one.speeds = {{0.33}};
  CHECK(one.speed_at(2.0, 7.0) == 0.33);
}

TEST_CASE("the limiter never passes a speed above the envelope", "[envelope]") {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int clamped = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const EnvelopeTable t = random_table(rng);
    for (int k = 0; k < 200; ++k) {
      double angle = (u(rng) * 4.0 - 2.0) * kPi, curvature = (u(rng) * 8.0 - 4.0);
      const int tie = k % 5;  // at table nodes, at 0/360°, ±1e-12
      if (tie == 1) angle = t.crab_angles_deg[k % t.crab_angles_deg.size()] * kDeg;
      if (tie == 1 || tie == 2) curvature = t.curvatures[k % t.curvatures.size()];
      if (tie == 2) angle = std::array<double, 5>{0.0, 2 * kPi, 1e-12, -1e-12, -2 * kPi}[k % 5];
      const double speed = u(rng) * 2.0;
      BodyTwist twist{speed * Vec2(std::cos(angle), std::sin(angle)), curvature * speed};
      if (tie == 3) twist.v_B = Vec2(speed, k % 2 ? 1e-12 : -1e-12);
      const double s = twist.v_B.norm();
      const double limit = t.speed_at(std::atan2(twist.v_B.y(), twist.v_B.x()), twist.omega / s);
      const BodyTwist out = clamp_twist(twist, t);
      CHECK(out.v_B.norm() <= std::max(limit, 0.0));
      CHECK(out.v_B.norm() <= s);
      if (s > limit) {
        ++clamped;
        CHECK(out.omega == Approx(twist.omega * out.v_B.norm() / s).margin(1e-12));
      } else {
        CHECK((out.v_B == twist.v_B && out.omega == twist.omega));
      }
      CommandSpec spec{SegmentsCommand{{CommandSegment{s, angle, curvature * s, 10.0, 0.0}}, {}}, "s.json"};
      const double seg_limit = t.speed_at(angle, curvature * s / s);
      if (s > seg_limit && !(seg_limit > 0.0)) {
        CHECK_THROWS_AS(clamp_command(spec, t, Vec2(0, 0), 0.0, 1e300), ConfigError);
        continue;
      }
      const ClampedCommand c = clamp_command(spec, t, Vec2(0, 0), 0.0, 1e300);
      const CommandSegment& seg = std::get<SegmentsCommand>(c.spec.kind).segments[0];
      CHECK(seg.speed <= seg_limit);
      CHECK(c.clamps == (s > seg_limit ? 1 : 0));
      CHECK(seg.speed * seg.duration == Approx(s * 10.0));          // the path stays: its length
      CHECK(seg.yaw_rate * seg.duration == Approx(curvature * s * 10.0).margin(1e-9));  // and its turn
    }
  }
  CHECK(clamped > 1000);
}

TEST_CASE("the limiter clamps each stream row and each path leg", "[envelope]") {
  const EnvelopeTable t = hand_table();
  const CommandSpec stream = parse_command_stream("t,vx,vy,omega\n0,0.6,0,0\n1,0.1,0,0\n2,0,0.5,0.5\n3,0,0,0\n", "s.csv");
  const ClampedCommand cs = clamp_command(stream, t, Vec2(0, 0), 0.0, 3600.0);
  CHECK(cs.clamps == 2);
  const auto& rows = std::get<StreamCommand>(cs.spec.kind).rows;
  CHECK(rows[0].v_B.norm() <= 0.4);
  CHECK(rows[0].v_B.norm() == Approx(0.4));
  CHECK(rows[1].v_B.x() == 0.1);
  CHECK(rows[2].v_B.norm() <= t.speed_at(kPi / 2, 1.0));
  CHECK(rows[2].omega / rows[2].v_B.norm() == Approx(1.0));  // the radius stays
  // a square path: forward (0°, 0.4), left (90° in B, 0.3), back (180°, 0.4), right (270°, 0.2)
  const CommandSpec path = parse_command(
      parse_json_text(R"({"type": "path", "speed": 0.35, "waypoints": [[1, 0], [1, 1], [0, 1], [0, 0]]})", "p.json"), "p.json");
  const ClampedCommand cp = clamp_command(path, t, Vec2(0, 0), 0.0, 3600.0);
  CHECK(cp.clamps == 2);
  const auto& p = std::get<PathCommand>(cp.spec.kind);
  REQUIRE(p.leg_speeds.size() == 4);
  CHECK(p.leg_speeds[0] == 0.35);
  CHECK(p.leg_speeds[1] == Approx(0.3));
  CHECK(p.leg_speeds[2] == 0.35);
  CHECK(p.leg_speeds[3] == Approx(0.2));
  const auto ref = make_reference(cp.spec, Vec2(0, 0), 0.0);
  for (double time = 0.0; time < ref->end_time(); time += 0.01) CHECK(ref->at(time).v_W.norm() <= 0.35 + 1e-12);
  // a leg that turns the body by 90° left: its crab angle sweeps 0° … −90° (270°), the lowest 0.2;
  // at 30 deg/s the turn takes 3 s, so the leg cruises at 1/3 m/s, above 0.2
  const CommandSpec turning = parse_command(
      parse_json_text(R"({"type": "path", "speed": 0.35, "waypoints": [[1, 0]], "headings_deg": [90]})", "h.json"), "h.json");
  const ClampedCommand ch = clamp_command(turning, t, Vec2(0, 0), 0.0, 3600.0);
  CHECK(ch.clamps == 1);
  CHECK(std::get<PathCommand>(ch.spec.kind).leg_speeds == std::vector<double>{0.2});
  const auto href = make_reference(ch.spec, Vec2(0, 0), 0.0);
  CHECK(href->end_time() == Approx(5.0 + 0.2 / 0.5).margin(1e-9));  // 1 m at 0.2 m/s, plus one ramp
  EnvelopeTable zero = t;
  zero.speeds[1] = {0.0, 0.0, 0.0, 0.0};
  CHECK_THROWS_WITH(clamp_command(path, zero, Vec2(0, 0), 0.0, 3600.0),
                    Catch::Contains("p.json: /waypoints/1") && Catch::Contains("allows no speed"));
}

TEST_CASE("bad envelope files are refused with the file and JSON pointer", "[envelope]") {
  const std::string head = R"({"$schema": "configs/schema/envelope.schema.json", "source": "s", "quantile": 0.25, "tables": )";
  const auto refused = [&](const std::string& tables, const std::string& fragment) {
    CHECK_THROWS_WITH(parse(head + tables + "}"), Catch::Contains(fragment));
  };
  CHECK_NOTHROW(parse(head + R"([{"gait": "wave", "crab_angles_deg": [0, 90], "curvatures_per_m": [0], "speeds_mps": [[0.1], [0.2]]}])" + "}"));
  refused(R"([{"gait": "wave", "crab_angles_deg": [90, 0], "curvatures_per_m": [0], "speeds_mps": [[0.1], [0.2]]}])",
          "/tables/0/crab_angles_deg/1: the values must increase strictly");
  refused(R"([{"gait": "wave", "crab_angles_deg": [0, 90], "curvatures_per_m": [0], "speeds_mps": [[0.1]]}])",
          "/tables/0/speeds_mps: expected one row per crab angle (2), found 1");
  refused(R"([{"gait": "wave", "crab_angles_deg": [0], "curvatures_per_m": [0, 1], "speeds_mps": [[0.1]]}])",
          "/tables/0/speeds_mps/0: expected one speed per curvature (2), found 1");
  refused(R"([{"gait": "wave", "crab_angles_deg": [0], "curvatures_per_m": [0], "speeds_mps": [[-0.1]]}])",
          "/tables/0/speeds_mps/0/0: must be between 0 and 10");
  refused(R"([{"gait": "wave", "crab_angles_deg": [360], "curvatures_per_m": [0], "speeds_mps": [[0.1]]}])",
          "/tables/0/crab_angles_deg/0: must be less than 360");
  refused(R"([{"gait": "trot", "crab_angles_deg": [0], "curvatures_per_m": [0], "speeds_mps": [[0.1]]}])", "/tables/0/gait");
  refused("[]", "/tables: expected at least one table");
  CHECK_THROWS_WITH(parse(R"({"$schema": "../schema/motion.schema.json", "source": "s", "quantile": 0.25, "tables": []})"),
                    Catch::Contains("e.json: /$schema: expected an envelope file"));
  CHECK_THROWS_WITH(parse(R"({"$schema": "configs/schema/envelope.schema.json", "source": "s", "quantile": 2, "tables": []})"),
                    Catch::Contains("/quantile: must be between 0 and 1"));
  CHECK_THROWS_AS(build_envelope(kFixture + "/absent", EnvelopeBuildParams{}), ConfigError);
  CHECK_THROWS_WITH(build_envelope(kFixture + "/..", EnvelopeBuildParams{}), Catch::Contains("max_velocity.csv: no such file"));
}

TEST_CASE("the fuzzer's envelope: a clamped twist stays within the envelope at its own crab angle and curvature",
          "[envelope]") {
  const std::string file = std::string(CRAWLSIM_SOURCE_DIR) + "/tests/data/fuzz-seeds/envelope-crash-limiter.json";
  const VelocityEnvelope env = parse_envelope(load_json_file(file, 1 << 20), file);
  for (const EnvelopeTable& t : env.tables)
    for (double a : {0.0, 1e-12, -1e-12, 2 * kPi, -2 * kPi, 1.0, 4.0, 1e6})
      for (double k : {0.0, -1e-300, 1e-9, 0.5, -3.0, 1e3, -1e6}) {
        const BodyTwist in{Vec2(std::cos(a), std::sin(a)) * 2.0, 2.0 * k};
        const BodyTwist out = clamp_twist(in, t);
        INFO("crab angle " << a << " rad, curvature " << k << " 1/m");
        CHECK(out.v_B.norm() <= t.speed_at(std::atan2(in.v_B.y(), in.v_B.x()), in.omega / in.v_B.norm()));
      }
}
