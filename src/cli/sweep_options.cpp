// SPDX-License-Identifier: MIT
#include "sweep_options.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <thread>

#include "crawlsim/core/paper_reference.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/terrain_config.hpp"

namespace crawlsim::cli {

namespace {

TerrainSweep terrain_options(const po::variables_map& vm) {
  TerrainSweep t;
  exclusive(vm, "terrain", "terrain-density");
  for (const char* o : {"terrain-seeds", "terrain-seed", "terrain-cell", "terrain-clearance"})
    if (given(vm, o) && !vm.count("terrain-density"))
      throw UsageError(std::string("--") + o + " applies to generated terrains: give --terrain-density");
  if (vm.count("terrain")) {
    const TerrainConfig cfg = load_terrain_file(vm["terrain"].as<std::string>());
    t.file_source = cfg.source;
    t.file = cfg.file;
    return t;
  }
  if (!vm.count("terrain-density")) return t;
  t.densities = Grid::parse(vm["terrain-density"].as<std::string>(), false, "terrain-density").values();
  for (double d : t.densities)
    if (!(d >= 0.0 && d <= limits::kMaxTerrainDensity))
      throw UsageError("--terrain-density: densities must be " + limits::range_text(0.0, limits::kMaxTerrainDensity));
  if (vm.count("terrain-seeds")) t.seeds = vm["terrain-seeds"].as<int>();
  if (t.seeds < 1 || t.seeds > limits::kMaxTerrainSeeds)
    throw UsageError("--terrain-seeds must be from 1 to " + std::to_string(limits::kMaxTerrainSeeds));
  if (vm.count("terrain-seed")) t.seed = parse_seed(vm["terrain-seed"].as<std::string>(), "terrain-seed");
  if (static_cast<double>(t.seed) + t.seeds > limits::kMaxSeed) throw UsageError("--terrain-seed: seed + seeds must stay below 2^53");
  bounded_option(vm, "terrain-cell", limits::kMinTerrainCell, limits::kMaxTerrainCell, t.cell);
  bounded_option(vm, "terrain-clearance", limits::kMinTerrainClearance, limits::kMaxTerrainClearance, t.clearance);
  return t;
}

}  // namespace

std::string joined(const std::string& command, const std::vector<std::string>& args) {
  std::string s = "crawlsim " + command;
  for (const auto& a : args) s += " " + a;
  return s;
}

void add_grid_options(po::options_description& desc, bool terrain_file) {
  desc.add_options()("robot", po::value<std::string>(), "robot config (default: embedded dresscher2014)")
      ("gait", po::value<std::string>()->default_value("all"), "wave | random | periodic | both (wave, random) | all | G.json (settings; all modes)")
      ("speeds", po::value<std::string>()->default_value(kDefaultSpeeds), "speed grid FROM:TO:STEP [m/s]")
      ("duration", po::value<double>()->default_value(paper::kRunDuration), "run length [s]")
      ("jobs,j", po::value<int>(), "worker processes (default: all cores)")
      ("kernel", po::value<std::string>()->default_value("filtered"), kKernelHelp)
      ("quiet,q", "no progress bar");
  add_start_options(desc, true);
  if (terrain_file) desc.add_options()("terrain", po::value<std::string>(), "terrain config T.json: forbidden zones (crawlsim terrain)");
  desc.add_options()("terrain-density", po::value<std::string>(), "random-cell terrains at densities FROM:TO:STEP (0 ... 0.9)")
      ("terrain-seeds", po::value<int>(), "with --terrain-density: terrains per density, seeds S ... S+K-1 (default 1)")
      ("terrain-seed", po::value<std::string>(), "with --terrain-density: the first seed S (default 0)")
      ("terrain-cell", po::value<double>(), "with --terrain-density: cell edge [m] (default 0.1)")
      ("terrain-clearance", po::value<double>(), "with --terrain-density: foothold clearance [m] (default 0.001)");
}

SweepSpec make_spec(MotionType motion, const po::variables_map& vm, const RobotConfig& robot, const std::string& params,
                    const std::string& direction) {
  SweepSpec spec;
  spec.motion = motion;
  const std::string g = vm["gait"].as<std::string>();
  if (const auto mode = parse_gait_mode(g)) spec.gaits = {*mode};
  else if (g == "all") spec.gaits = {GaitMode::Wave, GaitMode::Random, GaitMode::Periodic};
  else if (g == "both") spec.gaits = {GaitMode::Wave, GaitMode::Random};
  else spec.gait = gait_name_or_file(g, ", both, all");
  const bool crab = motion == MotionType::Crab;
  spec.params = Grid::parse(params, crab, crab ? "angles" : "radii").values();
  if (!crab)
    for (double r : spec.params)
      if (!(r >= limits::kMinRadius && r <= limits::kMaxRadius))
        throw UsageError("--radii: radii must be " + limits::range_text(limits::kMinRadius, limits::kMaxRadius) + " m");
  spec.speeds = Grid::parse(vm["speeds"].as<std::string>(), false, "speeds").values();
  for (double v : spec.speeds)
    if (!(v >= limits::kMinSpeed && v <= limits::kMaxSpeed))
      throw UsageError("--speeds: speeds must be " + limits::range_text(limits::kMinSpeed, limits::kMaxSpeed) + " m/s");
  if (direction == "left") spec.directions = {1};
  else if (direction == "right") spec.directions = {-1};
  else if (direction == "both") spec.directions = {1, -1};
  else throw UsageError("--direction: expected left, right or both");
  spec.duration = vm["duration"].as<double>();
  if (!(spec.duration >= limits::kMinDuration && spec.duration <= limits::kMaxDuration))
    throw UsageError("--duration must be " + limits::range_text(limits::kMinDuration, limits::kMaxDuration) + " s, found " +
                     format_double(spec.duration, "%.15g"));
  spec.starts = start_options(vm);
  spec.terrain = terrain_options(vm);
  if (spec.starts.count == 1 && (given(vm, "seed") || vm.count("perturb") || given(vm, "start-margin")))
    throw UsageError("--seed, --perturb and --start-margin choose the stances of starts 1..N-1: give --starts N (N > 1)");
  if (spec.starts.count > 1 && spec.gaits == std::vector<GaitMode>{GaitMode::Periodic})
    throw UsageError("--starts does not apply to the periodic gait alone: its schedule places the feet");
  if (spec.terrain.generated())
    if (const std::string problem = cell_size_problem(robot.model, spec.terrain.cell); !problem.empty())
      throw UsageError("--terrain-cell: " + problem);
  spec.robot_source = robot.source;
  check_sweep_size(spec, "crawlsim sweep");
  const bool progress = !vm.count("quiet") && ::isatty(STDERR_FILENO);
  sweep_stances(spec, robot.model, sweep_terrains(spec, robot.model),
                progress ? stderr_stance_progress("checking the starts") : StanceProgress{});
  return spec;
}

SweepOptions make_options(const po::variables_map& vm, const std::string& out, const std::string& label,
                          const std::string& command_line) {
  SweepOptions o;
  o.out_dir = out;
  o.jobs = vm.count("jobs") ? vm["jobs"].as<int>() : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (o.jobs < 1 || o.jobs > limits::kMaxJobs) throw UsageError("--jobs must be from 1 to " + std::to_string(limits::kMaxJobs));
  o.progress = !vm.count("quiet") && ::isatty(STDERR_FILENO);
  o.kernel = kernel_option(vm);
  o.kernel_given = kernel_given(vm);
  o.label = label;
  o.command_line = command_line;
  return o;
}

MotionType motion_option(const std::string& m) {
  if (const auto type = parse_motion_type(m)) return *type;
  throw UsageError("--motion: expected crab, turn or crab-turn, got '" + m + "'");
}

bool any_grid_option(const po::variables_map& vm) {
  for (const char* o : kGridOptions)
    if (given(vm, o)) return true;
  return false;
}

bool is_grid_option(const std::string& key) {
  return key == "angles" || key == "radii" ||
         std::find(std::begin(kGridOptions), std::end(kGridOptions), key) != std::end(kGridOptions);
}

}  // namespace crawlsim::cli
