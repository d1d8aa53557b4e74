// SPDX-License-Identifier: MIT
#include "run_options.hpp"

#include <cmath>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/envelope_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/motion/velocity_limiter.hpp"
#include "crawlsim/sim/command_recorder.hpp"
#include "crawlsim/sim/motion_guard.hpp"
#include "crawlsim/io/terrain_config.hpp"

namespace crawlsim::cli {

nlohmann::json RunInputs::config() const {
  const nlohmann::json m = command ? nlohmann::json{{"type", command_type_name(*command)},
                                                    {"file", command->file},
                                                    {"duration", motion.duration},
                                                    {"planner", guard ? "guard" : "none"}}
                                    : motion_to_json(motion);
  nlohmann::json j{{"robot", robot.source}, {"robot_file", robot.file}, {"motion", m},
                   {"gait", gait_to_json(gait, true)}, {"sample_period", options.sample_period}};
  const PerLeg<Vec2> feet_B = robot.model.initial_feet_B(start_crab_angle);
  for (LegId leg : kAllLegs) j["initial_feet_B"][std::string(leg_name(leg))] = {feet_B[leg].x(), feet_B[leg].y()};
  if (!terrain_source.is_null()) {
    j["terrain"] = terrain_source;
    j["terrain_file"] = terrain_file;
  }
  if (!envelope_source.is_null()) {
    j["envelope"] = envelope_source;
    j["envelope_file"] = envelope_file;
  }
  if (start) {
    j["start"] = start->to_json();
    j["start"]["seed"] = start_spec.seed;
    j["start"]["perturb"] = start_spec.perturb;
    j["start"]["margin"] = start_spec.margin;
  }
  return j;
}

void add_run_options(po::options_description& desc) {
  desc.add_options()("robot", po::value<std::string>(), "robot config (default: embedded dresscher2014)")
      ("motion", po::value<std::string>()->default_value("crab"),
       "crab | turn | crab-turn | M.json; a commanded motion (segments, path JSON or a t,vx,vy,omega .csv) runs from rest")
      ("gait", po::value<std::string>()->default_value("wave"), "wave | random | periodic | G.json")
      ("speed", po::value<double>(), "CoM speed [m/s] (default 0.3)")
      ("crab-angle", po::value<std::string>(), "crab angle, radians or e.g. 45deg (default 0)")
      ("radius", po::value<double>(), "turn radius [m] (default 2)")
      ("direction", po::value<std::string>(), "left | right (turns; default left)")
      ("duration", po::value<double>(), "run length [s] (default 25; commanded: the command's end + 2 s, guarded: + max(2 s, half the command's time))")
      ("sample-period", po::value<double>()->default_value(0.01), "timeline sampling [s]")
      ("kernel", po::value<std::string>()->default_value("filtered"), kKernelHelp)
      ("start", po::value<int>(), "start the feet from a sweep's start K (0: the config's stance; see --seed)")
      ("terrain", po::value<std::string>(), "terrain config T.json: forbidden zones the feet must avoid (crawlsim terrain)")
      ("planner", po::value<std::string>(), "commanded motions: guard (default: stop the body before a margin runs out) | none")
      ("envelope", po::value<std::string>(), "commanded motions: clamp the command to E.json's speeds (crawlsim envelope)");
  add_start_options(desc, false);
}

namespace {

void read_motion_option(const po::variables_map& vm, RunInputs& in) {
  const std::string text = vm["motion"].as<std::string>();
  if (parse_motion_type(text) || !looks_like_file(text)) {
    in.motion = motion_name_or_file(text);
    return;
  }
  auto any = load_any_motion_file(text);
  if (auto* c = std::get_if<CommandSpec>(&any)) in.command = std::move(*c);
  else in.motion = std::get<MotionSpec>(any);
}

void read_fig12_options(const po::variables_map& vm, RunInputs& in) {
  for (const char* o : {"planner", "envelope"})
    if (vm.count(o))
      throw UsageError(std::string("--") + o + " applies to commanded motions (segments, path, a .csv stream): Fig. 12's motions keep the "
                       "paper's experiment, at full speed from t = 0");
  if (in.motion.type == MotionType::Crab)
    for (const char* o : {"radius", "direction"})
      if (vm.count(o)) throw UsageError(std::string("--") + o + " applies to turns (turn, crab-turn); a crab motion has none");
  bounded_option(vm, "speed", limits::kMinSpeed, limits::kMaxSpeed, in.motion.speed);
  bounded_option(vm, "radius", limits::kMinRadius, limits::kMaxRadius, in.motion.radius);
  positive_option(vm, "duration", in.motion.duration);
  bounded_option(vm, "duration", limits::kMinDuration, limits::kMaxDuration, in.motion.duration);
  if (vm.count("crab-angle")) in.motion.crab_angle = angle_option(vm, "crab-angle");
  if (vm.count("direction")) {
    const std::string d = vm["direction"].as<std::string>();
    if (d != "left" && d != "right") throw UsageError("--direction: expected left or right, got '" + d + "'");
    in.motion.direction = d == "left" ? 1 : -1;
  }
  in.start_crab_angle = in.motion.crab_angle;
}

/// --envelope E.json: the command clamped to the table of the run's gait.
void apply_envelope(const std::string& path, RunInputs& in) {
  const nlohmann::json doc = load_json_file(path, kMaxConfigBytes);
  const VelocityEnvelope env = parse_envelope(doc, path);
  const std::string gait = gait_mode_name(in.gait.mode);
  const EnvelopeTable* table = env.table_for(gait);
  if (!table) {
    std::string have;
    for (const EnvelopeTable& t : env.tables) have += (have.empty() ? "" : ", ") + t.gait;
    throw ConfigError(path, "/tables", "holds the envelope of the " + have + " gait, not of the run's " + gait +
                                           " gait (build one from a sweep of that gait: crawlsim envelope)");
  }
  ClampedCommand clamped;
  try {
    clamped = clamp_command(*in.command, *table, in.robot.model.com_B, 0.0, limits::kMaxDuration);
  } catch (const ConfigError& e) {
    throw ConfigError(e.file(), e.pointer(), e.problem() + " (--envelope " + path + ")");
  }
  in.command = std::move(clamped.spec);
  in.clamps = clamped.clamps;
  in.envelope_source = doc;
  in.envelope_file = path;
}

/// A commanded run lasts --duration, else until its reference has come to rest plus this [s];
/// with the guard, plus this share of the command's time too (the guard slows the body).
constexpr double kSettleTime = 2.0;
constexpr double kGuardSlack = 0.5;

void read_commanded_options(const po::variables_map& vm, RunInputs& in) {
  if (vm.count("planner")) {
    const std::string p = vm["planner"].as<std::string>();
    if (p != "guard" && p != "none") throw UsageError("--planner: expected guard or none, got '" + p + "'");
    in.guard = p == "guard";
  }
  for (const char* o : {"speed", "crab-angle", "radius", "direction"})
    if (vm.count(o))
      throw UsageError(std::string("--") + o + " applies to Fig. 12's motions (crab, turn, crab-turn); " + in.command->file +
                       " is a commanded motion, which gives its own");
  if (in.gait.mode == GaitMode::Periodic)
    throw UsageError("the periodic gait's schedule needs a motion known in advance: " + in.command->file +
                     " is commanded (use --gait wave or random)");
  if (vm.count("envelope")) apply_envelope(vm["envelope"].as<std::string>(), in);
  const auto reference = make_reference(*in.command, in.robot.model.com_B, 0.0);
  const double end = reference->end_time();
  const double slack = in.guard ? std::max(kSettleTime, kGuardSlack * end) : kSettleTime;
  in.motion.duration = std::isfinite(end) ? std::min(end + slack, limits::kMaxDuration) : paper::kRunDuration;
  if (vm.count("duration")) {
    positive_option(vm, "duration", in.motion.duration);
    bounded_option(vm, "duration", limits::kMinDuration, limits::kMaxDuration, in.motion.duration);
  }
  in.start_crab_angle = CommandedMotion(in.robot.model, *reference).start_crab_angle_B();
}

}  // namespace

RunInputs read_run_inputs(const po::variables_map& vm, const std::string& command) {
  RunInputs in{load_robot_option(vm), {}, gait_name_or_file(vm["gait"].as<std::string>()), {}, std::nullopt, {}, {}, {}};
  read_motion_option(vm, in);
  if (in.command) read_commanded_options(vm, in);
  else read_fig12_options(vm, in);
  bounded_option(vm, "sample-period", limits::kMinPeriod, limits::kMaxSamplePeriod, in.options.sample_period);
  in.options.kernel = kernel_option(vm);
  in.start_spec = start_options(vm);
  if (vm.count("terrain")) {
    TerrainConfig t = load_terrain_file(vm["terrain"].as<std::string>());
    check_terrain_for_robot(t.terrain, in.robot.model, t.file, {in.start_crab_angle});
    in.terrain_source = t.source;
    in.terrain_file = t.file;
    in.options.terrain = std::make_shared<const Terrain>(std::move(t.terrain));
  }
  if (vm.count("start")) {
    const int k = vm["start"].as<int>();
    if (k < 0 || k >= limits::kMaxStarts) throw UsageError("--start must be from 0 to " + std::to_string(limits::kMaxStarts - 1));
    if (in.gait.mode == GaitMode::Periodic)
      throw UsageError("--start does not apply to the periodic gait: its schedule places the feet");
    in.start = start_stance(in.robot.model, in.start_spec, k, in.options.terrain.get());
    in.robot.model = with_stance(in.robot.model, *in.start);
    if (in.options.terrain) check_terrain_for_robot(*in.options.terrain, in.robot.model, in.terrain_file, {in.start_crab_angle});
  } else if (given(vm, "seed") || vm.count("perturb") || given(vm, "start-margin")) {
    throw UsageError("--seed, --perturb and --start-margin choose the stance of a start: give --start K");
  }
  limits::check_run_work(in.motion, in.gait, in.options.sample_period, command);
  return in;
}

RunResult run_inputs(const RunInputs& in) {
  if (!in.command) return Simulator(in.robot.model, in.motion, in.gait, in.options).run();
  const auto reference = make_reference(*in.command, in.robot.model.com_B, 0.0);
  CommandedMotion source(in.robot.model, *reference);
  CommandRecorder recorder(source, in.clamps);
  MotionGuard guard(in.robot.model, source, in.gait, in.options.terrain.get(), transfer_deviation_bound(in.robot.model),
                    com_deviation_bound(in.robot.model), in.motion.duration);
  SimOptions options = in.options;
  if (in.guard) options.planner = &guard;
  options.observers.push_back(&recorder);
  if (options.record) options.timeline_columns.push_back(&recorder);
  RunResult r = Simulator(in.robot.model, source, in.motion.duration, in.gait, options).run();
  r.command = recorder.summary(r);
  return r;
}

std::string motion_label(const RunInputs& in) {
  if (in.command) return "commanded " + command_type_name(*in.command) + " (" + in.command->file + ")";
  return motion_type_name(in.motion.type) + " at " + format_double(in.motion.speed, "%g") + " m/s";
}

}  // namespace crawlsim::cli
