// SPDX-License-Identifier: MIT
#include <iostream>

#include "cli_common.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/paper_reference.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/theory/directional_vmax.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/theory/vmax.hpp"

namespace crawlsim::cli {

int cmd_vmax(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim vmax options");
  desc.add_options()("help,h", "show this help")
      ("robot", po::value<std::string>(), "derive l_step, d and t_step from a robot config")
      ("l-step", po::value<double>(), ("stroke l_step [m] (default " + format_shortest(paper::kLStep) + ", or from --robot)").c_str())
      ("t-step", po::value<double>(), ("step time t_step [s] (default " + format_shortest(paper::kTStep) + ", or from --robot)").c_str())
      ("a", po::value<double>(), ("CoM travel a while two legs move [m] (eq. 4; default " + format_shortest(paper::kA) + ")").c_str())
      ("d", po::value<double>(), "gap d between rear foremost and front rearmost foot [m] (solves eqs. 2+4)")
      ("crab-angle", po::value<std::string>(), "V_max(α) along a crab angle (rad or e.g. 45deg) from the robot geometry")
      ("format", po::value<std::string>()->default_value("text"), "text | json");
  const auto vm = parse_options("vmax", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim vmax [--robot R.json] [--l-step m] [--t-step s] [--a m | --d m] [--crab-angle A] [--format text|json]", desc,
               "  crawlsim vmax                                  # paper eq. (5): 1.0238 m/s\n"
               "  crawlsim vmax --robot configs/robots/dresscher2014.json --format json\n"
               "  crawlsim vmax --l-step 0.4 --t-step 0.12 --d 0.3\n"
               "  crawlsim vmax --crab-angle 45deg [--robot R.json]     # stroke and gap measured along 45 deg\n"
               "exit 1 when the inputs break the theory's assumptions (e.g. d > l): no bound is printed\n");
    return kExitOk;
  }
  const std::string format = vm["format"].as<std::string>();
  if (format != "text" && format != "json") throw UsageError("--format: expected text or json, got '" + format + "'");
  if (vm.count("a") && vm.count("d")) throw UsageError("--a and --d are alternatives: give one");
  if (vm.count("crab-angle")) {
    for (const char* other : {"l-step", "t-step", "a", "d"})
      if (vm.count(other)) throw UsageError(std::string("--crab-angle derives everything from the robot; drop --") + other);
    const RobotConfig robot = load_robot_option(vm);
    const DirectionalVmax v = directional_vmax(robot.model, angle_option(vm, "crab-angle"));
    if (format == "json") std::cout << directional_vmax_to_json(v).dump(2) << "\n";
    else std::cout << format_directional_vmax_text(v, robot.file);
    return v.vmax ? kExitOk : kExitFailed;
  }
  VmaxInputs in;
  if (vm.count("robot")) {
    const RobotConfig robot = load_robot_option(vm);
    in = vmax_inputs_from_robot(robot.model, robot.file);
  }
  bounded_option(vm, "l-step", 0.0, limits::kMaxLength, in.l_step);
  if (vm.count("t-step")) {
    bounded_option(vm, "t-step", limits::kMinTStep, limits::kMaxTStep, in.t_step);
    in.t_step_source = "given";
  }
  if (vm.count("a")) {
    double a = 0.0;
    bounded_option(vm, "a", 0.0, limits::kMaxLength, a);
    in.a = a;
    in.d.reset();
  }
  if (vm.count("d")) {
    double d = 0.0;
    bounded_option(vm, "d", 0.0, limits::kMaxLength, d);
    in.d = d;
    in.a.reset();
  }
  if (!in.d && !(in.a.value_or(paper::kA) < in.l_step))
    throw UsageError((vm.count("a") ? std::string("--a") : "a (the paper's " + format_shortest(paper::kA) + " m; give --a or --d)") + " must be smaller than " +
                     (vm.count("l-step") ? "--l-step" : "l_step") + " (" + format_double(in.l_step, "%.6g") +
                     " m): eq. (4) gives no positive speed otherwise");
  if (vm.count("l-step") || vm.count("a") || vm.count("d") || vm.count("t-step"))
    in.source = vm.count("robot") ? in.source + " with overrides" : "command line";
  const VmaxResult r = compute_vmax(in);
  if (format == "json") std::cout << vmax_to_json(r).dump(2) << "\n";
  else std::cout << format_vmax_text(r);
  return r.violation.empty() ? kExitOk : kExitFailed;
}

}  // namespace crawlsim::cli
