// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "crawlsim/motion/motion_source.hpp"
#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/sim/failure.hpp"
#include "crawlsim/sim/sim_state.hpp"

namespace crawlsim {

class Terrain;

/// @brief The run's safety checks (paper Sec. 5): every stance foot inside its reachable area
/// and the CoM inside the support pattern eroded by the safety margin, both with exact
/// predicates; the margins the summary reports; the failure instant found by bisection; and
/// the checks of a landing foot (reach, forbidden ground).
class StabilityMonitor {
 public:
  /// `terrain` may be null (all ground allowed); it must outlive the monitor.
  StabilityMonitor(const RobotModel& robot, const MotionSource& motion, const Terrain* terrain);

  /// The first check that fails at time t [s] for the stance of `s` (reach in leg order, then support).
  std::optional<Failure> violation(const SimState& s, double t) const;
  /// The first instant in (t0, t1] at which violation() holds, given that it holds at t1 and
  /// not at t0: bisection to kFailureTimeResolution, the upper end.
  double first_violation(const SimState& s, double t0, double t1) const;
  /// Signed distance of the CoM to the support boundary minus the safety margin [m].
  double margin(const SimState& s, double t) const;
  /// McGhee–Frank longitudinal stability margin: distance to the boundary along the motion [m].
  double longitudinal_margin(const SimState& s, double t) const;
  /// A transfer that ends at t: outside its reach, or (free gaits: LandedForbidden, periodic:
  /// PeriodicForbidden) on forbidden ground.
  std::optional<Failure> landing(const Transfer& tr, double t, FailureKind forbidden_kind) const;
  /// True when p_W lies on forbidden ground.
  bool forbidden(const Vec2& p_W) const;

 private:
  /// The support hull of the stance last asked about (the stance changes only at lifts and
  /// touchdowns; the margins are asked at every sample and step).
  const std::vector<Vec2>& hull(const SimState& s) const;

  const RobotModel& robot_;
  const MotionSource& motion_;
  const Terrain* terrain_;
  mutable std::vector<Vec2> stance_W_, hull_W_;
  mutable bool hull_valid_ = false;
};

}  // namespace crawlsim
