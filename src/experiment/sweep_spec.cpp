// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_spec.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/terrain_config.hpp"

namespace crawlsim {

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

}  // namespace crawlsim
