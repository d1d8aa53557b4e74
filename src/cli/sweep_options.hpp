// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "cli_common.hpp"
#include "crawlsim/experiment/sweep_runner.hpp"

namespace crawlsim::cli {

inline constexpr const char* kDefaultAngles = "0:345deg:15deg";
inline constexpr const char* kDefaultRadii = "0.25:4:0.25";
inline constexpr const char* kDefaultSpeeds = "0.05:1.1:0.05";

/// The grid options of sweep and reproduce (they describe the sweep; --resume may not change them).
inline constexpr const char* kGridOptions[] = {"robot", "gait",   "speeds",  "duration",     "angles",
                                               "radii", "direction", "starts", "seed", "perturb", "start-margin",
                                               "terrain", "terrain-density", "terrain-seeds", "terrain-seed", "terrain-cell",
                                               "terrain-clearance"};

/// "crawlsim COMMAND ARGS..." (provenance).
std::string joined(const std::string& command, const std::vector<std::string>& args);
/// The options shared by sweep and reproduce (--terrain only when `terrain_file`).
void add_grid_options(po::options_description& desc, bool terrain_file);
/// The sweep the grid options describe for one motion and parameter grid, checked (UsageError),
/// its starts drawn once (progress on stderr unless --quiet) so that a bad one is refused first.
SweepSpec make_spec(MotionType motion, const po::variables_map& vm, const RobotConfig& robot, const std::string& params,
                    const std::string& direction);
/// How to execute a sweep: --jobs, progress, --kernel, labels.
SweepOptions make_options(const po::variables_map& vm, const std::string& out, const std::string& label,
                          const std::string& command_line);
/// --motion crab|turn|crab-turn (UsageError otherwise).
MotionType motion_option(const std::string& m);
/// Whether any grid option was given.
bool any_grid_option(const po::variables_map& vm);
/// Whether `key` is a grid option.
bool is_grid_option(const std::string& key);

}  // namespace crawlsim::cli
