// SPDX-License-Identifier: MIT
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/motion/joystick_stream.hpp"
#include "crawlsim/motion/motion_reference.hpp"

namespace crawlsim::cli {

namespace {

std::size_t item_count(const CommandSpec& spec) {
  if (const auto* s = std::get_if<SegmentsCommand>(&spec.kind)) return s->segments.size();
  if (const auto* p = std::get_if<PathCommand>(&spec.kind)) return p->waypoints_W.size();
  return std::get<StreamCommand>(spec.kind).rows.size();
}

int check_file(const std::string& path) {
  const auto any = load_any_motion_file(path);
  if (const auto* fig12 = std::get_if<MotionSpec>(&any)) {
    std::cout << path << ": a Fig. 12 motion (" << motion_type_name(fig12->type) << "), not a commanded one\n";
    return kExitOk;
  }
  const CommandSpec& spec = std::get<CommandSpec>(any);
  const auto reference = make_reference(spec, Vec2(0.0, 0.0), 0.0);
  const double end = reference->end_time();
  const ReferenceSample last = reference->at(std::isfinite(end) ? end : 0.0);
  std::cout << path << ": " << command_type_name(spec) << ", " << item_count(spec)
            << (std::holds_alternative<SegmentsCommand>(spec.kind) ? " segments"
                : std::holds_alternative<PathCommand>(spec.kind) ? " waypoints" : " rows");
  if (!std::isfinite(end)) {
    std::cout << "; the last command holds forever\n";
    return kExitOk;
  }
  std::cout << "; at rest from t = " << format_double(end, "%.6g") << " s at (" << format_double(last.com_W.x(), "%.6g")
            << ", " << format_double(last.com_W.y(), "%.6g") << ") m, yaw " << format_double(last.yaw * 180.0 / kPi, "%.6g")
            << " deg (from the origin, yaw 0)\n";
  return kExitOk;
}

}  // namespace

int cmd_commands(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim commands options");
  desc.add_options()("help,h", "show this help")
      ("seed", po::value<std::string>()->default_value("0"), "seed of the stream (0 ... 2^53-1)")
      ("duration", po::value<double>()->default_value(120.0, "120"), "length of the stream [s]")
      ("out", po::value<std::string>(), "command stream to write (FILE.csv; required unless --check)")
      ("check", po::value<std::string>(), "read a commanded motion file (segments, path or .csv) and summarise it");
  const auto vm = parse_options("commands", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim commands [--seed S] [--duration T] --out FILE.csv\n"
               "       crawlsim commands --check MOTION",
               desc,
               "  crawlsim commands --seed 3 --duration 120 --out streams/s3.csv\n"
               "  crawlsim commands --check configs/motions/mission.json\n"
               "A joystick-like stream (docs/configs.md, \"Command stream\"): a new command every 1-4 s, each a speed\n"
               "uniform in 0-0.8 m/s in a direction of motion uniform over the full turn (in B) and a yaw rate uniform\n"
               "in -0.5 ... 0.5 rad/s, drawn from counter-based random numbers of (seed, command), so a seed always\n"
               "gives the same file; a last row of zero twist at t = T. Header t,vx,vy,omega (s, m/s in B, rad/s).\n");
    return kExitOk;
  }
  if (vm.count("check")) {
    for (const char* other : {"out", "seed", "duration"})
      if (given(vm, other)) throw UsageError(std::string("crawlsim commands: --check reads a file; drop --") + other);
    return check_file(vm["check"].as<std::string>());
  }
  if (!vm.count("out")) throw UsageError("crawlsim commands: --out FILE.csv is required (see --help)");
  JoystickStreamParams params;
  params.seed = parse_seed(vm["seed"].as<std::string>());
  bounded_option(vm, "duration", limits::kMinDuration, limits::kMaxDuration, params.duration);
  const std::string out = vm["out"].as<std::string>();
  if (out.empty() || out.back() == '/') throw UsageError("--out must name the stream file (FILE.csv), not a folder: " + out);
  const std::string csv = command_stream_to_csv(joystick_stream(params));
  parse_command_stream(csv, out);
  if (const auto parent = std::filesystem::path(out).parent_path(); !parent.empty()) ensure_directory(parent.string());
  write_file_atomic(out, csv);
  return kExitOk;
}

}  // namespace crawlsim::cli
