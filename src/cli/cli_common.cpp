// SPDX-License-Identifier: MIT
#include "cli_common.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/motion_config.hpp"

namespace crawlsim::cli {

namespace {
std::string spelled_out(const po::options_description& desc, const std::string& given_name) {
  std::string name = given_name;
  while (!name.empty() && name.front() == '-') name.erase(name.begin());
  if (const auto eq = name.find('='); eq != std::string::npos) name.erase(eq);
  std::string matches;
  for (const auto& o : desc.options())
    if (!name.empty() && o->long_name().compare(0, name.size(), name) == 0) matches += (matches.empty() ? "--" : " or --") + o->long_name();
  return matches.empty() ? std::string() : " (options are not abbreviated: did you mean " + matches + "?)";
}
}  // namespace

int parser_style() { return po::command_line_style::default_style & ~po::command_line_style::allow_guessing; }

po::variables_map parse_options(const std::string& command, const po::options_description& desc,
                                const std::vector<std::string>& args, const po::positional_options_description* positional) {
  po::variables_map vm;
  try {
    static const po::positional_options_description none;
    auto parser = po::command_line_parser(args).options(desc).style(parser_style());
    parser.positional(positional ? *positional : none);
    po::store(parser.run(), vm);
    po::notify(vm);
  } catch (const po::unknown_option& e) {
    throw UsageError("crawlsim " + command + ": " + e.what() + spelled_out(desc, e.get_option_name()) + " (see crawlsim " +
                     command + " --help)");
  } catch (const po::error& e) {
    throw UsageError("crawlsim " + command + ": " + e.what() + " (see crawlsim " + command + " --help)");
  }
  for (const auto& [name, value] : vm) {
    const auto* option = desc.find_nothrow(name, false);
    if (value.defaulted() || (option && option->semantic()->min_tokens() == 0)) continue;
    const auto* text = boost::any_cast<std::string>(&value.value());
    const auto* list = boost::any_cast<std::vector<std::string>>(&value.value());
    const bool empty = (text && text->empty()) ||
                       (list && std::any_of(list->begin(), list->end(), [](const std::string& t) { return t.empty(); }));
    if (empty) throw UsageError("crawlsim " + command + ": --" + name + " is empty (see crawlsim " + command + " --help)");
  }
  return vm;
}

void print_help(const std::string& usage, const po::options_description& desc, const std::string& examples) {
  std::cout << "usage: " << usage << "\n\n" << desc << "\nexamples:\n" << examples;
  std::cout << "\n" << kExitCodesHelp;
}

RobotConfig load_robot_option(const po::variables_map& vm) {
  if (vm.count("robot")) return load_robot_file(vm["robot"].as<std::string>());
  return default_robot();
}

double angle_option(const po::variables_map& vm, const std::string& name) {
  const std::string text = vm[name].as<std::string>();
  const auto a = parse_angle(text);
  if (!a) {
    const bool big = has_degree_suffix(text) && parse_number(text.substr(0, text.size() - 3));
    throw UsageError("--" + name + (big ? ": the angle must be between -360deg and 360deg, got '"
                                        : ": expected an angle in radians or with a 'deg' suffix, got '") + text + "'");
  }
  if (std::abs(*a) > limits::kMaxAngle) throw UsageError("--" + name + ": the angle must be between -360deg and 360deg");
  return *a;
}

void positive_option(const po::variables_map& vm, const char* name, double& target) {
  if (!vm.count(name)) return;
  const double v = vm[name].as<double>();
  if (!(v > 0.0) || !std::isfinite(v)) throw UsageError(std::string("--") + name + " must be a positive number");
  target = v;
}

void bounded_option(const po::variables_map& vm, const char* name, double lo, double hi, double& target) {
  if (!vm.count(name)) return;
  const double v = vm[name].as<double>();
  if (!(v >= lo && v <= hi)) throw UsageError(std::string("--") + name + " must be " + limits::range_text(lo, hi) + ", found " + format_double(v, "%.15g"));
  target = v;
}

void add_start_options(po::options_description& desc, bool sweep) {
  if (sweep)
    desc.add_options()("starts", po::value<int>()->default_value(1),
                       "N >= 1 stances per cell: start 0 is the config's, starts 1..N-1 random (or --perturb) ones");
  const std::string with = sweep ? "with --starts N: " : "with --start K: ";
  desc.add_options()("seed", po::value<std::string>(), (with + "seed of the starts' random stances, 0 ... 2^53-1 (default 0)").c_str())
      ("perturb", po::value<double>(), (with + "the config's stance with each foot moved <= E [m], 0 < E <= 100, not random stances").c_str())
      ("start-margin", po::value<double>(), (with + "random stances keep feet this far inside their areas [m] (default 0)").c_str());
}

std::uint64_t parse_seed(const std::string& seed, const char* option) {
  const bool digits = !seed.empty() && seed.size() <= 16 &&
                      std::all_of(seed.begin(), seed.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || std::stod(seed) > limits::kMaxSeed)
    throw UsageError(std::string("--") + option + ": expected a whole number from 0 to 9007199254740991, got '" + seed + "'");
  return std::stoull(seed);
}

StartSpec start_options(const po::variables_map& vm) {
  StartSpec s;
  if (vm.count("starts")) {
    s.count = vm["starts"].as<int>();
    if (s.count < 1 || s.count > limits::kMaxStarts)
      throw UsageError("--starts must be from 1 to " + std::to_string(limits::kMaxStarts));
  }
  s.seed = vm.count("seed") ? parse_seed(vm["seed"].as<std::string>()) : 0;
  double perturb = 0.0;
  if (vm.count("perturb") && !(vm["perturb"].as<double>() > 0.0))
    throw UsageError("--perturb must be more than 0 and at most " + format_double(limits::kMaxLength, "%g") +
                     " m (0 would give every start the config's stance: start 0 is that stance already)");
  bounded_option(vm, "perturb", 0.0, limits::kMaxLength, perturb);
  s.perturb = perturb;
  bounded_option(vm, "start-margin", 0.0, limits::kMaxLength, s.margin);
  if (vm.count("perturb") && given(vm, "start-margin"))
    throw UsageError("--start-margin applies to random stances; --perturb moves the config's stance");
  return s;
}

bool given(const po::variables_map& vm, const char* name) { return vm.count(name) && !vm[name].defaulted(); }

void exclusive(const po::variables_map& vm, const char* a, const char* b) {
  if (given(vm, a) && given(vm, b))
    throw UsageError(std::string("--") + a + " and --" + b + " are alternatives: give one of them");
}

bool looks_like_file(const std::string& text) {
  std::error_code ec;
  return std::filesystem::exists(text, ec) || text.find('/') != std::string::npos || text.find('.') != std::string::npos;
}

MotionSpec motion_name_or_file(const std::string& text) {
  MotionSpec m;
  if (const auto type = parse_motion_type(text)) {
    m.type = *type;
    return m;
  }
  if (!looks_like_file(text))
    throw UsageError("--motion: '" + text + "' is neither a motion (crab, turn, crab-turn) nor a motion file");
  return load_motion_file(text);
}

GaitParams gait_name_or_file(const std::string& text, const std::string& extra) {
  GaitParams g;
  if (const auto mode = parse_gait_mode(text)) {
    g.mode = *mode;
    return g;
  }
  if (!looks_like_file(text))
    throw UsageError("--gait: '" + text + "' is neither a gait (wave, random, periodic" + extra + ") nor a gait file");
  return load_gait_file(text);
}

bool kernel_given(const po::variables_map& vm) { return vm.count("kernel") && !vm["kernel"].defaulted(); }

KernelKind kernel_option(const po::variables_map& vm) {
  if (!vm.count("kernel")) return KernelKind::Filtered;
  const std::string k = vm["kernel"].as<std::string>();
  if (const auto kind = parse_kernel(k)) return *kind;
  throw UsageError("--kernel: expected filtered or exact, got '" + k + "'");
}

}  // namespace crawlsim::cli
