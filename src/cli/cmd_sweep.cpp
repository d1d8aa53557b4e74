// SPDX-License-Identifier: MIT
#include <filesystem>
#include <iostream>

#include "sweep_options.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"

namespace crawlsim::cli {

namespace {

/// --resume without grid options: the sweep described by DIR/sweep-spec.json.
std::pair<RobotConfig, SweepSpec> spec_from_folder(const po::variables_map& vm, const std::string& dir, SweepOptions& opt) {
  const std::string path = dir + "/sweep-spec.json";
  const nlohmann::json doc = load_json_file(path);
  SweepSpec spec = SweepSpec::from_json(doc, path);
  if (vm.count("motion") && motion_option(vm["motion"].as<std::string>()) != spec.motion)
    throw UsageError("--motion " + vm["motion"].as<std::string>() + ": " + dir + " holds a " + motion_type_name(spec.motion) +
                     " sweep");
  const auto [k, n] = read_shard(doc, path);
  if (!vm.count("shard")) {
    opt.shard_k = k;
    opt.shard_n = n;
  }
  return {parse_robot(spec.robot_source, path + "#/robot"), spec};
}

/// The sweep the grid options describe (--motion required; options of the other motion refused).
std::pair<RobotConfig, SweepSpec> sweep_from_options(const po::variables_map& vm) {
  if (!vm.count("motion") && vm.count("resume"))
    throw UsageError("crawlsim sweep --resume continues the folder's sweep without grid options; with them, give the whole "
                     "sweep again (--motion ... as first run)");
  if (!vm.count("motion")) throw UsageError("crawlsim sweep: --motion is required (see --help)");
  const MotionType motion = motion_option(vm["motion"].as<std::string>());
  const bool crab = motion == MotionType::Crab;
  if (crab && given(vm, "direction"))
    throw UsageError("--direction applies to turns (turn, crab-turn); a crab motion has no direction");
  if (crab && given(vm, "radii")) throw UsageError("--radii applies to turns; use --angles");
  if (!crab && given(vm, "angles")) throw UsageError("--angles applies to crab motions; use --radii");
  RobotConfig robot = load_robot_option(vm);
  SweepSpec spec = make_spec(motion, vm, robot, vm[crab ? "angles" : "radii"].as<std::string>(), vm["direction"].as<std::string>());
  return {std::move(robot), std::move(spec)};
}

void shard_option(const po::variables_map& vm, SweepOptions& opt) {
  if (!vm.count("shard")) return;
  const std::string s = vm["shard"].as<std::string>();
  const auto kn = parse_shard(s);
  if (!kn) throw UsageError("--shard: expected K/N with whole numbers 1 <= K <= N, got '" + s + "'");
  opt.shard_k = kn->first;
  opt.shard_n = kn->second;
}

}  // namespace

int cmd_sweep(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim sweep options");
  desc.add_options()("help,h", "show this help")
      ("motion", po::value<std::string>(), "crab | turn | crab-turn (required)")
      ("angles", po::value<std::string>()->default_value(kDefaultAngles), "crab angles FROM:TO:STEP (rad or deg suffix)")
      ("radii", po::value<std::string>()->default_value(kDefaultRadii), "turn radii FROM:TO:STEP [m]")
      ("direction", po::value<std::string>()->default_value("left"), "turns: left | right | both")
      ("resume", "continue an interrupted sweep in --out")
      ("shard", po::value<std::string>(), "K/N: run only the K-th of N deterministic parts (merge them with crawlsim merge)")
      ("out", po::value<std::string>(), "output folder (required)");
  add_grid_options(desc, true);
  const auto vm = parse_options("sweep", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim sweep --motion crab|turn|crab-turn [--robot R.json] [--gait wave|random|periodic|both|all]\n"
               "                      [--angles FROM:TO:STEP] [--radii FROM:TO:STEP] [--speeds FROM:TO:STEP]\n"
               "                      [--duration 25] [--jobs N] [--kernel filtered|exact] [--resume] [--shard K/N] --out DIR",
               desc,
               "  crawlsim sweep --motion crab --out sweeps/crab                  # Fig. 13a, all three gaits\n"
               "  crawlsim sweep --motion crab --angles 0:90deg:22.5deg --gait wave --jobs 2 --out sweeps/q1\n"
               "  crawlsim sweep --motion turn --radii 0.5:4:0.5 --direction both --out sweeps/turn\n"
               "  crawlsim sweep --motion crab --shard 2/4 --out shards/2          # then: crawlsim merge shards/* --out all\n"
               "  crawlsim sweep --out sweeps/crab --resume                        # after an interruption (sweep from the folder)\n"
               "  crawlsim sweep --motion crab --kernel exact --out sweeps/ref     # exact rationals throughout: the same runs.csv\n"
               "  crawlsim sweep --motion crab --gait both --starts 16 --seed 1 --out sweeps/s16   # 16 stances per cell\n"
               "  crawlsim sweep --motion crab --angles 45deg --starts 8 --perturb 0.001 --out sweeps/tie   # 1-mm nudges\n"
               "writes DIR/runs.csv, DIR/max_velocity.csv, DIR/success_rate.csv, DIR/starts.csv, DIR/sweep.json\n"
               "(+ checkpoint.jsonl, provenance.json); with --starts N each cell runs N stances (the periodic gait\n"
               "places its feet by its schedule and runs start 0 only) and max_velocity.csv adds quartiles over starts;\n"
               "with body.mass in the robot, max_velocity.csv also gives the peak forces and joint torques of each\n"
               "curve's fastest successful run\n");
    return kExitOk;
  }
  if (!vm.count("out")) throw UsageError("crawlsim sweep: --out DIR is required (see --help)");
  const std::string out = vm["out"].as<std::string>();
  SweepOptions opt = make_options(vm, out, "", joined("sweep", args));
  opt.resume = vm.count("resume") > 0;
  shard_option(vm, opt);
  const bool from_folder = opt.resume && !any_grid_option(vm) && std::filesystem::exists(out + "/sweep-spec.json");
  if (opt.resume && !from_folder && !vm.count("motion")) {
    if (!std::filesystem::exists(out + "/sweep-spec.json"))
      throw UsageError(out + " holds no sweep to resume (no sweep-spec.json); start one with --motion ...");
    std::string options;
    for (const char* o : kGridOptions)
      if (given(vm, o)) options += (options.empty() ? "--" : ", --") + std::string(o);
    throw UsageError("crawlsim sweep --resume: " + options + " given without --motion: --resume alone continues the sweep of " +
                     out + "/sweep-spec.json (drop " + options + "), or give the whole sweep again with --motion ...");
  }
  const auto [robot, spec] = from_folder ? spec_from_folder(vm, out, opt) : sweep_from_options(vm);
  opt.label = "sweep " + motion_type_name(spec.motion);
  const auto records = run_sweep(robot, spec, opt);
  if (!vm.count("quiet"))
    std::cout << "sweep " << motion_type_name(spec.motion) << ": " << records.size() << " runs in " << opt.out_dir
              << (opt.shard_n > 1 ? " (shard " + std::to_string(opt.shard_k) + "/" + std::to_string(opt.shard_n) + ")" : "")
              << "\n";
  return kExitOk;
}

}  // namespace crawlsim::cli
