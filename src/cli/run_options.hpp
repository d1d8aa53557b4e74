// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/motion/command_spec.hpp"
#include "crawlsim/motion/velocity_envelope.hpp"
#include "crawlsim/sim/simulator.hpp"

namespace crawlsim::cli {

/// The inputs of one run as `simulate` and `actuators` take them from the command line.
struct RunInputs {
  RobotConfig robot;
  MotionSpec motion;
  GaitParams gait;
  SimOptions options;
  /// --start K: the stance the robot's feet start from (robot.model carries it) and its draw.
  std::optional<StartStance> start;
  StartSpec start_spec;
  /// --terrain T.json (its document for summary.json; the terrain is options.terrain).
  nlohmann::json terrain_source;
  std::string terrain_file;
  /// --motion FILE of a commanded type (segments, path, a .csv stream): the run is paper
  /// Fig. 1's loop from rest (`motion` then holds only the run's duration).
  std::optional<CommandSpec> command;
  /// --envelope E.json (commanded motions): its document and file for summary.json; `command` is
  /// then the clamped command, and `clamps` counts its entries the envelope slowed.
  nlohmann::json envelope_source;
  std::string envelope_file;
  int clamps = 0;
  /// The direction of motion in B the start stance is laid out for [rad].
  double start_crab_angle = 0.0;
  /// --planner guard|none: commanded runs stop the body before a margin runs out (MotionGuard).
  bool guard = true;
  /// The `config` object of summary.json.
  nlohmann::json config() const;
};

/// Runs the inputs as `simulate` does: a Fig. 12 motion, or a commanded one through the moving
/// mass (its `command` block in the result).
RunResult run_inputs(const RunInputs& in);
/// "crab at 0.3 m/s" or "commanded segments (mission.json)", for messages.
std::string motion_label(const RunInputs& in);

/// --robot, --motion, --gait, --speed, --crab-angle, --radius, --direction, --duration, --sample-period,
/// --kernel, --start with --seed, --perturb, --start-margin, --terrain, --planner, --envelope.
void add_run_options(po::options_description& desc);
RunInputs read_run_inputs(const po::variables_map& vm, const std::string& command);

}  // namespace crawlsim::cli
