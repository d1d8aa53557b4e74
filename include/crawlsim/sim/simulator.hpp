// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/motion/motion_source.hpp"
#include "crawlsim/sim/body_planner.hpp"
#include "crawlsim/sim/failure.hpp"
#include "crawlsim/sim/gait_policy.hpp"
#include "crawlsim/sim/run_events.hpp"
#include "crawlsim/sim/run_observer.hpp"
#include "crawlsim/sim/sim_state.hpp"
#include "crawlsim/sim/stability_monitor.hpp"
#include "crawlsim/statics/actuator_peaks.hpp"
#include "crawlsim/statics/actuator_sampler.hpp"
#include "crawlsim/terrain/terrain.hpp"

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
  /// The caller's own observers (they must outlive the run), told after the simulator's, and
  /// the timeline columns they add (recorded runs only).
  std::vector<RunObserver*> observers;
  std::vector<const TimelineColumns*> timeline_columns;
  /// A body-motion planner acting after the gait in every step (caller-owned), or none.
  BodyPlanner* planner = nullptr;
  /// The gait plans with every reachable area eroded by this [m] (robot/eroded_reach.hpp;
  /// e.g. transfer_deviation_bound; the command line's guarded runs plan with the true areas);
  /// the checks use the true areas.
  double gait_reach_margin = 0.0;
  /// ... and with the robot's safety margin raised by this [m] (e.g. com_deviation_bound).
  double gait_support_margin = 0.0;
};

/// @brief How a run ended and what happened in it.
struct RunResult {
  bool success = false;
  double end_time = 0.0;            ///< [s]
  std::string failure_reason;       ///< Failure::reason(): "stance foot left its reachable area", ...
  std::optional<FailureKind> failure_kind;  ///< set when the run failed
  std::optional<LegId> failure_leg;
  double distance = 0.0;            ///< CoM path length [m]
  /// Mean CoM speed over the run [m/s]: a prescribed motion walks at its speed from t = 0, so
  /// the mean is that speed exactly (distance / end_time would round: 0.29999999999999993).
  double mean_speed = 0.0;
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
  nlohmann::json command;           ///< commanded motions: summary.json's `command` block (set by the caller)
  std::optional<ActuatorPeaks> actuators;  ///< when SimOptions::actuators applied
  KernelStats kernel;               ///< decisions and exact fallbacks (not part of any output file)
};

/// @brief The simulator of paper Sec. 5 / Fig. 11: the body follows its motion exactly, feet
/// move on the Fig. 3 profile in (|P − f0| + 2h)/v_f, the gait policy acts every control
/// period (or when its schedule says). A run fails at the instant (bisection to
/// kFailureTimeResolution) a stance foot leaves its reachable area or the CoM leaves the
/// support pattern, tested with exact predicates (StabilityMonitor).
///
/// The model (robot, motion, gait settings) is the Simulator's; what changes is a SimState.
/// As MuJoCo's mj_step1/mj_step2, a step is split where a controller will act: plan() lets
/// the gait decide at the state's instant, advance() moves the state to the next event (a
/// control tick, a scheduled lift, a touchdown, a failure or the end), sampling observers on
/// the way. run() is start() and step() until the state is finished; a Simulator can run
/// any number of times, with identical results.
class Simulator {
 public:
  /// One of the paper's prescribed motions (a PrescribedMotion the simulator owns) for
  /// motion.duration. The robot must outlive the simulator (it is not copied).
  Simulator(const RobotModel& robot, const MotionSpec& motion, const GaitParams& gait, SimOptions options = {});
  /// Any motion source for `duration` [s]; the robot and the source must outlive the simulator.
  Simulator(const RobotModel& robot, MotionSource& motion, double duration, const GaitParams& gait,
            SimOptions options = {});
  Simulator(RobotModel&&, const MotionSpec&, const GaitParams&, SimOptions = {}) = delete;
  Simulator(RobotModel&&, MotionSource&, double, const GaitParams&, SimOptions = {}) = delete;
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  RunResult run();
  /// A fresh state at t = 0 (and fresh gait state and records); finished when the gait
  /// cannot start or the start stance is unstable.
  SimState start();
  /// One step: plan(), then advance() unless the plan ended the run.
  void step(SimState& state);
  /// The gait acts at state.t (S0/S1 of the free gaits, the periodic gait's scheduled lift).
  /// std::logic_error before start() or after take_result().
  void plan(SimState& state);
  /// Checks the stance at state.t, then moves the state to the next event. A failure ends
  /// the run at its bisected instant (RunResult::end_time); the state keeps the instant the
  /// interval began.
  void advance(SimState& state);
  /// The result of the run that start() began (after the state is finished); the records
  /// so far when a recorder stopped the run with a UsageError (a file over what crawlsim reads).
  RunResult take_result();
  /// A run that goes on from a state another run reached, with `policy` (a copy of that run's,
  /// GaitPolicy::clone_for this simulator's source): no recorders, and the source is not reset
  /// (it must be where that state left it). Then advance() and step() as usual (a body-motion
  /// planner's rehearsal, sim/rehearsal.hpp).
  void continue_with(std::unique_ptr<GaitPolicy> policy);

 private:
  struct Run;
  Simulator(const RobotModel& robot, std::unique_ptr<PrescribedMotion> owned, MotionSource* motion, double duration,
            const GaitParams& gait, SimOptions options);
  Run& current();
  void lift(SimState& s, const LiftCommand& cmd);
  void land(SimState& s);
  void sample_until(const SimState& s, double t_end);
  void fail(SimState& s, double t, Failure f);
  void succeed(SimState& s, double t);
  void emit(const RunEvent& e);
  PerLeg<FootInput> foot_inputs(const SimState& s, double t) const;

  const RobotModel& robot_;
  std::optional<RobotModel> gait_robot_;  ///< the eroded robot the gait plans with, when a margin is set
  std::unique_ptr<PrescribedMotion> owned_source_;  ///< the MotionSpec constructor's
  MotionSource& source_;
  double duration_;  ///< [s]
  GaitParams gait_;
  SimOptions options_;
  std::shared_ptr<const KernelAreas> areas_;
  StabilityMonitor monitor_;
  std::unique_ptr<ActuatorSampler> actuators_;
  std::unique_ptr<Run> run_;
};

}  // namespace crawlsim
