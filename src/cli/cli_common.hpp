// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "crawlsim/io/robot_config.hpp"

namespace crawlsim::cli {

/// Exit codes (docs/cli.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 3;

namespace po = boost::program_options;

/// Parses a subcommand's options; throws UsageError on unknown or bad options.
po::variables_map parse_options(const std::string& command, const po::options_description& desc,
                                const std::vector<std::string>& args,
                                const po::positional_options_description* positional = nullptr);
/// The subcommand's help: usage line, options and examples.
void print_help(const std::string& usage, const po::options_description& desc, const std::string& examples);
RobotConfig load_robot_option(const po::variables_map& vm);
double angle_option(const po::variables_map& vm, const std::string& name);
/// Sets `target` from option `name` when given; UsageError unless it is a positive finite number.
void positive_option(const po::variables_map& vm, const char* name, double& target);

int cmd_vmax(const std::vector<std::string>& args);
int cmd_simulate(const std::vector<std::string>& args);
int cmd_sweep(const std::vector<std::string>& args);
int cmd_merge(const std::vector<std::string>& args);
int cmd_reproduce(const std::vector<std::string>& args);
int cmd_report(const std::vector<std::string>& args);
int cmd_explain(const std::vector<std::string>& args);
int cmd_draw(const std::vector<std::string>& args);
int cmd_actuators(const std::vector<std::string>& args);

}  // namespace crawlsim::cli
