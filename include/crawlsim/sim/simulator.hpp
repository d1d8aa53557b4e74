// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/terrain/terrain.hpp"
#include "crawlsim/statics/actuator_peaks.hpp"

namespace crawlsim {

/// @brief Output options of one run.
struct SimOptions {
  double sample_period = 0.01;  ///< timeline sampling [s]
  bool record = true;           ///< build timeline and events (off in sweeps)
  bool time_decisions = false;  ///< measure each S1 attempt's wall time (benchmarks)
  /// Fig. 4's forces, joint angles, speeds and torques at every sample: forces when the robot
  /// has a body mass, joints for its three-dof legs (unrecorded runs: only with a mass).
  bool actuators = true;
  /// The gait generator's number kernel; both give byte-identical results (docs/performance.md).
  KernelKind kernel = KernelKind::Filtered;
  /// Forbidden ground (nullptr or empty: all ground allowed). The free gaits choose footholds
  /// off it; a foot landing on it (the periodic gait's schedule) ends the run.
  std::shared_ptr<const Terrain> terrain;
};

/// @brief How a run ended and what happened in it.
struct RunResult {
  bool success = false;
  double end_time = 0.0;            ///< [s]
  std::string failure_reason;       ///< "stance foot left its reachable area", "CoM left the support pattern", ...
  std::optional<LegId> failure_leg;
  double distance = 0.0;            ///< CoM path length [m]
  int transfers = 0;
  std::vector<LegId> sequence;      ///< legs in lift order
  double min_margin = 0.0;          ///< minimum signed distance CoM–support boundary [m]
  int decisions = 0;                ///< S1 attempts
  std::string timeline_csv;
  std::vector<std::string> event_lines;  ///< events.jsonl, one JSON document per line (no newline)
  std::size_t event_bytes = 0;           ///< the size of events.jsonl [bytes]
  /// The events parsed back (for checks over a run).
  std::vector<nlohmann::json> events() const;
  std::vector<double> decision_us;  ///< per S1 attempt, when timed
  /// McGhee–Frank longitudinal stability margin: the minimum over the run (sampled at every
  /// event, where it is extremal) of the CoM's distance to the support boundary along the motion [m].
  double min_longitudinal_margin = 0.0;
  nlohmann::json periodic;          ///< periodic mode: duty factor, period, stride, stroke, chord
  std::optional<ActuatorPeaks> actuators;  ///< when SimOptions::actuators applied
  KernelStats kernel;               ///< decisions and exact fallbacks (not part of any output file)
};

/// @brief The simulator of paper Sec. 5 / Fig. 11: the body follows its motion exactly, feet
/// move on the Fig. 3 profile in (|P − f0| + 2h)/v_f, the gait generator runs every control
/// period. A run fails at the instant (bisection to 1e-12 s) a stance foot leaves its reachable
/// area or the CoM leaves the support pattern, tested with exact predicates.
class Simulator {
 public:
  Simulator(const RobotModel& robot, const MotionSpec& motion, const GaitParams& gait, SimOptions options = {});
  RunResult run();

 private:
  struct Violation {
    std::string reason;
    std::optional<LegId> leg;
  };
  std::optional<Violation> violation(double t) const;
  double margin(double t) const;
  double longitudinal_margin(double t) const;
  std::vector<Vec2> stance_feet() const;  ///< positions of the feet in contact
  std::array<Vec2, kLegCount> feet_at(double t) const;
  void sample(double t, RunResult& out) const;
  /// Appends one event line; UsageError once events.jsonl would exceed what crawlsim reads back.
  void record(RunResult& out, const nlohmann::json& event) const;
  /// UsageError when a recorded file of `bytes` would exceed what crawlsim reads back (draw, explain).
  static void check_readable(std::size_t bytes, const char* file, const char* remedy);
  std::array<FootInput, kLegCount> foot_inputs(double t) const;

  const RobotModel& robot_;
  MotionSpec spec_;
  GaitParams gait_;
  SimOptions options_;
  std::unique_ptr<MotionProfile> motion_;
  std::shared_ptr<const KernelAreas> areas_;
  std::array<Vec2, kLegCount> feet_W_{};
  std::array<bool, kLegCount> contact_{};
  struct Transfer {
    LegId leg;
    Vec2 from_W, to_W;
    double t_lift, t_touchdown;
  };
  std::optional<Transfer> transfer_;
  std::unique_ptr<ActuatorSampler> actuators_;
};

}  // namespace crawlsim
