// SPDX-License-Identifier: MIT
#include <cmath>
#include <iostream>

#include "crawlsim/core/format.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/report/actuator_table.hpp"
#include "crawlsim/report/run_drawing.hpp"
#include "crawlsim/io/run_writer.hpp"
#include "run_options.hpp"
#include "crawlsim/io/command_config.hpp"

namespace crawlsim::cli {

int cmd_actuators(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim actuators options");
  desc.add_options()("help,h", "show this help");
  add_run_options(desc);
  desc.add_options()("mass", po::value<double>(), "body mass [kg] (overrides body.mass of the robot)")
      ("com-height", po::value<double>(), "CoM height above the ground [m] (overrides body.com_height)")
      ("format", po::value<std::string>()->default_value("text"), "text | markdown | json")
      ("out", po::value<std::string>(), "also write the run (timeline.csv, events.jsonl, summary.json, drawings) to DIR");
  const auto vm = parse_options("actuators", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim actuators [--robot R.json] [--motion crab|turn|crab-turn|M.json] [--gait G] [--speed v] ...\n"
               "                          [--mass kg] [--com-height m] [--format text|markdown|json] [--out DIR]",
               desc,
               "  crawlsim actuators --robot configs/robots/three-dof-leg.json --motion crab --speed 0.3\n"
               "  crawlsim actuators --robot configs/robots/three-dof-leg.json --motion turn --radius 2 --speed 0.1 --mass 15\n"
               "  crawlsim actuators --robot configs/robots/three-dof-leg.json --format json --out runs/3dof\n"
               "runs one simulation and prints the actuator requirements along it: per leg and joint the peak\n"
               "|torque| [N m], |joint speed| [rad/s] and |power| [W], the peak normal force, the friction coefficient\n"
               "needed, negative normal forces and whether the feet stay inside the joint limits.\n"
               "Needs a body mass (body.mass in the robot or --mass); torques need legs of type three-dof.\n"
               "Exit 1 when the run fails (the table covers the run up to the failure).\n");
    return kExitOk;
  }
  const std::string format = vm["format"].as<std::string>();
  if (format != "text" && format != "markdown" && format != "json")
    throw UsageError("--format: expected text, markdown or json, got '" + format + "'");
  RunInputs in = read_run_inputs(vm, "crawlsim actuators");
  double mass = 0.0, height = 0.0;
  bounded_option(vm, "mass", limits::kMinBodyMass, limits::kMaxBodyMass, mass);
  bounded_option(vm, "com-height", limits::kMinComHeight, limits::kMaxLength, height);
  if (vm.count("mass")) {
    in.robot.model.body.mass_kg = mass;
    in.robot.source["body"]["mass"] = mass;
  }
  if (vm.count("com-height")) {
    in.robot.model.body.com_height_m = height;
    in.robot.source["body"]["com_height"] = height;
  }
  if (!in.robot.model.body.mass_kg)
    throw UsageError("crawlsim actuators: the robot " + in.robot.file + " has no body.mass: add it or give --mass KG");
  if (!(in.robot.model.body.com_height_m > 0.0))
    throw UsageError("crawlsim actuators: the CoM height is unknown (no three-dof legs): give body.com_height or --com-height M");
  const bool write = vm.count("out") > 0;
  in.options.record = write;
  const RunResult r = run_inputs(in);
  if (write) {
    nlohmann::json config = in.config();
    if (in.command) config["motion"]["command"] = command_document(*in.command);
    write_run(vm["out"].as<std::string>(), r, config);
    draw_run(vm["out"].as<std::string>());
  }
  const nlohmann::json a = r.actuators ? r.actuators->to_json() : nlohmann::json::object();
  if (format == "json") {
    std::cout << nlohmann::json{{"success", r.success}, {"end_time", r.end_time}, {"actuators", a}}.dump(2) << "\n";
  } else {
    const std::string title = "Actuator requirements — " + in.robot.model.name + ", " + (in.command ? motion_label(in) : motion_type_name(in.motion.type) + " at " +
                                                                              format_double(in.motion.speed, "%.2f") + " m/s") +
                              ", " + gait_mode_name(in.gait.mode) +
                              " gait: " + (r.success ? "success" : "failure") + " after " +
                              format_double(r.end_time, "%.2f") + " s";
    std::cout << actuator_table(a, title, format == "markdown" ? TableFormat::Markdown : TableFormat::Text,
                                in.robot.model.joint_names());
    if (!r.success)
      std::cout << "the run failed at t = " << r.end_time << " s: " << r.failure_reason
                << (r.failure_leg ? " (" + std::string(leg_name(*r.failure_leg)) + ")" : "") << "\n";
  }
  return r.success ? kExitOk : kExitFailed;
}

}  // namespace crawlsim::cli
