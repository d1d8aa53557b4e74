// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/io/robot_config.hpp"

namespace crawlsim {

struct DecisionTrace;

/// @brief `explain --run DIR --time T`: the instant asked for and the run's end [s]. Past the end
/// the run's last decision is explained, and explain says so (stderr, explain.json).
struct ExplainTimeRequest {
  double t = 0.0;
  double run_end = 0.0;  ///< summary.json's end_time (the failure time of a failed run)
  bool past_end() const { return t > run_end + kEventTimeSlack; }
};

/// @brief A state for one S1 decision: robot, motion, gait, time [s], the leg LT and the feet.
struct ExplainInput {
  RobotConfig robot;
  MotionSpec motion;
  GaitParams gait;
  double t = 0.0;
  LegId lt = LegId::LF;
  PerLeg<Vec2> feet_W;
  std::string source;  ///< where the state came from (for the figure's caption)
  /// The areas are always traced with the exact kernel; with `filtered` the decision is also
  /// taken untraced by the filtered kernel and must agree (an internal error otherwise).
  KernelKind kernel = KernelKind::Filtered;
  /// Forbidden ground (from the run's summary.json, or --terrain with --state); may be null.
  std::shared_ptr<const Terrain> terrain;
  std::optional<ExplainTimeRequest> time_request;  ///< with --run DIR --time T
};

/// @brief The decision and every area behind it, computed by GaitGenerator::calculate itself.
struct ExplainOutput {
  FootholdDecision decision;
  std::shared_ptr<DecisionTrace> trace;
};

ExplainOutput explain_decision(const ExplainInput& in);
/// The paper's Figs. 5, 7, 8 for one decision: reach areas, feet, support pattern, CoM path, KM
/// lines, areas O, D, A, B, C, their combination, the NLTs tried and the chosen foothold.
std::string explain_svg(const ExplainInput& in, const ExplainOutput& out);
/// Every area's vertices as exact rationals (strings) and doubles, and the decision.
nlohmann::json explain_json(const ExplainInput& in, const ExplainOutput& out);

/// With a --time past the run's end: the note saying that the run's last decision is explained
/// instead (explain prints it on stderr and writes it to explain.json); "" otherwise.
std::string explain_time_note(const ExplainInput& in);

/// A state file: {"t": s, "lt": "LF", "feet": {"LF": [x, y], ...}} (robot, motion, gait given apart).
ExplainInput explain_input_from_state(const std::string& path, const RobotConfig& robot, const MotionSpec& motion,
                                      const GaitParams& gait);
/// The N-th (1-based) S1 decision of a `simulate` folder, or the last one at or before `time`.
/// UsageError for a commanded run's folder (summary.json, read once, says so): explain replays
/// Fig. 12's motions only.
ExplainInput explain_input_from_run(const std::string& dir, std::optional<int> decision, std::optional<double> time);

}  // namespace crawlsim
