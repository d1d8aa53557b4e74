// SPDX-License-Identifier: MIT
#include <iostream>

#include "cli_common.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "crawlsim/report/explain.hpp"
#include "crawlsim/report/run_drawing.hpp"

namespace crawlsim::cli {

namespace {
void check_explain_options(const po::variables_map& vm) {
  exclusive(vm, "run", "state");
  exclusive(vm, "decision", "time");
  for (const char* o : {"decision", "time"})
    if (vm.count(o) && !vm.count("run")) throw UsageError(std::string("--") + o + " needs --run DIR");
  for (const char* o : {"robot", "motion", "gait"})
    if (vm.count(o) && !vm.count("state"))
      throw UsageError(std::string("--") + o + " goes with --state (a --run folder brings its own robot, motion and gait)");
  if (vm.count("run") && !vm.count("decision") && !vm.count("time"))
    throw UsageError("crawlsim explain: --run needs --decision N or --time t");
  if (vm.count("decision") && vm["decision"].as<int>() < 1) throw UsageError("--decision: N counts from 1");
  if (vm.count("time")) {
    const double t = vm["time"].as<double>();
    if (!(t >= 0.0 && t <= limits::kMaxDuration)) throw UsageError("--time must be " + limits::range_text(0, limits::kMaxDuration) + " s");
  }
}
}  // namespace

int cmd_explain(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim explain options");
  desc.add_options()("help,h", "show this help")
      ("run", po::value<std::string>(), "a simulate output folder")
      ("decision", po::value<int>(), "with --run: the N-th S1 decision (1-based) in events.jsonl")
      ("time", po::value<double>(), "with --run: the last decision at or before t [s] (past the run's end: its last decision, with a note)")
      ("state", po::value<std::string>(), "a state file {\"t\", \"lt\", \"feet\": {...}}")
      ("robot", po::value<std::string>(), "with --state: robot config (default: embedded)")
      ("motion", po::value<std::string>(), "with --state: motion file")
      ("gait", po::value<std::string>(), "with --state: gait file")
      ("kernel", po::value<std::string>()->default_value("filtered"), kKernelHelp)
      ("out", po::value<std::string>(), "output folder (required)");
  const auto vm = parse_options("explain", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim explain (--run DIR (--decision N | --time t) | --state S.json [--robot R] [--motion M] [--gait G]) --out DIR",
               desc,
               "  crawlsim simulate --speed 0.3 --out runs/fwd && crawlsim explain --run runs/fwd --decision 1 --out ex/first\n"
               "  crawlsim simulate --motion crab --crab-angle 45deg --gait random --speed 0.6 --out runs/crab45   # fails (exit 1)\n"
               "  crawlsim explain --run runs/crab45 --time 25 --out ex/crab45      # its last decision before the fall\n"
               "  crawlsim explain --run runs/fast --decision 5 --out ex/stuck       # after simulate --speed 1.0: why none was found (exit 1)\n"
               "writes DIR/explain.svg (areas O, D, A, B, C, combination, chosen foothold) and DIR/explain.json\n");
    return kExitOk;
  }
  if (!vm.count("out")) throw UsageError("crawlsim explain: --out DIR is required");
  check_explain_options(vm);
  ExplainInput in;
  if (vm.count("run")) {
    in = explain_input_from_run(vm["run"].as<std::string>(),
                                vm.count("decision") ? std::optional<int>(vm["decision"].as<int>()) : std::nullopt,
                                vm.count("time") ? std::optional<double>(vm["time"].as<double>()) : std::nullopt);
  } else if (vm.count("state")) {
    const RobotConfig robot = load_robot_option(vm);
    MotionSpec motion;
    if (vm.count("motion")) motion = motion_name_or_file(vm["motion"].as<std::string>());
    GaitParams gait;
    if (vm.count("gait")) gait = gait_name_or_file(vm["gait"].as<std::string>());
    in = explain_input_from_state(vm["state"].as<std::string>(), robot, motion, gait);
  } else {
    throw UsageError("crawlsim explain: give --run DIR or --state FILE (see --help)");
  }
  in.kernel = kernel_option(vm);
  const ExplainOutput out = explain_decision(in);
  if (const std::string note = explain_time_note(in); !note.empty()) std::cerr << "crawlsim explain: note: " << note << "\n";
  const std::string dir = vm["out"].as<std::string>();
  ensure_directory(dir);
  write_files_atomic({{dir + "/explain.svg", explain_svg(in, out)}, {dir + "/explain.json", explain_json(in, out).dump(2) + "\n"}});
  std::cout << "decision for " << leg_name(out.decision.lt) << " at t = " << in.t << " s: "
            << (out.decision.found ? "foothold found" : "no foothold — " + out.decision.reason) << "\nwrote " << dir
            << "/{explain.svg,explain.json}\n";
  return out.decision.found ? kExitOk : kExitFailed;
}

int cmd_draw(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim draw options");
  desc.add_options()("help,h", "show this help");
  po::options_description all;
  all.add(desc).add_options()("dir", po::value<std::string>(), "");
  po::positional_options_description pos;
  pos.add("dir", 1);
  const auto vm = parse_options("draw", all, args, &pos);
  if (vm.count("help") || !vm.count("dir")) {
    print_help("crawlsim draw DIR", desc, "  crawlsim draw runs/forward     # -> runs/forward/run.svg, runs/forward/gait.svg\n");
    return vm.count("help") ? kExitOk : kExitBadInput;
  }
  draw_run(vm["dir"].as<std::string>());
  std::cout << "wrote " << vm["dir"].as<std::string>() << "/{run.svg,gait.svg}\n";
  return kExitOk;
}

}  // namespace crawlsim::cli
