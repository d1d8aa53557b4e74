// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

#include "crawlsim/sim/simulator.hpp"
#include "timeline_table.hpp"

namespace crawlsim::test {

/// A motion of `type` at `speed` [m/s]: crab angle [rad], turn radius [m] and duration [s] as
/// given, everything else at its defaults.
inline MotionSpec motion_spec(MotionType type, double speed, double crab_angle = 0.0, double radius = 2.0,
                              double duration = 25.0) {
  MotionSpec m;
  m.type = type;
  m.speed = speed;
  m.crab_angle = crab_angle;
  m.radius = radius;
  m.duration = duration;
  return m;
}

/// One run of the robot along motion_spec(type, speed, crab_angle, radius, duration) with gait `mode`.
inline RunResult run_motion(const RobotModel& robot, MotionType type, double speed, GaitMode mode, double crab_angle = 0.0,
                            double radius = 2.0, double duration = 25.0, SimOptions options = {}) {
  const MotionSpec m = motion_spec(type, speed, crab_angle, radius, duration);
  GaitParams g;
  g.mode = mode;
  return Simulator(robot, m, g, std::move(options)).run();
}

/// The kinds of run failure the tests name (the simulator's FailureKind).
namespace failure {
inline constexpr FailureKind kFootInForbiddenZone = FailureKind::LandedForbidden;
inline constexpr FailureKind kPeriodicFootholdForbidden = FailureKind::PeriodicForbidden;
inline constexpr FailureKind kStanceFootOutOfReach = FailureKind::StanceOutOfReach;
}  // namespace failure

/// True when the run failed, and with the failure kind `kind`.
inline bool failed_with(const RunResult& r, FailureKind kind) { return !r.success && r.failure_kind == kind; }

}  // namespace crawlsim::test
