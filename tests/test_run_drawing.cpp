// SPDX-License-Identifier: MIT
// The report layer's view of a commanded run: run.svg draws the reference path beside the CoM
// path and says whether the run reached the command's end (summary.json#/command); explain
// refuses the folder.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/run_reader.hpp"
#include "crawlsim/io/run_writer.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/motion/motion_reference.hpp"
#include "crawlsim/report/explain.hpp"
#include "crawlsim/report/run_drawing.hpp"
#include "crawlsim/sim/command_recorder.hpp"
#include "crawlsim/sim/motion_guard.hpp"
#include "crawlsim/sim/simulator.hpp"
#include "sim_fixture.hpp"

using namespace crawlsim;

namespace {

using Points = std::vector<std::pair<double, double>>;

/// The files of `simulate --motion configs/motions/mission.json --duration 6` (the guard on):
/// timeline.csv, events.jsonl and summary.json.
RunTexts mission_texts() {
  const RobotModel robot = default_robot().model;
  const CommandSpec command = load_command_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/motions/mission.json");
  const auto reference = make_reference(command, robot.com_B, 0.0);
  CommandedMotion source(robot, *reference);
  MotionGuard guard(robot, source, GaitParams{}, nullptr, transfer_deviation_bound(robot), com_deviation_bound(robot));
  CommandRecorder recorder(source);
  SimOptions o;
  o.planner = &guard;
  o.observers.push_back(&recorder);
  o.timeline_columns.push_back(&recorder);
  o.gait_reach_margin = transfer_deviation_bound(robot);
  o.gait_support_margin = com_deviation_bound(robot);
  RunResult r = Simulator(robot, source, 6.0, GaitParams{}, o).run();
  r.command = recorder.summary(r);
  const nlohmann::json config{
      {"motion", {{"type", "segments"}, {"file", "mission.json"}, {"duration", 6.0}, {"planner", "guard"}}},
      {"gait", {{"mode", "wave"}}},
      {"sample_period", o.sample_period}};
  auto files = take_run_files("m", r, config);
  return {files[0].second, files[1].second, files[2].second};
}

/// The text of the SVG group `id`, up to its end.
std::string group(const std::string& svg, const std::string& id) {
  const auto begin = svg.find("<g id=\"" + id + "\">");
  if (begin == std::string::npos) return "";
  return svg.substr(begin, svg.find("</g>", begin) - begin);
}

/// The points of the first polyline in `text`.
Points polyline_points(const std::string& text) {
  const std::string key = "<polyline points=\"";
  const auto begin = text.find(key);
  if (begin == std::string::npos) return {};
  std::istringstream in(text.substr(begin + key.size(), text.find('"', begin + key.size()) - begin - key.size()));
  Points out;
  double x = 0.0, y = 0.0;
  char comma = 0;
  while (in >> x >> comma >> y) out.emplace_back(x, y);
  return out;
}

/// The title line of run.svg (the first bold text).
std::string title(const std::string& svg) {
  const auto bold = svg.find("font-weight=\"bold\">");
  const auto begin = svg.find('>', bold) + 1;
  return svg.substr(begin, svg.find('<', begin) - begin);
}

std::string run_svg(const RunTexts& texts) { return run_drawings("m", texts).at(0).second; }

}  // namespace

TEST_CASE("run.svg of a commanded run draws the reference path through the timeline's ref_x, ref_y beside the CoM path",
          "[report][commanded]") {
  const RunTexts texts = mission_texts();
  const RunTimeline timeline = read_timeline(texts.timeline_csv, "m/timeline.csv");
  REQUIRE(timeline.reference);
  const std::string svg = run_svg(texts);
  const Points com = polyline_points(group(svg, "com-path"));
  const Points ref = polyline_points(group(svg, "reference-path"));
  // One point per sample, as the CoM path.
  REQUIRE(com.size() == timeline.samples.size());
  REQUIRE(ref.size() == timeline.samples.size());
  // The top view maps W to the page by x ↦ X0 + scale·x, y ↦ Y0 − scale·y; the CoM path gives
  // X0, Y0 (its first sample) and the scale (its x extent), so every reference point is where
  // that map puts the sample's (ref_x, ref_y) — to the drawing's 0.01 px, and the scale's error
  // over the span (≤ 0.01 px / the CoM's x extent in px, times the reference's).
  const TimelineSample& first = timeline.samples.front();
  const TimelineSample& last = timeline.samples.back();
  const double dx = last.row.com_W.x() - first.row.com_W.x();
  REQUIRE(dx > 0.05);  // the body walks forward before the guard holds it
  const double scale = (com.back().first - com.front().first) / dx;
  const double x0 = com.front().first - scale * first.row.com_W.x(), y0 = com.front().second + scale * first.row.com_W.y();
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const Vec2& p = *timeline.samples[k].ref_W;
    CHECK(ref[k].first == Approx(x0 + scale * p.x()).margin(0.05));
    CHECK(ref[k].second == Approx(y0 - scale * p.y()).margin(0.05));
  }
  // A style of its own, and a legend row.
  CHECK_THAT(group(svg, "reference-path"), Catch::Contains("stroke=\"#e67e22\"") && Catch::Contains("stroke-dasharray"));
  CHECK_THAT(group(svg, "com-path"), Catch::Contains("stroke=\"#222\""));
  CHECK_THAT(group(svg, "legend"), Catch::Contains("reference path"));
}

TEST_CASE("run.svg of a Fig. 12 run has no reference path", "[report]") {
  RunResult r = test::run_motion(default_robot().model, MotionType::Crab, 0.3, GaitMode::Wave, 0.0, 2.0, 2.0);
  const nlohmann::json config{{"motion", {{"type", "crab"}, {"speed", 0.3}}}, {"gait", {{"mode", "wave"}}}};
  auto files = take_run_files("f", r, config);
  const std::string svg = run_drawings("f", {files[0].second, files[1].second, files[2].second}).at(0).second;
  CHECK(group(svg, "reference-path").empty());
  CHECK_THAT(group(svg, "legend"), !Catch::Contains("reference path"));
  CHECK(title(svg) == "Run succeeded — crab at 0.30 m/s, wave gait, 2.00 s");
}

TEST_CASE("run.svg's title says whether a commanded run reached the command's end, and why not", "[report][commanded]") {
  RunTexts texts = mission_texts();
  nlohmann::json summary = nlohmann::json::parse(texts.summary_json);
  REQUIRE(summary["success"] == true);
  // A guard that held the reference at 1.5 s of the run's 6 s (the summary's fields decide).
  summary["command"]["reached_end"] = false;
  summary["command"]["reference_clock_s"] = 1.5;
  texts.summary_json = summary.dump();
  const std::string rest = " — commanded segments, wave gait, 6.00 s";
  CHECK(title(run_svg(texts)) == "Run held (did not reach the command's end: the planner held its reference at 1.50 s)" + rest);
  // A reference clock that kept pace with the run: the run's duration ended it first.
  summary["command"]["reference_clock_s"] = 6.0;
  texts.summary_json = summary.dump();
  CHECK(title(run_svg(texts)) == "Run ended before the command's end" + rest);
  // The command's end reached: succeeded, as a Fig. 12 run that lasted its time.
  summary["command"]["reached_end"] = true;
  texts.summary_json = summary.dump();
  CHECK(title(run_svg(texts)) == "Run succeeded" + rest);
}

TEST_CASE("explain --run refuses a commanded run's folder, naming its motion type", "[report][commanded]") {
  const RunTexts texts = mission_texts();
  const std::string dir = (std::filesystem::temp_directory_path() / "crawlsim-test-explain-commanded").string();
  std::filesystem::create_directories(dir);
  write_files_atomic({{dir + "/timeline.csv", texts.timeline_csv},
                      {dir + "/events.jsonl", texts.events_jsonl},
                      {dir + "/summary.json", texts.summary_json}});
  CHECK_THROWS_AS(explain_input_from_run(dir, 1, std::nullopt), UsageError);
  CHECK_THROWS_WITH(explain_input_from_run(dir, 1, std::nullopt),
                    Catch::Contains(dir + " is a commanded run (segments); explain replays runs of Fig. 12's motions"));
  std::filesystem::remove_all(dir);
}
