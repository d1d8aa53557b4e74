// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/sim/simulator.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {
std::string fmt(double v) { return format_double(v, "%.10g"); }
std::string fmt17(double v) { return format_double(v, "%.17g"); }
std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
std::string actuator_columns(const RunRecord* r) {
  if (!r || !r->actuators) return std::string(7, ',');
  const ActuatorEnvelope& a = *r->actuators;
  const bool f = a.forces, j = a.joints, fj = a.forces && a.joints;
  auto col = [](bool on, double v) { return "," + (on ? fmt(v) : std::string()); };
  return col(f, a.peak_normal_force_N) + col(f, a.max_friction_coefficient) + col(fj, a.peak_torque_Nm[0]) +
         col(fj, a.peak_torque_Nm[1]) + col(fj, a.peak_torque_Nm[2]) + col(j, a.peak_joint_speed_rad_s) +
         col(fj, a.peak_power_W);
}
}  // namespace

namespace {
/// Decimal places of a number's spelling ("0.05" 2, "2.5e-3" 4, "10" 0), at most 20.
int decimals_of(const std::string& text) {
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const auto dot = mantissa.find('.');
  const long places = dot == std::string::npos ? 0 : static_cast<long>(mantissa.size() - dot - 1);
  const long exponent = e == std::string::npos ? 0 : std::strtol(text.c_str() + e + 1, nullptr, 10);
  return static_cast<int>(std::clamp(places - exponent, 0L, 20L));
}

/// Whether direction x [rad] repeats one in `seen` (within 1e-9 rad, modulo a full turn); adds it if not.
bool repeats_direction(std::set<double>& seen, double x) {
  const double turn = 2.0 * kPi;
  double d = std::fmod(x, turn);
  if (d < 0.0) d += turn;
  const auto near = [&](double y) {
    const auto it = seen.lower_bound(y - 1e-9);
    return it != seen.end() && *it <= y + 1e-9;
  };
  if (near(d) || near(d - turn) || near(d + turn)) return true;
  seen.insert(d);
  return false;
}
}  // namespace

std::vector<double> Grid::values() const {
  std::vector<double> v;
  std::set<double> directions;
  for (long i = 0;; ++i) {
    double u = from;
    if (i > 0) {
      u = from + static_cast<double>(i) * step;
      if (decimals >= 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*f", decimals, u);
        u = std::strtod(buf, nullptr);
      }
    }
    if (u > to + 1e-9 * step) break;
    const double x = in_unit(u);
    if (!angles || !repeats_direction(directions, x)) v.push_back(x);
    if (i + 1 >= limits::kMaxGridValues) break;
  }
  return v;
}

Grid Grid::parse(const std::string& text, bool angles, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string p;
  while (std::getline(ss, p, ':')) parts.push_back(p);
  Grid g;
  g.angles = angles;
  const auto zero = [](const std::string& s) { return parse_number(s) == std::optional<double>(0.0); };
  const auto n_deg = std::count_if(parts.begin(), parts.end(), [](const std::string& s) { return has_degree_suffix(s); });
  const auto n_zero = std::count_if(parts.begin(), parts.end(), zero);
  g.degrees = angles && n_deg > 0 && n_deg + n_zero == static_cast<std::ptrdiff_t>(parts.size());
  const bool snap = !angles || g.degrees || n_deg == 0;
  const bool degrees = g.degrees;
  auto value = [&](const std::string& s) {
    const auto v = degrees ? parse_number(s.substr(0, s.size() - 3)) : angles ? parse_angle(s) : parse_number(s);
    if (!v || !std::isfinite(g.in_unit(*v))) throw UsageError("--" + option + ": '" + s + "' is not a number" + (angles ? " or angle" : ""));
    return *v;
  };
  auto bounded = [&](double v) {
    if (angles && std::abs(g.in_unit(v)) > limits::kMaxAngle)
      throw UsageError("--" + option + ": angles must be " + limits::range_text(-360, 360) + " deg");
    return v;
  };
  if (parts.size() == 1) {
    g.from = g.to = bounded(value(parts[0]));
    g.step = 1.0;
    return g;
  }
  if (parts.size() != 3) throw UsageError("--" + option + ": expected FROM:TO:STEP, got '" + text + "'");
  g.from = bounded(value(parts[0]));
  g.to = bounded(value(parts[1]));
  g.step = value(parts[2]);
  const auto spelling = [&](const std::string& p) { return degrees ? p.substr(0, p.size() - 3) : p; };
  if (snap) g.decimals = std::max(decimals_of(spelling(parts[0])), decimals_of(spelling(parts[2])));
  if (!(g.step > 0.0)) throw UsageError("--" + option + ": STEP must be positive");
  if (angles && g.in_unit(g.step) > 2.0 * kPi + 1e-12) throw UsageError("--" + option + ": STEP must be at most 360 deg");
  if (g.to < g.from) throw UsageError("--" + option + ": TO must not be below FROM");
  if (!((g.to - g.from) / g.step < static_cast<double>(limits::kMaxGridValues)))
    throw UsageError("--" + option + ": more than " + std::to_string(limits::kMaxGridValues) + " grid values");
  return g;
}

std::optional<std::pair<int, int>> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size() || slash > 7 || text.size() - slash - 1 > 7)
    return std::nullopt;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (i != slash && !std::isdigit(static_cast<unsigned char>(text[i]))) return std::nullopt;
  const int k = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
  if (k < 1 || k > n || n > limits::kMaxGridRuns) return std::nullopt;
  return std::make_pair(k, n);
}

std::pair<int, int> read_shard(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  if (!root.has("shard")) return {1, 1};
  const JsonNode s = root.at("shard");
  const auto kn = parse_shard(s.as_string());
  if (!kn) s.fail("expected K/N with 1 <= K <= N, found \"" + s.as_string() + "\"");
  return *kn;
}

nlohmann::json TerrainSweep::to_json() const {
  if (!generated()) return {{"file", file_source}};
  return {{"densities", densities}, {"seeds", seeds}, {"seed", seed}, {"cell", cell}, {"clearance", clearance}};
}

int SweepSpec::starts_of(GaitMode g) const { return g == GaitMode::Periodic ? 1 : starts.count; }

long SweepSpec::run_count() const {
  const double dirs = motion == MotionType::Crab ? 1.0 : static_cast<double>(directions.size());
  double cells = 0.0;
  for (GaitMode g : gaits) cells += static_cast<double>(starts_of(g));
  const double n = cells * static_cast<double>(params.size()) * dirs * static_cast<double>(terrain.count()) *
                   static_cast<double>(speeds.size());
  return n > 1e15 ? static_cast<long>(1e15) : static_cast<long>(n);
}

void check_sweep_size(const SweepSpec& spec, const std::string& where) {
  if (spec.run_count() > limits::kMaxGridRuns)
    throw UsageError(where + ": " + std::to_string(spec.run_count()) + " runs (gaits × parameters × directions × terrains × starts × speeds), more than " +
                     std::to_string(limits::kMaxGridRuns));
  MotionSpec m;
  m.duration = spec.duration;
  limits::check_run_work(m, spec.gait, limits::kMaxSamplePeriod, where);
}

nlohmann::json SweepSpec::to_json() const {
  nlohmann::json j;
  j["motion"] = motion_type_name(motion);
  nlohmann::json g = nlohmann::json::array();
  for (GaitMode m : gaits) g.push_back(gait_mode_name(m));
  j["gaits"] = g;
  j[motion == MotionType::Crab ? "crab_angles" : "radii"] = params;
  j["directions"] = directions;
  j["speeds"] = speeds;
  j["duration"] = duration;
  nlohmann::json gait_json = gait_to_json(gait);
  gait_json.erase("mode");
  j["gait"] = gait_json;
  if (starts.count > 1) j["starts"] = starts.to_json();
  if (terrain.any()) j["terrain"] = terrain.to_json();
  j["robot"] = robot_source;
  return j;
}

nlohmann::json RunRecord::to_json() const {
  nlohmann::json j{{"id", id},           {"success", success},     {"end_time", end_time},   {"reason", reason},
                   {"leg", leg},         {"transfers", transfers}, {"distance", distance}, {"min_margin", min_margin}};
  if (actuators)
    j["actuators"] = {{"forces", actuators->forces},
                      {"joints", actuators->joints},
                      {"peak_normal_force_N", actuators->peak_normal_force_N},
                      {"max_friction_coefficient", actuators->max_friction_coefficient},
                      {"peak_torque_Nm", actuators->peak_torque_Nm},
                      {"peak_joint_speed_rad_s", actuators->peak_joint_speed_rad_s},
                      {"peak_power_W", actuators->peak_power_W},
                      {"limit_excursions", actuators->limit_excursions}};
  if (!spec.empty()) j["spec"] = spec;
  if (!kernel.empty()) {
    j["kernel"] = kernel;
    j["kernel_decisions"] = kernel_decisions;
    j["kernel_fallbacks"] = kernel_fallbacks;
  }
  return j;
}

nlohmann::json kernel_summary(const std::vector<RunRecord>& records) {
  nlohmann::json out = nlohmann::json::object();
  for (const RunRecord& r : records) {
    const std::string k = r.kernel.empty() ? "unrecorded" : r.kernel;
    nlohmann::json& e = out[k];
    if (e.is_null()) e = {{"runs", 0}, {"decisions", 0}, {"fallbacks", 0}};
    e["runs"] = e["runs"].get<long>() + 1;
    e["decisions"] = e["decisions"].get<long>() + r.kernel_decisions;
    e["fallbacks"] = e["fallbacks"].get<long>() + r.kernel_fallbacks;
  }
  return out;
}

std::optional<RunRecord> RunRecord::from_line(const std::string& line) {
  try {
    const nlohmann::json j = parse_json_text(line, "checkpoint");
    const JsonNode n(j, "checkpoint", "");
    RunRecord r;
    r.id = n.at("id").as_integer_in(0, static_cast<int>(limits::kMaxGridRuns));
    const JsonNode ok = n.at("success");
    if (!ok.raw().is_boolean()) ok.fail("expected true or false");
    r.success = ok.raw().get<bool>();
    r.end_time = n.number_in("end_time", 0.0, limits::kMaxDuration);
    r.reason = n.string("reason");
    if (r.reason.size() > 200 || std::any_of(r.reason.begin(), r.reason.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20; }))
      n.at("reason").fail("expected a one-line failure reason of at most 200 characters");
    r.leg = n.one_of("leg", {"", "LF", "RF", "RR", "LR"});
    if (r.success && !(r.reason.empty() && r.leg.empty())) n.at("reason").fail("a successful run has no failure reason or leg");
    if (!r.success && r.reason.empty()) n.at("reason").fail("a failed run names its failure reason");
    r.transfers = n.at("transfers").as_integer_in(0, 1 << 30);
    r.distance = n.number_in("distance", 0.0, limits::kMaxSpeed * limits::kMaxDuration);
    r.min_margin = n.number_in("min_margin", -limits::kMaxWorldCoordinate, limits::kMaxWorldCoordinate);
    if (j.contains("actuators")) {
      const JsonNode a = n.at("actuators");
      const auto flag = [&](const char* key) {
        const JsonNode f = a.at(key);
        if (!f.raw().is_boolean()) f.fail("expected true or false");
        return f.raw().get<bool>();
      };
      const double big = 1e12;
      ActuatorEnvelope e;
      e.forces = flag("forces");
      e.joints = flag("joints");
      e.peak_normal_force_N = a.number_in("peak_normal_force_N", 0.0, big);
      e.max_friction_coefficient = a.number_in("max_friction_coefficient", 0.0, big);
      const JsonNode tau = a.at("peak_torque_Nm");
      if (tau.array_size() != 3) tau.fail("expected 3 numbers");
      for (std::size_t i = 0; i < 3; ++i) e.peak_torque_Nm[i] = tau.at(i).as_number_in(0.0, big);
      e.peak_joint_speed_rad_s = a.number_in("peak_joint_speed_rad_s", 0.0, big);
      e.peak_power_W = a.number_in("peak_power_W", 0.0, big);
      e.limit_excursions = a.at("limit_excursions").as_integer_in(0, 1 << 30);
      r.actuators = e;
    }
    if (j.contains("spec")) r.spec = n.string("spec");
    if (j.contains("kernel")) {
      r.kernel = n.one_of("kernel", {"filtered", "exact"});
      r.kernel_decisions = n.at("kernel_decisions").as_integer_in(0, 1 << 30);
      r.kernel_fallbacks = n.at("kernel_fallbacks").as_integer_in(0, static_cast<int>(r.kernel_decisions));
    }
    return r;
  } catch (const ConfigError&) {
    return std::nullopt;
  }
}

namespace {
StartSpec read_starts(const JsonNode& n) {
  n.require_object();
  n.allow_only({"count", "seed", "perturb", "margin"});
  if (n.number_in("perturb", 0.0, limits::kMaxLength) > 0.0 && n.number_in("margin", 0.0, limits::kMaxLength) > 0.0)
    n.at("margin").fail("margin applies to random stances; it cannot be combined with perturb");
  StartSpec s;
  s.count = n.at("count").as_integer_in(1, limits::kMaxStarts);
  const JsonNode seed = n.at("seed");
  const double v = seed.as_number_in(0.0, limits::kMaxSeed);
  if (v != std::floor(v)) seed.fail("expected a whole number");
  s.seed = static_cast<std::uint64_t>(v);
  s.perturb = n.number_in("perturb", 0.0, limits::kMaxLength);
  s.margin = n.number_in("margin", 0.0, limits::kMaxLength);
  return s;
}
TerrainSweep read_terrain_sweep(const JsonNode& n, const std::string& file) {
  n.require_object();
  TerrainSweep t;
  if (n.has("file")) {
    n.allow_only({"file"});
    t.file_source = n.at("file").raw();
    t.file = file + "#/terrain/file";
    parse_terrain(t.file_source, t.file);
    return t;
  }
  n.allow_only({"densities", "seeds", "seed", "cell", "clearance"});
  const JsonNode d = n.at("densities");
  const std::size_t count = d.array_size();
  if (count == 0 || count > static_cast<std::size_t>(limits::kMaxGridValues)) d.fail("expected 1 to " + std::to_string(limits::kMaxGridValues) + " densities");
  for (std::size_t i = 0; i < count; ++i) t.densities.push_back(d.at(i).as_number_in(0.0, limits::kMaxTerrainDensity));
  t.seeds = n.at("seeds").as_integer_in(1, limits::kMaxTerrainSeeds);
  const JsonNode seed = n.at("seed");
  const double v = seed.as_number_in(0.0, limits::kMaxSeed);
  if (v != std::floor(v)) seed.fail("expected a whole number");
  t.seed = static_cast<std::uint64_t>(v);
  t.cell = n.number_in("cell", limits::kMinTerrainCell, limits::kMaxTerrainCell);
  t.clearance = n.number_in("clearance", limits::kMinTerrainClearance, limits::kMaxTerrainClearance);
  return t;
}
}  // namespace

SweepSpec SweepSpec::from_json(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  root.require_object();
  const std::string motion = root.one_of("motion", {"crab", "turn", "crab-turn"});
  const bool crab = motion == "crab";
  const char* params_key = crab ? "crab_angles" : "radii";
  root.allow_only({"motion", "gaits", crab ? "crab_angles" : "radii", "directions", "speeds", "duration", "gait", "starts",
                   "terrain", "robot", "crawlsim_version", "shard"});
  SweepSpec spec;
  spec.motion = *parse_motion_type(motion);
  auto array_of = [&](const char* key, auto read) {
    const JsonNode a = root.at(key);
    const std::size_t n = a.array_size();
    if (n == 0 || n > static_cast<std::size_t>(limits::kMaxGridValues))
      a.fail("expected 1 to " + std::to_string(limits::kMaxGridValues) + " values");
    for (std::size_t i = 0; i < n; ++i) read(a.at(i));
  };
  spec.gaits.clear();
  array_of("gaits", [&](const JsonNode& g) {
    const auto mode = parse_gait_mode(g.as_string());
    if (!mode) g.fail("unknown gait \"" + g.as_string() + "\" (expected wave, random or periodic)");
    if (std::find(spec.gaits.begin(), spec.gaits.end(), *mode) != spec.gaits.end()) g.fail("gait listed twice");
    spec.gaits.push_back(*mode);
  });
  std::set<double> seen;
  array_of(params_key, [&](const JsonNode& v) {
    const double x = crab ? v.as_number_in(-limits::kMaxAngle, limits::kMaxAngle) : v.as_number_in(limits::kMinRadius, limits::kMaxRadius);
    if (!seen.insert(x).second) v.fail("listed twice");
    spec.params.push_back(x);
  });
  spec.directions.clear();
  array_of("directions", [&](const JsonNode& d) {
    const int v = d.as_integer_in(-1, 1);
    if (v == 0) d.fail("expected 1 (left) or -1 (right)");
    if (std::find(spec.directions.begin(), spec.directions.end(), v) != spec.directions.end()) d.fail("listed twice");
    spec.directions.push_back(v);
  });
  seen.clear();
  array_of("speeds", [&](const JsonNode& v) {
    const double x = v.as_number_in(limits::kMinSpeed, limits::kMaxSpeed);
    if (!seen.insert(x).second) v.fail("listed twice");
    spec.speeds.push_back(x);
  });
  spec.duration = root.number_in("duration", limits::kMinDuration, limits::kMaxDuration);
  nlohmann::json gait = root.at("gait").raw();
  if (!gait.is_object()) root.at("gait").fail("expected an object");
  gait["mode"] = "wave";
  spec.gait = parse_gait(gait, file + "#/gait");
  if (root.has("starts")) spec.starts = read_starts(root.at("starts"));
  if (root.has("terrain")) spec.terrain = read_terrain_sweep(root.at("terrain"), file);
  spec.robot_source = root.at("robot").raw();
  parse_robot(spec.robot_source, file + "#/robot");
  try {
    check_sweep_size(spec, file);
  } catch (const UsageError& e) {
    root.fail(e.what());
  }
  return spec;
}

std::string spec_fingerprint(const SweepSpec& spec) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : spec.to_json().dump()) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::vector<RunSpec> enumerate_runs(const SweepSpec& spec) {
  std::vector<RunSpec> runs;
  long id = 0;
  const std::vector<int> dirs = spec.motion == MotionType::Crab ? std::vector<int>{1} : spec.directions;
  for (GaitMode g : spec.gaits)
    for (double p : spec.params)
      for (int d : dirs)
        for (int t = 0; t < spec.terrain.count(); ++t)
          for (int k = 0; k < spec.starts_of(g); ++k)
            for (double v : spec.speeds) runs.push_back(RunSpec{id++, g, p, d, t, k, v});
  return runs;
}

namespace {
/// The directions of motion [rad] the sweep's runs start in: its crab angles, or forward (turns).
std::vector<double> start_directions(const SweepSpec& spec) {
  return spec.motion == MotionType::Crab ? spec.params : std::vector<double>{0.0};
}
}  // namespace

std::vector<std::shared_ptr<const Terrain>> sweep_terrains(const SweepSpec& spec, const RobotModel& robot) {
  const TerrainSweep& ts = spec.terrain;
  if (!ts.any()) return {nullptr};
  std::vector<std::shared_ptr<const Terrain>> out;
  if (!ts.generated()) {
    auto cfg = parse_terrain(ts.file_source, ts.file);
    check_terrain_for_robot(cfg.terrain, robot, ts.file, start_directions(spec));
    out.push_back(std::make_shared<const Terrain>(std::move(cfg.terrain)));
    return out;
  }
  for (double density : ts.densities)
    for (int k = 0; k < ts.seeds; ++k) {
      Terrain t;
      t.clearance = ts.clearance;
      t.cells = CellField{ts.cell, density, ts.seed + static_cast<std::uint64_t>(k), start_clear_box(robot, ts.cell)};
      out.push_back(std::make_shared<const Terrain>(std::move(t)));
    }
  return out;
}

std::vector<StartStance> sweep_stances(const SweepSpec& spec, const RobotModel& robot,
                                       const std::vector<std::shared_ptr<const Terrain>>& terrains) {
  const Terrain* file_terrain = spec.terrain.generated() ? nullptr : terrains.front().get();
  std::vector<StartStance> stances = start_stances(robot, spec.starts, file_terrain);
  if (file_terrain && robot.start_com_offset_motion)
    for (const StartStance& st : stances)
      try {
        check_terrain_for_robot(*file_terrain, with_stance(robot, st), spec.terrain.file,
                                start_directions(spec));
      } catch (const ConfigError& e) {
        throw UsageError("start " + std::to_string(st.start) + ": " + e.what());
      }
  return stances;
}

RunRecord execute_run(const RobotModel& robot, const SweepSpec& spec, const RunSpec& run,
                      const std::vector<StartStance>& stances, const std::vector<std::shared_ptr<const Terrain>>& terrains,
                      KernelKind kernel) {
  MotionSpec m;
  m.type = spec.motion;
  m.speed = run.speed;
  m.duration = spec.duration;
  m.direction = run.direction;
  if (spec.motion == MotionType::Crab) m.crab_angle = run.param;
  else m.radius = run.param;
  GaitParams g = spec.gait;
  g.mode = run.gait;
  SimOptions o;
  o.record = false;
  o.kernel = kernel;
  o.terrain = terrains.at(static_cast<std::size_t>(run.terrain));
  const RunResult r = run.start == 0 ? Simulator(robot, m, g, o).run()
                                     : Simulator(with_stance(robot, stances.at(static_cast<std::size_t>(run.start))), m, g, o).run();
  RunRecord rec;
  rec.id = run.id;
  rec.success = r.success;
  rec.end_time = r.end_time;
  rec.reason = r.failure_reason;
  rec.leg = r.failure_leg ? std::string(leg_name(*r.failure_leg)) : std::string();
  rec.transfers = r.transfers;
  rec.distance = r.distance;
  rec.min_margin = std::isfinite(r.min_margin) ? r.min_margin : 0.0;
  if (r.actuators) rec.actuators = r.actuators->envelope();
  rec.kernel = kernel_name(kernel);
  rec.kernel_decisions = r.kernel.decisions;
  rec.kernel_fallbacks = r.kernel.fallbacks;
  return rec;
}

namespace {
std::string terrain_columns(const SweepSpec& spec, const RunSpec& s) {
  if (!spec.terrain.generated()) return "";
  const int seeds = spec.terrain.seeds;
  return fmt(spec.terrain.densities[static_cast<std::size_t>(s.terrain / seeds)]) + "," +
         std::to_string(spec.terrain.seed + static_cast<std::uint64_t>(s.terrain % seeds)) + ",";
}
}  // namespace

std::string runs_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records) {
  std::string out = "id,motion,gait," + std::string(spec.motion == MotionType::Crab ? "crab_angle_rad" : "radius_m") +
                    ",direction," + std::string(spec.terrain.generated() ? "terrain_density,terrain_seed," : "") +
                    "start,speed_mps,success,end_time_s,failure_reason,failure_leg,transfers,distance_m,min_margin_m\n";
  for (const RunRecord& r : records) {
    const RunSpec& s = runs[static_cast<std::size_t>(r.id)];
    out += std::to_string(r.id) + "," + motion_type_name(spec.motion) + "," + gait_mode_name(s.gait) + "," +
           format_shortest(s.param) + "," + (s.direction > 0 ? "left" : "right") + "," + terrain_columns(spec, s) +
           std::to_string(s.start) + "," + format_shortest(s.speed) + "," + (r.success ? "1" : "0") + "," + fmt17(r.end_time) + "," + csv_text(r.reason) + "," + r.leg + "," +
           std::to_string(r.transfers) + "," + fmt17(r.distance) + "," + fmt17(r.min_margin) + "\n";
  }
  return out;
}

namespace {

struct CellKey {
  int gait_index;
  std::size_t param_index;
  int direction;
  int density_index;  ///< generated terrains: index into TerrainSweep::densities, else 0
  bool operator<(const CellKey& o) const {
    return std::tie(gait_index, param_index, direction, density_index) <
           std::tie(o.gait_index, o.param_index, o.direction, o.density_index);
  }
};

/// The speed curve of one start in one cell: highest successful speed, highest contiguous one,
/// first failure and the fastest successful run.
struct StartCurve {
  double best = 0.0, contiguous = 0.0, first_fail = 0.0;
  bool any_fail = false;
  std::string first_reason;
  const RunRecord* fastest = nullptr;
};

StartCurve curve_of(std::vector<std::pair<double, const RunRecord*>> list) {
  std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  StartCurve c;
  for (const auto& [v, r] : list) {
    if (r->success) {
      c.best = v;
      c.fastest = r;
      if (!c.any_fail) c.contiguous = v;
    } else if (!c.any_fail) {
      c.any_fail = true;
      c.first_fail = v;
      c.first_reason = r->reason + (r->leg.empty() ? "" : " (" + r->leg + ")");
    }
  }
  return c;
}

using Cells = std::map<CellKey, std::map<int, std::vector<std::pair<double, const RunRecord*>>>>;

Cells cells_of(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records) {
  Cells cells;
  for (const RunRecord& r : records) {
    const RunSpec& s = runs[static_cast<std::size_t>(r.id)];
    const int gi = static_cast<int>(std::find(spec.gaits.begin(), spec.gaits.end(), s.gait) - spec.gaits.begin());
    const std::size_t pi = static_cast<std::size_t>(std::find(spec.params.begin(), spec.params.end(), s.param) - spec.params.begin());
    const int seeds = spec.terrain.generated() ? spec.terrain.seeds : 1;
    cells[{gi, pi, s.direction, s.terrain / seeds}][(s.terrain % seeds) * spec.starts.count + s.start].emplace_back(s.speed, &r);
  }
  return cells;
}

std::string cell_columns(const SweepSpec& spec, const CellKey& key) {
  const double param = spec.params[key.param_index];
  return motion_type_name(spec.motion) + "," + gait_mode_name(spec.gaits[static_cast<std::size_t>(key.gait_index)]) + "," +
         fmt(param) + (spec.motion == MotionType::Crab ? "," + fmt(param * 180.0 / kPi) : std::string()) + "," +
         (key.direction > 0 ? "left" : "right") +
         (spec.terrain.generated() ? "," + fmt(spec.terrain.densities[static_cast<std::size_t>(key.density_index)]) : std::string());
}

std::string cell_header(const SweepSpec& spec) {
  return "motion,gait," + std::string(spec.motion == MotionType::Crab ? "crab_angle_rad,crab_angle_deg" : "radius_m") +
         ",direction" + (spec.terrain.generated() ? ",terrain_density" : "");
}

}  // namespace

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::string max_velocity_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs,
                             const std::vector<RunRecord>& records, std::optional<double> vmax,
                             const std::vector<std::optional<double>>& vmax_alpha) {
  const bool many = spec.starts.count > 1 || (spec.terrain.generated() && spec.terrain.seeds > 1);
  std::string out = cell_header(spec) +
                    ",max_success_speed_mps,max_contiguous_speed_mps,first_failure_speed_mps,first_failure_reason,"
                    "ratio_to_vmax,vmax_eq4_mps" + std::string(vmax_alpha.empty() ? "" : ",vmax_alpha_mps") +
                    ",peak_normal_force_N,max_friction_coefficient,peak_torque_hip_yaw_Nm,"
                    "peak_torque_hip_pitch_Nm,peak_torque_knee_Nm,peak_joint_speed_rad_s,peak_power_W" +
                    std::string(many ? ",samples,max_success_speed_min_mps,max_success_speed_q1_mps,"
                                       "max_success_speed_median_mps,max_success_speed_q3_mps,max_success_speed_max_mps"
                                     : "") + "\n";
  for (const auto& [key, starts] : cells_of(spec, runs, records)) {
    std::vector<double> bests;
    for (const auto& [k, list] : starts) bests.push_back(curve_of(list).best);
    const StartCurve c = curve_of(starts.begin()->second);
    std::string ratio = vmax ? fmt(c.best / *vmax) : std::string(), alpha_col;
    if (!vmax_alpha.empty()) {
      const auto& va = vmax_alpha[key.param_index];
      ratio = va ? fmt(c.best / *va) : std::string();
      alpha_col = "," + (va ? fmt(*va) : std::string());
    }
    out += cell_columns(spec, key) + "," + fmt(c.best) + "," + fmt(c.contiguous) + "," +
           (c.any_fail ? fmt(c.first_fail) : std::string()) + "," + csv_text(c.first_reason) + "," + ratio + "," +
           (vmax ? fmt(*vmax) : std::string()) + alpha_col + actuator_columns(c.fastest);
    if (many) {
      out += "," + std::to_string(bests.size());
      for (double p : {0.0, 0.25, 0.5, 0.75, 1.0}) out += "," + fmt(quantile(bests, p));
    }
    out += "\n";
  }
  return out;
}

std::string success_rate_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records) {
  std::string out = cell_header(spec) + ",speed_mps,samples,successes,success_rate\n";
  for (const auto& [key, starts] : cells_of(spec, runs, records)) {
    std::map<double, std::pair<int, int>> by_speed;
    for (const auto& [k, list] : starts)
      for (const auto& [v, r] : list) {
        auto& [n, ok] = by_speed[v];
        ++n;
        ok += r->success ? 1 : 0;
      }
    for (const auto& [v, counts] : by_speed)
      out += cell_columns(spec, key) + "," + fmt(v) + "," + std::to_string(counts.first) + "," + std::to_string(counts.second) +
             "," + fmt(static_cast<double>(counts.second) / counts.first) + "\n";
  }
  return out;
}

std::string starts_csv(const std::vector<StartStance>& stances) {
  std::string out = "start,kind,draws";
  for (LegId leg : kAllLegs) out += "," + std::string(leg_name(leg)) + "_x_B_m," + std::string(leg_name(leg)) + "_y_B_m";
  out += "\n";
  for (const StartStance& s : stances) {
    out += std::to_string(s.start) + "," + s.kind + "," + std::to_string(s.draws);
    for (const Vec2& f : s.feet_B) out += "," + fmt17(f.x()) + "," + fmt17(f.y());
    out += "\n";
  }
  return out;
}

}  // namespace crawlsim
