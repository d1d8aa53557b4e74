// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/motion/motion_source.hpp"
#include "crawlsim/sim/failure.hpp"
#include "crawlsim/sim/sim_state.hpp"

namespace crawlsim {

class Terrain;

/// @brief A foot to lift now and where to put it (W [m]).
struct LiftCommand {
  LegId leg = LegId::LF;
  Vec2 to_W{0.0, 0.0};
};

/// @brief What a gait policy did at one instant: the S1 attempts it made (recorded as decision
/// events), the lift it commands, or why its gait cannot go on.
struct GaitAction {
  std::vector<FootholdDecision> decisions;
  std::optional<LiftCommand> lift;
  std::optional<Failure> failure;
};

/// @brief When a policy wants to act next: at `t` [s], lifting `leg` then when its schedule
/// says so (periodic gait); a free gait only names the instant of its next control tick.
struct Wakeup {
  double t = 0.0;
  std::optional<LegId> leg;
};

/// @brief The gait seam of the simulation loop: given the state, which leg to lift and where
/// to put it, or why not. Implemented by the free crab gait (FreeGaitPolicy: S0/S1 of paper
/// Sec. 3.1 every control period) and the periodic wave gait (PeriodicGaitPolicy: McGhee–Frank
/// phases, no search).
class GaitPolicy {
 public:
  virtual ~GaitPolicy() = default;
  /// Prepares the start stance (the periodic gait moves the feet to its steady state); a
  /// failure when the gait cannot start.
  virtual std::optional<Failure> start(SimState& state) = 0;
  /// Acts at state.t: decides a lift, or not.
  virtual GaitAction act(const SimState& state) = 0;
  /// The next instant after state.t, before `horizon` [s], at which the policy acts, else `horizon`.
  virtual Wakeup next_wakeup(const SimState& state, double horizon) const = 0;
  /// Touchdowns this close after an interval's end [s] belong to it (the periodic schedule's
  /// rounding: its lift and touchdown instants coincide in exact arithmetic).
  virtual double touchdown_slack() const { return 0.0; }
  /// The failure of a foot this gait put on forbidden ground (the free gaits choose off it:
  /// LandedForbidden means a bug in the cut; the periodic schedule does not look).
  virtual FailureKind forbidden_landing() const { return FailureKind::LandedForbidden; }
  /// The gait's own parameters for summary.json (periodic: duty factor, period, ...), or null.
  virtual nlohmann::json summary() const { return nullptr; }
  /// Decisions and exact-kernel fallbacks so far.
  virtual KernelStats stats() const { return {}; }
  /// A copy in the same state that follows `motion` instead (a body-motion planner rehearses the
  /// run ahead with it, sim/rehearsal.hpp); nullptr when the policy cannot be copied.
  virtual std::unique_ptr<GaitPolicy> clone_for(const MotionSource& /*motion*/) const { return nullptr; }
};

/// The policy of a gait mode (free crab gait for wave and random, periodic otherwise). The free
/// gaits predict from the source's path ahead at every tick; the periodic gait plans its
/// schedule once, along the path ahead at the start. The source must outlive the policy.
std::unique_ptr<GaitPolicy> make_gait_policy(const RobotModel& robot, const MotionSource& motion,
                                             const GaitParams& params, KernelKind kernel, const Terrain* terrain);

}  // namespace crawlsim
