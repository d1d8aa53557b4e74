// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The record of a sweep's max_velocity.csv (docs/outputs.md): one MaxVelocityRow per
/// sweep cell, its writer (max_velocity_text; the sweep computes the rows, sweep_tables.hpp)
/// and its reader (parse_max_velocity, read_max_velocity; the report reads the rows back).

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace crawlsim {

class CsvTable;

/// @brief The cells that name a sweep cell, first in max_velocity.csv and success_rate.csv.
struct SweepCell {
  std::string motion, gait, direction;
  double param = 0.0;           ///< crab angle [rad] or radius [m]
  double crab_angle_deg = 0.0;  ///< crab sweeps: the crab angle in degrees (param·180/π)
  std::optional<double> density;  ///< terrain sweeps: the forbidden-cell density of the row
};

/// The header of a sweep cell's columns: motion, gait, crab_angle_rad and crab_angle_deg (`crab`)
/// or radius_m, direction, then terrain_density (`density`); no leading or trailing comma.
std::string sweep_cell_header(bool crab, bool density);
/// Appends a sweep cell's cells ("%.10g" numbers) under sweep_cell_header(crab, density), no
/// leading or trailing comma.
void append_sweep_cell(std::string& out, const SweepCell& cell, bool crab, bool density);
/// The gait of a sweep cell (wave, random or periodic; ConfigError naming the cell otherwise).
std::string read_gait_cell(const CsvTable& csv, std::size_t row, std::size_t col);

inline constexpr double kNoActuatorValue = std::numeric_limits<double>::quiet_NaN();

/// @brief One row of max_velocity.csv: per gait and parameter, the highest successful speed,
/// the highest speed below which every grid speed succeeds, the first failure and the ratio to
/// V_max, then the actuator peaks of the fastest successful run and, with starts, the spread of
/// the highest successful speed over starts.
struct MaxVelocityRow : SweepCell {
  double max_success = 0.0, max_contiguous = 0.0;  ///< [m/s]
  std::optional<double> first_failure_speed;       ///< [m/s]; none when no grid speed failed
  std::string first_failure_reason;
  std::optional<double> ratio_to_vmax;  ///< max_success over V_max(α) (crab sweeps) or eq. (4)'s V_max
  double vmax = 0.0;  ///< eq. (4) [m/s]; 0 where the theory does not apply (an empty cell)
  std::optional<double> vmax_alpha;  ///< crab sweeps: V_max(α) when the theory applies
  /// Actuator peaks of the curve's fastest successful run (NaN, an empty cell, when not
  /// computed): peak normal force [N], friction coefficient needed, peak |τ| per joint of
  /// `torque_joints` [N·m], peak |q̇| [rad/s], peak |τ·q̇| [W] (4 + torque_joints.size() values).
  std::vector<double> actuators;
  /// The joints of the file's peak_torque_<joint>_Nm columns, in their order.
  std::vector<std::string> torque_joints;
  /// With starts: their number and, over starts, the highest successful speed's min, first
  /// quartile, median, third quartile and max [m/s]. max_success etc. are then start 0's.
  int starts = 1;
  std::optional<std::array<double, 5>> spread;
  /// The curve drawn in the figures: the median over starts, or the one start's maximum.
  double curve_speed() const { return spread ? (*spread)[2] : max_success; }
};

/// @brief max_velocity.csv: which optional columns it has, and its rows.
struct MaxVelocityTable {
  bool crab = true;         ///< crab_angle_rad and crab_angle_deg, else radius_m
  bool density = false;     ///< terrain_density (terrain sweeps)
  bool vmax_alpha = false;  ///< vmax_alpha_mps (crab sweeps)
  bool spread = false;      ///< samples and the five quantiles over starts
  std::vector<std::string> torque_joints;  ///< a peak_torque_<joint>_Nm column per name, in this order
  std::vector<MaxVelocityRow> rows;
};

/// max_velocity.csv's text. Numbers print "%.10g": a row read back is the row written,
/// rounded so; a text read and written again is the same text. A row's actuator values past
/// its `actuators` are empty cells.
std::string max_velocity_text(const MaxVelocityTable& table);
/// max_velocity.csv's text (`file` names it in messages). With `motion` (crab, turn,
/// crab-turn), every row must be of that motion. ConfigError naming `file:line` and the column
/// for a malformed cell, and for a file with no rows.
MaxVelocityTable parse_max_velocity(const std::string& text, const std::string& file, const std::string& motion = "");
/// The rows of the max_velocity.csv at `path` (parse_max_velocity).
std::vector<MaxVelocityRow> read_max_velocity(const std::string& path, const std::string& motion = "");

/// The largest V_max [m/s] and actuator peak (|value| [N], [N·m], [rad/s], [W]) read back.
inline constexpr double kMaxRecordedVmax = 1e6;
inline constexpr double kMaxRecordedActuatorValue = 1e12;

}  // namespace crawlsim
