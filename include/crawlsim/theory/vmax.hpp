// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/paper_reference.hpp"

namespace crawlsim {

struct RobotModel;

/// @brief Inputs of the paper's Sec. 4 speed theory, with where each came from.
struct VmaxInputs {
  double l_step = paper::kLStep;  ///< stroke: reachable area's extent along the motion [m]
  double t_step = paper::kTStep;  ///< time of one step of length l_step [s]
  std::optional<double> a;  ///< CoM travel while two legs move [m] (eq. 4), given
  std::optional<double> d;  ///< rear leg's foremost to front leg's rearmost position [m]
  std::string source = "paper eq. (5)";
  std::string t_step_source = "paper";
};

/// One equation's value, labelled as in the paper.
struct VmaxEquation {
  std::string label;    ///< "(1)", "(3)", "(4)", "(2)+(4)"
  std::string formula;  ///< e.g. "V = (l_step - a) / (3 t_step)"
  double value;         ///< [m/s]
  std::string note;
};

/// @brief The theoretical maximum crawl velocity of paper Sec. 4, eqs. (1)–(5).
/// With a given: eq. (4) directly. With d given (geometry): eqs. (2) and (4) together give
/// V = (l_step + d) / (7 t_step), and a = (l − d)/2 with l = l_step + t_step·V.
struct VmaxResult {
  VmaxInputs inputs;
  std::vector<VmaxEquation> equations;
  double vmax = 0.0;      ///< the bound for the inputs' case (eq. 4)
  double a_used = 0.0;    ///< a [m], given or solved
  double l_actual = 0.0;  ///< l = l_step + t_step·V [m] (eq. 2)
  /// Non-empty when the inputs break the theory's assumptions (a < 0, i.e. d > l; or a ≥ l_step):
  /// then `vmax` is not a bound and is not printed.
  std::string violation;
};

VmaxResult compute_vmax(const VmaxInputs& in);
/// Inputs derived from a robot: l_step = stroke along x, d = gap, t_step from the transfer
/// profile over l_step (or the robot's `theory_t_step`).
VmaxInputs vmax_inputs_from_robot(const RobotModel& robot, const std::string& robot_file);

std::string format_vmax_text(const VmaxResult& r);
nlohmann::json vmax_to_json(const VmaxResult& r);

}  // namespace crawlsim
