// SPDX-License-Identifier: MIT
// The hardening layer: strict JSON, line-based readers, bounds, shards, grids, the error
// taxonomy and finite-checked exact conversions (issue classes of the hostile-input audit).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/experiment/sweep.hpp"
#include "crawlsim/geometry/exact.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/io/robot_config.hpp"

using namespace crawlsim;

TEST_CASE("duplicate JSON keys are refused with the pointer of the second one", "[hardening]") {
  CHECK_THROWS_WITH(parse_json_text(R"({"a": {"b": 1, "b": 2}})", "f.json"), Catch::Contains("f.json: /a/b: duplicate key"));
  CHECK_THROWS_WITH(parse_json_text(R"({"x": [1, {"k~/": 1, "k~/": 2}]})", "f.json"),
                    Catch::Contains("/x/1/k~0~1: duplicate key"));
  CHECK(parse_json_text(R"({"a": {"b": 1}, "b": 2})", "f.json")["b"] == 2);
}

TEST_CASE("JSON nesting is limited to 64 levels and syntax errors name line and column", "[hardening]") {
  const auto nested = [](std::size_t n) { return std::string(n, '[') + std::string(n, ']'); };
  CHECK_NOTHROW(parse_json_text(nested(kMaxJsonDepth), "f.json"));
  CHECK_THROWS_WITH(parse_json_text(nested(kMaxJsonDepth + 1), "f.json"), Catch::Contains("nesting deeper than 64 levels"));
  CHECK_THROWS_WITH(parse_json_text(nested(100000), "f.json"), Catch::Contains("nesting deeper than 64 levels"));
  CHECK_THROWS_WITH(parse_json_text("{\n  \"a\": 1,\n  \"b\" 2}", "f.json"), Catch::Contains("f.json: malformed JSON at line 3, column"));
  CHECK_THROWS_WITH(parse_json_text("[1e999]", "f.json"), Catch::Contains("number overflow"));
}

TEST_CASE("a subnormal number is a number: taken where the bounds allow it, refused with the bounds otherwise", "[hardening]") {
  // 1e-310 < DBL_MIN = 2.2250738585072014e-308: a finite double, stored subnormal.
  REQUIRE(parse_number("1e-310").has_value());
  CHECK(*parse_number("1e-310") == 1e-310);
  CHECK(std::fpclassify(*parse_number("1e-310")) == FP_SUBNORMAL);
  CHECK(*parse_number("-4.9406564584124654e-324") == -std::numeric_limits<double>::denorm_min());
  CHECK(*parse_number("1e-400") == 0.0);  // below half the smallest subnormal: the nearest double is 0
  CHECK(*parse_angle("1e-310deg") == 1e-310 * kPi / 180.0);
  CHECK_FALSE(parse_number("1e309").has_value());  // above DBL_MAX = 1.7976931348623157e308
  CHECK_FALSE(parse_number("1e-310x").has_value());
  const CsvTable t = CsvTable::parse("v\n1e-310\n", "t.csv");
  CHECK(t.number_in(0, 0, 0.0, 1.0, "m") == 1e-310);
  CHECK_THROWS_WITH(t.number_in(0, 0, 1e-3, 1.0, "m"), Catch::Contains("t.csv:2: column v: must be between 0.001 and 1 m, found 1e-310"));
}

TEST_CASE("a CSV cell that is not a finite number names the file, line and column", "[hardening]") {
  const CsvTable t = CsvTable::parse("a,b\n1,\"x,y\"\n\n2,3\n4,nan\n", "t.csv");
  REQUIRE(t.rows() == 3);
  CHECK(t.text(0, 1) == "x,y");
  CHECK(t.number(1, t.column("b")) == 3.0);
  CHECK_THROWS_WITH(t.number(0, 1), Catch::Contains("t.csv:2: column b: expected a finite number, found \"x,y\""));
  CHECK_THROWS_WITH(t.number(2, 1), Catch::Contains("t.csv:5: column b"));
  CHECK_THROWS_WITH(t.column("c"), Catch::Contains("t.csv:1: no column \"c\""));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1\n", "t.csv"), Catch::Contains("t.csv:2: expected 2 cells as in the header, found 1"));
  CHECK_THROWS_WITH(CsvTable::parse("", "t.csv"), Catch::Contains("t.csv: empty file"));
  CHECK(t.number_or_empty(0, 0) == 1.0);
}

TEST_CASE("shards are whole numbers 1 <= K <= N", "[hardening]") {
  CHECK(parse_shard("2/4") == std::make_pair(2, 4));
  for (const char* bad : {"1x/2", "0/2", "3/2", " 1/2", "1/ 2", "-1/2", "1/2/3", "/2", "1/", "99999999/99999999", "1/2000000"})
    CHECK_FALSE(parse_shard(bad).has_value());
  CHECK_THROWS_WITH(read_shard(nlohmann::json{{"shard", "0/2"}}, "s.json"), Catch::Contains("s.json: /shard: expected K/N"));
  CHECK(read_shard(nlohmann::json::object(), "s.json") == std::make_pair(1, 1));
}

TEST_CASE("an angle grid runs each direction once and every grid is bounded", "[hardening]") {
  const auto a = Grid::parse("0:360deg:15deg", true, "angles").values();
  REQUIRE(a.size() == 24);
  CHECK(a.back() == Approx(345.0 * kPi / 180.0));
  CHECK(Grid::parse("0.25:4:0.25", false, "radii").values().size() == 16);
  CHECK_THROWS_WITH(Grid::parse("0:1:1e-9", false, "speeds"), Catch::Contains("more than 100000 grid values"));
  CHECK_THROWS_WITH(Grid::parse("0:1e308deg:1deg", true, "angles"), Catch::Contains("--angles"));
  CHECK_THROWS_WITH(Grid::parse("0:720deg:1deg", true, "angles"), Catch::Contains("angles must be between -360 and 360"));
  CHECK_FALSE(parse_angle("1e308deg").has_value());
}

TEST_CASE("grid values are the numbers their decimal spellings parse to", "[hardening]") {
  const auto speeds = Grid::parse("0.05:10:0.05", false, "speeds").values();
  REQUIRE(speeds.size() == 200);
  CHECK(speeds[2] == 0.15);   // not 0.05 + 2 * 0.05 = 0.15000000000000002
  CHECK(speeds.back() == 10.0);
  const auto radii = Grid::parse("0.4:0.75:0.05", false, "radii").values();
  REQUIRE(radii.size() == 8);
  CHECK(radii[4] == 0.6);
  CHECK(radii[6] == 0.7);
  const auto angles = Grid::parse("0:345deg:15deg", true, "angles").values();
  REQUIRE(angles.size() == 24);
  for (int k = 0; k < 24; ++k) CHECK(angles[static_cast<std::size_t>(k)] == *parse_angle(std::to_string(15 * k) + "deg"));
  CHECK(Grid::parse("0:360deg:90deg", true, "angles").values().size() == 4);
  const auto mixed = Grid::parse("0:1.5:45deg", true, "angles").values();  // deg step, rad bounds: not rounded
  REQUIRE(mixed.size() == 2);
  CHECK(mixed[1] == 45.0 * kPi / 180.0);
  CHECK_THROWS_WITH(Grid::parse("0:90deg:45", true, "angles"), Catch::Contains("STEP must be at most 360 deg"));
  CHECK(Grid::parse("-350deg:350deg:70deg", true, "angles").values().size() == 11);  // -350 is 10, 350 is -10: all distinct
  CHECK(Grid::parse("-360deg:360deg:90deg", true, "angles").values().size() == 4);
  const auto fine = Grid::parse("0.1234567890123456:0.3:0.1", false, "speeds").values();
  REQUIRE(fine.size() == 2);
  CHECK(fine[0] == *parse_number("0.1234567890123456"));  // FROM as spelled, not rounded to 15 digits
  CHECK(fine[1] == *parse_number("0.2234567890123456"));
  CHECK(Grid::parse("1.0000000000000002:1.1:1", false, "radii").values().front() == *parse_number("1.0000000000000002"));
  CHECK(Grid::parse("2.5e-3:0.01:2.5e-3", false, "speeds").values()[2] == 0.0075);
}

TEST_CASE("a sweep of more than 10^6 runs or an unbounded run is refused", "[hardening]") {
  SweepSpec spec;
  spec.params.assign(1000, 0.0);
  spec.speeds.assign(1000, 0.1);
  CHECK_THROWS_WITH(check_sweep_size(spec, "s"), Catch::Contains("3000000 runs"));
  spec.params.assign(2, 0.0);
  CHECK_NOTHROW(check_sweep_size(spec, "s"));
  MotionSpec m;
  GaitParams g;
  m.duration = 3600;
  CHECK_NOTHROW(limits::check_run_work(m, g, 0.01, "x"));
  CHECK_THROWS_WITH(limits::check_run_work(m, g, 1e-4, "x"), Catch::Contains("timeline rows"));
  g.control_period = 1e-4;
  CHECK_THROWS_WITH(limits::check_run_work(m, g, 0.01, "x"), Catch::Contains("control ticks"));
}

TEST_CASE("sweep-spec.json round-trips and is validated with JSON pointers", "[hardening]") {
  SweepSpec spec;
  spec.params = {0.0, 0.5};
  spec.speeds = {0.1, 0.2};
  spec.robot_source = parse_json_text(embedded_default_robot_json(), "r");
  const nlohmann::json doc = spec.to_json();
  CHECK(SweepSpec::from_json(doc, "s.json").to_json() == doc);
  nlohmann::json bad = doc;
  bad["gaits"] = {"wave", "trot"};
  CHECK_THROWS_WITH(SweepSpec::from_json(bad, "s.json"), Catch::Contains("s.json: /gaits/1: unknown gait \"trot\""));
  bad = doc;
  bad["speeds"] = "fast";
  CHECK_THROWS_WITH(SweepSpec::from_json(bad, "s.json"), Catch::Contains("/speeds: expected an array"));
  bad = doc;
  bad["robot"]["legs"][0]["pivot"] = {1e300, 0};
  CHECK_THROWS_WITH(SweepSpec::from_json(bad, "s.json"), Catch::Contains("s.json#/robot: /legs/0/pivot/0"));
}

TEST_CASE("checkpoint lines with wrong types or fractions are skipped, not trusted", "[hardening]") {
  RunRecord r;
  r.id = 7;
  r.success = true;
  r.end_time = 25;
  CHECK(RunRecord::from_line(r.to_json().dump()).has_value());
  nlohmann::json j = r.to_json();
  j["id"] = 7.5;
  CHECK_FALSE(RunRecord::from_line(j.dump()).has_value());
  j = r.to_json();
  j["transfers"] = 1e300;
  CHECK_FALSE(RunRecord::from_line(j.dump()).has_value());
  CHECK_FALSE(RunRecord::from_line("{\"id\": " + std::string(100000, '[')).has_value());
}

TEST_CASE("errors map to exit codes in one place", "[hardening]") {
  CHECK(exit_code_of(classify(ConfigError("f", "/a", "bad"))) == 2);
  CHECK(exit_code_of(classify(UsageError("bad"))) == 2);
  CHECK(exit_code_of(classify(IoError("cannot write"))) == 2);
  CHECK(exit_code_of(classify(std::runtime_error("bug"))) == 3);
  CHECK(std::string(ConfigError("f.csv:3", "", "short row").what()) == "f.csv:3: short row");
}

TEST_CASE("exact conversions refuse non-finite doubles with an error, not a signal", "[hardening]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(exact::to_exact(Vec2(inf, 0.0)), exact::NonFiniteError);
  CHECK_THROWS_AS(exact::to_exact(Vec2(0.0, std::nan(""))), exact::NonFiniteError);
  CHECK_THROWS_AS(exact::upper_bound(1e308, 1.0), exact::NonFiniteError);
  CHECK(exact::to_double(exact::to_exact(Vec2(1e300, -1e-300))).x() == 1e300);
  CHECK(exit_code_of(classify(exact::NonFiniteError("x"))) == 3);
}
