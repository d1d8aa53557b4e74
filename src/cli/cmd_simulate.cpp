// SPDX-License-Identifier: MIT
#include <iostream>

#include "cli_common.hpp"
#include "crawlsim/io/config_error.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "crawlsim/report/run_drawing.hpp"
#include "crawlsim/sim/run_writer.hpp"

namespace crawlsim::cli {

int cmd_simulate(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim simulate options");
  desc.add_options()("help,h", "show this help")
      ("robot", po::value<std::string>(), "robot config (default: embedded dresscher2014)")
      ("motion", po::value<std::string>()->default_value("crab"), "crab | turn | crab-turn | M.json")
      ("gait", po::value<std::string>()->default_value("wave"), "wave | random | periodic | G.json")
      ("speed", po::value<double>(), "CoM speed [m/s] (default 0.3)")
      ("crab-angle", po::value<std::string>(), "crab angle, radians or e.g. 45deg (default 0)")
      ("radius", po::value<double>(), "turn radius [m] (default 2)")
      ("direction", po::value<std::string>(), "left | right (turns; default left)")
      ("duration", po::value<double>(), "run length [s] (default 25)")
      ("sample-period", po::value<double>()->default_value(0.01), "timeline sampling [s]")
      ("out", po::value<std::string>(), "output folder (required)")
      ("svg", "also draw DIR/run.svg and DIR/gait.svg (as crawlsim draw DIR)")
      ("quiet,q", "print nothing on success");
  const auto vm = parse_options("simulate", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim simulate [--robot R.json] --motion crab|turn|crab-turn|M.json [--gait wave|random|periodic|G.json]\n"
               "                         [--speed v] [--crab-angle a] [--radius m] [--direction left|right]\n"
               "                         [--duration s] [--sample-period s] --out DIR",
               desc,
               "  crawlsim simulate --motion crab --speed 0.3 --out runs/forward\n"
               "  crawlsim simulate --motion crab --crab-angle 45deg --gait random --out runs/crab45\n"
               "  crawlsim simulate --motion turn --radius 2 --speed 0.1 --direction right --out runs/turn2\n"
               "writes DIR/timeline.csv, DIR/events.jsonl, DIR/summary.json (and with --svg run.svg, gait.svg; without it\n"
               "older drawings in DIR are removed); exit 1 when the run fails\n");
    return kExitOk;
  }
  if (!vm.count("out")) throw UsageError("crawlsim simulate: --out DIR is required (see --help)");
  const RobotConfig robot = load_robot_option(vm);
  MotionSpec motion = motion_name_or_file(vm["motion"].as<std::string>());
  const GaitParams gait = gait_name_or_file(vm["gait"].as<std::string>());
  bounded_option(vm, "speed", limits::kMinSpeed, limits::kMaxSpeed, motion.speed);
  bounded_option(vm, "radius", limits::kMinRadius, limits::kMaxRadius, motion.radius);
  positive_option(vm, "duration", motion.duration);
  bounded_option(vm, "duration", 0.0, limits::kMaxDuration, motion.duration);
  if (vm.count("crab-angle")) motion.crab_angle = angle_option(vm, "crab-angle");
  if (vm.count("direction")) {
    const std::string d = vm["direction"].as<std::string>();
    if (d != "left" && d != "right") throw UsageError("--direction: expected left or right, got '" + d + "'");
    motion.direction = d == "left" ? 1 : -1;
  }
  SimOptions opts;
  bounded_option(vm, "sample-period", limits::kMinPeriod, limits::kMaxSamplePeriod, opts.sample_period);
  limits::check_run_work(motion, gait, opts.sample_period, "crawlsim simulate");
  Simulator sim(robot.model, motion, gait, opts);
  const RunResult r = sim.run();
  const nlohmann::json config{{"robot", robot.source}, {"robot_file", robot.file}, {"motion", motion_to_json(motion)},
                              {"gait", gait_to_json(gait)}, {"sample_period", opts.sample_period}};
  const std::string out = vm["out"].as<std::string>();
  write_run(out, r, config);
  if (vm.count("svg")) draw_run(out);
  else remove_run_drawings(out);
  if (!vm.count("quiet")) {
    std::cout << (r.success ? "success" : "failure") << ": " << motion_type_name(motion.type) << " at " << motion.speed
              << " m/s, " << r.transfers << " transfers, " << r.end_time << " s";
    if (!r.success) std::cout << " — " << r.failure_reason << (r.failure_leg ? " (" + std::string(leg_name(*r.failure_leg)) + ")" : "");
    std::cout << "\nwrote " << vm["out"].as<std::string>() << "/{timeline.csv,events.jsonl,summary.json}\n";
  }
  return r.success ? kExitOk : kExitFailed;
}

}  // namespace crawlsim::cli
