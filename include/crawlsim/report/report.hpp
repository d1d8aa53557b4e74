// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crawlsim {

/// One row of a sweep's max_velocity.csv.
struct MaxVelocityRow {
  std::string motion, gait, direction;
  double param = 0.0;  ///< crab angle [rad] or radius [m]
  double max_success = 0.0, max_contiguous = 0.0;
  std::string first_failure_reason;
  double vmax = 0.0;  ///< eq. (4) [m/s]; 0 where the theory does not apply (empty cell)
  std::optional<double> vmax_alpha;  ///< crab sweeps: V_max(α) when the theory applies
  /// Actuator peaks of the curve's fastest successful run (NaN when not computed): peak normal
  /// force [N], friction coefficient needed, peak |τ| hip yaw, hip pitch, knee [N·m], peak |q̇|
  /// [rad/s], peak |τ·q̇| [W].
  std::array<double, 7> actuators{};
  /// With starts: their number and, over starts, the highest successful speed's min, first
  /// quartile, median, third quartile and max [m/s]. max_success etc. are then start 0's.
  int starts = 1;
  std::optional<std::array<double, 5>> spread;
  std::optional<double> density;  ///< terrain sweeps: the forbidden-cell density of the row
  /// The curve drawn in the figures: the median over starts, or the one start's maximum.
  double curve_speed() const { return spread ? (*spread)[2] : max_success; }
};

/// One row of a sweep's success_rate.csv: the starts run and succeeded at one grid speed.
struct SuccessRateRow {
  std::string gait, direction;
  double param = 0.0, speed = 0.0;
  int starts = 0, successes = 0;
  std::optional<double> density;  ///< terrain sweeps
};
std::vector<SuccessRateRow> read_success_rate(const std::string& path);

/// Success rate over starts against speed at one crab angle [rad], one line per gait.
/// `duration` labels the runs' length ("25 s").
std::string success_rate_figure(const std::vector<SuccessRateRow>& rows, double crab_angle, const std::string& title,
                                const std::string& duration);

/// V_max(α) [m/s] sampled over crab angles [rad] (nullopt where the theory does not apply).
using VmaxCurve = std::vector<std::pair<double, std::optional<double>>>;

/// With `motion` (crab, turn, crab-turn), every row must be of that motion (ConfigError otherwise).
std::vector<MaxVelocityRow> read_max_velocity(const std::string& path, const std::string& motion = "");

/// Fig. 13a: maximum speed against crab angle, polar, both gaits, V_max circle, paper values.
/// With a non-empty `curve` the theory is drawn as V_max(α), else as eq. (4)'s circle.
std::string polar_speed_figure(const std::vector<MaxVelocityRow>& rows, double vmax, const VmaxCurve& curve = {});
/// Fig. 13b/c: maximum speed against turn radius, both gaits, the paper's finding marked.
std::string radius_speed_figure(const std::vector<MaxVelocityRow>& rows, const std::string& title, bool mark_paper_turns);

/// Terrain sweeps (docs/model.md, "Terrain"): against the forbidden-cell density, per gait, the
/// median (quartile band) of the highest successful speed and the fraction of samples (terrain
/// seeds × starts) that walk at the lowest grid speed.
std::string terrain_speed_figure(const std::vector<MaxVelocityRow>& rows, const std::vector<SuccessRateRow>& success,
                                 const std::string& duration);

/// @brief Renders DIR/report.md and DIR/report.html (HTML by cmark-gfm from the Markdown) with
/// DIR/robot.svg (top view of the robot the sweeps ran), DIR/fig13{a,b,c}.svg and, with starts,
/// DIR/success_forward.svg, from DIR/{crab,turn,crab-turn}/{max_velocity,success_rate}.csv,
/// sweep-spec.json, provenance.json and DIR/vmax.json; panels whose sweep is missing are left
/// out. Everything but the "Provenance" section is a function of the results.
/// Returns the path of report.html.
std::string write_report(const std::string& dir);

}  // namespace crawlsim
