// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crawlsim {

/// @brief One row of a sweep's max_velocity.csv.
struct MaxVelocityRow {
  std::string motion, gait, direction;
  double param = 0.0;  ///< crab angle [rad] or radius [m]
  double max_success = 0.0, max_contiguous = 0.0;
  std::string first_failure_reason;
  double vmax = 0.0;  ///< eq. (4) [m/s]; 0 where the theory does not apply (empty cell)
  std::optional<double> vmax_alpha;  ///< crab sweeps: V_max(α) when the theory applies
  /// Actuator peaks of the curve's fastest successful run (NaN when not computed): peak normal
  /// force [N], friction coefficient needed, peak |τ| per joint of `torque_joints` [N·m], peak
  /// |q̇| [rad/s], peak |τ·q̇| [W].
  std::vector<double> actuators;
  /// The joints of the file's peak_torque_<joint>_Nm columns, in their order.
  std::vector<std::string> torque_joints;
  /// With starts: their number and, over starts, the highest successful speed's min, first
  /// quartile, median, third quartile and max [m/s]. max_success etc. are then start 0's.
  int starts = 1;
  std::optional<std::array<double, 5>> spread;
  std::optional<double> density;  ///< terrain sweeps: the forbidden-cell density of the row
  /// The curve drawn in the figures: the median over starts, or the one start's maximum.
  double curve_speed() const { return spread ? (*spread)[2] : max_success; }
};

/// @brief One row of a sweep's success_rate.csv: the starts run and succeeded at one grid speed.
struct SuccessRateRow {
  std::string gait, direction;
  double param = 0.0, speed = 0.0;
  int starts = 0, successes = 0;
  std::optional<double> density;  ///< terrain sweeps
};

/// V_max(α) [m/s] sampled over crab angles [rad] (nullopt where the theory does not apply).
using VmaxCurve = std::vector<std::pair<double, std::optional<double>>>;

std::vector<SuccessRateRow> read_success_rate(const std::string& path);
/// With `motion` (crab, turn, crab-turn), every row must be of that motion (ConfigError otherwise).
std::vector<MaxVelocityRow> read_max_velocity(const std::string& path, const std::string& motion = "");

/// Whether some row carries a spread over more than one start (the figures then draw bands).
bool has_start_spread(const std::vector<MaxVelocityRow>& rows);

/// The sub-folders of a report folder that may hold a sweep, in the order the report reads them.
inline constexpr std::array<const char*, 4> kReportSweeps{"crab", "turn", "crab-turn", "terrain"};
/// The first sweep of DIR (crab, turn, crab-turn, terrain): its spec file, or "" when none has one.
std::string first_spec_file(const std::string& dir);

/// @brief Everything a report is computed from, read from a report folder: the sweeps'
/// max_velocity.csv and success_rate.csv, vmax.json (or the sweeps' own V_max) and the robot.
struct ReportData {
  std::string dir;
  std::map<std::string, std::vector<MaxVelocityRow>> panels;  ///< crab, turn, crab-turn
  std::vector<SuccessRateRow> crab_success, turn_success;     ///< empty when the file is missing
  bool crab_success_read = false;                             ///< crab/success_rate.csv exists
  std::vector<MaxVelocityRow> terrain_rows;                   ///< terrain/ (a density sweep)
  std::vector<SuccessRateRow> terrain_success;
  double vmax_geom = 0.0;     ///< eqs. (2)+(4) from the robot [m/s]; 0 where it does not apply
  double vmax_paper = 0.0;    ///< eq. (5) [m/s]
  double periodic_top = 0.0;  ///< the periodic gait's β = 3/4 top speed [m/s]; 0 when unknown
  std::string robot_line;     ///< "Robot: …" (Markdown), or "" when nothing names the robot
  VmaxCurve curve;            ///< V_max(α) from vmax.json; empty without one
  std::string duration;       ///< the runs' length as text ("25 s")
};

/// Reads DIR (UsageError when it is no folder or holds no sweep; ConfigError naming the file
/// for a malformed one).
ReportData load_report_data(const std::string& dir);

}  // namespace crawlsim
