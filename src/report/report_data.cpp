// SPDX-License-Identifier: MIT
#include "crawlsim/report/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/experiment/sweep.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/report/markdown_html.hpp"
#include "crawlsim/core/paper_reference.hpp"

namespace crawlsim {

namespace {

constexpr double kMaxReportVmax = kMaxRecordedVmax;
constexpr std::size_t kMaxCurvePoints = 3600;

}  // namespace

std::vector<SuccessRateRow> read_success_rate(const std::string& path) {
  const CsvTable csv = CsvTable::load(path);
  const bool crab = csv.has_column("crab_angle_rad");
  const std::size_t c_param = csv.column(crab ? "crab_angle_rad" : "radius_m"), c_gait = csv.column("gait"),
                    c_dir = csv.column("direction"), c_speed = csv.column("speed_mps"), c_n = csv.column("samples"),
                    c_ok = csv.column("successes"), c_rate = csv.column("success_rate");
  auto whole = [&](std::size_t r, std::size_t c, int lo, int hi) {
    const double v = csv.number(r, c);
    if (!(v >= lo && v <= hi) || v != std::floor(v)) csv.fail(r, c, "expected a whole number " + limits::range_text(lo, hi) + ", found " + csv.text(r, c));
    return static_cast<int>(v);
  };
  std::vector<SuccessRateRow> rows;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    SuccessRateRow r;
    r.gait = read_gait_cell(csv, i, c_gait);
    r.direction = csv.text(i, c_dir);
    r.param = csv.number_in(i, c_param, -limits::kMaxRadius, limits::kMaxRadius);
    r.speed = csv.number_in(i, c_speed, 0.0, limits::kMaxSpeed);
    r.starts = whole(i, c_n, 1, static_cast<int>(limits::kMaxGridRuns));
    r.successes = whole(i, c_ok, 0, r.starts);
    if (csv.has_column("terrain_density")) {
      r.density = csv.number_in(i, csv.column("terrain_density"), 0.0, limits::kMaxTerrainDensity);
    }
    if (std::abs(csv.number(i, c_rate) - static_cast<double>(r.successes) / r.starts) > kGridTolerance)
      csv.fail(i, c_rate, "must be successes / samples");
    rows.push_back(r);
  }
  return rows;
}

bool has_start_spread(const std::vector<MaxVelocityRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const MaxVelocityRow& r) { return r.spread && r.starts > 1; });
}

std::string first_spec_file(const std::string& dir) {
  for (const char* m : kReportSweeps)
    if (std::filesystem::exists(dir + "/" + m + "/sweep-spec.json")) return dir + "/" + m + "/sweep-spec.json";
  return "";
}

namespace {

void load_panels(ReportData& data) {
  namespace fs = std::filesystem;
  const std::string& dir = data.dir;
  for (const std::string m : {"crab", "turn", "crab-turn"})
    if (fs::exists(dir + "/" + m + "/max_velocity.csv")) data.panels[m] = read_max_velocity(dir + "/" + m + "/max_velocity.csv", m);
  if (!fs::exists(dir + "/terrain/max_velocity.csv")) return;
  const std::string path = dir + "/terrain/max_velocity.csv";
  data.terrain_rows = read_max_velocity(path, "crab");
  const auto& rows = data.terrain_rows;
  const bool forward = std::any_of(rows.begin(), rows.end(), [](const auto& r) { return std::abs(r.param) < kGridTolerance; });
  if (!rows.front().density)
    throw ConfigError(path, "", "a terrain/ folder holds a density sweep (sweep --terrain-density); this one has no terrain_density column");
  if (!forward) throw ConfigError(path, "", "a terrain/ folder holds a forward sweep (crab angle 0); this one has none");
  const std::string success = dir + "/terrain/success_rate.csv";
  if (!fs::exists(success)) throw ConfigError(success, "", "missing: the terrain figure needs it");
  data.terrain_success = read_success_rate(success);
}

VmaxCurve read_crab_angle_curve(const JsonNode& pts) {
  VmaxCurve curve;
  const std::size_t n = pts.array_size();
  if (n > kMaxCurvePoints) pts.fail("at most 3600 points");
  for (std::size_t k = 0; k < n; ++k) {
    const JsonNode p = pts.at(k);
    const JsonNode v = p.at("V");
    curve.emplace_back(p.number_in("crab_angle_deg", -360.0, 360.0) * kPi / 180.0,
                       v.raw().is_null() ? std::nullopt : std::optional<double>(v.as_number_in(0.0, kMaxReportVmax)));
  }
  return curve;
}

void load_vmax(ReportData& data) {
  const std::string path = data.dir + "/vmax.json";
  if (!std::filesystem::exists(path)) {
    for (const auto& [m, rows] : data.panels)
      if (!rows.empty()) data.vmax_geom = rows.front().vmax;
    if (data.panels.empty() && !data.terrain_rows.empty()) data.vmax_geom = data.terrain_rows.front().vmax;
    return;
  }
  const auto j = load_json_file(path);
  const JsonNode root(j, path, "");
  const JsonNode robot_v = root.at("robot").at("V");
  if (!robot_v.raw().is_null()) data.vmax_geom = robot_v.as_number_in(0.0, kMaxReportVmax);
  data.vmax_paper = root.at("paper_eq5").number_in("V", 0.0, kMaxReportVmax);
  data.periodic_top = root.number_in_or("periodic_top_speed", 0.0, 0.0, kMaxReportVmax);
  if (j.contains("robot_file")) {
    const std::string name = root.has("robot_name") ? root.string("robot_name") : std::string("robot");
    const std::string description = root.has("robot_description") ? root.string("robot_description") : std::string();
    data.robot_line = "Robot: " + md_code(name) + " from " + md_code(root.string("robot_file")) +
                      (description.empty() ? "" : " — " + md_text(description));
  }
  if (j.contains("crab_angle_curve")) data.curve = read_crab_angle_curve(root.at("crab_angle_curve"));
}

void load_robot_line(ReportData& data) {
  const std::string path = data.dir + "/crab/sweep.json";
  if (data.robot_line.empty() && std::filesystem::exists(path)) {
    const auto j = load_json_file(path);
    const JsonNode r = JsonNode(j, path, "").at("inputs").at("robot");
    const std::string description = r.has("description") ? r.string("description") : std::string();
    data.robot_line = "Robot: " + md_code(r.has("name") ? r.string("name") : std::string("robot")) +
                      (description.empty() ? "" : " — " + md_text(description));
  }
  if (!data.robot_line.empty() && data.robot_line.back() != '.') data.robot_line += ".";
}

}  // namespace

ReportData load_report_data(const std::string& dir) {
  namespace fs = std::filesystem;
  if (std::error_code ec; !fs::is_directory(dir, ec)) throw UsageError(dir + ": no such folder (expected the folder of a reproduction or sweeps)");
  ReportData data;
  data.dir = dir;
  load_panels(data);
  if (data.panels.empty() && data.terrain_rows.empty())
    throw UsageError(dir + " holds no sweep results ({crab,turn,crab-turn,terrain}/max_velocity.csv)");
  data.vmax_paper = (paper::kLStep - paper::kA) / (3 * paper::kTStep);
  load_vmax(data);
  load_robot_line(data);
  data.duration = "the sweep's duration";
  if (const std::string f = first_spec_file(dir); !f.empty())
    data.duration = format_double(SweepSpec::from_json(load_json_file(f), f).duration, "%g") + " s";
  if (data.panels.count("turn") && fs::exists(dir + "/turn/success_rate.csv")) data.turn_success = read_success_rate(dir + "/turn/success_rate.csv");
  data.crab_success_read = data.panels.count("crab") && fs::exists(dir + "/crab/success_rate.csv");
  if (data.crab_success_read) data.crab_success = read_success_rate(dir + "/crab/success_rate.csv");
  return data;
}

}  // namespace crawlsim
