// SPDX-License-Identifier: MIT
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <optional>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli_common.hpp"
#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/version.hpp"
#include "crawlsim/experiment/sweep_runner.hpp"
#include "crawlsim/gait/periodic_gait.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/report/report.hpp"
#include "crawlsim/theory/directional_vmax.hpp"
#include "crawlsim/theory/vmax.hpp"

namespace crawlsim::cli {

namespace {

constexpr const char* kDefaultAngles = "0:345deg:15deg";
constexpr const char* kDefaultRadii = "0.25:4:0.25";
constexpr const char* kDefaultSpeeds = "0.05:1.1:0.05";

std::string joined(const std::string& command, const std::vector<std::string>& args) {
  std::string s = "crawlsim " + command;
  for (const auto& a : args) s += " " + a;
  return s;
}

void add_grid_options(po::options_description& desc, bool terrain_file) {
  desc.add_options()("robot", po::value<std::string>(), "robot config (default: embedded dresscher2014)")
      ("gait", po::value<std::string>()->default_value("all"), "wave | random | periodic | both (wave, random) | all | G.json (settings; all modes)")
      ("speeds", po::value<std::string>()->default_value(kDefaultSpeeds), "speed grid FROM:TO:STEP [m/s]")
      ("duration", po::value<double>()->default_value(25.0), "run length [s]")
      ("jobs,j", po::value<int>(), "worker processes (default: all cores)")
      ("kernel", po::value<std::string>()->default_value("filtered"), kKernelHelp)
      ("quiet,q", "no progress bar");
  add_start_options(desc, true);
  if (terrain_file) desc.add_options()("terrain", po::value<std::string>(), "terrain config T.json: forbidden zones (crawlsim terrain)");
  desc.add_options()("terrain-density", po::value<std::string>(), "random-cell terrains at densities FROM:TO:STEP (0 ... 0.9)")
      ("terrain-seeds", po::value<int>()->default_value(1), "with --terrain-density: terrains per density (seeds S ... S+K-1)")
      ("terrain-seed", po::value<std::string>()->default_value("0"), "with --terrain-density: the first seed S")
      ("terrain-cell", po::value<double>()->default_value(0.1, "0.1"), "with --terrain-density: cell edge [m]")
      ("terrain-clearance", po::value<double>()->default_value(1e-3), "with --terrain-density: foothold clearance [m]");
}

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
  t.seeds = vm["terrain-seeds"].as<int>();
  if (t.seeds < 1 || t.seeds > limits::kMaxTerrainSeeds)
    throw UsageError("--terrain-seeds must be from 1 to " + std::to_string(limits::kMaxTerrainSeeds));
  t.seed = parse_seed(vm["terrain-seed"].as<std::string>(), "terrain-seed");
  if (static_cast<double>(t.seed) + t.seeds > limits::kMaxSeed) throw UsageError("--terrain-seed: seed + seeds must stay below 2^53");
  bounded_option(vm, "terrain-cell", limits::kMinTerrainCell, limits::kMaxTerrainCell, t.cell);
  bounded_option(vm, "terrain-clearance", limits::kMinTerrainClearance, limits::kMaxTerrainClearance, t.clearance);
  return t;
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
  spec.robot_source = robot.source;
  check_sweep_size(spec, "crawlsim sweep");
  sweep_stances(spec, robot.model, sweep_terrains(spec, robot.model));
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

constexpr const char* kGridOptions[] = {"robot", "gait",   "speeds",  "duration",     "angles",
                                        "radii", "direction", "starts", "seed", "perturb", "start-margin",
                                        "terrain", "terrain-density", "terrain-seeds", "terrain-seed", "terrain-cell",
                                        "terrain-clearance"};

bool any_grid_option(const po::variables_map& vm) {
  for (const char* o : kGridOptions)
    if (given(vm, o)) return true;
  return false;
}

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
  if (opt.resume && !from_folder && !vm.count("motion"))
    throw UsageError(out + " holds no sweep to resume (no sweep-spec.json); start one with --motion ...");
  const auto [robot, spec] = from_folder ? spec_from_folder(vm, out, opt) : sweep_from_options(vm);
  opt.label = "sweep " + motion_type_name(spec.motion);
  const auto records = run_sweep(robot, spec, opt);
  if (!vm.count("quiet"))
    std::cout << "sweep " << motion_type_name(spec.motion) << ": " << records.size() << " runs in " << opt.out_dir
              << (opt.shard_n > 1 ? " (shard " + std::to_string(opt.shard_k) + "/" + std::to_string(opt.shard_n) + ")" : "")
              << "\n";
  return kExitOk;
}

int cmd_merge(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim merge options");
  desc.add_options()("help,h", "show this help")("out", po::value<std::string>(), "output folder (required)")
      ("dirs", po::value<std::vector<std::string>>()->multitoken(), "shard folders");
  po::positional_options_description pos;
  pos.add("dirs", -1);
  const auto vm = parse_options("merge", desc, args, &pos);
  if (vm.count("help")) {
    print_help("crawlsim merge DIR... --out OUT", desc,
               "  crawlsim merge shards/1 shards/2 shards/3 shards/4 --out sweeps/crab\n"
               "OUT gets the same runs.csv, max_velocity.csv and sweep.json as an unsharded sweep\n");
    return kExitOk;
  }
  if (!vm.count("out")) throw UsageError("crawlsim merge: --out OUT is required");
  if (!vm.count("dirs")) throw UsageError("crawlsim merge: give the shard folders");
  merge_sweeps(vm["dirs"].as<std::vector<std::string>>(), vm["out"].as<std::string>(), joined("merge", args));
  return kExitOk;
}

namespace {
bool is_grid_option(const std::string& key) {
  return key == "angles" || key == "radii" ||
         std::find(std::begin(kGridOptions), std::end(kGridOptions), key) != std::end(kGridOptions);
}

/// The grid options of a reproduce command line as given (option name → its value), file paths
/// made absolute, for DIR/reproduce-options.json.
nlohmann::json grid_tokens(const po::options_description& desc, const std::vector<std::string>& args) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& o : po::command_line_parser(args).options(desc).run().options) {
    if (!is_grid_option(o.string_key) || o.value.size() != 1) continue;
    const bool file = (o.string_key == "robot" || o.string_key == "gait") && std::filesystem::exists(o.value.front());
    out[o.string_key] = file ? std::filesystem::absolute(o.value.front()).string() : o.value.front();
  }
  return out;
}

/// The grid options saved in a reproduce-options.json (name, value), checked: grid options only,
/// each a value, not a flag.
std::vector<std::pair<std::string, std::string>> saved_options(const std::string& path) {
  const nlohmann::json doc = load_json_file(path);
  const JsonNode root(doc, path, "");
  root.allow_only({"options"});
  const JsonNode options = root.at("options");
  options.require_object();
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : options.raw().items()) {
    const JsonNode v = options.at(key);
    if (!is_grid_option(key)) v.fail("not a grid option of crawlsim reproduce");
    const std::string text = v.as_string();
    const bool flag = !text.empty() && text.front() == '-' && !(text.size() > 1 && std::isdigit(static_cast<unsigned char>(text[1])));
    if (text.empty() || flag) v.fail("expected the option's value, found \"" + text + "\"");
    out.emplace_back(key, text);
  }
  return out;
}

/// `reproduce --resume`: the options saved by the interrupted reproduction that are not given
/// now, then the ones given now (UsageError when the folder holds no reproduction).
std::vector<std::string> saved_reproduction(const std::string& out, const std::vector<std::string>& args,
                                            const po::variables_map& vm) {
  const std::string path = out + "/reproduce-options.json";
  std::vector<std::string> merged;
  if (std::filesystem::exists(path)) {
    for (const auto& [key, text] : saved_options(path))
      if (!given(vm, key.c_str())) merged.insert(merged.end(), {"--" + key, text});
  } else if (!std::filesystem::exists(out + "/crab/sweep-spec.json")) {  // a folder of an older crawlsim has sweeps only
    throw UsageError(out + ": nothing to resume (no reproduce-options.json: was a reproduction started in this folder?)");
  }
  merged.insert(merged.end(), args.begin(), args.end());
  return merged;
}

int run_reproduction(const po::options_description& all, const po::variables_map& vm, const std::vector<std::string>& args);
}  // namespace

int cmd_reproduce(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim reproduce options");
  desc.add_options()("help,h", "show this help")
      ("out", po::value<std::string>()->default_value("results"), "report folder")
      ("angles", po::value<std::string>()->default_value(kDefaultAngles), "Fig. 13a crab angles")
      ("radii", po::value<std::string>()->default_value("0.25:3:0.25"), "Fig. 13b/c radii [m]")
      ("resume", "continue an interrupted reproduction (with the grid options it was started with)");
  add_grid_options(desc, false);
  po::options_description all;  // --terrain is not a reproduce option, but gets a clear message
  all.add(desc).add_options()("terrain", po::value<std::string>(), "");
  const auto vm = parse_options("reproduce", all, args);
  if (vm.count("help")) {
    print_help("crawlsim reproduce [--out results] [--jobs N] [--robot R.json] [--starts N [--seed S]]\n"
               "                          [--kernel filtered|exact] [--resume]", desc,
               "  crawlsim reproduce                     # the paper's Fig. 13 a-c and eq. (5) into results/\n"
               "  crawlsim reproduce --out r --speeds 0.05:1.1:0.1 --angles 0:345deg:45deg   # a quick look\n"
               "  crawlsim reproduce --out r-exact --kernel exact   # the exact reference: the same files, slower\n"
               "  crawlsim reproduce --starts 16 --out r16         # 16 stances per cell: medians, quartile bands\n"
               "  crawlsim reproduce --terrain-density 0:0.4:0.05 --terrain-seeds 10 --out rt   # + forward on terrains\n"
               "writes OUT/{crab,turn,crab-turn}/ sweeps (with --terrain-density also OUT/terrain/: forward, crab angle 0, on\n"
               "random terrains), OUT/vmax.json, OUT/report.html, OUT/report.md, OUT/fig13*.svg, OUT/robot.svg\n");
    return kExitOk;
  }
  if (vm.count("terrain"))
    throw UsageError("crawlsim reproduce takes --terrain-density (random terrains); run one terrain file with crawlsim sweep --terrain");
  if (!vm.count("resume")) return run_reproduction(desc, vm, args);
  const auto merged = saved_reproduction(vm["out"].as<std::string>(), args, vm);
  return run_reproduction(desc, parse_options("reproduce", desc, merged), merged);
}

namespace {
/// The reproduction itself, from parsed options (with --resume: the saved ones merged in).
int run_reproduction(const po::options_description& all, const po::variables_map& vm, const std::vector<std::string>& args) {
  const std::string out = vm["out"].as<std::string>();
  const RobotConfig robot = load_robot_option(vm);
  std::vector<std::pair<std::string, SweepSpec>> sweeps;
  for (MotionType m : {MotionType::Crab, MotionType::Turn, MotionType::CrabTurn}) {
    SweepSpec spec = make_spec(m, vm, robot, vm[m == MotionType::Crab ? "angles" : "radii"].as<std::string>(), "left");
    spec.terrain = TerrainSweep{};
    sweeps.emplace_back(motion_type_name(m), std::move(spec));
  }
  if (vm.count("terrain-density")) sweeps.emplace_back("terrain", make_spec(MotionType::Crab, vm, robot, "0", "left"));
  for (const auto& [name, spec] : sweeps) {
    const std::string dir = out + "/" + name;
    if (!vm.count("resume") && std::filesystem::exists(dir + "/sweep-spec.json"))
      throw UsageError(dir + " already holds a sweep: continue the reproduction with --resume, or choose another --out");
  }
  const SweepOptions base = make_options(vm, out, "", joined("reproduce", args));
  const VmaxResult paper = compute_vmax(VmaxInputs{});
  const VmaxResult geom = compute_vmax(vmax_inputs_from_robot(robot.model, robot.file));
  const double stroke = robot.model.stroke_x();
  const double periodic_top = PeriodicGait::top_speed(stroke, robot.model.transfer.foot_speed, robot.model.transfer.clearance);
  ensure_directory(out);
  if (!vm.count("resume")) write_file_atomic(out + "/reproduce-options.json", nlohmann::json{{"options", grid_tokens(all, args)}}.dump(2) + "\n");
  nlohmann::json curve = nlohmann::json::array();
  for (int deg = 0; deg < 360; ++deg) {
    const auto v = directional_vmax(robot.model, deg * kPi / 180.0).vmax;
    nlohmann::json point{{"crab_angle_deg", deg}};
    point["V"] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    curve.push_back(point);
  }
  write_file_atomic(out + "/vmax.json",
                    nlohmann::json{{"paper_eq5", vmax_to_json(paper)},
                                   {"robot", vmax_to_json(geom)},
                                   {"robot_file", robot.file},
                                   {"robot_name", robot.model.name},
                                   {"robot_description", robot.source.value("description", std::string())},
                                   {"crab_angle_curve", curve},
                                   {"periodic_top_speed", periodic_top}}
                            .dump(2) + "\n");
  const auto t_start = std::chrono::steady_clock::now();
  for (const auto& [name, spec] : sweeps) {
    SweepOptions opt = base;
    opt.out_dir = out + "/" + name;
    opt.label = (name == "terrain" ? "terrain " : "fig13 ") + name;
    opt.resume = vm.count("resume") > 0;
    run_sweep(robot, spec, opt);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  write_file_atomic(out + "/provenance.json",
                    nlohmann::json{{"crawlsim_version", std::string(version())}, {"command_line", base.command_line},
                                   {"jobs", base.jobs}, {"kernel", kernel_name(base.kernel)}, {"wall_time_s", wall}}
                            .dump(2) + "\n");
  const std::string report = write_report(out);
  std::cout << "report: " << report << "\n";
  return kExitOk;
}
}  // namespace

int cmd_report(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim report options");
  desc.add_options()("help,h", "show this help")("dir", po::value<std::string>(), "results folder");
  po::positional_options_description pos;
  pos.add("dir", 1);
  const auto vm = parse_options("report", desc, args, &pos);
  if (vm.count("help") || !vm.count("dir")) {
    print_help("crawlsim report DIR", desc,
               "  crawlsim report results      # DIR/{crab,turn,crab-turn}/max_velocity.csv -> DIR/report.html, report.md\n");
    return vm.count("help") ? kExitOk : kExitBadInput;
  }
  const std::string report = write_report(vm["dir"].as<std::string>());
  std::cout << "report: " << report << "\n";
  return kExitOk;
}

}  // namespace crawlsim::cli
