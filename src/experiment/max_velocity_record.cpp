// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/max_velocity_record.hpp"

#include <cmath>
#include <map>
#include <tuple>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"

namespace crawlsim {

namespace {

constexpr double kMaxRatio = 1e12;

constexpr const char* kTorquePrefix = "peak_torque_";
constexpr const char* kTorqueSuffix = "_Nm";
constexpr std::array<const char*, 5> kSpreadColumns{"max_success_speed_min_mps", "max_success_speed_q1_mps",
                                                    "max_success_speed_median_mps", "max_success_speed_q3_mps",
                                                    "max_success_speed_max_mps"};

std::string fmt(double v) { return format_double(v, "%.10g"); }
std::string cell(const std::optional<double>& v) { return v ? fmt(*v) : std::string(); }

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

/// The actuator columns: force, friction, a torque per joint, speed, power.
std::vector<std::string> actuator_columns(const std::vector<std::string>& joints) {
  std::vector<std::string> columns{"peak_normal_force_N", "max_friction_coefficient"};
  for (const std::string& j : joints) columns.push_back(kTorquePrefix + j + kTorqueSuffix);
  columns.insert(columns.end(), {"peak_joint_speed_rad_s", "peak_power_W"});
  return columns;
}

}  // namespace

std::string sweep_cell_header(bool crab, bool density) {
  return "motion,gait," + std::string(crab ? "crab_angle_rad,crab_angle_deg" : "radius_m") + ",direction" +
         (density ? ",terrain_density" : "");
}

void append_sweep_cell(std::string& out, const SweepCell& c, bool crab, bool density) {
  out += csv_quoted(c.motion) + "," + csv_quoted(c.gait) + "," + fmt(c.param) +
         (crab ? "," + fmt(c.crab_angle_deg) : std::string()) + "," + csv_quoted(c.direction) +
         (density ? "," + fmt(c.density.value()) : std::string());
}

std::string read_gait_cell(const CsvTable& csv, std::size_t row, std::size_t col) {
  const std::string g = csv.text(row, col);
  if (!parse_gait_mode(g)) csv.fail(row, col, "expected wave, random or periodic, found \"" + g + "\"");
  return g;
}

std::string max_velocity_text(const MaxVelocityTable& table) {
  std::string out = sweep_cell_header(table.crab, table.density) +
                    ",max_success_speed_mps,max_contiguous_speed_mps,first_failure_speed_mps,first_failure_reason,"
                    "ratio_to_vmax,vmax_eq4_mps" + std::string(table.vmax_alpha ? ",vmax_alpha_mps" : "");
  const std::vector<std::string> actuators = actuator_columns(table.torque_joints);
  for (const std::string& c : actuators) out += "," + c;
  if (table.spread) {
    out += ",samples";
    for (const char* c : kSpreadColumns) out += std::string(",") + c;
  }
  out += "\n";
  for (const MaxVelocityRow& r : table.rows) {
    append_sweep_cell(out, r, table.crab, table.density);
    out += "," + fmt(r.max_success) + "," + fmt(r.max_contiguous) + "," + cell(r.first_failure_speed) + "," +
           csv_quoted(r.first_failure_reason) + "," + cell(r.ratio_to_vmax) + "," + (r.vmax != 0.0 ? fmt(r.vmax) : std::string());
    if (table.vmax_alpha) out += "," + cell(r.vmax_alpha);
    for (std::size_t k = 0; k < actuators.size(); ++k)
      out += "," + (k < r.actuators.size() && !std::isnan(r.actuators[k]) ? fmt(r.actuators[k]) : std::string());
    if (table.spread) {
      out += "," + std::to_string(r.starts);
      for (double q : r.spread.value()) out += "," + fmt(q);
    }
    out += "\n";
  }
  return out;
}

namespace {

/// The columns of a max_velocity.csv, looked up in this order (so that of several missing
/// columns the message names the one earlier readers named).
struct Columns {
  std::size_t param = 0, gait = 0, direction = 0, max = 0, contiguous = 0, reason = 0, motion = 0, vmax = 0;
  std::optional<std::size_t> alpha, density;
  std::vector<std::optional<std::size_t>> actuators;
  std::size_t starts = 0;
  std::array<std::size_t, kSpreadColumns.size()> spread{};
  std::size_t deg = 0, first_failure = 0, ratio = 0;
};

std::optional<std::size_t> find(const CsvTable& csv, const char* name) {
  if (!csv.has_column(name)) return std::nullopt;
  return csv.column(name);
}

Columns columns_of(const CsvTable& csv, MaxVelocityTable& table) {
  Columns c;
  table.crab = csv.has_column("crab_angle_rad");
  c.param = csv.column(table.crab ? "crab_angle_rad" : "radius_m");
  c.gait = csv.column("gait");
  c.direction = csv.column("direction");
  c.max = csv.column("max_success_speed_mps");
  c.contiguous = csv.column("max_contiguous_speed_mps");
  c.reason = csv.column("first_failure_reason");
  c.motion = csv.column("motion");
  c.vmax = csv.column("vmax_eq4_mps");
  c.alpha = find(csv, "vmax_alpha_mps");
  table.vmax_alpha = c.alpha.has_value();
  table.torque_joints = torque_joints(csv);
  for (const std::string& name : actuator_columns(table.torque_joints)) c.actuators.push_back(find(csv, name.c_str()));
  table.spread = csv.has_column("samples");
  c.density = find(csv, "terrain_density");
  table.density = c.density.has_value();
  if (table.spread) {
    c.starts = csv.column("samples");
    for (std::size_t k = 0; k < kSpreadColumns.size(); ++k) c.spread[k] = csv.column(kSpreadColumns[k]);
  }
  if (table.crab) c.deg = csv.column("crab_angle_deg");
  c.first_failure = csv.column("first_failure_speed_mps");
  c.ratio = csv.column("ratio_to_vmax");
  return c;
}

MaxVelocityRow row_of(const CsvTable& csv, const Columns& c, std::size_t i, const MaxVelocityTable& table, const std::string& motion) {
  MaxVelocityRow r;
  r.motion = csv.text(i, c.motion);
  if (!motion.empty() && r.motion != motion)
    csv.fail(i, c.motion, "expected motion " + motion + " (the folder's name), found \"" + r.motion + "\"");
  r.gait = read_gait_cell(csv, i, c.gait);
  r.direction = csv.text(i, c.direction);
  if (!motion.empty() && (motion == "crab") != table.crab)
    csv.fail(i, c.param, std::string("a ") + motion + " sweep has column " + (motion == "crab" ? "crab_angle_rad" : "radius_m"));
  r.param = table.crab ? csv.number_in(i, c.param, -limits::kMaxAngle, limits::kMaxAngle)
                       : csv.number_in(i, c.param, limits::kMinRadius, limits::kMaxRadius);
  r.max_success = csv.number_in(i, c.max, 0.0, limits::kMaxSpeed);
  r.max_contiguous = csv.number_in(i, c.contiguous, 0.0, limits::kMaxSpeed);
  if (r.max_contiguous > r.max_success) csv.fail(i, c.contiguous, "exceeds max_success_speed_mps (" + csv.text(i, c.max) + ")");
  r.first_failure_reason = csv.text(i, c.reason);
  r.vmax = csv.number_in_or_empty(i, c.vmax, 0.0, kMaxRecordedVmax).value_or(0.0);
  if (c.alpha) r.vmax_alpha = csv.number_in_or_empty(i, *c.alpha, 0.0, kMaxRecordedVmax);
  r.torque_joints = table.torque_joints;
  for (const std::optional<std::size_t>& a : c.actuators)
    r.actuators.push_back(a ? csv.number_in_or_empty(i, *a, 0.0, kMaxRecordedActuatorValue).value_or(kNoActuatorValue)
                            : kNoActuatorValue);
  if (c.density) r.density = csv.number_in(i, *c.density, 0.0, limits::kMaxTerrainDensity);
  if (table.spread) {
    const double n = csv.number_in(i, c.starts, 1, static_cast<int>(limits::kMaxGridRuns));
    if (n != std::floor(n)) csv.fail(i, c.starts, "expected a whole number of samples");
    r.starts = static_cast<int>(n);
    std::array<double, 5> q{};
    for (std::size_t k = 0; k < 5; ++k) {
      q[k] = csv.number_in(i, c.spread[k], 0.0, limits::kMaxSpeed);
      if (k > 0 && q[k] < q[k - 1]) csv.fail(i, c.spread[k], "quantiles must not decrease (min <= q1 <= median <= q3 <= max)");
    }
    r.spread = q;
  }
  if (table.crab) r.crab_angle_deg = csv.number_in(i, c.deg, -360.0, 360.0);
  r.first_failure_speed = csv.number_in_or_empty(i, c.first_failure, 0.0, limits::kMaxSpeed);
  r.ratio_to_vmax = csv.number_in_or_empty(i, c.ratio, 0.0, kMaxRatio);
  return r;
}

}  // namespace

MaxVelocityTable parse_max_velocity(const std::string& text, const std::string& file, const std::string& motion) {
  const CsvTable csv = CsvTable::parse(text, file);
  MaxVelocityTable table;
  const Columns c = columns_of(csv, table);
  if (csv.rows() == 0) throw ConfigError(file, "", "no rows after the header (an unfinished or truncated sweep?)");
  std::map<std::tuple<std::string, double, std::string, double>, std::size_t> seen;  // density -1: none
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    MaxVelocityRow r = row_of(csv, c, i, table, motion);
    const auto key = std::make_tuple(r.gait, r.param, r.direction, r.density.value_or(-1.0));
    if (const auto [it, fresh] = seen.emplace(key, i); !fresh)
      csv.fail(i, c.param, "repeats the row of line " + std::to_string(it->second + 2) + " (same gait, " +
                               (table.crab ? "crab angle" : "radius") + ", direction" + (table.density ? ", density" : "") + ")");
    table.rows.push_back(std::move(r));
  }
  return table;
}

std::vector<MaxVelocityRow> read_max_velocity(const std::string& path, const std::string& motion) {
  return parse_max_velocity(read_input_file(path), path, motion).rows;
}

}  // namespace crawlsim
