// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/motion_profile.hpp"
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
  /// The `config` object of summary.json.
  nlohmann::json config() const;
};

/// --robot, --motion, --gait, --speed, --crab-angle, --radius, --direction, --duration, --sample-period,
/// --kernel, --start with --seed, --perturb, --start-margin, --terrain.
void add_run_options(po::options_description& desc);
RunInputs read_run_inputs(const po::variables_map& vm, const std::string& command);

}  // namespace crawlsim::cli
