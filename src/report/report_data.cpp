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

constexpr double kMaxReportVmax = 1e6;
constexpr double kMaxActuatorValue = 1e12;
constexpr std::size_t kMaxCurvePoints = 3600;

constexpr const char* kTorquePrefix = "peak_torque_";
constexpr const char* kTorqueSuffix = "_Nm";

/// The joints of the peak_torque_<joint>_Nm columns, in their order.
std::vector<std::string> torque_joints(const CsvTable& csv) {
  const std::string prefix(kTorquePrefix), suffix(kTorqueSuffix);
  std::vector<std::string> joints;
  for (const std::string& c : csv.header())
    if (c.size() > prefix.size() + suffix.size() && c.compare(0, prefix.size(), prefix) == 0 &&
        c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0)
      joints.push_back(c.substr(prefix.size(), c.size() - prefix.size() - suffix.size()));
  return joints;
}

/// The actuator columns of max_velocity.csv: force, friction, a torque per joint, speed, power.
std::vector<std::string> actuator_columns(const std::vector<std::string>& joints) {
  std::vector<std::string> columns{"peak_normal_force_N", "max_friction_coefficient"};
  for (const std::string& j : joints) columns.push_back(kTorquePrefix + j + kTorqueSuffix);
  columns.insert(columns.end(), {"peak_joint_speed_rad_s", "peak_power_W"});
  return columns;
}

std::string gait_cell(const CsvTable& csv, std::size_t row, std::size_t col) {
  const std::string& g = csv.text(row, col);
  if (!parse_gait_mode(g)) csv.fail(row, col, "expected wave, random or periodic, found \"" + g + "\"");
  return g;
}

}  // namespace

std::vector<MaxVelocityRow> read_max_velocity(const std::string& path, const std::string& motion) {
  const CsvTable csv = CsvTable::load(path);
  const bool crab = csv.has_column("crab_angle_rad");
  const std::size_t c_param = csv.column(crab ? "crab_angle_rad" : "radius_m");
  const std::size_t c_gait = csv.column("gait"), c_dir = csv.column("direction"), c_max = csv.column("max_success_speed_mps"),
                    c_cont = csv.column("max_contiguous_speed_mps"), c_reason = csv.column("first_failure_reason"),
                    c_motion = csv.column("motion"), c_vmax = csv.column("vmax_eq4_mps");
  std::optional<std::size_t> c_alpha;
  if (csv.has_column("vmax_alpha_mps")) c_alpha = csv.column("vmax_alpha_mps");
  const std::vector<std::string> joints = torque_joints(csv);
  const std::vector<std::string> act_columns = actuator_columns(joints);
  std::vector<std::optional<std::size_t>> c_act(act_columns.size());
  for (std::size_t k = 0; k < act_columns.size(); ++k)
    if (csv.has_column(act_columns[k])) c_act[k] = csv.column(act_columns[k]);
  constexpr std::array<const char*, 5> kSpread{"max_success_speed_min_mps", "max_success_speed_q1_mps",
                                                "max_success_speed_median_mps", "max_success_speed_q3_mps",
                                                "max_success_speed_max_mps"};
  const bool spread = csv.has_column("samples");
  const bool has_density = csv.has_column("terrain_density");
  const std::size_t c_density = has_density ? csv.column("terrain_density") : 0;
  std::array<std::size_t, 5> c_spread{};
  std::size_t c_starts = 0;
  if (spread) {
    c_starts = csv.column("samples");
    for (std::size_t k = 0; k < 5; ++k) c_spread[k] = csv.column(kSpread[k]);
  }
  if (csv.rows() == 0) throw ConfigError(path, "", "no rows after the header (an unfinished or truncated sweep?)");
  std::vector<MaxVelocityRow> rows;
  std::map<std::tuple<std::string, double, std::string, double>, std::size_t> seen;  // density -1: none
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    MaxVelocityRow r;
    r.motion = csv.text(i, c_motion);
    if (!motion.empty() && r.motion != motion)
      csv.fail(i, c_motion, "expected motion " + motion + " (the folder's name), found \"" + r.motion + "\"");
    r.gait = gait_cell(csv, i, c_gait);
    r.direction = csv.text(i, c_dir);
    if (!motion.empty() && (motion == "crab") != crab)
      csv.fail(i, c_param, std::string("a ") + motion + " sweep has column " + (motion == "crab" ? "crab_angle_rad" : "radius_m"));
    r.param = crab ? csv.number_in(i, c_param, -limits::kMaxAngle, limits::kMaxAngle)
                   : csv.number_in(i, c_param, limits::kMinRadius, limits::kMaxRadius);
    r.max_success = csv.number_in(i, c_max, 0.0, limits::kMaxSpeed);
    r.max_contiguous = csv.number_in(i, c_cont, 0.0, limits::kMaxSpeed);
    if (r.max_contiguous > r.max_success) csv.fail(i, c_cont, "exceeds max_success_speed_mps (" + csv.text(i, c_max) + ")");
    r.first_failure_reason = csv.text(i, c_reason);
    r.vmax = csv.number_in_or_empty(i, c_vmax, 0.0, kMaxReportVmax).value_or(0.0);
    if (c_alpha)
      r.vmax_alpha = csv.number_in_or_empty(i, *c_alpha, 0.0, kMaxReportVmax);
    r.torque_joints = joints;
    for (const auto& c : c_act)
      r.actuators.push_back(c ? csv.number_in_or_empty(i, *c, 0.0, kMaxActuatorValue).value_or(std::nan("")) : std::nan(""));
    if (has_density) r.density = csv.number_in(i, c_density, 0.0, limits::kMaxTerrainDensity);
    if (spread) {
      const double n = csv.number_in(i, c_starts, 1, static_cast<int>(limits::kMaxGridRuns));
      if (n != std::floor(n)) csv.fail(i, c_starts, "expected a whole number of samples");
      r.starts = static_cast<int>(n);
      std::array<double, 5> q{};
      for (std::size_t k = 0; k < 5; ++k) {
        q[k] = csv.number_in(i, c_spread[k], 0.0, limits::kMaxSpeed);
        if (k > 0 && q[k] < q[k - 1]) csv.fail(i, c_spread[k], "quantiles must not decrease (min <= q1 <= median <= q3 <= max)");
      }
      r.spread = q;
    }
    const auto key = std::make_tuple(r.gait, r.param, r.direction, r.density.value_or(-1.0));
    if (const auto [it, fresh] = seen.emplace(key, i); !fresh)
      csv.fail(i, c_param, "repeats the row of line " + std::to_string(it->second + 2) + " (same gait, " +
                               (crab ? "crab angle" : "radius") + ", direction" + (has_density ? ", density" : "") + ")");
    rows.push_back(r);
  }
  return rows;
}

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
    r.gait = gait_cell(csv, i, c_gait);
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
