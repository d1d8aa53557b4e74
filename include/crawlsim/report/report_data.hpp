// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crawlsim/experiment/max_velocity_record.hpp"

namespace crawlsim {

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
// max_velocity.csv is read by read_max_velocity of experiment/max_velocity_record.hpp.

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
