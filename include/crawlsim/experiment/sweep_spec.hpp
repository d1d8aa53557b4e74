// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

/// Parses a shard "K/N" (1 <= K <= N <= limits::kMaxGridRuns, plain decimal integers).
std::optional<std::pair<int, int>> parse_shard(const std::string& text);
/// The "shard" member of a sweep-spec.json document ({1, 1} when absent); ConfigError naming `file`.
std::pair<int, int> read_shard(const nlohmann::json& doc, const std::string& file);

/// @brief The terrains of a sweep: none, one terrain file, or random cells at several densities
/// with several seeds each (docs/model.md, "Terrain"). Generated terrains keep the robot's start
/// area free (start_clear_box), so every start stands on allowed ground.
struct TerrainSweep {
  nlohmann::json file_source;      ///< the terrain document (`--terrain T.json`); null: none
  std::string file;                ///< its path, for messages
  std::vector<double> densities;   ///< `--terrain-density D1:D2:STEP` (empty: none)
  int seeds = 1;                   ///< `--terrain-seeds K`: seeds seed … seed + K − 1 per density
  std::uint64_t seed = 0;          ///< `--terrain-seed S`
  double cell = 0.1;               ///< `--terrain-cell c` [m]
  double clearance = 1e-3;         ///< [m]

  bool generated() const { return !densities.empty(); }
  bool any() const { return generated() || !file_source.is_null(); }
  /// Terrains run per cell: densities × seeds, 1 (a file) or 1 (none).
  int count() const { return generated() ? static_cast<int>(densities.size()) * seeds : 1; }
  nlohmann::json to_json() const;
};

/// @brief One sweep (paper Fig. 13 a/b/c): a motion type, gait modes, the motion parameter grid
/// (crab angles or radii, with turn directions) and the speed grid. Stored as sweep-spec.json so
/// that --resume and merge can check they continue the same sweep.
struct SweepSpec {
  MotionType motion = MotionType::Crab;
  std::vector<GaitMode> gaits{GaitMode::Wave, GaitMode::Random, GaitMode::Periodic};
  std::vector<double> params;      ///< crab angles [rad] (crab) or radii [m] (turns)
  std::vector<int> directions{1};  ///< turns: +1 left, −1 right
  std::vector<double> speeds;      ///< [m/s]
  double duration = paper::kRunDuration;  ///< [s] (paper Sec. 5)
  GaitParams gait;                 ///< settings shared by all modes (mode overridden)
  StartSpec starts;                ///< initial stances per cell (written only when count > 1)
  TerrainSweep terrain;            ///< forbidden ground (written only when any)
  nlohmann::json robot_source;

  nlohmann::json to_json() const;
  /// Reads and validates the document to_json() writes (sweep-spec.json; `crawlsim_version` and
  /// `shard` are allowed and ignored). ConfigError naming `file` and the JSON pointer.
  static SweepSpec from_json(const nlohmann::json& doc, const std::string& file);
  /// Number of runs of the full sweep (gaits × parameters × directions × starts × speeds; the
  /// periodic gait runs start 0 only: its schedule places the feet).
  long run_count() const;
  /// Starts run by a gait: spec.starts.count, 1 for the periodic gait.
  int starts_of(GaitMode gait) const;
};

/// Refuses a sweep of more than limits::kMaxGridRuns runs or whose runs exceed the per-run
/// work bounds (UsageError naming `where`).
void check_sweep_size(const SweepSpec& spec, const std::string& where);

/// @brief One simulation of a sweep, identified by its index in the enumeration order
/// (gait, parameter, direction, start, speed).
struct RunSpec {
  long id = 0;
  GaitMode gait = GaitMode::Wave;
  double param = 0.0;
  int direction = 1;
  int terrain = 0;  ///< index into sweep_terrains(): density index × seeds + seed index
  int start = 0;
  double speed = 0.0;
};

std::vector<RunSpec> enumerate_runs(const SweepSpec& spec);
/// 64-bit FNV-1a of the spec's JSON, as 16 hex digits: every checkpoint line carries it, and
/// --resume and merge take only lines of the same sweep (a hand-edited sweep-spec.json starts over).
std::string spec_fingerprint(const SweepSpec& spec);

}  // namespace crawlsim
