// SPDX-License-Identifier: MIT
#include "cli_common.hpp"

#include <cmath>
#include <iostream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/io/config_error.hpp"

namespace crawlsim::cli {

po::variables_map parse_options(const std::string& command, const po::options_description& desc,
                                const std::vector<std::string>& args, const po::positional_options_description* positional) {
  po::variables_map vm;
  try {
    auto parser = po::command_line_parser(args).options(desc);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError("crawlsim " + command + ": " + e.what() + " (see crawlsim " + command + " --help)");
  }
  return vm;
}

void print_help(const std::string& usage, const po::options_description& desc, const std::string& examples) {
  std::cout << "usage: " << usage << "\n\n" << desc << "\nexamples:\n" << examples;
  std::cout << "\nexit codes: 0 ok, 1 simulation failed / nothing found, 2 bad usage or input, 3 internal error\n";
}

RobotConfig load_robot_option(const po::variables_map& vm) {
  if (vm.count("robot")) return load_robot_file(vm["robot"].as<std::string>());
  return default_robot();
}

double angle_option(const po::variables_map& vm, const std::string& name) {
  const std::string text = vm[name].as<std::string>();
  const auto a = parse_angle(text);
  if (!a) throw UsageError("--" + name + ": expected an angle in radians or with a 'deg' suffix, got '" + text + "'");
  return *a;
}

void positive_option(const po::variables_map& vm, const char* name, double& target) {
  if (!vm.count(name)) return;
  const double v = vm[name].as<double>();
  if (!(v > 0.0) || !std::isfinite(v)) throw UsageError(std::string("--") + name + " must be a positive number");
  target = v;
}

}  // namespace crawlsim::cli
