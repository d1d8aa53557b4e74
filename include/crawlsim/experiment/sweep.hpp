// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/statics/actuator_peaks.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

/// @brief An inclusive grid FROM:TO:STEP; values are FROM + i·STEP (no accumulation), TO
/// included when it falls on the grid (within 1e-9·STEP).
struct Grid {
  double from = 0.0, to = 0.0, step = 1.0;  ///< in the grid's unit
  bool degrees = false;  ///< every part carried "deg" (or is 0)
  /// Decimal places the grid's values are rounded to: those of FROM's or STEP's spelling,
  /// whichever has more (-1: not rounded, a grid mixing deg and rad).
  int decimals = -1;
  /// A value in the grid's unit as a number [rad for angles]: deg·π/180 as parse_angle() does.
  double in_unit(double v) const { return degrees ? v * kPi / 180.0 : v; }
  /// FROM, then from + i·step rounded to `decimals` places (so 0.05:1.1:0.05 gives 0.15, not
  /// 0.15000000000000002: a grid value is the number its decimal spelling parses to, as in
  /// `simulate --speed 0.15` or `--crab-angle 15deg`), in_unit(). An angle grid drops a value
  /// whose direction repeats an earlier one modulo 360° (within 1e-9 rad).
  std::vector<double> values() const;
  /// Parses "FROM:TO:STEP" (each part may carry a "deg" suffix when `angles`) or a single value.
  /// At most limits::kMaxGridValues values; every angle must be within ±360° and STEP at most 360°.
  static Grid parse(const std::string& text, bool angles, const std::string& option);
  bool angles = false;
};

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
  double duration = 25.0;          ///< [s]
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

/// One simulation of a sweep, identified by its index in the enumeration order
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

/// The outcome of one run, as stored in the checkpoint and runs.csv.
struct RunRecord {
  long id = 0;
  bool success = false;
  double end_time = 0.0;
  std::string reason;
  std::string leg;
  int transfers = 0;
  double distance = 0.0;
  double min_margin = 0.0;
  std::optional<ActuatorEnvelope> actuators;  ///< when the robot has a body mass
  std::string kernel;         ///< the number kernel that computed it ("" in old checkpoints)
  long kernel_decisions = 0;  ///< its decisions and exact fallbacks (checkpoint only, not results)
  long kernel_fallbacks = 0;
  std::string spec;  ///< spec_fingerprint() of the sweep that ran it (checkpoint only)

  nlohmann::json to_json() const;
  static std::optional<RunRecord> from_line(const std::string& line);
};

std::vector<RunSpec> enumerate_runs(const SweepSpec& spec);
/// 64-bit FNV-1a of the spec's JSON, as 16 hex digits: every checkpoint line carries it, and
/// --resume and merge take only lines of the same sweep (a hand-edited sweep-spec.json starts over).
std::string spec_fingerprint(const SweepSpec& spec);
/// The terrains of a sweep in RunSpec::terrain order (one null pointer when the sweep has none).
/// ConfigError/UsageError when a terrain file is invalid or a start stands on forbidden ground.
std::vector<std::shared_ptr<const Terrain>> sweep_terrains(const SweepSpec& spec, const RobotModel& robot);

/// The stances of the sweep's starts on its `terrains` (sweep_terrains): on a terrain file, feet
/// on forbidden ground are redrawn; generated terrains keep the start area free.
std::vector<StartStance> sweep_stances(const SweepSpec& spec, const RobotModel& robot,
                                       const std::vector<std::shared_ptr<const Terrain>>& terrains);

/// Runs one simulation (no timeline) from stances[run.start] (start_stances of the spec) on
/// terrains[run.terrain] and returns its record.
RunRecord execute_run(const RobotModel& robot, const SweepSpec& spec, const RunSpec& run,
                      const std::vector<StartStance>& stances, const std::vector<std::shared_ptr<const Terrain>>& terrains,
                      KernelKind kernel = KernelKind::Filtered);
/// starts.csv: one row per start (index, kind, draws, the four feet in B).
std::string starts_csv(const std::vector<StartStance>& stances);

/// Per kernel over the records: {"filtered": {"runs", "decisions", "fallbacks"}, ...} (provenance).
nlohmann::json kernel_summary(const std::vector<RunRecord>& records);

/// runs.csv text for complete records (sorted by id).
std::string runs_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records);
/// max_velocity.csv: per gait and parameter, the highest successful speed, the highest speed
/// below which every grid speed succeeds, the first failure and the ratio to eq. (4)'s V_max,
/// then (crab sweeps) V_max(α), then the actuator peaks of the fastest successful run (empty
/// without a body mass). `vmax_alpha` holds V_max(α) per crab angle of spec.params (empty for
/// turns; nullopt where the theory does not apply); the ratio is taken to it for crab sweeps.
/// `vmax` (eq. 4) is nullopt when the robot breaks the theory's assumptions: its column and the
/// turn ratio are then empty.
/// With starts (spec.starts.count > 1) these columns describe start 0 and six more follow: the
/// number of starts and the min, quartiles (linear interpolation, quantile()), median and max over
/// starts of each start's highest successful speed.
std::string max_velocity_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs,
                             const std::vector<RunRecord>& records, std::optional<double> vmax,
                             const std::vector<std::optional<double>>& vmax_alpha = {});
/// success_rate.csv: per gait, parameter, direction and grid speed, the number of starts run, of
/// those that succeeded, and their ratio.
std::string success_rate_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records);
/// The p-quantile (0 ≤ p ≤ 1) with linear interpolation between order statistics (R's type 7):
/// x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋+1] − x[⌊h⌋]), h = (n − 1)p. 0 for no values.
double quantile(std::vector<double> values, double p);

}  // namespace crawlsim
