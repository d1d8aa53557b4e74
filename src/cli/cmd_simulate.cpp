// SPDX-License-Identifier: MIT
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/report/run_drawing.hpp"
#include "crawlsim/io/run_writer.hpp"
#include "run_options.hpp"
#include "crawlsim/io/command_config.hpp"

namespace crawlsim::cli {

namespace {

/// An input given as a file that is one of the files simulate writes would be lost.
void refuse_overwriting_inputs(const po::variables_map& vm, const std::string& out) {
  namespace fs = std::filesystem;
  for (const char* option : {"robot", "motion", "gait", "terrain"}) {
    if (!vm.count(option)) continue;
    const std::string input = vm[option].as<std::string>();
    std::error_code ec;
    for (const char* name : {"timeline.csv", "events.jsonl", "summary.json", "run.svg", "gait.svg"})
      if (fs::exists(input, ec) && fs::exists(out + "/" + name, ec) && fs::equivalent(input, out + "/" + name, ec))
        throw UsageError(std::string("--") + option + " " + input + " is a file simulate writes into --out " + out +
                         ": give another --out folder or move the file");
  }
}

}  // namespace

int cmd_simulate(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim simulate options");
  desc.add_options()("help,h", "show this help");
  add_run_options(desc);
  desc.add_options()("out", po::value<std::string>(), "output folder (required)")
      ("svg", "also draw DIR/run.svg and DIR/gait.svg (as crawlsim draw DIR)")
      ("quiet,q", "print nothing on success");
  const auto vm = parse_options("simulate", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim simulate [--robot R.json] [--motion crab|turn|crab-turn|M.json] [--gait wave|random|periodic|G.json]\n"
               "                         [--speed v] [--crab-angle a] [--radius m] [--direction left|right]\n"
               "                         [--duration s] [--sample-period s] [--kernel filtered|exact] [--terrain T.json]\n"
               "                         [--start K [--seed S] [--perturb E | --start-margin M]]\n"
               "                         [--planner guard|none] [--envelope E.json] [--svg] [-q] --out DIR",
               desc,
               "  crawlsim simulate --motion crab --speed 0.3 --out runs/forward\n"
               "  crawlsim simulate --motion crab --crab-angle 45deg --gait random --speed 0.6 --out runs/crab45   # fails (exit 1)\n"
               "  crawlsim simulate --motion turn --radius 2 --speed 0.1 --direction right --out runs/turn2\n"
               "  crawlsim simulate --robot configs/robots/three-dof-leg.json --speed 0.3 --out runs/3dof --svg\n"
               "  crawlsim simulate --speed 0.3 --kernel exact --out runs/forward-exact   # same files as runs/forward\n"
               "  crawlsim simulate --speed 0.5 --start 3 --seed 1 --out runs/s3   # start 3 of a sweep with --seed 1\n"
               "  crawlsim simulate --motion configs/motions/mission.json --out runs/mission   # commanded, from rest, guarded\n"
               "  crawlsim envelope results --out envelope.json && \\\n"
               "    crawlsim simulate --motion configs/motions/mission.json --envelope envelope.json --out runs/limited\n"
               "--envelope (commanded motions only) slows each segment, stream row or path leg to the envelope of the run's\n"
               "gait at its crab angle and curvature; summary.json#/command/clamps counts them.\n"
               "writes DIR/timeline.csv, DIR/events.jsonl, DIR/summary.json (and with --svg run.svg, gait.svg; without it\n"
               "older drawings in DIR are removed); exit 1 when the run fails.\n"
               "With body.mass in the robot: leg forces (and for three-dof legs torques) in the timeline and summary;\n"
               "crawlsim actuators prints them as a table.\n");
    return kExitOk;
  }
  if (!vm.count("out")) throw UsageError("crawlsim simulate: --out DIR is required (see --help)");
  const RunInputs in = read_run_inputs(vm, "crawlsim simulate");
  refuse_overwriting_inputs(vm, vm["out"].as<std::string>());
  RunResult r = run_inputs(in);
  nlohmann::json config = in.config();
  if (in.command) config["motion"]["command"] = command_document(*in.command);
  const std::string out = vm["out"].as<std::string>();
  auto files = take_run_files(out, r, config);
  if (vm.count("svg")) {
    const RunTexts texts{files[0].second, files[1].second, files[2].second};
    for (auto& drawing : run_drawings(out, texts)) files.push_back(std::move(drawing));
  }
  ensure_directory(out);
  write_files_atomic(files);
  if (!vm.count("svg")) remove_run_drawings(out);
  if (!r.command.is_null() && !r.command.value("reached_end", false)) {
    const double clock = r.command.value("reference_clock_s", 0.0);
    const std::string why = !r.success ? "the run failed"
                            : clock + kReferenceClockSlack < r.end_time ? "the planner held the body"
                                                                        : "the run's duration ended first";
    std::cerr << "crawlsim: warning: the command did not reach its end: " << why << " (reference clock at "
              << format_double(clock, "%.2f") << " s of the run's " << format_double(r.end_time, "%.2f")
              << " s; summary.json#/command)\n";
  }
  if (!vm.count("quiet")) {
    std::cout << (r.success ? "success" : "failure") << ": " << motion_label(in) << ", " << r.transfers << " transfers, " << r.end_time << " s";
    if (!r.command.is_null() && !r.command.value("reached_end", false))
      std::cout << "; the command did not reach its end (reference clock at "
                << format_double(r.command.value("reference_clock_s", 0.0), "%.2f") << " s)";
    if (!r.success) std::cout << " — " << r.failure_reason << (r.failure_leg ? " (" + std::string(leg_name(*r.failure_leg)) + ")" : "");
    std::cout << "\nwrote " << vm["out"].as<std::string>() << "/{timeline.csv,events.jsonl,summary.json"
              << (vm.count("svg") ? ",run.svg,gait.svg" : "") << "}\n";
    if (r.actuators && r.actuators->limit_excursions() > 0)
      std::cerr << "crawlsim: warning: " << r.actuators->limit_excursions()
                << " joint-limit excursions of the feet (joint_limit events in events.jsonl)\n";
  }
  return r.success ? kExitOk : kExitFailed;
}

}  // namespace crawlsim::cli
