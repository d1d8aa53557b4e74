// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/motion/joystick_stream.hpp"
#include "crawlsim/motion/motion_reference.hpp"

using namespace crawlsim;

namespace {

std::unique_ptr<MotionReference> reference_of(const std::string& json, Vec2 start = Vec2(0, 0), double yaw = 0.0) {
  return make_reference(parse_command(parse_json_text(json, "c.json"), "c.json"), start, yaw);
}

std::unique_ptr<MotionReference> stream_of(const std::string& csv) {
  return make_reference(parse_command_stream(csv, "c.csv"), Vec2(0, 0), 0.0);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("crawlsim-test-commands-" + name);
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST_CASE("a turning segment follows the exact circular arc at its cruise speed", "[commands]") {
  // v = 0.4 m/s, ω = 0.4 rad/s (r = v/ω = 1 m); ramp = max(v/a, ω/α) = max(0.4/0.5, 0.4/(π/3)) = 0.8 s.
  const auto ref = reference_of(R"({"type": "segments", "segments": [
      {"speed": 0.4, "turn_rate_deg_s": 22.918311805232928, "duration_s": 3}]})");
  const double v = 0.4, w = 0.4, r = v / w, ramp = 0.8;
  for (double t : {1.0, 2.0, 3.0}) {
    const double sigma = t - ramp / 2;  // cruise: σ = τ − ramp/2
    const ReferenceSample s = ref->at(t);
    CHECK(s.com_W.x() == Approx(r * std::sin(w * sigma)).margin(1e-12));
    CHECK(s.com_W.y() == Approx(r * (1 - std::cos(w * sigma))).margin(1e-12));
    CHECK(s.yaw == Approx(w * sigma).margin(1e-12));
    CHECK(s.v_W.x() == Approx(v * std::cos(w * sigma)).margin(1e-12));
    CHECK(s.v_W.y() == Approx(v * std::sin(w * sigma)).margin(1e-12));
    CHECK(s.a_W.x() == Approx(-v * w * std::sin(w * sigma)).margin(1e-12));
    CHECK(s.a_W.y() == Approx(v * w * std::cos(w * sigma)).margin(1e-12));
  }
  CHECK(ref->end_time() == Approx(3.0 + ramp));
}

TEST_CASE("a distance segment ends at rest where the distance is reached", "[commands]") {
  const auto ref = reference_of(R"({"type": "segments", "segments": [{"speed": 0.3, "crab_angle_deg": 90, "distance_m": 2}]})");
  CHECK(ref->end_time() == Approx(2 / 0.3 + 0.3 / 0.5));  // D + ramp
  const ReferenceSample end = ref->at(ref->end_time() + 5);
  CHECK(end.com_W.x() == Approx(0.0).margin(1e-12));
  CHECK(end.com_W.y() == Approx(2.0).margin(1e-12));
  CHECK(end.v_W.norm() == 0.0);
}

TEST_CASE("the trapezoid ramp reaches the commanded speed after v/a seconds", "[commands]") {
  const auto ref = reference_of(R"({"type": "segments", "accel_mps2": 0.25, "segments": [{"speed": 0.4, "duration_s": 5}]})");
  const double v = 0.4, a = 0.25;
  CHECK(ref->at(v / a / 2).v_W.x() == Approx(v / 2));
  CHECK(ref->at(v / a / 2).a_W.x() == Approx(a));
  CHECK(ref->at(v / a / 2).com_W.x() == Approx(a * (v / a / 2) * (v / a / 2) / 2));  // ½ a t²
  CHECK(ref->at(v / a).v_W.x() == Approx(v));
  CHECK(ref->at(v / a + 1).a_W.x() == 0.0);
  CHECK(ref->at(v / a - 0.01).v_W.x() < v);
}

TEST_CASE("a segment too short for its ramp is a triangle that still covers its distance", "[commands]") {
  // distance 0.1 m at 0.4 m/s: D = 0.25 s < ramp 0.8 s; peak λ = √(D/ramp), duration 2√(D·ramp).
  const auto ref = reference_of(R"({"type": "segments", "segments": [{"speed": 0.4, "distance_m": 0.1}]})");
  CHECK(ref->end_time() == Approx(2 * std::sqrt(0.25 * 0.8)));
  CHECK(ref->at(ref->end_time() / 2).v_W.x() == Approx(0.4 * std::sqrt(0.25 / 0.8)));
  CHECK(ref->at(ref->end_time()).com_W.x() == Approx(0.1));
}

TEST_CASE("over the whole mission v and a are the time derivatives of the pose", "[commands]") {
  const auto ref = make_reference(load_command_file(CRAWLSIM_SOURCE_DIR "/configs/motions/mission.json"), Vec2(0.1, -0.2), 0.3);
  const double h = 1e-7;
  double worst_v = 0, worst_yaw = 0, worst_a = 0;
  for (double t = 0.00537; t < ref->end_time() + 1; t += 0.01) {
    const ReferenceSample lo = ref->at(t - h), mid = ref->at(t), hi = ref->at(t + h);
    worst_v = std::max(worst_v, ((hi.com_W - lo.com_W) / (2 * h) - mid.v_W).norm());
    worst_yaw = std::max(worst_yaw, std::abs((hi.yaw - lo.yaw) / (2 * h) - mid.yaw_rate));
    worst_a = std::max(worst_a, ((hi.v_W - lo.v_W) / (2 * h) - mid.a_W).norm());
  }
  CHECK(worst_v < 1e-6);
  CHECK(worst_yaw < 1e-6);
  CHECK(worst_a < 1e-5);
}

TEST_CASE("the mission's reference ends at the corner its four segments describe", "[commands]") {
  // forward 2 m → (2, 0); crab 90° 1 m → (2, 1); left turn r = 1 m, 90° → (3, 2), yaw 90°;
  // crab 135° in B (225° in W) 1 m → (3 − √½, 2 − √½).
  const auto ref = make_reference(load_command_file(CRAWLSIM_SOURCE_DIR "/configs/motions/mission.json"), Vec2(0, 0), 0.0);
  const ReferenceSample end = ref->at(ref->end_time());
  CHECK(end.com_W.x() == Approx(3 - std::sqrt(0.5)).margin(1e-9));
  CHECK(end.com_W.y() == Approx(2 - std::sqrt(0.5)).margin(1e-9));
  CHECK(end.yaw == Approx(kPi / 2).margin(1e-12));
}

TEST_CASE("a path reaches every waypoint at rest and ends at the last", "[commands]") {
  const auto ref = reference_of(R"({"type": "path", "speed": 0.3, "waypoints": [[1, 0], [1, 1], [0, 1]],
                                    "headings_deg": [0, 90, 90]})");
  const double leg = 1 / 0.3 + 0.3 / 0.5;  // D + ramp for a 1-m leg (the 90° turn takes 3 s at 30°/s < D)
  const Vec2 waypoints[] = {Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  for (int k = 0; k < 3; ++k) {
    const ReferenceSample s = ref->at((k + 1) * leg);
    CHECK((s.com_W - waypoints[k]).norm() < 1e-12);
    CHECK(s.v_W.norm() < 1e-12);
  }
  CHECK(ref->end_time() == Approx(3 * leg));
  CHECK(ref->at(2 * leg).yaw == Approx(kPi / 2));
  CHECK(ref->at(0.5 * leg).v_W.x() == Approx(0.3));
}

TEST_CASE("a path leg starting at the start CoM turns in place or is skipped", "[commands]") {
  const auto ref = reference_of(R"({"type": "path", "speed": 0.3, "waypoints": [[0, 0], [1, 0]]})");
  CHECK(ref->end_time() == Approx(1 / 0.3 + 0.6));
  const auto turn = reference_of(R"({"type": "path", "speed": 0.3, "waypoints": [[0, 0]], "headings_deg": [-90]})");
  CHECK(turn->at(turn->end_time()).yaw == Approx(-kPi / 2));
  CHECK(turn->at(turn->end_time()).com_W.norm() == 0.0);
}

TEST_CASE("CSV command pieces integrate exactly and hold until the next row", "[commands]") {
  const auto ref = stream_of("t,vx,vy,omega\n0,0.2,0,0.5\n2,0,0.1,0\n3,0,0,0\n");
  // piece 1: arc of radius 0.2/0.5 = 0.4 m for 2 s (yaw 1 rad); piece 2: R(1)·(0, 0.1) for 1 s.
  const ReferenceSample at2 = ref->at(2.0), at3 = ref->at(3.0);
  CHECK(at2.com_W.x() == Approx(0.4 * std::sin(1.0)).margin(1e-12));
  CHECK(at2.com_W.y() == Approx(0.4 * (1 - std::cos(1.0))).margin(1e-12));
  CHECK(at2.yaw == Approx(1.0).margin(1e-12));
  CHECK(at3.com_W.x() == Approx(0.4 * std::sin(1.0) - 0.1 * std::sin(1.0)).margin(1e-12));
  CHECK(at3.com_W.y() == Approx(0.4 * (1 - std::cos(1.0)) + 0.1 * std::cos(1.0)).margin(1e-12));
  CHECK(ref->at(1.0).a_W.norm() == Approx(0.2 * 0.5));  // centripetal v ω within a piece, no ramp
  CHECK(ref->end_time() == 3.0);
  CHECK(ref->at(7.0).com_W == at3.com_W);
  CHECK(stream_of("t,vx,vy,omega\n0,0.2,0,0\n")->end_time() == std::numeric_limits<double>::infinity());
  CHECK(stream_of("t,vx,vy,omega\n0,0,0,0\n")->end_time() == 0.0);
}

TEST_CASE("bad commanded motion files name the pointer or line", "[commands]") {
  const std::pair<const char*, const char*> json_cases[] = {
      {R"({"type": "segments", "segments": [{"speed": 0.3, "duration_s": -1}]})", "c.json: /segments/0/duration_s: must be positive"},
      {R"({"type": "segments", "segments": [{"speed": 0.3, "duration_s": 1, "distance_m": 1}]})", "c.json: /segments/0: give exactly one"},
      {R"({"type": "segments", "segments": [{"speed": 3, "duration_s": 1}]})", "/segments/0/speed: must be between 0 and 2"},
      {R"({"type": "segments", "segments": [{"sped": 0.3, "duration_s": 1}]})", "/segments/0/sped: unknown field"},
      {R"({"type": "segments", "segments": [{"speed": 0.3, "radius_m": 0.01, "duration_s": 1}]})", "/segments/0/radius_m: must be between 0.05"},
      {R"({"type": "segments", "segments": [{"speed": 0.3, "radius_m": 1, "turn_rate_deg_s": 5, "duration_s": 1}]})", "not both"},
      {R"({"type": "segments", "segments": [{"speed": 0.3, "turn_rate_deg_s": 200, "duration_s": 1}]})", "/segments/0/turn_rate_deg_s"},
      {R"({"type": "segments", "segments": [{"speed": 0.3, "duration_s": 1, "stop_s": -2}]})", "/segments/0/stop_s"},
      {R"({"type": "segments", "segments": []})", "/segments: expected at least one segment"},
      {R"({"type": "path", "speed": 0.3, "waypoints": [[1, 0], [1, 0]]})", "/waypoints/1: repeats the waypoint"},
      {R"({"type": "path", "speed": 0.3, "waypoints": [[1, 0]], "headings_deg": [0, 1]})", "/headings_deg: expected one heading per waypoint"},
      {R"({"type": "path", "waypoints": [[1, 0]]})", "/speed: missing required field"},
      {R"({"type": "crab"})", "/type: expected one of segments, path"},
  };
  for (const auto& [text, expect] : json_cases) {
    INFO(text);
    CHECK_THROWS_AS(parse_command(parse_json_text(text, "c.json"), "c.json"), ConfigError);
    CHECK_THROWS_WITH(parse_command(parse_json_text(text, "c.json"), "c.json"), Catch::Contains(expect));
  }
  const std::pair<const char*, const char*> csv_cases[] = {
      {"t,vx,vy\n0,0,0\n", "c.csv:1: the header must be exactly t,vx,vy,omega"},
      {"t,vx,vy,omega,x\n0,0,0,0,0\n", "c.csv:1: the header must be exactly"},
      {"t,vx,omega,vy\n0,0,0,0\n", "c.csv:1: the header must be exactly"},
      {"t,vx,vy,omega\n0,0,0,0\n1,0,0\n", "c.csv:3: expected 4 cells"},
      {"t,vx,vy,omega\n0,0,0,0\n1,0,0,0\n1,0,0,0\n", "c.csv:4: column t: t must increase strictly"},
      {"t,vx,vy,omega\n0.5,0,0,0\n", "c.csv:2: column t: the first command must be at t = 0"},
      {"t,vx,vy,omega\n-1,0,0,0\n", "c.csv:2: column t: must be between 0 and 3600"},
      {"t,vx,vy,omega\n0,0,0,3\n", "c.csv:2: column omega: must be between -2 and 2"},
      {"t,vx,vy,omega\n0,1.5,1.5,0\n", "c.csv:2: column vy: the speed"},
      {"t,vx,vy,omega\n0,x,0,0\n", "c.csv:2: column vx: expected a finite number"},
      {"t,vx,vy,omega\n", "c.csv: no command rows"},
  };
  for (const auto& [text, expect] : csv_cases) {
    INFO(text);
    CHECK_THROWS_WITH(parse_command_stream(text, "c.csv"), Catch::Contains(expect));
  }
}

TEST_CASE("a motion file is told apart as Fig. 12 motion or commanded motion", "[commands]") {
  const auto fig12 = load_any_motion_file(CRAWLSIM_SOURCE_DIR "/configs/motions/forward.json");
  CHECK(std::holds_alternative<MotionSpec>(fig12));
  const auto mission = load_any_motion_file(CRAWLSIM_SOURCE_DIR "/configs/motions/mission.json");
  REQUIRE(std::holds_alternative<CommandSpec>(mission));
  CHECK(command_type_name(std::get<CommandSpec>(mission)) == "segments");
  const auto stream = load_any_motion_file(write_temp("s.csv", "t,vx,vy,omega\n0,0.1,0,0\n"));
  REQUIRE(std::holds_alternative<CommandSpec>(stream));
  CHECK(command_type_name(std::get<CommandSpec>(stream)) == "stream");
  CHECK_THROWS_WITH(load_any_motion_file(write_temp("bad.json", R"({"type": "walk"})")),
                    Catch::Contains("/type: expected one of crab, turn, crab-turn, segments, path"));
}

TEST_CASE("summary.json records a commanded motion file's content, and it reads back to the same reference", "[commands]") {
  const std::string mission_file = CRAWLSIM_SOURCE_DIR "/configs/motions/mission.json";
  const CommandSpec mission = load_command_file(mission_file);
  const nlohmann::json recorded = command_document(mission);
  CHECK(recorded == load_json_file(mission_file));  // the document as read
  // Read back from the record, it is the same command: the same reference at every instant.
  const auto a = make_reference(mission, Vec2(0, 0), 0.0);
  const auto b = make_reference(parse_command(recorded, "summary.json#/config/motion/command"), Vec2(0, 0), 0.0);
  REQUIRE(a->end_time() == b->end_time());
  for (double t = 0.0; t <= a->end_time(); t += 0.25) CHECK(a->at(t).com_W == b->at(t).com_W);
  // A command stream is recorded as its CSV text, as read (here with a CRLF and a "+").
  const std::string csv = "t,vx,vy,omega\r\n0,+0.1,0,0\n2.5,0,-0.2,0.1\n";
  const CommandSpec stream = parse_command_stream(csv, "s.csv");
  CHECK(command_document(stream) == nlohmann::json(csv));
  CHECK(command_stream_to_csv(std::get<StreamCommand>(parse_command_stream(command_document(stream).get<std::string>(), "r.csv").kind)) ==
        command_stream_to_csv(std::get<StreamCommand>(stream.kind)));
  // A spec made in code has no file content to record.
  CHECK(command_document(CommandSpec{}).is_null());
}

TEST_CASE("the joystick stream is deterministic, within its documented ranges and readable", "[commands]") {
  JoystickStreamParams p;
  p.seed = 7;
  p.duration = 120;
  const StreamCommand a = joystick_stream(p), b = joystick_stream(p);
  REQUIRE(a.rows.size() == b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) CHECK((a.rows[i].t == b.rows[i].t && a.rows[i].v_B == b.rows[i].v_B));
  p.seed = 8;
  CHECK(joystick_stream(p).rows[0].v_B != a.rows[0].v_B);
  for (std::size_t i = 0; i + 1 < a.rows.size(); ++i) {
    CHECK(a.rows[i].v_B.norm() <= 0.8);
    CHECK(std::abs(a.rows[i].omega) <= 0.5);
    const double hold = a.rows[i + 1].t - a.rows[i].t;
    if (i + 2 < a.rows.size()) CHECK((hold >= 1.0 - 5e-4 && hold <= 4.0 + 5e-4));
  }
  CHECK(a.rows.back().t == 120.0);
  CHECK(a.rows.back().v_B.norm() == 0.0);
  const CommandSpec read = parse_command_stream(command_stream_to_csv(a), "s.csv");
  CHECK(std::get<StreamCommand>(read.kind).rows.size() == a.rows.size());
  CHECK(make_reference(read, Vec2(0, 0), 0)->end_time() == 120.0);
}

TEST_CASE("every commanded-motion file of the bad-input corpus is refused with its expected message", "[commands][bad-input]") {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CRAWLSIM_SOURCE_DIR "/tests/data/bad/commands")) {
    if (entry.path().extension() == ".expect") continue;
    ++files;
    const std::string path = entry.path().string();
    std::ifstream in(entry.path().parent_path() / (entry.path().stem().string() + ".expect"));
    std::string expect;
    std::getline(in, expect);
    INFO(path);
    REQUIRE_FALSE(expect.empty());  // every corpus file says what its message must contain
    CHECK_THROWS_AS(load_command_file(path), ConfigError);
    CHECK_THROWS_WITH(load_command_file(path), Catch::Contains(expect));
  }
  CHECK(files >= 10);
}
