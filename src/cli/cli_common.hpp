// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim::cli {

/// Exit codes (defined once in core/errors.hpp, docs/outputs.md).
inline constexpr int kExitOk = exit_code::kOk;
inline constexpr int kExitFailed = exit_code::kFailed;
inline constexpr int kExitBadInput = exit_code::kBadInput;
/// The exit-code line every help text ends with.
inline constexpr const char* kExitCodesHelp =
    "exit codes: 0 ok, 1 simulation failed / nothing found / a sweep worker killed from outside, 2 bad usage or input\n"
    "            (file, place and problem named; nothing written), 3 internal error (a bug: please report it)\n";

namespace po = boost::program_options;

/// The command-line style of every parser: Boost's default without guessing abbreviations.
int parser_style();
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
/// Sets `target` from option `name` when given; UsageError unless it is in [lo, hi] (io/limits.hpp).
void bounded_option(const po::variables_map& vm, const char* name, double lo, double hi, double& target);
/// True when the user gave option `name` (not just its default).
bool given(const po::variables_map& vm, const char* name);
/// UsageError when both options are given.
void exclusive(const po::variables_map& vm, const char* a, const char* b);
/// --motion NAME or file: a motion name, else an existing file (a mistyped name lists the names).
/// True when `text` names a file rather than a motion or gait name (it exists, or has a / or .).
bool looks_like_file(const std::string& text);
MotionSpec motion_name_or_file(const std::string& text);
/// --gait NAME or file (as motion_name_or_file); `extra` lists more accepted names for the message.
GaitParams gait_name_or_file(const std::string& text, const std::string& extra = "");
/// The --kernel option's value (its default is filtered).
KernelKind kernel_option(const po::variables_map& vm);
/// Whether --kernel was given (not defaulted).
bool kernel_given(const po::variables_map& vm);
/// Help text of --kernel.
inline constexpr const char* kKernelHelp =
    "number kernel: filtered (certified doubles, exact fallback) | exact (reference); the same results";

/// --seed S, --perturb E, --start-margin M (and --starts N for sweeps): how starts are drawn.
void add_start_options(po::options_description& desc, bool sweep);
/// A seed option's value: decimal digits, 0 … 2^53 − 1 (UsageError naming --option otherwise).
std::uint64_t parse_seed(const std::string& text, const char* option = "seed");
/// The StartSpec of those options (count 1 unless --starts); UsageError when out of bounds.
StartSpec start_options(const po::variables_map& vm);

int cmd_vmax(const std::vector<std::string>& args);
int cmd_terrain(const std::vector<std::string>& args);
int cmd_simulate(const std::vector<std::string>& args);
int cmd_sweep(const std::vector<std::string>& args);
int cmd_merge(const std::vector<std::string>& args);
int cmd_reproduce(const std::vector<std::string>& args);
int cmd_report(const std::vector<std::string>& args);
int cmd_explain(const std::vector<std::string>& args);
int cmd_draw(const std::vector<std::string>& args);
int cmd_actuators(const std::vector<std::string>& args);
int cmd_commands(const std::vector<std::string>& args);
int cmd_envelope(const std::vector<std::string>& args);
int cmd_robot(const std::vector<std::string>& args);

}  // namespace crawlsim::cli
